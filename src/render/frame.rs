//! A frame: `prepare` takes the simulation's state (the caps, the pane's
//! uniforms, the spans to trace, the teaching views' image), `render`
//! records the passes into the caller's encoder.

use super::resources::{cleared, colour_pass};
use super::trace_pass::SpanSources;
use super::trace_pipelines::TraceFeatures;
use super::uniforms::PaneUniforms;
use super::{Renderer, ViewMode};
use crate::optics::{footprints, pane_of, Pane, RayRule, View};
use crate::sim::{Simulation, WiperBlade};

impl Renderer {
    /// Takes the simulation's state for the next frame, seen through `view`.
    pub fn prepare(&mut self, sim: &Simulation, view: &View) {
        let pane = pane_of(sim, view);
        // The caps, kept from frame to frame: only those whose water changed
        // are made again, and the passes redo only where they changed.
        self.outer_caps.update(sim);
        match sim.inside() {
            Some(inside) => self.inner_caps.update(inside),
            None => self.inner_caps.update_none(),
        }
        let (device, queue) = (&self.device, &self.queue);
        let (outer, inner) = (&self.outer_caps, &self.inner_caps);
        let reach = if self.antialias {
            crate::optics::coverage::COVER_PITCHES * sim.params().pitch_cm
        } else {
            0.0
        };
        let mut rebind = self
            .caps
            .prepare(device, queue, (sim.width(), sim.height()), &pane, outer, inner, reach);
        let size = (self.width, self.height);
        if self.dry.resize(device, self.format, size) {
            self.compose.resize(device, &self.sampler, self.format, size);
            rebind = true;
        }
        // (Anti-aliased, a pixel's rays leave from about its centre.)
        let (s2_rebind, from_s2) = self.dry.keep_s2(device, pane.curve.is_some() && !self.antialias);
        rebind |= s2_rebind;
        let (film_rebind, film_changed) = self.compose.prepare_film(device, queue, sim);
        rebind |= film_rebind;
        let mut changed = film_changed || self.caps.planned();
        if rebind {
            self.rebind();
        }
        let blades = sim.wiper_blades();
        self.blend = view.rule == RayRule::FresnelBlend;
        self.compose.water_last = crate::optics::compose::pane_last_level(view, &pane, self.width, self.height);
        self.layered = self.compose.film_on() || self.compose.water_last > 0;
        let uniforms = self.pane_uniforms(view, &pane, &blades);
        changed |= self.bindings.write(&self.queue, &uniforms);
        self.dry.prepare(&uniforms, self.blend);
        changed |= self.dry.stale || self.background.video.as_ref().is_some_and(|v| v.stale);
        let features = TraceFeatures {
            blend: self.blend,
            inner: !self.inner_caps.is_empty(),
            video: self.background.video.is_some(),
            lens: view.camera.aperture_cm > 0.0,
            wipers: !blades.is_empty(),
            antialias: self.antialias,
            curved: pane.curve.is_some(),
            crown: pane.curve.is_some_and(|c| c.meridian_r.is_finite()),
            from_s2,
            // A cap's sphere stands above S2 (z0 > 0) where its angle is past 90°.
            overhang: {
                let p = sim.params();
                p.contact_angle_deg.max(p.advancing_angle_deg).max(p.receding_angle_deg) > 90.0
            },
        };
        let blade_marks = footprints::blade_marks(&pane, &blades, view.camera.eye).collect();
        let spans = SpanSources {
            view,
            pane: &pane,
            caps: (&self.outer_caps, &self.inner_caps),
            blades: blade_marks,
            size,
            features,
        };
        changed |= self.trace.prepare(&self.device, &self.queue, spans);
        if self.mode != ViewMode::Rendered {
            let encode = !self.format.is_srgb();
            self.lattice
                .prepare(&self.device, &self.queue, sim, self.mode, size, encode);
            // The teaching views draw the lattice afresh each frame.
            changed = true;
        }
        self.redraw |= changed;
    }

