//! The ray of Fig. 6, traced through the slab and the droplets, and the
//! pixel colour of §3.3. The GPU's fragment shader (`shaders/pane.wgsl`)
//! follows the same steps in the same order; this is the reference.
//!
//! eye → S1 (refract) → S2: if the point P2 lies on a droplet's footprint
//! the ray enters the water (of the cap whose surface is highest at P2, which
//! is the union of §2.3) and leaves it through the cap's sphere at P3, or
//! reflects there and goes on inside; otherwise it leaves through S2. At
//! every interface Snell's law and the Fresnel equations for unpolarised
//! light decide, and only the stronger direction is followed (the paper's
//! rule; `RayRule::FresnelBlend` also adds the weaker one as a direct
//! look-up). Reflected rays may go back through the glass into the room,
//! where they meet the cuboid's back face: the dark rims of the paper's
//! droplets (Fig. 6 c, d).

mod dry;
mod interface;
mod walk;

pub use interface::{Interface, Surface};

use super::caps::{Cap, CapGrid};
use super::cuboid::{self, LinearCuboid};
use super::fresnel::{reflect, reflectance, refract};
use super::lens;
use super::view::{Pane, RayRule, View};
use crate::sim::WiperBlade;
use glam::Vec3;

/// Interfaces a ray may cross after S1 before it is looked up as it is.
pub const MAX_EVENTS: usize = 8;

/// What a traced ray went through, for tests and teaching.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceInfo {
    /// Whether the primary ray met the pane at all.
    pub hit_pane: bool,
    /// Whether it entered a droplet.
    pub entered_water: bool,
    /// Reflections it took (including total internal reflections).
    pub reflections: u32,
    /// Where it ended: in the room (true) or outside (false).
    pub ended_in_room: bool,
    /// The face of its final look-up.
    pub face: Option<cuboid::Face>,
    /// Where and in which direction it left for the cuboid (world frame).
    pub end_pos: Vec3,
    pub end_dir: Vec3,
    /// Whether its final look-up met a wiper blade.
    pub wiper: bool,
    /// How much of the ray's bundle the blades cover (`optics::sampling`;
    /// 1 or 0 for a ray alone, as `wiper`).
    pub blade_share: f32,
}

/// How a look-up gathers the cuboid around the point a ray reaches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gather {
    /// The camera's circle of confusion (`optics::lens`): a point for the
    /// pinhole, for rays that went through water (their image lies at the
    /// pane) and for the plane in focus.
    Lens,
    /// A cone of this angular diameter (radians) from the ray's last
    /// interface: the light that fog on the glass scatters into the ray
    /// (`optics::film`).
    Cone(f32),
}

/// A box filter's width as the width of the uniform disc of the same
/// variance (`w²/12 = d²/16`).
const BOX_AS_DISC: f32 = 1.154_700_5;

/// The bundle of rays one pixel sends where the tracer filters
/// (`Tracer::footprint`), followed to first order with the ray: its width
/// across (cm) and the angle over which its rays spread (radians). A flat
/// interface leaves the spread as it finds it once the ray is back in air;
/// a droplet's curved surface of radius `r` widens it by `width·|n₁ − n₂|/(n₂·r)`
/// where the ray goes through, by `2·width/r` where it reflects.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Beam {
    width: f32,
    spread: f32,
}

pub struct Tracer<'a, Q: Fn(f32, f32) -> Option<Cap>> {
    pub view: &'a View,
    pub pane: Pane,
    pub cuboid: &'a LinearCuboid,
    /// The cap highest at pane point `(a, b)`, if any.
    pub caps_at: Q,
    /// Wiper blades outside the glass (`optics::wipers`), if any, and the
    /// sky light on them.
    pub wipers: Vec<WiperBlade>,
    pub wiper_light: Vec3,
    /// A video background (what `render::Renderer::set_video` shows) and
    /// the eye in the cuboid's frame, instead of the cuboid's faces.
    pub video: Option<(&'a super::backgrounds::PhotoLook, Vec3)>,
    /// The caps on the inner surface S1, if any (fog beaded up,
    /// `Simulation::inside`): each bulges into the room, its sphere's centre
    /// `−z0` beyond S1.
    pub inner: Option<&'a CapGrid>,
    /// The angle one pixel subtends (radians) where each look-up gathers
    /// the light the pixel's rays spread over (`optics::sampling`); 0, a
    /// point.
    pub footprint: f32,
    /// The caps on S2 as a grid, where anti-aliasing asks which cap lies
    /// near a point (`optics::coverage`); None, only what `caps_at` finds.
    pub outer: Option<&'a CapGrid>,
    /// How far beyond a footprint's edge `outer` and `inner` name its cap
    /// there (cm, `optics::coverage::COVER_PITCHES`).
    pub cover_reach: f32,
    basis: (Vec3, Vec3, Vec3),
}

