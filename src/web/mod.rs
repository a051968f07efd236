//! The browser glue: the only module that touches wasm-bindgen, web-sys and
//! js-sys. Big state lives in Rust behind an opaque handle; calls return small
//! results; JavaScript owns the animation loop (the Rust and WebAssembly
//! book's Game of Life pattern).
//!
//! Every value from JavaScript is checked: NaN, infinities, out-of-range
//! numbers and unknown names are refused with a thrown `Error` whose message
//! names the value, and the simulation is left as it was.

use wasm_bindgen::prelude::*;

mod app;
#[cfg(feature = "bench")]
mod bench;
mod gpu;
mod js_values;
mod log;

pub use app::RainApp;

/// The shapes the element declares (`www/rain-pane.d.ts`, made from the
/// parameter table), which the glue's own types (`pkg/rainpane.d.ts`) name,
/// so that `tsc` checks the element's use of the app against them.
#[wasm_bindgen(typescript_custom_section)]
const ELEMENT_TYPES: &'static str = "import type { RainPaneFace, RainPaneFollow, RainPaneParams, RainPaneRay, RainPaneReplayed, RainPaneRunLog, RainPaneStats } from '../rain-pane.js';";

/// `createApp` from Rust, for the browser tests.
pub async fn create_app_for_tests(
    canvas: web_sys::HtmlCanvasElement,
    backend: &str,
    preset: &str,
    scene: &str,
) -> Result<RainApp, String> {
    let o = js_sys::Object::new();
    set(&o, "backend", &backend.into());
    set(&o, "preset", &preset.into());
    set(&o, "scene", &scene.into());
    app::create_app(canvas, o.into())
        .await
        .map_err(|e| format!("{:?}", JsValue::from(e)))
}

#[wasm_bindgen(start)]
fn start() {
    console_error_panic_hook::set_once();
}

/// The page's clock: ms since the navigation's start. The `Performance`
/// object is looked up once (each lookup is two calls into the page).
pub(crate) fn now_ms() -> f64 {
    thread_local! {
        static CLOCK: Option<web_sys::Performance> = web_sys::window().and_then(|w| w.performance());
    }
    CLOCK.with(|c| c.as_ref().map_or(0.0, |p| p.now()))
}

pub(crate) fn finite(name: &str, v: f64, lo: f64, hi: f64) -> Result<f64, JsError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(JsError::new(&format!(
            "{name} = {v} is invalid: expected a finite number in {lo}..={hi}"
        )))
    }
}

pub(crate) fn set(o: &js_sys::Object, k: &str, v: &JsValue) {
    // Reflect::set only fails on frozen objects or proxies; ours is neither.
    let _ = js_sys::Reflect::set(o, &k.into(), v);
}
