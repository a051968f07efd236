//! What lies behind the pane: the built-in street (day, night), the test
//! pattern, and what a visitor brings: six cube faces, a 360° panorama, one
//! photo (`optics::backgrounds`) or a live source, and the rules for when
//! each is made again.

use super::error::refuse;
use super::preset_view::{eye_height, view_for, STREET_FRONT};
use super::{PaneError, RainPane};
use crate::optics::cuboid::face_sizes;
use crate::optics::cuboid::{face_from_file_name, MAX_FACE};
use crate::optics::scene_builder::SceneBuilder;
use crate::optics::seen::front_seen;
use crate::optics::{Cuboid, Face, StreetScene, TimeOfDay};
use crate::sim::Preset;
use std::ops::Range;

/// Front-face width of the built-in street's first picture. The first frame
/// has the front face at full resolution (a dry pane shows only it) over a
/// quick low-resolution pass of the others; those are then built a slice
/// per frame so the animation never stalls.
pub const QUICK_FRONT: u32 = 320;

/// Texels of the full street built per frame (about 5–10 ms in wasm).
pub const SCENE_TEXELS_PER_FRAME: usize = 24_000;

/// A visitor's own background as it came, kept so that it can be projected
/// again for another view (a photo's place depends on the eye).
pub enum VisitorBackground {
    Panorama(image::RgbaImage),
    /// The photo and its horizontal field of view, degrees.
    Photo(image::RgbaImage, f32),
}

/// What lies behind the pane.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Background {
    /// The built-in street by day or by night.
    Day,
    Night,
    /// The test pattern.
    Test,
    /// The visitor's six cube faces.
    Photos,
    /// A 360° panorama.
    Panorama,
    /// One photo.
    Photo,
    /// A video, the webcam, a page element.
    Video,
}

impl Background {
    pub const ALL: [Background; 7] = [
        Background::Day,
        Background::Night,
        Background::Test,
        Background::Photos,
        Background::Panorama,
        Background::Photo,
        Background::Video,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Background::Day => "day",
            Background::Night => "night",
            Background::Test => "test",
            Background::Photos => "photos",
            Background::Panorama => "panorama",
            Background::Photo => "photo",
            Background::Video => "video",
        }
    }

    /// The backgrounds a pane can start with, made without the visitor.
    pub const BUILT_IN: [Background; 3] = [Background::Day, Background::Night, Background::Test];

    /// Whether it is one of `BUILT_IN`.
    pub fn built_in(self) -> bool {
        Self::BUILT_IN.contains(&self)
    }

    /// The backgrounds a page may ask for by name (`scene`): the built-in
    /// ones, and a panorama or a photo (once one is loaded).
    pub fn from_name(name: &str) -> Option<Background> {
        Self::ALL
            .into_iter()
            .filter(|b| !matches!(b, Background::Photos | Background::Video))
            .find(|b| b.name() == name)
    }

    /// The built-in street it shows for `preset`, if it is one.
    pub fn street(self, preset: Preset) -> Option<StreetScene> {
        let time = match self {
            Background::Day => TimeOfDay::Day,
            Background::Night => TimeOfDay::Night,
            _ => return None,
        };
        Some(StreetScene::new(time, eye_height(preset)))
    }

    /// Whether it must be made again when the pane goes from preset `from`
    /// to `to`: the street where the eye's height changes, a photo (which is
    /// projected from the eye) wherever the eye moves.
    pub fn again_for(self, from: Preset, to: Preset) -> bool {
        match self {
            Background::Day | Background::Night => eye_height(from) != eye_height(to),
            Background::Photo => view_for(from).camera.eye != view_for(to).camera.eye,
            _ => false,
        }
    }
}

/// An image of `width × height` from `rgba`, or why not.
pub fn rgba_image(width: u32, height: u32, rgba: Vec<u8>, what: &str) -> Result<image::RgbaImage, PaneError> {
    if width as usize * height as usize * 4 != rgba.len() {
        return refuse(format!("{} bytes for a {width}×{height} {what}", rgba.len()));
    }
    match image::RgbaImage::from_raw(width, height, rgba) {
        Some(img) => Ok(img),
        None => refuse(format!("bad {what} size")),
    }
}

fn face_named(name: &str, expected: &str) -> Result<Face, PaneError> {
    face_from_file_name(name).ok_or_else(|| PaneError(format!("face {name:?}: expected {expected}")))
}

impl RainPane {
    /// The cuboid from the visitor's own background, for the current view.
    fn project_visitor(&self) -> Option<Result<Cuboid, crate::optics::BackgroundError>> {
        let half = self.view.cuboid_half_extents;
        Some(match self.visitor.as_ref()? {
            VisitorBackground::Panorama(img) => Cuboid::from_equirect(img, half, STREET_FRONT),
            VisitorBackground::Photo(img, fov) => {
                Cuboid::from_photo(img, *fov, half, self.view.eye_in_cuboid(), STREET_FRONT)
            }
        })
    }

    /// The background made for the current view and preset.
    pub(super) fn start_scene(&mut self) {
        let half = self.view.cuboid_half_extents;
        match self.background {
            Background::Day | Background::Night => {
                let scene = self.background.street(self.preset).expect("a street");
                let mut builder = SceneBuilder::new(scene, half, STREET_FRONT);
                self.partial_front = self.front_seen(4);
                self.cuboid = match self.partial_front.clone() {
                    // Sharp where the frame sees the front through dry glass.
                    Some((cols, rows)) => {
                        let mut quick = scene.cuboid(half, QUICK_FRONT);
                        let front = builder.front_within(quick.face(Face::Front), cols, rows);
                        quick
                            .set_face(Face::Front, front)
                            .expect("the front face is within the limits");
                        quick
                    }
                    None => scene
                        .cuboid_around(builder.front().clone(), half, QUICK_FRONT)
                        .expect("the front face is within the limits"),
                };
                self.builder = Some(builder);
            }
            Background::Test => {
                self.cuboid = Cuboid::test_pattern(512);
                self.builder = None;
            }
            Background::Panorama | Background::Photo => {
                if let Some(Ok(c)) = self.project_visitor() {
                    self.cuboid = c;
                }
                self.builder = None;
            }
            Background::Video | Background::Photos => {}
        }
        self.cuboid_dirty = true;
    }

