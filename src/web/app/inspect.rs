//! The ray inspector (§3, Fig. 6): the ray of one canvas pixel traced by the
//! CPU reference's own `Tracer::trace_path`, as a plain object a page can
//! draw or print. Nothing is recomputed in JavaScript.

use wasm_bindgen::prelude::*;

use super::RainApp;
use crate::optics::caps::{caps_from_sim, CapGrid};
use crate::optics::cuboid::linear_to_srgb;
use crate::optics::{pane_of, Tracer};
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
        let (w, h) = self.size;
        let x = finite("x", x, 0.0, w as f64 - 1e-6)?;
        let y = finite("y", y, 0.0, h as f64 - 1e-6)?;
        let view = self.view();
        let pane = pane_of(&self.sim, &view);
        let grid = CapGrid::new(caps_from_sim(&self.sim), pane.width_cm, pane.height_cm);
        let linear = self.cuboid.linear();
        let tracer = Tracer::new(&view, pane, &linear, |a, b| grid.highest_at(a, b).copied())
            .with_wipers(self.sim.wiper_blades(), crate::optics::wipers::sky_light(&self.cuboid));
        let d = view.primary_ray(x.floor() as f32, y.floor() as f32, w, h);
        let (c, info, events) = tracer.trace_path(d);
        let (face, s, t) = tracer.face_at(info.end_pos, info.end_dir);
        let img = self.cuboid.face(face);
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
}
