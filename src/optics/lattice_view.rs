//! The teaching views of the lattice as RGBA images, on the CPU: the mass
//! as grey levels, brighter for more mass (the paper's Figs. 8–10), and the
//! affinity field. Pure Rust; the page draws these on a 2D canvas and the GPU
//! renderer's teaching view is checked against them.

use crate::sim::Simulation;

/// Which picture a pane draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewMode {
    /// The view through the pane (§3).
    Rendered,
    /// The lattice's mass as grey levels (Figs. 8–10).
    Mass,
    /// The affinity field, water drawn over it.
    Affinity,
}

impl ViewMode {
    pub const ALL: [ViewMode; 3] = [ViewMode::Rendered, ViewMode::Mass, ViewMode::Affinity];

    /// The name the page and the still renderer use.
    pub fn name(self) -> &'static str {
        match self {
            ViewMode::Rendered => "rendered",
            ViewMode::Mass => "mass",
            ViewMode::Affinity => "affinity",
        }
    }

    pub fn from_name(name: &str) -> Option<ViewMode> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// Mass shown as full white, g. Table 1's critical mass (0.15 g) is near
/// white; residual water (~0.01 g) a dim grey, as in Fig. 8.
pub const MASS_WHITE: f32 = 0.2;

/// Grey level of `mass` grams: black when dry, a floor of 48 for any water so
/// thin streams show, then a square-root ramp to white at `MASS_WHITE`.
pub fn mass_grey(mass: f32) -> u8 {
    if !(mass > 0.0) {
        return 0;
    }
    let t = (mass / MASS_WHITE).min(1.0).sqrt();
    (48.0 + 207.0 * t).round() as u8
}

/// Writes the mass view into `out` (resized to width × height × 4, RGBA,
/// row-major, `j` down). Only wet points cost more than a clear.
pub fn mass_rgba(sim: &Simulation, out: &mut Vec<u8>) {
    let (w, h) = (sim.width(), sim.height());
    out.clear();
    out.resize(w * h * 4, 0);
    for px in out.chunks_exact_mut(4) {
        px[3] = 255;
    }
    for d in sim.droplets() {
        let g = mass_grey(d.mass);
        let k = (d.j * w + d.i) * 4;
        // Running droplets get a faint blue tint, so a class can tell them apart.
        let running = d.velocity > 0.0;
        out[k] = if running { g.saturating_sub(30) } else { g };
        out[k + 1] = if running { g.saturating_sub(10) } else { g };
        out[k + 2] = g;
    }
}

/// Writes the affinity field as grey levels (f = 0 black, f = 1 white), with
/// water drawn over it in blue.
pub fn affinity_rgba(sim: &Simulation, out: &mut Vec<u8>) {
    let (w, h) = (sim.width(), sim.height());
    out.clear();
    out.resize(w * h * 4, 255);
    for (k, &f) in sim.affinity_field().iter().enumerate() {
        let g = (f * 255.0).round() as u8;
        out[k * 4] = g;
        out[k * 4 + 1] = g;
        out[k * 4 + 2] = g;
    }
    for d in sim.droplets() {
        let k = (d.j * w + d.i) * 4;
        let t = (d.mass / MASS_WHITE).min(1.0).sqrt();
        out[k] = (out[k] as f32 * (1.0 - t) * 0.3) as u8;
        out[k + 1] = (out[k + 1] as f32 * (1.0 - t) * 0.5 + 90.0 * t) as u8;
        out[k + 2] = 255;
    }
}

/// The lattice point drawn at pixel `(x, y)` of a `width × height` frame by
/// the GPU's teaching view (the lattice letterboxed to keep its aspect).
pub fn pick(sim: &Simulation, x: f32, y: f32, width: u32, height: u32) -> Option<(usize, usize)> {
    let (gw, gh) = (sim.width() as f32, sim.height() as f32);
    let scale = (width as f32 / gw).min(height as f32 / gh);
    let (ox, oy) = ((width as f32 - gw * scale) * 0.5, (height as f32 - gh * scale) * 0.5);
    let (qx, qy) = ((x - ox) / scale, (y - oy) / scale);
    (qx >= 0.0 && qy >= 0.0 && qx < gw && qy < gh).then(|| (qx as usize, qy as usize))
}
