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

    fn walk(&self, d: Vec3, log: Option<&mut Vec<Interface>>, footprint: f32) -> (Vec3, TraceInfo, f32) {
        let eye = self.view.camera.eye;
        let n = self.pane.n;
        let mut w = Walk {
            tracer: self,
            log,
            blend: self.view.rule == RayRule::FresnelBlend,
            colour: Vec3::ZERO,
            weight: 1.0,
            pos: eye,
            dir: d,
            info: TraceInfo {
                hit_pane: false,
                entered_water: false,
                reflections: 0,
                ended_in_room: false,
                face: None,
                end_pos: eye,
                end_dir: d,
                wiper: false,
                blade_share: 0.0,
            },
            beam: Beam {
                width: 0.0,
                spread: footprint,
            },
            cap_r: 0.0,
        };
        // Eye to S1 (n·x = 0), from the room side.
        let dn = d.dot(n);
        if dn <= 1e-6 {
            return w.finish(true);
        }
        let t1 = -eye.dot(n) / dn;
        let p1 = eye + t1 * d;
        let (a1, b1) = self.pane.to_pane(p1);
        if t1 <= 0.0 || !self.pane.contains(a1, b1) {
            return w.finish(true);
        }
        w.info.hit_pane = true;
        let Some(mut medium) = w.onto_s1(p1, t1) else {
            return w.finish(true);
        };
        for _ in 0..MAX_EVENTS {
            let next = match medium {
                Medium::Glass => w.in_glass(),
                Medium::Water(cap) => w.in_water(cap, true),
                Medium::WaterIn(cap) => w.in_water(cap, false),
            };
            match next {
                Next::Go(m) => medium = m,
                Next::End { room } => return w.finish(room),
                Next::Stuck => break,
            }
        }
        let room = w.dir.dot(n) < 0.0;
        w.finish(room)
    }

    /// The cap on the inner surface S1 highest at `(a, b)`, and its sphere's centre.
    fn inner_cap(&self, a: f32, b: f32) -> Option<(Cap, Vec3)> {
        let cap = self.inner.and_then(|g| g.highest_at(a, b).copied())?;
        Some((cap, self.pane.to_world(cap.a, cap.b, -cap.z0)))
    }
}

/// What a ray meets next on its walk.
enum Next {
    /// On, in this medium.
    Go(Medium),
    /// Out of the pane, into the room's side or the street's.
    End { room: bool },
    /// Along the glass, never to leave it.
    Stuck,
}

/// A ray on its way through the pane (§3, Fig. 6): where it is and where it
/// goes, the colour it has gathered and the weight left, what it met, and
/// the log of its events if one is kept.
struct Walk<'t, 'l, Q: Fn(f32, f32) -> Option<Cap>> {
    tracer: &'t Tracer<'t, Q>,
    log: Option<&'l mut Vec<Interface>>,
    blend: bool,
    colour: Vec3,
    weight: f32,
    pos: Vec3,
    dir: Vec3,
    info: TraceInfo,
    /// The pixel's bundle about the ray (`Tracer::footprint`).
    beam: Beam,
    /// The radius of the droplet's sphere the ray meets next (at `Surface::Cap`).
    cap_r: f32,
}

impl<Q: Fn(f32, f32) -> Option<Cap>> Walk<'_, '_, Q> {
    /// The ray meets `surface` at `p` (its normal facing the ray), going
    /// from index `n1` to `n2`: logged, the part it does not follow blended
    /// in, turned. True where it went through, false where reflected.
    fn cross(&mut self, surface: Surface, p: Vec3, normal: Vec3, n1: f32, n2: f32) -> bool {
        let c = choose(self.dir, normal, n1, n2);
        if let Some(l) = self.log.as_deref_mut() {
            l.push(Interface::new(surface, p, normal, self.dir, n1, n2, c.dir, c.reflected));
        }
        let wet = self.info.entered_water;
        self.tracer
            .blend_minor(self.blend, &mut self.colour, &mut self.weight, p, &c, wet);
        if self.beam.spread > 0.0 {
            self.beam.width += self.beam.spread * (p - self.pos).length();
            if surface == Surface::Cap && self.cap_r > 0.0 {
                self.beam.spread += if c.reflected {
                    2.0 * self.beam.width / self.cap_r
                } else {
                    self.beam.width * (n1 - n2).abs() / (n2 * self.cap_r)
                };
            }
        }
        self.pos = p;
        self.dir = c.dir;
        if c.reflected {
            self.info.reflections += 1;
        }
        !c.reflected
    }

    /// Onto S1 at `p1` (`t1` along the ray from the eye): into a droplet on
    /// S1 if the ray meets its sphere first, or into the glass; None where
    /// it is reflected back into the room.
    fn onto_s1(&mut self, p1: Vec3, t1: f32) -> Option<Medium> {
        let (eye, d) = (self.pos, self.dir);
        let glass = &self.tracer.view.glass;
        let (a1, b1) = self.tracer.pane.to_pane(p1);
        if let Some((cap, centre)) = self.tracer.inner_cap(a1, b1) {
            let (t, disc) = sphere_roots(eye, d, centre, cap.r);
            if disc >= 0.0 && t.0 > 0.0 && t.0 < t1 {
                let p = eye + t.0 * d;
                let normal = ((p - centre) / cap.r).normalize();
                self.cap_r = cap.r;
                if !self.cross(Surface::Cap, p, normal, 1.0, glass.water_ior) {
                    return None;
                }
                self.info.entered_water = true;
                return Some(Medium::WaterIn(cap));
            }
        }
        // Air → glass at S1; its normal facing the ray is −n.
        let n = self.tracer.pane.n;
        self.cross(Surface::S1, p1, -n, 1.0, glass.ior).then_some(Medium::Glass)
    }

