//! §2.1: the discrete surface model. Water lives on the lattice points of the
//! pane as a mass per point; a droplet whose mass exceeds the static critical
//! mass runs down one row at a time, leaves residual water behind and merges
//! with what it meets.
//!
//! Cost follows the water, not the lattice: the simulation keeps a list of wet
//! points and a list of running droplets, and a step touches only those (and
//! the points newly fed). Nothing scans the whole lattice after `new`.
//!
//! Conventions: `i` runs across the pane (0 = left), `j` down it (0 = top);
//! a droplet at `(i, j)` moves to `(i + k, j + 1)` with `k ∈ {−1, 0, 1}`.
//! Water reaching below the bottom row leaves the pane and is counted as
//! drained; droplets never leave through the sides (at the side columns only
//! the moves that stay on the lattice are candidates).

mod snapshot;
mod wiping;

pub use snapshot::SNAPSHOT_VERSION;
use wiping::WiperState;

use super::affinity;
use super::rng::Rng;
use super::shape::{contact_radius, droplet_radius};
use super::{Params, SimError};

const NONE: u32 = u32::MAX;
/// Flag: this point's water was left behind by a running droplet (eq. 3), so
/// it is part of a stream and takes the receding angle θ_R (§2.3).
const TRAIL: u8 = 1;

/// Largest time step taken in one go; longer `dt`s are split into sub-steps
/// of at most this, so motion, feeding and merging stay fine-grained.
pub const MAX_SUBSTEP: f32 = 1.0 / 60.0;
/// Longest `dt` one call to `step` simulates. A larger `dt` (a tab coming
/// back after minutes) is clamped to this, so the pane resumes as if it had
/// been paused instead of jumping.
pub const MAX_STEP_DT: f32 = 1.0;
/// Largest lattice, in points (4096 × 4096).
pub const MAX_POINTS: usize = 1 << 24;
/// Evaporation visits one slice of the wet points per sub-step, with the time
/// step scaled up to match, so its cost is `wet / EVAP_SLICES` a sub-step and
/// each point loses its water about once a simulated second (evaporation
/// takes minutes, so the coarse clock does not show).
const EVAP_SLICES: usize = 60;
/// Water below this (g) is too little to draw or to matter: it evaporates
/// at once.
const EVAP_FLOOR: f64 = 1.0e-6;
/// Coalescence looks for touching droplets at most this many points away.
const MAX_REACH: i64 = 16;

/// One wet lattice point as the renderer needs it: where, how much, how fast,
/// and the cap's sphere (eq. 9–11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Droplet {
    /// Column, across the pane.
    pub i: usize,
    /// Row, down the pane.
    pub j: usize,
    /// Mass `m_ij`, g.
    pub mass: f32,
    /// Speed down the pane, cm/s (0 for resting water).
    pub velocity: f32,
    /// Radius `r` of the cap's sphere, cm (eq. 11).
    pub radius: f32,
    /// Contact angle, radians: θ resting, θ_A running with no water ahead,
    /// θ_R following other water (running or left behind as a stream).
    pub contact_angle: f32,
}

/// A source of Fig. 9: random amounts of water fed at a fixed point, every
/// `period_s` seconds.
#[derive(Clone, Debug, PartialEq)]
pub struct Source {
    pub i: usize,
    pub j: usize,
    /// Least mass fed at once, g.
    pub mass_min: f32,
    /// Most mass fed at once, g (uniform between min and max).
    pub mass_max: f32,
    /// Seconds between feeds.
    pub period_s: f32,
    /// Simulated time of the next feed.
    next_at: f64,
}

/// One move of a running droplet, recorded when `record_moves(true)` is on
/// (for tests and for teaching: every row a droplet crosses).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MoveEvent {
    /// Where the droplet was.
    pub from: (usize, usize),
    /// Where it went; `None` when it left through the bottom edge.
    pub to: Option<(usize, usize)>,
    /// `m_ij` before the move, g.
    pub mass_before: f64,
    /// `m'_ij` left behind (eq. 3), g.
    pub residual: f64,
    /// `m_ij − m'_ij`, carried on (eq. 4), g.
    pub moved: f64,
    /// Speed before the move, cm/s.
    pub v_before: f32,
    /// Water already at the target before the move, g.
    pub target_mass_before: f64,
    /// Speed of the water at the target before the move (0 if resting).
    pub target_v_before: f32,
    /// Speed of the merged droplet after the move (eq. 6).
    pub v_after: f32,
}

