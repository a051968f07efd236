//! Beyond the paper: the force on a droplet as a vector in the pane's plane.
//!
//! The paper's droplet feels gravity's share along a pane inclined at φ,
//! `m g sin φ`, always down the lattice, against a retention force of the
//! contact line that does not depend on φ: eq. 1 and eq. 7 compare `m` with
//! `m_c(90°) / sin φ`, which is the force `m g sin φ` against `m_c(90°) g`.
//! Here the force on a droplet of mass `m` is
//!
//! ```text
//! F = m g sin φ · ĝ + F_wind,    F_wind = ½ ρ_air C A(m) U² · û
//! ```
//!
//! with `ĝ` gravity's direction on the pane (`Params::roll_deg`), `U` the air
//! speed over the outside of the glass (`Params::wind_kmh`) and `û` its
//! direction (`Params::wind_dir_deg`), and `A(m)` the cap's cross-section
//! facing the flow: the circular segment of the sphere of eq. 11 cut at
//! θ (eq. 9–10), `A = r² (θ − sin θ cos θ)`, so `A ∝ m^(2/3)` and a small
//! droplet feels more wind per gram than a big one.
//!
//! The paper's rules, generalised (`Heading` carries what they need):
//! - eq. 1: a resting droplet runs when `|F| > m_c^s(90°) g`;
//! - eq. 7: a running one with no water ahead slows when `|F| < m_c^d(90°) g`;
//! - eq. 5: `a = a(90°) · s` with `s = |F| / (m g)` (the paper's `sin φ`);
//! - eq. 2: the candidates are the three of the eight neighbours nearest
//!   around `F`'s direction; a candidate at angle `δ` from `F` has the weight
//!   `w1(δ) = w1_c · (w1_s / w1_c)^(|δ| / 45°)`, geometric between the
//!   paper's straight-on weight `w1_c = w1(90°, 0)` at `δ = 0` and its
//!   sideways weight at `δ = ±45°`, `w1_s = 1 − (1 − w1(90°, ±1)) · min(s, 1)`
//!   (the paper's dependence on `sin φ` read as one on `s`; left of `F` takes
//!   `k = −1`'s, right `k = +1`'s); a geometric mean never reaches zero, so
//!   the candidates 67.5° away keep a positive weight;
//! - a move advances the droplet by its offset's length along `F̂`, in
//!   pitches (1 for each of the paper's three moves down the lattice), and
//!   eq. 5's speed is spent on that distance.
//!
//! Edges: the candidate nearest `F` leaves the lattice only through an edge
//! that `F` points out of (it is within 22.5° of `F`), and then the water
//! drains there; a candidate beside it that leaves the lattice drains too
//! where `F` points out through that edge (weighed with the affinity of the
//! point it leaves), and is closed where the edge lies along `F`, as the
//! sides are in the paper.
//!
//! Under Furmidge's retention (`sim::retention`) the grip in eq. 1 and 7
//! grows with the droplet, `G m^(1/3)` for `m_c^s(90°) g`, and the rules
//! above compare `|F|` with it.
//!
//! On curved glass (`sim::curve`) gravity's share is each lattice point's
//! own: `g sin φ(i, j) · ĝ(i, j)` from the glass's normal there, and the
//! rules above take it point by point; a move's advance along `F̂` is its
//! length on the glass (`Heading::stretch`).
//!
//! With `roll_deg = 0`, `wind_kmh = 0`, flat glass and the paper's retention the
//! simulation does not use any of this: it runs the paper's arithmetic
//! exactly (`Params::paper_force`).
//!
//! # Calibration of the drag
//! `C` (the drag coefficient with the boundary layer's slowing of the air
//! near the glass folded in) is set so that a 50 µL droplet (0.05 g) at
//! Table 1's θ = 60° on a level pane is shed by a 15 m/s (54 km/h) air flow:
//! its drag then equals Table 1's retention `m_c^s(90°) g`. Wind-tunnel
//! studies of drop shedding on hydrophilic surfaces (Milne & Amirfazli,
//! Langmuir 25 (2009) 14155; White & Schmucker, 2008) find critical air
//! speeds of roughly 10–25 m/s for drops of tens of microlitres. With the
//! retention constant, the model's critical speed falls as `m^(−1/3)`
//! (25.7 m/s at 10 µL, 11.9 m/s at 100 µL); measured ones fall more slowly,
//! since a bigger drop's longer contact line also holds it more strongly.

