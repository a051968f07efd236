//! The slab bent to the glass's curve (`sim::curve`): S2 is the
//! simulation's quadric patch, S1 the same surface `thickness` further in,
//! about the same axis (concentric for a cylinder, exactly parallel there;
//! for a windshield the meridian's ellipse with both radii shortened by the
//! thickness, parallel to within `d²/R` of a millimetre).
//!
//! Coordinates here are the pane's own: `x` across (the lattice's `i`, the
//! pane's `u`), `y` down it (`j`, `v`), `z` outwards (`n`), S1's centre at
//! the origin and S2's at `z = thickness`, as on the flat pane. The lattice
//! coordinates of a point are the simulation's (`sim::curve`): the arc `u`
//! along S2's centre ring and `v = B t` along the meridian, both cm from the
//! pane's centre, in closed form both ways, so the caps the simulation puts
//! at lattice points stand where the tracer looks for them.

use crate::sim::curve::radii;
use crate::sim::Params;
use glam::Vec3;

/// The curved slab's geometry (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvedSlab {
    /// The rings run down the pane (along `y`); else across it.
    pub rings_down: bool,
    /// S2's ring radius `R` at the centre, cm.
    pub ring_r: f32,
    /// S2's meridian radius `R'` at the centre, cm (infinite: a cylinder).
    pub meridian_r: f32,
    /// The slab's thickness, cm.
    pub thickness: f32,
}

/// A root this close to the ray's start is the surface it stands on.
const SELF_HIT_CM: f32 = 1.0e-3;

impl CurvedSlab {
    /// The slab of `p`'s curve, `thickness` cm thick; None for flat glass.
    pub fn of(p: &Params, thickness: f32) -> Option<CurvedSlab> {
        let [across, down] = radii(p);
        if across.is_infinite() && down.is_infinite() {
            return None;
        }
        let rings_down = down < across;
        let (ring, other) = if rings_down { (down, across) } else { (across, down) };
        Some(CurvedSlab {
            rings_down,
            ring_r: ring as f32,
            meridian_r: other as f32,
            thickness,
        })
    }

    /// Pane coordinates in ring-first order (ring, meridian, out) and back.
    fn ring_first(&self, p: Vec3) -> Vec3 {
        if self.rings_down {
            Vec3::new(p.y, p.x, p.z)
        } else {
            p
        }
    }

    /// The rings' radius and the meridian's `B` at height `h` above S1, and
    /// whether the meridian is straight.
    fn radii_at(&self, h: f32) -> (f32, f32, bool) {
        let shift = h - self.thickness;
        let r = self.ring_r + shift;
        let straight = self.meridian_r.is_infinite();
        let b = if straight {
            f32::INFINITY
        } else {
            (r * (self.meridian_r + shift)).sqrt()
        };
        (r, b, straight)
    }

    /// The nearest `t > 0` (past the surface the ray stands on) where
    /// `o + t·d` meets the surface `h` above S1 on its front, towards the
    /// eye's side of the axis.
    pub fn hit(&self, o: Vec3, d: Vec3, h: f32) -> Option<f32> {
        let (o, d) = (self.ring_first(o), self.ring_first(d));
        let (r, b, straight) = self.radii_at(h);
        let kr = 1.0 / r;
        let km = if straight { 0.0 } else { 1.0 / (b * b / r) };
        // κ_r (p² + z'²) + κ_m q² + 2 z' = 0 with z' = z − h.
        let oz = o.z - h;
        let a = kr * (d.x * d.x + d.z * d.z) + km * d.y * d.y;
        let bh = kr * (o.x * d.x + oz * d.z) + km * o.y * d.y + d.z;
        let c = kr * (o.x * o.x + oz * oz) + km * o.y * o.y + 2.0 * oz;
        let disc = bh * bh - a * c;
        if disc < 0.0 {
            return None;
        }
        // The stable pair of roots: q / a and c / q.
        let q = -(bh + disc.sqrt().copysign(bh));
        let roots = [
            if a != 0.0 { q / a } else { f32::INFINITY },
            if q != 0.0 { c / q } else { f32::INFINITY },
        ];
        let front = |t: f32| {
            let z = oz + t * d.z;
            z + r > 0.0
        };
        roots
            .into_iter()
            .filter(|&t| t > SELF_HIT_CM && t.is_finite() && front(t))
            .fold(None, |best: Option<f32>, t| Some(best.map_or(t, |b| b.min(t))))
    }

    /// The outward unit normal of the surface `h` above S1 at its point `p`.
    pub fn normal(&self, p: Vec3, h: f32) -> Vec3 {
        let q = self.ring_first(p);
        let (r, b, straight) = self.radii_at(h);
        let km = if straight { 0.0 } else { r / (b * b) };
        let g = Vec3::new(q.x / r, q.y * km, (q.z - h) / r + 1.0).normalize();
        self.ring_first(g)
    }

    /// The lattice coordinates (cm from the pane's centre, along `x` and
    /// `y`) of a point on or near the slab: those of the point of S2 whose
    /// normal goes through it.
    pub fn to_lattice(&self, p: Vec3) -> (f32, f32) {
        let q = self.ring_first(p);
        let (r, b, straight) = self.radii_at(self.thickness);
        // The rings' axis lies `R` behind S2's centre.
        let zc = q.z - self.thickness + r;
        let u = r * q.x.atan2(zc);
        let v = if straight {
            q.y
        } else {
            // The point's own angle on the meridian's ellipse E(t) =
            // (R cos t, B sin t), then one Newton step on (P − E)·E' = 0 for
            // the foot of its normal (its sine and cosine from the point,
            // as the shader takes them).
            let (rho, y) = (q.x.hypot(zc), q.y);
            let t = (y / b).atan2(rho / r);
            let k = (y / b).hypot(rho / r);
            let (st, ct) = (y / b / k, rho / r / k);
            let (ex, ey) = (rho - r * ct, y - b * st);
            let f = -ex * r * st + ey * b * ct;
            let df = -(r * r * st * st + b * b * ct * ct) - ex * r * ct - ey * b * st;
            b * (t - f / df)
        };
        if self.rings_down {
            (v, u)
        } else {
            (u, v)
        }
    }

    /// How far `p` lies above S1 along the glass's normal (exact for a
    /// cylinder; for a windshield, measured on the ring through it).
    pub fn height(&self, p: Vec3) -> f32 {
        let q = self.ring_first(p);
        let r = self.ring_r;
        let zc = q.z - self.thickness + r;
        q.x.hypot(zc) - (r - self.thickness)
    }

    /// The point at lattice coordinates `(x, y)` (cm from the centre) and
    /// height `h` above S1, along S2's normal there.
    pub fn from_lattice(&self, x: f32, y: f32, h: f32) -> Vec3 {
        let (u, v) = if self.rings_down { (y, x) } else { (x, y) };
        let (r, b, straight) = self.radii_at(self.thickness);
        let (sa, ca) = (u / r).sin_cos();
        let (rho, my, d_rho, d_y) = if straight {
            (r, v, 0.0, 1.0)
        } else {
            let (st, ct) = (v / b).sin_cos();
            let speed = (r * r * st * st + b * b * ct * ct).sqrt();
            (r * ct, b * st, -r * st / speed, b * ct / speed)
        };
        let s2 = Vec3::new(rho * sa, my, rho * ca - r + self.thickness);
        let n = Vec3::new(d_y * sa, -d_rho, d_y * ca);
        self.ring_first(s2 + (h - self.thickness) * n)
    }
}
