//! Backgrounds people have, projected onto the cuboid of §3.1: a 360°
//! panorama (equirectangular) or one ordinary photo. Pure Rust, as the
//! paper's step (1): each face texel's direction from the cuboid's centre
//! (`cuboid::face_point`) decides what it shows.
//!
//! Directions, in the cuboid's (camera) frame: longitude `λ = atan2(x, z)`,
//! 0 straight ahead through the pane and growing to the right; latitude
//! `φ = asin(y)`, +90° straight up.

use super::cuboid::{face_point, linear_texels, linear_to_srgb, Cuboid, CuboidError, Face, MAX_FACE};
use glam::{Vec3, Vec4};
use image::RgbaImage;
use std::f32::consts::{PI, TAU};

/// Largest panorama taken, pixels (8192 × 4096).
pub const MAX_PANORAMA: (u32, u32) = (8192, 4096);
/// How far from 2:1 a panorama may be (as `width / height / 2 − 1`).
pub const PANORAMA_ASPECT_TOLERANCE: f32 = 0.02;
/// A photo's horizontal field of view unless told otherwise, degrees.
pub const DEFAULT_PHOTO_FOV_DEG: f32 = 60.0;

/// Why a background cannot be made.
#[derive(Clone, Debug, PartialEq)]
pub enum BackgroundError {
    /// A panorama whose aspect is not 2:1 within 2 %: its width / height.
    NotPanorama {
        width: u32,
        height: u32,
    },
    /// No pixels, or larger than the limits.
    BadSize {
        width: u32,
        height: u32,
        limit: (u32, u32),
    },
    /// A field of view that is not finite or not in 1..=170 degrees.
    BadFov(f32),
    Cuboid(CuboidError),
}

impl std::fmt::Display for BackgroundError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BackgroundError::NotPanorama { width, height } => write!(
                f,
                "not a 360° panorama: {width}×{height} is {:.3}:1, a panorama is 2:1 (within 2 %)",
                *width as f32 / (*height).max(1) as f32
            ),
            BackgroundError::BadSize { width, height, limit } => {
                write!(f, "{width}×{height} pixels: expected 1×1 up to {}×{}", limit.0, limit.1)
            }
            BackgroundError::BadFov(v) => write!(f, "field of view {v}° is invalid: expected 1..=170 degrees"),
            BackgroundError::Cuboid(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for BackgroundError {}

impl From<CuboidError> for BackgroundError {
    fn from(e: CuboidError) -> Self {
        BackgroundError::Cuboid(e)
    }
}

/// An sRGB image in linear light, sampled bilinearly.
struct Linear {
    w: u32,
    h: u32,
    data: Vec<Vec4>,
}

impl Linear {
    fn new(img: &RgbaImage) -> Linear {
        Linear {
            w: img.width(),
            h: img.height(),
            data: linear_texels(img),
        }
    }

    fn texel(&self, x: i64, y: i64, wrap_x: bool) -> Vec4 {
        let x = if wrap_x {
            x.rem_euclid(self.w as i64)
        } else {
            x.clamp(0, self.w as i64 - 1)
        };
        let y = y.clamp(0, self.h as i64 - 1);
        self.data[y as usize * self.w as usize + x as usize]
    }

    /// Bilinear at (u, v) in [0, 1] (texel centres at (k + ½)/size).
    fn sample(&self, u: f32, v: f32, wrap_x: bool) -> Vec4 {
        let x = u * self.w as f32 - 0.5;
        let y = v * self.h as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let a = self.texel(x0, y0, wrap_x).lerp(self.texel(x0 + 1, y0, wrap_x), fx);
        let b = self
            .texel(x0, y0 + 1, wrap_x)
            .lerp(self.texel(x0 + 1, y0 + 1, wrap_x), fx);
        a.lerp(b, fy)
    }

    /// Half the size each way, 2 × 2 box filter (a mip level).
    fn half(&self) -> Linear {
        let (w, h) = ((self.w / 2).max(1), (self.h / 2).max(1));
        let mut data = Vec::with_capacity((w * h) as usize);
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let s = self.texel(2 * x, 2 * y, false)
                    + self.texel(2 * x + 1, 2 * y, false)
                    + self.texel(2 * x, 2 * y + 1, false)
                    + self.texel(2 * x + 1, 2 * y + 1, false);
                data.push(0.25 * s);
            }
        }
        Linear { w, h, data }
    }
}

