//! Beyond the paper: curved glass (Kaneda, Zuyama, Yamashita and Nishita,
//! *Animation of water droplet flow on curved surfaces*, Pacific Graphics
//! 1996, took the model from the flat plate to curved surfaces).
//!
//! The glass is a patch of a quadric, in the pane's own frame (`x` across
//! the pane, `y` down it, `z` out of the glass on the side the rain lands,
//! the origin at the pane's centre):
//!
//! ```text
//! κ_a x² + κ_d y² + κ_z z² + 2 z = 0,   κ_a = 1/R_a, κ_d = 1/R_d, κ_z = max(κ_a, κ_d)
//! ```
//!
//! with `R_a` the radius of the curve across the pane and `R_d` down it
//! (infinite where the glass runs straight). At the centre the glass is the
//! flat pane's plane and its principal radii are `R_a` and `R_d`; a
//! cylinder (one radius infinite) is a circular cylinder exactly, and the
//! windshield (both finite) an ellipsoid of revolution about the axis along
//! its larger radius. Either way the surface is one of revolution: circles
//! of radius `ρ` (the *rings*, across the smaller radius `R`) about an axis
//! `R` behind the centre, swept along a *meridian*, the ellipse
//! `ρ² + (R / R') y² = R²` (a straight line for a cylinder) in the plane
//! through the axis.
//!
//! The lattice lies on the glass: a point's ring coordinate `u` is the arc
//! along the centre's ring (the ring angle `α = u / R`) and its meridian
//! coordinate `v` sets the ellipse's angle `t = v / B` (below), so a
//! cylinder's lattice is exactly the flat pane's rolled up (every cell
//! `pitch × pitch`), and on a windshield the cells shrink away from the
//! centre, along a ring as `ρ / R = cos t` and along the meridian as
//! `√(cos² t + (R/B)² sin² t)` (`Frame::stretch`; under 0.5 % at the car
//! preset's corners). Both ways the map from glass to lattice and back is in
//! closed form, so the tracer on the GPU finds a point's lattice
//! coordinates as the simulation lays them.
//!
//! The pane's inclination `angle_deg` and roll `roll_deg` turn the whole
//! patch: `angle_deg` is the centre's tangent plane's, and at every lattice
//! point gravity's share in the tangent plane is `G − (G·n) n` for that
//! point's normal `n` (`sim::force` takes it from `Patch::gravity_at`).

use super::{Params, SimError};
use std::f64::consts::FRAC_PI_2;

/// The glass's shape.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Curve {
    /// The paper's flat plate.
    #[default]
    Flat,
    /// Curved about one axis (`Params::curve_axis`), of radius
    /// `Params::curve_radius_cm`: a bus's or a train's window, a display
    /// case.
    Cylinder,
    /// Curved both ways: `curve_radius_cm` across the glass (its wrap) and
    /// `crown_radius_cm` down it, raked at `angle_deg`: a car's windshield.
    Windshield,
}

/// Which way a cylinder's axis runs on the pane.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CurveAxis {
    /// Along the lattice's `i`: the glass curves down the pane (crest
    /// across it).
    Across,
    /// Along `j`: the glass curves across the pane, as a bus's side window.
    #[default]
    Down,
}

impl Curve {
    pub const ALL: [Curve; 3] = [Curve::Flat, Curve::Cylinder, Curve::Windshield];

    pub const fn name(self) -> &'static str {
        match self {
            Curve::Flat => "flat",
            Curve::Cylinder => "cylinder",
            Curve::Windshield => "windshield",
        }
    }

    pub fn from_name(name: &str) -> Option<Curve> {
        Curve::ALL.into_iter().find(|c| c.name().eq_ignore_ascii_case(name))
    }

    /// Its byte in a snapshot.
    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<Curve> {
        Curve::ALL.get(code as usize).copied()
    }
}

impl CurveAxis {
    pub const ALL: [CurveAxis; 2] = [CurveAxis::Across, CurveAxis::Down];

    pub const fn name(self) -> &'static str {
        match self {
            CurveAxis::Across => "across",
            CurveAxis::Down => "down",
        }
    }

    pub fn from_name(name: &str) -> Option<CurveAxis> {
        CurveAxis::ALL.into_iter().find(|c| c.name().eq_ignore_ascii_case(name))
    }

    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<CurveAxis> {
        CurveAxis::ALL.get(code as usize).copied()
    }
}

/// The principal radii at the pane's centre, cm, across and down
/// (`f64::INFINITY` where the glass runs straight).
pub fn radii(p: &Params) -> [f64; 2] {
    let (r, crown) = (p.curve_radius_cm as f64, p.crown_radius_cm as f64);
    match p.curve {
        Curve::Flat => [f64::INFINITY; 2],
        Curve::Cylinder if p.curve_axis == CurveAxis::Down => [r, f64::INFINITY],
        Curve::Cylinder => [f64::INFINITY, r],
        Curve::Windshield => [r, crown],
    }
}