use super::curve::{world_down, Patch};
use super::retention::grip_per_mass_1_3;
use super::shape::droplet_radius;
use super::{Params, Retention};
use std::sync::Arc;

/// g, cm/s².
pub const GRAVITY: f64 = 981.0;
/// Air at 20 °C, g/cm³.
pub const AIR_DENSITY: f64 = 1.204e-3;
/// The calibration droplet: 0.05 g (50 µL) at θ = 60°, ...
pub const CALIBRATION_MASS_G: f64 = 0.05;
/// ... shed on a level pane by this air speed, m/s.
pub const CALIBRATION_SPEED_MS: f64 = 15.0;

/// An edge is open when `F̂` points out through it by more than this
/// (`cos 90°` in f32 is not quite 0).
const OPEN_EDGE: f64 = 1.0e-3;

/// The eight neighbours by direction: `n · 45°` from `+j` towards `+i`.
pub const NEIGHBOURS: [(i64, i64); 8] = [(0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1)];

/// A droplet's cross-section facing a flow along the glass, per `g^(2/3)`:
/// `A(m) = r(m)² (θ − sin θ cos θ)`, the circular segment of eq. 11's
/// sphere cut at θ.
pub fn cross_section_per_mass_2_3(contact_angle_deg: f32) -> f64 {
    let theta = contact_angle_deg.to_radians() as f64;
    let r1 = droplet_radius(1.0, contact_angle_deg.to_radians()) as f64;
    r1 * r1 * (theta - theta.sin() * theta.cos())
}

/// The most a droplet can weigh and still rest under gravity alone and
/// Furmidge's retention where the pane's slope is `s` (`sin φ`):
/// `m g s = G m^(1/3)` at `m = (G / (g s))^(3/2)`; infinite on a level pane.
pub fn furmidge_critical_mass(p: &Params, s: f64) -> f64 {
    (grip_per_mass_1_3(p) / (GRAVITY * s)).powf(1.5)
}

/// The drag coefficient `C`, from the calibration point (module docs).
pub fn drag_coefficient() -> f64 {
    let t1 = Params::paper_table1();
    let hold = t1.static_critical_mass as f64 * GRAVITY;
    let area = cross_section_per_mass_2_3(t1.contact_angle_deg) * CALIBRATION_MASS_G.powf(2.0 / 3.0);
    let u = CALIBRATION_SPEED_MS * 100.0;
    hold / (0.5 * AIR_DENSITY * area * u * u)
}

/// The unit vector at `deg` from `+j` towards `+i`, as (i, j).
pub fn direction(deg: f32) -> [f64; 2] {
    let a = (deg as f64).to_radians();
    [a.sin(), a.cos()]
}

/// The force field of one set of parameters (see the module docs).
#[derive(Clone, Debug)]
pub struct Force {
    /// `m_c^s(φ)` and `m_c^d(φ)`, compared with the mass where there is no
    /// wind: then `|F| = m g sin φ`, so that is the same rule, in the
    /// paper's arithmetic.
    mcs_phi: f64,
    mcd_phi: f64,
    /// `sin φ`, as the paper's f32.
    sin_phi: f32,
    /// Eq. 2's `w1(φ, k)` for k = −1, 0, 1 (`Params::w1_at`), taken once
    /// rather than a sine at every move.
    w1_phi: [f32; 3],
    paper: bool,
    /// `g sin φ · ĝ`, cm/s² (times the mass: dyn).
    gravity: [f64; 2],
    /// `½ ρ C a U² · û`, dyn per `g^(2/3)`.
    wind: [f64; 2],
    /// `ĝ`: where a droplet heads when the forces cancel.
    down: [f64; 2],
    /// `m_c^s(90°) g` and `m_c^d(90°) g`, dyn; under Furmidge's retention
    /// the grips per `g^(1/3)`.
    hold_static: f64,
    hold_dynamic: f64,
    windy: bool,
    furmidge: bool,
    /// The heaviest droplet that can rest, g (at most 2).
    largest_resting: f64,
    /// Curved glass: its patch and world down in the pane's frame.
    curved: Option<(Arc<Patch>, [f64; 3])>,
}

