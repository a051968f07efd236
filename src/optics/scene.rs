//! Background textures (§3.1): the built-in street scene projected onto the
//! cuboid's six faces from its centre (the paper's step 1), and a test
//! pattern that shows at a glance which face a ray reached (Fig. 7).
//!
//! The scene is made here from simple geometry and procedural shading, no
//! downloaded art: a street running ahead from the window, buildings with
//! windows on both sides, trees and street lamps along the pavements, parked
//! cars, an overcast rainy sky (or a night sky with a city glow), and a wet
//! road that mirrors it all. Behind the pane is the room. Every ray is cast
//! from the cuboid's centre, so the faces hold exactly what the paper's
//! projection would.

use super::cuboid::{linear_to_srgb, srgb_to_linear};
use glam::{Vec2, Vec3};
use image::{Rgba, RgbaImage};

pub use super::test_pattern::TEST_COLOURS;

mod furniture;

/// Daylight or night.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TimeOfDay {
    Day,
    Night,
}

/// The built-in scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StreetScene {
    pub time: TimeOfDay,
    /// Height of the pane's centre above the street, cm (a first-floor
    /// window ≈ 400, a driver's eye ≈ 120).
    pub eye_height_cm: f32,
    pub seed: u64,
}

fn hash(seed: u64, a: i64, b: i64) -> f32 {
    crate::sim::hash01(seed, &[a as u64, b as u64])
}

fn noise(seed: u64, p: Vec2) -> f32 {
    let f = p.floor();
    let t = p - f;
    let t = t * t * (Vec2::splat(3.0) - 2.0 * t);
    let (x, y) = (f.x as i64, f.y as i64);
    let a = hash(seed, x, y);
    let b = hash(seed, x + 1, y);
    let c = hash(seed, x, y + 1);
    let d = hash(seed, x + 1, y + 1);
    let top = a + (b - a) * t.x;
    let bot = c + (d - c) * t.x;
    top + (bot - top) * t.y
}

fn fbm(seed: u64, p: Vec2, octaves: u32) -> f32 {
    let (mut s, mut a, mut q, mut norm) = (0.0, 0.5, p, 0.0);
    for o in 0..octaves {
        s += a * noise(seed.wrapping_add(o as u64), q);
        norm += a;
        a *= 0.5;
        q *= 2.03;
    }
    s / norm
}

fn rgb(r: u8, g: u8, b: u8) -> Vec3 {
    Vec3::new(srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b))
}

// The street, cm, origin at the pane's centre: the road runs along +z.
const ROAD_HALF: f32 = 420.0;
const FACADE_X: f32 = 720.0;
const STREET_START: f32 = 250.0;
const STREET_END: f32 = 9000.0;
const BLOCK: f32 = 1300.0;
const LAMP_X: f32 = 520.0;
const LAMP_EVERY: f32 = 2200.0;
const LAMP_H: f32 = 650.0;
const TREE_X: f32 = 600.0;
const TREE_EVERY: f32 = 1700.0;
const CAR_X: f32 = 300.0;

/// The nearest surface along a ray so far: `seen` is shaded only once it
/// is known to be the nearest (shading a facade, a crown or the wet road
/// costs several noise look-ups, the road a second ray).
struct Hit {
    t: f32,
    seen: Seen,
}

/// What a ray reached, not yet shaded.
enum Seen {
    Colour(Vec3),
    /// A facade: `facade`'s arguments.
    Facade {
        side: i64,
        k: i64,
        along: f32,
        y: f32,
        top: f32,
        base: Vec3,
    },
    /// A tree's crown at `p`, its centre at height `centre_y`.
    Crown {
        p: Vec3,
        centre_y: f32,
    },
    /// The wet road at `p`, reached along `d`.
    Ground {
        p: Vec3,
        d: Vec3,
    },
}

impl Hit {
    fn colour(t: f32, colour: Vec3) -> Hit {
        Hit {
            t,
            seen: Seen::Colour(colour),
        }
    }
}

