//! Curved glass (`sim::curve`): the patch's geometry, the water obeying the
//! local slope, and bad shapes refused.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::sim::curve::{radii, world_down, Frame};
use rainpane::sim::*;

const H: f32 = 1.0 / 60.0;

fn cylinder(axis: CurveAxis, radius_cm: f32, angle_deg: f32) -> Params {
    Params {
        curve: Curve::Cylinder,
        curve_axis: axis,
        curve_radius_cm: radius_cm,
        angle_deg,
        ..Params::paper_table1()
    }
}

fn car(angle_deg: f32) -> Params {
    Params {
        curve: Curve::Windshield,
        curve_radius_cm: 150.0,
        crown_radius_cm: 600.0,
        angle_deg,
        ..Params::paper_table1()
    }
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    dot(
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]],
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]],
    )
    .sqrt()
}

/// `κ_a x² + κ_d y² + κ_z z² + 2z` of the module docs' quadric.
fn quadric(p: &Params, x: [f64; 3]) -> f64 {
    let [ra, rd] = radii(p);
    let (ka, kd) = (1.0 / ra, 1.0 / rd);
    ka * x[0] * x[0] + kd * x[1] * x[1] + ka.max(kd) * x[2] * x[2] + 2.0 * x[2]
}

fn frames(p: &Params, w: usize, h: usize) -> Vec<((usize, usize), Frame)> {
    let patch = Patch::new(p, w, h).expect("curved");
    (0..h)
        .flat_map(|j| (0..w).map(move |i| (i, j)))
        .map(|(i, j)| ((i, j), patch.frame(i, j)))
        .collect()
}

#[test]
fn the_lattice_lies_on_the_glass_with_true_lengths_and_an_orthonormal_frame() {
    let (w, h) = (120, 90);
    for p in [
        cylinder(CurveAxis::Across, 20.0, 60.0),
        cylinder(CurveAxis::Down, 15.0, 60.0),
        car(35.0),
        Params {
            curve_radius_cm: 500.0,
            crown_radius_cm: 60.0,
            ..car(35.0)
        },
    ] {
        let patch = Patch::new(&p, w, h).unwrap();
        let pitch = p.pitch_cm as f64;
        for ((i, j), f) in frames(&p, w, h) {
            let scale = f.point.iter().fold(1.0f64, |a, v| a.max(v.abs()));
            assert!(
                quadric(&p, f.point).abs() < 1e-9 * scale,
                "{:?} at ({i}, {j}) is off the glass",
                p.curve
            );
            for (a, b) in [(f.along_i, f.along_j), (f.along_i, f.normal), (f.along_j, f.normal)] {
                assert!(dot(a, b).abs() < 1e-9);
            }
            for v in [f.along_i, f.along_j, f.normal] {
                assert!((dot(v, v) - 1.0).abs() < 1e-9);
            }
            // The normal is the quadric's gradient's direction, outwards.
            let [ra, rd] = radii(&p);
            let g = [
                f.point[0] / ra,
                f.point[1] / rd,
                (1.0 / ra).max(1.0 / rd) * f.point[2] + 1.0,
            ];
            let gn = dot(g, g).sqrt();
            assert!((dot(g, f.normal) / gn - 1.0).abs() < 1e-9);
            // Neighbours are one stretched pitch apart along the glass.
            if i + 1 < w && j + 1 < h {
                let (fi, fj) = (patch.frame(i + 1, j), patch.frame(i, j + 1));
                let si = (f.stretch[0] + fi.stretch[0]) / 2.0;
                let sj = (f.stretch[1] + fj.stretch[1]) / 2.0;
                assert!((dist(f.point, fi.point) / (si * pitch) - 1.0).abs() < 1e-4);
                assert!((dist(f.point, fj.point) / (sj * pitch) - 1.0).abs() < 1e-4);
            }
        }
        if p.curve == Curve::Cylinder {
            assert_eq!(patch.area_share(), 1.0, "a cylinder is the flat pane rolled up");
        } else {
            assert!((0.99..1.0).contains(&patch.area_share()), "{}", patch.area_share());
        }
    }
}

#[test]
fn the_principal_radii_at_the_centre_are_the_parameters() {
    let (w, h) = (200, 200);
    let p = car(35.0);
    let patch = Patch::new(&p, w, h).unwrap();
    let pitch = p.pitch_cm as f64;
    // The normal turns by pitch / R per pitch.
    let turn = |a: Frame, b: Frame| dist(a.normal, b.normal) / pitch;
    let (c, ci, cj) = (patch.frame(100, 100), patch.frame(101, 100), patch.frame(100, 101));
    assert!((1.0 / turn(c, ci) / 150.0 - 1.0).abs() < 1e-3);
    assert!((1.0 / turn(c, cj) / 600.0 - 1.0).abs() < 1e-3);
}