fn to_srgb(c: Vec4) -> image::Rgba<u8> {
    let e = |v: f32| (linear_to_srgb(v) * 255.0 + 0.5) as u8;
    image::Rgba([e(c.x), e(c.y), e(c.z), 255])
}

/// The six faces, each texel coloured by `f(direction)` of the texel from
/// the cuboid's centre (unit, cuboid frame).
fn project(half: Vec3, face_px: u32, f: impl Fn(Vec3) -> Vec4) -> Result<Cuboid, BackgroundError> {
    project_from(half, Vec3::ZERO, face_px, f)
}

/// As `project`, with directions from `viewpoint` (inside the cuboid).
fn project_from(
    half: Vec3,
    viewpoint: Vec3,
    face_px: u32,
    f: impl Fn(Vec3) -> Vec4,
) -> Result<Cuboid, BackgroundError> {
    if face_px == 0 || face_px > MAX_FACE {
        return Err(BackgroundError::BadSize {
            width: face_px,
            height: face_px,
            limit: (MAX_FACE, MAX_FACE),
        });
    }
    let sizes = super::cuboid::face_sizes(face_px, half);
    let faces = Face::ALL.map(|face| {
        let (w, h) = sizes[face as usize];
        RgbaImage::from_fn(w, h, |x, y| {
            let (s, t) = ((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
            to_srgb(f((face_point(face, s, t, half) - viewpoint).normalize()))
        })
    });
    Ok(Cuboid::from_faces(faces)?)
}

/// `(λ, φ)` of a unit direction: longitude from straight ahead, growing to
/// the right; latitude, up positive.
pub fn lon_lat(d: Vec3) -> (f32, f32) {
    (d.x.atan2(d.z), d.y.clamp(-1.0, 1.0).asin())
}

/// Where direction `d` lies in an equirectangular image, as (u, v) in
/// [0, 1]: the centre column looks ahead, the top row straight up.
pub fn equirect_uv(d: Vec3) -> (f32, f32) {
    let (lon, lat) = lon_lat(d);
    (lon / TAU + 0.5, 0.5 - lat / PI)
}

impl Cuboid {
    /// A 360° panorama (equirectangular, 2:1 within 2 %, up to 8192 × 4096)
    /// projected onto the six faces of a cuboid of half extents `half` (the
    /// view's `cuboid_half_extents`), bilinearly in linear light, the front
    /// face `face_px` wide and the others in proportion. Its centre looks
    /// forward through the pane, its top row straight up, longitude growing
    /// to the right.
    pub fn from_equirect(pano: &RgbaImage, half: Vec3, face_px: u32) -> Result<Cuboid, BackgroundError> {
        let (w, h) = pano.dimensions();
        if w == 0 || h == 0 || w > MAX_PANORAMA.0 || h > MAX_PANORAMA.1 {
            return Err(BackgroundError::BadSize {
                width: w,
                height: h,
                limit: MAX_PANORAMA,
            });
        }
        if ((w as f32 / h as f32) / 2.0 - 1.0).abs() > PANORAMA_ASPECT_TOLERANCE {
            return Err(BackgroundError::NotPanorama { width: w, height: h });
        }
        let lin = Linear::new(pano);
        project(half, face_px, |d| {
            let (u, v) = equirect_uv(d);
            lin.sample(u, v, true)
        })
    }

    /// One ordinary photo (any aspect) as the view ahead: seen from `eye`
    /// (the camera, in the cuboid's frame: `View::eye_in_cuboid`) it spans
    /// `fov_deg` horizontally, centred straight ahead, undistorted (through a
    /// dry pane it is the photo, up to the glass's small sideways offset).
    /// Beyond its edges it goes on as its own edges, blurred more the further
    /// out (from a box-filtered pyramid of it) and darker towards the back,
    /// so rays bent sideways by droplets see the photo's colours rather than
    /// anything else.
    pub fn from_photo(
        photo: &RgbaImage,
        fov_deg: f32,
        half: Vec3,
        eye: Vec3,
        face_px: u32,
    ) -> Result<Cuboid, BackgroundError> {
        let look = PhotoLook::new(photo, fov_deg)?;
        project_from(half, eye, face_px, |d| look.colour(d))
    }
}

/// One photo as the view ahead, looked up by direction from the eye: what
/// `Cuboid::from_photo` projects onto the faces, and what a live source
/// (a video, the webcam, a page element) shows frame by frame, where the
/// renderer does the same on the GPU from the frame's mip levels.
pub struct PhotoLook {
    /// The photo and its box-filtered halvings, in linear light.
    levels: Vec<Linear>,
    tan_x: f32,
    tan_y: f32,
}

/// Pyramid levels kept for a `width × height` photo: halvings down to texels
/// an eighth of it across, no further, so that a far ray sees the colours of
/// the edge it lies beyond, not the photo's average.
pub fn photo_levels(width: u32, height: u32) -> u32 {
    let (mut w, mut h, mut n) = (width.max(1), height.max(1), 1);
    while w.max(h) >= 16 && n < 14 {
        (w, h) = ((w / 2).max(1), (h / 2).max(1));
        n += 1;
    }
    n
}

impl PhotoLook {
    pub fn new(photo: &RgbaImage, fov_deg: f32) -> Result<PhotoLook, BackgroundError> {
        let (w, h) = photo.dimensions();
        if w == 0 || h == 0 || w > MAX_FACE || h > MAX_FACE {
            return Err(BackgroundError::BadSize {
                width: w,
                height: h,
                limit: (MAX_FACE, MAX_FACE),
            });
        }
        if !(fov_deg.is_finite() && (1.0..=170.0).contains(&fov_deg)) {
            return Err(BackgroundError::BadFov(fov_deg));
        }
        let mut levels = vec![Linear::new(photo)];
        for _ in 1..photo_levels(w, h) {
            let next = levels.last().expect("not empty").half();
            levels.push(next);
        }
        let tan_x = (0.5 * fov_deg).to_radians().tan();
        Ok(PhotoLook {
            levels,
            tan_x,
            tan_y: tan_x * h as f32 / w as f32,
        })
    }

    /// Linear RGB (and alpha 1) seen along unit direction `d` from the eye
    /// (cuboid frame): the photo ahead, its edges beyond it, blurred one
    /// pyramid level per doubling of the distance outside and darker away
    /// from it, most behind the viewer.
    pub fn colour(&self, d: Vec3) -> Vec4 {
        self.colour_gathered(d, 0.0)
    }

    /// The photo's texels per unit of `tan` at its centre: turns an angle
    /// (radians, small) seen from the eye into texels of level 0.
    pub fn texels_per_radian(&self) -> f32 {
        self.levels[0].w as f32 / (2.0 * self.tan_x)
    }

    /// As `colour`, gathered over a disc `disc_texels` of level 0 across
    /// (the lens's circle of confusion, the fog's cone; `optics::lens`):
    /// whichever of that and the blur beyond the edges is the wider.
    pub fn colour_gathered(&self, d: Vec3, disc_texels: f32) -> Vec4 {
        let levels = &self.levels;
        // The photo plane z = 1: (x, y) in half-widths of the photo.
        let (x, y) = if d.z > 1e-4 {
            (d.x / d.z / self.tan_x, d.y / d.z / self.tan_y)
        } else {
            // Beside or behind: far out in the direction it points.
            let r = (d.x * d.x + d.y * d.y).sqrt().max(1e-6);
            (d.x / r * 1e4, d.y / r * 1e4)
        };
        let out = (x.abs() - 1.0).max(y.abs() - 1.0).max(0.0);
        let (u, v) = (0.5 + 0.5 * x.clamp(-1.0, 1.0), 0.5 - 0.5 * y.clamp(-1.0, 1.0));
        let level = ((1.0 + 16.0 * out).log2())
            .max(super::lens::level_for_disc(disc_texels))
            .clamp(0.0, (levels.len() - 1) as f32);
        let (l0, f) = (level.floor() as usize, level.fract());
        let c0 = levels[l0].sample(u, v, false);
        let c = if l0 + 1 < levels.len() {
            c0.lerp(levels[l0 + 1].sample(u, v, false), f)
        } else {
            c0
        };
        // The photo itself keeps its colours.
        let behind = 0.5 * (1.0 - d.z);
        let shade = (1.0 - 0.5 * behind * out.min(1.0)) / (1.0 + 0.35 * out.min(8.0));
        Vec4::new(c.x * shade, c.y * shade, c.z * shade, 1.0)
    }
}
