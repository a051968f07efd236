//! The pane layer (`rainpane::pane`), natively: what the page and the still
//! renderer share.

use rainpane::optics::{RayRule, View};
use rainpane::pane::param_table::{Kind, Scope, TABLE};
use rainpane::pane::param_values::{apply, nearest, values, PaneSettings, PaneState, ParamError, Value};
use rainpane::pane::state::{self, StateError, STATE_MAGIC};
use rainpane::pane::{finger, preset_view as pane, view_for, Background, ViewMode};
use rainpane::sim::{Params, Preset};

mod common;
use common::run;

#[test]
fn a_saved_state_comes_back_whole_with_its_preset() {
    let mut sim = Preset::Fig9.build(4);
    run(&mut sim, 3.0);
    let bytes = state::save(Preset::Fig9, &sim);
    assert!(bytes.starts_with(STATE_MAGIC));
    let (preset, back) = state::load(&bytes).unwrap();
    assert_eq!(preset, Preset::Fig9);
    assert_eq!(back.snapshot(), sim.snapshot());
    assert_eq!(back.time(), sim.time());
}

#[test]
fn bytes_that_are_not_a_state_are_refused_by_name() {
    let sim = Preset::Fig8.build(1);
    let good = state::save(Preset::Fig8, &sim);
    assert_eq!(state::load(b"PNG....").unwrap_err(), StateError::NotAState);
    // Cut anywhere in the header: cut short; in the snapshot: the snapshot's reason.
    for n in STATE_MAGIC.len()..STATE_MAGIC.len() + 1 + "fig8".len() {
        assert_eq!(state::load(&good[..n]).unwrap_err(), StateError::CutShort, "cut at {n}");
    }
    let cut = state::load(&good[..good.len() - 3]).unwrap_err();
    assert!(matches!(cut, StateError::Snapshot(_)), "{cut:?}");
    let mut renamed = good.clone();
    renamed[STATE_MAGIC.len() + 1] = b'x';
    assert_eq!(state::load(&renamed).unwrap_err(), StateError::UnknownPreset);
    assert_eq!(
        StateError::NotAState.to_string(),
        "these bytes are not a saved rainpane state"
    );
}

#[test]
fn each_preset_has_the_pages_view() {
    assert_eq!(view_for(Preset::Fig12), View::windshield());
    for p in [Preset::Fig8, Preset::Fig9, Preset::Fig10, Preset::Fig11] {
        assert_eq!(view_for(p), View::windowpane(), "{p:?}");
    }
    let rain = view_for(Preset::Rain);
    assert_eq!(rain.camera.aperture_cm, pane::RAIN_APERTURE_CM);
    // Focused on the glass: the drops sharp.
    assert_eq!(rain.camera.focus_cm, rain.camera.eye.length());
}

#[test]
fn the_background_is_made_again_only_where_the_eye_changes() {
    use Background::*;
    assert!(Day.again_for(Preset::Fig11, Preset::Fig12), "a driver's eye is lower");
    assert!(!Night.again_for(Preset::Fig8, Preset::Rain), "the same window");
    assert!(
        Photo.again_for(Preset::Rain, Preset::Fig12),
        "a photo is projected from the eye"
    );
    assert!(!Photo.again_for(Preset::Fig8, Preset::Fig9));
    for b in [Test, Photos, Panorama, Video] {
        assert!(!b.again_for(Preset::Fig8, Preset::Fig12), "{b:?}");
    }
    assert_eq!(
        Day.street(Preset::Fig12).unwrap().eye_height_cm,
        pane::eye_height(Preset::Fig12)
    );
    assert!(Test.street(Preset::Fig8).is_none());
    // A page may name the built-in ones, a panorama and a photo; not the others.
    for b in Background::ALL {
        let named = Background::from_name(b.name());
        assert_eq!(named.is_some(), !matches!(b, Photos | Video), "{b:?}");
    }
}

