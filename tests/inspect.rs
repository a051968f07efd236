//! The ray inspector's record (Fig. 6): `Tracer::trace_path`, the
//! CPU reference's own trace, interface by interface.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::optics::{caps_from_sim, pane_of, CapGrid, Cuboid, Surface, Tracer, View};
use rainpane::sim::{Params, Simulation};

fn pane_with(drop_g: Option<f32>) -> Simulation {
    let mut sim = Simulation::new(256, 198, Params::paper_table1(), 1).unwrap();
    if let Some(m) = drop_g {
        sim.add_water(128, 99, m).unwrap();
    }
    sim
}

#[test]
fn a_dry_pixel_refracts_twice_and_reaches_the_front_face() {
    let sim = pane_with(None);
    let view = View::windowpane();
    let pane = pane_of(&sim, &view);
    let cuboid = Cuboid::test_pattern(64);
    let lin = cuboid.linear();
    let tracer = Tracer::new(&view, pane, &lin, |_, _| None);
    let (colour, info, events) = tracer.trace_path(view.primary_ray(128.0, 99.0, 256, 198));
    assert_eq!(events.len(), 2, "{events:?}");
    assert_eq!((events[0].surface, events[1].surface), (Surface::S1, Surface::S2));
    assert!(events.iter().all(|e| !e.reflected && !e.tir()));
    // Snell at S1: sin θ1 = n sin θ2; straight on, both near zero.
    let e = &events[0];
    let (s1, s2) = (
        e.incidence_deg.to_radians().sin(),
        e.refraction_deg.unwrap().to_radians().sin(),
    );
    assert!((s1 - 1.5 * s2).abs() < 1e-4, "Snell: {s1} vs 1.5 × {s2}");
    assert!(
        e.reflectance > 0.03 && e.reflectance < 0.05,
        "R at normal incidence, glass: {}",
        e.reflectance
    );
    assert_eq!(
        tracer.face_at(info.end_pos, info.end_dir).0,
        rainpane::optics::Face::Front
    );
    // The same trace as the renderer's.
    assert_eq!(colour, tracer.trace(view.primary_ray(128.0, 99.0, 256, 198)).0);
}

#[test]
fn rays_near_a_droplets_rim_are_totally_reflected_at_its_surface() {
    let sim = pane_with(Some(0.3));
    let view = View::windowpane();
    let pane = pane_of(&sim, &view);
    let grid = CapGrid::new(caps_from_sim(&sim), pane.width_cm, pane.height_cm);
    let cuboid = Cuboid::test_pattern(64);
    let lin = cuboid.linear();
    let tracer = Tracer::new(&view, pane, &lin, |a, b| grid.highest_at(a, b).copied());
    let (w, h) = (512, 396);
    // Across the droplet, through its middle row.
    let (mut wet, mut tir_cols, mut centre_tir) = (Vec::new(), Vec::new(), None);
    for x in 0..w {
        let (_, info, events) = tracer.trace_path(view.primary_ray(x as f32, (h / 2) as f32, w, h));
        if !info.entered_water {
            continue;
        }
        wet.push(x);
        if events.iter().any(|e| e.surface == Surface::Cap && e.tir()) {
            tir_cols.push(x);
        }
        if x == w / 2 {
            centre_tir = Some(events.iter().any(|e| e.tir()));
        }
    }
    assert!(wet.len() > 10, "the droplet spans {} columns", wet.len());
    assert!(!tir_cols.is_empty(), "some rays near the rim are totally reflected");
    let (first, last) = (wet[0], *wet.last().unwrap());
    let near_rim = tir_cols
        .iter()
        .filter(|&&x| x - first < (last - first) / 4 || last - x < (last - first) / 4)
        .count();
    assert!(
        near_rim * 2 >= tir_cols.len(),
        "TIR happens near the rim: {tir_cols:?} within {first}..{last}"
    );
    assert_eq!(centre_tir, Some(false), "through the middle the ray refracts out");
}

#[test]
fn the_move_log_records_eq2s_weighing_and_the_choice_follows_it() {
    use rainpane::sim::Preset;
    let mut sim = Preset::Fig8.build(3);
    sim.record_moves(true);
    let mut dry_moves = 0;
    for _ in 0..240 {
        sim.step(1.0 / 60.0).unwrap();
        for m in sim.take_moves() {
            let Some((ti, _)) = m.to else { continue };
            let cands: Vec<_> = m.candidates.iter().flatten().collect();
            assert!(!cands.is_empty() && cands.iter().any(|c| c.i == ti), "{m:?}");
            assert_eq!(m.water_ahead, cands.iter().any(|c| c.wet));
            if !m.water_ahead {
                dry_moves += 1;
                let best = cands.iter().map(|c| c.d).fold(f32::MIN, f32::max);
                let chosen = cands.iter().find(|c| c.i == ti).unwrap();
                assert_eq!(chosen.d, best, "eq. 2 takes the largest w1·f: {m:?}");
            }
            assert!(m.affinity >= 0.0 && m.affinity <= 1.0);
            let res = rainpane::sim::residual_mass(m.mass_before, m.affinity as f64, sim.params());
            assert!((m.residual - res).abs() < 1e-12, "eq. 3 with the recorded f");
        }
    }
    assert!(dry_moves > 50, "{dry_moves} moves onto dry glass");
}
