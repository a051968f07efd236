//! The fog on S1 and the mist on S2 (`sim::film`) as the simulation runs
//! them: made when humidity or mist first asks, stepped with the lattice,
//! the mist taken up by the lattice's water where it lands or runs, the fog
//! wiped by a finger.

use super::*;
use crate::sim::film::{FilmWeather, MIST_SHARE};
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
        let (mut joined, mut beads) = (Vec::new(), Vec::new());
        self.film.get_or_insert_with(|| Box::new(Film::new(w, hgt, seed))).step(
            FilmWeather {
                h: h as f64,
                humidity,
                mist_rate,
                evaporation_rate: evaporation,
                pitch_cm: pitch,
            },
            &self.mass,
            &mut joined,
            &mut beads,
        );
        self.bead_inside(beads);
        // Mist landing on standing water joins it.
        for (k, m) in joined {
            self.fed += m;
            self.mass[k] += m;
            self.journal.touch(k);
        }
        if let Some(inside) = self.inside.as_mut() {
            inside.substep(h);
        }
    }

    /// The parameters of the inner surface's lattice: this pane's, with no
    /// weather of its own (no rain, mist, fog or wipers); its water dries
    /// only when the room's air does.
    pub(super) fn inside_params(p: &Params) -> Params {
        Params {
            rain_rate: 0.0,
            mist: 0.0,
            humidity: 0.0,
            wiper: crate::sim::WiperMode::Off,
            // No wind inside the car or the room; the pane's roll is S1's too.
            wind_kmh: 0.0,
            evaporation_rate: if p.humidity > 0.0 { 0.0 } else { p.evaporation_rate },
            coalesce: true,
            join_on_landing: true,
            ..p.clone()
        }
    }

    /// The inner surface S1's lattice, once fog has beaded up there.
    pub fn inside(&self) -> Option<&Simulation> {
        self.inside.as_deref()
    }

    /// Water arriving at point `k` takes up the mist under its footprint:
    /// it joins the lattice's water there (and is counted as fed from the
    /// mist).
    #[inline(always)]
    pub(super) fn take_mist_at(&mut self, k: usize) {
        if self.film.is_some() {
            self.take_film_mist_at(k);
        }
    }

    fn take_film_mist_at(&mut self, k: usize) {
        let Some(film) = self.film.as_mut() else {
            return;
        };
        let radius = self.contact_k[RESTING] * fast_cbrt(self.mass[k]) / self.params.pitch_cm as f64;
        let taken = film.take_mist(k % self.width, k / self.width, radius);
        if taken > 0.0 {
            self.fed += taken;
            self.mass[k] += taken;
            self.journal.touch(k);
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
            let beads = film.wipe(at(x0), at(y0), at(x1), at(y1), radius_cm as f64 / p, p);
            self.bead_inside(beads);
        }
        // The droplets inside that the finger meets go with it, to just
        // ahead of where it stops: wiping gathers them.
        if let Some(inside) = self.inside.as_mut() {
            inside.push_water(x0, y0, x1, y1, radius_cm);
        }
        Ok(())
    }

    /// Water under a finger from `(x0, y0)` to `(x1, y1)` (cm), `radius_cm`
    /// each side, moved to just ahead of its end.
    fn push_water(&mut self, x0: f32, y0: f32, x1: f32, y1: f32, radius_cm: f32) {
        let p = self.params.pitch_cm;
        let len = (x1 - x0).hypot(y1 - y0);
        let (ux, uy) = if len > 0.0 {
            ((x1 - x0) / len, (y1 - y0) / len)
        } else {
            (0.0, 0.0)
        };
        let under = |i: usize, j: usize| {
            let (x, y) = ((i as f32 + 0.5) * p, (j as f32 + 0.5) * p);
            // Distance to the segment.
            let t = if len > 0.0 {
                (((x - x0) * ux + (y - y0) * uy) / len).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (cx, cy) = (x0 + t * (x1 - x0), y0 + t * (y1 - y0));
            (x - cx).hypot(y - cy) <= radius_cm
        };
        let met: Vec<usize> = self
            .wet
            .iter()
            .map(|&k| k as usize)
            .filter(|&k| under(k % self.width, k / self.width))
            .collect();
        if met.is_empty() {
            return;
        }
        let ahead = radius_cm + p;
        let (ex, ey) = ((x1 + ux * ahead).max(0.0), (y1 + uy * ahead).max(0.0));
        let ei = ((ex / p) as usize).min(self.width - 1);
        let ej = ((ey / p) as usize).min(self.height - 1);
        let to = ej * self.width + ei;
        let mut carried = 0.0;
        for k in met {
            if k == to {
                continue;
            }
            carried += self.mass[k];
            self.take_for_wiper(k, 0.0);
        }
        if carried > 0.0 {
            self.place(to, carried);
        }
    }

    /// Fog that beaded up becomes droplets on S1's lattice, made the first
    /// time.
    fn bead_inside(&mut self, beads: Vec<(usize, f64)>) {
        if beads.is_empty() {
            return;
        }
        if self.inside.is_none() {
            let params = Self::inside_params(&self.params);
            let seed = self.seed ^ 0x1D51_DE00;
            let inside =
                Simulation::new(self.width, self.height, params, seed).expect("this pane's own size and parameters");
            self.inside = Some(Box::new(inside));
        }
        let inside = self.inside.as_mut().expect("made above");
        for (k, m) in beads {
            inside.deposit(k, m);
        }
    }

    /// The fog and mist, once humidity or mist has made them.
    pub fn film(&self) -> Option<&Film> {
        self.film.as_deref()
    }
}
