//! The browser glue: the only module that touches wasm-bindgen, web-sys and
//! js-sys. Big state lives in Rust behind an opaque handle; calls return small
//! results; JavaScript owns the animation loop (the Rust and WebAssembly
//! book's Game of Life pattern).
//!
//! Every value from JavaScript is checked: NaN, infinities, out-of-range
//! numbers and unknown names are refused with a thrown `Error` whose message
//! names the value, and the simulation is left as it was.

use wasm_bindgen::prelude::*;

mod app;
mod gpu;
mod js_values;
mod log;

pub use app::RainApp;

/// `createApp` from Rust, for the browser tests.
pub async fn create_app_for_tests(
    canvas: web_sys::HtmlCanvasElement,
    backend: &str,
    preset: &str,
    scene: &str,
) -> Result<RainApp, String> {
    let o = js_sys::Object::new();
    set(&o, "backend", &backend.into());
    set(&o, "preset", &preset.into());
    set(&o, "scene", &scene.into());
    app::create_app(canvas, o.into())
        .await
        .map_err(|e| format!("{:?}", JsValue::from(e)))
}

#[wasm_bindgen(start)]
fn start() {
    console_error_panic_hook::set_once();
}

pub(crate) fn finite(name: &str, v: f64, lo: f64, hi: f64) -> Result<f64, JsError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(JsError::new(&format!(
            "{name} = {v} is invalid: expected a finite number in {lo}..={hi}"
        )))
    }
}

pub(crate) fn seed_of(seed: f64) -> Result<u64, JsError> {
    if seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= 9_007_199_254_740_991.0 {
        Ok(seed as u64)
    } else {
        Err(JsError::new(&format!(
            "seed = {seed} is invalid: expected a whole number >= 0"
        )))
    }
}

pub(crate) fn set(o: &js_sys::Object, k: &str, v: &JsValue) {
    // Reflect::set only fails on frozen objects or proxies; ours is neither.
    let _ = js_sys::Reflect::set(o, &k.into(), v);
}

/// Benchmark of the simulation step in wasm (for `cargo xtask bench`):
/// `case` is `"heavy"` (1024² heavy rain) or `"same"` (the same water on an
/// `n × n` lattice). Returns `{ medianMs, p95Ms, meanMs, running, wet, steps }`
/// over `steps` timed steps.
#[wasm_bindgen(js_name = benchSimStep)]
pub fn bench_sim_step(case: &str, n: u32, steps: u32) -> Result<js_sys::Object, JsError> {
    use crate::sim::scenarios;
    let perf = web_sys::window()
        .and_then(|w| w.performance())
        .ok_or_else(|| JsError::new("no performance clock"))?;
    // Timed in batches of ten: the page's clock ticks in 0.1 ms, about a
    // step's length, so single steps would read as whole ticks.
    const BATCH: usize = 10;
    let steps = (steps.clamp(10, 100_000) as usize).div_ceil(BATCH) * BATCH;
    let mut t = Vec::with_capacity(steps / BATCH);
    let (mut running, mut wet) = (0usize, 0usize);
    let mut timed = |step: &mut dyn FnMut() -> Result<(usize, usize), JsError>| -> Result<(), JsError> {
        for _ in 0..steps / BATCH {
            let t0 = perf.now();
            let mut counts = Vec::with_capacity(BATCH);
            for _ in 0..BATCH {
                counts.push(step()?);
            }
            t.push((perf.now() - t0) / BATCH as f64);
            for (r, w) in counts {
                running += r;
                wet += w;
            }
        }
        Ok(())
    };
    match case {
        "heavy" => {
            let mut sim = scenarios::heavy_rain_1024().map_err(|e| JsError::new(&e.to_string()))?;
            timed(&mut || {
                sim.step(1.0 / 60.0).map_err(|e| JsError::new(&e.to_string()))?;
                Ok((sim.running_count(), sim.wet_count()))
            })?;
        }
        "same" => {
            let mut s = scenarios::SameWater::new(n as usize).map_err(|e| JsError::new(&e.to_string()))?;
            timed(&mut || {
                s.step();
                Ok((s.sim.running_count(), s.sim.wet_count()))
            })?;
        }
        other => return Err(JsError::new(&format!("unknown case {other:?}"))),
    }
    let mean = t.iter().sum::<f64>() / t.len() as f64;
    t.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let q = |p: f64| t[((t.len() - 1) as f64 * p).round() as usize];
    let o = js_sys::Object::new();
    set(&o, "medianMs", &q(0.5).into());
    set(&o, "p95Ms", &q(0.95).into());
    set(&o, "meanMs", &mean.into());
    set(&o, "running", &((running / steps) as f64).into());
    set(&o, "wet", &((wet / steps) as f64).into());
    set(&o, "steps", &(steps as f64).into());
    Ok(o)
}
