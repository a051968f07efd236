//! The force in the pane's plane (`sim::force`): the pane turned in its own
//! plane, wind over the glass, and the paper's figures unchanged by either.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::sim::force::{Force, GRAVITY};
use rainpane::sim::*;

mod common;
use common::{ledger_gap, run, H};

fn fnv(h: &mut u64, v: u64) {
    for b in v.to_le_bytes() {
        *h ^= b as u64;
        *h = h.wrapping_mul(0x0100_0000_01b3);
    }
}

/// Every lattice point's mass and speed, and the ledger, hashed.
fn lattice_hash(sim: &Simulation) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for j in 0..sim.height() {
        for i in 0..sim.width() {
            fnv(&mut h, sim.mass(i, j).to_bits() as u64);
            fnv(&mut h, sim.velocity(i, j).to_bits() as u64);
        }
    }
    for v in [sim.total_mass(), sim.drained_mass(), sim.fed_mass()] {
        fnv(&mut h, v.to_bits());
    }
    h
}

/// Where the water is, weighted by mass: (i, j) in lattice points.
fn centre_of_mass(sim: &Simulation) -> (f64, f64) {
    let (mut si, mut sj, mut m) = (0.0, 0.0, 0.0);
    for d in sim.droplets() {
        si += d.i as f64 * d.mass as f64;
        sj += d.j as f64 * d.mass as f64;
        m += d.mass as f64;
    }
    (si / m, sj / m)
}

/// The heaviest droplet's point.
fn heaviest(sim: &Simulation) -> (usize, usize) {
    let d = sim
        .droplets()
        .max_by(|a, b| a.mass.partial_cmp(&b.mass).unwrap())
        .unwrap();
    (d.i, d.j)
}

/// Table 1 on glass of uniform affinity, so paths are predictable.
fn clean(p: Params) -> Params {
    Params {
        affinity_mean: 0.5,
        affinity_contrast: 0.0,
        ..p
    }
}

#[test]
fn the_papers_figures_are_bit_for_bit_unchanged_after_10000_steps() {
    // Measured with the build before the force existed (commit 1c0ebc2):
    // the same seed gives the same lattice, speed for speed.
    let expected = [
        (Preset::Fig8, 0xaed6cc838280aa0a_u64),
        (Preset::Fig9, 0xc8a214a39b9a7f4e),
        (Preset::Fig10, 0x642cdfbfa9a877a2),
        (Preset::Fig11, 0xc8a214a39b9a7f4e),
        (Preset::Fig12, 0xe4d69645a9e0859a),
    ];
    for (preset, want) in expected {
        let mut sim = preset.build(1);
        for _ in 0..10_000 {
            sim.step(H).unwrap();
        }
        assert_eq!(lattice_hash(&sim), want, "{} after 10,000 steps", preset.name());
    }
}

#[test]
fn a_pane_turned_90_degrees_runs_along_i_not_j() {
    let p = clean(Params {
        roll_deg: 90.0,
        ..Params::paper_table1()
    });
    let mut sim = Simulation::new(120, 40, p, 3).unwrap();
    sim.add_water(10, 20, 0.6).unwrap();
    run(&mut sim, 2.0);
    let (i, j) = heaviest(&sim);
    assert!(i >= 30, "the droplet ran {} points along +i in 2 s", i - 10);
    assert!((j as i64 - 20).abs() <= 3, "and stayed near its row: j = {j}");
    assert!(ledger_gap(&sim) < 1e-9);
}

#[test]
fn a_roll_of_180_degrees_runs_the_droplet_up_the_lattice() {
    let p = clean(Params {
        roll_deg: 180.0,
        ..Params::paper_table1()
    });
    let mut sim = Simulation::new(40, 120, p, 3).unwrap();
    sim.add_water(20, 100, 0.6).unwrap();
    run(&mut sim, 2.0);
    let (i, j) = heaviest(&sim);
    assert!(j <= 80, "it ran up: j = {j}");
    assert!((i as i64 - 20).abs() <= 3, "i = {i}");
}

