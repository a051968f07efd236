//! A hand on the glass: a finger wiping the fog inside the pane, from
//! canvas pixels (the geometry is `pane::finger`, the rule `RainPane::wipe`).

use wasm_bindgen::prelude::*;

use super::RainApp;
use crate::web::finite;

#[wasm_bindgen]
impl RainApp {
    /// Wipes the fog inside the pane where canvas pixel `(x, y)` sees it,
    /// `radiusPx` pixels wide each side (a finger's width when left out),
    /// along the way from `(fromX, fromY)` if given (a drag's last point).
    /// The fog is pushed to the trail's edges; it comes back while the
    /// humidity is up. Returns whether the point was on the pane.
    pub fn wipe(
        &mut self,
        x: f64,
        y: f64,
        #[wasm_bindgen(js_name = radiusPx)] radius_px: Option<f64>,
        #[wasm_bindgen(js_name = fromX)] from_x: Option<f64>,
        #[wasm_bindgen(js_name = fromY)] from_y: Option<f64>,
    ) -> Result<bool, JsError> {
        let x = finite("x", x, -1.0e6, 1.0e6)? as f32;
        let y = finite("y", y, -1.0e6, 1.0e6)? as f32;
        let r = radius_px.map(|r| finite("radiusPx", r, 0.1, 1.0e4)).transpose()?;
        let fx = from_x.map(|v| finite("fromX", v, -1.0e6, 1.0e6)).transpose()?;
        let fy = from_y.map(|v| finite("fromY", v, -1.0e6, 1.0e6)).transpose()?;
        let from = fx.zip(fy).map(|(a, b)| (a as f32, b as f32));
        self.pane.wipe((x, y), r.map(|r| r as f32), from).map_err(super::err)
    }
}
