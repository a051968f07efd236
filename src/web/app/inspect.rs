//! The ray inspector (§3, Fig. 6): the ray of one canvas pixel traced by the
//! CPU reference's own `Tracer::trace_path`, as a plain object a page can
//! draw or print. Nothing is recomputed in JavaScript.

use wasm_bindgen::prelude::*;

use super::RainApp;
use crate::optics::cuboid::linear_to_srgb;
use crate::optics::SurfaceGrids;
use crate::web::{finite, set};

fn array(v: &[f64]) -> JsValue {
    v.iter().map(|&x| JsValue::from(x)).collect::<js_sys::Array>().into()
}

#[wasm_bindgen]
impl RainApp {
    /// The ray through canvas pixel `(x, y)`: `{ x, y, hitPane,
    /// enteredWater, reflections, endedInRoom, face, texel: [x, y], colour:
    /// [r, g, b], events: [{ surface: "S1"|"S2"|"cap", point: [x, y, z] (cm),
    /// outgoing: [x, y, z],
    /// pane: [a, b] (cm), n1, n2, incidenceDeg, refractionDeg (null for total
    /// internal reflection), reflectance, transmittance, followed:
    /// "refracted"|"reflected", tir }], cap: { centre, r, foot } (the droplet
    /// entered, if any), geometry: { eye, normal, thickness, direction } }`.
    /// The CPU reference's trace; over a
    /// live background the face is the cuboid's, the colour the faces'.
    #[wasm_bindgen(js_name = inspectRay)]
    pub fn inspect_ray(&self, x: f64, y: f64) -> Result<js_sys::Object, JsError> {
        let (w, h) = self.pane.size();
        let x = finite("x", x, 0.0, w as f64 - 1e-6)?;
        let y = finite("y", y, 0.0, h as f64 - 1e-6)?;
        let view = self.pane.view();
        let (sim, cuboid) = (self.pane.simulation(), self.pane.cuboid());
        let grids = SurfaceGrids::of(sim, &view);
        let (pane, grid) = (grids.pane, &grids.outer);
        let linear = cuboid.linear();
        let tracer = grids.tracer(&view, &linear, sim, cuboid);
        let d = view.primary_ray(x.floor() as f32, y.floor() as f32, w, h);
        let (c, info, events) = tracer.trace_path(d);
        let (face, s, t) = tracer.face_at(info.end_pos, info.end_dir);
        let img = cuboid.face(face);
        let o = js_sys::Object::new();
        set(&o, "x", &x.into());
        set(&o, "y", &y.into());
        set(&o, "hitPane", &info.hit_pane.into());
        set(&o, "enteredWater", &info.entered_water.into());
        set(&o, "reflections", &info.reflections.into());
        set(&o, "endedInRoom", &info.ended_in_room.into());
        set(&o, "face", &face.name().into());
        let texel = [
            (s * img.width() as f32).floor().min(img.width() as f32 - 1.0) as f64,
            (t * img.height() as f32).floor().min(img.height() as f32 - 1.0) as f64,
        ];
        set(&o, "texel", &array(&texel));
        let rgb = c.to_array().map(|v| (linear_to_srgb(v) * 255.0).round() as f64);
        set(&o, "colour", &array(&rgb));
        let list = js_sys::Array::new();
        for e in &events {
            let ev = js_sys::Object::new();
            set(&ev, "surface", &e.surface.name().into());
            set(&ev, "point", &array(&e.point.to_array().map(f64::from)));
            set(&ev, "outgoing", &array(&e.outgoing.to_array().map(f64::from)));
            let (a, b) = pane.to_pane(e.point);
            set(&ev, "pane", &array(&[a as f64, b as f64]));
            set(&ev, "n1", &e.n1.into());
            set(&ev, "n2", &e.n2.into());
            set(&ev, "incidenceDeg", &e.incidence_deg.into());
            set(
                &ev,
                "refractionDeg",
                &e.refraction_deg.map_or(JsValue::NULL, JsValue::from),
            );
            set(&ev, "reflectance", &e.reflectance.into());
            set(&ev, "transmittance", &(1.0 - e.reflectance).into());
            set(
                &ev,
                "followed",
                &(if e.reflected { "reflected" } else { "refracted" }).into(),
            );
            set(&ev, "tir", &e.tir().into());
            list.push(&ev);
        }
        set(&o, "events", &list);
        // The droplet the ray entered, for drawing its cross-section.
        if let Some(p2) = events
            .iter()
            .find(|e| e.surface == crate::optics::Surface::S2 && e.n2 > 1.2 && !e.reflected)
        {
            let (a, b) = pane.to_pane(p2.point);
            if let Some(cap) = grid.highest_at(a, b) {
                let c = js_sys::Object::new();
                let centre = pane.to_world(cap.a, cap.b, pane.thickness_cm + cap.z0);
                set(&c, "centre", &array(&centre.to_array().map(f64::from)));
                set(&c, "r", &cap.r.into());
                set(&c, "foot", &cap.foot.into());
                set(&o, "cap", &c);
            }
        }
        let geometry = js_sys::Object::new();
        set(&geometry, "eye", &array(&view.camera.eye.to_array().map(f64::from)));
        set(&geometry, "normal", &array(&pane.n.to_array().map(f64::from)));
        set(&geometry, "thickness", &pane.thickness_cm.into());
        set(&geometry, "direction", &array(&d.to_array().map(f64::from)));
        set(&o, "geometry", &geometry);
        Ok(o)
    }

