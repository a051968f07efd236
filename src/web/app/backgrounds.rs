//! The pane's background: the built-in street (day, night), the test
//! pattern, and what a visitor brings: six cube faces, a 360° panorama or one
//! photo (`optics::backgrounds`), decoded in the page's worker.

use wasm_bindgen::prelude::*;

use super::{err, RainApp};
use crate::optics::photos::decode_photo;
use crate::optics::scene_builder::SceneBuilder;
use crate::optics::{Cuboid, Face};

pub(crate) use crate::app::Background as SceneKind;

/// A visitor's own background as it came, kept so that it can be projected
/// again for another view (a photo's place depends on the eye).
pub(crate) enum Source {
    Panorama(image::RgbaImage),
    Photo(image::RgbaImage, f32),
}

/// Front-face width of the built-in scene. The first frame has the front
/// face at full resolution (a dry pane shows only it) over a quick
/// low-resolution pass of the others; those are then built a slice per
/// frame so the animation never stalls.
pub(super) const QUICK_FRONT: u32 = 320;

pub(super) const FULL_FRONT: u32 = crate::app::pane::STREET_FRONT;

/// Texels of the full scene built per frame (about 5–10 ms in wasm).
pub(super) const SCENE_TEXELS_PER_FRAME: usize = 24_000;

/// Decodes a photo with the `image` crate (limits, EXIF orientation,
/// conversions): `{ width, height, rgba: Uint8Array }`, or a thrown Error
/// naming what is wrong. Used by the page's decoding worker.
#[wasm_bindgen(js_name = decodePhoto)]
pub fn decode_photo_js(bytes: &[u8]) -> Result<js_sys::Object, JsError> {
    let img = decode_photo(bytes).map_err(err)?;
    let o = js_sys::Object::new();
    crate::web::set(&o, "width", &img.width().into());
    crate::web::set(&o, "height", &img.height().into());
    crate::web::set(&o, "rgba", &js_sys::Uint8Array::from(img.as_raw().as_slice()).into());
    Ok(o)
}

pub(super) fn rgba_image(width: u32, height: u32, rgba: Vec<u8>) -> Result<image::RgbaImage, JsError> {
    if width as usize * height as usize * 4 != rgba.len() {
        return Err(JsError::new(&format!(
            "{} bytes for a {width}×{height} image",
            rgba.len()
        )));
    }
    image::RgbaImage::from_raw(width, height, rgba).ok_or_else(|| JsError::new("bad image size"))
}

/// The face a file name stands for (`px`, `negx`, `front`, `top.jpg`, …), if any.
#[wasm_bindgen(js_name = faceForFileName)]
pub fn face_for_file_name(name: &str) -> Option<String> {
    crate::optics::cuboid::face_from_file_name(name).map(|f| f.name().to_string())
}

impl RainApp {
    /// The cuboid from the visitor's own background, for the current view.
    pub(super) fn project_source(&self) -> Option<Result<Cuboid, crate::optics::BackgroundError>> {
        let half = self.view.cuboid_half_extents;
        Some(match self.source.as_ref()? {
            Source::Panorama(img) => Cuboid::from_equirect(img, half, FULL_FRONT),
            Source::Photo(img, fov) => Cuboid::from_photo(img, *fov, half, self.view.eye_in_cuboid(), FULL_FRONT),
        })
    }

    pub(super) fn start_scene(&mut self) {
        let half = self.view.cuboid_half_extents;
        match self.scene {
            SceneKind::Day | SceneKind::Night => {
                let scene = self.scene.street(self.preset).expect("a street");
                let mut builder = SceneBuilder::new(scene, half, FULL_FRONT);
                let mut quick = scene.cuboid(half, QUICK_FRONT);
                quick
                    .set_face(Face::Front, builder.front().clone())
                    .expect("the front face is within the limits");
                self.cuboid = quick;
                self.builder = Some(builder);
            }
            SceneKind::Test => {
                self.cuboid = Cuboid::test_pattern(512);
                self.builder = None;
            }
            SceneKind::Video => {}
            SceneKind::Panorama | SceneKind::Photo => {
                if let Some(Ok(c)) = self.project_source() {
                    self.cuboid = c;
                }
                self.builder = None;
            }
            SceneKind::Photos => {}
        }
        self.cuboid_dirty = true;
    }

