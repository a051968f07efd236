//! Water finer than the lattice, beyond the paper, as mass per lattice
//! point (g), with its own ledger:
//!
//! - **fog** on the inside surface S1: condensed from the room's air while
//!   the humidity (how far the room's dew point lies above the glass's
//!   temperature, 0..=1) is above nothing, evaporating back when it is 0;
//!   wiped by a finger, which takes some of it and pushes the rest to the
//!   edges of its trail;
//! - **mist** on the outside surface S2: the spray of raindrops too small
//!   for a lattice point of their own, landing at a rate set by the rain
//!   and `Params::mist`, thinned by evaporation, and taken up by every
//!   droplet that lands or runs over it (so streams leave clean trails).
//!
//! Both are visited a slice of rows per sub-step, the time step scaled to
//! match (they change over seconds), so their cost per step is a fraction
//! of the lattice.

/// Rows visited per sub-step: every row once in this many sub-steps.
pub const FILM_SLICES: usize = 20;
/// Fog at which the glass is fully fogged to the eye, g/cm² (about a 3 µm
/// film as droplets of tens of µm; `optics::film` turns mass into cover).
pub const FOG_FULL_G_PER_CM2: f64 = 3.0e-4;
/// Seconds for humidity 1 to condense `FOG_FULL_G_PER_CM2`.
pub const FOG_GROWTH_S: f64 = 12.0;
/// Most fog a point holds, in `FOG_FULL_G_PER_CM2`: past it the film's
/// droplets would merge and run (not modelled here), and condensation stops.
pub const FOG_MOST: f64 = 8.0;
/// Seconds for dry air (humidity 0) to take the fog away (to 1/e).
pub const FOG_DRYING_S: f64 = 20.0;
/// Fog a point holds before it beads up into a droplet of its own (which
/// then lives on the inner surface's lattice, `Simulation::inside`), in
/// `FOG_FULL_G_PER_CM2`: twice what condensation alone leaves, so only the
/// ridges a finger pushes up bead.
pub const FOG_BEADS: f64 = 2.0 * FOG_MOST;
/// Share of the fog a finger takes with it; the rest is pushed aside.
pub const FINGER_TAKES: f64 = 0.3;
/// Mist at which the glass looks fully misted, g/cm².
pub const MIST_FULL_G_PER_CM2: f64 = 2.0e-3;
/// Share of the rain's mass that arrives as spray finer than a lattice
/// point, at `Params::mist` = 1.
pub const MIST_SHARE: f64 = 0.02;
/// Seconds mist lasts (to 1/e) at the weather preset's evaporation rate;
/// shorter when evaporation is faster, for ever when it is off.
pub const MIST_LIFE_S: f64 = 60.0;
const MIST_LIFE_AT_RATE: f64 = 5.0e-4;

/// The fog and mist over the lattice, and their ledger (g).
#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    width: usize,
    height: usize,
    pub(crate) fog: Vec<f32>,
    pub(crate) mist: Vec<f32>,
    /// Per point, a factor 0.75..1.25 on condensation: the inside of a pane
    /// is not evenly clean, so fog forms in a fine mottle.
    nucleation: Vec<f32>,
    pub(crate) cursor: usize,
    pub(crate) condensed: f64,
    pub(crate) fog_evaporated: f64,
    pub(crate) fingered: f64,
    pub(crate) beaded: f64,
    pub(crate) mist_landed: f64,
    pub(crate) mist_evaporated: f64,
    pub(crate) mist_taken: f64,
}

/// Adds `new − old` of one point to a running total, exactly as the f32
/// values differ (so the ledger matches the field's sum to rounding).
fn delta(old: f32, new: f32) -> f64 {
    new as f64 - old as f64
}

/// What a film step is given: the sub-step `h` (s), the humidity inside
/// (0..1), the mist landing (g/s per point), the model's evaporation rate
/// (`Params::evaporation_rate`) and the lattice's pitch (cm).
#[derive(Clone, Copy, Debug)]
pub(crate) struct FilmWeather {
    pub h: f64,
    pub humidity: f64,
    pub mist_rate: f64,
    pub evaporation_rate: f64,
    pub pitch_cm: f64,
}