#[test]
fn a_reset_starts_the_preset_again_and_keeps_the_parameters() {
    let mut sim = Preset::Rain.build(1);
    let p = Params {
        angle_deg: 35.0,
        rain_rate: 900.0,
        ..sim.params().clone()
    };
    sim.set_params(p.clone()).unwrap();
    run(&mut sim, 2.0);
    let again = pane::reset(Preset::Rain, 5, sim.params().clone()).unwrap();
    assert_eq!(again.params(), &p);
    assert_eq!(again.time(), 0.0);
    assert_ne!(again.snapshot(), sim.snapshot());
    let bad = Params {
        angle_deg: f32::NAN,
        ..p
    };
    assert!(pane::reset(Preset::Rain, 5, bad).is_err());
}

fn set(key: &str, v: Value) -> Result<(Params, PaneSettings), ParamError> {
    let mut p = Params::paper_table1();
    let mut s = PaneSettings::default();
    apply(key, &v, &mut p, &mut s)?;
    Ok((p, s))
}

#[test]
fn parameters_are_checked_by_their_page_names() {
    let n = Value::Number;
    assert_eq!(set("angle", n(35.0)).unwrap().0.angle_deg, 35.0);
    let e = |k: &str, v: Value| set(k, v).unwrap_err().to_string();
    assert_eq!(
        e("angle", Value::Text("35".into())),
        "angle must be a number (degrees in 0..=90), not string"
    );
    assert_eq!(
        e("angle", n(120.0)),
        "angle = 120 is invalid: expected degrees in 0..=90"
    );
    assert_eq!(e("mcs", n(0.0)), "mcs = 0 is invalid: expected g above 0, up to 1000");
    assert_eq!(
        e("rainRate", n(f64::NAN)),
        "rainRate = NaN is invalid: expected a finite number"
    );
    assert_eq!(e("join", n(1.0)), "join must be true or false, not number");
    assert_eq!(e("colour", n(1.0)), "unknown parameter \"colour\"");
    assert_eq!(
        e("angel", n(1.0)),
        "unknown parameter \"angel\" (did you mean \"angle\"?)"
    );
    assert_eq!(
        e("rainrate", n(1.0)),
        "unknown parameter \"rainrate\" (did you mean \"rainRate\"?)"
    );
    assert_eq!(nearest("windspeeed"), Some("windSpeed"));
    assert_eq!(
        e("seed", n(1.0)),
        "unknown parameter \"seed\"",
        "the element's, not setParams'"
    );
    assert_eq!(
        e("windSpeed", n(501.0)),
        "windSpeed = 501 is invalid: expected km/h in 0..=500"
    );
    assert_eq!(
        e("wiperBlades", n(3.0)),
        "wiperBlades = 3 is invalid: expected a whole number in 1..=2"
    );
    assert_eq!(
        e("wiper", n(3.0)),
        "wiper must be a string (one of \"off\", \"intermittent\", \"low\", \"high\"), not number"
    );
    assert!(e("w1", Value::List(vec![n(1.0)])).contains("three numbers"));
    assert!(e("w1", Value::Other("undefined".into())).contains("array"));
    assert!(e("aperture", n(-1.0)).starts_with("aperture = -1 is invalid"));
    assert_eq!(
        e("rule", Value::Text("fast".into())),
        "rule \"fast\": expected one of \"paper\", \"blend\""
    );
    let (_, s) = set("rule", Value::Text("blend".into())).unwrap();
    assert_eq!(s.rule, Some(RayRule::FresnelBlend));
    let (_, s) = set("view", Value::Text("mass".into())).unwrap();
    assert_eq!(s.mode, Some(ViewMode::Mass));
    for m in ViewMode::ALL {
        assert_eq!(ViewMode::from_name(m.name()), Some(m));
    }
    for r in RayRule::ALL {
        assert_eq!(RayRule::from_name(r.name()), Some(r));
    }
}

fn pane_state() -> PaneState<'static> {
    PaneState {
        preset: Preset::Fig12,
        rule: RayRule::FresnelBlend,
        mode: ViewMode::Affinity,
        scene: "night",
        transparent: true,
        antialias: false,
        aperture: 0.4,
        focus: 80.0,
    }
}