    fn use_visitor(&mut self, cuboid: Cuboid, visitor: VisitorBackground, b: Background) {
        self.live = None;
        self.cuboid = cuboid;
        self.visitor = Some(visitor);
        self.background = b;
        self.builder = None;
        self.cuboid_dirty = true;
    }

    /// One slice of the built-in street (`texels` of it); true when it
    /// finished in this slice.
    pub fn build_scene(&mut self, texels: usize) -> bool {
        let Some(b) = &mut self.builder else { return false };
        if !b.step(texels) {
            return false;
        }
        self.finish_scene();
        true
    }

    /// The front face's texels the pane's frame sees through dry glass
    /// (`seen::front_seen`), once its size is known; as for a frame
    /// `slack` times smaller, whose pixels reach further (the first frame's
    /// are made for a quarter, so that the render scale may come down that
    /// far and stay within them).
    fn front_seen(&self, slack: u32) -> Option<(Range<u32>, Range<u32>)> {
        if !self.sized {
            return None;
        }
        let (w, h) = self.size;
        let view = self.view_at(w, h);
        let front = face_sizes(STREET_FRONT, view.cuboid_half_extents)[Face::Front as usize];
        front_seen(&view, (w / slack).max(1), (h / slack).max(1), front)
    }

    /// Keeps the first frame's sharp part of the front face over what the
    /// frame sees, whatever changed since (its size, the view, the lens):
    /// where it no longer covers it, the front face is made whole now.
    pub(super) fn keep_front_seen(&mut self) {
        let Some((cols, rows)) = self.partial_front.clone() else {
            return;
        };
        let covered = self.builder.is_some()
            && self.front_seen(1).is_some_and(|(c, r)| {
                c.start >= cols.start && c.end <= cols.end && r.start >= rows.start && r.end <= rows.end
            });
        if covered {
            return;
        }
        self.partial_front = None;
        if let Some(b) = &mut self.builder {
            let front = b.front().clone();
            self.cuboid
                .set_face(Face::Front, front)
                .expect("the front face is within the limits");
            self.cuboid_dirty = true;
        }
    }

    /// Builds the rest of the built-in street at once.
    pub fn finish_scene(&mut self) {
        self.partial_front = None;
        if let Some(b) = self.builder.take() {
            self.cuboid = b.finish();
            self.cuboid_dirty = true;
        }
    }

    /// One face's pixels (RGBA, row-major), by its name or file name.
    pub fn face_rgba(&self, face: &str) -> Result<&[u8], PaneError> {
        let f = face_named(face, "right, left, top, bottom, front or back")?;
        Ok(self.cuboid.face(f).as_raw())
    }

    /// Replaces one face with decoded pixels; the other faces stay (the
    /// finished street's, if it was showing) and the background becomes
    /// "photos".
    pub fn set_face(&mut self, face: &str, width: u32, height: u32, rgba: Vec<u8>) -> Result<(), PaneError> {
        let f = face_named(face, "right, left, top, bottom, front or back (or px … nz)")?;
        let img = rgba_image(width, height, rgba, "face")?;
        if self.background != Background::Photos {
            // The photo set starts from the finished street, so unloaded faces show something.
            self.finish_scene();
        }
        self.cuboid.set_face(f, img).map_err(|e| PaneError(e.to_string()))?;
        self.live = None;
        self.background = Background::Photos;
        self.builder = None;
        self.cuboid_dirty = true;
        Ok(())
    }

    /// A 360° panorama (equirectangular, 2:1 within 2 %) as the background,
    /// projected onto the cuboid; refused, naming its aspect, if it is not
    /// one.
    pub fn set_panorama(&mut self, img: image::RgbaImage) -> Result<(), PaneError> {
        let cuboid = Cuboid::from_equirect(&img, self.view.cuboid_half_extents, STREET_FRONT)
            .map_err(|e| PaneError(e.to_string()))?;
        self.use_visitor(cuboid, VisitorBackground::Panorama(img), Background::Panorama);
        Ok(())
    }

    /// One photo as the view ahead, spanning `fov_deg` horizontally.
    pub fn set_photo(&mut self, img: image::RgbaImage, fov_deg: f32) -> Result<(), PaneError> {
        let half = self.view.cuboid_half_extents;
        let cuboid = Cuboid::from_photo(&img, fov_deg, half, self.view.eye_in_cuboid(), STREET_FRONT)
            .map_err(|e| PaneError(e.to_string()))?;
        self.use_visitor(cuboid, VisitorBackground::Photo(img, fov_deg), Background::Photo);
        Ok(())
    }

    /// A live background (a video, the webcam, a page element) of `width ×
    /// height` pixels spanning `fov_deg` across; its frames go to the drawer.
    pub fn set_live_source(&mut self, width: u32, height: u32, fov_deg: f32) -> Result<(), PaneError> {
        if width == 0 || height == 0 || width > MAX_FACE || height > MAX_FACE {
            return refuse(format!(
                "a live source of {width}×{height} pixels: expected 1×1 up to {MAX_FACE}×{MAX_FACE}"
            ));
        }
        self.live = Some((width, height, fov_deg));
        self.background = Background::Video;
        self.builder = None;
        Ok(())
    }
}