#[test]
fn flat_glass_has_no_patch_and_runs_the_papers_arithmetic() {
    let p = Params::paper_table1();
    assert!(Patch::new(&p, 10, 10).is_none());
    assert!(p.paper_force());
    assert!(!cylinder(CurveAxis::Down, 1.0e6, 90.0).paper_force());
}

/// What a run of rain gives: moves run, the wet share, the drained mass.
fn rain_figures(p: &Params, seed: u64) -> [f64; 3] {
    let (w, h) = (128, 96);
    let mut sim = Simulation::new(w, h, p.clone(), seed).unwrap();
    sim.record_moves(true);
    let mut moves = 0usize;
    for _ in 0..2_000 {
        sim.step(H).unwrap();
        moves += sim.take_moves().len();
    }
    sim.check_books().unwrap();
    [
        moves as f64,
        sim.wet_count() as f64 / (w * h) as f64,
        sim.drained_mass(),
    ]
}

#[test]
fn a_cylinder_of_very_large_radius_behaves_as_the_flat_pane() {
    let flat = Params {
        angle_deg: 60.0,
        rain_rate: 3_000.0,
        ..Params::windowpane_rain()
    };
    let mut sums = [[0.0; 3]; 2];
    for seed in 1..=10 {
        for (k, p) in [
            flat.clone(),
            Params {
                curve: Curve::Cylinder,
                curve_axis: CurveAxis::Down,
                curve_radius_cm: 1.0e6,
                ..flat.clone()
            },
        ]
        .iter()
        .enumerate()
        {
            let f = rain_figures(p, seed);
            for q in 0..3 {
                sums[k][q] += f[q] / 10.0;
            }
        }
    }
    for (q, what) in ["moves run", "wet share", "drained mass"].iter().enumerate() {
        let (a, b) = (sums[0][q], sums[1][q]);
        eprintln!("{what}: flat {a}, cylinder of 10 km {b}");
        assert!(a > 0.0, "{what}: the flat pane's rain must give some");
        assert!((b / a - 1.0).abs() < 0.05, "{what}: flat {a}, cylinder {b}");
    }
}

/// A crest across the pane: a level cylinder with its axis along `i`, the
/// crest between rows 99 and 100.
fn crest(seed: u64) -> (Simulation, usize) {
    let p = cylinder(CurveAxis::Across, 40.0, 0.0);
    let sim = Simulation::new(100, 200, p, seed).unwrap();
    (sim, 100)
}

#[test]
fn at_the_crest_a_droplet_too_heavy_for_a_vertical_pane_rests() {
    let (mut sim, crest_row) = crest(5);
    let m = Params::paper_table1().static_critical_mass * 1.5;
    sim.add_water(50, crest_row, m).unwrap();
    for _ in 0..600 {
        sim.step(H).unwrap();
    }
    assert_eq!(sim.running_count(), 0);
    assert!((sim.mass(50, crest_row) - m).abs() < 1e-6);
}

#[test]
fn on_a_flank_a_droplet_runs_away_from_the_crest_and_never_crosses_it() {
    for (row, away) in [(160usize, 1i64), (40, -1)] {
        for seed in 1..=5 {
            let (mut sim, crest_row) = crest(seed);
            sim.record_moves(true);
            sim.add_water(50, row, 1.0).unwrap();
            let mut moves = Vec::new();
            for _ in 0..1_200 {
                sim.step(H).unwrap();
                moves.extend(sim.take_moves());
            }
            assert!(moves.len() >= 20, "it runs: {} moves", moves.len());
            let flank = |j: usize| if away > 0 { j >= crest_row } else { j < crest_row };
            for m in &moves {
                let (_, j) = m.from;
                assert!(flank(j), "crossed the crest at row {j}");
                if let Some((_, tj)) = m.to {
                    assert!(
                        flank(tj) && (tj as i64 - j as i64) * away >= 0,
                        "a move back towards the crest"
                    );
                }
            }
        }
    }
}

