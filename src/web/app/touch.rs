//! A hand on the glass: a finger wiping the fog inside the pane
//! (`sim::film`), from canvas pixels.

use wasm_bindgen::prelude::*;

use super::RainApp;
use crate::web::finite;

/// Half a finger's width, cm: a finger wipes a trail about 1.5 cm wide.
pub const FINGER_RADIUS_CM: f32 = 0.75;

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
        let (w, h) = self.size;
        let view = self.view();
        let at = |x: f32, y: f32| crate::optics::pane_point(&self.sim, &view, x, y, w, h);
        let Some((a, b)) = at(x, y) else {
            return Ok(false);
        };
        let radius_cm = match r {
            Some(r) => {
                let (a2, b2) = at(x + r as f32, y).or_else(|| at(x - r as f32, y)).unwrap_or((a, b));
                ((a2 - a).hypot(b2 - b)).max(0.05)
            }
            None => FINGER_RADIUS_CM,
        };
        let (a0, b0) = match (fx, fy) {
            (Some(fx), Some(fy)) => at(fx as f32, fy as f32).unwrap_or((a, b)),
            _ => (a, b),
        };
        self.cancel_weathering();
        self.sim
            .wipe_fog(a0, b0, a, b, radius_cm.min(50.0))
            .map_err(|e| JsError::new(&e.to_string()))?;
        Ok(true)
    }
}
