//! Curved glass through the pane's calls: the parameters in the page's
//! names, bad shapes refused whole, and a run on curved glass replayed.

use rainpane::pane::param_values::Value;
use rainpane::pane::replay::Replay;
use rainpane::pane::{Background, RainPane};
use rainpane::sim::{Curve, CurveAxis, Preset};

fn pane(preset: Preset) -> RainPane {
    let mut p = RainPane::new(preset, 3, Background::Test).unwrap();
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
    for bad in [
        // 51 cm across cannot bend round a 10 cm radius.
        pairs(&[
            ("angle", num(60.0)),
            ("curve", text("cylinder")),
            ("curveRadius", num(10.0)),
        ]),
        pairs(&[("curve", text("cylinder")), ("curveRadius", num(f64::NAN))]),
        pairs(&[("curve", text("bent"))]),
        // A new preset and a shape it cannot take: neither.
        pairs(&[
            ("preset", text("fig12")),
            ("curve", text("windshield")),
            ("crownRadius", num(3.0)),
        ]),
    ] {
        let e = p.set_params(bad.clone()).unwrap_err();
        let named = ["curve_radius_cm", "curveRadius", "curve", "crown_radius_cm"];
        assert!(named.iter().any(|n| e.0.contains(n)), "{bad:?}: {}", e.0);
        assert_eq!(p.params(), before, "{bad:?} changed the parameters");
        assert_eq!(p.simulation().snapshot(), water, "{bad:?} changed the water");
    }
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