enum Medium {
    Glass,
    Water(Cap),
    /// A droplet on S1, in the room.
    WaterIn(Cap),
}

/// One interface's choice: the direction followed, the weaker branch's
/// share and direction (for the blend), and whether the ray goes on in the
/// same medium (reflection).
struct Choice {
    dir: Vec3,
    reflected: bool,
    minor: f32,
    minor_dir: Vec3,
}

/// Where the ray `o + t·d` (`d` unit) meets the sphere of `centre` and
/// radius `r`: the near and the far root (a grazing miss taken as the
/// touch), and the discriminant (negative: a miss).
fn sphere_roots(o: Vec3, d: Vec3, centre: Vec3, r: f32) -> ((f32, f32), f32) {
    let oc = o - centre;
    let bq = oc.dot(d);
    let disc = bq * bq - (oc.dot(oc) - r * r);
    let s = disc.max(0.0).sqrt();
    ((-bq - s, -bq + s), disc)
}

/// The direction the paper's rule follows at an interface (`choose`).
pub(crate) fn followed(d: Vec3, n: Vec3, n1: f32, n2: f32) -> Vec3 {
    choose(d, n, n1, n2).dir
}

/// At an interface with unit normal `n` facing the incoming ray `d`, from
/// index `n1` into `n2`.
fn choose(d: Vec3, n: Vec3, n1: f32, n2: f32) -> Choice {
    let cos_i = -d.dot(n);
    let r = reflectance(cos_i, n1, n2);
    let refl = reflect(d, n);
    match refract(d, n, n1, n2) {
        Some(t) if r <= 0.5 => Choice {
            dir: t,
            reflected: false,
            minor: r,
            minor_dir: refl,
        },
        Some(t) => Choice {
            dir: refl,
            reflected: true,
            minor: 1.0 - r,
            minor_dir: t,
        },
        None => Choice {
            dir: refl,
            reflected: true,
            minor: 0.0,
            minor_dir: refl,
        },
    }
}

impl<'a, Q: Fn(f32, f32) -> Option<Cap>> Tracer<'a, Q> {
    pub fn new(view: &'a View, pane: Pane, cuboid: &'a LinearCuboid, caps_at: Q) -> Self {
        Tracer {
            view,
            pane,
            cuboid,
            caps_at,
            wipers: Vec::new(),
            wiper_light: Vec3::ZERO,
            video: None,
            inner: None,
            footprint: 0.0,
            outer: None,
            cover_reach: 0.0,
            basis: view.basis(),
        }
    }

    /// The same tracer with wiper blades outside the glass, lit by `sky`
    /// (`optics::wipers::sky_light`).
    pub fn with_wipers(mut self, blades: Vec<WiperBlade>, sky: Vec3) -> Self {
        self.wipers = blades;
        self.wiper_light = sky;
        self
    }

    /// Linear RGB seen from world point `p` along `d`: a wiper blade where
    /// the ray meets one on its way out, else the cuboid (with its face), as
    /// a pinhole sees it.
    pub fn lookup(&self, p: Vec3, d: Vec3) -> (Vec3, cuboid::Face) {
        let (c, face, _) = self.see(p, d, true, Gather::Cone(0.0), Beam::default());
        (c, face)
    }

    /// As `lookup`, gathered as `how` says for a ray that went through
    /// water (`wet`) or not, and over the pixel's `beam` where the tracer
    /// filters (`footprint`); and how much of the beam wiper blades cover
    /// (0 or 1 for a ray alone).
    fn see(&self, p: Vec3, d: Vec3, wet: bool, how: Gather, beam: Beam) -> (Vec3, cuboid::Face, f32) {
        let (r, u, f) = self.basis;
        let half = self.view.cuboid_half_extents;
        let o = Vec3::new(p.dot(r), p.dot(u), p.dot(f));
        let dd = Vec3::new(d.dot(r), d.dot(u), d.dot(f));
        let (face, s, t) = cuboid::intersect(o, dd, half);
        let (blade, share) = super::wipers::wiper_cover(&self.pane, &self.wipers, self.wiper_light, p, d, |t| {
            beam.width + beam.spread * t
        });
        if share >= 1.0 {
            return (blade, face, 1.0);
        }
        let (c, face) = self.see_cuboid(p, wet, how, beam, (face, s, t));
        if share > 0.0 {
            return (blade + (1.0 - share) * c, face, share);
        }
        (c, face, 0.0)
    }

