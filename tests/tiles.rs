//! The screen tiles the GPU traces (optics::tiles) and the footprints'
//! screen quads that mask them (optics::footprints) against the CPU
//! reference's trace: every pixel whose ray meets water lies in a traced
//! tile and in a quad, so copying the pane without water elsewhere changes
//! no pixel; and with little water on the pane, most pixels are left out.

use rainpane::optics::footprints;
use rainpane::optics::tiles::{runs_as_triangles, Occupancy, TileMap, CELLS_PER_POINT, TILE_PX};
use rainpane::optics::{caps_from_sim, pane_of, CapGrid, Cuboid, Tracer, View};
use rainpane::sim::{Preset, Simulation};
use std::collections::HashSet;

struct Coverage {
    /// Pixels whose ray entered water outside the traced tiles, and
    /// outside the footprints' quads.
    missed: usize,
    missed_by_quads: usize,
    water_pixels: usize,
    traced_share: f64,
    /// Pixels in the spans: those the GPU traces.
    shaded_share: f64,
}

fn coverage(sim: &Simulation, view: &View, w: u32, h: u32) -> Coverage {
    let pane = pane_of(sim, view);
    let caps = caps_from_sim(sim);
    let grid = CapGrid::new(caps.clone(), pane.width_cm, pane.height_cm);
    let cuboid = Cuboid::test_pattern(16);
    let linear = cuboid.linear();
    let tracer = Tracer::new(view, pane, &linear, |a, b| grid.highest_at(a, b).copied());
    let map = TileMap::new(view, &pane, w, h);
    let mut occupancy = Occupancy::new(
        sim.width() * CELLS_PER_POINT,
        sim.height() * CELLS_PER_POINT,
        pane.width_cm,
        pane.height_cm,
    );
    occupancy.fill(&caps);
    let mut tiles = Vec::new();
    map.select(&occupancy, &mut tiles);
    let traced: HashSet<[u16; 2]> = tiles.iter().copied().collect();
    let mut quads = Vec::new();
    footprints::quads(view, &pane, &caps, w, h, &mut quads);
    let mut spans = Vec::new();
    let covered = footprints::spans(&quads, w, h, &mut spans);
    let in_spans = span_pixels(&spans, w, h);
    assert!(spans.chunks(6).all(|s| s[0][0] % 2 == 0), "spans start on even pixels");
    // The gaps and the spans together: every pixel once.
    let mut gaps = Vec::new();
    footprints::gaps(&spans, w, h, &mut gaps);
    let in_gaps = span_pixels(&gaps, w, h);
    assert!(
        in_spans.iter().zip(&in_gaps).all(|(s, g)| s != g),
        "spans and gaps tile the frame"
    );
    let (mut missed, mut missed_by_quads, mut water_pixels, mut shaded) = (0, 0, 0, 0);
    for y in 0..h {
        for x in 0..w {
            let in_tile = traced.contains(&[(x / TILE_PX) as u16, (y / TILE_PX) as u16]);
            let in_quad = footprints::covers(&quads, x, y, w, h);
            let in_span = in_spans[(y * w + x) as usize];
            // The spans hold every quad's pixel, and are what the GPU traces.
            assert!(in_span || !in_quad, "({x}, {y}) is in a quad but no span");
            shaded += in_span as usize;
            let (_, info) = tracer.trace(view.primary_ray(x as f32, y as f32, w, h));
            if info.entered_water {
                water_pixels += 1;
                missed += !in_tile as usize;
                missed_by_quads += !in_quad as usize;
            }
        }
    }
    assert_eq!(covered, shaded as u64, "the spans' pixels, counted");
    let all = map.tiles().0 * map.tiles().1;
    Coverage {
        missed,
        missed_by_quads,
        water_pixels,
        traced_share: tiles.len() as f64 / all as f64,
        shaded_share: shaded as f64 / (w * h) as f64,
    }
}

