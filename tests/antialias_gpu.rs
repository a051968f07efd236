//! The GPU's anti-aliasing (`Renderer::set_antialias`, the page's default)
//! against the CPU reference drawing the same (`Sampling::Covered`), and
//! both against the ground truth of 4 × 4 rays a pixel: the rained-on window
//! (its lens makes the picture in layers), the windshield with its wipers
//! mid-sweep, and fog beaded on S1. GPU and CPU within the bounds every GPU
//! comparison keeps (mean 2/255, 99th percentile 16/255); the GPU's picture
//! nearer the truth than one ray a pixel.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::gpu::with_gpu;

use rainpane::optics::image_error::ImageError;
use rainpane::optics::{render_reference_sampled, Cuboid, Sampling, StreetScene, TimeOfDay, View};
use rainpane::pane::param_values::Value;
use rainpane::pane::{Background, RainPane};
use rainpane::sim::{Preset, Simulation};

fn pane(preset: Preset, params: &[(&str, Value)], seconds: f32) -> RainPane {
    let mut pane = RainPane::new(preset, 1, Background::Test).unwrap();
    let mut pairs = vec![("scene".to_string(), Value::Text("day".into()))];
    pairs.extend(params.iter().map(|(k, v)| (k.to_string(), v.clone())));
    pane.set_params(pairs).unwrap();
    pane.finish_scene();
    pane.step((seconds * 60.0).round() as usize).unwrap();
    pane
}

fn check(name: &str, pane: &RainPane) {
    check_state(name, pane.simulation(), pane.preset_view(), pane.cuboid());
}

fn check_state(name: &str, sim: &Simulation, view: &View, cuboid: &Cuboid) {
    let (w, h) = (320, 180);
    let gpu = |aa: bool| {
        with_gpu(|g| {
            g.renderer().set_antialias(aa);
            g.render(sim, view, cuboid, w, h)
        })
        .unwrap()
    };
    let (one, aa) = (gpu(false), gpu(true));
    let cpu = render_reference_sampled(sim, view, cuboid, None, w, h, Sampling::Covered);
    let truth = render_reference_sampled(sim, view, cuboid, None, w, h, Sampling::Grid(4));
    let against_cpu = ImageError::between(&aa, &cpu).unwrap();
    let (one_off, aa_off) = (
        ImageError::between(&one, &truth).unwrap(),
        ImageError::between(&aa, &truth).unwrap(),
    );
    eprintln!("{name}: GPU anti-aliased against the CPU's {against_cpu}; from the truth: one ray {one_off}, anti-aliased {aa_off}");
    assert!(
        against_cpu.mean <= 2.0 && against_cpu.p99 <= 16.0,
        "{name}: the GPU's anti-aliasing differs from the CPU's: {against_cpu}"
    );
    assert!(
        aa_off.mean < 0.9 * one_off.mean && aa_off.p99 < one_off.p99 && aa_off.over16 < 0.6 * one_off.over16,
        "{name}: anti-aliased {aa_off}, one ray {one_off}"
    );
}

#[test]
fn the_rained_on_window_anti_aliased_matches_the_reference() {
    let p = Preset::Rain;
    check("rain", &pane(p, &[], p.showcase_seconds()));
}

#[test]
fn the_wipers_anti_aliased_match_the_reference() {
    let pane = pane(Preset::Fig12, &[("wiper", Value::Text("high".into()))], 7.75);
    assert!(!pane.simulation().wiper_blades().is_empty());
    check("fig12 with the wipers on high", &pane);
}

/// A finger's strokes gather fog past the critical mass: it beads up on S1
/// (as tests/render_gpu.rs makes it).
#[test]
fn fog_beaded_on_the_inside_anti_aliased_matches_the_reference() {
    let sim = common::gpu::fog_beaded_inside();
    let inside = sim.inside().map_or(0, |s| s.wet_count());
    assert!(inside >= 20, "{inside} droplets inside");
    let view = View::windowpane();
    let day = StreetScene::new(TimeOfDay::Day, 400.0).cuboid(view.cuboid_half_extents, 768);
    check_state("fig11 with fog beaded on S1", &sim, &view, &day);
}
