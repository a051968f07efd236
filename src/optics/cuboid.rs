//! The cuboid of background textures (§3.1, Fig. 4) and the look-up of
//! §3.3: a ray's face and texel come from intersecting the ray, from where it
//! leaves the glass or water, with the cuboid (Fig. 7's five regions are the
//! 2D form of this), not from its direction alone.
//!
//! Face order `[right, left, top, bottom, front, back]`, i.e. `+x, −x, +y,
//! −y, +z, −z` of the camera frame (`px nx py ny pz nz`): front is what lies
//! beyond the pane, back the room behind the viewer. Each image is seen from
//! the cuboid's centre with its top row up, as in OpenGL cube maps: looking
//! at the right face, image-right is `−z`; at the left face `+z`; at the back
//! face `−x`; at the top face image-right is `+x` and image-up is `−z`; at the
//! bottom face image-right is `+x` and image-up is `+z`. So the usual
//! `posx … negz` photo sets work as they come.

use glam::{Vec3, Vec4};
use image::RgbaImage;
use std::fmt;

/// Names of the faces in their order.
pub const FACE_NAMES: [&str; 6] = ["right", "left", "top", "bottom", "front", "back"];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    Right = 0,
    Left = 1,
    Top = 2,
    Bottom = 3,
    Front = 4,
    Back = 5,
}

impl Face {
    pub const ALL: [Face; 6] = [
        Face::Right,
        Face::Left,
        Face::Top,
        Face::Bottom,
        Face::Front,
        Face::Back,
    ];
    pub fn name(self) -> &'static str {
        FACE_NAMES[self as usize]
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum CuboidError {
    /// A face with no pixels, or larger than `MAX_FACE`.
    BadSize {
        face: &'static str,
        width: u32,
        height: u32,
    },
}

impl fmt::Display for CuboidError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CuboidError::BadSize { face, width, height } => write!(
                f,
                "{face} face is {width}×{height}: each face must be 1×1 to {MAX_FACE}×{MAX_FACE} pixels"
            ),
        }
    }
}

impl std::error::Error for CuboidError {}

/// Largest face, pixels a side.
pub const MAX_FACE: u32 = rainpane_decode::MAX_SIDE;

/// Six face images, sRGB, each at a resolution of its own.
#[derive(Clone, Debug)]
pub struct Cuboid {
    faces: [RgbaImage; 6],
    /// Changes whenever the faces do (a clone keeps it: same pixels), so a
    /// renderer can tell when to upload them again.
    version: u64,
}

fn next_version() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

/// Texture sizes of the faces `[right, left, top, bottom, front, back]` for
/// a front face `front_width` pixels wide and the cuboid's half extents: the
/// front at full resolution, the others at half (§3.1: fewer rays reach them).
pub fn face_sizes(front_width: u32, half: Vec3) -> [(u32, u32); 6] {
    let px_per_cm = front_width as f32 / (2.0 * half.x);
    let size = |a: f32, b: f32, scale: f32| {
        (
            ((2.0 * a * px_per_cm * scale).round() as u32).clamp(8, 8192),
            ((2.0 * b * px_per_cm * scale).round() as u32).clamp(8, 8192),
        )
    };
    [
        size(half.z, half.y, 0.5),
        size(half.z, half.y, 0.5),
        size(half.x, half.z, 0.5),
        size(half.x, half.z, 0.5),
        size(half.x, half.y, 1.0),
        size(half.x, half.y, 0.5),
    ]
}

/// sRGB (0..=255) to linear light for every value, made once: what the
/// CPU renderer's faces and photos are converted through.
/// An sRGB image's texels in linear light (alpha as it is, 0..1).
pub fn linear_texels(img: &RgbaImage) -> Vec<Vec4> {
    let lut = srgb_table();
    img.pixels()
        .map(|p| {
            Vec4::new(
                lut[p[0] as usize],
                lut[p[1] as usize],
                lut[p[2] as usize],
                p[3] as f32 / 255.0,
            )
        })
        .collect()
}