/// Which pixels the spans' triangles cover, each at most once.
fn span_pixels(spans: &[[u16; 2]], w: u32, h: u32) -> Vec<bool> {
    let mut on = vec![false; (w * h) as usize];
    for s in spans.chunks(6) {
        let (x0, y0, x1, y1) = (s[0][0] as u32, s[0][1] as u32, s[5][0] as u32, s[5][1] as u32);
        assert!(x0 < x1 && x1 <= w && y0 < y1 && y1 <= h);
        for y in y0..y1 {
            for x in x0..x1 {
                assert!(!on[(y * w + x) as usize], "({x}, {y}) in two spans");
                on[(y * w + x) as usize] = true;
            }
        }
    }
    on
}

fn run(preset: Preset, seconds: f32) -> Simulation {
    let mut sim = preset.build(3);
    for _ in 0..(seconds * 60.0) as usize {
        sim.step(1.0 / 60.0).unwrap();
    }
    sim
}

#[test]
fn every_pixel_that_sees_water_is_in_a_traced_tile() {
    let fig11 = run(Preset::Fig11, 10.0);
    let fig12 = run(Preset::Fig12, 5.0);
    let rain = run(Preset::Rain, 8.0);
    let cases = [
        (
            "fig11 16:9",
            &fig11,
            View::windowpane().fitted(&fig11, 16.0 / 9.0),
            320,
            180,
        ),
        ("fig11 unfitted", &fig11, View::windowpane(), 256, 256),
        (
            "fig12 windshield 35°",
            &fig12,
            View::windshield().fitted(&fig12, 4.0 / 3.0),
            240,
            180,
        ),
        ("rain 3:4", &rain, View::windowpane().fitted(&rain, 0.75), 180, 240),
    ];
    for (name, sim, view, w, h) in cases {
        let c = coverage(sim, &view, w, h);
        eprintln!(
            "{name}: {} water pixels ({:.0}%), {:.0}% of tiles traced, {:.0}% of pixels shaded",
            c.water_pixels,
            100.0 * c.water_pixels as f64 / (w * h) as f64,
            100.0 * c.traced_share,
            100.0 * c.shaded_share
        );
        assert!(
            c.water_pixels > 100,
            "{name}: too little water to test ({})",
            c.water_pixels
        );
        assert_eq!(
            c.missed, 0,
            "{name}: {} pixels see water outside the traced tiles",
            c.missed
        );
        assert_eq!(
            c.missed_by_quads, 0,
            "{name}: {} pixels see water outside the footprints' quads",
            c.missed_by_quads
        );
    }
}

#[test]
fn little_water_leaves_most_tiles_untraced() {
    let mut sim = Preset::Fig11.build(1);
    sim.scatter(200, 0.003, 0.12).unwrap();
    sim.step(1.0 / 60.0).unwrap();
    let view = View::windowpane().fitted(&sim, 16.0 / 9.0);
    let c = coverage(&sim, &view, 640, 360);
    assert_eq!((c.missed, c.missed_by_quads), (0, 0));
    assert!(c.traced_share < 0.3, "{:.0}% of tiles traced", 100.0 * c.traced_share);
    assert!(c.traced_share > 0.0);
    // The spans take the traced pixels close to the water's own.
    let water = c.water_pixels as f64 / (640.0 * 360.0);
    eprintln!(
        "{:.1}% water pixels, {:.1}% of tiles traced, {:.1}% of pixels shaded",
        100.0 * water,
        100.0 * c.traced_share,
        100.0 * c.shaded_share
    );
    assert!(c.shaded_share < 0.8 * c.traced_share && c.shaded_share < 2.5 * water);
}

#[test]
fn a_dry_pane_traces_no_tile() {
    let sim = Preset::Fig11.build_sized(64, 48, 1).unwrap();
    let mut dry = Simulation::new(64, 48, sim.params().clone(), 1).unwrap();
    dry.step(1.0 / 60.0).unwrap();
    let view = View::windowpane().fitted(&dry, 1.0);
    let c = coverage(&dry, &view, 64, 64);
    assert_eq!((c.water_pixels, c.traced_share), (0, 0.0));
}

