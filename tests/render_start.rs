//! What a pane's start makes and draws, on a native offscreen device
//! (lavapipe where there is no GPU): the first frame over the built-in
//! street before it is finished, which must be the finished street's
//! picture within the GPU/CPU tolerance; and the pipelines made when first
//! used or ahead, so that a first frame waits only for its own and a later
//! switch for none.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::gpu::{diff, save_failure, with_gpu};

use rainpane::optics::{Cuboid, RayRule, View};
use rainpane::sim::Preset;

#[test]
fn the_first_frame_over_the_quick_street_is_the_finished_streets_picture() {
    // A page's first frame comes before the built-in street is finished: its
    // front face sharp where the frame sees it through dry glass, the rest
    // and the other five faces from a quick pass. Drawn as that frame is, it
    // must be the picture of the same state over the finished street,
    // within the GPU/CPU tolerance.
    use rainpane::optics::Face;
    use rainpane::pane::{Background, RainPane, DEFAULT_SEED};
    let (w, h) = (640, 360);
    for (preset, background) in [
        (Preset::Rain, Background::Day),
        (Preset::Rain, Background::Night),
        (Preset::Fig11, Background::Day),
        (Preset::Fig12, Background::Day),
    ] {
        let mut pane = RainPane::sized(preset, DEFAULT_SEED, background, w, h).unwrap();
        assert!(
            !pane.scene_ready(),
            "{preset:?}: the street is not finished before the first frame"
        );
        let first = pane.cuboid().clone();
        pane.finish_scene();
        let full = pane.cuboid();
        let (a, b) = (first.face(Face::Front), full.face(Face::Front));
        let same = a.pixels().zip(b.pixels()).filter(|(a, b)| a == b).count();
        eprintln!(
            "{preset:?}: {:.0} % of the front face as the finished one's",
            100.0 * same as f64 / b.len() as f64 * 4.0
        );
        assert!(first.face(Face::Top).width() < full.face(Face::Top).width());
        let view = pane.view_at(w, h);
        let sim = pane.simulation();
        let (a, b) = with_gpu(|g| {
            let a = g.render(sim, &view, &first, w, h).unwrap();
            let b = g.render(sim, &view, full, w, h).unwrap();
            (a, b)
        });
        let d = diff(&a, &b);
        let name = format!("first frame {preset:?} {}", background.name());
        eprintln!("{name}: mean {:.3}/255, p99 {}/255, max {}/255", d.mean, d.p99, d.max);
        assert!(d.mean <= 2.0 && d.p99 <= 16, "{}", save_failure(&name, &a, &b));
    }
}

#[test]
fn pipelines_made_ahead_are_those_a_switch_then_uses() {
    // After warm_up has made every pipeline a frame may switch to, turning
    // on the lens, the wipers, the blend or a teaching view makes none at
    // the switch.
    let cuboid = Cuboid::test_pattern(64);
    let (w, h) = (160, 120);
    let mut sim = Preset::Fig12.build(2);
    common::run(&mut sim, 1.0);
    let view = View::windshield();
    with_gpu(|g| {
        g.draw(&sim, &view, &cuboid, w, h).unwrap();
        let r = g.renderer();
        let mut calls = 0;
        let mut left = usize::MAX;
        while left > 0 {
            let now = r.warm_up();
            assert!(now < left, "warm_up goes down: {now} after {left}");
            left = now;
            calls += 1;
        }
        let made = r.trace_pipelines_made();
        let all = r.pipelines_made();
        // The frame's own, each feature turned on or off, into the screen
        // and into the water's picture: twelve (other tests share this
        // renderer, so some may be made already); then the pane without
        // water's other three and the teaching views' one.
        assert!(made >= 12 && calls <= 16, "{made} made in {calls} calls");
        assert_eq!(all, made + 5, "the dry pass's four and the lattice's one are made too");
        let lens = view.clone().focused_on_glass(0.4);
        let mut wiping = sim.clone();
        let p = rainpane::sim::Params {
            wiper: rainpane::sim::WiperMode::High,
            ..sim.params().clone()
        };
        wiping.set_params(p).unwrap();
        common::run(&mut wiping, 0.5);
        let blend = View {
            rule: RayRule::FresnelBlend,
            ..view.clone()
        };
        for (s, v) in [(&sim, &lens), (&wiping, &view), (&sim, &blend)] {
            g.draw(s, v, &cuboid, w, h).unwrap();
            assert_eq!(g.renderer().pipelines_made(), all, "a switch made a pipeline");
        }
        g.renderer().set_mode(rainpane::optics::ViewMode::Mass);
        g.draw(&sim, &view, &cuboid, w, h).unwrap();
        assert_eq!(g.renderer().pipelines_made(), all, "the teaching view made a pipeline");
        g.renderer().set_mode(rainpane::optics::ViewMode::Rendered);
        g.finish().unwrap();
    });
}
