//! Repeatable loads for the benchmarks (native and in wasm): the same water
//! on lattices of any size, so the cost of a step can be compared across
//! lattice sizes. Seeded, no clocks.

use super::{Params, Rng, SimError, Simulation};

/// Rain and scattered water fed into the top-left 512 × 400 region of an
/// `n × n` lattice (n ≥ 512) by the scenario's own generator, the same on
/// every lattice: 30,000 drops in advance, then 40 a step.
#[derive(Clone)]
pub struct SameWater {
    pub sim: Simulation,
    rng: Rng,
    w_cm: f32,
    h_cm: f32,
}

impl SameWater {
    pub fn new(n: usize) -> Result<SameWater, SimError> {
        let p = Params {
            rain_rate: 0.0,
            ..Params::windowpane_rain()
        };
        let pitch = p.pitch_cm;
        let mut sim = Simulation::new(n.max(512), n.max(400), p, 77)?;
        let mut rng = Rng::new(5);
        let (w_cm, h_cm) = (512.0 * pitch, 400.0 * pitch);
        for _ in 0..30_000 {
            let (x, y) = (rng.next_f64() as f32 * w_cm, rng.next_f64() as f32 * h_cm);
            sim.drop_rain_at(x, y, rng.log_uniform(0.002, 0.12) as f32)?;
        }
        let mut s = SameWater { sim, rng, w_cm, h_cm };
        for _ in 0..60 {
            s.step();
        }
        Ok(s)
    }

    /// Feeds this step's drops and advances 1/60 s.
    pub fn step(&mut self) {
        for _ in 0..40 {
            let (x, y) = (
                self.rng.next_f64() as f32 * self.w_cm,
                self.rng.next_f64() as f32 * self.h_cm,
            );
            let m = self.rng.log_uniform(0.002, 0.04) as f32;
            self.sim.drop_rain_at(x, y, m).expect("inside the pane");
        }
        self.sim.step(1.0 / 60.0).expect("a valid dt");
    }
}

/// Heavy rain on 1024²: 1,500 drops/s/m² and 40,000 drops scattered in
/// advance, warmed up until at least 1,000 droplets run and 50,000 points
/// are wet (at most two simulated minutes).
pub fn heavy_rain_1024() -> Result<Simulation, SimError> {
    let p = Params {
        rain_rate: 1500.0,
        ..Params::windowpane_rain()
    };
    let mut sim = Simulation::new(1024, 1024, p, 2024)?;
    sim.scatter(40_000, 0.002, 0.05)?;
    let mut warm = 0;
    while (sim.running_count() < 1000 || sim.wet_count() < 50_000) && warm < 60 * 120 {
        sim.step(1.0 / 60.0)?;
        warm += 1;
    }
    Ok(sim)
}
