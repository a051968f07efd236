//! wasm-bindgen-test in headless Chromium and Firefox: the simulation and
//! its exported handle running in a real browser, in each wasm build (one
//! backend to a build: `cargo xtask test` runs them against both).
#![cfg(target_arch = "wasm32")]

use rainpane::sim::{Params, Preset, Simulation};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// The backend of the build under test.
const BACKEND: &str = if cfg!(feature = "webgl") { "webgl2" } else { "webgpu" };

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
    let err = sim.ledger_imbalance();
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

// ----- the app on a canvas, per backend ------------------------------------------

use rainpane::web::{create_app_for_tests, RainApp};
use wasm_bindgen::JsCast;

fn canvas(w: u32, h: u32) -> web_sys::HtmlCanvasElement {
    let doc = web_sys::window().unwrap().document().unwrap();
    let c: web_sys::HtmlCanvasElement = doc.create_element("canvas").unwrap().dyn_into().unwrap();
    c.set_width(w);
    c.set_height(h);
    doc.body().unwrap().append_child(&c).unwrap();
    c
}

/// The canvas's pixels, read in the same task as the frame was drawn.
fn read_canvas(src: &web_sys::HtmlCanvasElement) -> Vec<u8> {
    let (w, h) = (src.width(), src.height());
    let doc = web_sys::window().unwrap().document().unwrap();
    let c: web_sys::HtmlCanvasElement = doc.create_element("canvas").unwrap().dyn_into().unwrap();
    c.set_width(w);
    c.set_height(h);
    let ctx: web_sys::CanvasRenderingContext2d = c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    ctx.draw_image_with_html_canvas_element(src, 0.0, 0.0).unwrap();
    ctx.get_image_data(0.0, 0.0, w as f64, h as f64).unwrap().data().0
}

async fn app_matches_reference(backend: &str) -> RainApp {
    app_on_glass_matches_reference(backend, "fig11", "paper", 600.0).await
}

/// `preset` on `coating`'s glass after `steps` steps, against the CPU
/// reference.
async fn app_on_glass_matches_reference(backend: &str, preset: &str, coating: &str, steps: f64) -> RainApp {
    let (w, h) = (256u32, 198u32);
    let c = canvas(w, h);
    let mut app = create_app_for_tests(c, backend, preset, "test")
        .await
        .unwrap_or_else(|e| panic!("{backend}: {e}"));
    assert_eq!(app.backend(), backend);
    let o = js_sys::Object::new();
    js_sys::Reflect::set(&o, &"coating".into(), &coating.into()).unwrap();
    app.set_params(o.into()).map_err(|_| "coating").unwrap();
    app.resize(w as f64, h as f64).map_err(|_| "resize").unwrap();
    // Let the preset's water run a while, then stop it for the comparison.
    app.step(steps).map_err(|_| "step").unwrap();
    app.pause();
    assert!(app.simulation().wet_count() >= 200);
    for _ in 0..3 {
        assert!(
            app.frame(1.0 / 60.0).map_err(|_| "frame").unwrap(),
            "{backend}: the device is alive"
        );
    }
    let got = read_canvas(&app.canvas());
    let want = rainpane::optics::render_reference(app.simulation(), &app.view(), app.cuboid(), w, h);
    let (mut sum, mut n, mut hist) = (0u64, 0u64, [0u64; 256]);
    for (g, r) in got.chunks(4).zip(want.as_raw().chunks(4)) {
        for k in 0..3 {
            let d = (g[k] as i32 - r[k] as i32).unsigned_abs() as usize;
            sum += d as u64;
            n += 1;
            hist[d] += 1;
        }
    }
    let mean = sum as f64 / n as f64;
    let mut acc = 0;
    let p99 = hist.iter().position(|&c| {
        acc += c;
        acc as f64 >= 0.99 * n as f64
    });
    web_sys::console::log_1(&format!("{backend}: mean {mean:.3}/255, p99 {p99:?}/255").into());
    assert!(mean <= 2.0, "{backend}: mean difference {mean}");
    assert!(p99.unwrap() <= 16, "{backend}: p99 {p99:?}");
    app
}

#[cfg(feature = "webgl")]
#[wasm_bindgen_test]
async fn webgl2_app_renders_what_the_reference_renders() {
    let app = app_matches_reference("webgl2").await;
    let s = app.stats();
    let backend = js_sys::Reflect::get(&s, &"backend".into())
        .unwrap()
        .as_string()
        .unwrap();
    assert_eq!(backend, "webgl2");
}

/// Whether the engine has WebGPU (feature detection, not the user agent).
fn engine_has_webgpu() -> bool {
    let navigator = js_sys::Reflect::get(&js_sys::global(), &"navigator".into()).unwrap();
    !js_sys::Reflect::get(&navigator, &"gpu".into()).unwrap().is_undefined()
}

/// Beads past 90° (a superhydrophobic coating, θ = 160°: each bead more
/// than half a sphere, seen out to its equator) on the build's backend
/// (WebGPU where the engine has it).
#[wasm_bindgen_test]
async fn beads_past_90_degrees_render_what_the_reference_renders() {
    if BACKEND == "webgpu" && !engine_has_webgpu() {
        return;
    }
    // Fig. 10's water scattered in advance, a step in: on this glass it all
    // runs at once, and is soon gone.
    app_on_glass_matches_reference(BACKEND, "fig10", "superhydrophobic", 1.0).await;
}

/// The car: a windshield curved both ways, its water running under the
/// wipers and a head wind, the car's body round it, on the build's backend.
#[wasm_bindgen_test]
async fn a_curved_windshield_renders_what_the_reference_renders() {
    if BACKEND == "webgpu" && !engine_has_webgpu() {
        return;
    }
    let app = app_on_glass_matches_reference(BACKEND, "car", "paper", 240.0).await;
    assert!(app.simulation().params().curve == rainpane::sim::Curve::Windshield);
}

