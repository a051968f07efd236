//! The paper's figures: the presets that set them up (Table 1, the
//! windshield), what the paper says about Figs. 8–11 checked on the default
//! affinity field at several seeds (one seed could pass by luck), and the
//! field itself.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::sim::*;

mod common;
use common::run;

const SEEDS: std::ops::RangeInclusive<u64> = 1..=6;

/// Spearman's rank correlation (ties take their mean rank).
fn spearman(a: &[f64], b: &[f64]) -> f64 {
    fn ranks(v: &[f64]) -> Vec<f64> {
        let mut idx: Vec<usize> = (0..v.len()).collect();
        idx.sort_by(|&x, &y| v[x].total_cmp(&v[y]));
        let mut r = vec![0.0; v.len()];
        let mut i = 0;
        while i < idx.len() {
            let mut j = i;
            while j + 1 < idx.len() && v[idx[j + 1]] == v[idx[i]] {
                j += 1;
            }
            for &k in &idx[i..=j] {
                r[k] = (i + j) as f64 / 2.0;
            }
            i = j + 1;
        }
        r
    }
    let (ra, rb) = (ranks(a), ranks(b));
    let n = a.len() as f64;
    let (ma, mb) = (ra.iter().sum::<f64>() / n, rb.iter().sum::<f64>() / n);
    let cov: f64 = ra.iter().zip(&rb).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = ra.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = rb.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

/// Rows from `start` down to the lowest wet point within `half` columns of `c`.
fn stream_rows(sim: &Simulation, c: usize, half: usize, start: usize) -> f64 {
    let cols = c.saturating_sub(half)..(c + half + 1).min(sim.width());
    let lowest = (0..sim.height())
        .rev()
        .find(|&j| cols.clone().any(|i| sim.mass(i, j) > 0.0))
        .unwrap_or(start);
    (lowest - start) as f64
}

#[test]
fn fig8_heavier_droplets_make_longer_streams_in_every_column() {
    // Fig. 8's setting: ten droplets of 0.17, 0.22 … 0.62 g, 33 columns
    // apart on one lattice, run until they stop (all have within 30 s).
    let masses: Vec<f64> = (0..10).map(|d| 0.17 + 0.05 * d as f64).collect();
    for seed in SEEDS {
        let mut sim = Simulation::new(360, 400, Params::paper_table1(), seed).unwrap();
        for (d, &m) in masses.iter().enumerate() {
            sim.add_water(15 + 33 * d, 5, m as f32).unwrap();
        }
        run(&mut sim, 30.0);
        assert_eq!(sim.running_count(), 0, "seed {seed}: all stopped");
        assert_eq!(sim.drained_mass(), 0.0, "seed {seed}: none reached the bottom");
        let rows: Vec<f64> = (0..10).map(|d| stream_rows(&sim, 15 + 33 * d, 16, 5)).collect();
        let rho = spearman(&masses, &rows);
        assert!(rho >= 0.9, "seed {seed}: rows {rows:?}, rank correlation {rho:.3}");
    }
}

#[test]
fn fig8_preset_shows_longer_streams_for_heavier_droplets() {
    for seed in SEEDS {
        let mut sim = Preset::Fig8.build(seed);
        let (w, h) = (sim.width(), sim.height());
        // The preset's droplets, right (light) to left (heavy), before they run.
        let mut start: Vec<(usize, usize, f64)> = sim.droplets().map(|d| (d.i, d.j, d.mass as f64)).collect();
        start.sort_by(|a, b| a.2.total_cmp(&b.2));
        assert_eq!(start.len(), 8);
        assert!(
            start.windows(2).all(|p| p[0].0 > p[1].0),
            "heavier to the left: {start:?}"
        );
        run(&mut sim, Preset::Fig8.showcase_seconds());
        let masses: Vec<f64> = start.iter().map(|s| s.2).collect();
        let rows: Vec<f64> = start.iter().map(|&(i, j, _)| stream_rows(&sim, i, 12, j)).collect();
        assert!(
            rows.iter().all(|&r| r > 0.0 && r < (h - 10) as f64),
            "seed {seed}: {rows:?} on {w}×{h}"
        );
        let rho = spearman(&masses, &rows);
        assert!(rho >= 0.9, "seed {seed}: rows {rows:?}, rank correlation {rho:.3}");
    }
}

/// Moves after the first streams have formed: (onto water, total, turns
/// among the moves onto dry glass, moves onto dry glass).
fn fig9_moves(seed: u64) -> (usize, usize, usize, usize) {
    let mut sim = Preset::Fig9.build(seed);
    run(&mut sim, 4.0);
    sim.record_moves(true);
    run(&mut sim, 8.0);
    let (mut wet, mut total, mut turns, mut dry) = (0, 0, 0, 0);
    for m in sim.take_moves() {
        let Some((ti, _)) = m.to else { continue };
        total += 1;
        if m.target_mass_before > 0.0 {
            wet += 1;
        } else {
            dry += 1;
            turns += usize::from(ti != m.from.0);
        }
    }
    (wet, total, turns, dry)
}

#[test]
fn fig9_later_droplets_follow_the_earlier_streams() {
    for seed in SEEDS {
        let (wet, total, _, _) = fig9_moves(seed);
        let sim = {
            let mut s = Preset::Fig9.build(seed);
            run(&mut s, 12.0);
            s
        };
        let wet_share = sim.wet_count() as f64 / (sim.width() * sim.height()) as f64;
        let follow = wet as f64 / total as f64;
        // About 1 % of the pane is wet, yet most moves land on water: the
        // later droplets run down the streams the earlier ones left.
        assert!(total > 500, "seed {seed}: {total} moves");
        assert!(wet_share < 0.05, "seed {seed}: wet share {wet_share:.3}");
        assert!(follow > 0.6, "seed {seed}: {follow:.3} of moves onto water");
    }
}

#[test]
fn fig9_droplets_on_dry_glass_meander() {
    for seed in SEEDS {
        let (_, _, turns, dry) = fig9_moves(seed);
        let share = turns as f64 / dry as f64;
        // Eq. 2 turns a droplet aside where a neighbour's w1·f is larger: with
        // the default field about two moves in five onto dry glass.
        assert!(dry > 100, "seed {seed}: {dry} moves onto dry glass");
        assert!(
            (0.25..0.6).contains(&share),
            "seed {seed}: {share:.3} of dry moves turn"
        );
    }
}

#[test]
fn affinity_field_is_seeded_and_follows_its_parameters() {
    let p = Params::paper_table1();
    let a = Simulation::new(128, 128, p.clone(), 1).unwrap();
    let b = Simulation::new(128, 128, p.clone(), 1).unwrap();
    let c = Simulation::new(128, 128, p.clone(), 2).unwrap();
    assert_eq!(a.affinity_field(), b.affinity_field());
    assert_ne!(a.affinity_field(), c.affinity_field());
    let field = a.affinity_field();
    assert!(field.iter().all(|f| (0.0..=1.0).contains(f)));
    let mean = |f: &[f32]| f.iter().sum::<f32>() / f.len() as f32;
    assert!((mean(field) - p.affinity_mean).abs() < 0.02, "mean {}", mean(field));
    // Point to point, neighbours differ by more than eq. 2's 25 % often.
    let w = 128;
    let turns = (0..w * 127)
        .filter(|k| k % w > 0)
        .filter(|&k| field[k - 1] * 0.8 > field[k])
        .count() as f64
        / (127.0 * 127.0);
    assert!(turns > 0.15, "a neighbour wins eq. 2 at {turns:.3} of points");
    // The mean of f over a path (what eq. 3 feels) varies little: means
    // over 32-point columns scatter about as much as 32 independent points
    // would (a field with its contrast in patches scatters √32 ≈ 6× more).
    let sd = |v: &[f32]| {
        let m = mean(v);
        (v.iter().map(|x| (x - m).powi(2)).sum::<f32>() / v.len() as f32).sqrt()
    };
    let col_means: Vec<f32> = (0..w)
        .map(|i| (0..32).map(|j| field[j * w + i]).sum::<f32>() / 32.0)
        .collect();
    let ratio = sd(&col_means) / (sd(field) / 32f32.sqrt());
    assert!(ratio < 2.0, "column means scatter {ratio:.2}× independent points");
    let dev = |f: &[f32], m: f32| f.iter().map(|v| (v - m).abs()).sum::<f32>() / f.len() as f32;
    let low = Simulation::new(
        128,
        128,
        Params {
            affinity_contrast: 0.1,
            ..p.clone()
        },
        1,
    )
    .unwrap();
    assert!(dev(low.affinity_field(), p.affinity_mean) < dev(field, p.affinity_mean) / 2.0);
    let clean = Simulation::new(
        64,
        64,
        Params {
            affinity_contrast: 0.0,
            ..p
        },
        1,
    )
    .unwrap();
    assert!(clean
        .affinity_field()
        .iter()
        .all(|&f| f == clean.params().affinity_mean));
}

#[test]
fn preset_table1_is_exact() {
    let p = Params::paper_table1();
    assert_eq!(p.angle_deg, 90.0);
    assert_eq!(p.static_critical_mass, 0.15);
    assert_eq!(p.dynamic_critical_mass, 0.08);
    assert_eq!(p.w1, [0.8, 1.0, 0.8]);
    assert_eq!((p.m_min, p.m_max, p.w2), (0.001, 0.1, 0.1));
    assert_eq!((p.accel_dry, p.decel_dry, p.accel_wet), (4.0, 4.0, 5.0));
    assert_eq!(
        (p.contact_angle_deg, p.advancing_angle_deg, p.receding_angle_deg),
        (60.0, 70.0, 50.0)
    );
    // Strict paper mode: nothing beyond the paper.
    assert!(!p.join_on_landing && !p.coalesce);
    assert_eq!((p.rain_rate, p.evaporation_rate), (0.0, 0.0));
    p.validate().unwrap();
}

#[test]
fn preset_windshield_is_fig12() {
    let p = Params::windshield();
    assert_eq!(p.angle_deg, 35.0);
    assert!(p.rain_rate > 0.0 && p.join_on_landing && p.coalesce && p.evaporation_rate > 0.0);
    assert_eq!(p.static_critical_mass, 0.15, "Table 1 at 90°, scaled by the angle");
    p.validate().unwrap();
}

#[test]
fn figure_presets_build_and_run() {
    for preset in Preset::ALL {
        assert_eq!(Preset::from_name(preset.name()), Some(preset));
        let mut sim = preset.build(5);
        let seconds = preset.showcase_seconds().min(4.0);
        run(&mut sim, seconds);
        assert!(sim.wet_count() > 0, "{}", preset.name());
        assert!(
            sim.drained_mass() > 0.0 || sim.wet_count() > 20,
            "{}: water moved",
            preset.name()
        );
    }
}
