//! The set-up of Fig. 4 and Fig. 6: a camera inside a room looking through an
//! inclined glass slab, and the cuboid of background textures centred on the
//! glass.
//!
//! World frame (cm, left-handed like OpenGL's cube maps): `x` to the right,
//! `y` up, `z` forward, out through the pane to the scene. The pane's centre
//! is the origin. A pane inclined at φ (from the horizontal) has
//! - `u = (1, 0, 0)` across it (the lattice's `i`),
//! - `v = (0, −sin φ, cos φ)` down its slope (the lattice's `j`): a
//!   windshield's lower edge is further from the driver than its upper edge,
//! - `n = (0, cos φ, sin φ)` its outward normal, towards the scene.
//!
//! S1, the inner surface, is the plane `n·x = 0`; S2, the outer surface with
//! the droplets on it, is `n·x = thickness`. Curved glass bends both about
//! the pane's centre (`optics::curved_slab`), S1 still through the origin.

use super::curved_slab::CurvedSlab;
use super::fresnel::refract;
use glam::Vec3;

/// The camera: the paper's pinhole, or a thin lens (`optics::lens`).
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    /// Eye position, cm.
    pub eye: Vec3,
    /// Viewing direction (normalised on use).
    pub forward: Vec3,
    /// Up hint (made orthogonal to `forward` on use).
    pub up: Vec3,
    /// Vertical field of view, degrees.
    pub fov_y_deg: f32,
    /// The lens's diameter, cm: 0 is the paper's pinhole, everything sharp;
    /// a phone's lens is about 0.2, a portrait lens wide open 3 or more.
    pub aperture_cm: f32,
    /// Distance from the eye to the plane in focus, cm (with an aperture).
    pub focus_cm: f32,
}

/// The glass plate and the water on it.
#[derive(Clone, Debug, PartialEq)]
pub struct Glass {
    /// Thickness of the slab, cm (S1 to S2).
    pub thickness_cm: f32,
    /// Refractive index of the glass.
    pub ior: f32,
    /// Refractive index of water.
    pub water_ior: f32,
}

impl Default for Glass {
    fn default() -> Self {
        Glass {
            thickness_cm: 0.5,
            ior: 1.5,
            water_ior: 1.333,
        }
    }
}

/// How a ray chooses at an interface (§3.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RayRule {
    /// The paper's rule: follow only the direction that carries more light
    /// (reflection when `R > 1/2`, which includes total internal reflection).
    OneDirection,
    /// Follow the stronger branch as above, and add the weaker one's share
    /// `min(R, T)` as a direct look-up of the cuboid from the interface.
    FresnelBlend,
}

impl RayRule {
    pub const ALL: [RayRule; 2] = [RayRule::OneDirection, RayRule::FresnelBlend];

    /// The name the page and the still renderer use: "paper" or "blend".
    pub fn name(self) -> &'static str {
        match self {
            RayRule::OneDirection => "paper",
            RayRule::FresnelBlend => "blend",
        }
    }

    pub fn from_name(name: &str) -> Option<RayRule> {
        Self::ALL.into_iter().find(|r| r.name() == name)
    }
}

/// Everything the renderers need besides the droplets and the textures.
#[derive(Clone, Debug, PartialEq)]
pub struct View {
    pub camera: Camera,
    pub glass: Glass,
    /// Half sizes of the cuboid of background textures along the camera's
    /// right, up and forward axes, cm. Its centre is the pane's centre; its
    /// front face lies beyond the pane, parallel to the projection plane.
    pub cuboid_half_extents: Vec3,
    pub rule: RayRule,
    /// What the eye sees where its ray misses the glass (linear RGB): a
    /// car's body round its windshield, a bus's window frame, so the glass's
    /// outline reads; None, the scene beyond (the paper's figures).
    pub surround: Option<Vec3>,
}

impl View {
    /// Fig. 11's set-up: a vertical window seen straight on from 50 cm, the
    /// figure presets' 51.2 × 39.6 cm pane filling a 512 × 395 frame.
    pub fn windowpane() -> View {
        let distance = 50.0f32;
        let half_h = 39.6f32 / 2.0;
        View {
            camera: Camera {
                eye: Vec3::new(0.0, 0.0, -distance),
                forward: Vec3::Z,
                up: Vec3::Y,
                fov_y_deg: 2.0 * (half_h / distance).atan().to_degrees(),
                aperture_cm: 0.0,
                focus_cm: distance,
            },
            glass: Glass::default(),
            cuboid_half_extents: Vec3::new(800.0, 600.0, 1000.0),
            rule: RayRule::OneDirection,
            surround: None,
        }
    }

    /// Fig. 12's set-up: from the driver's seat, looking ahead through a
    /// windshield inclined at 35°, 60 cm from its centre.
    pub fn windshield() -> View {
        View {
            camera: Camera {
                eye: Vec3::new(0.0, 3.0, -60.0),
                forward: Vec3::Z,
                up: Vec3::Y,
                fov_y_deg: 20.0,
                aperture_cm: 0.0,
                // The eye to the pane's centre.
                focus_cm: 60.075,
            },
            glass: Glass::default(),
            cuboid_half_extents: Vec3::new(800.0, 600.0, 1000.0),
            rule: RayRule::OneDirection,
            surround: None,
        }
    }

