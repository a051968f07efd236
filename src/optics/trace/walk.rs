//! The ray's walk through the pane (part of `optics::trace`): from S1 to
//! S2 and through the droplets, one interface at a time, flat or curved
//! (`optics::curved_slab`).

use super::{choose, sphere_roots, Beam, Gather, Medium, RayRule, Surface, TraceInfo, Tracer, MAX_EVENTS};
use crate::optics::caps::Cap;
use crate::optics::trace::interface::Interface;
use glam::Vec3;

impl<Q: Fn(f32, f32) -> Option<Cap>> Tracer<'_, Q> {
    pub(super) fn walk(&self, d: Vec3, log: Option<&mut Vec<Interface>>, footprint: f32) -> (Vec3, TraceInfo, f32) {
        let eye = self.view.camera.eye;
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
        // Eye to S1 (n·x = 0, or its curve), from the room side.
        let Some((t1, p1)) = self.pane.enter(eye, d) else {
            return w.beside_the_glass();
        };
        let (a1, b1) = self.pane.to_pane(p1);
        if !self.pane.contains(a1, b1) {
            return w.beside_the_glass();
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
        let room = w.dir.dot(self.pane.normal_at(w.pos, 0.0)) < 0.0;
        w.finish(room)
    }

    /// The cap on the inner surface S1 highest at `(a, b)`, and its sphere's centre.
    fn inner_cap(&self, a: f32, b: f32) -> Option<(Cap, Vec3)> {
        let cap = self.inner.and_then(|g| g.highest_at(a, b).copied())?;
        Some((cap, self.pane.to_world(cap.a, cap.b, -cap.z0)))
    }
}

/// What a ray meets next on its walk.
pub(super) enum Next {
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
pub(super) struct Walk<'t, 'l, Q: Fn(f32, f32) -> Option<Cap>> {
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
        let n = self.tracer.pane.normal_at(p1, 0.0);
        self.cross(Surface::S1, p1, -n, 1.0, glass.ior).then_some(Medium::Glass)
    }

    /// In the glass: on to S2 (water there, or air) or back to S1 (a
    /// droplet there, or the room's air).
    fn in_glass(&mut self) -> Next {
        let t = self.tracer;
        let (n, thick, glass) = (t.pane.n, t.pane.thickness_cm, &t.view.glass);
        let dn = self.dir.dot(n);
        let (p, toward_s2) = if t.pane.curve.is_some() {
            // Curved: the other surface than the one the ray stands on, or
            // the same one again where a grazing ray misses the other
            // inside a convex shell (the shader does the same).
            let (pos, dir) = (self.pos, self.dir);
            let other = if t.pane.height(pos) > 0.5 * thick { 0.0 } else { thick };
            let hit = |h: f32| t.pane.hit(pos, dir, h).map(|tt| (pos + tt * dir, h > 0.5 * thick));
            match hit(other).or_else(|| hit(thick - other)) {
                Some(found) => found,
                None => return Next::Stuck,
            }
        } else if dn > 1e-7 {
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
        let (surface, normal) = if toward_s2 {
            (Surface::S2, -t.pane.normal_at(p, thick))
        } else {
            (Surface::S1, t.pane.normal_at(p, 0.0))
        };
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
        let (t_plane, plane_n, plane) = if t.pane.curve.is_some() {
            // The curved surface it stands on, its normal facing the ray.
            let h = if outer { thick } else { 0.0 };
            let tp = t.pane.hit(self.pos, self.dir, h).unwrap_or(f32::INFINITY);
            let at = t.pane.normal_at(self.pos + tp.min(1.0e4) * self.dir, h);
            if outer {
                (tp, at, Surface::S2)
            } else {
                (tp, -at, Surface::S1)
            }
        } else if outer {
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

    /// A primary ray that misses the glass: the view's surround where it has
    /// one (a car's body, a window's frame), else the scene.
    fn beside_the_glass(self) -> (Vec3, TraceInfo, f32) {
        match self.tracer.view.surround_seen(self.dir) {
            Some(c) => (c, self.info, self.beam.spread),
            None => self.finish(true),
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
