//! The pane's rules, natively (`pane::RainPane`): what the page's calls do
//! to the water, the parameters, the background and the log, whatever
//! draws it. The browser tests check the glue; these check the rules.

use rainpane::pane::param_values::Value;
use rainpane::pane::replay::Replay;
use rainpane::pane::{Background, RainPane, ViewMode};
use rainpane::sim::{Curve, CurveAxis, Preset};

fn pane(preset: Preset) -> RainPane {
    let mut p = RainPane::new(preset, 7, Background::Test).unwrap();
    p.set_size(320, 247);
    p
}

fn pairs(list: &[(&str, Value)]) -> Vec<(String, Value)> {
    list.iter().map(|(k, v)| (k.to_string(), v.clone())).collect()
}

fn num(x: f64) -> Value {
    Value::Number(x)
}

fn text(s: &str) -> Value {
    Value::Text(s.into())
}

fn logged(p: &RainPane) -> usize {
    p.actions().unwrap().actions.len()
}

#[test]
fn parameters_change_all_or_nothing() {
    let mut p = pane(Preset::Fig9);
    p.step(30).unwrap();
    let (before, water, log) = (p.params(), p.simulation().snapshot(), logged(&p));
    // A good value beside a bad one: neither is taken.
    for bad in [
        pairs(&[("angle", num(40.0)), ("rainRate", num(f64::NAN))]),
        pairs(&[("angle", num(40.0)), ("nosuch", num(1.0))]),
        pairs(&[("angle", num(40.0)), ("scene", text("panorama"))]),
        pairs(&[("preset", text("fig11")), ("humidity", num(2.0))]),
    ] {
        let e = p.set_params(bad.clone()).unwrap_err();
        assert!(!e.0.is_empty(), "{bad:?} refused without a reason");
        assert_eq!(p.params(), before, "{bad:?} changed a parameter");
        assert_eq!(p.simulation().snapshot(), water, "{bad:?} changed the water");
        assert_eq!(logged(&p), log, "{bad:?} was logged");
        assert_eq!(p.preset(), Preset::Fig9);
    }
    p.set_params(pairs(&[("angle", num(40.0)), ("view", text("mass"))]))
        .unwrap();
    assert_eq!(p.simulation().params().angle_deg, 40.0);
    assert_eq!(p.mode(), ViewMode::Mass);
    assert_eq!(logged(&p), log + 1, "a change is one action");
}

#[test]
fn the_parameters_taken_back_change_nothing_and_log_nothing() {
    let mut p = pane(Preset::Rain);
    p.set_params(pairs(&[("aperture", num(0.2)), ("transparent", Value::Bool(true))]))
        .unwrap();
    let (before, water, log) = (p.params(), p.simulation().snapshot(), logged(&p));
    let back: Vec<(String, Value)> = before.iter().map(|(k, v)| (k.to_string(), v.clone())).collect();
    p.set_params(back).unwrap();
    assert_eq!(p.params(), before);
    assert_eq!(p.simulation().snapshot(), water, "the same preset keeps its water");
    assert_eq!(logged(&p), log, "setParams(params()) is no action");
    assert!(p.transparent());
}

#[test]
fn a_new_preset_starts_its_own_water_and_log_with_the_other_keys_on_top() {
    let mut p = pane(Preset::Fig9);
    p.step(60).unwrap();
    p.set_params(pairs(&[("preset", text("fig11")), ("angle", num(50.0))]))
        .unwrap();
    assert_eq!(p.preset(), Preset::Fig11);
    let fresh = Preset::Fig11.build(7);
    assert_eq!(p.simulation().steps(), 0);
    assert_eq!(p.simulation().params().angle_deg, 50.0);
    assert_eq!(p.simulation().params().rain_rate, fresh.params().rain_rate);
    assert_eq!(logged(&p), 0, "a new preset opens a new log");
    assert_eq!(p.actions().unwrap().preset, Preset::Fig11);
}