impl Film {
    pub(crate) fn new(width: usize, height: usize, seed: u64) -> Film {
        let mut rng = super::Rng::new(seed ^ 0x5EED_F06F_1A11);
        let n = width * height;
        Film {
            width,
            height,
            fog: vec![0.0; n],
            mist: vec![0.0; n],
            nucleation: (0..n).map(|_| (0.75 + 0.5 * rng.next_f64()) as f32).collect(),
            cursor: 0,
            condensed: 0.0,
            fog_evaporated: 0.0,
            fingered: 0.0,
            beaded: 0.0,
            mist_landed: 0.0,
            mist_evaporated: 0.0,
            mist_taken: 0.0,
        }
    }

    /// One sub-step of `h` s: a slice of rows, each advanced by
    /// `h · FILM_SLICES`. `mist_rate` is the mist landing, g/s per point;
    /// `evaporation_rate` the model's (`Params::evaporation_rate`). Mist
    /// landing where the lattice holds water (`lattice`, g per point) joins
    /// it: those points and grams go into `joined`; piles that bead up
    /// (past `FOG_BEADS`) into `beads`.
    pub(crate) fn step(
        &mut self,
        weather: FilmWeather,
        lattice: &[f64],
        joined: &mut Vec<(usize, f64)>,
        beads: &mut Vec<(usize, f64)>,
    ) {
        let FilmWeather {
            h,
            humidity,
            mist_rate,
            evaporation_rate,
            pitch_cm,
        } = weather;
        let dt = h * FILM_SLICES as f64;
        let area = pitch_cm * pitch_cm;
        let full = FOG_FULL_G_PER_CM2 * area;
        let grow = humidity * full / FOG_GROWTH_S * dt;
        let dry = (-dt / FOG_DRYING_S).exp();
        let mist_keep = if evaporation_rate > 0.0 {
            (-dt * evaporation_rate / (MIST_LIFE_AT_RATE * MIST_LIFE_S)).exp()
        } else {
            1.0
        };
        let land = mist_rate * dt;
        let rows = self.height.div_ceil(FILM_SLICES).max(1);
        for _ in 0..rows {
            let j = self.cursor;
            self.cursor = (self.cursor + 1) % self.height;
            for k in j * self.width..(j + 1) * self.width {
                let f = self.fog[k];
                if f as f64 > FOG_BEADS * full {
                    // A pile left where a finger stopped beads up.
                    self.fog[k] = 0.0;
                    self.beaded += f as f64;
                    beads.push((k, f as f64));
                } else if humidity > 0.0 {
                    let room = (FOG_MOST * full - f as f64).max(0.0);
                    let g = (grow * self.nucleation[k] as f64).min(room);
                    let nf = (f as f64 + g) as f32;
                    self.condensed += delta(f, nf);
                    self.fog[k] = nf;
                } else if f > 0.0 {
                    let nf = if (f as f64) < 1e-4 * full {
                        0.0
                    } else {
                        (f as f64 * dry) as f32
                    };
                    self.fog_evaporated += delta(nf, f);
                    self.fog[k] = nf;
                }
                let m = self.mist[k];
                if lattice[k] > 0.0 {
                    if m > 0.0 || land > 0.0 {
                        let all = m as f64 + land;
                        self.mist_landed += land;
                        self.mist_taken += all;
                        self.mist[k] = 0.0;
                        joined.push((k, all));
                    }
                } else if m > 0.0 || land > 0.0 {
                    let kept = (m as f64 * mist_keep) as f32;
                    self.mist_evaporated += delta(kept, m);
                    let nm = (kept as f64 + land) as f32;
                    self.mist_landed += delta(kept, nm);
                    self.mist[k] = nm;
                }
            }
        }
    }

