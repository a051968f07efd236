//! The pane's edges and its feeding (sources, rain, scattered water), and
//! the behaviours beyond the paper: raindrops joining droplets, coalescence,
//! evaporation.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::sim::*;

mod common;
use common::{run, H};

/// Table 1 on clean glass: f = 0.5 everywhere, so the path is predictable.
fn uniform(width: usize, height: usize) -> Simulation {
    let p = Params {
        affinity_mean: 0.5,
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    Simulation::new(width, height, p, 7).unwrap()
}

// ----- edges and feeding ---------------------------------------------------

#[test]
fn water_leaving_the_bottom_row_is_drained() {
    let mut sim = uniform(1, 10);
    sim.record_moves(true);
    sim.add_water(0, 0, 2.0).unwrap();
    run(&mut sim, 5.0);
    assert_eq!(sim.running_count(), 0);
    let last = sim.take_moves().into_iter().last().unwrap();
    assert_eq!(last.from, (0, 9));
    assert_eq!(last.to, None);
    assert!((sim.drained_mass() - last.moved).abs() < 1e-12);
    assert!((sim.total_mass() + sim.drained_mass() - 2.0).abs() < 1e-9);
}

#[test]
fn sources_feed_every_period() {
    let mut sim = uniform(20, 20);
    sim.add_source(3, 3, 0.01, 0.01, 1.0).unwrap();
    run(&mut sim, 3.5);
    // Fed at t = 0, 1, 2, 3.
    assert!((sim.fed_mass() - 0.04).abs() < 1e-6, "fed {}", sim.fed_mass());
    let mut sim2 = uniform(20, 20);
    sim2.add_source(3, 3, 0.02, 0.05, 0.5).unwrap();
    run(&mut sim2, 10.0);
    let fed = sim2.fed_mass();
    assert!((20.0 * 0.02..=20.0 * 0.05 + 0.05).contains(&fed), "fed {fed}");
}

#[test]
fn rain_lands_at_its_rate() {
    // 1000 drops/s/m² on a 40 × 40 cm pane for 10 s: 1600 expected.
    let p = Params {
        rain_rate: 1000.0,
        ..Params::paper_table1()
    };
    let mut sim = Simulation::new(200, 200, p, 11).unwrap();
    run(&mut sim, 10.0);
    let n = sim.raindrops() as f64;
    assert!((n - 1600.0).abs() < 5.0 * 1600f64.sqrt(), "{n} drops");
    let mean = sim.fed_mass() / n;
    // Log-uniform over [0.002, 0.04] g has mean (0.04 − 0.002)/ln 20 = 0.0127 g.
    assert!((mean - 0.0127).abs() < 0.002, "mean drop {mean} g");
}

#[test]
fn scatter_puts_random_water_in_advance() {
    let mut sim = uniform(100, 100);
    sim.scatter(500, 0.01, 0.2).unwrap();
    assert!(sim.wet_count() > 450 && sim.wet_count() <= 500);
    for d in sim.droplets() {
        assert!(d.mass >= 0.01 && d.mass <= 0.4);
    }
    assert_eq!(sim.running_count(), 0, "nothing runs before the first step");
    sim.step(H).unwrap();
    assert!(sim.running_count() > 0);
}

// ----- beyond the paper ----------------------------------------------------

#[test]
fn rain_landing_on_a_footprint_joins_the_droplet() {
    for join in [false, true] {
        let p = Params {
            join_on_landing: join,
            affinity_contrast: 0.0,
            ..Params::paper_table1()
        };
        let mut sim = Simulation::new(50, 50, p, 1).unwrap();
        sim.add_water(25, 25, 0.1).unwrap(); // footprint radius 0.46 cm = 2.3 points
        sim.drop_rain_at(26.5 * 0.2, 25.5 * 0.2, 0.005).unwrap(); // one point to the right
        assert_eq!(sim.wet_count(), if join { 1 } else { 2 });
        if join {
            assert!((sim.mass(25, 25) - 0.105).abs() < 1e-6);
        }
    }
}

#[test]
fn touching_resting_droplets_coalesce_into_the_larger() {
    for coalesce in [false, true] {
        let p = Params {
            coalesce,
            affinity_contrast: 0.0,
            ..Params::paper_table1()
        };
        let mut sim = Simulation::new(50, 50, p, 1).unwrap();
        sim.add_water(20, 25, 0.06).unwrap();
        sim.add_water(23, 25, 0.07).unwrap(); // 0.6 cm apart, footprints 0.4 + 0.42 cm
        sim.add_water(40, 25, 0.05).unwrap(); // far away: stays
        sim.step(H).unwrap();
        if coalesce {
            assert_eq!(sim.wet_count(), 2);
            assert!((sim.mass(23, 25) - 0.13).abs() < 1e-6, "into the larger");
            assert_eq!(sim.mass(20, 25), 0.0);
        } else {
            assert_eq!(sim.wet_count(), 3);
        }
        assert_eq!(sim.running_count(), 0);
    }
}

#[test]
fn coalesced_droplets_grow_until_they_run() {
    let p = Params {
        coalesce: true,
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    let mut sim = Simulation::new(50, 80, p, 1).unwrap();
    sim.add_water(20, 10, 0.08).unwrap();
    sim.add_water(22, 10, 0.09).unwrap();
    run(&mut sim, 1.0);
    assert!(
        sim.drained_mass() > 0.0 || sim.running_count() == 1 || sim.wet_count() > 2,
        "0.17 g > m_c^s: it ran"
    );
}

#[test]
fn resting_water_evaporates_and_the_ledger_counts_it() {
    let p = Params {
        evaporation_rate: 5e-4,
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    let mut sim = Simulation::new(20, 20, p, 1).unwrap();
    sim.add_water(5, 5, 0.01).unwrap();
    sim.add_water(15, 15, 0.1).unwrap();
    run(&mut sim, 20.0);
    assert!(sim.evaporated_mass() > 0.0);
    assert!(sim.mass(5, 5) < 0.01 && sim.mass(15, 15) < 0.1);
    // Small water goes first: relative loss is larger for the small droplet.
    assert!(sim.mass(5, 5) / 0.01 < sim.mass(15, 15) / 0.1);
    let err = sim.ledger_imbalance();
    assert!(err.abs() < 1e-12);
    run(&mut sim, 200.0);
    assert_eq!(sim.mass(5, 5), 0.0, "residual water is gone after minutes");
    // Off in the strict paper mode.
    let mut strict = uniform(20, 20);
    strict.add_water(5, 5, 0.01).unwrap();
    run(&mut strict, 20.0);
    assert_eq!(strict.evaporated_mass(), 0.0);
    assert!((strict.mass(5, 5) - 0.01).abs() < 1e-9);
}