/// What the generalised eq. 1, 2, 5 and 7 need of one droplet's force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Heading {
    /// `F̂` (or `ĝ` where `F = 0`), as (i, j).
    pub dir: [f64; 2],
    /// `|F|`, dyn.
    pub magnitude: f64,
    /// `|F| / (m g)`: the paper's `sin φ` for this droplet.
    pub s: f64,
    /// `F̂`'s direction, degrees from `+j` towards `+i`.
    pub angle_deg: f64,
    /// The neighbour nearest `F̂` (index into `NEIGHBOURS`).
    pub nearest: usize,
    /// One lattice step along `i` and along `j` on the glass, in pitches
    /// (1 but where a curved pane's cells shrink).
    pub stretch: [f64; 2],
}

impl Force {
    pub fn new(p: &Params) -> Force {
        let g = GRAVITY * p.sin_phi() as f64;
        let down = direction(p.roll_deg);
        let u = p.wind_kmh as f64 / 3.6 * 100.0;
        let per = 0.5 * AIR_DENSITY * drag_coefficient() * cross_section_per_mass_2_3(p.contact_angle_deg) * u * u;
        let w = direction(p.wind_dir_deg);
        let furmidge = p.retention == Retention::Furmidge;
        let windy = p.wind_kmh > 0.0;
        let (hold_static, hold_dynamic) = if furmidge {
            let grip = grip_per_mass_1_3(p);
            let kinetic = p.dynamic_critical_mass as f64 / p.static_critical_mass as f64;
            (grip, grip * kinetic)
        } else {
            (
                p.static_critical_mass as f64 * GRAVITY,
                p.dynamic_critical_mass as f64 * GRAVITY,
            )
        };
        // Wind against gravity may hold up heavier droplets.
        let largest_resting = if windy {
            2.0
        } else if furmidge {
            furmidge_critical_mass(p, p.sin_phi() as f64).min(2.0)
        } else {
            p.static_critical_mass_at().min(2.0) as f64
        };
        Force {
            mcs_phi: p.static_critical_mass_at() as f64,
            mcd_phi: p.dynamic_critical_mass_at() as f64,
            sin_phi: p.sin_phi(),
            w1_phi: [-1, 0, 1].map(|k| p.w1_at(k)),
            paper: p.paper_force() && !furmidge,
            gravity: [g * down[0], g * down[1]],
            wind: [per * w[0], per * w[1]],
            down,
            hold_static,
            hold_dynamic,
            windy,
            furmidge,
            largest_resting,
            curved: None,
        }
    }

    /// The force field of `p` over a `width × height` lattice: on curved
    /// glass gravity's share is each point's own.
    pub fn over(p: &Params, width: usize, height: usize) -> Force {
        let mut f = Force::new(p);
        let Some(patch) = Patch::new(p, width, height) else {
            return f;
        };
        let down = world_down(p);
        f.paper = false;
        // The flattest point holds the heaviest resting droplet; a coarse
        // grid with the edges finds it on these smooth shapes.
        let lines = |n: usize| (0..n).step_by(8).chain([n - 1]);
        let flattest = lines(width)
            .flat_map(|i| lines(height).map(move |j| (i, j)))
            .map(|(i, j)| {
                let (g, _) = patch.gravity_at(i, j, down);
                g[0].hypot(g[1])
            })
            .fold(f64::INFINITY, f64::min);
        if !f.windy {
            f.largest_resting = if flattest < 1e-9 {
                2.0
            } else if f.furmidge {
                furmidge_critical_mass(p, flattest).min(2.0)
            } else {
                (p.static_critical_mass as f64 / flattest).min(2.0)
            };
        }
        f.curved = Some((Arc::new(patch), down));
        f
    }

    /// The glass's patch, where it is curved.
    pub fn patch(&self) -> Option<&Patch> {
        self.curved.as_ref().map(|(p, _)| p.as_ref())
    }

    /// The contact line's grip on `m` grams from one of the two holds.
    fn grip(&self, hold: f64, m: f64) -> f64 {
        if self.furmidge {
            hold * m.max(0.0).cbrt()
        } else {
            hold
        }
    }

    /// The heaviest droplet that can rest on this pane, g (at most 2):
    /// how far coalescence need look for a droplet's neighbours.
    pub fn largest_resting(&self) -> f64 {
        self.largest_resting
    }

    /// Whether the paper's own arithmetic applies (no roll, no wind).
    #[inline]
    pub fn is_paper(&self) -> bool {
        self.paper
    }

    /// Eq. 2's `w1(φ, k)` for `k` in {−1, 0, 1}, as `Params::w1_at` gives it.
    #[inline]
    pub fn w1_at(&self, k: i32) -> f32 {
        self.w1_phi[(k + 1) as usize]
    }