    /// From a driver's seat, left of the centre, through a car's whole
    /// windshield raked at 30°: the roof's lining above it, the dashboard
    /// below and the pillars beside it in the car's dark trim.
    pub fn driver() -> View {
        let mut v = View::windshield();
        v.camera.eye = Vec3::new(-14.0, 0.0, -60.0);
        v.camera.fov_y_deg = 50.0;
        v.camera.focus_cm = v.camera.eye.length();
        v.surround = Some(Vec3::new(0.035, 0.034, 0.036));
        v
    }

    /// From a bus's seat, 45 cm from its side window, the window's frame
    /// round it.
    pub fn passenger() -> View {
        let mut v = View::windowpane();
        v.camera.eye = Vec3::new(0.0, -4.0, -45.0);
        v.camera.fov_y_deg = 64.0;
        v.camera.focus_cm = v.camera.eye.length();
        v.surround = Some(Vec3::new(0.10, 0.10, 0.095));
        v
    }

    /// What the eye sees along `d` where it misses the glass, if the view
    /// has a surround: its colour, lighter looking up (the roof's lining)
    /// than down (the dashboard). `shaders/pane/trace.wgsl` does the same.
    pub fn surround_seen(&self, d: Vec3) -> Option<Vec3> {
        self.surround.map(|c| c * (0.75 + 0.5 * d.y))
    }

    /// This view with its field of view narrowed, if need be, so that a
    /// straight-on pane covers a frame of the given aspect (width / height)
    /// instead of leaving dry glass-less strips at its sides: a wide window
    /// shows less of the pane's height. Views that look at the pane at an
    /// angle (the windshield) are left as they are.
    pub fn fitted(&self, sim: &crate::sim::Simulation, aspect: f32) -> View {
        let mut v = self.clone();
        let (w, h) = sim.size_cm();
        let phi = sim.params().angle_deg;
        // A framed view shows its frame.
        if self.surround.is_some()
            || (phi - 90.0).abs() > 1e-3
            || self.camera.forward.normalize().dot(Vec3::Z) < 0.999
            || !(aspect > 0.0)
        {
            return v;
        }
        let d = -self.camera.eye.z;
        if d <= 0.0 {
            return v;
        }
        // Half height seen at the pane: at most its own, and at most what keeps
        // the sides on it.
        let half = (0.5 * h).min(0.5 * w / aspect);
        let fov = 2.0 * (half / d).atan().to_degrees();
        v.camera.fov_y_deg = v.camera.fov_y_deg.min(fov);
        v
    }

    /// The distance from the eye to where the primary ray `d` meets the
    /// pane's plane S1 (None if it never does): the depth of the glass and
    /// the water for the lens.
    pub fn pane_distance(&self, pane: &Pane, d: Vec3) -> Option<f32> {
        pane.enter(self.camera.eye, d).map(|(t, _)| t)
    }

    /// The same view focused on the glass's centre, with a lens of
    /// `aperture_cm`.
    pub fn focused_on_glass(&self, aperture_cm: f32) -> View {
        let mut v = self.clone();
        v.camera.aperture_cm = aperture_cm;
        v.camera.focus_cm = self.camera.eye.length();
        v
    }

    /// The eye in the cuboid's frame (camera axes, origin at the pane's
    /// centre), where `cuboid::intersect` and the background projections
    /// work.
    pub fn eye_in_cuboid(&self) -> Vec3 {
        let (r, u, f) = self.basis();
        let e = self.camera.eye;
        Vec3::new(e.dot(r), e.dot(u), e.dot(f))
    }

    /// The horizontal field of view, degrees, of a frame of `aspect`
    /// (width / height).
    pub fn fov_x_deg(&self, aspect: f32) -> f32 {
        2.0 * ((self.camera.fov_y_deg.to_radians() * 0.5).tan() * aspect)
            .atan()
            .to_degrees()
    }

    /// The camera's orthonormal basis (right, up, forward).
    pub fn basis(&self) -> (Vec3, Vec3, Vec3) {
        let f = self.camera.forward.normalize();
        let r = self.camera.up.cross(f).normalize();
        let u = f.cross(r);
        (r, u, f)
    }

    /// The primary ray through the centre of pixel `(px, py)` of a
    /// `width × height` image (row 0 at the top).
    pub fn primary_ray(&self, px: f32, py: f32, width: u32, height: u32) -> Vec3 {
        let (r, u, f) = self.basis();
        let t = (self.camera.fov_y_deg.to_radians() * 0.5).tan();
        let aspect = width as f32 / height as f32;
        let x = (2.0 * (px + 0.5) / width as f32 - 1.0) * t * aspect;
        let y = (1.0 - 2.0 * (py + 0.5) / height as f32) * t;
        (f + x * r + y * u).normalize()
    }
}

