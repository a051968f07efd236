//! The texels of the cuboid's front face a frame sees through dry glass:
//! what a first frame must have sharp (`scene_builder`), the rest of the
//! face being seen only through droplets, which refract a wide cone of the
//! street into a few pixels.
//!
//! The glass is a flat slab, so a dry ray leaves it parallel to the ray
//! that entered, moved sideways by less than its thickness; the frustum's
//! straight edges reach the front face (a plane) along straight lines, so
//! the frame's four corners bound what it sees there. Around them: the
//! slab's shift, each pixel's footprint, the lens's disc (`lens`), and the
//! mip levels those are gathered at, which reach `2^(L+1)` texels around a
//! point at level `L` (a level's texel is `2^L` texels of the face, and a
//! bilinear look-up reaches into its neighbour).

use super::cuboid::{intersect, texel_cm, Face};
use super::lens::{disc_at_object, level_for_disc};
use super::View;
use std::ops::Range;

/// Columns and rows of the front face (of `size` texels) that a `width ×
/// height` frame of `view` sees through dry glass, with what their look-ups
/// reach around them; None where the frame sees past the front face, or
/// the glass is not in front of the eye.
pub fn front_seen(view: &View, width: u32, height: u32, size: (u32, u32)) -> Option<(Range<u32>, Range<u32>)> {
    let half = view.cuboid_half_extents;
    let (r, u, f) = view.basis();
    let eye = view.eye_in_cuboid();
    let texel = texel_cm(Face::Front, size.0, size.1, half);
    let pixel_rad = 2.0 * (view.camera.fov_y_deg.to_radians() * 0.5).tan() / height.max(1) as f32;
    let (mut lo, mut hi) = ((f32::INFINITY, f32::INFINITY), (f32::NEG_INFINITY, f32::NEG_INFINITY));
    let mut reach_cm: f32 = 0.0;
    for (px, py) in [
        (0.0, 0.0),
        (width as f32 - 1.0, 0.0),
        (0.0, height as f32 - 1.0),
        (width as f32 - 1.0, height as f32 - 1.0),
    ] {
        for (dx, dy) in [(-0.5, -0.5), (0.5, 0.5)] {
            let d = view.primary_ray(px + dx, py + dy, width, height);
            let d = glam::Vec3::new(d.dot(r), d.dot(u), d.dot(f));
            let (face, s, t) = intersect(eye, d, half);
            if face != Face::Front || d.z <= 0.0 {
                return None;
            }
            let z = (half.z - eye.z) / d.z;
            let disc = disc_at_object(&view.camera, z) + pixel_rad * z;
            reach_cm = reach_cm.max(disc);
            lo = (lo.0.min(s), lo.1.min(t));
            hi = (hi.0.max(s), hi.1.max(t));
        }
    }
    // The slab's sideways shift, at most its thickness either way.
    let shift = 2.0 * view.glass.thickness_cm.abs().max(1.0);
    let level = level_for_disc((reach_cm + shift) / texel).ceil();
    let margin = (shift + reach_cm) / texel + 2f32.powf(level + 1.0) + 2.0;
    let span = |a: f32, b: f32, n: u32| {
        let a = (a * n as f32 - margin).floor().max(0.0) as u32;
        let b = ((b * n as f32 + margin).ceil() as u32).min(n);
        a..b
    };
    Some((span(lo.0, hi.0, size.0), span(lo.1, hi.1, size.1)))
}