    /// Follows the droplet at canvas pixel `(x, y)` (the wettest lattice
    /// point within four of the one seen there): `followed()`'s object, or an
    /// Error where no water is near. Its moves then come from the
    /// simulation's own move records, row by row, through merges.
    #[wasm_bindgen(js_name = followDroplet)]
    pub fn follow_droplet(&mut self, x: f64, y: f64) -> Result<js_sys::Object, JsError> {
        let x = finite("x", x, -1.0e6, 1.0e6)? as f32;
        let y = finite("y", y, -1.0e6, 1.0e6)? as f32;
        self.pane.follow_droplet(x, y).map_err(super::err)?;
        Ok(self.followed())
    }

    /// Stops following.
    pub fn unfollow(&mut self) {
        self.pane.unfollow();
    }

    /// Whether the followed droplet moved since `followed()` was last read.
    #[wasm_bindgen(js_name = followChanged)]
    pub fn follow_changed(&self) -> bool {
        self.pane.follow_changed()
    }

    /// The followed droplet: `{ following, i, j, mass, mcs, mcd, running,
    /// velocity, contactAngleDeg, left, moves: [{ from: [i, j], to: [i, j] |
    /// null, massBefore, residual, moved, vBefore, vAfter, affinity,
    /// waterAhead, candidates: [{ i, j, d, wet } | null × 3] (k = −1, 0, +1;
    /// under a roll or wind: left of the force, along it, right of it),
    /// chosen (0, 1, 2: which candidate) }] }`, masses in g, speeds in cm/s,
    /// `mcs` and `mcd` the critical masses m_c^s(φ), m_c^d(φ) of eq. 1 and 7.
    pub fn followed(&mut self) -> js_sys::Object {
        let o = js_sys::Object::new();
        self.pane.mark_follow_read();
        let sim = self.pane.simulation();
        let Some(f) = self.pane.follow() else {
            set(&o, "following", &false.into());
            return o;
        };
        let p = sim.params();
        set(&o, "following", &true.into());
        set(&o, "mcs", &p.static_critical_mass_at().into());
        set(&o, "mcd", &p.dynamic_critical_mass_at().into());
        set(&o, "left", &f.at.is_none().into());
        if let Some((i, j)) = f.at {
            set(&o, "i", &(i as f64).into());
            set(&o, "j", &(j as f64).into());
            set(&o, "mass", &sim.mass(i, j).into());
            set(&o, "running", &sim.is_running(i, j).into());
            set(&o, "velocity", &sim.velocity(i, j).into());
            if let Some(d) = sim.droplets().find(|d| (d.i, d.j) == (i, j)) {
                set(&o, "contactAngleDeg", &d.contact_angle.to_degrees().into());
            }
        }
        let moves = js_sys::Array::new();
        for m in &f.moves {
            let e = js_sys::Object::new();
            set(&e, "from", &array(&[m.from.0 as f64, m.from.1 as f64]));
            set(
                &e,
                "to",
                &m.to.map_or(JsValue::NULL, |(i, j)| array(&[i as f64, j as f64])),
            );
            set(&e, "massBefore", &m.mass_before.into());
            set(&e, "residual", &m.residual.into());
            set(&e, "moved", &m.moved.into());
            set(&e, "vBefore", &m.v_before.into());
            set(&e, "vAfter", &m.v_after.into());
            set(&e, "affinity", &m.affinity.into());
            set(&e, "waterAhead", &m.water_ahead.into());
            let cands = js_sys::Array::new();
            let mut chosen = JsValue::NULL;
            for (k, c) in m.candidates.iter().enumerate() {
                match c {
                    Some(c) => {
                        let co = js_sys::Object::new();
                        set(&co, "i", &(c.i as f64).into());
                        set(&co, "j", &(c.j as f64).into());
                        set(&co, "d", &c.d.into());
                        set(&co, "wet", &c.wet.into());
                        cands.push(&co);
                        if m.to == Some((c.i, c.j)) {
                            chosen = (k as f64).into();
                        }
                    }
                    None => {
                        cands.push(&JsValue::NULL);
                    }
                }
            }
            set(&e, "candidates", &cands);
            set(&e, "chosen", &chosen);
            moves.push(&e);
        }
        set(&o, "moves", &moves);
        o
    }
}

