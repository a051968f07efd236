//! Which run the pane holds: a preset with its view, the same preset again
//! from a seed, and saved states carried across builds and pages.

use wasm_bindgen::prelude::*;

use super::backgrounds::{eye_height, SceneKind};
use super::{err, RainApp};
use crate::optics::View;
use crate::sim::{Preset, Simulation};

/// The start of `saveState`'s bytes (then the preset's name, then the
/// simulation's snapshot).
const STATE_MAGIC: &[u8] = b"RAINPANE.STATE1";

/// The view of `preset`: the paper's pinhole for its figures; the rainy
/// window as a camera sees it, focused on the glass with a modest lens
/// (a phone's, wide open: the street soft, the drops sharp).
pub(super) fn view_for(preset: Preset) -> View {
    match preset {
        Preset::Fig12 => View::windshield(),
        Preset::Rain => View::windowpane().focused_on_glass(RAIN_APERTURE_CM),
        _ => View::windowpane(),
    }
}

/// The `rain` preset's lens, cm.
const RAIN_APERTURE_CM: f32 = 0.4;

impl RainApp {
    /// The view of `preset` (keeping the ray rule), and the built-in street
    /// made again where its eye height changes.
    pub(super) fn use_preset(&mut self, preset: Preset) {
        let rule = self.view.rule;
        let view = View {
            rule,
            ..view_for(preset)
        };
        let eye_moved = view.camera.eye != self.view.camera.eye;
        self.view = view;
        let eye_changed = eye_height(preset) != eye_height(self.preset);
        self.preset = preset;
        let again = match self.scene {
            SceneKind::Day | SceneKind::Night => eye_changed,
            SceneKind::Photo => eye_moved,
            _ => false,
        };
        if again {
            self.start_scene();
        }
    }
}

#[wasm_bindgen]
impl RainApp {
    /// The simulation and the preset as bytes, for `loadState` in this or
    /// the other wasm build (see `sim::Simulation::snapshot`).
    #[wasm_bindgen(js_name = saveState)]
    pub fn save_state(&self) -> Vec<u8> {
        let mut out = STATE_MAGIC.to_vec();
        let name = self.preset.name().as_bytes();
        out.push(name.len() as u8);
        out.extend_from_slice(name);
        out.extend(self.sim.snapshot());
        out
    }

    /// Puts back what `saveState` returned. Anything else — other bytes, a
    /// damaged or cut copy, a newer format — throws an Error saying why, and
    /// nothing changes.
    #[wasm_bindgen(js_name = loadState)]
    pub fn load_state(&mut self, bytes: &[u8]) -> Result<(), JsError> {
        let refuse = |why: &str| JsError::new(&format!("loadState: {why}"));
        let rest = bytes
            .strip_prefix(STATE_MAGIC)
            .ok_or_else(|| refuse("these bytes are not a saved rainpane state"))?;
        let (&n, rest) = rest
            .split_first()
            .ok_or_else(|| refuse("the saved state is cut short"))?;
        let name = rest
            .get(..n as usize)
            .ok_or_else(|| refuse("the saved state is cut short"))?;
        let preset = std::str::from_utf8(name)
            .ok()
            .and_then(Preset::from_name)
            .ok_or_else(|| refuse("the saved state names no known preset"))?;
        self.sim = Simulation::restore(&rest[n as usize..]).map_err(|e| refuse(&e.to_string()))?;
        self.follow = None;
        self.cancel_weathering();
        if preset != self.preset {
            self.use_preset(preset);
        }
        Ok(())
    }

    /// The same preset again from `seed`, keeping the parameters set live.
    pub fn reset(&mut self, seed: f64) -> Result<(), JsError> {
        let seed = crate::web::seed_of(seed)?;
        let params = self.sim.params().clone();
        let mut sim = self.preset.build(seed);
        sim.set_params(params).map_err(err)?;
        self.sim = sim;
        self.follow = None;
        self.start_weathering(seed);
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
        Ok(())
    }
}