    /// Records the frame `prepare` took into `target` (of the renderer's
    /// format and size); the caller submits `enc`.
    pub fn render(&mut self, enc: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        self.redraw = false;
        if self.background.record(enc) {
            self.dry.invalidate();
        }
        let clear = if self.transparent {
            wgpu::Color::TRANSPARENT
        } else {
            wgpu::Color::BLACK
        };
        // The teaching views need their image, made in prepare().
        if self.mode != ViewMode::Rendered && self.lattice.ready() {
            self.caps.skip();
            self.lattice.record(enc, target, clear);
            return;
        }
        self.trace.make_pipeline(&self.device, self.trace_target());
        self.caps.record(enc);
        // With fog or mist, what the pane shows through the fog's cone too.
        let wide = self.compose.film_on().then_some(&self.compose.layers.wide);
        self.dry.record(&self.device, enc, &self.groups.dry, wide, self.blend);
        if self.layered {
            {
                let mut pass = self.compose.water_picture_pass(enc);
                self.trace.record_water(&mut pass, &self.groups.trace);
            }
            self.compose.record_layers(enc, &self.groups.compose, target, clear);
        } else {
            let colour = [cleared(target, clear)];
            let mut pass = colour_pass(enc, "view", &colour);
            self.trace
                .record_screen(&mut pass, &self.groups.trace, self.transparent);
        }
    }

    /// The pane shader's uniforms for this frame.
    fn pane_uniforms(&self, view: &View, pane: &Pane, blades: &[WiperBlade]) -> PaneUniforms {
        let (r, u, f) = view.basis();
        let tan = (view.camera.fov_y_deg.to_radians() * 0.5).tan();
        let (e, h) = (view.camera.eye, view.cuboid_half_extents);
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        let faces = &self.background.faces;
        let (caps, texel) = (self.caps.size, self.caps.texel);
        let cam = &view.camera;
        let mut face_last = [0.0; 8];
        for (k, last) in face_last.iter_mut().take(6).enumerate() {
            let (w, h) = (faces.sizes[2 * k] as u32, faces.sizes[2 * k + 1] as u32);
            *last = crate::optics::cuboid::last_level(w, h).min(faces.levels - 1) as f32;
        }
        let mut uniforms = PaneUniforms {
            eye: [e.x, e.y, e.z, tan],
            right: [r.x, r.y, r.z, self.width as f32 / self.height as f32],
            up: [u.x, u.y, u.z, flag(self.antialias)],
            fwd: [f.x, f.y, f.z, flag(!self.format.is_srgb())],
            pane_u: [pane.u.x, pane.u.y, pane.u.z, pane.width_cm],
            pane_v: [pane.v.x, pane.v.y, pane.v.z, pane.height_cm],
            pane_n: [pane.n.x, pane.n.y, pane.n.z, pane.thickness_cm],
            optics: [view.glass.ior, view.glass.water_ior, texel.0, texel.1],
            half: [h.x, h.y, h.z, flag(self.transparent)],
            sizes: [self.width as f32, self.height as f32, caps.0 as f32, caps.1 as f32],
            face_sizes: bytemuck::cast(faces.sizes),
            face_layer: [faces.layer.0 as f32, faces.layer.1 as f32, 0.0, 0.0],
            lens: [
                cam.aperture_cm,
                cam.focus_cm,
                crate::optics::lens::pixels_per_radian(cam, self.height),
                self.compose.water_last as f32,
            ],
            film: [
                flag(self.compose.film_on()),
                crate::optics::film::FOG_CONE_RAD,
                crate::optics::film::FOG_BACKSCATTER,
                crate::optics::film::MIST_RIM,
            ],
            room: self.background.room_light.extend(0.0).to_array(),
            face_last: bytemuck::cast(face_last),
            ..Default::default()
        };
        if let Some(v) = &self.background.video {
            let e = view.eye_in_cuboid();
            let tan_y = v.tan_x * v.size.1 as f32 / v.size.0 as f32;
            uniforms.video = [v.tan_x, tan_y, (v.mips - 1) as f32, 1.0];
            uniforms.video_eye = [e.x, e.y, e.z, v.size.0 as f32 / (2.0 * v.tan_x)];
        }
        if let Some(c) = view.surround {
            uniforms.surround = [c.x, c.y, c.z, 1.0];
        }
        if let Some(c) = pane.curve {
            let meridian = if c.meridian_r.is_finite() { c.meridian_r } else { 0.0 };
            uniforms.curve = [c.ring_r, meridian, if c.rings_down { 1.0 } else { 0.0 }, 0.0];
        }
        for (w, b) in uniforms.wipers.iter_mut().zip(blades) {
            *w = [b.pivot_a, b.pivot_b, b.angle_rad.cos(), b.angle_rad.sin()];
        }
        if let Some(b) = blades.first() {
            uniforms.wiper = [b.length_cm, b.blade_cm, blades.len().min(2) as f32, 0.0];
            uniforms.wiper_light = self.background.wiper_light.extend(0.0).to_array();
        }
        uniforms
    }
}
