//! The camera's lens, beyond the paper's pinhole: a thin lens of aperture
//! `A` (its diameter) focused at distance `F` from the eye.
//!
//! A point at distance `z` is imaged as a disc, its circle of confusion.
//! Rays from the lens's rim to the point cross the plane in focus `A·|z −
//! F|/z` apart, which the eye sees as the angle
//!
//! `θ(z) = A · |1/F − 1/z|` (radians),
//!
//! and which is, at the point itself, a disc of diameter `A·|z − F|/F`.
//!
//! What a ray through the pane sees lies at one of two depths:
//! - through dry glass, the cuboid (metres away): the disc at the cuboid's
//!   surface is gathered from the faces' mip levels (`cuboid::LinearCuboid::
//!   sample_level`, the same levels on the GPU);
//! - through a droplet, the droplet's own image of the street, which lies
//!   within millimetres of the pane (a cap a few millimetres wide focuses a
//!   few millimetres away): that is blurred as the pane is, by the disc
//!   `θ(z_pane)`, over the picture of the water (`optics::compose`).
//!
//! Level `L` of a mip chain sampled bilinearly spreads a texel over a box of
//! `2^L` texels and then a tent of `2^L`: a per-axis variance of `4^L / 4`.
//! A uniform disc of diameter `d` has `d² / 16`. Equal variances give
//! `2^L = d / 2`: `level_for_disc`.

use super::cuboid::{texel_cm, Face};
use super::view::Camera;
use glam::Vec3;

/// Largest aperture accepted, cm (a lens 10 cm across is a telescope's).
pub const MAX_APERTURE_CM: f32 = 10.0;
/// Nearest and furthest focus accepted, cm.
pub const MIN_FOCUS_CM: f32 = 1.0;
pub const MAX_FOCUS_CM: f32 = 1.0e5;

/// `θ(z)`: the angle (radians) the circle of confusion of a point `z` cm
/// from the eye subtends, for `camera`'s lens.
pub fn coc_angle(camera: &Camera, z: f32) -> f32 {
    if camera.aperture_cm <= 0.0 || z <= 0.0 {
        return 0.0;
    }
    camera.aperture_cm * (1.0 / camera.focus_cm - 1.0 / z).abs()
}

/// The mip level whose bilinear look-up spreads light as a uniform disc of
/// diameter `d` texels does (0 below two texels).
pub fn level_for_disc(d_texels: f32) -> f32 {
    (0.5 * d_texels).max(1.0).log2()
}

/// The level of `face` (of `w × h` texels) at which a disc of `disc_cm`
/// across on the cuboid is gathered.
pub fn face_level(face: Face, w: u32, h: u32, half: Vec3, disc_cm: f32) -> f32 {
    level_for_disc(disc_cm / texel_cm(face, w, h, half))
}

/// The circle of confusion's diameter at a point of the cuboid `z` cm from
/// the eye (along the ray's unfolded path), cm.
pub fn disc_at_object(camera: &Camera, z: f32) -> f32 {
    coc_angle(camera, z) * z
}

/// Pixels per radian at the centre of a frame `height` pixels tall with
/// `camera`'s vertical field of view: turns `θ` into pixels.
pub fn pixels_per_radian(camera: &Camera, height: u32) -> f32 {
    height as f32 / (2.0 * (camera.fov_y_deg.to_radians() * 0.5).tan())
}
