//! Windshield wipers on the lattice: what a sweep leaves, where
//! the water goes, the ledger, the timing, determinism and bad geometry.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::sim::*;

mod common;
use common::{ledger_gap, H};

/// Fig. 12's windshield without rain, evaporation or coalescence, every
/// point holding `m` grams (too little to run), wipers as given.
fn wet_windshield(mode: WiperMode, film: f32, m: f32) -> Simulation {
    let p = Params {
        rain_rate: 0.0,
        evaporation_rate: 0.0,
        coalesce: false,
        join_on_landing: false,
        wiper: mode,
        wiper_film_g: film,
        ..Params::windshield()
    };
    let (w, h) = Preset::Fig12.lattice();
    let mut sim = Simulation::new(w, h, p, 4).unwrap();
    for j in 0..h {
        for i in 0..w {
            sim.add_water(i, j, m).unwrap();
        }
    }
    sim
}

/// (radius, angle) of lattice point (i, j) from a blade's pivot; angle 0
/// points right, growing up the pane.
fn polar(sim: &Simulation, b: &WiperBlade, i: usize, j: usize) -> (f32, f32) {
    let pitch = sim.params().pitch_cm;
    let x = (i as f32 + 0.5) * pitch - b.pivot_a;
    let y = b.pivot_b - (j as f32 + 0.5) * pitch;
    ((x * x + y * y).sqrt(), y.atan2(x))
}

/// Steps until the wipers reach the top of their first sweep.
fn to_the_top(sim: &mut Simulation) {
    let mut n = 0;
    while sim.wiper_phase() < 0.5 {
        sim.step(H).unwrap();
        assert!(ledger_gap(sim) < 1e-9, "ledger at step {n}");
        n += 1;
        assert!(n < 600, "the wipers move");
    }
}

#[test]
fn one_sweep_leaves_its_swept_area_with_at_most_the_film() {
    for film in [0.0, 1.0e-4, 2.0e-3] {
        let m = 0.01;
        let mut sim = wet_windshield(WiperMode::Low, film, m);
        to_the_top(&mut sim);
        let blades = sim.wiper_blades();
        assert_eq!(blades.len(), 2);
        let p = sim.params().clone();
        let sweep = p.wiper_sweep_deg.to_radians();
        let (r0, r1) = (p.wiper_length_cm - p.wiper_blade_cm, p.wiper_length_cm);
        let pitch = p.pitch_cm;
        let (mut wiped, mut untouched) = (0, 0);
        for j in 0..sim.height() {
            for i in 0..sim.width() {
                // Well inside a swept sector: away from its edges, from the
                // line at the top where the bead was left, and from where the
                // blades stand now, just past the top, on their way back.
                let in_sector = blades.iter().any(|b| {
                    let (r, a) = polar(&sim, b, i, j);
                    let margin = 2.0 * pitch / r;
                    r > r0 + pitch && r < r1 - pitch && a > margin && a < b.angle_rad.min(sweep) - margin
                });
                // Either blade's top line (the other blade's bead may lie in
                // this one's sector).
                let on_top_line = blades.iter().any(|b| {
                    let (r, a) = polar(&sim, b, i, j);
                    r > r0 - pitch && r < r1 + pitch && a > b.angle_rad.min(sweep) - 2.0 * pitch / r
                });
                let inside = in_sector && !on_top_line;
                let near = blades.iter().any(|b| {
                    let (r, a) = polar(&sim, b, i, j);
                    r > r0 - pitch && r < r1 + pitch && a > -2.0 * pitch / r && a < sweep + 2.0 * pitch / r
                });
                let mass = sim.mass(i, j) as f64;
                if inside {
                    wiped += 1;
                    assert!(mass <= film as f64 + 1e-9, "({i}, {j}) keeps {mass} g, film {film}");
                } else if !near {
                    untouched += 1;
                    assert!((mass - m as f64).abs() < 1e-6, "({i}, {j}) outside the sweep: {mass} g");
                }
            }
        }
        assert!(wiped > 5_000, "{wiped} points wiped");
        assert!(untouched > 5_000, "{untouched} points out of reach");
        // Rain on the wiped glass starts from what the blade left.
        let mid = WiperBlade {
            angle_rad: 0.5 * sweep,
            ..blades[0]
        };
        let (a, bb) = mid.at(0.5 * (r0 + r1));
        let (i, j) = ((a / pitch) as usize, (bb / pitch) as usize);
        let before = sim.mass(i, j);
        assert!(before <= film + 1e-9);
        sim.drop_rain_at(a, bb, 0.02).unwrap();
        assert!((sim.mass(i, j) - before - 0.02).abs() < 1e-6);
    }
}

