//! The ray and droplet inspectors and the plots (`pane::reports` makes what
//! they show): canvas pixels in, plain objects out.

use wasm_bindgen::prelude::*;

use super::RainApp;
use crate::web::finite;
use crate::web::js_values::js_of;

#[wasm_bindgen]
impl RainApp {
    /// The ray through canvas pixel `(x, y)`, traced by the CPU reference
    /// (`RainPane::ray_report` gives its shape).
    #[wasm_bindgen(js_name = inspectRay, unchecked_return_type = "RainPaneRay")]
    pub fn inspect_ray(&self, x: f64, y: f64) -> Result<JsValue, JsError> {
        let (w, h) = self.pane.size();
        let x = finite("x", x, 0.0, w as f64 - 1e-6)?;
        let y = finite("y", y, 0.0, h as f64 - 1e-6)?;
        Ok(js_of(&self.pane.ray_report(x, y)))
    }

    /// Follows the droplet at canvas pixel `(x, y)` (the wettest lattice
    /// point within four of the one seen there): `followed()`'s object, or an
    /// Error where no water is near. Its moves then come from the
    /// simulation's own move records, row by row, through merges.
    #[wasm_bindgen(js_name = followDroplet, unchecked_return_type = "RainPaneFollow")]
    pub fn follow_droplet(&mut self, x: f64, y: f64) -> Result<JsValue, JsError> {
        let x = finite("x", x, -1.0e6, 1.0e6)? as f32;
        let y = finite("y", y, -1.0e6, 1.0e6)? as f32;
        self.pane.follow_droplet(x, y).map_err(super::err)?;
        Ok(self.followed())
    }

    /// Stops following.
    pub fn unfollow(&mut self) {
        self.pane.unfollow();
    }

    /// Whether the followed droplet moved since `followed()` was last read.
    #[wasm_bindgen(js_name = followChanged)]
    pub fn follow_changed(&self) -> bool {
        self.pane.follow_changed()
    }

    /// The followed droplet and its moves (`RainPane::followed_report`).
    #[wasm_bindgen(unchecked_return_type = "RainPaneFollow | null")]
    pub fn followed(&mut self) -> JsValue {
        js_of(&self.pane.followed_report())
    }

    /// What the live plots draw, from the simulation and its current
    /// parameters (`PlotData::to_value` gives its shape).
    #[wasm_bindgen(js_name = plotData, unchecked_return_type = "Record<string, unknown>")]
    pub fn plot_data(&self) -> JsValue {
        js_of(&self.pane.plot_data().to_value())
    }
}
