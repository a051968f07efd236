//! `setParams`: the simulation's parameters and the pane's own settings
//! (ray rule, lens, view, transparency, background), all or nothing, and
//! logged for a replay (`pane::run_log`).

use super::error::refuse;
use super::param_values::{apply_all, values, PaneSettings, Value};
use super::{Background, PaneError, RainPane, VisitorBackground};
use crate::sim::Params;

impl RainPane {
    /// The background `name` asks for, if it differs from the current one;
    /// an error where this pane cannot show it (a panorama or a photo not
    /// loaded, an unknown name).
    pub fn background_for(&self, name: Option<&str>) -> Result<Option<Background>, PaneError> {
        let Some(s) = name.filter(|&s| s != self.background.name()) else {
            return Ok(None);
        };
        match Background::from_name(s) {
            Some(b @ (Background::Panorama | Background::Photo)) => match (b, &self.visitor) {
                (Background::Panorama, Some(VisitorBackground::Panorama(_)))
                | (Background::Photo, Some(VisitorBackground::Photo(..))) => Ok(Some(b)),
                _ => unknown_background(s),
            },
            Some(b) => Ok(Some(b)),
            None => unknown_background(s),
        }
    }

    /// The pane's own settings (a checked background, if it changes).
    pub(super) fn apply_settings(&mut self, extra: &PaneSettings, background: Option<Background>) {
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
        }
        if let Some(on) = extra.transparent {
            self.transparent = on;
        }
        if let Some(on) = extra.antialias {
            self.antialias = on;
        }
        if let Some(b) = background.filter(|&b| b != self.background) {
            self.live = None;
            self.background = b;
            self.start_scene();
        }
    }

    /// Sets any of the parameters `params()` names (`pane::param_table`),
    /// in the page's names and values. `set_params(params())` changes
    /// nothing: the same preset keeps its water, the same background its
    /// pictures. A new preset starts its own water and parameters (and a
    /// new log), and the other keys apply on top of those. All or nothing:
    /// a value of the wrong type, not finite, out of range or an unknown
    /// name is refused, naming it, and nothing changes. A call that changes
    /// nothing is no action in the log.
    pub fn set_params(&mut self, pairs: Vec<(String, Value)>) -> Result<(), PaneError> {
        let before = values(self.sim.params(), &self.pane_state());
        let mut params: Params = self.sim.params().clone();
        let mut extra = apply_all(&pairs, &mut params)?;
        let fresh = match extra.preset.filter(|&p| p != self.preset) {
            Some(preset) => {
                let sim = preset.build(self.sim.seed());
                params = sim.params().clone();
                extra = apply_all(&pairs, &mut params)?;
                Some((preset, sim))
            }
            None => None,
        };
        // Checked on the lattice it goes to, before anything changes.
        fresh.as_ref().map_or(&self.sim, |(_, sim)| sim).check_params(&params)?;
        let background = self.background_for(extra.scene.as_deref())?;
        let new_run = fresh.is_some();
        if let Some((preset, sim)) = fresh {
            let seed = sim.seed();
            self.sim = sim;
            self.forget_droplets();
            self.use_preset(preset);
            self.start_weathering(seed);
        }
        self.sim.set_params(params)?;
        self.apply_settings(&extra, background);
        if new_run {
            self.new_log();
        } else if values(self.sim.params(), &self.pane_state()) != before {
            self.log.params(pairs);
        }
        Ok(())
    }

    /// Every parameter under the page's names (what `set_params` takes back
    /// unchanged).
    pub fn params(&self) -> Vec<(&'static str, Value)> {
        values(self.sim.params(), &self.pane_state())
    }
}

fn unknown_background<T>(s: &str) -> Result<T, PaneError> {
    refuse(format!(
        "scene {s:?}: expected day, night or test (or panorama or photo once one is loaded)"
    ))
}