    pub(super) fn use_background(&mut self, cuboid: Cuboid, source: Source, kind: SceneKind) {
        self.stop_video();
        self.cuboid = cuboid;
        self.source = Some(source);
        self.scene = kind;
        self.builder = None;
        self.cuboid_dirty = true;
    }
}

#[wasm_bindgen]
impl RainApp {
    /// One face's pixels (RGBA, row-major), to carry the visitor's photos to
    /// the other wasm build.
    #[wasm_bindgen(js_name = faceRgba)]
    pub fn face_rgba(&self, face: &str) -> Result<Vec<u8>, JsError> {
        let f = crate::optics::cuboid::face_from_file_name(face).ok_or_else(|| {
            JsError::new(&format!(
                "face {face:?}: expected right, left, top, bottom, front or back"
            ))
        })?;
        Ok(self.cuboid.face(f).as_raw().clone())
    }

    /// Replaces one face with decoded pixels (`decodePhoto`'s output). The
    /// other faces stay; the background becomes "photos".
    #[wasm_bindgen(js_name = setFace)]
    pub fn set_face(&mut self, face: &str, width: u32, height: u32, rgba: Vec<u8>) -> Result<(), JsError> {
        let f = crate::optics::cuboid::face_from_file_name(face).ok_or_else(|| {
            JsError::new(&format!(
                "face {face:?}: expected right, left, top, bottom, front or back (or px … nz)"
            ))
        })?;
        if width as usize * height as usize * 4 != rgba.len() {
            return Err(JsError::new(&format!(
                "{} bytes for a {width}×{height} face",
                rgba.len()
            )));
        }
        let img = image::RgbaImage::from_raw(width, height, rgba).ok_or_else(|| JsError::new("bad face size"))?;
        if self.scene != SceneKind::Photos {
            // Start the photo set from the finished scene so unloaded faces show something.
            if let Some(b) = self.builder.take() {
                self.cuboid = b.finish();
            }
        }
        self.cuboid.set_face(f, img).map_err(err)?;
        self.stop_video();
        self.scene = SceneKind::Photos;
        self.builder = None;
        self.cuboid_dirty = true;
        Ok(())
    }

    /// A 360° panorama (equirectangular, 2:1 within 2 %, decoded RGBA) as
    /// the background, projected onto the cuboid. Refused, with its aspect
    /// named and the background kept, if it is not one.
    #[wasm_bindgen(js_name = setPanorama)]
    pub fn set_panorama(&mut self, width: u32, height: u32, rgba: Vec<u8>) -> Result<(), JsError> {
        let img = rgba_image(width, height, rgba)?;
        let cuboid = Cuboid::from_equirect(&img, self.view.cuboid_half_extents, FULL_FRONT).map_err(err)?;
        self.use_background(cuboid, Source::Panorama(img), SceneKind::Panorama);
        Ok(())
    }

    /// One photo (decoded RGBA, any aspect) as the view ahead, spanning
    /// `fovDeg` horizontally (1..=170; 60 is a usual camera's).
    #[wasm_bindgen(js_name = setPhoto)]
    pub fn set_photo(&mut self, width: u32, height: u32, rgba: Vec<u8>, fov_deg: f64) -> Result<(), JsError> {
        let fov = crate::web::finite("fov", fov_deg, 1.0, 170.0)? as f32;
        let img = rgba_image(width, height, rgba)?;
        let cuboid = Cuboid::from_photo(
            &img,
            fov,
            self.view.cuboid_half_extents,
            self.view.eye_in_cuboid(),
            FULL_FRONT,
        )
        .map_err(err)?;
        self.use_background(cuboid, Source::Photo(img, fov), SceneKind::Photo);
        Ok(())
    }

    /// Decodes and sets one face in one call (simple pages; the main page
    /// decodes in a worker instead so large photos do not stall it).
    #[wasm_bindgen(js_name = loadFace)]
    pub fn load_face(&mut self, face: &str, bytes: &[u8]) -> Result<(), JsError> {
        let img = decode_photo(bytes).map_err(|e| JsError::new(&format!("{face}: {e}")))?;
        let (w, h) = img.dimensions();
        self.set_face(face, w, h, img.into_raw())
    }

