//! The app layer (`rainpane::app`), natively: what the page and the still
//! renderer share.

use rainpane::app::params::{apply, values, PaneSettings, ParamError, Value};
use rainpane::app::state::{self, StateError, STATE_MAGIC};
use rainpane::app::{finger, pane, view_for, Background, ViewMode};
use rainpane::optics::{RayRule, View};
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
        "angle must be a number, not string"
    );
    assert_eq!(
        e("rainRate", n(f64::NAN)),
        "rainRate = NaN is invalid: expected a finite number"
    );
    assert_eq!(e("join", n(1.0)), "join must be true or false, not number");
    assert_eq!(e("colour", n(1.0)), "unknown parameter \"colour\"");
    assert_eq!(
        e("windSpeed", n(501.0)),
        "windSpeed = 501 is invalid: expected km/h in 0..=500"
    );
    assert_eq!(e("wiperBlades", n(3.0)), "wiperBlades = 3 is invalid: expected 1 or 2");
    assert!(e("w1", Value::List(vec![n(1.0)])).contains("three numbers"));
    assert!(e("w1", Value::Other("undefined".into())).contains("array"));
    assert!(e("aperture", n(-1.0)).starts_with("aperture = -1 is invalid"));
    assert!(e("rule", Value::Text("fast".into())).contains("\"paper\" or \"blend\""));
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

#[test]
fn every_value_read_goes_back_as_it_came() {
    let mut p = Preset::Fig12.build(1).params().clone();
    p.wind_kmh = 80.0;
    p.roll_deg = -20.0;
    let mut back = Params::paper_table1();
    let mut s = PaneSettings::default();
    for (k, v) in values(&p) {
        apply(k, &v, &mut back, &mut s).unwrap_or_else(|e| panic!("{k}: {e}"));
    }
    assert_eq!(back, p);
    assert_eq!(s, PaneSettings::default(), "values() holds only the simulation's");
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