#[test]
fn a_visitors_background_is_asked_for_by_name_only_once_given() {
    let mut p = pane(Preset::Fig11);
    assert!(p.background_for(Some("photo")).is_err());
    assert!(
        p.background_for(Some("photos")).is_err(),
        "the six faces are set, not asked for"
    );
    assert_eq!(
        p.background_for(Some("test")).unwrap(),
        None,
        "the same background is no change"
    );
    let img = image::RgbaImage::from_pixel(64, 48, image::Rgba([200, 90, 40, 255]));
    p.set_photo(img, 60.0).unwrap();
    assert_eq!(p.background(), Background::Photo);
    assert!(p.take_cuboid().is_some(), "the new cuboid goes to the drawer");
    assert!(p.take_cuboid().is_none(), "and only once");
    p.set_params(pairs(&[("scene", text("test"))])).unwrap();
    p.set_params(pairs(&[("scene", text("photo"))])).unwrap();
    assert_eq!(p.background(), Background::Photo, "the photo is kept for asking again");
    // A panorama must be one: refused, naming its aspect, and nothing changes.
    let square = image::RgbaImage::new(64, 64);
    assert!(p.set_panorama(square).unwrap_err().0.contains("64"));
    assert_eq!(p.background(), Background::Photo);
    // A live source is dropped by any other background.
    p.set_live_source(640, 480, 60.0).unwrap();
    assert_eq!(
        (p.background(), p.live_source()),
        (Background::Video, Some((640, 480, 60.0)))
    );
    assert!(p.set_live_source(0, 480, 60.0).is_err());
    p.set_params(pairs(&[("scene", text("test"))])).unwrap();
    assert_eq!(p.live_source(), None);
}

#[test]
fn a_face_given_over_a_street_being_built_keeps_the_finished_street() {
    let mut p = RainPane::new(Preset::Fig11, 1, Background::Day).unwrap();
    assert!(!p.scene_ready(), "the street is built a slice a frame");
    let face = vec![255u8; 8 * 8 * 4];
    assert!(p.set_face("nosuch", 8, 8, face.clone()).is_err());
    assert!(p.set_face("front", 8, 9, face.clone()).unwrap_err().0.contains("bytes"));
    p.set_face("front", 8, 8, face).unwrap();
    assert!(p.scene_ready());
    assert_eq!(p.background(), Background::Photos);
    let street = Background::Day.street(Preset::Fig11).unwrap();
    let full = street.cuboid(
        p.preset_view().cuboid_half_extents,
        rainpane::pane::preset_view::STREET_FRONT,
    );
    assert_eq!(
        p.face_rgba("back").unwrap(),
        full.face(rainpane::optics::Face::Back).as_raw().as_slice()
    );
}

#[test]
fn the_rained_on_window_comes_in_unless_the_visitor_changes_the_water() {
    let mut p = pane(Preset::Rain);
    assert_eq!(p.weathering().progress, 0.0);
    p.set_params(pairs(&[("angle", num(70.0))])).unwrap();
    p.weather_now();
    assert_eq!(p.weathering().progress, 1.0);
    let mut weathered = Preset::Rain.build_weathered(7);
    let mut params = weathered.params().clone();
    params.angle_deg = 70.0;
    weathered.set_params(params).unwrap();
    assert_eq!(
        p.simulation().snapshot(),
        weathered.snapshot(),
        "the weathered window, with what was set meanwhile"
    );
    // A droplet of the visitor's own: theirs is kept.
    let mut q = pane(Preset::Rain);
    assert!(q.add_droplet_at(160.0, 120.0, 0.1).unwrap());
    q.weather_now();
    assert_eq!(q.weathering().done, None);
    assert_eq!(q.simulation().steps(), 0);
}

#[test]
fn reset_keeps_the_parameters_and_a_loaded_state_has_no_log() {
    let mut p = pane(Preset::Fig10);
    p.set_params(pairs(&[("angle", num(33.0))])).unwrap();
    p.step(20).unwrap();
    let saved = p.save_state();
    p.reset(3).unwrap();
    assert_eq!((p.simulation().steps(), p.simulation().seed()), (0, 3));
    assert_eq!(p.simulation().params().angle_deg, 33.0);
    assert_eq!(logged(&p), 0);
    assert!(p.load_state(b"not a state").unwrap_err().0.starts_with("loadState: "));
    assert_eq!(p.simulation().steps(), 0, "refused bytes change nothing");
    let mut q = pane(Preset::Fig8);
    q.load_state(&saved).unwrap();
    assert_eq!(q.preset(), Preset::Fig10);
    assert_eq!(q.simulation().steps(), 20);
    assert!(q.actions().unwrap_err().0.contains("saved state"));
    q.reset(1).unwrap();
    assert!(q.actions().is_ok(), "a reset starts a log again");
}

