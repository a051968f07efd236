//! What the inspectors and the plots show, as plain documents the page
//! draws or prints: the ray through one pixel traced by the CPU
//! reference's own `Tracer::trace_path` (§3, Fig. 6), the followed droplet
//! row by row (§2), and the plots' data. Nothing is recomputed in
//! JavaScript.

use super::param_values::Value;
use super::plots::PlotData;
use super::RainPane;
use crate::optics::cuboid::linear_to_srgb;
use crate::optics::{Surface, SurfaceGrids};
use crate::sim::MoveEvent;

fn obj(pairs: Vec<(&str, Value)>) -> Value {
    Value::Map(pairs.into_iter().map(|(k, v)| (k.to_string(), v)).collect())
}

fn n(v: impl Into<f64>) -> Value {
    Value::Number(v.into())
}

fn nums(v: &[f64]) -> Value {
    Value::List(v.iter().map(|&x| Value::Number(x)).collect())
}

fn vec3(v: glam::Vec3) -> Value {
    nums(&v.to_array().map(f64::from))
}

fn text(t: &str) -> Value {
    Value::Text(t.into())
}

impl RainPane {
    /// The ray through pixel `(x, y)` of the drawing: `{ x, y, hitPane,
    /// enteredWater, reflections, endedInRoom, face, texel: [x, y], colour:
    /// [r, g, b], events: [{ surface: "S1"|"S2"|"cap", point: [x, y, z] (cm),
    /// outgoing, pane: [a, b] (cm), n1, n2, incidenceDeg, refractionDeg
    /// (null for total internal reflection), reflectance, transmittance,
    /// followed: "refracted"|"reflected", tir }], cap: { centre, r, foot }
    /// (the droplet entered, if any), geometry: { eye, normal, thickness,
    /// direction } }`. Over a live background the face is the cuboid's.
    pub fn ray_report(&self, x: f64, y: f64) -> Value {
        let (w, h) = self.size;
        let view = self.view();
        let grids = SurfaceGrids::of(&self.sim, &view);
        let (pane, grid) = (grids.pane, &grids.outer);
        let linear = self.cuboid.linear();
        let tracer = grids.tracer(&view, &linear, &self.sim, &self.cuboid);
        let d = view.primary_ray(x.floor() as f32, y.floor() as f32, w, h);
        let (c, info, events) = tracer.trace_path(d);
        let (face, s, t) = tracer.face_at(info.end_pos, info.end_dir);
        let img = self.cuboid.face(face);
        let texel = [
            (s * img.width() as f32).floor().min(img.width() as f32 - 1.0) as f64,
            (t * img.height() as f32).floor().min(img.height() as f32 - 1.0) as f64,
        ];
        let rgb = c.to_array().map(|v| (linear_to_srgb(v) * 255.0).round() as f64);
        let list = events
            .iter()
            .map(|e| {
                let (a, b) = pane.to_pane(e.point);
                obj(vec![
                    ("surface", text(e.surface.name())),
                    ("point", vec3(e.point)),
                    ("outgoing", vec3(e.outgoing)),
                    ("pane", nums(&[a as f64, b as f64])),
                    ("n1", n(e.n1)),
                    ("n2", n(e.n2)),
                    ("incidenceDeg", n(e.incidence_deg)),
                    ("refractionDeg", e.refraction_deg.map_or(Value::Null, n)),
                    ("reflectance", n(e.reflectance)),
                    ("transmittance", n(1.0 - e.reflectance)),
                    ("followed", text(if e.reflected { "reflected" } else { "refracted" })),
                    ("tir", Value::Bool(e.tir())),
                ])
            })
            .collect();
        let mut out = vec![
            ("x", n(x)),
            ("y", n(y)),
            ("hitPane", Value::Bool(info.hit_pane)),
            ("enteredWater", Value::Bool(info.entered_water)),
            ("reflections", n(info.reflections)),
            ("endedInRoom", Value::Bool(info.ended_in_room)),
            ("face", text(face.name())),
            ("texel", nums(&texel)),
            ("colour", nums(&rgb)),
            ("events", Value::List(list)),
        ];
        // The droplet the ray entered, for drawing its cross-section.
        let entered = events
            .iter()
            .find(|e| e.surface == Surface::S2 && e.n2 > 1.2 && !e.reflected);
        if let Some(cap) = entered.and_then(|p2| {
            let (a, b) = pane.to_pane(p2.point);
            grid.highest_at(a, b)
        }) {
            let centre = pane.to_world(cap.a, cap.b, pane.thickness_cm + cap.z0);
            out.push((
                "cap",
                obj(vec![("centre", vec3(centre)), ("r", n(cap.r)), ("foot", n(cap.foot))]),
            ));
        }
        let geometry = vec![
            ("eye", vec3(view.camera.eye)),
            ("normal", vec3(pane.n)),
            ("thickness", n(pane.thickness_cm)),
            ("direction", vec3(d)),
        ];
        out.push(("geometry", obj(geometry)));
        obj(out)
    }

