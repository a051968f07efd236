//! Invariants of the simulation: the mass ledger, determinism, the shape of
//! every move, momentum at every merge, and the refusal of bad input.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use rainpane::sim::*;

mod common;
use common::{ledger_error, H};

#[test]
fn mass_ledger_holds_after_100000_steps_of_heavy_rain() {
    // A downpour (5,000 drops/s/m²) with joining, coalescence and evaporation
    // on a 25.6 × 25.6 cm pane: water is fed, runs, merges, drains and
    // evaporates for 100,000 steps (28 minutes of simulated time).
    let p = Params {
        rain_rate: 5000.0,
        ..Params::windowpane_rain()
    };
    let mut sim = Simulation::new(128, 128, p, 42).unwrap();
    sim.add_source(64, 2, 0.02, 0.1, 1.0).unwrap();
    for _ in 0..100_000 {
        sim.step(H).unwrap();
    }
    assert!(sim.fed_mass() > 100.0, "fed {}", sim.fed_mass());
    assert!(sim.drained_mass() > 10.0, "drained {}", sim.drained_mass());
    assert!(sim.evaporated_mass() > 1.0, "evaporated {}", sim.evaporated_mass());
    let e = ledger_error(&sim);
    assert!(e < 1e-6, "relative ledger error {e}");
    sim.check_books().unwrap();
    // Evaporation keeps the pane from saturating.
    assert!(sim.wet_count() < 128 * 128 / 2, "wet {}", sim.wet_count());
}

#[test]
fn same_seed_same_state_other_seed_other_state() {
    let run = |seed| {
        let mut sim = Preset::Rain.build(seed);
        for _ in 0..600 {
            sim.step(H).unwrap();
        }
        let mut d: Vec<_> = sim
            .droplets()
            .map(|d| (d.i, d.j, d.mass.to_bits(), d.velocity.to_bits()))
            .collect();
        d.sort();
        (d, sim.fed_mass().to_bits(), sim.drained_mass().to_bits())
    };
    assert_eq!(run(9), run(9));
    assert_ne!(run(9), run(10));
}