pub fn srgb_table() -> &'static [f32; 256] {
    static TABLE: std::sync::OnceLock<[f32; 256]> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|c| srgb_to_linear(c as u8)))
}

/// sRGB (0..=255) to linear light.
pub fn srgb_to_linear(c: u8) -> f32 {
    let c = c as f32 / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear light to sRGB (0..=1).
pub fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

impl Cuboid {
    /// The cuboid from six images in the order `[right, left, top, bottom,
    /// front, back]`.
    pub fn from_faces(faces: [RgbaImage; 6]) -> Result<Cuboid, CuboidError> {
        for (k, f) in faces.iter().enumerate() {
            let (w, h) = f.dimensions();
            if w == 0 || h == 0 || w > MAX_FACE || h > MAX_FACE {
                return Err(CuboidError::BadSize {
                    face: FACE_NAMES[k],
                    width: w,
                    height: h,
                });
            }
        }
        Ok(Cuboid {
            faces,
            version: next_version(),
        })
    }

    pub fn face(&self, f: Face) -> &RgbaImage {
        &self.faces[f as usize]
    }

    pub fn faces(&self) -> &[RgbaImage; 6] {
        &self.faces
    }

    /// Identifies these pixels: equal versions, equal faces.
    pub fn version(&self) -> u64 {
        self.version
    }

    /// Replaces one face, keeping the others.
    pub fn set_face(&mut self, f: Face, img: RgbaImage) -> Result<(), CuboidError> {
        let (w, h) = img.dimensions();
        if w == 0 || h == 0 || w > MAX_FACE || h > MAX_FACE {
            return Err(CuboidError::BadSize {
                face: f.name(),
                width: w,
                height: h,
            });
        }
        self.faces[f as usize] = img;
        self.version = next_version();
        Ok(())
    }

    /// The faces converted to linear light once, for the CPU renderer.
    pub fn linear(&self) -> LinearCuboid {
        LinearCuboid {
            faces: self.faces.clone().map(|img| {
                let (w, h) = img.dimensions();
                let data = linear_texels(&img);
                LinearFace { w, h, data }
            }),
            mips: std::sync::OnceLock::new(),
        }
    }
}

/// The last mip level of a `w × h` face that was made from its own texels
/// only: each level halves (rounding down), and a level whose side would
/// fall below one texel would be made partly from beyond the face (the GPU
/// keeps each face in the corner of a larger layer).
pub fn last_level(w: u32, h: u32) -> u32 {
    31 - w.min(h).max(1).leading_zeros()
}

/// Half the extents of `face` along its (s, t) axes, cm (cuboid frame).
pub fn face_half_extents(face: Face, half: Vec3) -> (f32, f32) {
    match face {
        Face::Right | Face::Left => (half.z, half.y),
        Face::Top | Face::Bottom => (half.x, half.z),
        Face::Front | Face::Back => (half.x, half.y),
    }
}

/// The side of one texel of a `w × h` face, cm: the larger of its two
/// axes', so that a filter of so many texels covers at least its width.
pub fn texel_cm(face: Face, w: u32, h: u32, half: Vec3) -> f32 {
    let (hs, ht) = face_half_extents(face, half);
    (2.0 * hs / w as f32).max(2.0 * ht / h as f32)
}

pub struct LinearFace {
    pub w: u32,
    pub h: u32,
    data: Vec<Vec4>,
}

impl LinearFace {
    fn texel(&self, x: i64, y: i64) -> Vec4 {
        let x = x.clamp(0, self.w as i64 - 1) as usize;
        let y = y.clamp(0, self.h as i64 - 1) as usize;
        self.data[y * self.w as usize + x]
    }

    /// Bilinear sample at texture coordinates `(s, t)` in [0, 1], texel
    /// centres at `(k + 0.5)/size`, clamped to the edge: what the GPU's
    /// linear sampler with `ClampToEdge` does.
    pub fn sample(&self, s: f32, t: f32) -> Vec4 {
        let x = s * self.w as f32 - 0.5;
        let y = t * self.h as f32 - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let a = self.texel(x0, y0).lerp(self.texel(x0 + 1, y0), fx);
        let b = self.texel(x0, y0 + 1).lerp(self.texel(x0 + 1, y0 + 1), fx);
        a.lerp(b, fy)
    }
}

impl LinearFace {
    /// The next mip level: each texel the mean of the 2 × 2 it covers (the
    /// odd last row or column left out), in linear light and stored as
    /// sRGB bytes are, which is what `shaders/mip.wgsl` makes on the GPU.
    fn half(&self) -> LinearFace {
        let (w, h) = ((self.w / 2).max(1), (self.h / 2).max(1));
        let q = |v: f32| srgb_to_linear((linear_to_srgb(v) * 255.0 + 0.5) as u8);
        let mut data = Vec::with_capacity((w * h) as usize);
        for y in 0..h as i64 {
            for x in 0..w as i64 {
                let m = 0.25
                    * (self.texel(2 * x, 2 * y)
                        + self.texel(2 * x + 1, 2 * y)
                        + self.texel(2 * x, 2 * y + 1)
                        + self.texel(2 * x + 1, 2 * y + 1));
                data.push(Vec4::new(q(m.x), q(m.y), q(m.z), (m.w * 255.0 + 0.5).floor() / 255.0));
            }
        }
        LinearFace { w, h, data }
    }
}

/// The six faces in linear light, with their mip levels (for the thin-lens
/// camera's circles of confusion and the fog's scattering, `optics::lens`).
pub struct LinearCuboid {
    pub faces: [LinearFace; 6],
    /// Per face its levels from 1 to `last_level`, made the first time one
    /// is asked for (the pinhole never does).
    mips: std::sync::OnceLock<[Vec<LinearFace>; 6]>,
}

impl LinearCuboid {
    fn levels(&self) -> &[Vec<LinearFace>; 6] {
        self.mips.get_or_init(|| {
            std::array::from_fn(|k| {
                let f = &self.faces[k];
                let mut levels: Vec<LinearFace> = Vec::new();
                for _ in 0..last_level(f.w, f.h) {
                    let next = levels.last().unwrap_or(f).half();
                    levels.push(next);
                }
                levels
            })
        })
    }

    /// A face's level `l` (0 = the face), clamped to its last level.
    pub fn level(&self, face: Face, l: usize) -> &LinearFace {
        let k = face as usize;
        if l == 0 {
            return &self.faces[k];
        }
        let mips = &self.levels()[k];
        if mips.is_empty() {
            &self.faces[k]
        } else {
            &mips[(l - 1).min(mips.len() - 1)]
        }
    }

    /// Linear RGBA of `face` at `(s, t)` between mip levels: `level` 0 is
    /// the bilinear look-up of the face; a fractional level blends the two
    /// levels around it, each sampled bilinearly at its own size, clamped
    /// to the face's last level. The pane shader's `face_at_level` does the
    /// same.
    pub fn sample_level(&self, face: Face, s: f32, t: f32, level: f32) -> Vec4 {
        let f0 = &self.faces[face as usize];
        let last = last_level(f0.w, f0.h) as f32;
        let level = level.clamp(0.0, last);
        if level <= 0.0 {
            return self.faces[face as usize].sample(s, t);
        }
        let l0 = level.floor();
        let f = level - l0;
        let c0 = self.level(face, l0 as usize).sample(s, t);
        if f > 0.0 {
            c0.lerp(self.level(face, l0 as usize + 1).sample(s, t), f)
        } else {
            c0
        }
    }
}

/// Where a ray from `origin` (inside the cuboid) along `dir` leaves the
/// cuboid: the face and its texture coordinates `(s, t)`. `origin` and `dir`
/// are in the cuboid's frame (camera axes, centre at the pane's centre).
pub fn intersect(origin: Vec3, dir: Vec3, half: Vec3) -> (Face, f32, f32) {
    // Exit distance along each axis; the smallest is the face hit.
    let exit = |o: f32, d: f32, h: f32| {
        if d > 1e-12 {
            (h - o) / d
        } else if d < -1e-12 {
            (-h - o) / d
        } else {
            f32::INFINITY
        }
    };
    let tx = exit(origin.x, dir.x, half.x);
    let ty = exit(origin.y, dir.y, half.y);
    let tz = exit(origin.z, dir.z, half.z);
    let t = tx.min(ty).min(tz).max(0.0);
    let p = origin + t * dir;
    let q = p / half; // -1..1 on the face's axes
    let st = |a: f32, b: f32| ((a + 1.0) * 0.5, (1.0 - b) * 0.5);
    if tz <= tx && tz <= ty {
        if dir.z > 0.0 {
            let (s, t) = st(q.x, q.y);
            (Face::Front, s, t)
        } else {
            let (s, t) = st(-q.x, q.y);
            (Face::Back, s, t)
        }
    } else if tx <= ty {
        if dir.x > 0.0 {
            let (s, t) = st(-q.z, q.y);
            (Face::Right, s, t)
        } else {
            let (s, t) = st(q.z, q.y);
            (Face::Left, s, t)
        }
    } else if dir.y > 0.0 {
        let (s, t) = st(q.x, -q.z);
        (Face::Top, s, t)
    } else {
        let (s, t) = st(q.x, q.z);
        (Face::Bottom, s, t)
    }
}

/// The point on the cuboid (cuboid frame) seen at `(s, t)` of a face: the
/// inverse of `intersect`'s mapping, used to project a scene onto the faces
/// from the centre (§3.1 step 1).
pub fn face_point(face: Face, s: f32, t: f32, half: Vec3) -> Vec3 {
    let a = 2.0 * s - 1.0; // image right
    let b = 1.0 - 2.0 * t; // image up
    match face {
        Face::Front => Vec3::new(a * half.x, b * half.y, half.z),
        Face::Back => Vec3::new(-a * half.x, b * half.y, -half.z),
        Face::Right => Vec3::new(half.x, b * half.y, -a * half.z),
        Face::Left => Vec3::new(-half.x, b * half.y, a * half.z),
        Face::Top => Vec3::new(a * half.x, half.y, -b * half.z),
        Face::Bottom => Vec3::new(a * half.x, -half.y, b * half.z),
    }
}

/// The face a photo's file name stands for, by the common conventions:
/// `px nx py ny pz nz`, `posx negx posy negy posz negz`, `right left top
/// bottom front back` (also `up`/`down`, `rt lf up dn ft bk`), case-insensitive,
/// as the whole name or its last `_`/`-`/space separated word before the
/// extension (`sky_px.jpg`, `Street-front.png`).
pub fn face_from_file_name(name: &str) -> Option<Face> {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
    let stem = base.rsplit_once('.').map_or(base, |(s, _)| s).to_ascii_lowercase();
    let word = |w: &str| -> Option<Face> {
        Some(match w {
            "px" | "posx" | "right" | "rt" | "+x" => Face::Right,
            "nx" | "negx" | "left" | "lf" | "-x" => Face::Left,
            "py" | "posy" | "top" | "up" | "+y" => Face::Top,
            "ny" | "negy" | "bottom" | "down" | "dn" | "-y" => Face::Bottom,
            "pz" | "posz" | "front" | "ft" | "+z" => Face::Front,
            "nz" | "negz" | "back" | "bk" | "-z" => Face::Back,
            _ => return None,
        })
    };
    word(&stem).or_else(|| stem.rsplit(['_', '-', ' ']).next().and_then(word))
}