    /// Whether there is wind (resting droplets may then be heavier than
    /// `m_c^s(φ)`, held up by it).
    pub fn is_windy(&self) -> bool {
        self.windy
    }

    /// `F` on a droplet of `m` grams, dyn, as (i, j).
    pub fn on(&self, m: f64) -> [f64; 2] {
        self.on_with(self.gravity, m)
    }

    /// `heading` at lattice point `(i, j)`: on curved glass, with that
    /// point's own share of gravity.
    pub fn heading_at(&self, i: usize, j: usize, m: f64) -> Heading {
        let Some((patch, down)) = &self.curved else {
            return self.heading(m);
        };
        let (g, stretch) = patch.gravity_at(i, j, *down);
        let local = [GRAVITY * g[0], GRAVITY * g[1]];
        let f = if self.windy {
            self.on_with(local, m)
        } else {
            [local[0] * m, local[1] * m]
        };
        let magnitude = f[0].hypot(f[1]);
        let dir = if magnitude > 1e-12 {
            [f[0] / magnitude, f[1] / magnitude]
        } else {
            self.down
        };
        let s = if self.windy {
            if m > 0.0 {
                magnitude / (m * GRAVITY)
            } else {
                0.0
            }
        } else {
            g[0].hypot(g[1])
        };
        Heading {
            stretch,
            ..Self::heading_of(dir, magnitude, s)
        }
    }

    /// `F` on `m` grams with gravity's share `gravity` (dyn per g) and
    /// this wind.
    fn on_with(&self, gravity: [f64; 2], m: f64) -> [f64; 2] {
        let m23 = if m > 0.0 { m.cbrt() * m.cbrt() } else { 0.0 };
        [gravity[0] * m + self.wind[0] * m23, gravity[1] * m + self.wind[1] * m23]
    }

    /// Eq. 1 at `(i, j)`: whether resting water of `m` grams starts to run.
    #[inline(always)]
    pub fn starts_at(&self, i: usize, j: usize, m: f64) -> bool {
        if self.curved.is_some() {
            self.heading_at(i, j, m).magnitude > self.grip(self.hold_static, m)
        } else {
            self.starts(m)
        }
    }

    pub fn heading(&self, m: f64) -> Heading {
        let (dir, magnitude, s) = if self.windy {
            let f = self.on(m);
            let magnitude = f[0].hypot(f[1]);
            let dir = if magnitude > 1e-12 {
                [f[0] / magnitude, f[1] / magnitude]
            } else {
                self.down
            };
            (dir, magnitude, if m > 0.0 { magnitude / (m * GRAVITY) } else { 0.0 })
        } else {
            // Gravity alone: `s` is the paper's sin φ exactly, so eq. 2 and
            // 5 under a roll use the paper's numbers, only turned.
            let s = self.sin_phi as f64;
            (self.down, m * GRAVITY * s, s)
        };
        Self::heading_of(dir, magnitude, s)
    }

    fn heading_of(dir: [f64; 2], magnitude: f64, s: f64) -> Heading {
        let angle_deg = dir[0].atan2(dir[1]).to_degrees();
        let nearest = ((angle_deg / 45.0).round() as i64).rem_euclid(8) as usize;
        Heading {
            dir,
            magnitude,
            s,
            angle_deg,
            nearest,
            stretch: [1.0, 1.0],
        }
    }

    /// Eq. 1: whether resting water of `m` grams starts to run.
    #[inline]
    pub fn starts(&self, m: f64) -> bool {
        if self.windy || self.furmidge {
            self.heading(m).magnitude > self.grip(self.hold_static, m)
        } else {
            m > self.mcs_phi
        }
    }

    /// Eq. 7's condition on the force (beside no water ahead): `|F|` below
    /// the dynamic retention.
    pub fn slows(&self, m: f64, h: &Heading) -> bool {
        if self.windy || self.furmidge || self.curved.is_some() {
            h.magnitude < self.grip(self.hold_dynamic, m)
        } else {
            m < self.mcd_phi
        }
    }

    /// Whether an edge with outward normal `n` drains water moving along `h`.
    pub fn open_edge(h: &Heading, n: [f64; 2]) -> bool {
        h.dir[0] * n[0] + h.dir[1] * n[1] > OPEN_EDGE
    }
}