#[derive(Clone, Copy, Debug)]
struct Runner {
    /// Lattice index of the point the droplet is on.
    idx: u32,
    /// Speed, cm/s (eq. 5 and eq. 7).
    v: f32,
    /// Progress towards the next row, in rows: carried from sub-step to
    /// sub-step so the speed is honoured at any frame rate.
    progress: f32,
}

/// The lattice simulation of §2.1.
#[derive(Clone, Debug)]
pub struct Simulation {
    width: usize,
    height: usize,
    params: Params,
    seed: u64,
    rng: Rng,
    /// Mass per point, g. f64 so that the mass ledger holds to 1e-12 over
    /// millions of moves.
    mass: Vec<f64>,
    affinity: Vec<f32>,
    /// Whether `set_affinity` changed the field since it was drawn from the
    /// seed (then a snapshot must carry it).
    affinity_edited: bool,
    flags: Vec<u8>,
    /// Index into `wet`, or NONE.
    wet_pos: Vec<u32>,
    /// The wet points (mass > 0).
    wet: Vec<u32>,
    /// Index into `runners`, or NONE.
    runner_at: Vec<u32>,
    runners: Vec<Runner>,
    /// Points fed since the last sub-step: checked for coalescence and eq. 1.
    dirty: Vec<u32>,
    sources: Vec<Source>,
    time: f64,
    steps: u64,
    fed: f64,
    drained: f64,
    evaporated: f64,
    evap_cursor: usize,
    /// Fractional visits owed to evaporation: `wet / EVAP_SLICES` accrue each
    /// sub-step, so every point is visited once per EVAP_SLICES sub-steps on
    /// average however few points are wet.
    evap_credit: f64,
    raindrops: u64,
    moves: Option<Vec<MoveEvent>>,
    /// Contact radius of 1 g of water at θ, θ_A, θ_R (cm): `r_c(m) = k·m^(1/3)`
    /// by eq. 11, so the hot loops take one cube root and no trigonometry.
    contact_k: [f64; 3],
    /// Where the wiper blades are in their sweep and the water they carry.
    wipers: WiperState,
}

const RESTING: usize = 0;
const ADVANCING: usize = 1;
const RECEDING: usize = 2;

fn contact_constants(p: &Params) -> [f64; 3] {
    [p.contact_angle_deg, p.advancing_angle_deg, p.receding_angle_deg]
        .map(|deg| contact_radius(1.0, deg.to_radians()) as f64)
}

impl Simulation {
    /// A dry `width × height` lattice (width across, height down) with the
    /// affinity field drawn from `seed`.
    pub fn new(width: usize, height: usize, params: Params, seed: u64) -> Result<Simulation, SimError> {
        if width == 0 || height == 0 {
            return Err(SimError::BadLatticeSize {
                width,
                height,
                reason: "width and height must be at least 1",
            });
        }
        if width.checked_mul(height).map_or(true, |n| n > MAX_POINTS) {
            return Err(SimError::BadLatticeSize {
                width,
                height,
                reason: "more than 4096×4096 points",
            });
        }
        params.validate()?;
        let pitch = params.pitch_cm;
        super::wiper::check_fit(&params, width as f32 * pitch, height as f32 * pitch)?;
        let n = width * height;
        let affinity = affinity::generate(width, height, &params, seed);
        let wipers = WiperState::new(&params);
        let contact_k = contact_constants(&params);
        Ok(Simulation {
            width,
            height,
            rng: Rng::new(seed),
            seed,
            params,
            mass: vec![0.0; n],
            affinity,
            affinity_edited: false,
            flags: vec![0; n],
            wet_pos: vec![NONE; n],
            wet: Vec::new(),
            runner_at: vec![NONE; n],
            runners: Vec::new(),
            dirty: Vec::new(),
            sources: Vec::new(),
            time: 0.0,
            steps: 0,
            fed: 0.0,
            drained: 0.0,
            evaporated: 0.0,
            evap_cursor: 0,
            evap_credit: 0.0,
            raindrops: 0,
            moves: None,
            contact_k,
            wipers,
        })
    }

    // ----- reading the state -------------------------------------------------

    pub fn width(&self) -> usize {
        self.width
    }
    pub fn height(&self) -> usize {
        self.height
    }
    pub fn params(&self) -> &Params {
        &self.params
    }
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// Simulated seconds since `new`.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Calls to `step` so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// The pane's size in cm (width, height).
    pub fn size_cm(&self) -> (f32, f32) {
        (
            self.width as f32 * self.params.pitch_cm,
            self.height as f32 * self.params.pitch_cm,
        )
    }

