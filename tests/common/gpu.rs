//! What the GPU tests share: a native offscreen device, lavapipe where the
//! machine has no GPU (`cargo xtask test` installs Debian's
//! mesa-vulkan-drivers), and one kept for a whole test binary.

use image::RgbaImage;
use rainpane::optics::{render_reference, Cuboid, StreetScene, TimeOfDay, View};
use rainpane::render::Offscreen;
use rainpane::sim::{Preset, Simulation};
use std::sync::Mutex;

/// A fresh offscreen renderer, or a panic that says what to install.
pub fn offscreen() -> Offscreen {
    Offscreen::new().unwrap_or_else(|e| {
        panic!(
            "{e}. The GPU tests need an adapter; on a machine without a GPU install \
             Debian's mesa-vulkan-drivers (lavapipe), as `cargo xtask test` does."
        )
    })
}

// One device for a binary's tests: lavapipe is happier with one at a time.
static SHARED: Mutex<Option<Offscreen>> = Mutex::new(None);

/// Runs `f` on the binary's one shared renderer, made on first use; its
/// tests take turns.
pub fn with_gpu<T>(f: impl FnOnce(&mut Offscreen) -> T) -> T {
    let mut guard = SHARED.lock().unwrap_or_else(|e| e.into_inner());
    f(guard.get_or_insert_with(offscreen))
}

/// Fig. 11 fogged at humidity 1 for a minute, then a finger's strokes
/// fanning in: their ridges bead up on S1, and gather.
pub fn fog_beaded_inside() -> rainpane::sim::Simulation {
    let mut sim = rainpane::sim::Preset::Fig11.build(1);
    for _ in 0..12 * 60 {
        sim.step(1.0 / 60.0).unwrap();
    }
    let mut p = sim.params().clone();
    p.humidity = 1.0;
    sim.set_params(p).unwrap();
    for _ in 0..60 * 30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    let (ex, ey) = (25.0f32, 18.0f32);
    for k in 0..32 {
        let a = std::f32::consts::PI * (0.1 + 0.8 * ((k % 16) as f32 + (k / 16) as f32 / 2.0) / 16.0);
        let (sx, sy) = (ex + 20.0 * a.cos(), ey - 15.0 * a.sin().abs());
        for s in 0..30 {
            let at = |t: f32| (sx + t * (ex - sx), sy + t * (ey - sy));
            let ((x0, y0), (x1, y1)) = (at(s as f32 / 30.0), at((s + 1) as f32 / 30.0));
            sim.wipe_fog(x0, y0, x1, y1, 0.75).unwrap();
        }
    }
    for _ in 0..30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    sim
}

/// How far one picture is from another: per channel, the mean absolute
/// difference, its 99th percentile and its largest, /255.
pub struct Diff {
    pub mean: f64,
    pub p99: u8,
    pub max: u8,
}

pub fn diff(a: &RgbaImage, b: &RgbaImage) -> Diff {
    assert_eq!(a.dimensions(), b.dimensions());
    let mut hist = [0u64; 256];
    let mut sum = 0u64;
    let mut n = 0u64;
    for (pa, pb) in a.pixels().zip(b.pixels()) {
        for c in 0..3 {
            let d = (pa[c] as i32 - pb[c] as i32).unsigned_abs() as usize;
            hist[d] += 1;
            sum += d as u64;
            n += 1;
        }
    }
    let mut acc = 0;
    let mut p99 = 255u8;
    for (d, &h) in hist.iter().enumerate() {
        acc += h;
        if acc as f64 >= 0.99 * n as f64 {
            p99 = d as u8;
            break;
        }
    }
    let max = hist.iter().rposition(|&h| h > 0).unwrap_or(0) as u8;
    Diff {
        mean: sum as f64 / n as f64,
        p99,
        max,
    }
}

/// Leaves the two pictures and their difference ×8 in `artifacts/render/`;
/// the folder, for the failure's message.
pub fn save_failure(name: &str, gpu: &RgbaImage, cpu: &RgbaImage) -> String {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("artifacts/render");
    std::fs::create_dir_all(&dir).unwrap();
    let mut delta = RgbaImage::new(gpu.width(), gpu.height());
    for ((d, g), c) in delta.pixels_mut().zip(gpu.pixels()).zip(cpu.pixels()) {
        let m = (0..3)
            .map(|k| (g[k] as i32 - c[k] as i32).unsigned_abs())
            .max()
            .unwrap();
        let v = (m * 8).min(255) as u8;
        *d = image::Rgba([v, v, v, 255]);
    }
    gpu.save(dir.join(format!("{name}-gpu.png"))).unwrap();
    cpu.save(dir.join(format!("{name}-cpu.png"))).unwrap();
    delta.save(dir.join(format!("{name}-diff-x8.png"))).unwrap();
    dir.display().to_string()
}

/// `preset` after `seconds` of steps of 1/60 s.
pub fn sim_after(preset: Preset, seconds: f32) -> Simulation {
    let mut sim = preset.build(1);
    for _ in 0..(seconds * 60.0) as usize {
        sim.step(1.0 / 60.0).unwrap();
    }
    sim
}

/// The GPU's picture of `sim` against the CPU reference's, 512 × 395: the
/// mean difference at most 2/255 and the 99th percentile at most 16/255;
/// the pictures left in `artifacts/render/` where they differ more (or
/// always, with `RAINPANE_SAVE_RENDERS`).
pub fn compare(name: &str, sim: &Simulation, view: &View, cuboid: &Cuboid) {
    assert!(sim.wet_count() >= 200, "{name}: {} droplets", sim.wet_count());
    let (w, h) = (512, 395);
    let gpu = with_gpu(|g| g.render(sim, view, cuboid, w, h)).unwrap();
    let cpu = render_reference(sim, view, cuboid, w, h);
    let d = diff(&gpu, &cpu);
    eprintln!("{name}: mean {:.3}/255, p99 {}/255, max {}/255", d.mean, d.p99, d.max);
    if std::env::var_os("RAINPANE_SAVE_RENDERS").is_some() {
        save_failure(name, &gpu, &cpu);
    }
    if d.mean > 2.0 || d.p99 > 16 {
        let dir = save_failure(name, &gpu, &cpu);
        panic!(
            "{name}: GPU differs from the reference: mean {:.3}/255, p99 {}/255 (images in {dir})",
            d.mean, d.p99
        );
    }
}

/// The built-in day street for `view`, the eye `eye` cm above it.
pub fn day(view: &View, eye: f32) -> Cuboid {
    StreetScene::new(TimeOfDay::Day, eye).cuboid(view.cuboid_half_extents, 768)
}
