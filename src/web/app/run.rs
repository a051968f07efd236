//! Which run the pane holds: a preset, a reset, saved states carried across
//! builds and pages (the rules are `pane::RainPane`'s).

use wasm_bindgen::prelude::*;

use super::{err, RainApp};
use crate::pane::checks::{preset_named, seed_of};

#[wasm_bindgen]
impl RainApp {
    /// The simulation and the preset as bytes, for `loadState` in this or
    /// the other wasm build (see `pane::state`).
    #[wasm_bindgen(js_name = saveState)]
    pub fn save_state(&self) -> Vec<u8> {
        self.pane.save_state()
    }

    /// Puts back what `saveState` returned. Anything else — other bytes, a
    /// damaged or cut copy, a newer format — throws an Error saying why, and
    /// nothing changes.
    #[wasm_bindgen(js_name = loadState)]
    pub fn load_state(&mut self, bytes: &[u8]) -> Result<(), JsError> {
        self.pane.load_state(bytes).map_err(err)
    }

    /// The same preset again from `seed`, keeping the parameters set on it.
    pub fn reset(&mut self, seed: f64) -> Result<(), JsError> {
        self.pane.reset(seed_of(seed).map_err(err)?).map_err(err)
    }

    /// Another of the paper's figures (`fig8` … `fig12`, `rain`), its own
    /// parameters and view.
    #[wasm_bindgen(js_name = setPreset)]
    pub fn set_preset(&mut self, name: &str, seed: f64) -> Result<(), JsError> {
        let preset = preset_named(name).map_err(err)?;
        self.pane.set_preset(preset, seed_of(seed).map_err(err)?);
        Ok(())
    }
}
