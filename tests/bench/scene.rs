//! The built-in street's faces made on the CPU, natively: what a page's
//! first frame waits for (the front face at full resolution over a quick
//! pass of the others) and the whole cuboid, by day and by night, median of
//! 7 runs. The browser's figure is `stats().firstFrame.sceneMs`
//! (`BENCH_ONLY=startup`); this one shows the same work without a browser.
//!
//! `cargo bench --bench scene`.

use rainpane::optics::scene_builder::SceneBuilder;
use rainpane::optics::{StreetScene, TimeOfDay};
use rainpane::pane::background::QUICK_FRONT;
use rainpane::pane::preset_view::STREET_FRONT;
use rainpane::pane::view_for;
use rainpane::sim::Preset;
use std::time::Instant;

fn median(mut t: Vec<f64>) -> f64 {
    t.sort_by(|a, b| a.total_cmp(b));
    t[t.len() / 2]
}

fn time(mut f: impl FnMut()) -> f64 {
    let runs: Vec<f64> = (0..7)
        .map(|_| {
            let t0 = Instant::now();
            f();
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    median(runs)
}

fn main() {
    let half = view_for(Preset::Rain).cuboid_half_extents;
    println!("| street | first frame's faces ms | whole cuboid ms |");
    println!("|---|---|---|");
    for time_of_day in [TimeOfDay::Day, TimeOfDay::Night] {
        let scene = StreetScene::new(time_of_day, 400.0);
        let first = time(|| {
            let mut b = SceneBuilder::new(scene, half, STREET_FRONT);
            let front = b.front().clone();
            std::hint::black_box(scene.cuboid_around(front, half, QUICK_FRONT).unwrap());
        });
        let whole = time(|| {
            std::hint::black_box(scene.cuboid(half, STREET_FRONT));
        });
        println!("| {time_of_day:?} | {first:.1} | {whole:.1} |");
    }
}