/// World down, in the pane's frame, as a unit vector: `angle_deg` tips the
/// pane from the horizontal, `roll_deg` turns it in its plane.
pub fn world_down(p: &Params) -> [f64; 3] {
    let (phi, roll) = ((p.angle_deg as f64).to_radians(), (p.roll_deg as f64).to_radians());
    [phi.sin() * roll.sin(), phi.sin() * roll.cos(), -phi.cos()]
}

/// The glass at one point: where it is, its unit tangents along the
/// lattice's `i` and `j`, its outward normal, and how long one pitch of the
/// lattice is there along `i` and `j`, in pitches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub point: [f64; 3],
    pub along_i: [f64; 3],
    pub along_j: [f64; 3],
    pub normal: [f64; 3],
    pub stretch: [f64; 2],
}

/// One lattice line along the meridian: `ρ / R`, the meridian's unit
/// tangent `(dρ/ds, dy/ds)`, the point's `y`, and one pitch of the lattice
/// along the meridian there, in pitches.
#[derive(Clone, Copy, Debug)]
struct MeridianPoint {
    rho: f64,
    d_rho: f64,
    d_y: f64,
    y: f64,
    stretch: f64,
}

/// The curved glass over a lattice (module docs). `None` for flat glass.
#[derive(Clone, Debug)]
pub struct Patch {
    /// The rings run along the lattice's `j` (the smaller radius is the one
    /// down the pane); else along `i`.
    rings_down: bool,
    /// The rings' radius at the centre, `R`, cm.
    ring_radius: f64,
    /// `sin α`, `cos α` of each ring line's angle about the axis.
    ring: Vec<[f64; 2]>,
    meridian: Vec<MeridianPoint>,
    /// The mean of the cells' areas, in `pitch²`.
    area_share: f64,
    /// Whether any cell is smaller than `pitch²` (a windshield's).
    stretched: bool,
}

/// The most a ring or a meridian may turn from the centre to an edge:
/// beyond it the glass would face sideways.
const MAX_TURN: f64 = FRAC_PI_2;

impl Patch {
    /// The glass of `p` over a `width × height` lattice, or `None` where it
    /// is flat. `p` must have passed `check_fit`.
    pub fn new(p: &Params, width: usize, height: usize) -> Option<Patch> {
        let [across, down] = radii(p);
        if across.is_infinite() && down.is_infinite() {
            return None;
        }
        let rings_down = down < across;
        let (ring_radius, other) = if rings_down { (down, across) } else { (across, down) };
        let (n_ring, n_mer) = if rings_down { (height, width) } else { (width, height) };
        let pitch = p.pitch_cm as f64;
        let ring = (0..n_ring)
            .map(|n| {
                let a = offset(n, n_ring, pitch) / ring_radius;
                [a.sin(), a.cos()]
            })
            .collect();
        let meridian = meridian(ring_radius, other, n_mer, pitch);
        let area_share = meridian.iter().map(|m| m.rho * m.stretch).sum::<f64>() / n_mer as f64;
        Some(Patch {
            rings_down,
            ring_radius,
            ring,
            meridian,
            area_share,
            stretched: other.is_finite(),
        })
    }

    /// The glass at lattice point `(i, j)`.
    pub fn frame(&self, i: usize, j: usize) -> Frame {
        let (r, m) = if self.rings_down { (j, i) } else { (i, j) };
        let ([sa, ca], mp) = (self.ring[r], self.meridian[m]);
        let big_r = self.ring_radius;
        let rho = mp.rho * big_r;
        // In ring-first labels: x along the ring, y along the meridian.
        let point = [rho * sa, mp.y, rho * ca - big_r];
        let t_ring = [ca, 0.0, -sa];
        let t_mer = [mp.d_rho * sa, mp.d_y, mp.d_rho * ca];
        let normal = [mp.d_y * sa, -mp.d_rho, mp.d_y * ca];
        let swap = |v: [f64; 3]| if self.rings_down { [v[1], v[0], v[2]] } else { v };
        let (along_i, along_j) = if self.rings_down {
            (t_mer, t_ring)
        } else {
            (t_ring, t_mer)
        };
        Frame {
            point: swap(point),
            along_i: swap(along_i),
            along_j: swap(along_j),
            normal: swap(normal),
            stretch: if self.rings_down {
                [mp.stretch, mp.rho]
            } else {
                [mp.rho, mp.stretch]
            },
        }
    }

