//! How fog on S1 and mist on S2 (`sim::film`) look: what a film of
//! droplets far smaller than a pixel does to the light through it.
//!
//! - **Fog** (droplets of tens of µm on the room's side): of the light from
//!   outside, the share `1 − c` passes unscattered (`c` the fog's cover);
//!   the rest is scattered forward into a cone `FOG_CONE_RAD` wide, so the
//!   eye sees what lies behind gathered over that cone (`Tracer::trace_cone`,
//!   the faces' mip levels) — the street blurred — while a share
//!   `FOG_BACKSCATTER` of it is the room's own light sent back: the veil
//!   that makes a fogged pane pale.
//! - **Mist** (the rain's finest spray, outside): each droplet is a lens
//!   too small to see, whose middle shows a wide cone of what is behind and
//!   whose rim reflects the room (Fig. 6 c, d, as the lattice's droplets'
//!   rims do): `MIST_RIM` of its cover shows the room's light.
//!
//! Cover from mass: `c = 1 − exp(−3 m / m_full)`, `m_full` the mass at which
//! `sim::film` calls the glass fully fogged or misted (c = 0.95 there).

use super::cuboid::{srgb_to_linear, Cuboid, Face};
use crate::sim::film::{FOG_FULL_G_PER_CM2, MIST_FULL_G_PER_CM2};
use crate::sim::Simulation;
use glam::Vec3;

/// Angular width of the cone fog scatters light into, radians (about 20°:
/// the forward lobe of water droplets of tens of µm).
pub const FOG_CONE_RAD: f32 = 0.35;
/// Share of the fog's scattered light that is the room's, sent back.
pub const FOG_BACKSCATTER: f32 = 0.25;
/// Share of a mist droplet's footprint whose rim reflects the room.
pub const MIST_RIM: f32 = 0.35;

/// Cover (0..=1) of `m` g on one lattice point of `pitch_cm`, for a film
/// called full at `full_g_per_cm2`.
pub fn cover(m: f32, pitch_cm: f32, full_g_per_cm2: f64) -> f32 {
    let full = (full_g_per_cm2 * (pitch_cm * pitch_cm) as f64) as f32;
    1.0 - (-3.0 * m / full).exp()
}

/// The fog's and the mist's cover over the lattice as bytes, two a point
/// (fog, mist), row by row: the texture the GPU samples and the CPU
/// reference samples the same way (`FilmCover::at`). None while the
/// simulation has neither.
pub fn cover_texels(sim: &Simulation) -> Option<Vec<u8>> {
    let film = sim.film()?;
    let pitch = sim.params().pitch_cm;
    let byte = |c: f32| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    let mut out = Vec::with_capacity(2 * film.fog_field().len());
    for (&f, &m) in film.fog_field().iter().zip(film.mist_field()) {
        out.push(byte(cover(f, pitch, FOG_FULL_G_PER_CM2)));
        out.push(byte(cover(m, pitch, MIST_FULL_G_PER_CM2)));
    }
    Some(out)
}

/// The cover texels, sampled as the GPU's linear filter with clamp-to-edge
/// does, a texel's centre at `(i + ½, j + ½)` pitches.
pub struct FilmCover {
    w: usize,
    h: usize,
    texels: Vec<u8>,
    size_cm: (f32, f32),
}

impl FilmCover {
    pub fn new(sim: &Simulation) -> Option<FilmCover> {
        Some(FilmCover {
            w: sim.width(),
            h: sim.height(),
            texels: cover_texels(sim)?,
            size_cm: sim.size_cm(),
        })
    }

    /// (fog, mist) cover at pane point `(a, b)` cm.
    pub fn at(&self, a: f32, b: f32) -> (f32, f32) {
        let x = a / self.size_cm.0 * self.w as f32 - 0.5;
        let y = b / self.size_cm.1 * self.h as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let texel = |i: i64, j: i64, c: usize| {
            let i = i.clamp(0, self.w as i64 - 1) as usize;
            let j = j.clamp(0, self.h as i64 - 1) as usize;
            self.texels[2 * (j * self.w + i) + c] as f32 / 255.0
        };
        let (x0, y0) = (x0 as i64, y0 as i64);
        let one = |c| {
            let top = texel(x0, y0, c) * (1.0 - fx) + texel(x0 + 1, y0, c) * fx;
            let bottom = texel(x0, y0 + 1, c) * (1.0 - fx) + texel(x0 + 1, y0 + 1, c) * fx;
            top * (1.0 - fy) + bottom * fy
        };
        (one(0), one(1))
    }
}

/// The mean linear light of one face (every eighth texel each way).
pub fn face_mean(cuboid: &Cuboid, face: Face) -> Vec3 {
    let img = cuboid.face(face);
    let (mut sum, mut n) = (Vec3::ZERO, 0u32);
    for y in (0..img.height()).step_by(8) {
        for x in (0..img.width()).step_by(8) {
            let p = img.get_pixel(x, y);
            sum += Vec3::new(srgb_to_linear(p[0]), srgb_to_linear(p[1]), srgb_to_linear(p[2]));
            n += 1;
        }
    }
    sum / n.max(1) as f32
}

/// The room's light on the glass: the mean of the cuboid's back face.
pub fn room_light(cuboid: &Cuboid) -> Vec3 {
    face_mean(cuboid, Face::Back)
}
