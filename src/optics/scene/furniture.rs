//! The street's furniture: parked cars along both kerbs, trees and street
//! lamps along the pavements, each a box, a sphere or a post (a vertical
//! cylinder) a ray is tested against.

use super::rgb;
use super::{hash, Hit, Seen, StreetScene, CAR_X, LAMP_EVERY, LAMP_H, LAMP_X, STREET_START, TREE_EVERY, TREE_X};
use glam::Vec3;

impl StreetScene {
    pub(super) fn hit_cars(&self, o: Vec3, d: Vec3) -> Option<Hit> {
        // Parked cars along both kerbs: boxes 180 wide, 440 long, 145 high.
        let mut best: Option<Hit> = None;
        for side in [-1.0f32, 1.0] {
            let x0 = side * CAR_X;
            let x1 = side * (CAR_X + 180.0);
            let slot = 700.0;
            // Candidates: the slots the ray passes over between x0 and x1.
            for xp in [x0, x1] {
                if d.x.abs() < 1e-6 {
                    continue;
                }
                let t = (xp - o.x) / d.x;
                if t <= 0.0 {
                    continue;
                }
                let p = o + t * d;
                let k = (p.z / slot).floor();
                if k < 1.0 || hash(self.seed ^ 41, side as i64, k as i64) < 0.35 {
                    continue;
                }
                let z0 = k * slot + 120.0;
                if p.z < z0 || p.z > z0 + 440.0 {
                    continue;
                }
                let y = p.y - self.ground_y();
                if !(15.0..145.0).contains(&y) {
                    continue;
                }
                let palette = [
                    rgb(160, 20, 24),
                    rgb(30, 50, 110),
                    rgb(200, 200, 204),
                    rgb(30, 30, 32),
                    rgb(90, 96, 100),
                    rgb(170, 140, 60),
                ];
                let c = palette[(hash(self.seed ^ 43, side as i64, k as i64) * 6.0) as usize % 6];
                let window = y > 90.0 && (p.z - z0) > 90.0 && (p.z - z0) < 340.0;
                let mut col = if window { rgb(40, 46, 54) } else { c * 0.8 };
                if self.night() {
                    col *= 0.1;
                    // Tail lights at the back, head lights at the front.
                    if (55.0..80.0).contains(&y) && (p.z - z0) < 25.0 {
                        col = rgb(255, 40, 30);
                    }
                }
                if best.as_ref().map_or(true, |b| t < b.t) {
                    best = Some(Hit::colour(t, col));
                }
            }
        }
        best
    }

    pub(super) fn hit_spheres(&self, o: Vec3, d: Vec3) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        let mut test = |c: Vec3, r: f32, seen: &dyn Fn(Vec3) -> Seen| {
            let oc = o - c;
            let b = oc.dot(d);
            let q = oc.dot(oc) - r * r;
            let disc = b * b - q;
            if disc < 0.0 {
                return;
            }
            let t = -b - disc.sqrt();
            if t > 1e-3 && best.as_ref().map_or(true, |h| t < h.t) {
                let p = o + t * d;
                best = Some(Hit { t, seen: seen(p) });
            }
        };
        let night = self.night();
        let ground = self.ground_y();
        let post = |cx: f32, cz: f32, r: f32, top: f32, colour: Vec3, best: &mut Option<Hit>| {
            hit_post(o, d, ground, Post { cx, cz, r, top, colour }, best)
        };
        let mut posts: Option<Hit> = None;
        for side in [-1.0f32, 1.0] {
            if d.x.abs() < 1e-6 {
                continue;
            }
            // Trees: crowns of 230 cm radius at 480 cm, near where the ray crosses x = ±TREE_X.
            let t = (side * TREE_X - o.x) / d.x;
            if t > 0.0 {
                let z = o.z + t * d.z;
                let k = (z / TREE_EVERY).round();
                for dk in [-1.0f32, 0.0, 1.0] {
                    let kz = k + dk;
                    if kz < 1.0 {
                        continue;
                    }
                    let c = Vec3::new(side * TREE_X, self.ground_y() + 470.0, kz * TREE_EVERY + 400.0 * side);
                    test(c, 185.0, &|p: Vec3| Seen::Crown { p, centre_y: c.y });
                    let trunk = if night { rgb(4, 3, 2) } else { rgb(58, 44, 34) };
                    post(
                        side * TREE_X,
                        kz * TREE_EVERY + 400.0 * side,
                        22.0,
                        ground + 330.0,
                        trunk,
                        &mut posts,
                    );
                }
            }
            // Lamps.
            let t = (side * (LAMP_X - 60.0) - o.x) / d.x;
            if t > 0.0 {
                let z = o.z + t * d.z;
                let off = if side > 0.0 { LAMP_EVERY * 0.5 } else { 0.0 };
                let k = ((z - off) / LAMP_EVERY).round();
                for dk in [-1.0f32, 0.0, 1.0] {
                    let lz = (k + dk) * LAMP_EVERY + off;
                    if lz < STREET_START {
                        continue;
                    }
                    let pole = if night { rgb(6, 6, 7) } else { rgb(60, 64, 66) };
                    post(side * LAMP_X, lz, 9.0, ground + LAMP_H + 20.0, pole, &mut posts);
                    let c = Vec3::new(side * (LAMP_X - 60.0), self.ground_y() + LAMP_H, lz);
                    test(c, 28.0, &|_| {
                        Seen::Colour(if night { rgb(255, 236, 200) } else { rgb(210, 210, 200) })
                    });
                }
            }
        }
        match (best, posts) {
            (Some(a), Some(b)) => Some(if a.t < b.t { a } else { b }),
            (a, b) => a.or(b),
        }
    }
}

/// A vertical post (a trunk, a lamp pole): a cylinder of radius `r` about
/// (`cx`, `cz`), from the ground up to `top`.
struct Post {
    cx: f32,
    cz: f32,
    r: f32,
    top: f32,
    colour: Vec3,
}

/// The ray `o + t·d` against `post`, kept in `best` where nearer.
fn hit_post(o: Vec3, d: Vec3, ground: f32, post: Post, best: &mut Option<Hit>) {
    let Post { cx, cz, r, top, colour } = post;
    let (ox, oz) = (o.x - cx, o.z - cz);
    let a = d.x * d.x + d.z * d.z;
    if a < 1e-9 {
        return;
    }
    let b = ox * d.x + oz * d.z;
    let q = ox * ox + oz * oz - r * r;
    let disc = b * b - a * q;
    if disc < 0.0 {
        return;
    }
    let t = (-b - disc.sqrt()) / a;
    let y = o.y + t * d.y;
    if t > 1e-3 && y > ground && y < top && best.as_ref().map_or(true, |h| t < h.t) {
        // Lit from one side, so the posts read as round.
        let nx = (ox + t * d.x) / r;
        *best = Some(Hit::colour(t, colour * (0.6 + 0.4 * nx.abs())));
    }
}