#[test]
fn a_run_replayed_on_another_pane_ends_in_the_same_water() {
    let mut p = pane(Preset::Fig11);
    p.set_params(pairs(&[("rainRate", num(3000.0)), ("humidity", num(0.6))]))
        .unwrap();
    p.step(40).unwrap();
    assert!(p.add_droplet_at(160.0, 100.0, 0.3).unwrap());
    p.pause();
    p.tick(1.0 / 60.0).unwrap();
    assert_eq!(p.simulation().steps(), 40, "a paused pane does not step");
    p.play();
    for _ in 0..30 {
        p.tick(1.0 / 60.0).unwrap();
    }
    assert!(p.wipe((100.0, 100.0), None, Some((200.0, 120.0))).unwrap());
    p.set_params(pairs(&[("view", text("affinity"))])).unwrap();
    let log = p.actions().unwrap().clone();
    let mut q = pane(Preset::Fig8);
    let done = Replay::run(log).unwrap();
    let f = q.finish_replay(done);
    assert_eq!(q.simulation().snapshot(), p.simulation().snapshot());
    assert_eq!(q.params(), p.params());
    assert_eq!(
        (f.steps, f.paused, f.background_kept),
        (p.simulation().steps(), false, false)
    );
    assert_eq!(q.mode(), ViewMode::Affinity);
}

#[test]
fn a_followed_droplet_is_tracked_through_its_moves() {
    let mut p = pane(Preset::Fig9);
    assert!(p.follow_droplet(160.0, 80.0).unwrap_err().0.contains("no water"));
    assert!(p.add_droplet_at(160.0, 80.0, 0.6).unwrap());
    let at = p.follow_droplet(160.0, 80.0).unwrap();
    p.mark_follow_read();
    assert!(!p.follow_changed());
    p.step(30).unwrap();
    assert!(p.follow_changed(), "a 0.6 g droplet runs on a tilted pane");
    let f = p.follow().unwrap();
    assert_eq!(f.moves.front().unwrap().from, at);
    assert_ne!(f.at, Some(at));
    p.unfollow();
    assert!(p.follow().is_none());
}

#[test]
fn the_lattice_views_pick_the_point_drawn_there() {
    let mut p = pane(Preset::Fig8);
    p.set_params(pairs(&[("view", text("mass"))])).unwrap();
    let (w, h) = (p.simulation().width(), p.simulation().height());
    p.set_size(w as u32, h as u32);
    assert_eq!(p.point_at(3.5, 5.5), Some((3, 5)));
    assert_eq!(p.point_at(-1.0, 5.0), None);
}

#[test]
fn the_plots_follow_the_parameters() {
    let mut p = pane(Preset::Fig9);
    let a = p.plot_data();
    p.set_params(pairs(&[("angle", num(20.0))])).unwrap();
    let b = p.plot_data();
    assert_eq!(
        (a.angle, b.angle),
        (f64::from(Preset::Fig9.build(1).params().angle_deg), 20.0)
    );
    assert_eq!(
        a.mcs, b.mcs,
        "m_c^s(φ) against φ does not depend on the pane's own angle"
    );
    assert_eq!(b.edges.len(), b.counts.len() + 1);
    assert_eq!(b.m_prime.len(), b.f.len());
}

