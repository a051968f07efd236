//! Feeding (§4: sources of Fig. 9, rain, water put by hand): where new water
//! lands and how it joins what is there.

use super::*;

impl Simulation {
    pub(super) fn feed(&mut self, h: f32) {
        for s in 0..self.sources.len() {
            while self.sources[s].next_at <= self.time {
                let src = &self.sources[s];
                let (k, lo, hi) = (src.j * self.width + src.i, src.mass_min as f64, src.mass_max as f64);
                self.sources[s].next_at += self.sources[s].period_s as f64;
                let m = self.rng.range_f64(lo, hi);
                self.deposit(k, m);
            }
        }
        if self.params.rain_rate > 0.0 {
            let (w_cm, h_cm) = self.size_cm();
            let mut area_m2 = (w_cm as f64 * h_cm as f64) * 1e-4;
            // Rain per square metre of glass: a curved pane's own area.
            if let Some(patch) = self.force.patch() {
                area_m2 *= patch.area_share();
            }
            let count = self.rng.poisson(self.params.rain_rate as f64 * area_m2 * h as f64);
            let (lo, hi) = (self.params.rain_mass_min as f64, self.params.rain_mass_max as f64);
            for _ in 0..count {
                let (x, y) = self.landing_point();
                let m = self.rng.log_uniform(lo, hi);
                self.rain_drop(x, y, m);
                self.hear_impact(x, y, m, h);
            }
        }
    }

    /// Where a raindrop lands, in lattice coordinates: uniform over the
    /// glass, so where a curved pane's cells shrink fewer land in each.
    fn landing_point(&mut self) -> (f64, f64) {
        loop {
            let x = self.rng.next_f64() * self.width as f64;
            let y = self.rng.next_f64() * self.height as f64;
            let (i, j) = ((x as usize).min(self.width - 1), (y as usize).min(self.height - 1));
            let area = self
                .force
                .patch()
                .filter(|p| p.is_stretched())
                .map(|p| p.cell_area(i, j));
            if area.map_or(true, |a| self.rng.next_f64() < a) {
                return (x, y);
            }
        }
    }

    /// A raindrop of `m` grams landing at lattice coordinates `(x, y)`.
    pub(super) fn rain_drop(&mut self, x: f64, y: f64, m: f64) {
        self.raindrops += 1;
        let i = (x as usize).min(self.width - 1);
        let j = (y as usize).min(self.height - 1);
        let mut k = j * self.width + i;
        if self.params.join_on_landing {
            if let Some(host) = self.footprint_host(x, y) {
                k = host;
            }
        }
        self.deposit(k, m);
    }

    /// The largest droplet whose footprint contains `(x, y)`, if any.
    pub(super) fn footprint_host(&self, x: f64, y: f64) -> Option<usize> {
        let pitch = self.params.pitch_cm as f64;
        let reach = self.reach_points(0.0);
        let (ci, cj) = (x.floor() as i64, y.floor() as i64);
        // The widest of the three contact angles' footprints, for the test
        // that needs no radius.
        let k_widest = self.contact_k.iter().copied().fold(0.0, f64::max);
        let mut best: Option<(usize, f64)> = None;
        self.for_wet_around(ci, cj, reach, |pi, pj, k, m| {
            // The mass first: a point lighter than the best so far needs no radius.
            if best.is_some_and(|(_, bm)| m <= bm) {
                return;
            }
            // Lattice points sit at the centres of their cells.
            let (dx, dy) = ((pi as f64 + 0.5 - x) * pitch, (pj as f64 + 0.5 - y) * pitch);
            let dist = (dx * dx + dy * dy).sqrt();
            // Nor does water too light to reach `(x, y)` at any angle.
            if settling::radius_surely_below(m, k_widest, dist, dist) {
                return;
            }
            let rc = self.contact_radius_of(k);
            if dx * dx + dy * dy <= rc * rc {
                best = Some((k, m));
            }
        });
        best.map(|(k, _)| k)
    }

    /// Adds water to point `k`: joins a running droplet there with its
    /// momentum conserved (eq. 6 with the new water at rest), or a resting one
    /// (then checked by eq. 1 at the next settle).
    pub(super) fn deposit(&mut self, k: usize, m: f64) {
        self.fed += m;
        self.place(k, m);
        self.take_mist_at(k);
    }

    /// Puts `m` grams at point `k` as `deposit` does, without counting them
    /// as fed (water already on the pane, moved: a wiper's bead).
    pub(super) fn place(&mut self, k: usize, m: f64) {
        let old = self.mass[k];
        self.mass[k] = old + m;
        self.journal.touch(k);
        if old <= 0.0 {
            self.mark_wet(k);
        }
        let r = self.runner_at[k];
        if r != NONE {
            let run = &mut self.runners[r as usize];
            run.v = (old * run.v as f64 / (old + m)) as f32;
        } else {
            self.dirty.push(k as u32);
        }
    }
}