impl StreetScene {
    pub fn new(time: TimeOfDay, eye_height_cm: f32) -> StreetScene {
        StreetScene {
            time,
            eye_height_cm,
            seed: 0x5EED_CAFE,
        }
    }

    fn night(&self) -> bool {
        self.time == TimeOfDay::Night
    }

    fn ground_y(&self) -> f32 {
        -self.eye_height_cm
    }

    /// Linear RGB seen from the cuboid's centre along `d` (unit).
    pub fn radiance(&self, d: Vec3) -> Vec3 {
        if d.z < 0.0 {
            return self.room(d);
        }
        self.outdoor(Vec3::ZERO, d, 0)
    }

    fn sky(&self, d: Vec3) -> Vec3 {
        let up = d.y.max(0.0);
        let az = Vec2::new(d.x, d.z) / (d.y.abs() + 0.25);
        let cloud = fbm(self.seed ^ 7, az * 1.6, 3);
        if self.night() {
            let base = rgb(10, 13, 24).lerp(rgb(3, 4, 9), up.powf(0.5));
            // Low clouds lit orange from below by the city.
            let glow = rgb(70, 42, 30) * (1.0 - up).powi(6);
            base + glow * (0.6 + 0.6 * cloud)
        } else {
            let horizon = rgb(196, 202, 208);
            let zenith = rgb(126, 136, 150);
            let c = horizon.lerp(zenith, up.powf(0.6));
            // Overcast: soft darker cloud masses.
            c * (0.82 + 0.3 * cloud)
        }
    }

    fn room(&self, d: Vec3) -> Vec3 {
        // A dim room behind the viewer: the back wall, floor and ceiling.
        let n = self.night();
        let wall = if n { rgb(58, 46, 36) } else { rgb(46, 44, 42) };
        let floor = if n { rgb(30, 22, 17) } else { rgb(24, 22, 21) };
        let ceiling = if n { rgb(80, 66, 50) } else { rgb(60, 60, 62) };
        let mut c = if d.y < -0.35 {
            floor
        } else if d.y > 0.45 {
            ceiling
        } else {
            wall
        };
        // A lamp on the back wall at night, a doorway's light by day.
        let lamp_dir = Vec3::new(-0.45, 0.25, -0.86).normalize();
        let k = d.dot(lamp_dir).max(0.0);
        c += if n {
            rgb(255, 200, 140) * k.powf(80.0) * 1.2 + rgb(60, 40, 20) * k.powf(6.0)
        } else {
            rgb(120, 120, 118) * k.powf(30.0)
        };
        c
    }

    /// The first surface along `o + t·d` outdoors, shaded; `depth` limits the
    /// wet road's reflection to one bounce.
    fn outdoor(&self, o: Vec3, d: Vec3, depth: u32) -> Vec3 {
        // The nearest of the facades, the street's end, the cars, the
        // trees and lamps and the road, in that order where two are as near.
        let consider = |best: &mut Option<Hit>, h: Option<Hit>| {
            if let Some(h) = h {
                if h.t > 1e-3 && best.as_ref().map_or(true, |b| h.t < b.t) {
                    *best = Some(h);
                }
            }
        };
        let mut best: Option<Hit> = None;
        consider(&mut best, self.hit_facades(o, d));
        let facade_t = best.as_ref().map(|h| h.t);
        consider(&mut best, self.hit_cars(o, d));
        consider(&mut best, self.hit_spheres(o, d));
        if depth == 0 {
            consider(&mut best, self.hit_ground(o, d));
        } else if d.y < 0.0 {
            // Reflections see the road as plain dark asphalt.
            let t = (self.ground_y() - o.y) / d.y;
            consider(&mut best, Some(Hit::colour(t, rgb(22, 23, 25))));
        }
        // The street's end is second in that order, and looked at last: its
        // skyline needs noise, and something nearer usually hides it.
        if d.z > 1e-6 {
            let t = (STREET_END - o.z) / d.z;
            let nearer = match &best {
                None => true,
                Some(b) => t < b.t || (t == b.t && facade_t != Some(b.t)),
            };
            if t > 1e-3 && nearer {
                if let Some(h) = self.hit_end(o, d) {
                    best = Some(h);
                }
            }
        }
        let t_hit = best.as_ref().map_or(f32::INFINITY, |h| h.t);
        let mut c = match best {
            Some(h) => {
                // Rain haze: far things fade into the sky's colour.
                let fog = 1.0 - (-h.t / 6000.0).exp();
                self.shade(h.seen).lerp(self.haze(), fog * 0.85)
            }
            None => self.sky(d),
        };
        c += self.lamp_glow(o, d, t_hit);
        c
    }