#[test]
fn the_water_ends_where_the_sweep_ends_or_drained() {
    let m = 0.01;
    let mut sim = wet_windshield(WiperMode::Low, 1.0e-4, m);
    let on_pane = sim.total_mass();
    to_the_top(&mut sim);
    // At the top: a line of water where the blades turned, much more than
    // the points around it held.
    let blades = sim.wiper_blades();
    let p = sim.params().clone();
    let sweep = p.wiper_sweep_deg.to_radians();
    let top = WiperBlade {
        angle_rad: sweep,
        ..blades[0]
    };
    let line: f32 = (0..10)
        .map(|k| {
            let (a, b) = top.at(p.wiper_length_cm - 1.0 - 2.0 * k as f32);
            sim.mass((a / p.pitch_cm) as usize, (b / p.pitch_cm) as usize)
        })
        .sum();
    assert!(
        line > 10.0 * m * 5.0,
        "the bead left at the top: {line} g over ten points"
    );
    // Every cell holding the bead lies beyond the top of its blade's sweep,
    // so the way back does not wipe it up again.
    let pitch = p.pitch_cm;
    let mut bead_cells = 0;
    for j in 0..sim.height() {
        for i in 0..sim.width() {
            if sim.mass(i, j) < 3.0 * m {
                continue;
            }
            let nearest = blades
                .iter()
                .map(|b| polar(&sim, b, i, j))
                .filter(|&(r, _)| r >= p.wiper_length_cm - p.wiper_blade_cm - pitch && r <= p.wiper_length_cm + pitch)
                .map(|(_, a)| a)
                .fold(f32::MIN, f32::max);
            if nearest > sweep - 0.5 {
                bead_cells += 1;
                assert!(
                    nearest > sweep,
                    "({i}, {j}) holds {} g inside the sweep at {}°",
                    sim.mass(i, j),
                    nearest.to_degrees()
                );
            }
        }
    }
    assert!(bead_cells > 50, "{bead_cells} cells of bead");
    // Back down and parked: the blades carry nothing, and what they brought
    // down went off the bottom edge.
    let mut n = 0;
    while sim.wiper_phase() > 0.0 {
        sim.step(H).unwrap();
        assert!(ledger_gap(&sim) < 1e-9);
        n += 1;
        assert!(n < 600);
    }
    assert_eq!(sim.wiper_bead_mass(), 0.0);
    assert!(sim.drained_mass() > 1.0, "drained {} g", sim.drained_mass());
    assert!((sim.total_mass() + sim.drained_mass() - on_pane).abs() < 1e-9);
}

#[test]
fn the_ledger_holds_over_ten_thousand_steps_of_rain_with_wipers_on_high() {
    let mut sim = Preset::Fig12.build(7);
    let p = Params {
        wiper: WiperMode::High,
        ..sim.params().clone()
    };
    sim.set_params(p).unwrap();
    let mut most_carried: f64 = 0.0;
    for _ in 0..10_000 {
        sim.step(H).unwrap();
        most_carried = most_carried.max(sim.wiper_bead_mass());
    }
    let gap = ledger_gap(&sim);
    assert!(
        gap <= 1e-6 * sim.fed_mass(),
        "ledger off by {gap} g of {} g fed",
        sim.fed_mass()
    );
    assert!(most_carried > 0.1, "the blades carried water: {most_carried} g");
    assert!(sim.drained_mass() > 1.0 && sim.evaporated_mass() > 0.0);
}

#[test]
fn sweeps_come_at_the_modes_rates() {
    for (mode, per_minute) in [
        (WiperMode::High, 65.0),
        (WiperMode::Low, 45.0),
        (WiperMode::Intermittent, 60.0 / (60.0 / 45.0 + 4.0)),
    ] {
        let mut sim = wet_windshield(mode, 1.0e-4, 0.001);
        let mut sweeps = 0;
        let mut last = 0.0;
        for _ in 0..60 * 60 {
            sim.step(H).unwrap();
            let ph = sim.wiper_phase();
            if ph < last {
                sweeps += 1;
            }
            last = ph;
        }
        assert!(
            (sweeps as f64 - per_minute).abs() <= 1.0,
            "{mode:?}: {sweeps} sweeps a minute, expected {per_minute}"
        );
    }
}