    /// The mist within `radius` points of `(i, j)`, taken up by water there
    /// (a droplet landing or running over it), g.
    pub(crate) fn take_mist(&mut self, i: usize, j: usize, radius: f64) -> f64 {
        let r = radius.max(0.5);
        let ri = r.ceil() as i64;
        let mut taken = 0.0;
        for dj in -ri..=ri {
            let y = j as i64 + dj;
            if y < 0 || y >= self.height as i64 {
                continue;
            }
            for di in -ri..=ri {
                let x = i as i64 + di;
                if x < 0 || x >= self.width as i64 || ((di * di + dj * dj) as f64) > r * r {
                    continue;
                }
                let k = y as usize * self.width + x as usize;
                taken += self.mist[k] as f64;
                self.mist[k] = 0.0;
            }
        }
        self.mist_taken += taken;
        taken
    }

    /// The mist at point `k`, taken (by a wiper's rubber), g.
    pub(crate) fn take_mist_point(&mut self, k: usize) -> f64 {
        let m = self.mist[k] as f64;
        self.mist[k] = 0.0;
        self.mist_taken += m;
        m
    }

    /// A finger of `radius` (lattice points) wiping the fog from `(x0, y0)`
    /// to `(x1, y1)` (lattice units): at each stamp along the way, the fog
    /// under the finger is cleared, `FINGER_TAKES` of it to the finger and
    /// the rest laid evenly on the ring just outside it, where it piles up
    /// as the edges of the trail.
    /// Returns where fog beaded up (past `FOG_BEADS`) and how many grams,
    /// taken from the fog: droplets on S1 now.
    pub(crate) fn wipe(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, radius: f64, pitch_cm: f64) -> Vec<(usize, f64)> {
        let full = FOG_FULL_G_PER_CM2 * pitch_cm * pitch_cm;
        self.push(x0, y0, x1, y1, radius, FOG_MOST * full);
        let bead = (FOG_BEADS * full) as f32;
        let reach = radius.max(0.5) + 3.0;
        // What the finger still carries ahead of it (the ring at the way's
        // end) stays with it until it stops.
        let carried = (radius.max(0.5) + 1.5).powi(2);
        let (i0, i1) = (
            (x0.min(x1) - reach).max(0.0) as usize,
            (x0.max(x1) + reach).max(0.0) as usize,
        );
        let (j0, j1) = (
            (y0.min(y1) - reach).max(0.0) as usize,
            (y0.max(y1) + reach).max(0.0) as usize,
        );
        // Water a finger pushed together runs together: the beaded points
        // within a finger's width of each other gather into one droplet at
        // their centre of mass.
        let cell = (2.0 * radius).max(1.0);
        let mut gathered: Vec<((i64, i64), f64, f64, f64)> = Vec::new();
        for j in j0..=j1.min(self.height - 1) {
            for i in i0..=i1.min(self.width - 1) {
                let k = j * self.width + i;
                let at_end = (i as f64 - x1).powi(2) + (j as f64 - y1).powi(2) <= carried;
                if self.fog[k] > bead && !at_end {
                    let m = self.fog[k] as f64;
                    self.fog[k] = 0.0;
                    self.beaded += m;
                    let key = ((i as f64 / cell) as i64, (j as f64 / cell) as i64);
                    match gathered.iter_mut().find(|g| g.0 == key) {
                        Some(g) => {
                            g.1 += m;
                            g.2 += m * i as f64;
                            g.3 += m * j as f64;
                        }
                        None => gathered.push((key, m, m * i as f64, m * j as f64)),
                    }
                }
            }
        }
        gathered
            .into_iter()
            .map(|(_, m, mi, mj)| {
                let (i, j) = ((mi / m).round() as usize, (mj / m).round() as usize);
                (j.min(self.height - 1) * self.width + i.min(self.width - 1), m)
            })
            .collect()
    }