    /// The colour of what a ray reached.
    fn shade(&self, seen: Seen) -> Vec3 {
        match seen {
            Seen::Colour(c) => c,
            Seen::Facade {
                side,
                k,
                along,
                y,
                top,
                base,
            } => self.facade(side, k, along, y, top, base),
            Seen::Crown { p, centre_y } => {
                let n = fbm(self.seed ^ 51, Vec2::new(p.x + p.y, p.z - p.y) / 40.0, 3);
                let g = rgb(52, 78, 40).lerp(rgb(92, 120, 58), n);
                if self.night() {
                    g * 0.05
                } else {
                    g * (0.5 + 0.55 * ((p.y - centre_y) / 185.0 + 0.5).clamp(0.0, 1.0))
                }
            }
            Seen::Ground { p, d } => self.ground(p, d),
        }
    }

    fn haze(&self) -> Vec3 {
        if self.night() {
            rgb(24, 20, 22)
        } else {
            rgb(178, 184, 190)
        }
    }

    fn hit_ground(&self, o: Vec3, d: Vec3) -> Option<Hit> {
        if d.y >= -1e-5 {
            return None;
        }
        let t = (self.ground_y() - o.y) / d.y;
        Some(Hit {
            t,
            seen: Seen::Ground { p: o + t * d, d },
        })
    }

    /// The wet road at `p`, seen along `d`.
    fn ground(&self, p: Vec3, d: Vec3) -> Vec3 {
        let x = p.x.abs();
        let night = self.night();
        let grain = fbm(self.seed ^ 3, Vec2::new(p.x, p.z) / 60.0, 2);
        let (base, wetness) = if x < ROAD_HALF {
            let mut c = rgb(44, 45, 47) * (0.8 + 0.4 * grain);
            // Dashed centre line and solid edge lines.
            let dash = (p.z / 300.0).rem_euclid(1.0) < 0.5;
            if (x < 8.0 && dash) || (x > ROAD_HALF - 30.0 && x < ROAD_HALF - 18.0) {
                c = rgb(190, 188, 176);
            }
            (c, 0.55)
        } else {
            // Pavement with slab joints; the kerb.
            let joint = (p.z / 150.0).rem_euclid(1.0) < 0.04 || ((x - ROAD_HALF) / 150.0).rem_euclid(1.0) < 0.04;
            let mut c = rgb(110, 108, 104) * (0.85 + 0.3 * grain);
            if joint {
                c *= 0.7;
            }
            if x < ROAD_HALF + 18.0 {
                c = rgb(140, 138, 132);
            }
            (c, 0.35)
        };
        let lit = if night {
            base * 0.08 + self.lamp_light(p) * base * 2.0
        } else {
            base * 0.9
        };
        // Wet: a Fresnel-like mirror that grows towards grazing angles.
        let cos = (-d.y).clamp(0.0, 1.0);
        let mirror = wetness * (0.25 + 0.75 * (1.0 - cos).powi(4));
        let r = Vec3::new(d.x, -d.y, d.z);
        let ripple = (noise(self.seed ^ 9, Vec2::new(p.x, p.z) / 25.0) - 0.5) * 0.08;
        let refl = self.outdoor(p, (r + Vec3::new(ripple, 0.0, ripple)).normalize(), 1);
        lit.lerp(refl, mirror)
    }