#[test]
fn the_stats_come_from_the_pane_and_what_the_host_measured() {
    use rainpane::pane::stats::{HostStats, Reading, STATS};
    let mut p = pane(Preset::Rain);
    p.step(20).unwrap();
    let host = HostStats {
        backend: "webgl2",
        frames: 3,
        ..HostStats::default()
    };
    let stats = p.stats(&host);
    let get = |k: &str| stats.iter().find(|(n, _)| *n == k).map(|(_, v)| v.clone());
    for s in STATS.iter().filter(|s| !s.optional) {
        assert!(get(s.name).is_some(), "no {}", s.name);
    }
    assert_eq!(get("gpuMs"), None, "an optional stat is left out where there is none");
    assert_eq!(get("backend"), Some(Reading::Text("webgl2".into())));
    assert_eq!(get("frames"), Some(Reading::Number(3.0)));
    assert_eq!(get("steps"), Some(Reading::Number(20.0)));
    assert_eq!(get("preset"), Some(Reading::Text("rain".into())));
    assert_eq!(
        get("wetPoints"),
        Some(Reading::Number(p.simulation().wet_count() as f64))
    );
    assert_eq!(
        get("weatheredMs"),
        Some(Reading::Null),
        "the visitor's steps cancelled the weathering"
    );
    let host = HostStats {
        gpu_ms: Some(2.5),
        lost_reason: Some("destroyed".into()),
        ..host
    };
    let stats = p.stats(&host);
    assert!(stats.contains(&("gpuMs", Reading::Number(2.5))));
    assert!(stats.contains(&("lostReason", Reading::Text("destroyed".into()))));
}

#[test]
fn the_inspectors_report_the_traced_ray_and_the_followed_droplets_rows() {
    let mut p = pane(Preset::Fig9);
    assert!(p.add_droplet_at(160.0, 120.0, 0.6).unwrap());
    let ray = p.ray_report(160.0, 120.0);
    assert_eq!(ray.get("hitPane"), Some(&Value::Bool(true)));
    let Some(Value::List(events)) = ray.get("events") else {
        panic!("no events: {ray:?}")
    };
    assert!(events.len() >= 2, "through S1 and S2 at least");
    assert_eq!(events[0].get("surface"), Some(&text("S1")));
    assert!(ray.get("geometry").and_then(|g| g.get("thickness")).is_some());
    assert_eq!(p.followed_report().get("following"), Some(&Value::Bool(false)));
    p.follow_droplet(160.0, 120.0).unwrap();
    p.step(30).unwrap();
    let f = p.followed_report();
    assert_eq!(f.get("following"), Some(&Value::Bool(true)));
    let Some(Value::List(moves)) = f.get("moves") else {
        panic!("no moves: {f:?}")
    };
    assert!(!moves.is_empty());
    assert!(moves[0].get("candidates").is_some() && moves[0].get("chosen").is_some());
    assert!(!p.follow_changed(), "the report marks the moves read");
    let plots = p.plot_data().to_value();
    assert!(plots.get("ledger").and_then(|l| l.get("fed")).is_some());
}

#[test]
fn the_first_frames_sharp_front_follows_the_frame_and_the_lens() {
    use rainpane::optics::Face;
    let finished = {
        let mut p = RainPane::new(Preset::Rain, 1, Background::Day).unwrap();
        p.finish_scene();
        p.cuboid().face(Face::Front).clone()
    };
    let sharp = |p: &RainPane| p.cuboid().face(Face::Front) == &finished;
    let mut p = RainPane::sized(Preset::Rain, 1, Background::Day, 640, 360).unwrap();
    assert!(!sharp(&p), "only what the frame sees is made sharp first");
    assert!(p.take_cuboid().is_some(), "the drawer takes the first frame's faces");
    // The render scale halved: the same view, pixels twice as wide, within.
    p.set_size(320, 180);
    assert!(p.take_cuboid().is_none() && !sharp(&p));
    // A lens that blurs the street more reaches further: the front is made whole.
    p.set_params(pairs(&[("aperture", num(3.0))])).unwrap();
    assert!(p.take_cuboid().is_some() && sharp(&p));
    // So does a frame of another shape, which sees more of the street.
    let mut q = RainPane::sized(Preset::Rain, 1, Background::Day, 640, 360).unwrap();
    q.set_size(360, 640);
    assert!(sharp(&q));
    // A pane not yet sized makes its front whole from the start.
    assert!(sharp(&RainPane::new(Preset::Rain, 1, Background::Day).unwrap()));
}

// ----- curved glass through the pane's calls -----