#[wasm_bindgen]
impl RainApp {
    /// What the live plots draw, from the simulation and its current
    /// parameters: `{ ledger: { fed, onPane, drained, evaporated, time },
    /// histogram: { edges: [g…], counts: […] } (droplet masses, log-spaced
    /// bins from 1 mg to 2 g), residual: { m: [g…], f: [0.25, 0.5, 0.75, 1],
    /// mPrime: [[g…] per f] } (eq. 3), w1: { phi: [deg…], k: [[…] for k = −1,
    /// 0, +1] } (eq. 2's weights against φ), mcs: { phi, m } (eq. 1's m_c^s(φ)),
    /// angle }`.
    #[wasm_bindgen(js_name = plotData)]
    pub fn plot_data(&self) -> js_sys::Object {
        let d = self.pane.plot_data();
        let obj = |pairs: &[(&str, JsValue)]| {
            let o = js_sys::Object::new();
            for (k, v) in pairs {
                set(&o, k, v);
            }
            JsValue::from(o)
        };
        let arrays = |rows: &[Vec<f64>]| JsValue::from(rows.iter().map(|r| array(r)).collect::<js_sys::Array>());
        let l = &d.ledger;
        let o = js_sys::Object::new();
        let ledger = [
            ("fed", l.fed.into()),
            ("onPane", l.on_pane.into()),
            ("drained", l.drained.into()),
            ("evaporated", l.evaporated.into()),
            ("time", l.time.into()),
        ];
        set(&o, "ledger", &obj(&ledger));
        set(
            &o,
            "histogram",
            &obj(&[("edges", array(&d.edges)), ("counts", array(&d.counts))]),
        );
        let residual = [("m", array(&d.m)), ("f", array(&d.f)), ("mPrime", arrays(&d.m_prime))];
        set(&o, "residual", &obj(&residual));
        set(&o, "w1", &obj(&[("phi", array(&d.phi)), ("k", arrays(&d.w1))]));
        set(&o, "mcs", &obj(&[("phi", array(&d.mcs_phi)), ("m", array(&d.mcs))]));
        set(&o, "angle", &d.angle.into());
        o
    }
}
