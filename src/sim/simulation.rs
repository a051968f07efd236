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
//! the moves that stay on the lattice are candidates). With the pane turned
//! in its plane or wind over it, the moves follow the force instead
//! (`sim::force`), and water drains through whichever edge it points out of.

mod evaporating;
mod feeding;
mod fog_and_mist;
mod hearing;
mod journal;
mod move_event;
mod point_bits;
mod reading;
mod running;
mod settling;
mod snapshot;
mod steering;
mod wiping;

pub use move_event::{Candidate, MoveEvent};

use journal::Journal;
pub use journal::JournalMark;
use point_bits::PointBits;
pub use snapshot::SNAPSHOT_VERSION;
use wiping::WiperState;

use super::affinity;
use super::force::Force;
use super::rng::Rng;
use super::shape::{contact_radius, droplet_radius};
use super::{Params, SimError};

const NONE: u32 = u32::MAX;
/// A wet point's flag in a snapshot: its water was left behind by a running
/// droplet (eq. 3), so it is part of a stream and takes the receding angle
/// θ_R (§2.3); `Simulation::trail` while it runs.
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

#[derive(Clone, Copy, Debug)]
struct Runner {
    /// Lattice index of the point the droplet is on.
    idx: u32,
    /// The same point as `(i, j)`: the hot loop needs both, and a division
    /// for each droplet each sub-step costs more than keeping them.
    i: u32,
    j: u32,
    /// Speed, cm/s (eq. 5 and eq. 7).
    v: f32,
    /// Progress towards the next row, in rows: carried from sub-step to
    /// sub-step so the speed is honoured at any frame rate.
    progress: f32,
}

impl Runner {
    /// A runner at lattice index `k` of a lattice `width` points wide.
    fn at(k: usize, width: usize, v: f32, progress: f32) -> Runner {
        let mut r = Runner {
            idx: 0,
            i: 0,
            j: 0,
            v,
            progress,
        };
        r.place(k % width, k / width, width);
        r
    }

    /// Puts it at `(i, j)`, its lattice index with it.
    fn place(&mut self, i: usize, j: usize, width: usize) {
        (self.idx, self.i, self.j) = ((j * width + i) as u32, i as u32, j as u32);
    }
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
    /// Eq. 3's residual water: the points left behind by a running droplet,
    /// part of its stream (they recede at θ_R) until water joins them.
    trail: PointBits,
    /// Index into `wet`, or NONE.
    wet_pos: Vec<u32>,
    /// The wet points (mass > 0).
    wet: Vec<u32>,
    /// The same points, one bit each: set exactly where the mass is above
    /// zero (kept by `mark_wet` and `mark_dry`).
    wet_map: PointBits,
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
    /// What can be heard, while `record_sounds(true)` is on.
    sounds: Option<Box<super::sounds::Sounds>>,
    /// Contact radius of 1 g of water at θ, θ_A, θ_R (cm): `r_c(m) = k·m^(1/3)`
    /// by eq. 11, so the hot loops take one cube root and no trigonometry.
    contact_k: [f64; 3],
    /// The force in the pane's plane (`sim::force`) of these parameters.
    force: Force,
    /// Where the wiper blades are in their sweep and the water they carry.
    wipers: WiperState,
    /// Fog and mist (`sim::film`), made when first needed.
    film: Option<Box<super::Film>>,
    /// The inner surface S1's own lattice, once fog has beaded up there:
    /// its droplets run by the same rules (eq. 1–7).
    inside: Option<Box<Simulation>>,
    /// The points whose water changed, for readers (`journal`).
    journal: Journal,
    /// Room for the droplets one coalescence merges, kept so that a sub-step
    /// asks the allocator for none (empty between calls).
    group: Vec<usize>,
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
        super::curve::check_fit(&params, width, height)?;
        let force = Force::over(&params, width, height);
        Ok(Simulation {
            width,
            height,
            rng: Rng::new(seed),
            seed,
            params,
            mass: vec![0.0; n],
            affinity,
            affinity_edited: false,
            trail: PointBits::new(n),
            wet_pos: vec![NONE; n],
            wet: Vec::new(),
            wet_map: PointBits::new(n),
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
            sounds: None,
            contact_k,
            force,
            wipers,
            film: None,
            inside: None,
            journal: Journal::new(),
            group: Vec::new(),
        })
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
        self.check_params(&params)?;
        // The same parameters again change nothing (a page's round trip).
        if params == self.params {
            return Ok(());
        }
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
        if let Some(inside) = self.inside.as_mut() {
            inside.set_params(Self::inside_params(&params))?;
        }
        self.params = params;
        self.contact_k = contact_constants(&self.params);
        self.force = Force::over(&self.params, self.width, self.height);
        if field_changed {
            self.affinity = affinity::generate(self.width, self.height, &self.params, self.seed);
            self.affinity_edited = false;
        }
        // The critical mass may have dropped: every resting point is a candidate.
        self.dirty.extend(self.wet.iter().copied());
        self.journal.forget_all();
        Ok(())
    }

    /// Whether `set_params(params)` would take them: each value in range,
    /// and the wipers and the glass's curve fitting this lattice.
    pub fn check_params(&self, params: &Params) -> Result<(), SimError> {
        params.validate()?;
        let pitch = params.pitch_cm;
        super::wiper::check_fit(params, self.width as f32 * pitch, self.height as f32 * pitch)?;
        super::curve::check_fit(params, self.width, self.height)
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
        let (x, y) = (x_cm as f64 / p, y_cm as f64 / p);
        self.rain_drop(x, y, mass as f64);
        self.hear_impact(x, y, mass as f64, 0.0);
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
        let swept = self.run_wipers(h);
        self.settle();
        self.move_runners(h);
        self.evaporate(h);
        self.run_film(h);
        if self.sounds.is_some() {
            self.hear_levels(h, swept);
        }
    }

    // ----- bookkeeping -------------------------------------------------------

    pub(super) fn mark_wet(&mut self, k: usize) {
        if self.wet_pos[k] == NONE {
            self.wet_pos[k] = self.wet.len() as u32;
            self.wet.push(k as u32);
            self.wet_map.set(k);
        }
        self.journal.touch(k);
    }

    pub(super) fn mark_dry(&mut self, k: usize) {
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
        self.wet_map.clear(k);
        self.trail.clear(k);
        self.journal.touch(k);
    }

    pub(super) fn index(&self, i: usize, j: usize) -> Option<usize> {
        (i < self.width && j < self.height).then(|| j * self.width + i)
    }

    pub(super) fn checked_index(&self, i: usize, j: usize) -> Result<usize, SimError> {
        self.index(i, j).ok_or(SimError::OutOfBounds {
            i,
            j,
            width: self.width,
            height: self.height,
        })
    }
}

/// Cube root for the hot loops (footprint radii): an exponent-halving first
/// guess refined by three Newton steps, relative error below 1e-6 over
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