#[test]
fn a_droplet_heads_along_the_projected_gravity_where_it_starts() {
    // A bus's window curved across, inclined: gravity's share leans
    // outwards on the flanks.
    let p = cylinder(CurveAxis::Down, 30.0, 45.0);
    let (w, h, i0, j0) = (240, 200, 195, 20);
    let patch = Patch::new(&p, w, h).unwrap();
    let (g, _) = patch.gravity_at(i0, j0, world_down(&p));
    let expected = g[0].atan2(g[1]).to_degrees();
    assert!(expected > 15.0, "the flank leans the force sideways: {expected}°");
    let mut sum = [0.0f64; 2];
    for seed in 1..=10 {
        let mut sim = Simulation::new(w, h, p.clone(), seed).unwrap();
        sim.record_moves(true);
        sim.add_water(i0, j0, 1.0).unwrap();
        let mut moves = Vec::new();
        for _ in 0..1_200 {
            sim.step(H).unwrap();
            moves.extend(sim.take_moves());
            if moves.len() >= 20 {
                break;
            }
        }
        assert!(moves.len() >= 20, "seed {seed}: {} moves", moves.len());
        let last = moves[19].to.unwrap_or(moves[19].from);
        let (di, dj) = (last.0 as f64 - i0 as f64, last.1 as f64 - j0 as f64);
        let n = di.hypot(dj);
        sum = [sum[0] + di / n, sum[1] + dj / n];
    }
    let mean = sum[0].atan2(sum[1]).to_degrees();
    eprintln!("mean heading over 20 rows {mean}°, projected gravity {expected}°");
    assert!(
        (mean - expected).abs() < 20.0,
        "mean heading {mean}°, projected gravity {expected}°"
    );
}

#[test]
fn on_a_windshield_water_runs_down_and_a_head_wind_drives_it_up_and_over() {
    let (w, h) = (240, 150);
    let drained_through = |p: Params| {
        let mut sim = Simulation::new(w, h, p, 3).unwrap();
        sim.record_moves(true);
        sim.scatter(600, 0.05, 0.4).unwrap();
        let (mut top, mut bottom) = (0, 0);
        for _ in 0..1_800 {
            sim.step(H).unwrap();
            for m in sim.take_moves().iter().filter(|m| m.to.is_none()) {
                match m.from.1 {
                    0 => top += 1,
                    j if j == h - 1 => bottom += 1,
                    _ => {}
                }
            }
        }
        (top, bottom)
    };
    let (top, bottom) = drained_through(car(35.0));
    eprintln!("still air: {top} over the top, {bottom} off the bottom");
    assert!(
        bottom > 10 && top == 0,
        "still air: {top} over the top, {bottom} off the bottom"
    );
    let (top, bottom) = drained_through(Params {
        wind_kmh: 130.0,
        wind_dir_deg: 180.0,
        ..car(35.0)
    });
    eprintln!("head wind: {top} over the top, {bottom} off the bottom");
    assert!(top > bottom, "head wind: {top} over the top, {bottom} off the bottom");
}

#[test]
fn the_ledger_holds_on_a_windshield_with_rain_wipers_and_wind() {
    let p = Params {
        rain_rate: 3_000.0,
        wiper: WiperMode::Low,
        wind_kmh: 60.0,
        humidity: 0.5,
        mist: 0.3,
        ..car(35.0).with_weather()
    };
    let mut sim = Simulation::new(240, 150, p, 9).unwrap();
    for _ in 0..3_000 {
        sim.step(H).unwrap();
    }
    sim.check_books().unwrap();
    let fed = sim.fed_mass();
    let books = sim.total_mass() + sim.drained_mass() + sim.evaporated_mass();
    assert!(fed > 0.5, "it rained: {fed} g");
    assert!(
        (fed - books).abs() < 1e-6,
        "fed {fed}, on glass + drained + evaporated {books}"
    );
}

#[test]
fn rain_lands_uniformly_over_the_glass() {
    // On a strongly crowned patch the cells far from the centre's ring are
    // smaller, and fewer drops land on each.
    let p = Params {
        curve: Curve::Windshield,
        curve_radius_cm: 12.0,
        crown_radius_cm: 40.0,
        angle_deg: 60.0,
        rain_rate: 1.0e5,
        rain_mass_min: 1.0e-5,
        rain_mass_max: 1.0e-5,
        ..Params::paper_table1()
    };
    let (w, h) = (80, 100);
    let patch = Patch::new(&p, w, h).unwrap();
    let rows = |r: std::ops::Range<usize>| r.flat_map(|j| (0..w).map(move |i| (i, j)));
    let area = |r: std::ops::Range<usize>| rows(r).map(|(i, j)| patch.cell_area(i, j)).sum::<f64>();
    let (edge_area, middle_area) = (area(0..10), area(45..55));
    assert!(edge_area < 0.92 * middle_area, "edge {edge_area}, middle {middle_area}");
    let mut sim = Simulation::new(w, h, p, 2).unwrap();
    for _ in 0..5 {
        sim.step(1.0).unwrap();
    }
    let expected = 1.0e5 * (w * h) as f64 * 0.04 * 1e-4 * patch.area_share() * 5.0;
    let got = sim.raindrops() as f64;
    eprintln!("{got} drops, expected about {expected:.0}");
    assert!(
        (got / expected - 1.0).abs() < 0.05,
        "{got} drops, expected about {expected}"
    );
    let water = |r: std::ops::Range<usize>| rows(r).map(|(i, j)| sim.mass(i, j) as f64).sum::<f64>();
    let (ratio, expected) = (water(0..10) / water(45..55), edge_area / middle_area);
    eprintln!("edge/middle water {ratio}, cells {expected}");
    assert!(
        (ratio - expected).abs() < 0.06,
        "edge/middle water {ratio}, cells {expected}"
    );
}