    /// `m_ij`, g; 0 outside the lattice.
    pub fn mass(&self, i: usize, j: usize) -> f32 {
        self.index(i, j).map_or(0.0, |k| self.mass[k] as f32)
    }

    /// `f_ij`; 0 outside the lattice.
    pub fn affinity(&self, i: usize, j: usize) -> f32 {
        self.index(i, j).map_or(0.0, |k| self.affinity[k])
    }

    /// The whole affinity field, row-major (`j * width + i`).
    pub fn affinity_field(&self) -> &[f32] {
        &self.affinity
    }

    /// Whether a running droplet is at `(i, j)`.
    pub fn is_running(&self, i: usize, j: usize) -> bool {
        self.index(i, j).is_some_and(|k| self.runner_at[k] != NONE)
    }

    /// Speed of the droplet at `(i, j)`, cm/s (0 if resting or dry).
    pub fn velocity(&self, i: usize, j: usize) -> f32 {
        match self.index(i, j) {
            Some(k) if self.runner_at[k] != NONE => self.runners[self.runner_at[k] as usize].v,
            _ => 0.0,
        }
    }

    /// Water on the pane, g.
    /// Water on the pane, g, including what the wiper blades carry.
    pub fn total_mass(&self) -> f64 {
        self.wet.iter().map(|&k| self.mass[k as usize]).sum::<f64>() + self.wipers.bead_mass()
    }
    /// Water fed so far (rain, sources, `add_water`, `scatter`), g.
    pub fn fed_mass(&self) -> f64 {
        self.fed
    }
    /// Water that ran off the bottom edge, g.
    pub fn drained_mass(&self) -> f64 {
        self.drained
    }
    /// Water that evaporated, g.
    pub fn evaporated_mass(&self) -> f64 {
        self.evaporated
    }
    /// Raindrops that have landed so far (from `rain_rate` and `drop_rain_at`).
    pub fn raindrops(&self) -> u64 {
        self.raindrops
    }
    /// Droplets running now.
    pub fn running_count(&self) -> usize {
        self.runners.len()
    }
    /// Wet lattice points now.
    pub fn wet_count(&self) -> usize {
        self.wet.len()
    }
    pub fn sources(&self) -> &[Source] {
        &self.sources
    }

    /// Starts (or stops) recording every move in a log read by `take_moves`.
    pub fn record_moves(&mut self, on: bool) {
        self.moves = on.then(Vec::new);
    }

    /// The moves recorded since the last call (empty if not recording).
    pub fn take_moves(&mut self) -> Vec<MoveEvent> {
        self.moves.as_mut().map(std::mem::take).unwrap_or_default()
    }

