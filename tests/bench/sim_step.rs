//! Benchmark of one simulation step at 60 steps per second of simulated time.
//!
//! `cargo bench --bench sim_step` (or `cargo xtask bench`). Prints a table and
//! writes `target/bench/sim_step.json`.
//!
//! 1. 1024 × 1024 under heavy rain, warmed up until at least 1,000 droplets
//!    run and 50,000 points are wet; then 600 timed steps.
//! 2. The same water on 512², 1024² and 2048² lattices: rain and scattered
//!    water fed by this harness into the same top-left 512 × 400 region, so the
//!    cost can be compared across lattice sizes.
//!
//! Timings are wall-clock per step (median, 95th percentile, mean); on a
//! shared 2-core machine compare rows from one run, not across runs.

use rainpane::sim::{scenarios, Simulation};
use std::time::Instant;

const DT: f32 = 1.0 / 60.0;

struct Row {
    name: String,
    lattice: usize,
    median_ms: f64,
    p95_ms: f64,
    mean_ms: f64,
    running: usize,
    wet: usize,
}

fn summary(mut t: Vec<f64>) -> (f64, f64, f64) {
    let mean = t.iter().sum::<f64>() / t.len() as f64;
    t.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let q = |p: f64| t[((t.len() - 1) as f64 * p).round() as usize];
    (q(0.5), q(0.95), mean)
}

fn time_steps(
    sim: &mut Simulation,
    steps: usize,
    mut step: impl FnMut(&mut Simulation),
) -> (f64, f64, f64, usize, usize) {
    let mut t = Vec::with_capacity(steps);
    let (mut running, mut wet) = (0, 0);
    for _ in 0..steps {
        let start = Instant::now();
        step(sim);
        t.push(start.elapsed().as_secs_f64() * 1e3);
        running += sim.running_count();
        wet += sim.wet_count();
    }
    let (m, p, mean) = summary(t);
    (m, p, mean, running / steps, wet / steps)
}

fn heavy_rain_1024() -> Row {
    let mut sim = scenarios::heavy_rain_1024().unwrap();
    eprintln!(
        "warm-up: {:.1} s simulated, {} running, {} wet",
        sim.time(),
        sim.running_count(),
        sim.wet_count()
    );
    let (median_ms, p95_ms, mean_ms, running, wet) = time_steps(&mut sim, 600, |s| s.step(DT).unwrap());
    Row {
        name: "heavy rain".into(),
        lattice: 1024,
        median_ms,
        p95_ms,
        mean_ms,
        running,
        wet,
    }
}

/// The same water on any lattice (see `sim::scenarios::SameWater`).
fn same_water(n: usize) -> Row {
    let mut s = scenarios::SameWater::new(n).unwrap();
    let mut t = Vec::new();
    let (mut running, mut wet) = (0, 0);
    for _ in 0..240 {
        let start = Instant::now();
        s.step();
        t.push(start.elapsed().as_secs_f64() * 1e3);
        running += s.sim.running_count();
        wet += s.sim.wet_count();
    }
    let (median_ms, p95_ms, mean_ms) = summary(t);
    Row {
        name: "same water".into(),
        lattice: n,
        median_ms,
        p95_ms,
        mean_ms,
        running: running / 240,
        wet: wet / 240,
    }
}

fn main() {
    // `cargo bench` passes `--bench`; a filter argument is ignored.
    let mut rows = vec![heavy_rain_1024()];
    for n in [512, 1024, 2048] {
        rows.push(same_water(n));
    }
    println!("| case | lattice | median ms | p95 ms | mean ms | running | wet points |");
    println!("|---|---|---|---|---|---|---|");
    for r in &rows {
        println!(
            "| {} | {}² | {:.3} | {:.3} | {:.3} | {} | {} |",
            r.name, r.lattice, r.median_ms, r.p95_ms, r.mean_ms, r.running, r.wet
        );
    }
    let heavy = &rows[0];
    let budget = |ok: bool| if ok { "pass" } else { "falls short" };
    let ok_heavy = heavy.median_ms <= 0.5 && heavy.running >= 1000 && heavy.wet >= 50_000;
    println!(
        "budget: ≤ 0.5 ms/step at 1024² with ≥ 1,000 running and ≥ 50,000 wet: {:.3} ms, {} running, {} wet — {}",
        heavy.median_ms,
        heavy.running,
        heavy.wet,
        budget(ok_heavy)
    );
    let ratio = rows[3].median_ms / rows[1].median_ms;
    println!(
        "budget: 2048² within 1.3× of 512² for the same water: {ratio:.2}× — {}",
        budget(ratio <= 1.3)
    );

    let json_rows: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "{{\"case\":\"{}\",\"lattice\":{},\"median_ms\":{:.4},\"p95_ms\":{:.4},\"mean_ms\":{:.4},\"running\":{},\"wet\":{}}}",
                r.name, r.lattice, r.median_ms, r.p95_ms, r.mean_ms, r.running, r.wet
            )
        })
        .collect();
    let json = format!(
        "{{\"bench\":\"sim_step\",\"dt\":{DT},\"rows\":[{}],\"ratio_2048_512\":{ratio:.4}}}\n",
        json_rows.join(",")
    );
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/bench");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("sim_step.json"), json).unwrap();
    eprintln!("wrote target/bench/sim_step.json");
}