fn value<'a>(p: &'a [(&'static str, Value)], key: &str) -> &'a Value {
    &p.iter().find(|(k, _)| *k == key).unwrap().1
}

#[test]
fn the_shape_is_set_and_read_back_in_the_pages_names() {
    let mut p = pane(Preset::Fig11);
    let flat = p.params();
    assert_eq!(value(&flat, "curve"), &text("flat"));
    p.set_params(pairs(&[
        ("curve", text("cylinder")),
        ("curveRadius", num(45.0)),
        ("curveAxis", text("across")),
    ]))
    .unwrap();
    let sp = p.simulation().params();
    assert_eq!(
        (sp.curve, sp.curve_axis, sp.curve_radius_cm),
        (Curve::Cylinder, CurveAxis::Across, 45.0)
    );
    let back = p.params();
    assert_eq!(value(&back, "curve"), &text("cylinder"));
    assert_eq!(value(&back, "curveAxis"), &text("across"));
    // The same values again change nothing.
    let water = p.simulation().snapshot();
    p.set_params(back.iter().map(|(k, v)| (k.to_string(), v.clone())).collect())
        .unwrap();
    assert_eq!(p.simulation().snapshot(), water);
}

#[test]
fn a_shape_the_pane_cannot_take_is_refused_whole() {
    let mut p = pane(Preset::Rain);
    p.step(20).unwrap();
    let (before, water) = (p.params(), p.simulation().snapshot());
    // Each refused naming the page's key, never the simulation's field.
    for (bad, key) in [
        // 51 cm across cannot bend round a 10 cm radius.
        (
            pairs(&[
                ("angle", num(60.0)),
                ("curve", text("cylinder")),
                ("curveRadius", num(10.0)),
            ]),
            "curveRadius",
        ),
        (
            pairs(&[("curve", text("cylinder")), ("curveRadius", num(f64::NAN))]),
            "curveRadius",
        ),
        (pairs(&[("curve", text("bent"))]), "curve"),
        // A new preset and a shape it cannot take: neither.
        (
            pairs(&[
                ("preset", text("fig12")),
                ("curve", text("windshield")),
                ("crownRadius", num(3.0)),
            ]),
            "crownRadius",
        ),
    ] {
        let e = p.set_params(bad.clone()).unwrap_err();
        assert!(e.0.contains(key), "{bad:?}: {}", e.0);
        for field in ["curve_radius_cm", "crown_radius_cm"] {
            assert!(!e.0.contains(field), "{bad:?} names the simulation's field: {}", e.0);
        }
        assert_eq!(p.params(), before, "{bad:?} changed the parameters");
        assert_eq!(p.simulation().snapshot(), water, "{bad:?} changed the water");
    }
}

/// Every row that is a field of the simulation's parameters names that
/// field truly: what the row writes is what `Params` calls by that name,
/// so a refusal by the simulation comes back under the row's key.
#[test]
fn the_table_names_the_simulations_fields_it_writes() {
    use rainpane::pane::param_table::{page_name, Place, TABLE};
    let mut fields = 0;
    for row in TABLE {
        let Some(field) = row.field else { continue };
        fields += 1;
        assert_eq!(page_name(field), Some(row.name), "{field}");
        // NaN written through the row: the simulation refuses it by that
        // name (every other value valid, it names the first it finds).
        if let Place::Number(at) = row.place {
            let mut q = rainpane::sim::Params::windowpane_rain();
            *at(&mut q) = f32::NAN;
            match q.validate() {
                Err(rainpane::sim::SimError::InvalidParam { name, .. }) => assert_eq!(name, field, "{}", row.name),
                other => panic!("{}: NaN through the row gave {other:?}", row.name),
            }
        }
    }
    assert!(fields >= 30, "only {fields} rows name a field");
}

#[test]
fn a_run_on_curved_glass_replays_to_the_same_water() {
    let mut p = pane(Preset::Fig12);
    p.set_params(pairs(&[
        ("curve", text("windshield")),
        ("curveRadius", num(150.0)),
        ("crownRadius", num(600.0)),
        ("rainRate", num(2000.0)),
    ]))
    .unwrap();
    p.step(60).unwrap();
    assert!(p.add_droplet_at(160.0, 60.0, 0.4).unwrap());
    p.step(30).unwrap();
    let log = p.actions().unwrap().clone();
    let mut q = pane(Preset::Fig8);
    let done = Replay::run(log).unwrap();
    q.finish_replay(done);
    assert_eq!(q.simulation().params().curve, Curve::Windshield);
    assert_eq!(q.simulation().snapshot(), p.simulation().snapshot());
}
