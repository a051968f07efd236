//! The pane's background: the built-in street (day, night), the test
//! pattern, and what a visitor brings: six cube faces, a 360° panorama or one
//! photo (`optics::backgrounds`), decoded in the page's worker.

use wasm_bindgen::prelude::*;

use super::{err, RainApp};
use crate::optics::photos::decode_photo;
use crate::optics::Face;
use crate::pane::background::rgba_image;

/// The face a file name stands for (`px`, `negx`, `front`, `top.jpg`, …), if any.
#[wasm_bindgen(js_name = faceForFileName)]
pub fn face_for_file_name(name: &str) -> Option<String> {
    crate::optics::cuboid::face_from_file_name(name).map(|f| f.name().to_string())
}

#[wasm_bindgen]
impl RainApp {
    /// One face's pixels (RGBA, row-major), to carry the visitor's photos to
    /// the other wasm build.
    #[wasm_bindgen(js_name = faceRgba)]
    pub fn face_rgba(&self, face: &str) -> Result<Vec<u8>, JsError> {
        self.pane.face_rgba(face).map(<[u8]>::to_vec).map_err(err)
    }

    /// Replaces one face with decoded pixels (`decodePhoto`'s output). The
    /// other faces stay; the background becomes "photos".
    #[wasm_bindgen(js_name = setFace)]
    pub fn set_face(&mut self, face: &str, width: u32, height: u32, rgba: Vec<u8>) -> Result<(), JsError> {
        self.pane.set_face(face, width, height, rgba).map_err(err)?;
        self.sync();
        Ok(())
    }

    /// A 360° panorama (equirectangular, 2:1 within 2 %, decoded RGBA) as
    /// the background, projected onto the cuboid. Refused, with its aspect
    /// named and the background kept, if it is not one.
    #[wasm_bindgen(js_name = setPanorama)]
    pub fn set_panorama(&mut self, width: u32, height: u32, rgba: Vec<u8>) -> Result<(), JsError> {
        let img = rgba_image(width, height, rgba, "image").map_err(err)?;
        self.pane.set_panorama(img).map_err(err)?;
        self.sync();
        Ok(())
    }

    /// One photo (decoded RGBA, any aspect) as the view ahead, spanning
    /// `fovDeg` horizontally (1..=170; 60 is a usual camera's).
    #[wasm_bindgen(js_name = setPhoto)]
    pub fn set_photo(&mut self, width: u32, height: u32, rgba: Vec<u8>, fov_deg: f64) -> Result<(), JsError> {
        let fov = crate::web::finite("fov", fov_deg, 1.0, 170.0)? as f32;
        let img = rgba_image(width, height, rgba, "image").map_err(err)?;
        self.pane.set_photo(img, fov).map_err(err)?;
        self.sync();
        Ok(())
    }

    /// Decodes and sets one face in one call. Deprecated: the pane's wasm
    /// builds carry no codecs, so it refuses every photo by name; pages
    /// decode with `decodePhoto` from www/pkg-decode (the worker's wasm)
    /// and call `setFace`.
    #[wasm_bindgen(js_name = loadFace)]
    pub fn load_face(&mut self, face: &str, bytes: &[u8]) -> Result<(), JsError> {
        let img = decode_photo(bytes).map_err(|e| JsError::new(&format!("{face}: {e}")))?;
        let (w, h) = img.dimensions();
        self.set_face(face, w, h, img.into_raw())
    }

    /// The faces as `[name, width, height]`, for the page's readout.
    #[wasm_bindgen(unchecked_return_type = "[RainPaneFace, number, number][]")]
    pub fn faces(&self) -> js_sys::Array {
        Face::ALL
            .iter()
            .map(|&f| {
                let img = self.pane.cuboid().face(f);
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
        self.pane.finish_scene();
    }

    /// A live background (a video, the webcam, an `<img>`, `<video>` or
    /// `<canvas>` of the page) of `width × height` pixels spanning `fovDeg`
    /// across, as a photo is shown; its frames come with `liveFrame`.
    #[wasm_bindgen(js_name = setLiveSource)]
    pub fn set_live_source(&mut self, width: u32, height: u32, fov_deg: f64) -> Result<(), JsError> {
        let fov = crate::web::finite("fov", fov_deg, 1.0, 170.0)? as f32;
        self.pane.set_live_source(width, height, fov).map_err(err)?;
        self.sync();
        Ok(())
    }

    /// The source's current frame into the live background, straight from
    /// the element (`copyExternalImageToTexture` on WebGPU, `texSubImage2D`
    /// on WebGL2, both through wgpu): an `HTMLVideoElement`,
    /// `HTMLCanvasElement`, `HTMLImageElement` or `ImageBitmap`. A video
    /// with no frame decoded yet (`readyState` below `HAVE_CURRENT_DATA`,
    /// as right after `play()` on a busy machine) gives nothing: the browser
    /// refuses the copy, and wgpu would panic on it.
    #[wasm_bindgen(js_name = liveFrame)]
    pub fn live_frame(&mut self, source: JsValue) -> Result<(), JsError> {
        use wasm_bindgen::JsCast;
        let Some((w, h, _)) = self.pane.live_source() else {
            return Err(JsError::new("no live source: call setLiveSource first"));
        };
        let source = if let Some(v) = source.dyn_ref::<web_sys::HtmlVideoElement>() {
            if v.ready_state() < web_sys::HtmlMediaElement::HAVE_CURRENT_DATA {
                return Ok(());
            }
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