#[test]
fn tile_runs_become_one_quad_each() {
    let tiles = [[0, 0], [1, 0], [2, 0], [5, 0], [1, 3]];
    let mut out = Vec::new();
    runs_as_triangles(&tiles, &mut out);
    assert_eq!(
        out,
        [
            [0, 0],
            [3, 0],
            [0, 1],
            [0, 1],
            [3, 0],
            [3, 1], // tiles 0..3 of row 0
            [5, 0],
            [6, 0],
            [5, 1],
            [5, 1],
            [6, 0],
            [6, 1], // tile 5
            [1, 3],
            [2, 3],
            [1, 4],
            [1, 4],
            [2, 3],
            [2, 4], // tile 1 of row 3
        ]
    );
    runs_as_triangles(&[], &mut out);
    assert!(out.is_empty());
}

#[test]
fn every_pixel_that_sees_a_wiper_blade_is_in_a_traced_tile() {
    for seconds in [7.6f32, 7.75, 7.9] {
        let mut sim = Preset::Fig12.build(3);
        let p = rainpane::sim::Params {
            wiper: rainpane::sim::WiperMode::High,
            ..sim.params().clone()
        };
        sim.set_params(p).unwrap();
        for _ in 0..(seconds * 60.0) as usize {
            sim.step(1.0 / 60.0).unwrap();
        }
        let view = View::windshield();
        let (w, h) = (256, 198);
        let pane = pane_of(&sim, &view);
        let caps = caps_from_sim(&sim);
        let grid = CapGrid::new(caps.clone(), pane.width_cm, pane.height_cm);
        let cuboid = Cuboid::test_pattern(16);
        let linear = cuboid.linear();
        let blades = sim.wiper_blades();
        let plain = Tracer::new(&view, pane, &linear, |a, b| grid.highest_at(a, b).copied());
        let wiped = Tracer::new(&view, pane, &linear, |a, b| grid.highest_at(a, b).copied())
            .with_wipers(blades.clone(), glam::Vec3::ONE);
        let mut marks = caps.clone();
        marks.extend(
            rainpane::optics::wipers::footprints(&pane, &blades, view.camera.eye)
                .into_iter()
                .map(|(a, b, r)| rainpane::optics::Cap {
                    a,
                    b,
                    r,
                    z0: 0.0,
                    foot: r,
                }),
        );
        let map = TileMap::new(&view, &pane, w, h);
        let mut occupancy = Occupancy::new(
            sim.width() * CELLS_PER_POINT,
            sim.height() * CELLS_PER_POINT,
            pane.width_cm,
            pane.height_cm,
        );
        occupancy.fill(&marks);
        let mut tiles = Vec::new();
        map.select(&occupancy, &mut tiles);
        let traced: HashSet<[u16; 2]> = tiles.iter().copied().collect();
        let mut quads = Vec::new();
        footprints::quads(&view, &pane, &marks, w, h, &mut quads);
        let mut spans = Vec::new();
        footprints::spans(&quads, w, h, &mut spans);
        let in_spans = span_pixels(&spans, w, h);
        let (mut blade_pixels, mut missed) = (0, 0);
        for y in 0..h {
            for x in 0..w {
                let d = view.primary_ray(x as f32, y as f32, w, h);
                if plain.trace(d).0 != wiped.trace(d).0 {
                    blade_pixels += 1;
                    let in_tile = traced.contains(&[(x / TILE_PX) as u16, (y / TILE_PX) as u16]);
                    if !in_tile || !footprints::covers(&quads, x, y, w, h) || !in_spans[(y * w + x) as usize] {
                        missed += 1;
                    }
                }
            }
        }
        assert!(blade_pixels > 100, "{seconds} s: {blade_pixels} pixels see a blade");
        assert_eq!(
            missed, 0,
            "{seconds} s: {missed} of {blade_pixels} blade pixels outside the traced tiles, the quads or the spans"
        );
    }
}
