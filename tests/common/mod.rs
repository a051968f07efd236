//! What the simulation's tests share: stepping for a while at the page's
//! frame time, and the mass ledger.
#![allow(dead_code)]

#[cfg(not(target_arch = "wasm32"))]
pub mod gpu;

use rainpane::sim::{Params, Preset, Simulation, WiperMode};

/// One step: the page's 60 frames a second.
pub const H: f32 = 1.0 / 60.0;

/// `seconds` of steps of `H`.
pub fn run(sim: &mut Simulation, seconds: f32) {
    for _ in 0..(seconds / H).round() as usize {
        sim.step(H).unwrap();
    }
}

/// The ledger's gap, g: what was fed less what is on the pane, drained
/// and evaporated (`Simulation::ledger_imbalance`), unsigned.
pub fn ledger_gap(sim: &Simulation) -> f64 {
    sim.ledger_imbalance().abs()
}

/// The gap as a share of what was fed (or in grams when nothing was).
pub fn ledger_error(sim: &Simulation) -> f64 {
    let fed = sim.fed_mass();
    if fed > 0.0 {
        ledger_gap(sim) / fed
    } else {
        ledger_gap(sim)
    }
}

/// Fig. 12 from `seed` with the wipers on high, after `seconds`.
pub fn wiping(seed: u64, seconds: f32) -> Simulation {
    let mut sim = Preset::Fig12.build(seed);
    let p = Params {
        wiper: WiperMode::High,
        ..sim.params().clone()
    };
    sim.set_params(p).unwrap();
    run(&mut sim, seconds);
    sim
}
