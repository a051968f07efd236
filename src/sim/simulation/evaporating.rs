//! Evaporation of resting water (beyond the paper): diffusion-limited, a
//! slice of the wet points visited each sub-step.

use super::*;

impl Simulation {
    pub(super) fn evaporate(&mut self, h: f32) {
        let rate = self.params.evaporation_rate as f64;
        if rate <= 0.0 || self.wet.is_empty() {
            return;
        }
        self.evap_credit += self.wet.len() as f64 / EVAP_SLICES as f64;
        let slice = self.evap_credit.floor() as usize;
        self.evap_credit -= slice as f64;
        let dt = h as f64 * EVAP_SLICES as f64;
        let mut pos = self.evap_cursor.min(self.wet.len());
        let mut visited = 0;
        while visited < slice && !self.wet.is_empty() {
            if pos >= self.wet.len() {
                pos = 0;
            }
            let k = self.wet[pos] as usize;
            // The wet points lie anywhere: ask for one a few visits ahead.
            if let Some(&ahead) = self.wet.get(pos + 8) {
                running::prefetch(&self.mass, ahead as usize);
                running::prefetch(&self.runner_at, ahead as usize);
            }
            visited += 1;
            if self.runner_at[k] != NONE {
                pos += 1;
                continue;
            }
            let m = self.mass[k];
            // Resting water: `contact_radius_of` without asking again.
            let loss = rate * (self.contact_k[self.resting_kind(k)] * fast_cbrt(m)) * dt;
            if m - loss <= EVAP_FLOOR {
                self.evaporated += m;
                self.mass[k] = 0.0;
                self.mark_dry(k);
                // The last wet point moved into `pos`: visit it next.
            } else {
                self.evaporated += loss;
                self.mass[k] = m - loss;
                self.journal.touch(k);
                pos += 1;
            }
        }
        self.evap_cursor = pos;
    }
}