    fn lamp_light(&self, p: Vec3) -> Vec3 {
        // Pools of warm light under the lamps.
        let k = (p.z / LAMP_EVERY).round();
        let mut sum = Vec3::ZERO;
        for side in [-1.0f32, 1.0] {
            for dk in [-1.0f32, 0.0, 1.0] {
                let lz = (k + dk) * LAMP_EVERY + if side > 0.0 { LAMP_EVERY * 0.5 } else { 0.0 };
                let dx = p.x - side * (LAMP_X - 60.0);
                let dz = p.z - lz;
                let d2 = dx * dx + dz * dz + LAMP_H * LAMP_H;
                sum += rgb(255, 190, 120) * 0.6 * (LAMP_H * LAMP_H / d2).powi(3);
            }
        }
        sum
    }

    fn building(&self, side: i64, k: i64) -> (f32, Vec3, bool) {
        let h = 700.0 + 1900.0 * hash(self.seed, side * 7 + 1, k);
        let palette = [
            rgb(130, 84, 66),
            rgb(150, 142, 128),
            rgb(104, 100, 96),
            rgb(170, 160, 140),
            rgb(92, 70, 62),
            rgb(120, 124, 128),
        ];
        let c = palette[(hash(self.seed, side * 13 + 5, k) * palette.len() as f32) as usize % palette.len()];
        let gap = hash(self.seed, side * 17 + 3, k) < 0.25;
        (h, c, gap)
    }

    fn facade(&self, side: i64, k: i64, along: f32, y: f32, h: f32, base: Vec3) -> Vec3 {
        // Windows: 130 × 160 cm on a 320 × 330 cm grid, from 150 cm up.
        let night = self.night();
        let u = along.rem_euclid(320.0);
        let v = (y - self.ground_y() - 150.0).rem_euclid(330.0);
        let col = (along / 320.0).floor() as i64;
        let row = ((y - self.ground_y() - 150.0) / 330.0).floor() as i64;
        let in_window = (95.0..225.0).contains(&u) && (80.0..240.0).contains(&v) && row >= 0 && y < h - 120.0;
        if in_window {
            let r = hash(self.seed ^ 99, side * 100_000 + col, k * 1000 + row);
            if night {
                if r < 0.42 {
                    let warm = rgb(255, 196, 120).lerp(rgb(200, 220, 255), hash(self.seed ^ 5, col, row));
                    return warm * (0.55 + 0.45 * r / 0.42);
                }
                return rgb(8, 9, 12);
            }
            // Glass reflecting the grey sky, a few with lights on.
            let glass = rgb(70, 80, 92) * (0.8 + 0.4 * r);
            return if r < 0.08 { rgb(200, 180, 140) } else { glass };
        }
        let frame = (85.0..235.0).contains(&u) && (70.0..250.0).contains(&v) && row >= 0 && y < h - 110.0;
        let grime = fbm(self.seed ^ 11, Vec2::new(along, y) / 90.0, 2);
        let mut c = base * (0.8 + 0.35 * grime);
        if frame {
            c = rgb(200, 198, 192) * 0.7;
        }
        // A cornice at the top.
        if y > h - 40.0 {
            c *= 0.7;
        }
        if night {
            c * 0.06
                + c * 0.5 * self.lamp_light(Vec3::new(side as f32 * FACADE_X, y.min(self.ground_y() + 300.0), along))
        } else {
            c * 0.85
        }
    }