    /// The faces as `[name, width, height]`, for the page's readout.
    pub fn faces(&self) -> js_sys::Array {
        Face::ALL
            .iter()
            .map(|&f| {
                let img = self.cuboid.face(f);
                JsValue::from(js_sys::Array::of3(
                    &f.name().into(),
                    &img.width().into(),
                    &img.height().into(),
                ))
            })
            .collect()
    }

    /// Builds the rest of the built-in scene at once (it is otherwise built
    /// a slice per frame).
    #[wasm_bindgen(js_name = finishScene)]
    pub fn finish_scene(&mut self) {
        if let Some(b) = self.builder.take() {
            self.cuboid = b.finish();
            self.cuboid_dirty = true;
        }
    }

    /// A live background (a video, the webcam, an `<img>`, `<video>` or
    /// `<canvas>` of the page) of `width × height` pixels spanning `fovDeg`
    /// across, as a photo is shown; its frames come with `liveFrame`.
    #[wasm_bindgen(js_name = setLiveSource)]
    pub fn set_live_source(&mut self, width: u32, height: u32, fov_deg: f64) -> Result<(), JsError> {
        let fov = crate::web::finite("fov", fov_deg, 1.0, 170.0)? as f32;
        if width == 0
            || height == 0
            || width > crate::optics::cuboid::MAX_FACE
            || height > crate::optics::cuboid::MAX_FACE
        {
            return Err(JsError::new(&format!(
                "a live source of {width}×{height} pixels: expected 1×1 up to 8192×8192"
            )));
        }
        self.video_source = Some((width, height, fov));
        if let Some(g) = &mut self.gpu {
            g.renderer.set_video(width, height, fov);
        }
        self.scene = SceneKind::Video;
        self.builder = None;
        Ok(())
    }

    /// The source's current frame into the live background, straight from
    /// the element (`copyExternalImageToTexture` on WebGPU, `texSubImage2D`
    /// on WebGL2, both through wgpu): an `HTMLVideoElement`,
    /// `HTMLCanvasElement`, `HTMLImageElement` or `ImageBitmap`.
    #[wasm_bindgen(js_name = liveFrame)]
    pub fn live_frame(&mut self, source: JsValue) -> Result<(), JsError> {
        use wasm_bindgen::JsCast;
        let Some((w, h, _)) = self.video_source else {
            return Err(JsError::new("no live source: call setLiveSource first"));
        };
        let source = if let Some(v) = source.dyn_ref::<web_sys::HtmlVideoElement>() {
            wgpu::ExternalImageSource::HTMLVideoElement(v.clone())
        } else if let Some(c) = source.dyn_ref::<web_sys::HtmlCanvasElement>() {
            wgpu::ExternalImageSource::HTMLCanvasElement(c.clone())
        } else if let Some(i) = source.dyn_ref::<web_sys::HtmlImageElement>() {
            wgpu::ExternalImageSource::HTMLImageElement(i.clone())
        } else if let Some(b) = source.dyn_ref::<web_sys::ImageBitmap>() {
            wgpu::ExternalImageSource::ImageBitmap(b.clone())
        } else {
            return Err(JsError::new(
                "liveFrame expects a <video>, <canvas> or <img> element, or an ImageBitmap",
            ));
        };
        if source.width() != w || source.height() != h {
            return Err(JsError::new(&format!(
                "the source is {}×{} now, the live background {w}×{h}: call setLiveSource again",
                source.width(),
                source.height()
            )));
        }
        let Some(g) = &mut self.gpu else { return Ok(()) };
        let Some(texture) = g.renderer.video_texture() else {
            return Ok(());
        };
        g.queue.copy_external_image_to_texture(
            &wgpu::CopyExternalImageSourceInfo {
                source,
                origin: wgpu::Origin2d::ZERO,
                flip_y: false,
            },
            wgpu::CopyExternalImageDestInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
                color_space: wgpu::PredefinedColorSpace::Srgb,
                premultiplied_alpha: false,
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        g.renderer.video_frame();
        Ok(())
    }
}

impl RainApp {
    /// Back from a live source to the cuboid's faces.
    pub(super) fn stop_video(&mut self) {
        self.video_source = None;
        if let Some(g) = &mut self.gpu {
            g.renderer.clear_video();
        }
    }
}
