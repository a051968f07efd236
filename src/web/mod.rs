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
mod params;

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

use crate::app::lattice_view;
use crate::sim::{Params, Preset, Simulation};

#[wasm_bindgen(start)]
fn start() {
    console_error_panic_hook::set_once();
}

fn js_err(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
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

/// The lattice simulation of §2 as seen from JavaScript.
#[wasm_bindgen]
pub struct RainSim {
    sim: Simulation,
    preset: Preset,
    pixels: Vec<u8>,
}

#[wasm_bindgen]
impl RainSim {
    /// A simulation set up as one of the paper's figures (`fig8` … `fig12`,
    /// `rain`), from a whole-number seed.
    #[wasm_bindgen(constructor)]
    pub fn new(preset: &str, seed: f64) -> Result<RainSim, JsError> {
        let p = Preset::from_name(preset).ok_or_else(|| {
            let names: Vec<_> = Preset::ALL.iter().map(|p| p.name()).collect();
            JsError::new(&format!(
                "unknown preset {preset:?}: expected one of {}",
                names.join(", ")
            ))
        })?;
        Ok(RainSim {
            sim: p.build(seed_of(seed)?),
            preset: p,
            pixels: Vec::new(),
        })
    }

    /// The presets as `[{name, title, seconds}]`.
    pub fn presets() -> js_sys::Array {
        Preset::ALL
            .iter()
            .map(|p| {
                let o = js_sys::Object::new();
                set(&o, "name", &p.name().into());
                set(&o, "title", &p.title().into());
                set(&o, "seconds", &p.showcase_seconds().into());
                JsValue::from(o)
            })
            .collect()
    }

    /// Starts the same preset again with another seed.
    pub fn reset(&mut self, seed: f64) -> Result<(), JsError> {
        let params = self.sim.params().clone();
        let mut sim = self.preset.build(seed_of(seed)?);
        // Keep what the user set live (angle, rain) across a reset.
        sim.set_params(params).map_err(js_err)?;
        self.sim = sim;
        Ok(())
    }

    /// Advances by `dt` seconds (clamped to one second, split in sub-steps).
    pub fn step(&mut self, dt: f64) -> Result<(), JsError> {
        finite("dt", dt, 0.0, f64::MAX)?;
        self.sim.step(dt as f32).map_err(js_err)
    }

    pub fn width(&self) -> usize {
        self.sim.width()
    }

    pub fn height(&self) -> usize {
        self.sim.height()
    }

    /// φ, degrees, 0..=90.
    #[wasm_bindgen(js_name = setAngle)]
    pub fn set_angle(&mut self, deg: f64) -> Result<(), JsError> {
        let deg = finite("angle", deg, 0.0, 90.0)?;
        self.update(|p| p.angle_deg = deg as f32)
    }

    #[wasm_bindgen(js_name = angle)]
    pub fn angle(&self) -> f64 {
        self.sim.params().angle_deg as f64
    }

    /// Rain, drops per second per square metre, 0..=100000.
    #[wasm_bindgen(js_name = setRainRate)]
    pub fn set_rain_rate(&mut self, rate: f64) -> Result<(), JsError> {
        let rate = finite("rain rate", rate, 0.0, 100_000.0)?;
        self.update(|p| p.rain_rate = rate as f32)
    }

    #[wasm_bindgen(js_name = rainRate)]
    pub fn rain_rate(&self) -> f64 {
        self.sim.params().rain_rate as f64
    }

    /// Puts a droplet of `mass` grams at lattice point `(i, j)` (a click).
    #[wasm_bindgen(js_name = addDroplet)]
    pub fn add_droplet(&mut self, i: f64, j: f64, mass: f64) -> Result<(), JsError> {
        let i = finite("i", i, 0.0, (self.sim.width() - 1) as f64)?;
        let j = finite("j", j, 0.0, (self.sim.height() - 1) as f64)?;
        let mass = finite("mass", mass, 1e-6, 1000.0)?;
        self.sim.add_water(i as usize, j as usize, mass as f32).map_err(js_err)
    }

    /// Renders the mass view (Figs. 8–10) or, with `affinity`, the affinity
    /// field, and returns RGBA bytes, width × height × 4.
    pub fn pixels(&mut self, affinity: bool) -> Vec<u8> {
        if affinity {
            lattice_view::affinity_rgba(&self.sim, &mut self.pixels);
        } else {
            lattice_view::mass_rgba(&self.sim, &mut self.pixels);
        }
        self.pixels.clone()
    }

    /// `{ running, wetPoints, totalMass, fedMass, drainedMass,
    /// evaporatedMass, steps, time, angle, rainRate }`.
    pub fn stats(&self) -> js_sys::Object {
        let s = &self.sim;
        let o = js_sys::Object::new();
        set(&o, "running", &(s.running_count() as f64).into());
        set(&o, "wetPoints", &(s.wet_count() as f64).into());
        set(&o, "totalMass", &s.total_mass().into());
        set(&o, "fedMass", &s.fed_mass().into());
        set(&o, "drainedMass", &s.drained_mass().into());
        set(&o, "evaporatedMass", &s.evaporated_mass().into());
        set(&o, "steps", &(s.steps() as f64).into());
        set(&o, "time", &s.time().into());
        set(&o, "angle", &(s.params().angle_deg as f64).into());
        set(&o, "rainRate", &(s.params().rain_rate as f64).into());
        o
    }
}

impl RainSim {
    fn update(&mut self, f: impl FnOnce(&mut Params)) -> Result<(), JsError> {
        let mut p = self.sim.params().clone();
        f(&mut p);
        self.sim.set_params(p).map_err(js_err)
    }

    /// The simulation, for Rust-side tests.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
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