#[test]
fn huge_dt_is_clamped_so_nothing_jumps_through_the_pane() {
    let p = Params {
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    let mut sim = Simulation::new(1, 1000, p, 1).unwrap();
    sim.add_water(0, 0, 5.0).unwrap();
    sim.record_moves(true);
    sim.step(300.0).unwrap(); // a tab back after five minutes
    assert!((sim.time() - MAX_STEP_DT as f64).abs() < 1e-6, "time {}", sim.time());
    let moves = sim.take_moves();
    // One row at a time, and no further than one second of motion allows.
    for m in &moves {
        assert_eq!(m.to.unwrap().1, m.from.1 + 1);
    }
    assert!(moves.len() <= 11, "{} rows in a clamped second", moves.len());
    assert_eq!(sim.drained_mass(), 0.0);
}

#[test]
fn bad_input_is_refused_and_changes_nothing() {
    let mut sim = Preset::Fig10.build(1);
    for _ in 0..30 {
        sim.step(H).unwrap();
    }
    let snapshot = |s: &Simulation| {
        let mut d: Vec<_> = s.droplets().map(|d| (d.i, d.j, d.mass.to_bits())).collect();
        d.sort();
        (
            d,
            s.fed_mass().to_bits(),
            s.time().to_bits(),
            s.params().clone(),
            s.affinity_field().to_vec(),
        )
    };
    let before = snapshot(&sim);
    let (w, h) = (sim.width(), sim.height());
    for m in [f32::NAN, f32::INFINITY, -1.0, 0.0, 1e9] {
        let e = sim.add_water(3, 3, m).unwrap_err();
        assert!(e.to_string().contains("mass"), "{e}");
    }
    assert!(matches!(sim.add_water(w, 0, 0.1), Err(SimError::OutOfBounds { .. })));
    assert!(matches!(sim.add_water(0, h, 0.1), Err(SimError::OutOfBounds { .. })));
    for f in [f32::NAN, -0.1, 1.1] {
        assert!(sim.set_affinity(1, 1, f).is_err());
    }
    assert!(sim.set_affinity(w + 5, 1, 0.5).is_err());
    for dt in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.01] {
        let e = sim.step(dt).unwrap_err();
        assert!(e.to_string().contains("dt"), "{e}");
    }
    assert!(sim.drop_rain_at(f32::NAN, 1.0, 0.01).is_err());
    assert!(sim.drop_rain_at(-1.0, 1.0, 0.01).is_err());
    assert!(sim.drop_rain_at(1.0, 1.0, -0.01).is_err());
    assert!(sim.scatter(10, 0.2, 0.1).is_err());
    assert!(sim.add_source(1, 1, 0.1, 0.2, 0.0).is_err());
    assert!(sim.add_source(1, 1, 0.1, 0.2, f32::NAN).is_err());
    let bad_params = [
        Params {
            angle_deg: f32::NAN,
            ..Params::paper_table1()
        },
        Params {
            angle_deg: 91.0,
            ..Params::paper_table1()
        },
        Params {
            angle_deg: -1.0,
            ..Params::paper_table1()
        },
        Params {
            pitch_cm: 0.0,
            ..Params::paper_table1()
        },
        Params {
            static_critical_mass: -0.1,
            ..Params::paper_table1()
        },
        Params {
            dynamic_critical_mass: 0.2,
            ..Params::paper_table1()
        },
        Params {
            w1: [0.8, 0.0, 0.8],
            ..Params::paper_table1()
        },
        Params {
            w1: [1.2, 1.0, 0.8],
            ..Params::paper_table1()
        },
        Params {
            m_min: 0.2,
            ..Params::paper_table1()
        },
        Params {
            w2: f32::INFINITY,
            ..Params::paper_table1()
        },
        Params {
            accel_wet: -5.0,
            ..Params::paper_table1()
        },
        Params {
            receding_angle_deg: 80.0,
            ..Params::paper_table1()
        },
        Params {
            rain_rate: f32::NAN,
            ..Params::paper_table1()
        },
        Params {
            rain_mass_min: 0.1,
            rain_mass_max: 0.01,
            ..Params::paper_table1()
        },
        Params {
            affinity_contrast: 2.0,
            ..Params::paper_table1()
        },
        Params {
            evaporation_rate: -1.0,
            ..Params::paper_table1()
        },
    ];
    for p in bad_params {
        let e = p.validate().unwrap_err();
        assert!(!e.to_string().is_empty());
        assert!(sim.set_params(p.clone()).is_err(), "{p:?}");
        assert!(Simulation::new(4, 4, p, 1).is_err());
    }
    assert_eq!(before, snapshot(&sim), "refused calls changed nothing");
    // The simulation goes on after refusals.
    sim.step(H).unwrap();
}

#[test]
fn bad_lattice_sizes_are_refused() {
    let p = Params::paper_table1();
    assert!(matches!(
        Simulation::new(0, 10, p.clone(), 1),
        Err(SimError::BadLatticeSize { .. })
    ));
    assert!(matches!(
        Simulation::new(10, 0, p.clone(), 1),
        Err(SimError::BadLatticeSize { .. })
    ));
    assert!(Simulation::new(usize::MAX, 2, p.clone(), 1).is_err());
    assert!(Simulation::new(5000, 5000, p.clone(), 1).is_err());
    // Width and height are independent.
    let s = Simulation::new(7, 3, p, 1).unwrap();
    assert_eq!((s.width(), s.height()), (7, 3));
}

