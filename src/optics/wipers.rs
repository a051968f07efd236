//! The wiper blades as the camera sees them: outside the glass, so seen
//! through the slab (and the droplets) like the background, but nearer.
//! Each blade is two flat strips parallel to S2 along its line from the
//! pivot: the rubber lying on the glass under the tip's part, and the metal
//! arm above it from the pivot to the tip. A ray leaving the glass (at S2 or
//! a droplet's surface) that crosses a strip's plane inside the strip sees
//! its colour instead of the cuboid. They are diffuse, lit by the sky: the
//! colour is the strip's albedo times the mean of the cuboid's top face, so
//! the blades are dark grey by day and nearly black at night.
//! `shaders/pane.wgsl` does the same.

use super::cuboid::{Cuboid, Face};
use super::view::Pane;
use crate::sim::WiperBlade;
use glam::Vec3;

/// One flat strip of a blade, along its line from the pivot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Strip {
    /// Height of its plane above S2, cm.
    pub height_cm: f32,
    /// Half its width across the blade, cm.
    pub half_width_cm: f32,
    /// Diffuse reflectance (linear RGB), lit by the sky.
    pub albedo: Vec3,
}

/// The rubber, on the glass: 0.8 cm wide, nearly black.
pub const RUBBER: Strip = Strip {
    height_cm: 0.3,
    half_width_cm: 0.4,
    albedo: Vec3::new(0.040, 0.040, 0.044),
};

/// The arm, above the rubber: 1.2 cm wide, dark painted metal.
pub const ARM: Strip = Strip {
    height_cm: 1.2,
    half_width_cm: 0.6,
    albedo: Vec3::new(0.100, 0.105, 0.115),
};

/// The light falling on the blades: the mean linear colour of the cuboid's
/// top face (the sky), from every eighth texel each way.
pub fn sky_light(cuboid: &Cuboid) -> Vec3 {
    super::film::face_mean(cuboid, Face::Top)
}

/// The radii (from the pivot, cm) a strip of `blade` covers.
pub fn extent(blade: &WiperBlade, strip: &Strip) -> (f32, f32) {
    if strip == &RUBBER {
        (blade.length_cm - blade.blade_cm, blade.length_cm)
    } else {
        (0.0, blade.length_cm)
    }
}

/// Where a ray leaving the glass at world point `p` along `d` crosses
/// `strip`'s plane: how far along the ray, and the point in pane
/// coordinates; None if it does not go that way.
fn cross(pane: &Pane, strip: &Strip, p: Vec3, d: Vec3) -> Option<(f32, (f32, f32))> {
    if pane.curve.is_some() {
        // The strip follows the curve, its height above S2.
        let h = pane.thickness_cm + strip.height_cm;
        if pane.height(p) > h {
            return None;
        }
        let t = pane.hit(p, d, h)?;
        return Some((t, pane.to_pane(p + t * d)));
    }
    let dn = d.dot(pane.n);
    let plane = pane.thickness_cm + strip.height_cm;
    let pn = p.dot(pane.n);
    if dn <= 1e-6 || pn > plane {
        return None;
    }
    let t = (plane - pn) / dn;
    Some((t, pane.to_pane(p + t * d)))
}

/// Whether pane point `(a, b)` is on `strip` of `blade`.
pub fn on_strip(blade: &WiperBlade, strip: &Strip, a: f32, b: f32) -> bool {
    let (da, db) = blade.dir();
    let (x, y) = (a - blade.pivot_a, b - blade.pivot_b);
    let along = x * da + y * db;
    let across = -x * db + y * da;
    let (r0, r1) = extent(blade, strip);
    along >= r0 && along <= r1 && across.abs() <= strip.half_width_cm
}

/// The colour of the first blade part the ray from `p` along `d` meets,
/// if it leaves the glass outwards (from S2 or a droplet) and meets one,
/// under the light `sky` (`sky_light`).
pub fn wiper_hit(pane: &Pane, blades: &[WiperBlade], sky: Vec3, p: Vec3, d: Vec3) -> Option<Vec3> {
    // A ray alone: a bundle no wider than a line, each strip met or not.
    let (colour, share) = wiper_cover(pane, blades, sky, p, d, |_| 0.0);
    (share > 0.0).then_some(colour)
}

