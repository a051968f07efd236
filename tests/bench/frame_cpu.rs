//! The CPU side of a frame, natively: the simulation's step and the
//! renderer's `prepare` + `render` (recording and submitting, not waiting
//! for the GPU), in the browser benchmark's scene (Fig. 11, day scene,
//! droplets scattered at 0.003–0.07 g, still or with rain falling at
//! 1,500 drops/s/m², 1280 × 720), median of 40 frames.
//! The browser's rows (`cargo xtask bench`) are the ones the frame's budgets
//! are for; this one shows where the time goes without a browser.
//!
//! `cargo bench --bench frame_cpu`.

use rainpane::pane::{view_for, Background};
use rainpane::render::Offscreen;
use rainpane::sim::Preset;
use std::time::Instant;

fn median(mut t: Vec<f64>) -> f64 {
    t.sort_by(|a, b| a.total_cmp(b));
    t[t.len() / 2]
}

fn main() {
    let (w, h) = (1280, 720);
    let mut off = match Offscreen::new() {
        Ok(off) => off,
        Err(e) => {
            println!("no GPU adapter: {e}");
            return;
        }
    };
    println!("| water | droplets | step ms | prepare ms | draw ms (prepare again, record, submit) |");
    println!("|---|---|---|---|---|");
    for (drops, rain) in [(2000, 0.0), (10000, 0.0), (2000, 1500.0), (10000, 1500.0)] {
        let mut sim = Preset::Fig11.build(1);
        sim.scatter(drops, 0.003, 0.07).unwrap();
        let params = rainpane::sim::Params {
            rain_rate: rain,
            ..sim.params().clone()
        };
        sim.set_params(params).unwrap();
        let view = view_for(Preset::Fig11).fitted(&sim, w as f32 / h as f32);
        let cuboid = Background::Day
            .street(Preset::Fig11)
            .unwrap()
            .cuboid(view.cuboid_half_extents, 512);
        for _ in 0..10 {
            sim.step(1.0 / 60.0).unwrap();
            off.draw(&sim, &view, &cuboid, w, h).unwrap();
            off.finish().unwrap();
        }
        let (mut step, mut prep, mut rec) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..40 {
            let t0 = Instant::now();
            sim.step(1.0 / 60.0).unwrap();
            let t1 = Instant::now();
            off.renderer().prepare(&sim, &view);
            let t2 = Instant::now();
            off.draw(&sim, &view, &cuboid, w, h).unwrap();
            let t3 = Instant::now();
            off.finish().unwrap();
            step.push((t1 - t0).as_secs_f64() * 1e3);
            prep.push((t2 - t1).as_secs_f64() * 1e3);
            rec.push((t3 - t2).as_secs_f64() * 1e3);
        }
        println!(
            "| {} | {} | {:.3} | {:.3} | {:.3} |",
            if rain > 0.0 { "rain falling" } else { "still" },
            sim.wet_count(),
            median(step),
            median(prep),
            median(rec)
        );
    }
}
