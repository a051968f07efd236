//! The picture in layers, eye to pane, when the lens is out of focus at the
//! glass or fog or mist is on it (the pane shader's `fs_compose`, here on
//! the CPU for the reference):
//!
//! 1. the pane without water (the lens's disc at the cuboid already in it);
//! 2. between the drops, the mist (`optics::film`);
//! 3. the picture of the water alone (premultiplied: colour × cover, the
//!    cover in alpha) blurred by the lens's disc at the glass, `θ(z_pane)`
//!    of `optics::lens`, from its mip levels — a thin lens images a plane
//!    as the pinhole does, convolved with that disc;
//! 4. the fog on S1, nearest the eye.

use super::film::{FilmCover, FOG_BACKSCATTER, MIST_RIM};
use super::lens;
use super::view::{Pane, View};
use glam::{Vec3, Vec4};

/// The lens's disc at the glass along primary ray `d`, as a mip level of
/// the water's picture (0 where the pane is in focus), not above `last`.
pub fn pane_level(view: &View, pane: &Pane, d: Vec3, height: u32, last: u32) -> f32 {
    let cam = &view.camera;
    if cam.aperture_cm <= 0.0 {
        return 0.0;
    }
    let Some(z) = view.pane_distance(pane, d) else {
        return 0.0;
    };
    let px = lens::coc_angle(cam, z) * lens::pixels_per_radian(cam, height);
    lens::level_for_disc(px).clamp(0.0, last as f32)
}

/// The last mip level of the water's picture a `width × height` frame
/// needs: the widest disc over the pane's depths (0: none, the pane is in
/// focus or there is no lens), and no more than the picture has.
pub fn pane_last_level(view: &View, pane: &Pane, width: u32, height: u32) -> u32 {
    let cam = &view.camera;
    if cam.aperture_cm <= 0.0 {
        return 0;
    }
    // |1/F − 1/z| is largest at the nearest or the furthest point.
    let e = cam.eye;
    let mut zs: Vec<f32> = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)]
        .iter()
        .map(|&(a, b)| (pane.to_world(a * pane.width_cm, b * pane.height_cm, 0.0) - e).length())
        .collect();
    let (fa, fb) = pane.to_pane(e - e.dot(pane.n) * pane.n);
    let (fa, fb) = (fa.clamp(0.0, pane.width_cm), fb.clamp(0.0, pane.height_cm));
    zs.push((pane.to_world(fa, fb, 0.0) - e).length());
    let widest =
        zs.iter().map(|&z| lens::coc_angle(cam, z)).fold(0.0f32, f32::max) * lens::pixels_per_radian(cam, height);
    let chain = 31 - width.max(height).max(1).leading_zeros();
    (lens::level_for_disc(widest).ceil() as u32).min(chain)
}

/// An RGBA image in linear light, premultiplied, with its mip levels as
/// `shaders/mip.wgsl` makes them and sampled as a linear sampler between
/// levels does.
pub struct Pyramid {
    levels: Vec<(u32, u32, Vec<Vec4>)>,
}

impl Pyramid {
    pub fn new(width: u32, height: u32, base: Vec<Vec4>, last: u32) -> Pyramid {
        let mut levels = vec![(width, height, base)];
        for _ in 0..last {
            let (w, h, src) = levels.last().expect("not empty");
            let (w, h) = (*w, *h);
            let texel = |x: u32, y: u32| src[(y.min(h - 1) * w + x.min(w - 1)) as usize];
            let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
            let mut next = Vec::with_capacity((nw * nh) as usize);
            for y in 0..nh {
                for x in 0..nw {
                    let (x2, y2) = (2 * x, 2 * y);
                    next.push(0.25 * (texel(x2, y2) + texel(x2 + 1, y2) + texel(x2, y2 + 1) + texel(x2 + 1, y2 + 1)));
                }
            }
            levels.push((nw, nh, next));
        }
        Pyramid { levels }
    }

    fn bilinear(&self, l: usize, u: f32, v: f32) -> Vec4 {
        let (w, h, data) = &self.levels[l];
        let x = u * *w as f32 - 0.5;
        let y = v * *h as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let t = |i: i64, j: i64| data[(j.clamp(0, *h as i64 - 1) * *w as i64 + i.clamp(0, *w as i64 - 1)) as usize];
        let (x0, y0) = (x0 as i64, y0 as i64);
        let a = t(x0, y0).lerp(t(x0 + 1, y0), fx);
        let b = t(x0, y0 + 1).lerp(t(x0 + 1, y0 + 1), fx);
        a.lerp(b, fy)
    }

    /// At `(u, v)` in [0, 1] and `level` (fractional).
    pub fn sample(&self, u: f32, v: f32, level: f32) -> Vec4 {
        let level = level.clamp(0.0, (self.levels.len() - 1) as f32);
        let l0 = level.floor() as usize;
        let f = level - l0 as f32;
        let c = self.bilinear(l0, u, v);
        if f > 0.0 && l0 + 1 < self.levels.len() {
            c.lerp(self.bilinear(l0 + 1, u, v), f)
        } else {
            c
        }
    }
}

/// What one pixel's layers are made of.
pub struct Layers {
    /// The pane without water, linear.
    pub dry: Vec3,
    /// It, gathered over the fog's cone, linear.
    pub wide: Vec3,
    /// The water's picture at this pixel, blurred, premultiplied.
    pub water: Vec4,
    /// The fog's and the mist's cover where the ray meets S1 and S2 (0
    /// off the pane).
    pub fog: f32,
    pub mist: f32,
}

/// Eye to pane, as `fs_compose`: linear RGB.
pub fn compose(l: &Layers, room: Vec3) -> Vec3 {
    let mist_look = l.wide.lerp(room, MIST_RIM);
    let behind = l.dry.lerp(mist_look, l.mist);
    let c = l.water.truncate() + (1.0 - l.water.w) * behind;
    c.lerp(l.wide.lerp(room, FOG_BACKSCATTER), l.fog)
}

/// The fog's and the mist's cover along primary ray `d`: at S1, and at S2
/// after S1's refraction (the shader's `fs_compose` does the same).
pub fn film_along(view: &View, pane: &Pane, cover: &FilmCover, d: Vec3) -> (f32, f32) {
    let Some(t1) = view.pane_distance(pane, d) else {
        return (0.0, 0.0);
    };
    let p1 = view.camera.eye + t1 * d;
    let (a1, b1) = pane.to_pane(p1);
    if !pane.contains(a1, b1) {
        return (0.0, 0.0);
    }
    let p2 = if pane.curve.is_some() {
        let dir = super::trace::followed(d, -pane.normal_at(p1, 0.0), 1.0, view.glass.ior);
        p1 + pane.hit(p1, dir, pane.thickness_cm).unwrap_or(0.0) * dir
    } else {
        let n = pane.n;
        let dir = super::trace::followed(d, -n, 1.0, view.glass.ior);
        p1 + (pane.thickness_cm / dir.dot(n).max(1e-6)) * dir
    };
    let (a2, b2) = pane.to_pane(p2);
    (cover.at(a1, b1).0, cover.at(a2, b2).1)
}
