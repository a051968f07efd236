//! Eq. 2–7: running droplets move a row at a time, leave residual water
//! behind, merge, accelerate and stop.

use super::*;

/// How many runners ahead `move_runners` asks for a runner's mass.
const PREFETCH_AHEAD: usize = 8;

/// Asks the CPU to bring `v[k]` into cache, without waiting for it (a hint:
/// nothing on targets without one, such as wasm).
#[inline(always)]
pub(super) fn prefetch<T>(v: &[T], k: usize) {
    #[cfg(target_arch = "x86_64")]
    if let Some(x) = v.get(k) {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        // SAFETY: a prefetch reads nothing and cannot fault; the pointer is
        // to a live element besides.
        unsafe { _mm_prefetch::<_MM_HINT_T0>((x as *const T).cast()) };
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (v, k);
}

impl Simulation {
    /// The three points eq. 2 chooses among below `(i, j)`, with their `d`.
    /// Under another force (`sim::force`): the three around it, left of it
    /// first.
    pub fn candidates(&self, i: usize, j: usize) -> [Option<Candidate>; 3] {
        if !self.force.is_paper() {
            return self.candidates_steered(i, j);
        }
        if j + 1 >= self.height {
            return [None; 3];
        }
        let row = (j + 1) * self.width;
        [-1i64, 0, 1].map(|k| {
            let c = i as i64 + k;
            (c >= 0 && (c as usize) < self.width).then(|| {
                let c = c as usize;
                Candidate {
                    i: c,
                    j: j + 1,
                    d: self.force.w1_at(k as i32) * self.affinity[row + c],
                    wet: self.wet_map.get(row + c),
                }
            })
        })
    }

    /// Eq. 2: the point a droplet at `(i, j)` would move to now, or `None` if
    /// it would leave the pane through the bottom edge.
    ///
    /// With water at any of `(i−1, j+1)`, `(i, j+1)`, `(i+1, j+1)` it follows
    /// the water: `(i, j+1)` first, else the wetter of the other two. With no
    /// water ahead it takes the largest `d = w1(φ, k) · f_{i+k, j+1}`
    /// (ties: straight down, then left). Under another force, the same
    /// around it (`steering.rs`).
    #[inline]
    pub fn next_point(&self, i: usize, j: usize) -> Option<(usize, usize)> {
        if !self.force.is_paper() {
            return self.steer(i, j).to.map(|t| (t % self.width, t / self.width));
        }
        if j + 1 >= self.height {
            return None;
        }
        let row = (j + 1) * self.width;
        let below = row + i;
        if self.wet_map.get(below) {
            return Some((i, j + 1));
        }
        let left = (i > 0).then(|| i - 1);
        let right = (i + 1 < self.width).then_some(i + 1);
        let wet_at = |c: Option<usize>| c.filter(|&c| self.wet_map.get(row + c));
        let (l, r) = (wet_at(left), wet_at(right));
        if l.is_some() || r.is_some() {
            // The wetter of the two; ties go left.
            let ml = l.map_or(0.0, |c| self.mass[row + c]);
            let mr = r.map_or(0.0, |c| self.mass[row + c]);
            let c = if ml >= mr { left.unwrap() } else { right.unwrap() };
            return Some((c, j + 1));
        }
        let mut best = i;
        let mut best_d = self.force.w1_at(0) * self.affinity[below];
        for (c, k) in [(left, -1), (right, 1)] {
            if let Some(c) = c {
                let d = self.force.w1_at(k) * self.affinity[row + c];
                if d > best_d {
                    best_d = d;
                    best = c;
                }
            }
        }
        Some((best, j + 1))
    }

    /// Whether any of the three points below `(i, j)` holds water.
    #[inline(always)]
    pub(super) fn water_ahead(&self, i: usize, j: usize) -> bool {
        if !self.force.is_paper() {
            return self.water_ahead_steered(i, j);
        }
        self.water_below(j * self.width + i, i, j)
    }

    /// `water_ahead` under the paper's force, for the point `k = (i, j)`:
    /// the three points below it are `k + width` and its neighbours in that
    /// row.
    #[inline(always)]
    fn water_below(&self, k: usize, i: usize, j: usize) -> bool {
        let w = self.width;
        j + 1 < self.height
            && self
                .wet_map
                .any_near(k + w - usize::from(i > 0), k + w + usize::from(i + 1 < w))
    }

    pub(super) fn move_runners(&mut self, h: f32) {
        if !self.force.is_paper() {
            return self.move_runners_steered(h);
        }
        let p = &self.params;
        let (a_d, a_w, a_dec) = (p.accel_dry_at(), p.accel_wet_at(), p.decel_dry_at());
        let mcd = p.dynamic_critical_mass_at() as f64;
        let inv_pitch = 1.0 / p.pitch_cm;
        let mut r = 0;
        while r < self.runners.len() {
            // The runners lie anywhere on the lattice, so each one's mass is a
            // cache miss: ask for one a few runners ahead while this one moves.
            if let Some(ahead) = self.runners.get(r + PREFETCH_AHEAD) {
                let k = ahead.idx as usize;
                prefetch(&self.mass, k);
                self.wet_map.prefetch(k + self.width);
                if ahead.progress + ahead.v * h * inv_pitch >= 1.0 {
                    // It moves a row this sub-step: eq. 3 weighs the affinity
                    // where it is, eq. 2 the row below.
                    prefetch(&self.affinity, k);
                    prefetch(&self.affinity, k + self.width);
                    // Eq. 4 adds to the point below, which may hold a runner.
                    prefetch(&self.mass, k + self.width);
                    prefetch(&self.runner_at, k + self.width);
                }
            }
            let run = self.runners[r];
            let (k, i, j) = (run.idx as usize, run.i as usize, run.j as usize);
            let ahead = self.water_below(k, i, j);
            if self.mass[k] < mcd && !ahead {
                if !self.slow_down(r, a_dec, h) {
                    continue;
                }
            } else {
                // Eq. 5: v = v0 + a t, a_w onto wet points, a_d onto dry.
                self.runners[r].v += if ahead { a_w } else { a_d } * h;
            }
            let run = &mut self.runners[r];
            run.progress += run.v * h * inv_pitch;
            let (mut alive, mut at) = (true, (i, j));
            while alive && self.runners[r].progress >= 1.0 {
                self.runners[r].progress -= 1.0;
                let target = self.next_point(at.0, at.1);
                alive = self.move_from(r, at, target);
                at = target.unwrap_or(at);
            }
            if alive {
                r += 1;
            }
        }
    }

    /// Eq. 7: `v' = v0 − a'_d t`. Returns false once it stops at `v = 0`
    /// (the runner is gone from index `r`).
    pub(super) fn slow_down(&mut self, r: usize, a_dec: f32, h: f32) -> bool {
        let run = &mut self.runners[r];
        run.v -= a_dec * h;
        if run.v <= 0.0 {
            run.v = 0.0;
            self.remove_runner(r);
            return false;
        }
        true
    }

    /// Moves runner `r` to `target` as eq. 2 chose it (`None`: off the pane),
    /// leaving eq. 3's residual water behind. Returns false if the runner is
    /// gone from index `r` (merged, drained or stopped).
    pub(super) fn move_to(&mut self, r: usize, target: Option<(usize, usize)>) -> bool {
        let run = self.runners[r];
        self.move_from(r, (run.i as usize, run.j as usize), target)
    }

    /// `move_to` for a runner known to stand at `(i, j)`.
    pub(super) fn move_from(&mut self, r: usize, (i, j): (usize, usize), target: Option<(usize, usize)>) -> bool {
        let k = j * self.width + i;
        debug_assert_eq!(k, self.runners[r].idx as usize);
        let m = self.mass[k];
        let res = residual_mass(m, self.affinity[k] as f64, &self.params);
        let moved = m - res;
        if moved <= 0.0 {
            // Eq. 3's first case: all of it stays; the droplet cannot go on.
            self.runners[r].v = 0.0;
            self.remove_runner(r);
            return false;
        }
        // What eq. 2 weighed, for the move log only (teaching, tests).
        let mut event = self.moves.is_some().then(|| MoveEvent {
            from: (i, j),
            to: target,
            mass_before: m,
            residual: res,
            moved,
            v_before: self.runners[r].v,
            target_mass_before: 0.0,
            target_v_before: 0.0,
            v_after: self.runners[r].v,
            affinity: self.affinity[k],
            water_ahead: self.water_ahead(i, j),
            candidates: self.candidates(i, j),
        });
        // Eq. 3: what stays behind is part of the stream.
        self.mass[k] = res;
        self.runner_at[k] = NONE;
        self.journal.touch(k);
        if res > 0.0 {
            self.trail.set(k);
            if self.force.starts_at(i, j, res) {
                self.dirty.push(k as u32);
            }
        } else {
            self.mass[k] = 0.0;
            self.mark_dry(k);
        }
        let Some((ti, tj)) = target else {
            // Off the bottom edge: drained.
            self.drained += moved;
            self.log_move(event);
            self.remove_runner(r);
            return false;
        };
        let t = tj * self.width + ti;
        let v = self.runners[r].v as f64;
        let existing = self.mass[t];
        // Eq. 4: m'_{i+k,j+1} = m_{i+k,j+1} + m_ij − m'_ij.
        self.mass[t] = existing + moved;
        if existing <= 0.0 {
            self.mark_wet(t);
        }
        self.trail.clear(t);
        self.journal.touch(t);
        self.take_mist_at(t);
        if let Some(e) = &mut event {
            e.target_mass_before = existing;
        }
        let q = self.runner_at[t];
        if q != NONE {
            // Eq. 6: two running droplets merge, momentum conserved.
            let my_progress = self.runners[r].progress;
            let other = &mut self.runners[q as usize];
            let v_other = other.v;
            other.v = ((existing * other.v as f64 + moved * v) / (existing + moved)) as f32;
            other.progress = other.progress.max(my_progress);
            let v_after = other.v;
            if let Some(e) = &mut event {
                e.target_v_before = v_other;
                e.v_after = v_after;
            }
            self.log_move(event);
            self.remove_runner(r);
            return false;
        }
        // Eq. 6 with the water met at rest (v2 = 0).
        let run = &mut self.runners[r];
        run.v = (moved * v / (moved + existing)) as f32;
        run.place(ti, tj, self.width);
        let v_after = run.v;
        self.runner_at[t] = r as u32;
        if let Some(e) = &mut event {
            e.v_after = v_after;
        }
        self.log_move(event);
        true
    }

    /// Keeps a move for the log, when one is kept.
    #[inline]
    fn log_move(&mut self, event: Option<MoveEvent>) {
        if let (Some(log), Some(e)) = (&mut self.moves, event) {
            log.push(e);
        }
    }
}
