//! The decoding worker's one call (`www/decode-worker.js`).

use wasm_bindgen::prelude::*;

/// Decodes a photo (limits, EXIF orientation, conversions):
/// `{ width, height, rgba: Uint8Array }`, or a thrown Error naming what is
/// wrong.
#[wasm_bindgen(js_name = decodePhoto, unchecked_return_type = "{ width: number; height: number; rgba: Uint8Array }")]
pub fn decode_photo(bytes: &[u8]) -> Result<js_sys::Object, JsError> {
    let img = crate::decode_photo(bytes).map_err(|e| JsError::new(&e.to_string()))?;
    let o = js_sys::Object::new();
    let set = |k: &str, v: &JsValue| {
        // Setting a plain object's own property cannot fail.
        let _ = js_sys::Reflect::set(&o, &k.into(), v);
    };
    set("width", &img.width().into());
    set("height", &img.height().into());
    set("rgba", &js_sys::Uint8Array::from(img.as_raw().as_slice()).into());
    Ok(o)
}