    /// Gravity's share in the tangent plane at `(i, j)`, along the
    /// lattice's `i` and `j`, in units of g (its length is the local
    /// `sin φ`), for world down `g` in the pane's frame (`world_down`); and
    /// the point's stretch.
    pub fn gravity_at(&self, i: usize, j: usize, g: [f64; 3]) -> ([f64; 2], [f64; 2]) {
        let f = self.frame(i, j);
        ([dot(g, f.along_i), dot(g, f.along_j)], f.stretch)
    }

    /// The glass's area over the lattice as a share of the flat pane's.
    pub fn area_share(&self) -> f64 {
        self.area_share
    }

    /// A cell's area at `(i, j)`, in `pitch²` (at most 1).
    pub fn cell_area(&self, i: usize, j: usize) -> f64 {
        let s = self.frame(i, j).stretch;
        s[0] * s[1]
    }

    /// Whether some cells are smaller than `pitch²`.
    pub fn is_stretched(&self) -> bool {
        self.stretched
    }
}

/// Lattice line `n` of `count`, cm from the pane's centre.
fn offset(n: usize, count: usize, pitch: f64) -> f64 {
    (n as f64 + 0.5 - count as f64 / 2.0) * pitch
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The meridian's lattice lines: the ellipse `ρ = R cos t`,
/// `y = B sin t` with `B = √(R R')` (its radius of curvature at `t = 0` is
/// `R'`), the line `v` cm from the centre at `t = v / B`; a straight line
/// where `R'` is infinite.
fn meridian(r: f64, r2: f64, count: usize, pitch: f64) -> Vec<MeridianPoint> {
    (0..count)
        .map(|n| {
            let v = offset(n, count, pitch);
            if r2.is_infinite() {
                return MeridianPoint {
                    rho: 1.0,
                    d_rho: 0.0,
                    d_y: 1.0,
                    y: v,
                    stretch: 1.0,
                };
            }
            let b = (r * r2).sqrt();
            let (st, ct) = (v / b).sin_cos();
            let speed = (r * r * st * st + b * b * ct * ct).sqrt();
            MeridianPoint {
                rho: ct,
                d_rho: -r * st / speed,
                d_y: b * ct / speed,
                y: b * st,
                stretch: speed / b,
            }
        })
        .collect()
}

/// How far the glass may reach from the centre along the meridian, cm,
/// before it faces sideways (`t = π/2`).
fn quarter_meridian(r: f64, r2: f64) -> f64 {
    (r * r2).sqrt() * MAX_TURN
}

/// Refuses a shape the pane cannot take: a radius so small that the glass
/// would turn past 90° before the pane's edge, and a windshield whose rake
/// with its crown would tip the glass past level at its top edge or past
/// vertical (facing down) at its bottom edge.
pub fn check_fit(p: &Params, width: usize, height: usize) -> Result<(), SimError> {
    if p.curve == Curve::Flat {
        return Ok(());
    }
    let [across, down] = radii(p);
    let pitch = p.pitch_cm as f64;
    let (half_w, half_h) = (width as f64 * pitch / 2.0, height as f64 * pitch / 2.0);
    let ring_down = down < across;
    let (ring, other, half_ring, half_mer) = if ring_down {
        (down, across, half_h, half_w)
    } else {
        (across, down, half_w, half_h)
    };
    // The radius that sets the rings and the one that sets the meridian.
    let names = |ring_is_crown: bool| {
        if ring_is_crown {
            [
                ("crown_radius_cm", p.crown_radius_cm),
                ("curve_radius_cm", p.curve_radius_cm),
            ]
        } else {
            [
                ("curve_radius_cm", p.curve_radius_cm),
                ("crown_radius_cm", p.crown_radius_cm),
            ]
        }
    };
    let [ring_name, mer_name] = names(ring_down && p.curve == Curve::Windshield);
    let refuse = |(name, value): (&'static str, f32)| SimError::InvalidParam {
        name,
        value: value as f64,
        expected: "a radius the pane can bend to: the glass may turn at most 90° from its centre to an edge",
    };
    if half_ring / ring > MAX_TURN {
        return Err(refuse(ring_name));
    }
    if half_mer >= quarter_meridian(ring, other) {
        return Err(refuse(mer_name));
    }
    if p.curve == Curve::Windshield {
        let patch = Patch::new(p, width, height).expect("a windshield is curved");
        let unrolled = world_down(&Params {
            roll_deg: 0.0,
            ..p.clone()
        });
        let mid = width / 2;
        let (top, bottom) = (patch.frame(mid, 0), patch.frame(mid, height - 1));
        if dot(unrolled, top.along_j) < 0.0 || dot(unrolled, bottom.normal) > 0.0 {
            return Err(SimError::InvalidParam {
                name: "angle_deg",
                value: p.angle_deg as f64,
                expected: "a windshield's rake that, with its crown, keeps the glass between level at its top edge and vertical at its bottom edge",
            });
        }
    }
    Ok(())
}
