//! The street scene's faces built a slice at a time, front first, so a page
//! can show what a dry pane sees sharp from its first frame and keep
//! animating while the rest is made.

use super::cuboid::{face_point, face_sizes, linear_to_srgb, Cuboid, CuboidError, Face};
use super::scene::StreetScene;
use glam::Vec3;
use image::{Rgba, RgbaImage};
use std::ops::Range;

/// The order faces are built in: the front first, since a dry pane shows
/// only it (the others are seen through droplets and off their rims), so a
/// page can show it sharp from the first frame and sharpen the rest after.
const BUILD_ORDER: [Face; 6] = [
    Face::Front,
    Face::Right,
    Face::Left,
    Face::Top,
    Face::Bottom,
    Face::Back,
];

/// The scene's faces built a slice at a time (so a page can keep animating
/// while the full-resolution background is made), then `finish`ed.
pub struct SceneBuilder {
    scene: StreetScene,
    half: Vec3,
    sizes: [(u32, u32); 6],
    faces: Vec<RgbaImage>,
    face: usize,
    row: u32,
    lut: Vec<u8>,
}

impl SceneBuilder {
    pub fn new(scene: StreetScene, half: Vec3, front_width: u32) -> SceneBuilder {
        let sizes = face_sizes(front_width, half);
        SceneBuilder {
            scene,
            half,
            sizes,
            faces: sizes.iter().map(|&(w, h)| RgbaImage::new(w, h)).collect(),
            face: 0,
            row: 0,
            lut: (0..4096)
                .map(|k| (linear_to_srgb(k as f32 / 4095.0) * 255.0 + 0.5) as u8)
                .collect(),
        }
    }

    /// Builds about `texels` more texels (whole rows); true when all are done.
    pub fn step(&mut self, texels: usize) -> bool {
        let mut budget = texels as i64;
        while self.face < 6 && budget > 0 {
            let f = BUILD_ORDER[self.face];
            let (w, h) = self.sizes[f as usize];
            let y = self.row;
            for x in 0..w {
                let c = self.texel(f, x, y, (w, h));
                self.faces[f as usize].put_pixel(x, y, c);
            }
            budget -= w as i64;
            self.row += 1;
            if self.row == h {
                self.row = 0;
                self.face += 1;
            }
        }
        self.face >= 6
    }

    /// Texel `(x, y)` of face `f` of `size` texels: the street seen from
    /// the cuboid's centre through its middle.
    fn texel(&self, f: Face, x: u32, y: u32, (w, h): (u32, u32)) -> Rgba<u8> {
        let p = face_point(f, (x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32, self.half);
        let c = self.scene.radiance(p.normalize());
        let e = |v: f32| self.lut[(v.clamp(0.0, 1.0) * 4095.0 + 0.5) as usize];
        Rgba([e(c.x), e(c.y), e(c.z), 255])
    }

    /// The front face for a first frame: at full size, the texels `cols ×
    /// rows` (what the frame sees through dry glass: `seen::front_seen`)
    /// made as the finished face has them, the rest the nearest texel of
    /// `quick` (the same face made smaller). Nothing is built towards the
    /// finished street.
    pub fn front_within(&self, quick: &RgbaImage, cols: Range<u32>, rows: Range<u32>) -> RgbaImage {
        let (w, h) = self.sizes[Face::Front as usize];
        let (qw, qh) = quick.dimensions();
        RgbaImage::from_fn(w, h, |x, y| {
            if cols.contains(&x) && rows.contains(&y) {
                self.texel(Face::Front, x, y, (w, h))
            } else {
                *quick.get_pixel((x * qw / w).min(qw - 1), (y * qh / h).min(qh - 1))
            }
        })
    }

    /// Share of texels built, 0..=1.
    pub fn progress(&self) -> f32 {
        let texels = |f: &Face| self.sizes[*f as usize].0 as u64 * self.sizes[*f as usize].1 as u64;
        let total: u64 = BUILD_ORDER.iter().map(texels).sum();
        let done: u64 = BUILD_ORDER[..self.face.min(6)].iter().map(texels).sum::<u64>()
            + if self.face < 6 {
                self.row as u64 * self.sizes[BUILD_ORDER[self.face] as usize].0 as u64
            } else {
                0
            };
        done as f32 / total as f32
    }

    /// Builds the front face now, whole (it is built first), and returns it.
    pub fn front(&mut self) -> &RgbaImage {
        if self.face == 0 {
            let (w, h) = self.sizes[Face::Front as usize];
            self.step(((h - self.row) * w) as usize);
        }
        &self.faces[Face::Front as usize]
    }

    /// The cuboid, building whatever is left first.
    pub fn finish(mut self) -> Cuboid {
        while !self.step(1 << 20) {}
        let faces: [RgbaImage; 6] = self.faces.try_into().expect("six faces");
        Cuboid::from_faces(faces).expect("sizes are within limits")
    }
}

impl StreetScene {
    /// The six faces, projected from the cuboid's centre (all at once).
    pub fn cuboid(&self, half: Vec3, front_width: u32) -> Cuboid {
        SceneBuilder::new(*self, half, front_width).finish()
    }

    /// The cuboid with `front` as its front face and the other five made
    /// at the sizes `front_width` gives them: a sharp front over a quick
    /// pass of the rest, the front not made twice.
    pub fn cuboid_around(&self, front: RgbaImage, half: Vec3, front_width: u32) -> Result<Cuboid, CuboidError> {
        let mut b = SceneBuilder::new(*self, half, front_width);
        // The front is built first: skip it.
        b.face = 1;
        while !b.step(1 << 20) {}
        let mut faces: [RgbaImage; 6] = b.faces.try_into().expect("six faces");
        faces[Face::Front as usize] = front;
        Cuboid::from_faces(faces)
    }
}
