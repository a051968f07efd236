//! The screen spans the GPU traces (optics::footprints: the marks'
//! screen quads, the spans that cover them, the gaps between) against the
//! CPU reference's trace: every pixel whose ray meets water or a wiper
//! blade lies in a quad and a span, so copying the pane without water
//! elsewhere changes no pixel; and with little water on the pane, most
//! pixels are left out.

mod common;

use rainpane::optics::footprints;
use rainpane::optics::{caps_from_sim, pane_of, CapGrid, CapSet, Cuboid, SpanSet, Tracer, View};
use rainpane::sim::{Preset, Simulation};

struct Coverage {
    /// Pixels whose ray entered water outside the footprints' quads.
    missed_by_quads: usize,
    water_pixels: usize,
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
    let (mut missed_by_quads, mut water_pixels, mut shaded) = (0, 0, 0);
    for y in 0..h {
        for x in 0..w {
            let in_quad = footprints::covers(&quads, x, y, w, h);
            let in_span = in_spans[(y * w + x) as usize];
            // The spans hold every quad's pixel, and are what the GPU traces.
            assert!(in_span || !in_quad, "({x}, {y}) is in a quad but no span");
            shaded += in_span as usize;
            let (_, info) = tracer.trace(view.primary_ray(x as f32, y as f32, w, h));
            if info.entered_water {
                water_pixels += 1;
                missed_by_quads += !in_quad as usize;
            }
        }
    }
    assert_eq!(covered, shaded as u64, "the spans' pixels, counted");
    Coverage {
        missed_by_quads,
        water_pixels,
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
fn every_pixel_that_sees_water_is_in_a_traced_span() {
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
            "{name}: {} water pixels ({:.0}%), {:.0}% of pixels shaded",
            c.water_pixels,
            100.0 * c.water_pixels as f64 / (w * h) as f64,
            100.0 * c.shaded_share
        );
        assert!(
            c.water_pixels > 100,
            "{name}: too little water to test ({})",
            c.water_pixels
        );
        assert_eq!(
            c.missed_by_quads, 0,
            "{name}: {} pixels see water outside the footprints' quads",
            c.missed_by_quads
        );
    }
}

#[test]
fn little_water_leaves_most_pixels_untraced() {
    let mut sim = Preset::Fig11.build(1);
    sim.scatter(200, 0.003, 0.12).unwrap();
    sim.step(1.0 / 60.0).unwrap();
    let view = View::windowpane().fitted(&sim, 16.0 / 9.0);
    let c = coverage(&sim, &view, 640, 360);
    assert_eq!(c.missed_by_quads, 0);
    // The spans take the traced pixels close to the water's own.
    let water = c.water_pixels as f64 / (640.0 * 360.0);
    eprintln!(
        "{:.1}% water pixels, {:.1}% of pixels shaded",
        100.0 * water,
        100.0 * c.shaded_share
    );
    assert!(c.shaded_share > 0.0);
    assert!(c.shaded_share < 0.25 && c.shaded_share < 2.5 * water);
}

#[test]
fn a_dry_pane_traces_no_pixel() {
    let sim = Preset::Fig11.build_sized(64, 48, 1).unwrap();
    let mut dry = Simulation::new(64, 48, sim.params().clone(), 1).unwrap();
    dry.step(1.0 / 60.0).unwrap();
    let view = View::windowpane().fitted(&dry, 1.0);
    let c = coverage(&dry, &view, 64, 64);
    assert_eq!((c.water_pixels, c.shaded_share), (0, 0.0));
}

#[test]
fn every_pixel_that_sees_a_wiper_blade_is_in_a_traced_span() {
    for seconds in [7.6f32, 7.75, 7.9] {
        let sim = common::wiping(3, seconds);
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
        let marks = footprints::marks(&pane, caps, &[], &blades, view.camera.eye);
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
                    if !footprints::covers(&quads, x, y, w, h) || !in_spans[(y * w + x) as usize] {
                        missed += 1;
                    }
                }
            }
        }
        assert!(blade_pixels > 100, "{seconds} s: {blade_pixels} pixels see a blade");
        assert_eq!(
            missed, 0,
            "{seconds} s: {missed} of {blade_pixels} blade pixels outside the quads or the spans"
        );
    }
}

/// The spans kept from frame to frame (`SpanSet`, fed each frame the quads
/// of the caps that changed, as the renderer feeds it) are those made from
/// all the quads, frame after frame of rain and wipers.
#[test]
fn spans_kept_from_frame_to_frame_are_those_made_anew() {
    let mut sim = common::wiping(5, 2.0);
    let view = View::windshield();
    let (w, h) = (320, 247);
    let mut caps = CapSet::new();
    let mut kept = SpanSet::new();
    let (mut changed_frames, mut redone) = (0, 0);
    for frame in 0..120 {
        common::run(&mut sim, common::H);
        let pane = pane_of(&sim, &view);
        caps.update(&sim);
        let quad = |c: &rainpane::optics::Cap| footprints::quad(&view, &pane, c, w, h);
        if frame == 0 {
            kept.reset(w, h);
            for (slot, c) in caps.slots().iter().enumerate() {
                kept.set(slot as u32, c.as_ref().map(quad).as_ref());
            }
        } else {
            assert!(!caps.full());
            for ch in caps.changes() {
                kept.set(ch.slot, ch.new.as_ref().map(quad).as_ref());
            }
            redone += caps.changes().len();
        }
        changed_frames += kept.finish() as usize;
        let mut quads = Vec::new();
        footprints::quads(&view, &pane, &caps_from_sim(&sim), w, h, &mut quads);
        let mut spans = Vec::new();
        footprints::spans(&quads, w, h, &mut spans);
        assert_eq!(kept.corners(), &spans[..], "frame {frame}: the kept spans differ");
    }
    assert!(
        changed_frames > 10 && redone > 100,
        "{changed_frames} frames changed the spans, {redone} quads redone"
    );
}