/// The pane in the world: its frame and size, from the simulation's angle
/// and lattice.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pane {
    /// Across (lattice `i`).
    pub u: Vec3,
    /// Down the slope (lattice `j`).
    pub v: Vec3,
    /// Outward normal.
    pub n: Vec3,
    /// Width and height, cm.
    pub width_cm: f32,
    pub height_cm: f32,
    /// Slab thickness, cm.
    pub thickness_cm: f32,
    /// Curved glass's slab; None for the paper's flat plate.
    pub curve: Option<CurvedSlab>,
}

impl Pane {
    pub fn new(angle_deg: f32, width_cm: f32, height_cm: f32, thickness_cm: f32) -> Pane {
        let phi = angle_deg.to_radians();
        Pane {
            u: Vec3::X,
            v: Vec3::new(0.0, -phi.sin(), phi.cos()),
            n: Vec3::new(0.0, phi.cos(), phi.sin()),
            width_cm,
            height_cm,
            thickness_cm,
            curve: None,
        }
    }

    /// The same pane bent to `curve`.
    pub fn with_curve(self, curve: Option<CurvedSlab>) -> Pane {
        Pane { curve, ..self }
    }

    /// A world point in the pane's frame (across, down, out).
    fn local(&self, p: Vec3) -> Vec3 {
        Vec3::new(p.dot(self.u), p.dot(self.v), p.dot(self.n))
    }

    fn world(&self, l: Vec3) -> Vec3 {
        l.x * self.u + l.y * self.v + l.z * self.n
    }

    /// Where the ray from the eye `e` along `d` meets S1 from the room:
    /// its distance and the point (not yet checked against the pane's
    /// edges).
    pub fn enter(&self, e: Vec3, d: Vec3) -> Option<(f32, Vec3)> {
        if let Some(c) = self.curve {
            let t = c.hit(self.local(e), self.local(d), 0.0)?;
            return Some((t, e + t * d));
        }
        let dn = d.dot(self.n);
        let t = -e.dot(self.n) / dn;
        (dn > 1e-6 && t > 0.0).then(|| (t, e + t * d))
    }

    /// Where `o + t·d` next meets the surface `h` above S1 (S1 at 0, S2 at
    /// the thickness), `t` past the point it stands on.
    pub fn hit(&self, o: Vec3, d: Vec3, h: f32) -> Option<f32> {
        if let Some(c) = self.curve {
            return c.hit(self.local(o), self.local(d), h);
        }
        let dn = d.dot(self.n);
        let t = (h - o.dot(self.n)) / dn;
        (dn.abs() > 1e-7 && t > 0.0).then_some(t)
    }

    /// How far world point `p` lies above S1, along the glass's normal.
    pub fn height(&self, p: Vec3) -> f32 {
        match self.curve {
            Some(c) => c.height(self.local(p)),
            None => p.dot(self.n),
        }
    }

    /// The ray from the eye that met S1 at `p1` along `d`, refracted into
    /// glass of index `ior`: where it meets S2 and its direction in the
    /// glass. None where it runs along the glass.
    pub fn s2_through(&self, p1: Vec3, d: Vec3, ior: f32) -> Option<(Vec3, Vec3)> {
        if self.curve.is_some() {
            let g = refract(d, -self.normal_at(p1, 0.0), 1.0, ior)?;
            let t = self.hit(p1, g, self.thickness_cm)?;
            return Some((p1 + t * g, g));
        }
        let g = refract(d, -self.n, 1.0, ior)?;
        let gn = g.dot(self.n);
        if gn <= 1e-6 {
            return None;
        }
        Some((p1 + ((self.thickness_cm - p1.dot(self.n)) / gn) * g, g))
    }

    /// The outward unit normal at `p` of the surface `h` above S1.
    pub fn normal_at(&self, p: Vec3, h: f32) -> Vec3 {
        match self.curve {
            Some(c) => self.world(c.normal(self.local(p), h)),
            None => self.n,
        }
    }

    /// Pane coordinates `(a, b)` (cm from the top-left corner, `a` across,
    /// `b` down) of a world point: on curved glass, the lattice's own, of
    /// the point of S2 below or above it.
    pub fn to_pane(&self, p: Vec3) -> (f32, f32) {
        if let Some(c) = self.curve {
            let (x, y) = c.to_lattice(self.local(p));
            return (x + 0.5 * self.width_cm, y + 0.5 * self.height_cm);
        }
        (
            p.dot(self.u) + 0.5 * self.width_cm,
            p.dot(self.v) + 0.5 * self.height_cm,
        )
    }

    /// The world point at pane coordinates `(a, b)` and height `h` above S1
    /// (on curved glass, along S2's normal there).
    pub fn to_world(&self, a: f32, b: f32, h: f32) -> Vec3 {
        if let Some(c) = self.curve {
            return self.world(c.from_lattice(a - 0.5 * self.width_cm, b - 0.5 * self.height_cm, h));
        }
        (a - 0.5 * self.width_cm) * self.u + (b - 0.5 * self.height_cm) * self.v + h * self.n
    }

    pub fn contains(&self, a: f32, b: f32) -> bool {
        (0.0..=self.width_cm).contains(&a) && (0.0..=self.height_cm).contains(&b)
    }
}
