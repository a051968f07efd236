//! One named test per equation and per decision of §2 (see the module docs of
//! `rainpane::sim` for the decisions).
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

/// The (i, j) of every running droplet.
fn runners(sim: &Simulation) -> Vec<(usize, usize)> {
    sim.droplets()
        .filter(|d| d.velocity > 0.0 || sim.is_running(d.i, d.j))
        .map(|d| (d.i, d.j))
        .collect()
}

// ----- eq. 1 ---------------------------------------------------------------

#[test]
fn eq1_below_static_critical_mass_never_moves() {
    let mut sim = uniform(9, 60);
    sim.add_water(4, 5, 0.149).unwrap();
    run(&mut sim, 10.0);
    assert_eq!(sim.running_count(), 0);
    assert_eq!(sim.wet_count(), 1);
    assert!((sim.mass(4, 5) - 0.149).abs() < 1e-7);
}

#[test]
fn eq1_above_static_critical_mass_runs() {
    let mut sim = uniform(9, 60);
    sim.add_water(4, 5, 0.151).unwrap();
    sim.step(H).unwrap();
    assert_eq!(sim.running_count(), 1);
    run(&mut sim, 1.0);
    assert!(sim.mass(4, 5) < 0.151, "it left and only residual water remains");
    assert!(sim.wet_count() > 1);
}