#[test]
fn shapes_the_pane_cannot_take_are_refused_by_name_and_change_nothing() {
    let (w, h) = (200, 100); // 40 × 20 cm
    let refused = |p: Params| match Simulation::new(w, h, p, 1) {
        Err(SimError::InvalidParam { name, .. }) => name,
        other => panic!("expected a refusal, got {other:?}"),
    };
    // Half of 40 cm across at 12 cm turns past 90°.
    assert_eq!(refused(cylinder(CurveAxis::Down, 12.0, 60.0)), "curve_radius_cm");
    assert_eq!(refused(cylinder(CurveAxis::Down, f32::NAN, 60.0)), "curve_radius_cm");
    assert_eq!(refused(cylinder(CurveAxis::Down, 0.0, 60.0)), "curve_radius_cm");
    assert_eq!(
        refused(Params {
            crown_radius_cm: f32::INFINITY,
            ..car(35.0)
        }),
        "crown_radius_cm"
    );
    assert_eq!(
        refused(Params {
            crown_radius_cm: 5.0,
            ..car(35.0)
        }),
        "crown_radius_cm"
    );
    // The crown turns the glass about ±(10 cm / 15 cm): past vertical at
    // the bottom when raked at 60°, past level at the top at 20°.
    let crowned = |angle| Params {
        crown_radius_cm: 15.0,
        curve_radius_cm: 300.0,
        ..car(angle)
    };
    assert_eq!(refused(crowned(60.0)), "angle_deg");
    assert_eq!(refused(crowned(20.0)), "angle_deg");
    Simulation::new(w, h, crowned(45.0), 1).expect("raked between");
    // A live change refused leaves the pane as it was.
    let mut sim = Simulation::new(w, h, car(35.0), 1).unwrap();
    sim.scatter(50, 0.01, 0.1).unwrap();
    let before = sim.snapshot();
    assert!(sim.set_params(cylinder(CurveAxis::Down, 12.0, 60.0)).is_err());
    assert!(sim.set_params(crowned(60.0)).is_err());
    assert_eq!(sim.snapshot(), before);
}

#[test]
fn a_snapshot_carries_the_shape_and_one_from_before_curves_loads_flat() {
    let mut sim = Simulation::new(120, 90, car(35.0), 4).unwrap();
    sim.scatter(200, 0.01, 0.3).unwrap();
    for _ in 0..100 {
        sim.step(H).unwrap();
    }
    let mut back = Simulation::restore(&sim.snapshot()).unwrap();
    assert_eq!(back.params(), sim.params());
    for _ in 0..300 {
        sim.step(H).unwrap();
        back.step(H).unwrap();
    }
    assert_eq!(back.snapshot(), sim.snapshot());
    // Version 4 had no curve: its bytes are version 5's less the curve's 10
    // (after the retention byte), re-summed.
    let flat = Simulation::new(16, 16, Params::paper_table1(), 1).unwrap().snapshot();
    let moved = Simulation::new(
        16,
        16,
        Params {
            curve_radius_cm: 7.0,
            ..Params::paper_table1()
        },
        1,
    )
    .unwrap()
    .snapshot();
    // 150 and 7 first differ in the radius's third byte, after the curve's own.
    let at = flat.iter().zip(&moved).position(|(a, b)| a != b).unwrap() - 3;
    let mut old = Simulation::new(16, 16, car(35.0), 1).unwrap().snapshot();
    old.drain(at..at + 10);
    old[12..16].copy_from_slice(&4u32.to_le_bytes());
    let n = old.len();
    let sum = old[..n - 8].iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    });
    old[n - 8..].copy_from_slice(&sum.to_le_bytes());
    let loaded = Simulation::restore(&old).unwrap();
    assert_eq!(loaded.params().curve, Curve::Flat);
    assert_eq!(loaded.params().angle_deg, 35.0);
}
