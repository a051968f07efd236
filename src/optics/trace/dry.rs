//! The pane without water along a ray: what the dry glass shows, and what
//! fog on it gathers (part of `optics::trace`).

use super::{Beam, Gather, Tracer};
use crate::optics::caps::Cap;
use glam::Vec3;

impl<'a, Q: Fn(f32, f32) -> Option<Cap>> Tracer<'a, Q> {
    /// The same tracer over the pane without water and without blades,
    /// filtering over `footprint`.
    fn dry(&self, footprint: f32) -> Tracer<'a, fn(f32, f32) -> Option<Cap>> {
        Tracer {
            view: self.view,
            pane: self.pane,
            cuboid: self.cuboid,
            caps_at: |_, _| None,
            wipers: Vec::new(),
            wiper_light: self.wiper_light,
            video: self.video,
            inner: None,
            footprint,
            outer: None,
            cover_reach: 0.0,
            basis: self.basis,
        }
    }

    /// What the pane without water and without blades shows along `d`,
    /// filtering over `footprint` (radians): the renderer's picture of the
    /// dry pane (`fs_dry`).
    pub fn trace_dry(&self, d: Vec3, footprint: f32) -> Vec3 {
        self.dry(footprint).walk(d, None, footprint).0
    }

    /// What the pane without water shows along `d`, gathered over a cone of
    /// `angle` radians where the ray leaves the glass: the light fog on S1
    /// scatters forward (`optics::film`). The Fresnel blend's weaker
    /// branches are left out (their share is small and the cone wide).
    pub fn trace_cone(&self, d: Vec3, angle: f32) -> Vec3 {
        let dry = self.dry(self.footprint);
        let (_, info, _) = dry.trace_logged(d, None);
        dry.see(info.end_pos, info.end_dir, false, Gather::Cone(angle), Beam::default())
            .0
    }
}