    /// One `Droplet` per wet point, in no particular order.
    pub fn droplets(&self) -> impl Iterator<Item = Droplet> + '_ {
        let theta = self.params.contact_angle_deg.to_radians();
        let theta_a = self.params.advancing_angle_deg.to_radians();
        let theta_r = self.params.receding_angle_deg.to_radians();
        self.wet.iter().map(move |&k| {
            let k = k as usize;
            let (i, j) = (k % self.width, k / self.width);
            let r = self.runner_at[k];
            let (velocity, angle) = if r != NONE {
                let ahead = self.water_ahead(i, j);
                (self.runners[r as usize].v, if ahead { theta_r } else { theta_a })
            } else if self.flags[k] & TRAIL != 0 {
                (0.0, theta_r)
            } else {
                (0.0, theta)
            };
            let mass = self.mass[k] as f32;
            Droplet {
                i,
                j,
                mass,
                velocity,
                radius: droplet_radius(mass, angle),
                contact_angle: angle,
            }
        })
    }

    /// Eq. 2: the point a droplet at `(i, j)` would move to now, or `None` if
    /// it would leave the pane through the bottom edge.
    ///
    /// With water at any of `(i−1, j+1)`, `(i, j+1)`, `(i+1, j+1)` it follows
    /// the water: `(i, j+1)` first, else the wetter of the other two. With no
    /// water ahead it takes the largest `d = w1(φ, k) · f_{i+k, j+1}`
    /// (ties: straight down, then left).
    pub fn next_point(&self, i: usize, j: usize) -> Option<(usize, usize)> {
        if j + 1 >= self.height {
            return None;
        }
        let row = (j + 1) * self.width;
        let below = row + i;
        if self.mass[below] > 0.0 {
            return Some((i, j + 1));
        }
        let left = (i > 0).then(|| i - 1);
        let right = (i + 1 < self.width).then_some(i + 1);
        let ml = left.map_or(0.0, |c| self.mass[row + c]);
        let mr = right.map_or(0.0, |c| self.mass[row + c]);
        if ml > 0.0 || mr > 0.0 {
            let c = if ml >= mr { left.unwrap() } else { right.unwrap() };
            return Some((c, j + 1));
        }
        let mut best = i;
        let mut best_d = self.params.w1_at(0) * self.affinity[below];
        for (c, k) in [(left, -1), (right, 1)] {
            if let Some(c) = c {
                let d = self.params.w1_at(k) * self.affinity[row + c];
                if d > best_d {
                    best_d = d;
                    best = c;
                }
            }
        }
        Some((best, j + 1))
    }

    // ----- changing the state ------------------------------------------------

    /// Puts `mass` grams of water at `(i, j)` (a droplet placed by the page,
    /// or water fed by hand). It runs at the next step if it exceeds `m_c^s`.
    pub fn add_water(&mut self, i: usize, j: usize, mass: f32) -> Result<(), SimError> {
        let k = self.checked_index(i, j)?;
        check_mass("mass", mass)?;
        self.deposit(k, mass as f64);
        Ok(())
    }

    /// Sets `f_ij`, which must be in [0, 1].
    pub fn set_affinity(&mut self, i: usize, j: usize, f: f32) -> Result<(), SimError> {
        let k = self.checked_index(i, j)?;
        if !(f.is_finite() && (0.0..=1.0).contains(&f)) {
            return Err(SimError::InvalidValue {
                what: "affinity",
                value: f as f64,
                expected: "a value in 0..=1",
            });
        }
        self.affinity[k] = f;
        self.affinity_edited = true;
        Ok(())
    }

    /// Replaces the parameters, live (the angle, the rain rate, …). Resting
    /// droplets are checked against the new critical mass at the next step.
    /// Changing `affinity_*` or `pitch_cm` draws the affinity field anew from
    /// the seed (replacing any `set_affinity` edits).
    pub fn set_params(&mut self, params: Params) -> Result<(), SimError> {
        params.validate()?;
        let pitch = params.pitch_cm;
        super::wiper::check_fit(&params, self.width as f32 * pitch, self.height as f32 * pitch)?;
        // New blades: what the old ones carry is left where they stand.
        // A new mode starts at once: no pause left over from intermittent.
        if params.wiper != self.params.wiper {
            self.wipers.pause_left = 0.0;
        }
        if self.wipers.geometry_changes(&self.params, &params) {
            self.leave_beads();
            let (phase, pause) = (self.wipers.phase, self.wipers.pause_left);
            self.wipers = WiperState::new(&params);
            self.wipers.phase = phase;
            self.wipers.pause_left = pause;
        }
        let field_changed = params.affinity_mean != self.params.affinity_mean
            || params.affinity_contrast != self.params.affinity_contrast
            || params.affinity_scale_cm != self.params.affinity_scale_cm
            || params.pitch_cm != self.params.pitch_cm;
        self.params = params;
        self.contact_k = contact_constants(&self.params);
        if field_changed {
            self.affinity = affinity::generate(self.width, self.height, &self.params, self.seed);
            self.affinity_edited = false;
        }
        // The critical mass may have dropped: every resting point is a candidate.
        self.dirty.extend(self.wet.iter().copied());
        Ok(())
    }

    /// Adds a source of Fig. 9, fed first at the next step.
    pub fn add_source(
        &mut self,
        i: usize,
        j: usize,
        mass_min: f32,
        mass_max: f32,
        period_s: f32,
    ) -> Result<(), SimError> {
        self.checked_index(i, j)?;
        check_mass("mass_min", mass_min)?;
        check_mass("mass_max", mass_max)?;
        if mass_min > mass_max {
            return Err(SimError::Inconsistent(
                "a source's mass_min must not exceed its mass_max",
            ));
        }
        if !(period_s.is_finite() && period_s >= 0.01) {
            return Err(SimError::InvalidValue {
                what: "period_s",
                value: period_s as f64,
                expected: "seconds >= 0.01",
            });
        }
        self.sources.push(Source {
            i,
            j,
            mass_min,
            mass_max,
            period_s,
            next_at: self.time,
        });
        Ok(())
    }

    pub fn clear_sources(&mut self) {
        self.sources.clear();
    }

    /// A raindrop of `mass` g landing at `(x_cm, y_cm)` from the pane's
    /// top-left corner: with `join_on_landing` it joins the droplet whose
    /// footprint it hits, otherwise it sits at the nearest lattice point.
    pub fn drop_rain_at(&mut self, x_cm: f32, y_cm: f32, mass: f32) -> Result<(), SimError> {
        let (w, h) = self.size_cm();
        if !(x_cm.is_finite() && y_cm.is_finite() && (0.0..w).contains(&x_cm) && (0.0..h).contains(&y_cm)) {
            return Err(SimError::InvalidValue {
                what: "raindrop position (cm)",
                value: if x_cm.is_finite() { y_cm as f64 } else { x_cm as f64 },
                expected: "a point on the pane",
            });
        }
        check_mass("mass", mass)?;
        let p = self.params.pitch_cm as f64;
        self.rain_drop(x_cm as f64 / p, y_cm as f64 / p, mass as f64);
        Ok(())
    }

    /// Fig. 10: `count` random amounts of water (uniform in
    /// `mass_min..=mass_max` g) at random points, in advance.
    pub fn scatter(&mut self, count: usize, mass_min: f32, mass_max: f32) -> Result<(), SimError> {
        check_mass("mass_min", mass_min)?;
        check_mass("mass_max", mass_max)?;
        if mass_min > mass_max {
            return Err(SimError::Inconsistent(
                "scatter's mass_min must not exceed its mass_max",
            ));
        }
        for _ in 0..count {
            let k = self.rng.below(self.mass.len());
            let m = self.rng.range_f64(mass_min as f64, mass_max as f64);
            self.deposit(k, m);
        }
        Ok(())
    }

    /// Advances the pane by `dt` seconds: feeding, then eq. 1 for the points
    /// fed, then every running droplet (eq. 2–7), then evaporation. `dt` above
    /// `MAX_STEP_DT` is clamped; it is split into sub-steps of at most
    /// `MAX_SUBSTEP`. A negative or non-finite `dt` is refused.
    pub fn step(&mut self, dt: f32) -> Result<(), SimError> {
        if !(dt.is_finite() && dt >= 0.0) {
            return Err(SimError::InvalidValue {
                what: "dt",
                value: dt as f64,
                expected: "finite seconds >= 0",
            });
        }
        let dt = dt.min(MAX_STEP_DT);
        let n = (dt / MAX_SUBSTEP).ceil().max(1.0) as usize;
        let h = dt / n as f32;
        if h > 0.0 {
            for _ in 0..n {
                self.substep(h);
            }
        }
        self.steps += 1;
        Ok(())
    }

    fn substep(&mut self, h: f32) {
        self.time += h as f64;
        self.feed(h);
        self.run_wipers(h);
        self.settle();
        self.move_runners(h);
        self.evaporate(h);
    }

    // ----- feeding -----------------------------------------------------------

    fn feed(&mut self, h: f32) {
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
            let area_m2 = (w_cm as f64 * h_cm as f64) * 1e-4;
            let count = self.rng.poisson(self.params.rain_rate as f64 * area_m2 * h as f64);
            let (lo, hi) = (self.params.rain_mass_min as f64, self.params.rain_mass_max as f64);
            for _ in 0..count {
                let x = self.rng.next_f64() * self.width as f64;
                let y = self.rng.next_f64() * self.height as f64;
                let m = self.rng.log_uniform(lo, hi);
                self.rain_drop(x, y, m);
            }
        }
    }

    /// A raindrop of `m` grams landing at lattice coordinates `(x, y)`.
    fn rain_drop(&mut self, x: f64, y: f64, m: f64) {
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
    fn footprint_host(&self, x: f64, y: f64) -> Option<usize> {
        let pitch = self.params.pitch_cm as f64;
        let reach = self.reach_points(0.0);
        let (ci, cj) = (x.floor() as i64, y.floor() as i64);
        let mut best: Option<(usize, f64)> = None;
        for dj in -reach..=reach {
            for di in -reach..=reach {
                let (pi, pj) = (ci + di, cj + dj);
                if pi < 0 || pj < 0 || pi >= self.width as i64 || pj >= self.height as i64 {
                    continue;
                }
                let k = pj as usize * self.width + pi as usize;
                let m = self.mass[k];
                if m <= 0.0 {
                    continue;
                }
                // Lattice points sit at the centres of their cells.
                let (dx, dy) = ((pi as f64 + 0.5 - x) * pitch, (pj as f64 + 0.5 - y) * pitch);
                let rc = self.contact_radius_of(k);
                if dx * dx + dy * dy <= rc * rc && best.map_or(true, |(_, bm)| m > bm) {
                    best = Some((k, m));
                }
            }
        }
        best.map(|(k, _)| k)
    }

    /// Adds water to point `k`: joins a running droplet there with its
    /// momentum conserved (eq. 6 with the new water at rest), or a resting one
    /// (then checked by eq. 1 at the next settle).
    fn deposit(&mut self, k: usize, m: f64) {
        self.fed += m;
        self.place(k, m);
    }

    /// Puts `m` grams at point `k` as `deposit` does, without counting them
    /// as fed (water already on the pane, moved: a wiper's bead).
    fn place(&mut self, k: usize, m: f64) {
        let old = self.mass[k];
        self.mass[k] = old + m;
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

    // ----- eq. 1 and coalescence --------------------------------------------

    fn settle(&mut self) {
        if self.dirty.is_empty() {
            return;
        }
        let mut dirty = std::mem::take(&mut self.dirty);
        let mcs = self.params.static_critical_mass_at() as f64;
        for &k in &dirty {
            let k = k as usize;
            if self.mass[k] <= 0.0 || self.runner_at[k] != NONE {
                continue;
            }
            let k = if self.params.coalesce { self.coalesce_at(k) } else { k };
            // Eq. 1: runs only above the static critical mass.
            if self.mass[k] > mcs && self.runner_at[k] == NONE {
                self.start_runner(k);
            }
        }
        dirty.clear();
        // Points fed while settling (none today) would be lost otherwise.
        dirty.append(&mut self.dirty);
        self.dirty = dirty;
    }

    /// Resting droplets whose footprints touch the one at `k` merge into the
    /// largest of them. Returns where the merged droplet is.
    fn coalesce_at(&mut self, k: usize) -> usize {
        let pitch = self.params.pitch_cm as f64;
        let rc_k = self.contact_radius_of(k);
        let reach = self.reach_points(rc_k);
        let (ci, cj) = ((k % self.width) as i64, (k / self.width) as i64);
        let mut group: Vec<usize> = Vec::new();
        for dj in -reach..=reach {
            for di in -reach..=reach {
                let (pi, pj) = (ci + di, cj + dj);
                if (di == 0 && dj == 0) || pi < 0 || pj < 0 || pi >= self.width as i64 || pj >= self.height as i64 {
                    continue;
                }
                let q = pj as usize * self.width + pi as usize;
                if self.mass[q] <= 0.0 || self.runner_at[q] != NONE {
                    continue;
                }
                let rc_q = self.contact_radius_of(q);
                let (dx, dy) = (di as f64 * pitch, dj as f64 * pitch);
                if (dx * dx + dy * dy).sqrt() < rc_k + rc_q {
                    group.push(q);
                }
            }
        }
        if group.is_empty() {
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
        self.mass[winner] += gained;
        // The merged droplet is a droplet of its own, no longer part of a stream.
        self.flags[winner] &= !TRAIL;
        winner
    }

    /// How many lattice points away a footprint touching one of contact radius
    /// `rc` may sit, bounded by the largest droplet that can rest here.
    fn reach_points(&self, rc: f64) -> i64 {
        let biggest = self.params.static_critical_mass_at().min(2.0);
        let rc_max = self.contact_k[RESTING] * fast_cbrt(biggest as f64);
        (((rc + rc_max) / self.params.pitch_cm as f64).ceil() as i64).clamp(1, MAX_REACH)
    }

    /// Which contact angle the water at `k` has (see `Droplet::contact_angle`).
    fn angle_kind(&self, k: usize) -> usize {
        if self.runner_at[k] != NONE {
            let (i, j) = (k % self.width, k / self.width);
            if self.water_ahead(i, j) {
                RECEDING
            } else {
                ADVANCING
            }
        } else if self.flags[k] & TRAIL != 0 {
            RECEDING
        } else {
            RESTING
        }
    }

    /// Footprint radius of the water at `k`, cm (`r sin θ`, eq. 11).
    fn contact_radius_of(&self, k: usize) -> f64 {
        self.contact_k[self.angle_kind(k)] * fast_cbrt(self.mass[k])
    }

    fn start_runner(&mut self, k: usize) {
        self.runner_at[k] = self.runners.len() as u32;
        self.runners.push(Runner {
            idx: k as u32,
            v: 0.0,
            progress: 0.0,
        });
        self.flags[k] &= !TRAIL;
    }

    fn remove_runner(&mut self, r: usize) {
        let gone = self.runners.swap_remove(r);
        self.runner_at[gone.idx as usize] = NONE;
        if r < self.runners.len() {
            let moved = self.runners[r].idx as usize;
            self.runner_at[moved] = r as u32;
        }
    }

    // ----- eq. 2–7: running droplets ----------------------------------------

    /// Whether any of the three points below `(i, j)` holds water.
    fn water_ahead(&self, i: usize, j: usize) -> bool {
        if j + 1 >= self.height {
            return false;
        }
        let row = (j + 1) * self.width;
        (i > 0 && self.mass[row + i - 1] > 0.0)
            || self.mass[row + i] > 0.0
            || (i + 1 < self.width && self.mass[row + i + 1] > 0.0)
    }

    fn move_runners(&mut self, h: f32) {
        let p = &self.params;
        let (a_d, a_w, a_dec) = (p.accel_dry_at(), p.accel_wet_at(), p.decel_dry_at());
        let mcd = p.dynamic_critical_mass_at() as f64;
        let inv_pitch = 1.0 / p.pitch_cm;
        let mut r = 0;
        while r < self.runners.len() {
            let k = self.runners[r].idx as usize;
            let (i, j) = (k % self.width, k / self.width);
            let ahead = self.water_ahead(i, j);
            let run = &mut self.runners[r];
            if self.mass[k] < mcd && !ahead {
                // Eq. 7: v' = v0 − a'_d t, and it stops at v = 0.
                run.v -= a_dec * h;
                if run.v <= 0.0 {
                    run.v = 0.0;
                    self.remove_runner(r);
                    continue;
                }
            } else {
                // Eq. 5: v = v0 + a t, a_w onto wet points, a_d onto dry.
                run.v += if ahead { a_w } else { a_d } * h;
            }
            run.progress += run.v * h * inv_pitch;
            let mut alive = true;
            while alive && self.runners[r].progress >= 1.0 {
                self.runners[r].progress -= 1.0;
                alive = self.move_one_row(r);
            }
            if alive {
                r += 1;
            }
        }
    }

    /// Moves runner `r` one row down (eq. 2–4, 6). Returns false if the
    /// runner is gone from index `r` (merged, drained or stopped).
    fn move_one_row(&mut self, r: usize) -> bool {
        let k = self.runners[r].idx as usize;
        let (i, j) = (k % self.width, k / self.width);
        let m = self.mass[k];
        let res = residual_mass(m, self.affinity[k] as f64, &self.params);
        let moved = m - res;
        if moved <= 0.0 {
            // Eq. 3's first case: all of it stays; the droplet cannot go on.
            self.runners[r].v = 0.0;
            self.remove_runner(r);
            return false;
        }
        let target = self.next_point(i, j);
        // Eq. 3: what stays behind is part of the stream.
        self.mass[k] = res;
        self.runner_at[k] = NONE;
        if res > 0.0 {
            self.flags[k] |= TRAIL;
            if res > self.params.static_critical_mass_at() as f64 {
                self.dirty.push(k as u32);
            }
        } else {
            self.mass[k] = 0.0;
            self.mark_dry(k);
        }
        let v_before = self.runners[r].v;
        let mut event = MoveEvent {
            from: (i, j),
            to: target,
            mass_before: m,
            residual: res,
            moved,
            v_before,
            target_mass_before: 0.0,
            target_v_before: 0.0,
            v_after: v_before,
        };
        let Some((ti, tj)) = target else {
            // Off the bottom edge: drained.
            self.drained += moved;
            if let Some(log) = &mut self.moves {
                log.push(event);
            }
            self.runners.swap_remove(r);
            if r < self.runners.len() {
                let mv = self.runners[r].idx as usize;
                self.runner_at[mv] = r as u32;
            }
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
        self.flags[t] &= !TRAIL;
        let q = self.runner_at[t];
        if q != NONE {
            // Eq. 6: two running droplets merge, momentum conserved.
            let my_progress = self.runners[r].progress;
            let other = &mut self.runners[q as usize];
            event.target_mass_before = existing;
            event.target_v_before = other.v;
            other.v = ((existing * other.v as f64 + moved * v) / (existing + moved)) as f32;
            other.progress = other.progress.max(my_progress);
            event.v_after = other.v;
            if let Some(log) = &mut self.moves {
                log.push(event);
            }
            // Remove r without touching runner_at[k], already cleared.
            self.runners.swap_remove(r);
            if r < self.runners.len() {
                let mv = self.runners[r].idx as usize;
                self.runner_at[mv] = r as u32;
            }
            return false;
        }
        // Eq. 6 with the water met at rest (v2 = 0).
        let run = &mut self.runners[r];
        run.v = (moved * v / (moved + existing)) as f32;
        run.idx = t as u32;
        event.target_mass_before = existing;
        event.v_after = run.v;
        self.runner_at[t] = r as u32;
        if let Some(log) = &mut self.moves {
            log.push(event);
        }
        true
    }

    // ----- evaporation (beyond the paper) ------------------------------------

    fn evaporate(&mut self, h: f32) {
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
            visited += 1;
            if self.runner_at[k] != NONE {
                pos += 1;
                continue;
            }
            let m = self.mass[k];
            let loss = rate * self.contact_radius_of(k) * dt;
            if m - loss <= EVAP_FLOOR {
                self.evaporated += m;
                self.mass[k] = 0.0;
                self.mark_dry(k);
                // The last wet point moved into `pos`: visit it next.
            } else {
                self.evaporated += loss;
                self.mass[k] = m - loss;
                pos += 1;
            }
        }
        self.evap_cursor = pos;
    }

    // ----- bookkeeping -------------------------------------------------------

    fn mark_wet(&mut self, k: usize) {
        if self.wet_pos[k] == NONE {
            self.wet_pos[k] = self.wet.len() as u32;
            self.wet.push(k as u32);
        }
    }

    fn mark_dry(&mut self, k: usize) {
        let p = self.wet_pos[k];
        if p == NONE {
            return;
        }
        self.wet.swap_remove(p as usize);
        if (p as usize) < self.wet.len() {
            let moved = self.wet[p as usize] as usize;
            self.wet_pos[moved] = p;
        }
        self.wet_pos[k] = NONE;
        self.flags[k] = 0;
    }

    fn index(&self, i: usize, j: usize) -> Option<usize> {
        (i < self.width && j < self.height).then(|| j * self.width + i)
    }

    fn checked_index(&self, i: usize, j: usize) -> Result<usize, SimError> {
        self.index(i, j).ok_or(SimError::OutOfBounds {
            i,
            j,
            width: self.width,
            height: self.height,
        })
    }
}

/// Cube root for the hot loops (footprint radii): an exponent-halving first
/// guess refined by two Newton steps, relative error below 1e-6 over
/// 1e-9..1e3 g, several times cheaper than the correctly rounded `f64::cbrt`
/// (which profiling showed was most of a step's time).
#[inline]
fn fast_cbrt(x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let bits = x.to_bits();
    // Divide the biased exponent (and mantissa, as a linear guess) by three.
    let mut y = f64::from_bits(bits / 3 + 0x2A9F_7893_782D_A1CE);
    y = (2.0 * y + x / (y * y)) * (1.0 / 3.0);
    y = (2.0 * y + x / (y * y)) * (1.0 / 3.0);
    y = (2.0 * y + x / (y * y)) * (1.0 / 3.0);
    y
}

fn check_mass(what: &'static str, m: f32) -> Result<(), SimError> {
    if m.is_finite() && m > 0.0 && m <= 1.0e3 {
        Ok(())
    } else {
        Err(SimError::InvalidValue {
            what,
            value: m as f64,
            expected: "grams, finite, > 0 and <= 1000",
        })
    }
}

/// Eq. 3: the mass `m'_ij` left behind at a point of affinity `f` by a
/// droplet of mass `m` running on:
///
/// - `m`                                  if `m < f·m_min`
/// - `w2·f·(m − f·m_min) + f·m_min`       if `f·m_min ≤ m ≤ f·m_min + (m_max − m_min)/w2`
/// - `f·m_max`                            otherwise.
///
/// Continuous at both breakpoints: at the lower one both sides give
/// `f·m_min`; at the upper one the middle case gives
/// `w2·f·(m_max − m_min)/w2 + f·m_min = f·m_max`.
pub fn residual_mass(m: f64, f: f64, p: &Params) -> f64 {
    let (m_min, m_max, w2) = (p.m_min as f64, p.m_max as f64, p.w2 as f64);
    let lo = f * m_min;
    if m < lo {
        return m;
    }
    let hi = lo + (m_max - m_min) / w2;
    if m <= hi {
        w2 * f * (m - lo) + lo
    } else {
        f * m_max
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn fast_cbrt_is_accurate() {
        let mut x = 1e-9;
        while x < 1e3 {
            let e = (super::fast_cbrt(x) / x.cbrt() - 1.0).abs();
            assert!(e < 1e-6, "cbrt({x}): relative error {e}");
            x *= 1.37;
        }
        assert_eq!(super::fast_cbrt(0.0), 0.0);
        assert_eq!(super::fast_cbrt(-1.0), 0.0);
    }
}
