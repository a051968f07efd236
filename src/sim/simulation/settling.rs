//! Eq. 1 and coalescence: resting water that touches merges (beyond the
//! paper), and a resting droplet above the static critical mass starts to run.

use super::*;

impl Simulation {
    pub(super) fn settle(&mut self) {
        if self.dirty.is_empty() {
            return;
        }
        let mut dirty = std::mem::take(&mut self.dirty);
        for &k in &dirty {
            let k = k as usize;
            if self.mass[k] <= 0.0 || self.runner_at[k] != NONE {
                continue;
            }
            let k = if self.params.coalesce { self.coalesce_at(k) } else { k };
            // Eq. 1: runs only above the static critical mass.
            if self.runner_at[k] == NONE && self.force.starts_at(k % self.width, k / self.width, self.mass[k]) {
                self.start_runner(k);
            }
        }
        dirty.clear();
        // Points fed while settling (none today) would be lost otherwise.
        dirty.append(&mut self.dirty);
        self.dirty = dirty;
    }

    /// Calls `f` with each wet point within `reach` of lattice point
    /// `(ci, cj)` (a square, cut at the lattice's edges), row by row:
    /// `(i, j, index, mass)`.
    #[inline]
    pub(super) fn for_wet_around(&self, ci: i64, cj: i64, reach: i64, mut f: impl FnMut(i64, i64, usize, f64)) {
        let (w, h) = (self.width as i64, self.height as i64);
        let (i0, i1) = ((ci - reach).max(0), (ci + reach).min(w - 1));
        if i0 > i1 {
            return;
        }
        for pj in (cj - reach).max(0)..=(cj + reach).min(h - 1) {
            let row = pj as usize * self.width;
            self.wet_map.for_each_one(row + i0 as usize, row + i1 as usize, |k| {
                f((k - row) as i64, pj, k, self.mass[k])
            });
        }
    }

    /// Resting droplets whose footprints touch the one at `k` merge into the
    /// largest of them. Returns where the merged droplet is.
    pub(super) fn coalesce_at(&mut self, k: usize) -> usize {
        let pitch = self.params.pitch_cm as f64;
        let rc_k = self.contact_radius_of(k);
        let reach = self.reach_points(rc_k);
        let (ci, cj) = ((k % self.width) as i64, (k / self.width) as i64);
        let mut group = std::mem::take(&mut self.group);
        self.for_wet_around(ci, cj, reach, |pi, pj, q, _| {
            if q == k || self.runner_at[q] != NONE {
                return;
            }
            let (dx, dy) = ((pi - ci) as f64 * pitch, (pj - cj) as f64 * pitch);
            let dist = (dx * dx + dy * dy).sqrt();
            if self.surely_apart(q, dist - rc_k, dist) {
                return;
            }
            let rc_q = self.contact_radius_of(q);
            if dist < rc_k + rc_q {
                group.push(q);
            }
        });
        if group.is_empty() {
            self.group = group;
            return k;
        }
        let mut winner = k;
        for &q in &group {
            if self.mass[q] > self.mass[winner] {
                winner = q;
            }
        }
        group.push(k);
        let mut gained = 0.0;
        for &q in &group {
            if q != winner {
                gained += self.mass[q];
                self.mass[q] = 0.0;
                self.mark_dry(q);
            }
        }
        group.clear();
        self.group = group;
        self.mass[winner] += gained;
        // The merged droplet is a droplet of its own, no longer part of a stream.
        self.trail.clear(winner);
        self.journal.touch(winner);
        winner
    }

    /// Whether the resting water at `q` surely has a footprint radius below
    /// `gap` (the distance `dist` to a footprint's centre less its radius):
    /// `radius_surely_below` with its own contact angle.
    #[inline]
    fn surely_apart(&self, q: usize, gap: f64, dist: f64) -> bool {
        radius_surely_below(self.mass[q], self.contact_k[self.resting_kind(q)], gap, dist)
    }

    /// How many lattice points away a footprint touching one of contact radius
    /// `rc` may sit, bounded by the largest droplet that can rest here.
    pub(super) fn reach_points(&self, rc: f64) -> i64 {
        let rc_max = self.contact_k[RESTING] * fast_cbrt(self.force.largest_resting());
        (((rc + rc_max) / self.params.pitch_cm as f64).ceil() as i64).clamp(1, MAX_REACH)
    }

    /// Which contact angle the water at `k` has (see `Droplet::contact_angle`).
    pub(super) fn angle_kind(&self, k: usize) -> usize {
        if self.runner_at[k] != NONE {
            let (i, j) = (k % self.width, k / self.width);
            if self.water_ahead(i, j) {
                RECEDING
            } else {
                ADVANCING
            }
        } else {
            self.resting_kind(k)
        }
    }

    /// Which contact angle resting water at `k` has: receding where it is a
    /// stream's residual water, else the resting angle.
    #[inline]
    pub(super) fn resting_kind(&self, k: usize) -> usize {
        if self.trail.get(k) {
            RECEDING
        } else {
            RESTING
        }
    }

    /// Footprint radius of the water at `k`, cm (`r sin θ`, eq. 11).
    pub(super) fn contact_radius_of(&self, k: usize) -> f64 {
        self.contact_k[self.angle_kind(k)] * fast_cbrt(self.mass[k])
    }

    pub(super) fn start_runner(&mut self, k: usize) {
        self.runner_at[k] = self.runners.len() as u32;
        self.runners.push(Runner::at(k, self.width, 0.0, 0.0));
        self.trail.clear(k);
        self.journal.touch(k);
    }

    pub(super) fn remove_runner(&mut self, r: usize) {
        let gone = self.runners.swap_remove(r);
        self.runner_at[gone.idx as usize] = NONE;
        self.journal.touch(gone.idx as usize);
        if r < self.runners.len() {
            let moved = self.runners[r].idx as usize;
            self.runner_at[moved] = r as u32;
        }
    }
}

/// Whether water of mass `m` with contact constant `k` surely has a footprint
/// radius below `gap` (at distance `dist`), told from its mass without a cube
/// root: `r_c = k·m^(1/3) < gap` where `m < (gap/k)³`, with a margin (1e-4 on
/// the cube, 3e-5 on the radius) far wider than `fast_cbrt`'s error (1e-6
/// over the masses where that is measured) and the rounding of `gap`. Where
/// in doubt it says no, and the radius is taken, so what touches is decided
/// exactly as with the radius.
#[inline]
pub(super) fn radius_surely_below(m: f64, k: f64, gap: f64, dist: f64) -> bool {
    if !(gap > 1e-9 * dist && (1e-9..=1e3).contains(&m)) {
        return false;
    }
    let g = gap / k;
    m * (1.0 + 1e-4) < g * g * g
}