/// As `wiper_hit`, for a ray standing for a bundle `width(t)` across
/// (cm) at distance `t` along it (`optics::sampling`): the colour of the
/// blades it meets, and how much of the bundle they cover (0 where none;
/// 1, and `wiper_hit`'s answer, where the bundle is a line). A strip
/// covers its share of a box that wide about the crossing point, edge by
/// edge; the rubber, nearer, covers the arm.
pub fn wiper_cover(
    pane: &Pane,
    blades: &[WiperBlade],
    sky: Vec3,
    p: Vec3,
    d: Vec3,
    width: impl Fn(f32) -> f32,
) -> (Vec3, f32) {
    if blades.is_empty() || pane.height(p) < 0.5 * pane.thickness_cm {
        return (Vec3::ZERO, 0.0);
    }
    let (mut colour, mut share) = (Vec3::ZERO, 0.0);
    for strip in [&RUBBER, &ARM] {
        let Some((t, (a, b))) = cross(pane, strip, p, d) else {
            continue;
        };
        let w = width(t);
        let covered = blades
            .iter()
            .map(|bl| strip_cover(bl, strip, a, b, w))
            .fold(0.0, f32::max);
        colour += (1.0 - share) * covered * strip.albedo * sky;
        share += (1.0 - share) * covered;
    }
    (colour, share)
}

/// How much of a box `w` across about pane point `(a, b)` lies on `strip`
/// of `blade`: each edge's share as a straight edge's, multiplied; for `w`
/// 0, `on_strip` as 1 or 0.
fn strip_cover(blade: &WiperBlade, strip: &Strip, a: f32, b: f32, w: f32) -> f32 {
    if w <= 0.0 {
        return if on_strip(blade, strip, a, b) { 1.0 } else { 0.0 };
    }
    let (da, db) = blade.dir();
    let (x, y) = (a - blade.pivot_a, b - blade.pivot_b);
    let along = x * da + y * db;
    let across = -x * db + y * da;
    let (r0, r1) = extent(blade, strip);
    let edge = |inside: f32| (0.5 + inside / w).clamp(0.0, 1.0);
    edge(strip.half_width_cm - across.abs()) * edge((along - r0).min(r1 - along))
}

/// Discs on S2 (centre a, b and radius, cm) that cover every point where a
/// ray from `eye` through dry glass leaves S2 and then meets a blade: the
/// strips' points pulled back along the line of sight to S2, with room for
/// the slab's sideways shift. The renderer traces the screen tiles over them.
pub fn footprints(pane: &Pane, blades: &[WiperBlade], eye: Vec3) -> Vec<(f32, f32, f32)> {
    let mut out = Vec::new();
    for blade in blades {
        let (da, db) = blade.dir();
        for strip in [&RUBBER, &ARM] {
            let (r0, r1) = extent(blade, strip);
            let step = strip.half_width_cm.max(0.25);
            let n = ((r1 - r0) / step).ceil().max(1.0) as usize;
            for k in 0..=n {
                let r = r0 + (r1 - r0) * k as f32 / n as f32;
                let (a, b) = (blade.pivot_a + r * da, blade.pivot_b + r * db);
                let q = pane.to_world(a, b, pane.thickness_cm + strip.height_cm);
                let d = (q - eye).normalize();
                let dn = d.dot(pane.normal_at(q, pane.thickness_cm + strip.height_cm));
                if dn <= 1e-3 {
                    continue;
                }
                let (sa, sb) = pane.to_pane(q - (strip.height_cm / dn) * d);
                // The slab shifts a ray sideways by less than its thickness.
                let radius = strip.half_width_cm + 0.5 * step + pane.thickness_cm + 0.1;
                out.push((sa, sb, radius));
            }
        }
    }
    out
}