    fn hit_facades(&self, o: Vec3, d: Vec3) -> Option<Hit> {
        if d.x.abs() < 1e-6 {
            return None;
        }
        let side = d.x.signum();
        let t = (side * FACADE_X - o.x) / d.x;
        if t <= 0.0 {
            return None;
        }
        let p = o + t * d;
        if p.z < STREET_START || p.z > STREET_END || p.y < self.ground_y() {
            return None;
        }
        let s = side as i64;
        let k = ((p.z - STREET_START) / BLOCK).floor() as i64;
        let (h, base, gap) = self.building(s, k);
        let top = self.ground_y() + h;
        if p.y > top {
            return None;
        }
        let along = p.z - STREET_START - k as f32 * BLOCK;
        if gap && along > BLOCK - 350.0 {
            // An alley between buildings: shadowed depth.
            let c = if self.night() { rgb(4, 4, 6) } else { rgb(40, 40, 42) };
            return Some(Hit::colour(t, c));
        }
        Some(Hit {
            t,
            seen: Seen::Facade {
                side: s,
                k,
                along,
                y: p.y,
                top,
                base,
            },
        })
    }

    fn hit_end(&self, o: Vec3, d: Vec3) -> Option<Hit> {
        if d.z <= 1e-6 {
            return None;
        }
        let t = (STREET_END - o.z) / d.z;
        let p = o + t * d;
        // A hazy skyline across the street's end.
        let h = 1200.0
            + 2200.0 * fbm(self.seed ^ 21, Vec2::new(p.x / 900.0, 0.0), 2)
            + 600.0 * ((p.x / 700.0).floor().sin() * 0.5 + 0.5);
        if p.y > self.ground_y() + h || p.y < self.ground_y() {
            return None;
        }
        let c = if self.night() {
            let lit = hash(
                self.seed ^ 31,
                (p.x / 180.0).floor() as i64,
                (p.y / 220.0).floor() as i64,
            ) < 0.25;
            if lit {
                rgb(150, 120, 80)
            } else {
                rgb(12, 12, 16)
            }
        } else {
            rgb(120, 126, 134)
        };
        Some(Hit::colour(t, c))
    }

    /// Halos around the lamps at night (light scattered by the rain).
    fn lamp_glow(&self, o: Vec3, d: Vec3, t_max: f32) -> Vec3 {
        if !self.night() {
            return Vec3::ZERO;
        }
        let mut sum = Vec3::ZERO;
        for side in [-1.0f32, 1.0] {
            let off = if side > 0.0 { LAMP_EVERY * 0.5 } else { 0.0 };
            for k in 0..5 {
                let lz = k as f32 * LAMP_EVERY + off;
                if lz < STREET_START {
                    continue;
                }
                let c = Vec3::new(side * (LAMP_X - 60.0), self.ground_y() + LAMP_H, lz);
                let oc = c - o;
                let t = oc.dot(d);
                if t <= 0.0 || t > t_max + 50.0 {
                    continue;
                }
                let miss = (oc - t * d).length() / t; // angular distance
                sum += rgb(255, 180, 110) * (0.5 * (-miss * 60.0).exp() + 0.08 * (-miss * 12.0).exp());
            }
        }
        sum
    }

    /// The scene as a 360° panorama `width × width/2` (equirectangular, as
    /// `optics::backgrounds` reads one): what a visitor's own would be.
    pub fn equirect(&self, width: u32) -> RgbaImage {
        let (w, h) = (width.max(2), (width / 2).max(1));
        RgbaImage::from_fn(w, h, |x, y| {
            let lon = ((x as f32 + 0.5) / w as f32 - 0.5) * std::f32::consts::TAU;
            let lat = (0.5 - (y as f32 + 0.5) / h as f32) * std::f32::consts::PI;
            let d = Vec3::new(lat.cos() * lon.sin(), lat.sin(), lat.cos() * lon.cos());
            let c = self
                .radiance(d)
                .to_array()
                .map(|v| (linear_to_srgb(v) * 255.0 + 0.5) as u8);
            Rgba([c[0], c[1], c[2], 255])
        })
    }
}