/// Where the engine has WebGPU: the WebGPU app against the reference;
/// where it has none, asking for WebGPU is refused in words.
#[cfg(feature = "webgpu")]
#[wasm_bindgen_test]
async fn webgpu_app_renders_what_the_reference_renders() {
    if engine_has_webgpu() {
        app_matches_reference("webgpu").await;
        return;
    }
    let e = match create_app_for_tests(canvas(64, 48), "webgpu", "fig11", "test").await {
        Ok(_) => panic!("WebGPU was asked for where navigator.gpu is missing, and an app started"),
        Err(e) => e,
    };
    assert!(e.contains("WebGPU"), "the refusal names WebGPU: {e}");
    web_sys::console::log_1(&format!("no WebGPU in this engine: {e}").into());
}

/// The WebGL2 build carries no WebGPU: asked for it, it says so by name,
/// and the same canvas still takes WebGL2 (it never touched it).
#[cfg(not(feature = "webgpu"))]
#[wasm_bindgen_test]
async fn the_webgl2_build_refuses_webgpu_by_name() {
    let c = canvas(64, 48);
    let e = match create_app_for_tests(c.clone(), "webgpu", "fig11", "test").await {
        Ok(_) => panic!("the WebGL2 build started an app on WebGPU"),
        Err(e) => e,
    };
    assert!(e.contains("no WebGPU"), "the refusal names WebGPU: {e}");
    let app = create_app_for_tests(c, "auto", "fig11", "test").await.unwrap();
    assert_eq!(app.backend(), "webgl2");
}

#[wasm_bindgen_test]
async fn app_refuses_bad_values_and_keeps_going() {
    let c = canvas(64, 48);
    let mut app = create_app_for_tests(c, BACKEND, "rain", "day").await.unwrap();
    let before = app.simulation().params().clone();
    let bad = |k: &str, v: wasm_bindgen::JsValue| {
        let o = js_sys::Object::new();
        js_sys::Reflect::set(&o, &k.into(), &v).unwrap();
        o.into()
    };
    assert!(app.set_params(bad("angle", f64::NAN.into())).is_err());
    assert!(app.set_params(bad("angle", "35".into())).is_err());
    assert!(app.set_params(bad("rainRate", (-1.0).into())).is_err());
    assert!(app.set_params(bad("nonsense", 1.0.into())).is_err());
    assert!(app.set_params(bad("view", "sideways".into())).is_err());
    assert!(app.step(f64::INFINITY).is_err());
    assert!(app.frame(f64::NAN).is_err());
    assert!(app.load_face("front", b"not an image").is_err());
    assert!(app.set_face("sideways", 1, 1, vec![0; 4]).is_err());
    assert!(app.set_face("front", 2, 2, vec![0; 4]).is_err());
    assert_eq!(app.simulation().params(), &before, "refusals changed nothing");
    assert!(app.frame(1.0 / 60.0).map_err(|_| "frame").unwrap());
    app.set_params(bad("angle", 35.0.into())).map_err(|_| "angle").unwrap();
    assert_eq!(app.simulation().params().angle_deg, 35.0);
}

#[wasm_bindgen_test]
async fn stats_and_params_are_what_the_types_say() {
    use rainpane::pane::param_table::{Scope, TABLE};
    use rainpane::pane::spec::STATS;
    let c = canvas(64, 48);
    let mut app = create_app_for_tests(c, BACKEND, "rain", "day").await.unwrap();
    assert!(app.frame(1.0 / 60.0).map_err(|_| "frame").unwrap());
    let keys = |o: &js_sys::Object| -> Vec<String> {
        js_sys::Object::keys(o).iter().map(|k| k.as_string().unwrap()).collect()
    };
    // Every field stats() gives is declared, and every declared one is there
    // (but those present only sometimes).
    let stats = keys(&app.stats());
    let declared: Vec<&str> = STATS.iter().map(|s| s.name).collect();
    for k in &stats {
        assert!(
            declared.contains(&k.as_str()),
            "stats().{k} is not in pane::stats::STATS"
        );
    }
    for s in STATS.iter().filter(|s| !s.optional) {
        assert!(stats.iter().any(|k| k == s.name), "stats() has no {}", s.name);
    }
    // params() holds the table's setParams keys, and takes itself back unchanged.
    let params = app.params();
    let mut names = keys(&params);
    names.sort();
    let mut table: Vec<String> = TABLE
        .iter()
        .filter(|s| s.scope == Scope::Params)
        .map(|s| s.name.into())
        .collect();
    table.sort();
    assert_eq!(names, table);
    let (time, snapshot) = (app.simulation().time(), app.simulation().snapshot());
    let logged = |app: &RainApp| {
        let log = app.actions().map_err(|_| "actions").unwrap();
        js_sys::Array::from(&js_sys::Reflect::get(&log, &"actions".into()).unwrap()).length()
    };
    let before = logged(&app);
    app.set_params(params.into()).map_err(|_| "round trip").unwrap();
    assert_eq!(app.simulation().snapshot(), snapshot, "the same water");
    assert_eq!(app.simulation().time(), time);
    // A call that changed nothing is no action in the run's log; one that did is.
    assert_eq!(logged(&app), before, "setParams(params()) was logged");
    let o = js_sys::Object::new();
    js_sys::Reflect::set(&o, &"angle".into(), &40.0.into()).unwrap();
    app.set_params(o.into()).map_err(|_| "angle").unwrap();
    assert_eq!(logged(&app), before + 1, "a change is logged");
}
