//! The `rain` preset shown as a window that has been raining: the fresh
//! preset draws at once, and its weathering (`sim::Weathering`, minutes of
//! the preset's own rain at a fixed `dt`) runs a slice each frame within a
//! small budget, then is swapped in. The first frame waits for none of it.

use super::RainApp;
use crate::sim::Weathering;

/// The least a frame gives the weathering, ms; a slow frame gives a quarter
/// of its own interval (software rendering: a few frames in all).
const BUDGET_MS: f64 = 4.0;
/// Steps run between looks at the clock.
const SLICE: usize = 30;

impl RainApp {
    /// The preset's weathering from `seed`, if it has one; its copy of the
    /// preset is made in the next frame's slice, not here (the first frame
    /// waits for none of it).
    pub(super) fn start_weathering(&mut self, seed: u64) {
        self.weathering = None;
        self.weather_seed = (self.preset.weathering_seconds() > 0.0).then_some(seed);
        self.weathered_ms = None;
        self.weathering_ms = 0.0;
    }

    /// The visitor has changed the water itself (a droplet, a finger, a
    /// loaded state, explicit steps): theirs is kept, the weathering dropped.
    pub(super) fn cancel_weathering(&mut self) {
        self.weathering = None;
        self.weather_seed = None;
    }

    /// One frame's slice; swaps the weathered pane in when it is done,
    /// with the parameters set meanwhile.
    pub(super) fn weather(&mut self, dt_s: f64) {
        let t0 = super::now_ms();
        if let Some(seed) = self.weather_seed.take() {
            self.weathering = Weathering::new(self.preset, seed).map(Box::new);
        }
        let Some(w) = self.weathering.as_mut() else { return };
        let budget = BUDGET_MS.max(dt_s.min(0.5) * 1000.0 * 0.25);
        let mut done = false;
        while !done && super::now_ms() - t0 < budget {
            done = w.advance(SLICE);
        }
        self.weathering_ms += super::now_ms() - t0;
        if !done {
            return;
        }
        let params = self.sim.params().clone();
        let mut sim = self.weathering.take().expect("checked above").into_simulation();
        if &params != sim.params() && sim.set_params(params).is_err() {
            return;
        }
        self.sim = sim;
        self.follow = None;
        self.weathered_ms = Some(self.weathering_ms);
        self.weathered_at_ms = Some(super::now_ms());
    }

    /// 0..1 while the weathering runs; 1 when done or where there is none.
    pub(super) fn weathering_progress(&self) -> f64 {
        match (&self.weathering, self.weather_seed) {
            (Some(w), _) => w.progress() as f64,
            (None, Some(_)) => 0.0,
            (None, None) => 1.0,
        }
    }
}