    /// The finger's stamps along the way: under it the fog is cleared; of
    /// the fresh fog (what the newly covered strip held, at most `FOG_MOST`
    /// a point) it takes
    /// `FINGER_TAKES`, and the rest, with any water it already carries, goes
    /// to the ring just outside it, weighted to the front as a squeegee's
    /// bead is (cos² of the angle from the way it goes, a little to the
    /// sides, none behind).
    fn push(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, radius: f64, most: f64) {
        let r = radius.max(0.5);
        let len = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt();
        let stamps = (len / (0.25 * r)).ceil().max(1.0) as usize;
        let ring = r + 1.5;
        let ri = ring.ceil() as i64;
        let way = if len > 0.0 {
            ((x1 - x0) / len, (y1 - y0) / len)
        } else {
            (0.0, 0.0)
        };
        let mut under = Vec::new();
        let mut edge: Vec<(usize, f64)> = Vec::new();
        for s in 0..=stamps {
            let t = s as f64 / stamps as f64;
            let (cx, cy) = (x0 + t * (x1 - x0), y0 + t * (y1 - y0));
            under.clear();
            edge.clear();
            let (ci, cj) = (cx.round() as i64, cy.round() as i64);
            for y in cj - ri..=cj + ri {
                if y < 0 || y >= self.height as i64 {
                    continue;
                }
                for x in ci - ri..=ci + ri {
                    if x < 0 || x >= self.width as i64 {
                        continue;
                    }
                    let (dx, dy) = (x as f64 - cx, y as f64 - cy);
                    let d2 = dx * dx + dy * dy;
                    let k = y as usize * self.width + x as usize;
                    if d2 <= r * r {
                        under.push(k);
                    } else if d2 <= ring * ring {
                        let c = (dx * way.0 + dy * way.1) / d2.sqrt();
                        let w = if len > 0.0 { c.max(0.0).powi(2) + 0.15 } else { 1.0 };
                        if c >= -0.25 || len == 0.0 {
                            edge.push((k, w));
                        }
                    }
                }
            }
            let mut cleared = 0.0f64;
            for &k in &under {
                cleared += self.fog[k] as f64;
                self.fog[k] = 0.0;
            }
            // The fresh fog is what the newly covered strip held (the whole
            // disc at the first stamp); the rest is water already carried.
            let strip = if s == 0 {
                std::f64::consts::PI * r * r
            } else {
                2.0 * r * len / stamps as f64
            };
            let fresh = cleared.min(most * strip);
            if cleared <= 0.0 {
                continue;
            }
            let weights: f64 = edge.iter().map(|e| e.1).sum();
            if weights <= 0.0 {
                self.fingered += cleared;
                continue;
            }
            let push = cleared - FINGER_TAKES * fresh;
            let mut pushed = 0.0;
            for &(k, w) in &edge {
                let old = self.fog[k];
                let new = (old as f64 + push * w / weights) as f32;
                pushed += delta(old, new);
                self.fog[k] = new;
            }
            self.fingered += cleared - pushed;
        }
    }

    /// Fog on the glass now, g.
    pub fn fog_mass(&self) -> f64 {
        self.fog.iter().map(|&m| m as f64).sum()
    }

    /// Mist on the glass now, g.
    pub fn mist_mass(&self) -> f64 {
        self.mist.iter().map(|&m| m as f64).sum()
    }

    /// Fog condensed from the room so far, g.
    pub fn condensed(&self) -> f64 {
        self.condensed
    }

    /// Fog evaporated back into the room, g.
    pub fn fog_evaporated(&self) -> f64 {
        self.fog_evaporated
    }

    /// Fog that beaded up into droplets on S1 (`Simulation::inside`), g.
    pub fn beaded(&self) -> f64 {
        self.beaded
    }

    /// Fog a finger took with it, g.
    pub fn fingered(&self) -> f64 {
        self.fingered
    }

    /// Mist landed, evaporated, and taken up by the lattice's water, g.
    pub fn mist_landed(&self) -> f64 {
        self.mist_landed
    }
    pub fn mist_evaporated(&self) -> f64 {
        self.mist_evaporated
    }
    pub fn mist_taken(&self) -> f64 {
        self.mist_taken
    }

    /// Fog at point `(i, j)`, g.
    pub fn fog(&self, i: usize, j: usize) -> f32 {
        self.fog[j * self.width + i]
    }

    /// Mist at point `(i, j)`, g.
    pub fn mist(&self, i: usize, j: usize) -> f32 {
        self.mist[j * self.width + i]
    }

    pub fn fog_field(&self) -> &[f32] {
        &self.fog
    }

    pub fn mist_field(&self) -> &[f32] {
        &self.mist
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }
}
