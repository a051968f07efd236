//! How much of a pixel a droplet covers, from the cap's footprint: the
//! anti-aliasing of the droplets' silhouettes (`optics::sampling`), the
//! same in the CPU reference and on the GPU (`shaders/pane/cover.wgsl`).
//!
//! The pixel's rays are followed through the flat slab to S2 (and S1): its
//! centre lands at `p`, its sides `e1` (one pixel across) and `e2` (one
//! down) apart, a parallelogram on the glass. A footprint is a disc; over a
//! pixel its rim is nearly straight, so the share of the parallelogram
//! inside it is that of a straight edge at the rim's distance: along the
//! rim's normal `n̂` the parallelogram's area spreads as a trapezoid, the
//! sum of two boxes `|e1·n̂|` and `|e2·n̂|` wide (and no more than the
//! disc's own area, for drops smaller than the pixel). The
//! pixel's one traced ray then goes through the middle of the covered part,
//! and the rest of the pixel shows the pane without water there.

use super::caps::Cap;
use super::view::Pane;
use glam::{Vec2, Vec3};

/// How far beyond a footprint's edge (in lattice pitches) the caps texture
/// still names the cap (`shaders/caps.wgsl`'s band, `CapGrid::near`): as
/// far as a pixel's half-width reaches on the glass at the sizes a page
/// draws, so a dry pixel centre finds the drop that covers part of it.
pub const COVER_PITCHES: f32 = 1.0;

/// Where the ray along `d` from `eye` crosses S1 and S2 of the slab
/// (pane cm): None where it misses the pane or runs along it.
pub fn slab_points(pane: &Pane, glass_ior: f32, eye: Vec3, d: Vec3) -> Option<(Vec2, Vec2)> {
    let (_, p1) = pane.enter(eye, d)?;
    let (p2, _) = pane.s2_through(p1, d, glass_ior)?;
    let on = |p: Vec3| Vec2::from(pane.to_pane(p));
    Some((on(p1), on(p2)))
}

/// A pixel on one surface of the glass: its centre's point and its sides.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelOnGlass {
    pub p: Vec2,
    pub e1: Vec2,
    pub e2: Vec2,
}

/// A cap's share of a pixel, and the pixel offset (from its centre, in
/// pixels) of the ray through the middle of the part it covers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Covered {
    pub share: f32,
    pub offset: Vec2,
}

/// `cap`'s share of `pixel` (this module's text).
pub fn cover(cap: &Cap, pixel: &PixelOnGlass) -> Covered {
    let c = Vec2::new(cap.a, cap.b);
    let v = pixel.p - c;
    let s = v.length();
    let n = if s > 1e-7 { v / s } else { Vec2::X };
    let (wa, wb) = (pixel.e1.dot(n).abs(), pixel.e2.dot(n).abs());
    let half = 0.5 * (wa + wb);
    let area = pixel.e1.perp_dot(pixel.e2).abs();
    // A bead past 90° is seen out to its sphere's equator (`Cap::extent`).
    let foot = cap.extent();
    if half <= 0.0 || area <= 0.0 {
        let inside = s <= foot;
        return Covered {
            share: if inside { 1.0 } else { 0.0 },
            offset: Vec2::ZERO,
        };
    }
    let lo = s - half;
    let edge = straight_edge(foot - s, wa, wb);
    let disc = std::f32::consts::PI * foot * foot / area;
    let share = edge.min(disc);
    if share >= 1.0 || share <= 0.0 {
        return Covered {
            share,
            offset: Vec2::ZERO,
        };
    }
    // The covered part along n̂, from lo to the rim (or the pixel's far
    // side); its middle, inside the disc.
    let hi = (s + half).min(foot);
    let mid = (0.5 * (lo.max(-foot) + hi)).clamp(-foot, foot);
    let target = c + n * mid;
    // Pixel offsets (x, y) with p + x·e1 + y·e2 = target.
    let det = pixel.e1.perp_dot(pixel.e2);
    let dv = target - pixel.p;
    let x = dv.perp_dot(pixel.e2) / det;
    let y = pixel.e1.perp_dot(dv) / det;
    Covered {
        share,
        offset: Vec2::new(x.clamp(-0.5, 0.5), y.clamp(-0.5, 0.5)),
    }
}

/// The share of a parallelogram on the near side of a straight edge `x`
/// beyond its centre, where along the edge's normal its sides reach `wa`
/// and `wb` across: the distribution of the sum of two boxes that wide,
/// `P(z ≤ x)`.
pub fn straight_edge(x: f32, wa: f32, wb: f32) -> f32 {
    let (a, b) = (wa.max(wb), wa.min(wb));
    let t = x + 0.5 * (a + b);
    if t <= 0.0 {
        0.0
    } else if t >= a + b {
        1.0
    } else if b <= 1e-6 * a {
        t / a
    } else if t < b {
        t * t / (2.0 * a * b)
    } else if t <= a {
        (t - 0.5 * b) / a
    } else {
        1.0 - (a + b - t).powi(2) / (2.0 * a * b)
    }
}
