//! What the GPU tests share: a native offscreen device, lavapipe where the
//! machine has no GPU (`cargo xtask test` installs Debian's
//! mesa-vulkan-drivers), and one kept for a whole test binary.

use rainpane::render::Offscreen;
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
