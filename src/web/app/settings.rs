//! `setParams`: the page's object read into the pane's one all-or-nothing
//! step (`pane::RainPane::set_params`).

use wasm_bindgen::prelude::*;

use super::{err, RainApp};
use crate::web::js_values::js_pairs;

#[wasm_bindgen]
impl RainApp {
    /// Sets any of the parameters `params()` returns (`pane::param_table`;
    /// docs/api.md's table, `RainPaneElement.paramSpec`). `setParams(params())`
    /// changes nothing: the same preset keeps its water, the same scene its
    /// background (the visitor's photos, panorama, photo or video
    /// included). A new preset starts its own water and parameters (and a
    /// new log), and the call's other keys apply on top of those. All or
    /// nothing: a value of the wrong type, not finite, out of range or an
    /// unknown name throws an Error naming it and changes nothing.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(&mut self, obj: JsValue) -> Result<(), JsError> {
        let pairs = js_pairs(&obj, "setParams")?;
        self.pane.set_params(pairs).map_err(err)?;
        self.sync();
        Ok(())
    }
}