    /// The cuboid at `(face, s, t)`, reached from `p`, as `see` gathers it.
    fn see_cuboid(
        &self,
        p: Vec3,
        wet: bool,
        how: Gather,
        beam: Beam,
        (face, s, t): (cuboid::Face, f32, f32),
    ) -> (Vec3, cuboid::Face) {
        let (r, u, f) = self.basis;
        let half = self.view.cuboid_half_extents;
        let o = Vec3::new(p.dot(r), p.dot(u), p.dot(f));
        let q = cuboid::face_point(face, s, t, half);
        // The disc gathered at the cuboid, cm: the lens's for rays whose
        // object is the cuboid, the fog's cone from the ray's last interface.
        let reach = (q - o).length();
        let disc = match how {
            Gather::Lens if wet => 0.0,
            Gather::Lens => lens::disc_at_object(&self.view.camera, (p - self.view.camera.eye).length() + reach),
            Gather::Cone(angle) => angle.max(0.0) * reach,
        };
        // The pixel's beam where it reaches the cuboid, as the disc of the
        // same spread (a box of width w has the variance of a disc 4w/√12
        // across); the lens's disc and it add as variances.
        let width = beam.width + beam.spread * reach;
        let disc = if width > 0.0 {
            (disc * disc + (BOX_AS_DISC * width).powi(2)).sqrt()
        } else {
            disc
        };
        if let Some((look, eye)) = self.video {
            // What the eye sees at the point of the cuboid the ray reaches,
            // the disc as the eye sees it there.
            let to = q - eye;
            let texels = disc / to.length() * look.texels_per_radian();
            return (look.colour_gathered(to.normalize(), texels).truncate(), face);
        }
        let lf = &self.cuboid.faces[face as usize];
        let level = if disc > 0.0 {
            lens::face_level(face, lf.w, lf.h, half, disc)
        } else {
            0.0
        };
        (self.cuboid.sample_level(face, s, t, level).truncate(), face)
    }

    /// `RayRule::FresnelBlend`: the weaker branch's share `min(R, T)` as a
    /// direct look-up from the interface; the followed branch keeps the rest.
    fn blend_minor(&self, blend: bool, colour: &mut Vec3, weight: &mut f32, p: Vec3, c: &Choice, wet: bool) {
        if blend {
            *colour += *weight * c.minor * self.see(p, c.minor_dir, wet, Gather::Lens, Beam::default()).0;
            *weight *= 1.0 - c.minor;
        }
    }

    /// Linear RGB seen along the primary ray `d` from the eye.
    pub fn trace(&self, d: Vec3) -> (Vec3, TraceInfo) {
        let (c, info, _) = self.trace_logged(d, None);
        (c, info)
    }

    /// As `trace`, filtering over `footprint` (radians) instead of the
    /// tracer's own (one of several rays a pixel shares), and the angle over
    /// which the pixel's rays spread as they leave the pane (0 where it
    /// does not filter).
    pub fn trace_filtered(&self, d: Vec3, footprint: f32) -> (Vec3, TraceInfo, f32) {
        self.walk(d, None, footprint)
    }

    /// As `trace`, with every interface the ray met, in order (the ray
    /// inspector's Fig. 6): the same trace, recorded.
    pub fn trace_path(&self, d: Vec3) -> (Vec3, TraceInfo, Vec<Interface>) {
        let mut log = Vec::new();
        let (c, info, _) = self.trace_logged(d, Some(&mut log));
        (c, info, log)
    }

    /// The face and its (s, t) a ray from `p` along `d` reaches (§3.3).
    pub fn face_at(&self, p: Vec3, d: Vec3) -> (cuboid::Face, f32, f32) {
        let (r, u, f) = self.basis;
        let o = Vec3::new(p.dot(r), p.dot(u), p.dot(f));
        let dd = Vec3::new(d.dot(r), d.dot(u), d.dot(f));
        cuboid::intersect(o, dd, self.view.cuboid_half_extents)
    }

    fn trace_logged(&self, d: Vec3, log: Option<&mut Vec<Interface>>) -> (Vec3, TraceInfo, f32) {
        self.walk(d, log, self.footprint)
    }
}
