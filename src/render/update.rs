//! Taking the simulation's state for the next frame: the caps, the view's
//! uniforms (with the wipers and a live background), the screen spans to
//! trace, and the teaching views' image.

use super::*;

impl Renderer {
    /// Takes the simulation's state for the next frame: the caps (and, in
    /// the teaching views, the lattice image), and the view's geometry.
    pub fn update(&mut self, sim: &Simulation, view: &View) {
        let pane = pane_of(sim, view);
        // Caps texture: four texels a lattice point, within WebGL2's 2048.
        let max = self.device.limits().max_texture_dimension_2d.min(2048);
        let size = (
            (sim.width() as u32 * CAPS_TEXELS_PER_POINT).clamp(1, max),
            (sim.height() as u32 * CAPS_TEXELS_PER_POINT).clamp(1, max),
        );
        let mut rebind = self.caps.resize(&self.device, self.caps_format, size);
        rebind |= self.caps_in.resize(&self.device, self.caps_format, size);
        if (self.width, self.height) != self.dry_size {
            self.dry_size = (self.width, self.height);
            self.dry_view = plain_texture(&self.device, "pane without water", self.format, self.dry_size);
            self.layers = compose::Layers::new(
                &self.device,
                &self.water_mips,
                &self.sampler,
                self.format,
                self.dry_size,
            );
            self.dry_key = None;
            rebind = true;
        }
        rebind |= self.update_film(sim);
        if rebind {
            self.rebind();
        }
        let texel = (pane.width_cm / size.0 as f32, pane.height_cm / size.1 as f32);

        let caps = caps_from_sim(sim);
        let inner_caps = sim.inside().map(caps_from_sim).unwrap_or_default();
        self.inside_on = !inner_caps.is_empty();
        let pane_cm = (pane.width_cm, pane.height_cm);
        self.caps.plan(&self.device, &self.queue, &caps, pane_cm);
        self.caps_in.plan(&self.device, &self.queue, &inner_caps, pane_cm);
        self.queue.write_buffer(
            &self.caps_uniforms,
            0,
            &f32s(&[
                pane.width_cm,
                pane.height_cm,
                texel.0,
                texel.1,
                CAPS_MAX_HEIGHT,
                0.0,
                0.0,
                0.0,
            ]),
        );

        let (r, u, f) = view.basis();
        let tan = (view.camera.fov_y_deg.to_radians() * 0.5).tan();
        let e = view.camera.eye;
        let h = view.cuboid_half_extents;
        let encode = if self.format.is_srgb() { 0.0 } else { 1.0 };
        self.blend = view.rule == RayRule::FresnelBlend;
        let blend = if self.blend { 1.0 } else { 0.0 };
        let mut uniforms = [
            e.x,
            e.y,
            e.z,
            tan,
            r.x,
            r.y,
            r.z,
            self.width as f32 / self.height as f32,
            u.x,
            u.y,
            u.z,
            blend,
            f.x,
            f.y,
            f.z,
            encode,
            pane.u.x,
            pane.u.y,
            pane.u.z,
            pane.width_cm,
            pane.v.x,
            pane.v.y,
            pane.v.z,
            pane.height_cm,
            pane.n.x,
            pane.n.y,
            pane.n.z,
            pane.thickness_cm,
            view.glass.ior,
            view.glass.water_ior,
            texel.0,
            texel.1,
            h.x,
            h.y,
            h.z,
            if self.transparent { 1.0 } else { 0.0 },
            self.width as f32,
            self.height as f32,
            size.0 as f32,
            size.1 as f32,
            // Unused (the tiles' side, before the spans).
            0.0,
            if self.inside_on { 1.0 } else { 0.0 },
            0.0,
            0.0,
            self.faces.sizes[0],
            self.faces.sizes[1],
            self.faces.sizes[2],
            self.faces.sizes[3],
            self.faces.sizes[4],
            self.faces.sizes[5],
            self.faces.sizes[6],
            self.faces.sizes[7],
            self.faces.sizes[8],
            self.faces.sizes[9],
            self.faces.sizes[10],
            self.faces.sizes[11],
            self.faces.layer.0 as f32,
            self.faces.layer.1 as f32,
            0.0,
            0.0,
        ]
        .to_vec();
        // The wipers (WIPER_UNIFORMS), filled below.
        uniforms.resize(PANE_UNIFORM_FLOATS, 0.0);
        if let Some(l) = &self.live {
            let e = view.eye_in_cuboid();
            let tan_y = l.tan_x * l.size.1 as f32 / l.size.0 as f32;
            uniforms[LIVE_UNIFORMS..LIVE_UNIFORMS + 8].copy_from_slice(&[
                l.tan_x,
                tan_y,
                (l.mips - 1) as f32,
                1.0,
                e.x,
                e.y,
                e.z,
                l.size.0 as f32 / (2.0 * l.tan_x),
            ]);
        }
        // The lens (optics::lens), the layers (optics::compose), the fog and
        // the mist (optics::film), the faces' last levels.
        self.water_last = crate::optics::compose::pane_last_level(view, &pane, self.width, self.height);
        self.film_on = self.film.is_some();
        self.layered = self.film_on || self.water_last > 0;
        let cam = &view.camera;
        let room = self.room_light;
        let mut lens = [
            cam.aperture_cm,
            cam.focus_cm,
            crate::optics::lens::pixels_per_radian(cam, self.height),
            self.water_last as f32,
            if self.film_on { 1.0 } else { 0.0 },
            crate::optics::film::FOG_CONE_RAD,
            crate::optics::film::FOG_BACKSCATTER,
            crate::optics::film::MIST_RIM,
            room.x,
            room.y,
            room.z,
            0.0,
        ]
        .to_vec();
        for k in 0..6 {
            let (w, h) = (self.faces.sizes[2 * k] as u32, self.faces.sizes[2 * k + 1] as u32);
            lens.push(crate::optics::cuboid::last_level(w, h).min(self.faces.levels - 1) as f32);
        }
        uniforms[LENS_UNIFORMS..LENS_UNIFORMS + lens.len()].copy_from_slice(&lens);
        let blades = sim.wiper_blades();
        for (k, b) in blades.iter().take(2).enumerate() {
            let w = &mut uniforms[WIPER_UNIFORMS + 4 * k..WIPER_UNIFORMS + 4 * k + 4];
            w.copy_from_slice(&[b.pivot_a, b.pivot_b, b.angle_rad.cos(), b.angle_rad.sin()]);
        }
        if let Some(b) = blades.first() {
            uniforms[WIPER_UNIFORMS + 8] = b.length_cm;
            uniforms[WIPER_UNIFORMS + 9] = b.blade_cm;
            uniforms[WIPER_UNIFORMS + 10] = blades.len().min(2) as f32;
            let sky = self.wiper_light;
            uniforms[WIPER_UNIFORMS + 12..WIPER_UNIFORMS + 15].copy_from_slice(&[sky.x, sky.y, sky.z]);
        }
        self.queue.write_buffer(&self.pane_uniforms, 0, &f32s(&uniforms));
        self.parts = variants::Parts {
            blend: self.blend,
            inner: self.inside_on,
            live: self.live.is_some(),
            lens: cam.aperture_cm > 0.0,
            wipers: !blades.is_empty(),
        };
        let mut key = uniforms.to_vec();
        for k in DRY_KEY_SKIP {
            key[k] = 0.0;
        }
        if self.dry_key.as_ref() != Some(&key) {
            self.dry_key = Some(key);
            self.dry_stale = true;
        }
        // What to trace: the screen spans of the discs on S2 whose rays can
        // meet water (the caps' footprints) or a blade.
        let marks = if blades.is_empty() && inner_caps.is_empty() {
            caps
        } else {
            // Where the rays may meet a blade, as discs on S2.
            let mut marks = caps;
            // The droplets on S1 where the rays meet S2: near enough, with
            // the slab's thickness to spare for the rays' slant.
            marks.extend(inner_caps.iter().map(|c| crate::optics::Cap {
                foot: c.foot + pane.thickness_cm,
                r: c.r + pane.thickness_cm,
                ..*c
            }));
            marks.extend(
                crate::optics::wipers::footprints(&pane, &blades, view.camera.eye)
                    .into_iter()
                    .map(|(a, b, r)| crate::optics::Cap {
                        a,
                        b,
                        r,
                        z0: 0.0,
                        foot: r,
                    }),
            );
            marks
        };
        crate::optics::footprints::quads(view, &pane, &marks, self.width, self.height, &mut self.quads);
        crate::optics::footprints::spans(&self.quads, self.width, self.height, &mut self.span_corners);
        crate::optics::footprints::gaps(&self.span_corners, self.width, self.height, &mut self.gap_corners);
        let corner_bytes = |c: &[[u16; 2]]| -> Vec<u8> { c.iter().flatten().flat_map(|v| v.to_le_bytes()).collect() };
        upload_vertices(
            &self.device,
            &self.queue,
            &mut self.spans,
            "spans",
            &corner_bytes(&self.span_corners),
        );
        upload_vertices(
            &self.device,
            &self.queue,
            &mut self.gaps,
            "gaps",
            &corner_bytes(&self.gap_corners),
        );

        if self.mode != ViewMode::Rendered {
            self.update_lattice(sim, encode);
        }
    }
}
