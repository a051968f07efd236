//! The bench's hook into the wasm build (`cargo xtask bench` turns on the
//! `bench` feature; the published build does not carry it).

use wasm_bindgen::prelude::*;

use super::set;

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
