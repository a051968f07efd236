//! The fog on S1 and the mist on S2 (`sim::film`) as the simulation runs
//! them: made when humidity or mist first asks, stepped with the lattice,
//! the mist taken up by the lattice's water where it lands or runs, the fog
//! wiped by a finger.

use super::*;
use crate::sim::film::MIST_SHARE;
use crate::sim::Film;

impl Simulation {
    pub(super) fn run_film(&mut self, h: f32) {
        let p = &self.params;
        if self.film.is_none() && p.humidity <= 0.0 && p.mist <= 0.0 {
            return;
        }
        let pitch = p.pitch_cm as f64;
        // Raindrops' mean mass (log-uniform between min and max).
        let (lo, hi) = (p.rain_mass_min as f64, p.rain_mass_max as f64);
        let mean = if hi > lo { (hi - lo) / (hi / lo).ln() } else { lo };
        // drops/s/m² × g × share × m² per point.
        let mist_rate = p.rain_rate as f64 * mean * MIST_SHARE * p.mist as f64 * pitch * pitch * 1e-4;
        let (humidity, evaporation) = (p.humidity as f64, p.evaporation_rate as f64);
        let (w, hgt, seed) = (self.width, self.height, self.seed);
        let mut joined = Vec::new();
        self.film.get_or_insert_with(|| Box::new(Film::new(w, hgt, seed))).step(
            h as f64,
            humidity,
            mist_rate,
            evaporation,
            pitch,
            &self.mass,
            &mut joined,
        );
        // Mist landing on standing water joins it.
        for (k, m) in joined {
            self.fed += m;
            self.mass[k] += m;
        }
    }

    /// Water arriving at point `k` takes up the mist under its footprint:
    /// it joins the lattice's water there (and is counted as fed from the
    /// mist).
    pub(super) fn take_mist_at(&mut self, k: usize) {
        let Some(film) = self.film.as_mut() else {
            return;
        };
        let radius = self.contact_k[RESTING] * fast_cbrt(self.mass[k]) / self.params.pitch_cm as f64;
        let taken = film.take_mist(k % self.width, k / self.width, radius);
        if taken > 0.0 {
            self.fed += taken;
            self.mass[k] += taken;
        }
    }

    /// A finger wiping the fog inside the pane from `(x0, y0)` to `(x1, y1)`
    /// (cm from the pane's top-left corner), `radius_cm` wide each side.
    pub fn wipe_fog(&mut self, x0: f32, y0: f32, x1: f32, y1: f32, radius_cm: f32) -> Result<(), SimError> {
        for (what, v) in [("wipe x", x0), ("wipe y", y0), ("wipe x", x1), ("wipe y", y1)] {
            if !v.is_finite() || v.abs() > 1.0e6 {
                return Err(SimError::InvalidValue {
                    what,
                    value: v as f64,
                    expected: "finite cm on or near the pane",
                });
            }
        }
        if !(radius_cm.is_finite() && radius_cm > 0.0 && radius_cm <= 50.0) {
            return Err(SimError::InvalidValue {
                what: "wipe radius",
                value: radius_cm as f64,
                expected: "cm in (0, 50]",
            });
        }
        if let Some(film) = self.film.as_mut() {
            let p = self.params.pitch_cm as f64;
            // Lattice point (i, j) sits at ((i + ½)·pitch, (j + ½)·pitch).
            let at = |v: f32| v as f64 / p - 0.5;
            film.wipe(at(x0), at(y0), at(x1), at(y1), radius_cm as f64 / p);
        }
        Ok(())
    }

    /// The fog and mist, once humidity or mist has made them.
    pub fn film(&self) -> Option<&Film> {
        self.film.as_deref()
    }
}