#[test]
fn a_square_lattice_turned_90_degrees_runs_the_transposed_run() {
    // The turned pane's affinity is the unturned one's, transposed; w1 is
    // symmetric (Table 1's 0.8, 1, 0.8), and random affinity leaves no ties.
    let n = 48;
    let unturned = Simulation::new(n, n, Params::paper_table1(), 11).unwrap();
    let mut a = unturned.clone();
    let mut b = Simulation::new(
        n,
        n,
        Params {
            roll_deg: 90.0,
            ..Params::paper_table1()
        },
        11,
    )
    .unwrap();
    for j in 0..n {
        for i in 0..n {
            b.set_affinity(j, i, unturned.affinity(i, j)).unwrap();
        }
    }
    for (i, j, m) in [(10, 2, 0.5), (30, 5, 0.3), (20, 20, 0.9), (40, 12, 0.2)] {
        a.add_water(i, j, m).unwrap();
        b.add_water(j, i, m).unwrap();
    }
    for step in 0..240 {
        a.step(H).unwrap();
        b.step(H).unwrap();
        for j in 0..n {
            for i in 0..n {
                assert_eq!(a.mass(i, j), b.mass(j, i), "({i}, {j}) at step {step}");
                assert_eq!(a.velocity(i, j), b.velocity(j, i), "speed at ({i}, {j}), step {step}");
            }
        }
    }
    assert!(a.drained_mass() > 0.0, "the test ran water off the edge");
    assert_eq!(a.drained_mass(), b.drained_mass());
}

#[test]
fn a_turned_pane_drains_through_the_edge_the_force_points_out_of() {
    let p = clean(Params {
        roll_deg: 90.0,
        ..Params::paper_table1()
    });
    let mut sim = Simulation::new(30, 30, p, 5).unwrap();
    sim.add_water(25, 15, 0.9).unwrap();
    run(&mut sim, 3.0);
    assert!(sim.drained_mass() > 0.1, "drained {}", sim.drained_mass());
    // Nothing crossed the bottom edge, which lies along the force: water
    // still on the pane sits near row 15.
    for d in sim.droplets() {
        assert!((d.j as i64 - 15).abs() <= 4, "water at row {}", d.j);
    }
    assert!(ledger_gap(&sim) < 1e-9);
}

fn windshield(wind_kmh: f32) -> Params {
    clean(Params {
        angle_deg: 35.0,
        wind_kmh,
        wind_dir_deg: 180.0,
        ..Params::paper_table1()
    })
}

#[test]
fn without_wind_a_windshields_droplets_fall_as_in_the_paper() {
    let mut sim = Simulation::new(40, 120, windshield(0.0), 2).unwrap();
    sim.add_water(20, 20, 0.5).unwrap();
    run(&mut sim, 3.0);
    assert!(heaviest(&sim).1 > 30, "it ran down");
}

#[test]
fn at_130_kmh_up_the_pane_a_resting_droplet_runs_up() {
    let p = windshield(130.0);
    let m = 0.8 * p.static_critical_mass_at();
    // Below m_c^s(35°) it would rest in still air.
    let mut still = Simulation::new(40, 120, windshield(0.0), 2).unwrap();
    still.add_water(20, 80, m).unwrap();
    run(&mut still, 3.0);
    assert_eq!(heaviest(&still), (20, 80));

    let mut sim = Simulation::new(40, 120, p, 2).unwrap();
    sim.add_water(20, 80, m).unwrap();
    run(&mut sim, 3.0);
    let (_, j) = heaviest(&sim);
    assert!(
        j + 5 <= 80 || sim.drained_mass() > 0.0,
        "several rows up within 3 s: j = {j}"
    );
}

#[test]
fn bigger_resting_droplets_need_less_wind_to_run_up_a_windshield() {
    // F = drag − gravity's share: below twice m_c^s(φ) the drag (∝ m^(2/3))
    // gains on the retention faster than gravity (∝ m) holds it back.
    let speed = |m: f64| {
        (0..=500)
            .map(|k| k as f32 * 0.5)
            .find(|&kmh| Force::new(&windshield(kmh)).starts(m))
            .expect("some wind moves it")
    };
    let (small, big) = (speed(0.02), speed(0.2));
    assert!(big < small, "0.2 g runs at {big} km/h, 0.02 g at {small}");
    // The simulation agrees: between the two speeds only the big one runs.
    let between = (big + small) / 2.0;
    let mut sim = Simulation::new(60, 120, windshield(between), 2).unwrap();
    sim.add_water(15, 80, 0.02).unwrap();
    sim.add_water(45, 80, 0.2).unwrap();
    run(&mut sim, 2.0);
    assert!(
        sim.mass(15, 80) > 0.0 && (sim.mass(15, 80) - 0.02).abs() < 1e-6,
        "the small one rests"
    );
    assert!(sim.mass(45, 80) < 0.2 * 0.5, "the big one ran");
}

