//! Which run the pane holds: a preset with its view, the same preset again
//! from a seed, and saved states carried across builds and pages (the
//! rules and the framing are `app::pane` and `app::state`). Each reset
//! starts a new log (`app::run_log`).

use wasm_bindgen::prelude::*;

use super::{err, RainApp};
use crate::app::{pane, state, view_for};
use crate::optics::View;
use crate::sim::Preset;

impl RainApp {
    /// The view of `preset` (keeping the ray rule), and the background made
    /// again where the preset's eye asks for it.
    pub(super) fn use_preset(&mut self, preset: Preset) {
        self.view = View {
            rule: self.view.rule,
            ..view_for(preset)
        };
        let again = self.scene.again_for(self.preset, preset);
        self.preset = preset;
        if again {
            self.start_scene();
        }
    }
}

#[wasm_bindgen]
impl RainApp {
    /// The simulation and the preset as bytes, for `loadState` in this or
    /// the other wasm build (see `app::state`).
    #[wasm_bindgen(js_name = saveState)]
    pub fn save_state(&self) -> Vec<u8> {
        state::save(self.preset, &self.sim)
    }

    /// Puts back what `saveState` returned. Anything else — other bytes, a
    /// damaged or cut copy, a newer format — throws an Error saying why, and
    /// nothing changes.
    #[wasm_bindgen(js_name = loadState)]
    pub fn load_state(&mut self, bytes: &[u8]) -> Result<(), JsError> {
        let (preset, sim) = state::load(bytes).map_err(|e| JsError::new(&format!("loadState: {e}")))?;
        self.sim = sim;
        self.follow = None;
        self.cancel_weathering();
        if preset != self.preset {
            self.use_preset(preset);
        }
        self.no_log =
            Some("the water came from a saved state (loadState), which a log cannot replay; reset to start one");
        Ok(())
    }

    /// The same preset again from `seed`, keeping the parameters set on it.
    pub fn reset(&mut self, seed: f64) -> Result<(), JsError> {
        let seed = crate::web::seed_of(seed)?;
        self.sim = pane::reset(self.preset, seed, self.sim.params().clone()).map_err(err)?;
        self.follow = None;
        self.start_weathering(seed);
        self.new_log();
        Ok(())
    }

    /// Another of the paper's figures (`fig8` … `fig12`, `rain`), its own
    /// parameters and view.
    #[wasm_bindgen(js_name = setPreset)]
    pub fn set_preset(&mut self, name: &str, seed: f64) -> Result<(), JsError> {
        let preset = Preset::from_name(name).ok_or_else(|| JsError::new(&format!("unknown preset {name:?}")))?;
        let seed = crate::web::seed_of(seed)?;
        self.sim = preset.build(seed);
        self.follow = None;
        self.use_preset(preset);
        self.start_weathering(seed);
        self.new_log();
        Ok(())
    }
}