    /// In the glass: on to S2 (water there, or air) or back to S1 (a
    /// droplet there, or the room's air).
    fn in_glass(&mut self) -> Next {
        let t = self.tracer;
        let (n, thick, glass) = (t.pane.n, t.pane.thickness_cm, &t.view.glass);
        let dn = self.dir.dot(n);
        let (p, toward_s2) = if dn > 1e-7 {
            (self.pos + ((thick - self.pos.dot(n)) / dn) * self.dir, true)
        } else if dn < -1e-7 {
            (self.pos + (-self.pos.dot(n) / dn) * self.dir, false)
        } else {
            return Next::Stuck;
        };
        let (a, b) = t.pane.to_pane(p);
        let cap = match (t.pane.contains(a, b), toward_s2) {
            (false, _) => None,
            (true, true) => (t.caps_at)(a, b),
            (true, false) => t.inner_cap(a, b).map(|(cap, _)| cap),
        };
        // A bead past 90° overhangs the glass beyond its footprint: there
        // the ray leaves S2 into the air under it, and may meet it from below.
        let (cap, over) = match cap {
            Some(c) if toward_s2 && !c.covers(a, b) => (None, Some(c)),
            c => (c, None),
        };
        let n2 = if cap.is_some() { glass.water_ior } else { 1.0 };
        let (surface, normal) = if toward_s2 { (Surface::S2, -n) } else { (Surface::S1, n) };
        if !self.cross(surface, p, normal, glass.ior, n2) {
            return Next::Go(Medium::Glass);
        }
        match cap {
            Some(cap) => {
                self.info.entered_water = true;
                Next::Go(if toward_s2 {
                    Medium::Water(cap)
                } else {
                    Medium::WaterIn(cap)
                })
            }
            None => match over {
                Some(c) => self.under_overhang(c),
                None => Next::End { room: !toward_s2 },
            },
        }
    }

    /// In the air just beyond S2, under bead `cap`'s overhang: into it
    /// through its sphere where the ray meets it, else out to the street.
    fn under_overhang(&mut self, cap: Cap) -> Next {
        let t = self.tracer;
        let centre = t.pane.to_world(cap.a, cap.b, t.pane.thickness_cm + cap.z0);
        let (roots, disc) = sphere_roots(self.pos, self.dir, centre, cap.r);
        if disc < 0.0 || roots.0 <= 0.0 {
            return Next::End { room: false };
        }
        let p = self.pos + roots.0 * self.dir;
        let normal = ((p - centre) / cap.r).normalize();
        self.cap_r = cap.r;
        if !self.cross(Surface::Cap, p, normal, 1.0, t.view.glass.water_ior) {
            return Next::End { room: false };
        }
        self.info.entered_water = true;
        Next::Go(Medium::Water(cap))
    }

    /// In a droplet on S2 (`outer`), or on S1 in the room: back into the
    /// glass through the plane it stands on, or out through its sphere.
    fn in_water(&mut self, cap: Cap, outer: bool) -> Next {
        let t = self.tracer;
        let (n, thick, glass) = (t.pane.n, t.pane.thickness_cm, &t.view.glass);
        let here = if outer {
            Medium::Water(cap)
        } else {
            Medium::WaterIn(cap)
        };
        let centre = if outer {
            t.pane.to_world(cap.a, cap.b, thick + cap.z0)
        } else {
            t.pane.to_world(cap.a, cap.b, -cap.z0)
        };
        // Leaving the sphere: the far root of |pos + t·dir − centre| = r.
        let t_sphere = sphere_roots(self.pos, self.dir, centre, cap.r).0 .1;
        let dn = self.dir.dot(n);
        // The plane, its normal facing the ray, and which surface it is.
        let (t_plane, plane_n, plane) = if outer {
            let t = if dn < -1e-7 {
                (thick - self.pos.dot(n)) / dn
            } else {
                f32::INFINITY
            };
            (t, n, Surface::S2)
        } else {
            let t = if dn > 1e-7 {
                -self.pos.dot(n) / dn
            } else {
                f32::INFINITY
            };
            (t, -n, Surface::S1)
        };
        if t_plane < t_sphere {
            let p = self.pos + t_plane * self.dir;
            let through = self.cross(plane, p, plane_n, glass.water_ior, glass.ior);
            return Next::Go(if through { Medium::Glass } else { here });
        }
        // P3 on the droplet's surface; outward normal N.
        let p = self.pos + t_sphere.max(0.0) * self.dir;
        let normal = ((p - centre) / cap.r).normalize();
        self.cap_r = cap.r;
        if self.cross(Surface::Cap, p, -normal, glass.water_ior, 1.0) {
            // Out of a drop on S1, the ray is in the room.
            Next::End { room: !outer }
        } else {
            Next::Go(here)
        }
    }

    /// What the ray sees where it leaves the pane, added to what it gathered.
    fn finish(self, room: bool) -> (Vec3, TraceInfo, f32) {
        let mut info = self.info;
        let (c, face, blades) = self
            .tracer
            .see(self.pos, self.dir, info.entered_water, Gather::Lens, self.beam);
        info.face = Some(face);
        info.wiper = blades > 0.0;
        info.blade_share = blades;
        info.ended_in_room = room;
        info.end_pos = self.pos;
        info.end_dir = self.dir;
        (self.colour + self.weight * c, info, self.beam.spread)
    }
}
