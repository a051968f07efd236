//! Keeping what the pane shows: a picture of the current view drawn again
//! at the asked size (the page's `toBlob` encodes it).

use std::rc::Rc;

use wasm_bindgen::prelude::*;

use super::RainApp;
use crate::render::MAX_PICTURE;

/// A picture side: a whole number in 1..=`max`.
fn side(name: &str, v: f64, max: u32) -> Result<u32, JsError> {
    if v.is_finite() && v.fract() == 0.0 && v >= 1.0 && v <= f64::from(max) {
        Ok(v as u32)
    } else {
        Err(JsError::new(&format!(
            "{name} = {v} is invalid: expected a whole number of pixels in 1..={max}"
        )))
    }
}

#[wasm_bindgen]
impl RainApp {
    /// Steps the simulation by `dt` seconds (0..=1) without drawing: a
    /// clip's fixed step, however long its frames take to make.
    pub fn advance(&mut self, dt: f64) -> Result<(), JsError> {
        let dt = crate::web::finite("dt", dt, 0.0, 1.0)?;
        self.pane.advance(dt as f32).map_err(super::err)
    }

    /// The current view drawn again at `width × height` (up to 4096 a side,
    /// or the device's limit) from the same state: a promise of its RGBA
    /// pixels, rows from the top, alpha kept where the pane is transparent.
    /// The GPU must be polled (`gpuIdle`) until it settles. Bad sizes throw
    /// and nothing changes; the animation goes on as it was.
    #[wasm_bindgen(js_name = renderPicture, unchecked_return_type = "Promise<Uint8ClampedArray<ArrayBuffer>>")]
    pub fn render_picture(&mut self, width: f64, height: f64) -> Result<js_sys::Promise, JsError> {
        let Some(gpu) = &mut self.gpu else {
            return Err(JsError::new(
                "no GPU device: the pane has given it back or lost it (it makes a new one when seen)",
            ));
        };
        let max = gpu.device.limits().max_texture_dimension_2d.min(MAX_PICTURE);
        let (w, h) = (side("width", width, max)?, side("height", height, max)?);
        let view = self.pane.view_at(w, h);
        let capture = Rc::new(gpu.renderer.picture(self.pane.simulation(), &view, w, h));
        Ok(js_sys::Promise::new(&mut |resolve, reject| {
            let c = capture.clone();
            capture.map(move |r| {
                // The promise settles either way; call1's own result is nothing to act on.
                let _ = match r.map(|()| c.rgba()) {
                    Ok(Some(px)) => resolve.call1(&JsValue::NULL, &js_sys::Uint8ClampedArray::from(&px[..])),
                    Ok(None) => reject.call1(&JsValue::NULL, &JsError::new("the picture was not mapped").into()),
                    Err(e) => reject.call1(
                        &JsValue::NULL,
                        &JsError::new(&format!("the picture could not be read back: {e}")).into(),
                    ),
                };
            });
        }))
    }
}
