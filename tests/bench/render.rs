//! Benchmark of one frame at the paper's 512 × 395: the GPU path offscreen
//! (native wgpu; on a machine without a GPU that is lavapipe, in software)
//! and the CPU reference renderer, next to the paper's four minutes a frame
//! on an IRIS Indigo R4000.
//!
//! `cargo bench --bench render` (or `cargo xtask bench`). Writes
//! `target/bench/render.json`.

use rainpane::optics::{render_reference, StreetScene, TimeOfDay, View};
use rainpane::render::Offscreen;
use rainpane::sim::Preset;
use std::time::Instant;

fn stats(mut t: Vec<f64>) -> (f64, f64) {
    t.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (t[t.len() / 2], t[((t.len() - 1) as f64 * 0.95).round() as usize])
}

fn main() {
    let mut sim = Preset::Fig12.build(1);
    for _ in 0..480 {
        sim.step(1.0 / 60.0).unwrap();
    }
    let view = View::windshield();
    let cuboid = StreetScene::new(TimeOfDay::Day, 120.0).cuboid(view.cuboid_half_extents, 768);
    let (w, h) = (512, 395);
    let droplets = sim.wet_count();

    let mut cpu = Vec::new();
    for _ in 0..5 {
        let t = Instant::now();
        let img = render_reference(&sim, &view, &cuboid, w, h);
        cpu.push(t.elapsed().as_secs_f64() * 1e3);
        std::hint::black_box(img);
    }
    let (cpu_med, cpu_p95) = stats(cpu);

    let (adapter, gpu_med, gpu_p95, moving) = match Offscreen::new() {
        Ok(mut off) => {
            let name = format!("{} ({:?})", off.adapter_info().name, off.adapter_info().backend);
            // Warm-up: pipelines, face upload.
            for _ in 0..5 {
                off.draw(&sim, &view, &cuboid, w, h).unwrap();
                off.finish().unwrap();
            }
            let mut gpu = Vec::new();
            for _ in 0..60 {
                let t = Instant::now();
                off.draw(&sim, &view, &cuboid, w, h).unwrap();
                off.finish().unwrap();
                gpu.push(t.elapsed().as_secs_f64() * 1e3);
            }
            let (m, p) = stats(gpu);
            // The water moving: a step between frames (not timed), so the
            // caps pass draws again where caps changed.
            let mut moving = Vec::new();
            let mut drawn = 0;
            for _ in 0..60 {
                sim.step(1.0 / 60.0).unwrap();
                let t = Instant::now();
                off.draw(&sim, &view, &cuboid, w, h).unwrap();
                off.finish().unwrap();
                moving.push(t.elapsed().as_secs_f64() * 1e3);
                drawn += off.renderer().caps_drawn();
            }
            let (mm, mp) = stats(moving);
            (name, m, p, Some((mm, mp, drawn)))
        }
        Err(e) => (format!("none: {e}"), f64::NAN, f64::NAN, None),
    };
    let paper_ms = 4.0 * 60.0 * 1000.0;
    println!("| renderer | adapter | median ms | p95 ms | vs the paper's 4 min |");
    println!("|---|---|---|---|---|");
    println!(
        "| GPU (wgpu, offscreen, caps + pane passes) | {adapter} | {gpu_med:.2} | {gpu_p95:.2} | {:.0}× faster |",
        paper_ms / gpu_med
    );
    if let Some((mm, mp, drawn)) = moving {
        println!(
            "| GPU, the water moving (a step between frames; {drawn} caps drawn in 60) | | {mm:.2} | {mp:.2} | {:.0}× faster |",
            paper_ms / mm
        );
    }
    println!(
        "| CPU reference | 1 thread | {cpu_med:.1} | {cpu_p95:.1} | {:.0}× faster |",
        paper_ms / cpu_med
    );
    println!("(the first GPU row draws the same water again: its caps pass draws nothing after the first frame)");
    println!("(Fig. 12 preset after 8 s: {droplets} droplets, 512 × 395, default day scene)");
    let json = format!(
        "{{\"bench\":\"render\",\"width\":{w},\"height\":{h},\"droplets\":{droplets},\"adapter\":{adapter:?},\"gpu_median_ms\":{gpu_med:.4},\"gpu_p95_ms\":{gpu_p95:.4},\"cpu_median_ms\":{cpu_med:.3},\"cpu_p95_ms\":{cpu_p95:.3}}}\n"
    );
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/bench");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("render.json"), json).unwrap();
}