#[test]
fn the_drag_is_per_gram_stronger_on_small_droplets() {
    let f = Force::new(&Params {
        angle_deg: 0.0,
        wind_kmh: 100.0,
        ..Params::paper_table1()
    });
    let per_gram = |m: f64| {
        let v = f.on(m);
        v[0].hypot(v[1]) / m
    };
    assert!(per_gram(0.01) > 2.0 * per_gram(0.1));
    assert!(
        per_gram(0.01) / GRAVITY > 1.0,
        "at 100 km/h a 10 µL droplet feels more than its weight"
    );
}

#[test]
fn the_ledger_holds_with_wind_roll_and_wipers_together() {
    let mut p = Params::windshield();
    p.wind_kmh = 100.0;
    p.wind_dir_deg = 170.0;
    p.roll_deg = 20.0;
    p.wiper = WiperMode::High;
    let mut sim = Simulation::new(256, 198, p, 4).unwrap();
    sim.scatter(800, 0.002, 0.12).unwrap();
    let mut ran_up = false;
    for n in 0..3_000 {
        sim.step(H).unwrap();
        let gap = ledger_gap(&sim) / sim.fed_mass();
        assert!(gap < 1e-6, "ledger off by {gap} at step {n}");
        ran_up |= sim.running_count() > 0;
    }
    assert!(ran_up && sim.drained_mass() > 0.0);
}

#[test]
fn wind_sends_water_up_and_out_of_fig12() {
    let mut p = Preset::Fig12.params();
    p.wind_kmh = 100.0;
    let mut sim = Preset::Fig12.build_sized(256, 198, 1).unwrap();
    let (_, before) = centre_of_mass(&sim);
    sim.set_params(p).unwrap();
    run(&mut sim, 4.0);
    let (_, after) = centre_of_mass(&sim);
    assert!(after < before - 3.0, "the water's centre moved up: {before} → {after}");
}

#[test]
fn bad_force_parameters_are_refused_by_name() {
    for (p, name) in [
        (
            Params {
                roll_deg: f32::NAN,
                ..Params::paper_table1()
            },
            "roll_deg",
        ),
        (
            Params {
                wind_dir_deg: f32::INFINITY,
                ..Params::paper_table1()
            },
            "wind_dir_deg",
        ),
        (
            Params {
                wind_kmh: -1.0,
                ..Params::paper_table1()
            },
            "wind_kmh",
        ),
        (
            Params {
                wind_kmh: f32::NAN,
                ..Params::paper_table1()
            },
            "wind_kmh",
        ),
    ] {
        match Simulation::new(10, 10, p.clone(), 1) {
            Err(SimError::InvalidParam { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
        let mut sim = Simulation::new(10, 10, Params::paper_table1(), 1).unwrap();
        match sim.set_params(p) {
            Err(SimError::InvalidParam { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        }
        assert_eq!(sim.params(), &Params::paper_table1(), "nothing changed");
    }
}

#[test]
fn a_snapshot_carries_the_force() {
    let mut p = Params::windshield();
    p.wind_kmh = 90.0;
    p.roll_deg = -15.0;
    let mut sim = Simulation::new(128, 99, p, 9).unwrap();
    sim.scatter(300, 0.002, 0.12).unwrap();
    run(&mut sim, 1.0);
    let mut copy = Simulation::restore(&sim.snapshot()).unwrap();
    assert_eq!(copy.params(), sim.params());
    run(&mut sim, 2.0);
    run(&mut copy, 2.0);
    assert_eq!(lattice_hash(&copy), lattice_hash(&sim));
}

#[test]
fn the_move_log_names_the_candidates_around_the_force() {
    let p = clean(Params {
        roll_deg: 90.0,
        ..Params::paper_table1()
    });
    let mut sim = Simulation::new(60, 30, p, 3).unwrap();
    sim.record_moves(true);
    sim.add_water(10, 15, 0.6).unwrap();
    run(&mut sim, 1.0);
    let moves = sim.take_moves();
    assert!(!moves.is_empty());
    for m in &moves {
        let (i, j) = m.from;
        let c: Vec<_> = m.candidates.iter().flatten().collect();
        assert_eq!(c.len(), 3);
        assert!(c.iter().all(|c| c.i == i + 1), "every candidate one column on");
        assert_eq!(
            c.iter().map(|c| c.j as i64 - j as i64).collect::<Vec<_>>(),
            vec![1, 0, -1]
        );
    }
}
