//! The built-in street's faces made on the CPU, natively, median of 7 runs:
//! what a page's first frame waits for at 1280 × 720 (`RainPane::sized`:
//! the front face sharp where the frame sees it, the rest from a quick
//! pass), the same with the whole front face (`RainPane::new`, a pane whose
//! frame is not known yet), and the finished street, by day and by night.
//! The browser's figure is `stats().firstFrame.sceneMs`
//! (`BENCH_ONLY=startup`); this one shows the same work without a browser.
//!
//! `cargo bench --bench scene`.

use rainpane::pane::preset_view::STREET_FRONT;
use rainpane::pane::{view_for, Background, RainPane};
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
    println!("| street | first frame at 1280 × 720 ms | with the whole front ms | finished ms |");
    println!("|---|---|---|---|");
    for background in [Background::Day, Background::Night] {
        let sized = time(|| {
            std::hint::black_box(RainPane::sized(Preset::Rain, 1, background, 1280, 720).unwrap());
        });
        let whole = time(|| {
            std::hint::black_box(RainPane::new(Preset::Rain, 1, background).unwrap());
        });
        let street = background.street(Preset::Rain).unwrap();
        let finished = time(|| {
            std::hint::black_box(street.cuboid(half, STREET_FRONT));
        });
        println!("| {} | {sized:.1} | {whole:.1} | {finished:.1} |", background.name());
    }
}