    /// The followed droplet, its moves marked as read: `{ following, i, j,
    /// phiDeg, forceDyn, forceDeg, mass, mcs, mcd, running, velocity,
    /// contactAngleDeg, left, moves: [{
    /// from: [i, j], to: [i, j] | null, massBefore, residual, moved, vBefore,
    /// vAfter, affinity, waterAhead, candidates: [{ i, j, d, wet } | null ×
    /// 3] (k = −1, 0, +1; under a roll or wind: left of the force, along it,
    /// right of it), chosen (0, 1, 2: which candidate) }] }`, masses in g,
    /// speeds in cm/s, `phiDeg` the glass's slope where the droplet is (the
    /// pane's φ, or the curved glass's own there), `mcs` and `mcd` the
    /// critical masses m_c^s(φ), m_c^d(φ) of eq. 1 and 7 at that slope,
    /// `forceDyn` and `forceDeg` the force on it (gravity's share and the
    /// wind, dyn) and its direction, degrees from down the lattice towards
    /// `+i`.
    pub fn followed_report(&mut self) -> Value {
        self.mark_follow_read();
        let sim = &self.sim;
        let Some(f) = &self.follow else {
            return obj(vec![("following", Value::Bool(false))]);
        };
        let p = sim.params();
        // The critical masses where the droplet is: the pane's φ on flat
        // glass, the glass's own slope there on curved glass.
        let (at_i, at_j) = f.at.unwrap_or((0, 0));
        let phi = sim.slope_deg_at(at_i, at_j);
        let s = phi.to_radians().sin();
        let at_phi = |m90: f32| if s > 1e-6 { m90 as f64 / s } else { f64::INFINITY };
        let (mcs, mcd) = if p.curve == crate::sim::Curve::Flat {
            (p.static_critical_mass_at() as f64, p.dynamic_critical_mass_at() as f64)
        } else {
            (at_phi(p.static_critical_mass), at_phi(p.dynamic_critical_mass))
        };
        let mut out = vec![
            ("following", Value::Bool(true)),
            ("mcs", n(mcs)),
            ("mcd", n(mcd)),
            ("left", Value::Bool(f.at.is_none())),
        ];
        if let Some((i, j)) = f.at {
            let force = sim.force_at(i, j);
            out.extend([
                ("phiDeg", n(phi)),
                ("forceDyn", n(force.magnitude)),
                ("forceDeg", n(force.angle_deg)),
                ("i", n(i as f64)),
                ("j", n(j as f64)),
                ("mass", n(sim.mass(i, j))),
                ("running", Value::Bool(sim.is_running(i, j))),
                ("velocity", n(sim.velocity(i, j))),
            ]);
            if let Some(d) = sim.droplets().find(|d| (d.i, d.j) == (i, j)) {
                out.push(("contactAngleDeg", n(d.contact_angle.to_degrees())));
            }
        }
        out.push(("moves", Value::List(f.moves.iter().map(move_report).collect())));
        obj(out)
    }
}

/// One row of a followed droplet's moves.
fn move_report(m: &MoveEvent) -> Value {
    let at = |(i, j): (usize, usize)| nums(&[i as f64, j as f64]);
    let mut chosen = Value::Null;
    let candidates = m
        .candidates
        .iter()
        .enumerate()
        .map(|(k, c)| match c {
            Some(c) => {
                if m.to == Some((c.i, c.j)) {
                    chosen = n(k as f64);
                }
                obj(vec![
                    ("i", n(c.i as f64)),
                    ("j", n(c.j as f64)),
                    ("d", n(c.d)),
                    ("wet", Value::Bool(c.wet)),
                ])
            }
            None => Value::Null,
        })
        .collect();
    obj(vec![
        ("from", at(m.from)),
        ("to", m.to.map_or(Value::Null, at)),
        ("massBefore", n(m.mass_before)),
        ("residual", n(m.residual)),
        ("moved", n(m.moved)),
        ("vBefore", n(m.v_before)),
        ("vAfter", n(m.v_after)),
        ("affinity", n(m.affinity)),
        ("waterAhead", Value::Bool(m.water_ahead)),
        ("candidates", Value::List(candidates)),
        ("chosen", chosen),
    ])
}

impl PlotData {
    /// As the page's plots read it: `{ ledger: { fed, onPane, drained,
    /// evaporated, time }, histogram: { edges, counts }, residual: { m, f,
    /// mPrime }, w1: { phi, k }, mcs: { phi, m }, angle }`.
    pub fn to_value(&self) -> Value {
        let l = &self.ledger;
        let lists = |rows: &[Vec<f64>]| Value::List(rows.iter().map(|r| nums(r)).collect());
        obj(vec![
            (
                "ledger",
                obj(vec![
                    ("fed", n(l.fed)),
                    ("onPane", n(l.on_pane)),
                    ("drained", n(l.drained)),
                    ("evaporated", n(l.evaporated)),
                    ("time", n(l.time)),
                ]),
            ),
            (
                "histogram",
                obj(vec![("edges", nums(&self.edges)), ("counts", nums(&self.counts))]),
            ),
            (
                "residual",
                obj(vec![
                    ("m", nums(&self.m)),
                    ("f", nums(&self.f)),
                    ("mPrime", lists(&self.m_prime)),
                ]),
            ),
            ("w1", obj(vec![("phi", nums(&self.phi)), ("k", lists(&self.w1))])),
            ("mcs", obj(vec![("phi", nums(&self.mcs_phi)), ("m", nums(&self.mcs))])),
            ("angle", n(self.angle)),
        ])
    }
}
