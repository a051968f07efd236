//! wasm-bindgen-test in headless Chromium: the simulation and its exported
//! handle running in a real browser.
#![cfg(target_arch = "wasm32")]

use rainpane::sim::{Params, Preset, Simulation};
use rainpane::web::RainSim;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn runs_in_a_browser_page() {
    let window = web_sys::window().expect("a browser window");
    assert!(window.document().is_some());
}

#[wasm_bindgen_test]
fn simulation_runs_in_wasm_with_the_ledger_intact() {
    let mut sim = Preset::Fig9.build(1);
    for _ in 0..600 {
        sim.step(1.0 / 60.0).unwrap();
    }
    assert!(sim.wet_count() > 50, "streams formed: {} wet", sim.wet_count());
    assert!(sim.fed_mass() > 5.0);
    let err = sim.fed_mass() - sim.total_mass() - sim.drained_mass() - sim.evaporated_mass();
    assert!(err.abs() < 1e-9 * sim.fed_mass());
}

#[wasm_bindgen_test]
fn wasm_and_native_rules_agree_on_a_simple_case() {
    // A 5 g droplet on clean glass: v = a_d t exactly as natively (eq. 5).
    let p = Params {
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    let mut sim = Simulation::new(1, 400, p, 1).unwrap();
    sim.add_water(0, 0, 5.0).unwrap();
    for _ in 0..60 {
        sim.step(1.0 / 60.0).unwrap();
    }
    let d = sim.droplets().find(|d| d.velocity > 0.0).unwrap();
    assert!((d.velocity - 4.0).abs() < 1e-3);
}

#[wasm_bindgen_test]
fn exported_handle_steps_and_refuses_bad_values() {
    let mut h = RainSim::new("rain", 3.0).map_err(|_| "new").unwrap();
    for _ in 0..30 {
        h.step(1.0 / 60.0).map_err(|_| "step").unwrap();
    }
    let before = h.simulation().total_mass();
    assert!(h.set_angle(f64::NAN).is_err());
    assert!(h.set_angle(120.0).is_err());
    assert!(h.set_rain_rate(-1.0).is_err());
    assert!(h.set_rain_rate(f64::INFINITY).is_err());
    assert!(h.step(f64::NAN).is_err());
    assert!(h.step(-1.0).is_err());
    assert!(h.add_droplet(1e9, 2.0, 0.1).is_err());
    assert!(h.add_droplet(2.0, 2.0, f64::NAN).is_err());
    assert!(RainSim::new("no-such-figure", 1.0).is_err());
    assert!(RainSim::new("fig8", 1.5).is_err());
    assert_eq!(h.simulation().total_mass(), before, "refusals changed nothing");
    assert_eq!(h.angle(), 90.0);
    h.set_angle(35.0).map_err(|_| "angle").unwrap();
    assert_eq!(h.angle(), 35.0);
    let px = h.pixels(false);
    assert_eq!(px.len(), h.width() * h.height() * 4);
    assert!(px.chunks(4).any(|p| p[0] > 0), "wet points drawn");
}