#[test]
fn off_parks_and_a_blade_caught_mid_sweep_finishes_it() {
    let mut sim = wet_windshield(WiperMode::High, 1.0e-4, 0.001);
    assert!(sim.wiper_blades().len() == 2);
    for _ in 0..20 {
        sim.step(H).unwrap();
    }
    assert!(sim.wiper_phase() > 0.0);
    let p = Params {
        wiper: WiperMode::Off,
        ..sim.params().clone()
    };
    sim.set_params(p).unwrap();
    let mut n = 0;
    while sim.wiper_phase() > 0.0 {
        sim.step(H).unwrap();
        n += 1;
        assert!(n < 200, "parks");
    }
    assert!(sim.wiper_blades().is_empty());
    let (phase, drained) = (sim.wiper_phase(), sim.drained_mass());
    for _ in 0..120 {
        sim.step(H).unwrap();
    }
    assert_eq!(
        (sim.wiper_phase(), sim.drained_mass()),
        (phase, drained),
        "stays parked"
    );
}

#[test]
fn the_same_seed_gives_the_same_lattice() {
    let run = || {
        let mut sim = Preset::Fig12.build(11);
        let p = Params {
            wiper: WiperMode::High,
            ..sim.params().clone()
        };
        sim.set_params(p).unwrap();
        for _ in 0..900 {
            sim.step(H).unwrap();
        }
        sim.snapshot()
    };
    assert_eq!(run(), run());
}

#[test]
fn a_snapshot_mid_sweep_carries_the_bead() {
    let mut a = wet_windshield(WiperMode::High, 1.0e-4, 0.01);
    for _ in 0..12 {
        a.step(H).unwrap();
    }
    assert!(a.wiper_bead_mass() > 0.0 && a.wiper_phase() > 0.0);
    let mut b = Simulation::restore(&a.snapshot()).unwrap();
    assert_eq!(b.wiper_bead_mass(), a.wiper_bead_mass());
    for _ in 0..120 {
        a.step(H).unwrap();
        b.step(H).unwrap();
    }
    assert_eq!(a.snapshot(), b.snapshot());
}

#[test]
fn wipers_that_do_not_fit_are_refused_by_name_and_change_nothing() {
    let (w, h) = Preset::Fig12.lattice();
    let on = |f: fn(&mut Params)| {
        let mut p = Params {
            wiper: WiperMode::Low,
            ..Params::windshield()
        };
        f(&mut p);
        p
    };
    let named = |r: Result<Simulation, SimError>, name: &str| match r {
        Err(SimError::InvalidParam { name: n, .. }) => assert_eq!(n, name),
        other => panic!("expected {name} to be refused, got {:?}", other.map(|_| ())),
    };
    // Too short to reach the pane from its pivot, or longer than any pane.
    let short = |p: &mut Params| {
        p.wiper_length_cm = 2.5;
        p.wiper_blade_cm = 2.0;
    };
    named(Simulation::new(w, h, on(short), 1), "wiper_length_cm");
    named(
        Simulation::new(w, h, on(|p| p.wiper_length_cm = 900.0), 1),
        "wiper_length_cm",
    );
    named(Simulation::new(w, h, on(|p| p.wiper_blades = 3), 1), "wiper_blades");
    named(
        Simulation::new(w, h, on(|p| p.wiper_blade_cm = 40.0), 1),
        "wiper_blade_cm",
    );
    named(
        Simulation::new(w, h, on(|p| p.wiper_sweep_deg = 0.0), 1),
        "wiper_sweep_deg",
    );
    named(
        Simulation::new(w, h, on(|p| p.wiper_sweep_deg = f32::NAN), 1),
        "wiper_sweep_deg",
    );
    // A small lattice is fine while the wipers are off, refused once on.
    assert!(Simulation::new(16, 16, Params::windshield(), 1).is_ok());
    named(Simulation::new(16, 16, on(|_| {}), 1), "wiper_length_cm");
    // Live: refused, and nothing changes.
    let mut sim = Preset::Fig12.build(1);
    let before = sim.params().clone();
    assert!(sim.set_params(on(short)).is_err());
    assert_eq!(sim.params(), &before);
    assert_eq!(WiperMode::from_name("HIGH"), Some(WiperMode::High));
    assert_eq!(WiperMode::from_name("turbo"), None);
}