#[test]
fn every_value_read_goes_back_as_it_came() {
    let mut p = Preset::Fig12.build(1).params().clone();
    p.wind_kmh = 80.0;
    p.roll_deg = -20.0;
    let mut back = Params::paper_table1();
    let mut s = PaneSettings::default();
    let read = values(&p, &pane_state());
    for (k, v) in &read {
        apply(k, v, &mut back, &mut s).unwrap_or_else(|e| panic!("{k}: {e}"));
    }
    assert_eq!(back, p);
    assert_eq!(s.preset, Some(Preset::Fig12));
    assert_eq!(s.rule, Some(RayRule::FresnelBlend));
    assert_eq!(s.mode, Some(ViewMode::Affinity));
    assert_eq!(s.scene.as_deref(), Some("night"));
    assert_eq!(
        (s.transparent, s.aperture, s.focus),
        (Some(true), Some(0.4), Some(80.0))
    );
    // Every parameter of the table is read, once, in its order.
    let names: Vec<_> = read.iter().map(|(k, _)| *k).collect();
    let table: Vec<_> = TABLE
        .iter()
        .filter(|s| s.scope == Scope::Params)
        .map(|s| s.name)
        .collect();
    assert_eq!(names, table);
}

#[test]
fn the_tables_ranges_are_the_simulations() {
    // Each number's range, end to end, passes the simulation's own checks
    // (where no other parameter constrains it), and a step beyond is refused.
    let lens_and_pane = ["aperture", "focus"];
    for s in TABLE.iter().filter(|s| s.scope == Scope::Params) {
        let Kind::Number {
            min, max, above_min, ..
        } = s.kind
        else {
            continue;
        };
        let lo = if above_min { min + 1e-6 * max.max(1.0) } else { min };
        for x in [lo, max] {
            let mut p = Params::paper_table1();
            let mut settings = PaneSettings::default();
            apply(s.name, &Value::Number(x), &mut p, &mut settings).unwrap_or_else(|e| panic!("{}: {e}", s.name));
            if let Err(e) = p.validate() {
                let msg = e.to_string();
                assert!(
                    msg.contains("must") || msg.contains("up to the wiper"),
                    "{} = {x}: {msg}",
                    s.name
                );
            }
        }
        for x in [min - 1.0, max * 1.5 + 1.0] {
            let mut p = Params::paper_table1();
            let r = apply(s.name, &Value::Number(x), &mut p, &mut PaneSettings::default());
            assert!(r.is_err(), "{} = {x} let through", s.name);
        }
        if !lens_and_pane.contains(&s.name) {
            assert!(
                s.control.map_or(true, |c| c.min >= min && c.max <= max),
                "{}: the control's range",
                s.name
            );
        }
    }
}

#[test]
fn a_finger_wipes_where_its_pixel_sees_the_pane() {
    let sim = Preset::Rain.build(1);
    let view = view_for(Preset::Rain).fitted(&sim, 800.0 / 500.0);
    let size = (800, 500);
    let s = finger::stroke(&sim, &view, size, (400.0, 250.0), None, None).unwrap();
    assert_eq!(s.radius_cm, finger::FINGER_RADIUS_CM);
    assert_eq!(s.from, s.to, "a touch, not a drag");
    let wide = finger::stroke(&sim, &view, size, (400.0, 250.0), Some(40.0), Some((300.0, 250.0))).unwrap();
    let narrow = finger::stroke(&sim, &view, size, (400.0, 250.0), Some(10.0), None).unwrap();
    assert!(wide.radius_cm > 3.0 * narrow.radius_cm, "{wide:?} {narrow:?}");
    assert!(wide.from.0 < wide.to.0, "the drag came from the left");
    assert!(finger::stroke(&sim, &view, size, (-5000.0, 250.0), None, None).is_none());
}

#[test]
fn every_parameter_has_its_place_and_only_those() {
    use rainpane::pane::param_table::Place;
    for s in TABLE {
        let element = matches!(s.place, Place::Element(_));
        assert_eq!(
            element,
            s.scope == Scope::Element,
            "{}: {:?} for {:?}",
            s.name,
            s.place,
            s.scope
        );
    }
    // Writing a number through its place and reading it back names the same field.
    let mut p = Params::paper_table1();
    for s in TABLE {
        if let Place::Number(at) = s.place {
            *at(&mut p) = 0.5;
            let read = values(&p, &pane_state())
                .into_iter()
                .find(|(k, _)| *k == s.name)
                .unwrap()
                .1;
            assert_eq!(read, Value::Number(0.5), "{}", s.name);
        }
    }
}