#[test]
fn eq1_critical_mass_scales_with_angle() {
    // m_c^s(φ) = m_c^s(90°)/sin φ: 0.2 g runs at 90° but not at 35° (0.26 g).
    let mut p = Params {
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    assert!((p.static_critical_mass_at() - 0.15).abs() < 1e-6);
    p.angle_deg = 35.0;
    let expected = 0.15 / 35f32.to_radians().sin();
    assert!((p.static_critical_mass_at() - expected).abs() < 1e-5);
    assert!((p.dynamic_critical_mass_at() - 0.08 / 35f32.to_radians().sin()).abs() < 1e-5);
    let mut sim = Simulation::new(9, 40, p, 1).unwrap();
    sim.add_water(4, 2, 0.2).unwrap();
    run(&mut sim, 2.0);
    assert_eq!(sim.running_count(), 0);
    assert!((sim.mass(4, 2) - 0.2).abs() < 1e-7);
}

#[test]
fn eq1_flat_pane_nothing_runs() {
    let p = Params {
        angle_deg: 0.0,
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    assert!(p.static_critical_mass_at().is_infinite());
    let mut sim = Simulation::new(9, 40, p, 1).unwrap();
    sim.add_water(4, 2, 50.0).unwrap();
    run(&mut sim, 2.0);
    assert_eq!(sim.running_count(), 0);
    assert_eq!(sim.mass(4, 2), 50.0);
}

#[test]
fn eq1_tilting_the_pane_live_starts_droplets() {
    let mut sim = uniform(9, 40);
    sim.set_params(Params {
        angle_deg: 20.0,
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    })
    .unwrap();
    sim.add_water(4, 2, 0.2).unwrap();
    run(&mut sim, 1.0);
    assert_eq!(sim.running_count(), 0, "0.2 g < 0.15/sin 20° = 0.44 g");
    sim.set_params(Params {
        angle_deg: 90.0,
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    })
    .unwrap();
    sim.step(H).unwrap();
    assert_eq!(sim.running_count(), 1);
}

// ----- eq. 2 ---------------------------------------------------------------

#[test]
fn eq2_dry_moves_to_largest_w1_times_f() {
    let mut sim = uniform(5, 5);
    // d = w1·f: left 0.8·0.9 = 0.72, straight 1.0·0.6 = 0.6, right 0.8·0.7 = 0.56.
    sim.set_affinity(1, 3, 0.9).unwrap();
    sim.set_affinity(2, 3, 0.6).unwrap();
    sim.set_affinity(3, 3, 0.7).unwrap();
    assert_eq!(sim.next_point(2, 2), Some((1, 3)));
    // Straight wins when 1.0·f beats 0.8·f': f = 0.6 against 0.74 (0.592).
    sim.set_affinity(1, 3, 0.74).unwrap();
    assert_eq!(sim.next_point(2, 2), Some((2, 3)));
    // Right wins when it is the largest.
    sim.set_affinity(3, 3, 1.0).unwrap();
    assert_eq!(sim.next_point(2, 2), Some((3, 3)));
}

#[test]
fn eq2_uses_angle_dependent_w1() {
    // At 90° w1(±1) = 0.8; at 30° it is 1 − 0.2·0.5 = 0.9.
    let p = Params {
        angle_deg: 30.0,
        affinity_contrast: 0.0,
        ..Params::paper_table1()
    };
    assert!((p.w1_at(-1) - 0.9).abs() < 1e-6 && (p.w1_at(1) - 0.9).abs() < 1e-6);
    assert_eq!(p.w1_at(0), 1.0);
    let mut sim = Simulation::new(5, 5, p, 1).unwrap();
    // Straight 0.6, left 0.7: at 90° 0.56 < 0.6 (straight), at 30° 0.63 > 0.6 (left).
    sim.set_affinity(2, 3, 0.6).unwrap();
    sim.set_affinity(1, 3, 0.7).unwrap();
    sim.set_affinity(3, 3, 0.0).unwrap();
    assert_eq!(sim.next_point(2, 2), Some((1, 3)));
    let mut upright = uniform(5, 5);
    upright.set_affinity(2, 3, 0.6).unwrap();
    upright.set_affinity(1, 3, 0.7).unwrap();
    upright.set_affinity(3, 3, 0.0).unwrap();
    assert_eq!(upright.next_point(2, 2), Some((2, 3)));
}

#[test]
fn eq2_with_water_ahead_follows_it_straight_down_first() {
    let mut sim = uniform(5, 6);
    sim.set_affinity(1, 3, 1.0).unwrap(); // dry rule would go left
    sim.add_water(1, 3, 0.05).unwrap();
    sim.add_water(2, 3, 0.001).unwrap();
    sim.add_water(3, 3, 0.09).unwrap();
    assert_eq!(sim.next_point(2, 2), Some((2, 3)), "(i, j+1) has priority");
}

#[test]
fn eq2_with_water_only_aside_follows_the_larger_mass() {
    let mut sim = uniform(5, 6);
    sim.set_affinity(1, 3, 1.0).unwrap(); // dry rule would go left
    sim.add_water(1, 3, 0.02).unwrap();
    sim.add_water(3, 3, 0.05).unwrap();
    assert_eq!(sim.next_point(2, 2), Some((3, 3)));
    // Water on one side only: it goes there even against the affinity.
    let mut one = uniform(5, 6);
    one.set_affinity(3, 3, 1.0).unwrap();
    one.add_water(1, 3, 0.001).unwrap();
    assert_eq!(one.next_point(2, 2), Some((1, 3)));
}

#[test]
fn eq2_never_leaves_through_the_sides() {
    let mut sim = uniform(3, 6);
    // Left column: the best affinity would be "outside"; only (0,j+1), (1,j+1) count.
    sim.set_affinity(0, 3, 0.1).unwrap();
    sim.set_affinity(1, 3, 0.2).unwrap();
    assert_eq!(sim.next_point(0, 2), Some((1, 3)));
    sim.set_affinity(1, 3, 0.1).unwrap();
    sim.set_affinity(2, 3, 0.1).unwrap();
    assert_eq!(sim.next_point(2, 2), Some((2, 3)));
    // A one-column pane: straight down only.
    let one = uniform(1, 4);
    assert_eq!(one.next_point(0, 1), Some((0, 2)));
}

// ----- eq. 3 and eq. 4 -----------------------------------------------------

#[test]
fn eq3_residual_mass_piecewise() {
    let p = Params::paper_table1();
    let f = 0.6;
    let lo = f * 0.001;
    let hi = lo + (0.1 - 0.001) / 0.1;
    // Below f·m_min all of it stays.
    assert_eq!(residual_mass(0.0004, f, &p), 0.0004);
    // Middle: w2 f (m − f m_min) + f m_min.
    let m = 0.3;
    let (m_min, m_max, w2) = (p.m_min as f64, p.m_max as f64, p.w2 as f64);
    let lo = f * m_min;
    let expected = w2 * f * (m - lo) + lo;
    assert!((residual_mass(m, f, &p) - expected).abs() < 1e-12);
    // Above: f m_max.
    assert!((residual_mass(hi + 1.0, f, &p) - f * m_max).abs() < 1e-12);
}

#[test]
fn eq3_residual_mass_is_continuous_at_its_breakpoints() {
    let p = Params::paper_table1();
    for &f in &[0.05, 0.3, 0.5, 0.9, 1.0] {
        let lo = f * p.m_min as f64;
        let hi = lo + (p.m_max as f64 - p.m_min as f64) / p.w2 as f64;
        for b in [lo, hi] {
            let e = 1e-9;
            let (a, c) = (residual_mass(b - e, f, &p), residual_mass(b + e, f, &p));
            assert!((a - c).abs() < 1e-8, "jump at {b} for f={f}: {a} vs {c}");
        }
        assert!((residual_mass(hi, f, &p) - f * p.m_max as f64).abs() < 1e-9);
        assert!((residual_mass(lo, f, &p) - lo).abs() < 1e-15);
    }
}

#[test]
fn eq3_eq4_a_move_leaves_the_residual_and_carries_the_rest() {
    let mut sim = uniform(3, 40);
    sim.record_moves(true);
    sim.add_water(1, 0, 0.3).unwrap();
    sim.add_water(1, 3, 0.01).unwrap(); // water in its path at row 3
    run(&mut sim, 3.0);
    let moves = sim.take_moves();
    assert!(moves.len() >= 3);
    let first = moves[0];
    assert_eq!(first.from, (1, 0));
    assert!((first.mass_before - 0.3).abs() < 1e-7);
    let r = residual_mass(first.mass_before, 0.5, sim.params());
    assert!((first.residual - r).abs() < 1e-12);
    assert!((first.moved - (first.mass_before - r)).abs() < 1e-12);
    // The residual is what is left at (1, 0) (nothing else came there).
    assert!((sim.mass(1, 0) as f64 - r).abs() < 1e-7);
    // Eq. 4 at the move into the wet point (1, 3).
    let into = moves.iter().find(|m| m.to == Some((1, 3))).unwrap();
    assert!((into.target_mass_before - 0.01).abs() < 1e-9);
    let after = into.mass_before - into.residual + into.target_mass_before;
    let next = moves.iter().find(|m| m.from == (1, 3)).unwrap();
    assert!(
        (next.mass_before - after).abs() < 1e-12,
        "m'_(i+k,j+1) = m_(i+k,j+1) + m_ij − m'_ij"
    );
}

// ----- eq. 5 ---------------------------------------------------------------

#[test]
fn eq5_speed_grows_at_a_d_onto_dry_glass() {
    // 5 g: far above m_c^d all the way, so no deceleration.
    let mut sim = uniform(1, 400);
    sim.add_water(0, 0, 5.0).unwrap();
    run(&mut sim, 1.0);
    let d = sim.droplets().find(|d| d.velocity > 0.0).unwrap();
    // v = v0 + a_d t with v0 = 0: it starts (eq. 1) and moves in the first sub-step.
    let t = 1.0;
    assert!((d.velocity - 4.0 * t).abs() < 1e-3, "v = {}", d.velocity);
    // Distance ½ a t² = 1.93 cm = 9.7 rows of 0.2 cm.
    let rows = 0.5 * 4.0 * t * t / 0.2;
    assert!((d.j as f32 - rows).abs() <= 1.0, "row {} vs {rows}", d.j);
}

#[test]
fn eq5_speed_grows_at_a_w_onto_wet_glass() {
    let mut sim = uniform(1, 400);
    for j in 1..400 {
        sim.add_water(0, j, 1.0e-6).unwrap();
    }
    sim.add_water(0, 0, 5.0).unwrap();
    run(&mut sim, 1.0);
    let d = sim.droplets().find(|d| d.velocity > 0.0).unwrap();
    // Merging 1 µg per row slows a 5 g droplet by 2e-7 per row: negligible.
    assert!((d.velocity - 5.0).abs() < 1e-2, "v = {}", d.velocity);
}

#[test]
fn eq5_accelerations_scale_with_sin_phi() {
    let p = Params {
        angle_deg: 30.0,
        ..Params::paper_table1()
    };
    assert!((p.accel_dry_at() - 2.0).abs() < 1e-5);
    assert!((p.accel_wet_at() - 2.5).abs() < 1e-5);
    assert_eq!(p.decel_dry_at(), 4.0);
}

#[test]
fn eq5_speed_is_honoured_at_any_frame_rate() {
    // Progress carries from step to step, so 144 Hz, 60 Hz and 24 Hz agree.
    let mut rows = Vec::new();
    for &dt in &[1.0 / 144.0, 1.0 / 60.0, 1.0 / 24.0, 0.25] {
        let mut sim = uniform(1, 400);
        sim.add_water(0, 0, 5.0).unwrap();
        let n = (2.0 / dt as f64).round() as usize;
        for _ in 0..n {
            sim.step(dt).unwrap();
        }
        rows.push(sim.droplets().find(|d| d.velocity > 0.0).unwrap().j as i64);
    }
    for r in &rows {
        assert!((r - rows[0]).abs() <= 1, "rows after 2 s: {rows:?}");
    }
    assert!(rows[0] > 30, "½·4·2² cm = 8 cm = 40 rows, got {}", rows[0]);
}

// ----- eq. 6 ---------------------------------------------------------------

#[test]
fn eq6_merging_with_resting_water_conserves_momentum() {
    let mut sim = uniform(1, 100);
    sim.record_moves(true);
    sim.add_water(0, 0, 2.0).unwrap();
    sim.add_water(0, 12, 0.1).unwrap();
    run(&mut sim, 2.0);
    let moves = sim.take_moves();
    let m = moves.iter().find(|m| m.to == Some((0, 12))).unwrap();
    let v = (m.moved * m.v_before as f64) / (m.moved + 0.1);
    assert!((m.v_after as f64 - v).abs() < 1e-5, "{} vs {v}", m.v_after);
    assert!(m.v_after < m.v_before);
}

#[test]
fn eq6_two_running_droplets_merge_with_momentum_conserved() {
    let mut sim = uniform(1, 300);
    sim.record_moves(true);
    sim.add_water(0, 0, 3.0).unwrap();
    run(&mut sim, 1.0);
    // A second droplet starts from rest ahead of the fast one.
    let j = sim.droplets().find(|d| d.velocity > 0.0).unwrap().j;
    sim.add_water(0, j + 4, 0.5).unwrap();
    run(&mut sim, 2.0);
    let moves = sim.take_moves();
    let merge = moves
        .iter()
        .find(|m| m.target_v_before > 0.0)
        .expect("the fast droplet catches the slow one");
    let p_before = merge.moved * merge.v_before as f64 + merge.target_mass_before * merge.target_v_before as f64;
    let p_after = (merge.moved + merge.target_mass_before) * merge.v_after as f64;
    assert!((p_before - p_after).abs() < 1e-5 * p_before, "{p_before} vs {p_after}");
    assert_eq!(sim.running_count(), 1);
}

// ----- eq. 7 ---------------------------------------------------------------

#[test]
fn eq7_below_dynamic_critical_mass_decelerates_and_stops() {
    let mut sim = uniform(1, 400);
    sim.add_water(0, 0, 0.16).unwrap();
    let mut speeds = Vec::new();
    let mut masses = Vec::new();
    for _ in 0..600 {
        sim.step(H).unwrap();
        let d = sim.droplets().filter(|d| sim.is_running(d.i, d.j)).max_by_key(|d| d.j);
        speeds.push(d.map_or(0.0, |d| d.velocity));
        masses.push(d.map_or(0.0, |d| d.mass));
    }
    assert_eq!(sim.running_count(), 0, "it stopped");
    // Once below m_c^d (0.08 g) with dry glass ahead, v drops by a'_d·h a step.
    let k = masses
        .iter()
        .position(|&m| m > 0.0 && m < 0.08)
        .expect("it went below m_c^d");
    let decel: Vec<f32> = speeds[k..]
        .windows(2)
        .take_while(|w| w[1] > 0.0)
        .map(|w| w[0] - w[1])
        .collect();
    assert!(decel.len() > 3, "it decelerated over several steps");
    for d in &decel[1..] {
        assert!((d - 4.0 * H).abs() < 1e-4, "Δv = {d}, expected {}", 4.0 * H);
    }
    // Before that it sped up.
    assert!(speeds[..k].windows(2).all(|w| w[1] >= w[0] - 1e-6));
}

#[test]
fn eq7_with_water_ahead_a_light_droplet_keeps_going() {
    let mut sim = uniform(1, 200);
    // A stream of 5 mg a point: what it picks up balances what it leaves
    // (eq. 3–4) once its mass is about 0.09 g.
    for j in 8..200 {
        sim.add_water(0, j, 0.005).unwrap();
    }
    sim.add_water(0, 0, 0.16).unwrap();
    let mut dry = uniform(1, 200);
    dry.add_water(0, 0, 0.16).unwrap();
    // Merging with the stream's water at every row holds it near 4 cm/s
    // (eq. 6), so 40 cm take about ten seconds.
    run(&mut sim, 12.0);
    run(&mut dry, 12.0);
    // On dry glass it stops within a few centimetres; with a wet path ahead it
    // follows the water (a_w) all the way off the pane.
    assert_eq!(dry.drained_mass(), 0.0);
    assert_eq!(dry.running_count(), 0);
    assert!(sim.drained_mass() > 0.0);
}

// ----- eq. 11 and §2.3 -----------------------------------------------------

#[test]
fn eq11_radius_from_mass_is_the_spherical_cap_volume() {
    let theta = 60f32.to_radians();
    let r = droplet_radius(0.15, theta);
    // (3·0.15 / (π (2 + 0.125 − 1.5)))^(1/3) = 0.6122 cm.
    assert!((r - 0.6122).abs() < 1e-3, "r = {r}");
    assert!((cap_volume(r, theta) - 0.15).abs() < 1e-6);
    // A hemisphere (θ = 90°): m = 2/3 π r³.
    let r90 = droplet_radius(1.0, std::f32::consts::FRAC_PI_2);
    assert!((2.0 / 3.0 * std::f32::consts::PI * r90.powi(3) - 1.0).abs() < 1e-5);
    assert_eq!(droplet_radius(0.0, theta), 0.0);
    assert_eq!(droplet_radius(f32::NAN, theta), 0.0);
    // Table 1's masses give droplets millimetres to a centimetre across.
    assert!((0.15..0.3).contains(&(2.0 * contact_radius(0.001, theta))));
    assert!((0.9..1.2).contains(&(2.0 * contact_radius(0.15, theta))));
}

#[test]
fn contact_angles_resting_advancing_receding() {
    let mut sim = uniform(5, 200);
    sim.add_water(2, 100, 0.05).unwrap(); // resting, far from the runner
    sim.add_water(2, 0, 0.6).unwrap();
    run(&mut sim, 0.6);
    let p = sim.params().clone();
    let deg = |d: &Droplet| d.contact_angle.to_degrees();
    let resting = sim.droplets().find(|d| d.j == 100).unwrap();
    assert!((deg(&resting) - p.contact_angle_deg).abs() < 1e-3);
    let head = sim.droplets().find(|d| sim.is_running(d.i, d.j)).unwrap();
    assert!(
        (deg(&head) - p.advancing_angle_deg).abs() < 1e-3,
        "head with no water ahead: θ_A"
    );
    let trail: Vec<_> = sim.droplets().filter(|d| d.j < head.j).collect();
    assert!(!trail.is_empty());
    for t in trail {
        assert!(
            (deg(&t) - p.receding_angle_deg).abs() < 1e-3,
            "the stream behind it: θ_R"
        );
    }
    for d in sim.droplets() {
        assert!(
            (d.radius - droplet_radius(d.mass, d.contact_angle)).abs() < 1e-6,
            "eq. 11 per wet point"
        );
    }
}

#[test]
fn contact_angle_of_a_runner_following_water_is_receding() {
    let mut sim = uniform(1, 200);
    for j in 1..200 {
        sim.add_water(0, j, 0.0005).unwrap();
    }
    sim.add_water(0, 0, 0.6).unwrap();
    run(&mut sim, 0.5);
    let head = sim.droplets().find(|d| sim.is_running(d.i, d.j)).unwrap();
    assert!((head.contact_angle.to_degrees() - 50.0).abs() < 1e-3);
}

#[test]
fn droplets_yield_one_per_wet_point() {
    let mut sim = Preset::Fig10.build(3);
    run(&mut sim, 2.0);
    let ds: Vec<Droplet> = sim.droplets().collect();
    assert_eq!(ds.len(), sim.wet_count());
    let mut seen = std::collections::HashSet::new();
    for d in &ds {
        assert!(seen.insert((d.i, d.j)));
        assert!(d.mass > 0.0 && d.mass == sim.mass(d.i, d.j));
        assert!(d.radius > 0.0);
    }
    assert_eq!(runners(&sim).len(), sim.running_count());
}