#[test]
fn a_step_costs_what_the_water_costs_not_the_lattice() {
    // Not a timing: the number of points a step visits. The same water on a
    // small and a big lattice leaves the same number of wet points and
    // runners; nothing else is kept per step.
    let mut small = Simulation::new(64, 64, Params::paper_table1(), 3).unwrap();
    let mut big = Simulation::new(1024, 1024, Params::paper_table1(), 3).unwrap();
    for s in [&mut small, &mut big] {
        for k in 0..20 {
            s.add_water(2 + 3 * k, 1, 0.3).unwrap();
        }
        for _ in 0..120 {
            s.step(H).unwrap();
        }
    }
    assert!(small.wet_count() > 100);
    assert!((small.wet_count() as f64 - big.wet_count() as f64).abs() < 0.3 * small.wet_count() as f64);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    /// Every move goes one row down and at most one column aside, and every
    /// merge conserves momentum (eq. 6), whatever the seed and the weather.
    #[test]
    fn moves_are_one_row_down_and_merges_conserve_momentum(seed in 0u64..10_000, angle in 10.0f32..90.0, rain in 0.0f32..3000.0) {
        let p = Params { angle_deg: angle, rain_rate: rain, ..Params::windowpane_rain() };
        let mut sim = Simulation::new(48, 64, p, seed).unwrap();
        sim.scatter(200, 0.01, 0.4).unwrap();
        sim.record_moves(true);
        for _ in 0..240 {
            sim.step(H).unwrap();
        }
        let moves = sim.take_moves();
        prop_assert!(!moves.is_empty());
        for m in moves {
            if let Some((ti, tj)) = m.to {
                prop_assert_eq!(tj, m.from.1 + 1);
                prop_assert!((ti as i64 - m.from.0 as i64).abs() <= 1);
                prop_assert!(ti < 48);
                let before = m.moved * m.v_before as f64 + m.target_mass_before * m.target_v_before as f64;
                let after = (m.moved + m.target_mass_before) * m.v_after as f64;
                prop_assert!((before - after).abs() <= 1e-5 * before.abs().max(1e-9), "{} vs {}", before, after);
            } else {
                prop_assert_eq!(m.from.1, 63);
            }
            prop_assert!((m.mass_before - m.residual - m.moved).abs() < 1e-12);
        }
        prop_assert!(ledger_error(&sim) < 1e-9);
    }

    /// Below m_c^s a droplet never moves, on any affinity and angle.
    #[test]
    fn below_static_critical_mass_never_moves(seed in 0u64..10_000, angle in 1.0f32..90.0, frac in 0.01f32..0.999) {
        let p = Params { angle_deg: angle, ..Params::paper_table1() };
        let m = p.static_critical_mass_at() * frac;
        let mut sim = Simulation::new(16, 16, p, seed).unwrap();
        sim.add_water(8, 4, m.min(999.0)).unwrap();
        for _ in 0..120 {
            sim.step(H).unwrap();
        }
        prop_assert_eq!(sim.running_count(), 0);
        prop_assert_eq!(sim.wet_count(), 1);
        prop_assert!(sim.mass(8, 4) > 0.0);
    }

    /// Eq. 3 stays between 0 and m, is continuous and never decreasing in m.
    #[test]
    fn residual_is_monotone_and_bounded(f in 0.0f64..=1.0, m in 0.0f64..5.0, w2 in 0.01f32..1.0) {
        let p = Params { w2, ..Params::paper_table1() };
        let r = residual_mass(m, f, &p);
        prop_assert!(r >= 0.0 && r <= m + 1e-15);
        let r2 = residual_mass(m + 1e-4, f, &p);
        prop_assert!(r2 >= r - 1e-15);
        prop_assert!(r2 - r <= 1e-4 + 1e-12);
    }

    /// Eq. 11 inverts the cap volume for any mass and contact angle.
    #[test]
    fn radius_inverts_cap_volume(m in 1e-5f32..10.0, deg in 5.0f32..175.0) {
        let t = deg.to_radians();
        let r = droplet_radius(m, t);
        prop_assert!(((cap_volume(r, t) - m) / m).abs() < 1e-4);
    }
}
