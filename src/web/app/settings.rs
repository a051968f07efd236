//! `setParams`: the simulation's parameters and the pane's own settings
//! (ray rule, lens, view, transparency, background), all or nothing, and
//! logged for a replay (`app::run_log`).

use wasm_bindgen::prelude::*;

use super::backgrounds::{SceneKind, Source};
use super::{err, RainApp};
use crate::app::params::{PaneSettings, Value};
use crate::sim::Params;
use crate::web::params::{apply_pairs, js_pairs};

impl RainApp {
    /// The background `name` asks for, if it differs from the current one;
    /// an error where this pane cannot show it (a panorama or a photo not
    /// loaded, an unknown name).
    pub(super) fn scene_for(&self, name: Option<&str>) -> Result<Option<SceneKind>, JsError> {
        let Some(s) = name.filter(|&s| s != self.scene.name()) else {
            return Ok(None);
        };
        SceneKind::from_name(s)
            .filter(|k| {
                !matches!(k, SceneKind::Panorama | SceneKind::Photo)
                    || matches!(
                        (k, &self.source),
                        (SceneKind::Panorama, Some(Source::Panorama(_))) | (SceneKind::Photo, Some(Source::Photo(..)))
                    )
            })
            .map(Some)
            .ok_or_else(|| {
                JsError::new(&format!(
                    "scene {s:?}: expected day, night or test (or panorama or photo once one is loaded)"
                ))
            })
    }

    /// The pane's own settings (a checked `scene`, if it changes).
    pub(super) fn apply_settings(&mut self, extra: &PaneSettings, scene: Option<SceneKind>) {
        if let Some(rule) = extra.rule {
            self.view.rule = rule;
        }
        if let Some(a) = extra.aperture {
            self.view.camera.aperture_cm = a;
        }
        if let Some(f) = extra.focus {
            self.view.camera.focus_cm = f;
        }
        if let Some(mode) = extra.mode {
            self.mode = mode;
            if let Some(g) = &mut self.gpu {
                g.renderer.set_mode(mode);
            }
        }
        if let Some(on) = extra.transparent {
            self.transparent = on;
            if let Some(g) = &mut self.gpu {
                g.set_transparent(on);
            }
        }
        if let Some(scene) = scene.filter(|&s| s != self.scene) {
            self.stop_video();
            self.scene = scene;
            self.start_scene();
        }
    }

    /// `setParams` of `pairs` (already read from the page's object).
    pub(super) fn set_pairs(&mut self, pairs: Vec<(String, Value)>) -> Result<(), JsError> {
        let before = crate::app::params::values(self.sim.params(), &self.pane_state());
        let mut params: Params = self.sim.params().clone();
        let mut extra = apply_pairs(&pairs, &mut params)?;
        let fresh = match extra.preset.filter(|&p| p != self.preset) {
            Some(preset) => {
                let sim = preset.build(self.sim.seed());
                params = sim.params().clone();
                extra = apply_pairs(&pairs, &mut params)?;
                Some((preset, sim))
            }
            None => None,
        };
        params.validate().map_err(err)?;
        let scene = self.scene_for(extra.scene.as_deref())?;
        let new_run = fresh.is_some();
        if let Some((preset, sim)) = fresh {
            let seed = sim.seed();
            self.sim = sim;
            self.follow = None;
            self.use_preset(preset);
            self.start_weathering(seed);
        }
        self.sim.set_params(params).map_err(err)?;
        self.apply_settings(&extra, scene);
        if new_run {
            self.new_log();
        } else if crate::app::params::values(self.sim.params(), &self.pane_state()) != before {
            // A call that changed nothing (`setParams(params())`) is no action.
            self.log.params(pairs);
        }
        Ok(())
    }
}

#[wasm_bindgen]
impl RainApp {
    /// Sets any of the parameters `params()` returns (`app::param_table`;
    /// the README's table, `RainPaneElement.paramSpec`). `setParams(params())`
    /// changes nothing: the same preset keeps its water, the same scene its
    /// background (the visitor's photos, panorama, photo or video
    /// included). A new preset starts its own water and parameters (and a
    /// new log), and the call's other keys apply on top of those. All or
    /// nothing: a value of the wrong type, not finite, out of range or an
    /// unknown name throws an Error naming it and changes nothing.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(&mut self, obj: JsValue) -> Result<(), JsError> {
        self.set_pairs(js_pairs(&obj, "setParams")?)
    }
}