/// Eq. 2's weight for a candidate at `delta_deg` from `F` (module docs).
pub fn weight(p: &Params, h: &Heading, delta_deg: f64) -> f32 {
    let centre = p.w1[1];
    let side_90 = if delta_deg < 0.0 { p.w1[0] } else { p.w1[2] };
    // As `Params::w1_at`, in its f32 arithmetic.
    let side = 1.0 - (1.0 - side_90) * (h.s.min(1.0) as f32);
    let t = delta_deg.abs() / 45.0;
    // The paper's own weights where a candidate lies straight on or at 45°.
    if t < 1e-6 {
        centre
    } else if (t - 1.0).abs() < 1e-6 {
        side
    } else {
        (centre as f64 * (side as f64 / centre as f64).powf(t)) as f32
    }
}

/// The angle of neighbour `n` from `F̂`, degrees, in (−180, 180].
pub fn delta_deg(h: &Heading, n: usize) -> f64 {
    let mut d = n as f64 * 45.0 - h.angle_deg;
    while d > 180.0 {
        d -= 360.0;
    }
    while d <= -180.0 {
        d += 360.0;
    }
    d
}

/// How far a move to neighbour `n` advances along `F̂`, in pitches.
pub fn advance(h: &Heading, n: usize) -> f32 {
    let (di, dj) = NEIGHBOURS[n];
    (di as f64 * h.stretch[0] * h.dir[0] + dj as f64 * h.stretch[1] * h.dir[1]) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    fn critical_speed_ms(p: &Params, m: f64) -> f64 {
        // Level pane: the drag alone against the retention.
        let per_u2 = 0.5 * AIR_DENSITY * drag_coefficient() * cross_section_per_mass_2_3(p.contact_angle_deg);
        let hold = p.static_critical_mass as f64 * GRAVITY;
        (hold / (per_u2 * m.powf(2.0 / 3.0))).sqrt() / 100.0
    }

    #[test]
    fn the_calibration_droplet_sheds_at_the_calibration_speed() {
        let p = Params::paper_table1();
        assert!((critical_speed_ms(&p, CALIBRATION_MASS_G) - CALIBRATION_SPEED_MS).abs() < 1e-9);
        // The simulation's own rule agrees: on a level pane, 0.05 g runs
        // just above 54 km/h and rests just below.
        let at = |kmh: f32| {
            Force::new(&Params {
                angle_deg: 0.0,
                wind_kmh: kmh,
                ..p.clone()
            })
            .starts(CALIBRATION_MASS_G)
        };
        assert!(at(54.0 * 1.01) && !at(54.0 * 0.99));
        let c = drag_coefficient();
        assert!((0.5..2.0).contains(&c), "a bluff body's drag coefficient, not {c}");
    }

    #[test]
    fn smaller_droplets_need_more_wind_on_a_level_pane() {
        let p = Params::paper_table1();
        let (small, big) = (critical_speed_ms(&p, 0.01), critical_speed_ms(&p, 0.1));
        assert!(small > 20.0 && small < 30.0, "10 µL: {small} m/s");
        assert!(big > 10.0 && big < 14.0, "100 µL: {big} m/s");
    }

    #[test]
    fn furmidges_critical_mass_falls_with_the_slope_as_its_power_minus_three_halves() {
        let p = Params::paper_table1();
        let (m90, m30) = (furmidge_critical_mass(&p, 1.0), furmidge_critical_mass(&p, 0.5));
        assert!((m30 / m90 - 2f64.powf(1.5)).abs() < 1e-9);
        // At the threshold the weight equals the grip.
        let g = grip_per_mass_1_3(&p) * m90.cbrt();
        assert!((m90 * GRAVITY - g).abs() < 1e-9 * g);
    }

    #[test]
    fn headings_point_along_the_force() {
        let p = Params {
            roll_deg: 90.0,
            ..Params::paper_table1()
        };
        let h = Force::new(&p).heading(0.3);
        assert_eq!(NEIGHBOURS[h.nearest], (1, 0));
        assert!((h.s - 1.0).abs() < 1e-6);
        assert!((advance(&h, 2) - 1.0).abs() < 1e-6);
        // The paper's three moves each advance one pitch down the lattice.
        let h = Force::new(&Params::paper_table1()).heading(0.3);
        for n in [7, 0, 1] {
            assert!((advance(&h, n) - 1.0).abs() < 1e-6);
        }
        assert!((weight(&p, &h, 45.0) - p.w1[2]).abs() < 1e-6);
        assert!((weight(&p, &h, -45.0) - p.w1[0]).abs() < 1e-6);
        assert!((weight(&p, &h, 0.0) - p.w1[1]).abs() < 1e-6);
    }
}
