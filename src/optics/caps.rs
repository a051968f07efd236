//! Droplets as spherical caps on the outer surface S2 (eq. 9–10), from the
//! simulation's per-point mass, radius and contact angle (eq. 11).
//!
//! Droplets sit at lattice points; a fixed per-point offset (up to 0.3 of the
//! pitch each way, drawn from a hash of the simulation's seed and the point)
//! hides the grid. The simulation itself stays on the lattice.

use crate::sim::Simulation;

/// One cap, in pane coordinates (cm from the pane's top-left, `a` across, `b`
/// down the slope), heights along the outward normal from S2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cap {
    /// Where the sphere's axis meets S2.
    pub a: f32,
    pub b: f32,
    /// Sphere radius `r` (eq. 11).
    pub r: f32,
    /// Height of the sphere's centre above S2: `−r cos θ` (eq. 10 cuts the
    /// sphere at `z0 + r cos θ`, which is S2).
    pub z0: f32,
    /// Footprint radius on S2: `r sin θ`.
    pub foot: f32,
}

impl Cap {
    pub fn new(a: f32, b: f32, r: f32, contact_angle: f32) -> Cap {
        Cap {
            a,
            b,
            r,
            z0: -r * contact_angle.cos(),
            foot: r * contact_angle.sin(),
        }
    }

    /// The cap's numbers as bits: equal bits, the same cap.
    pub fn bits(&self) -> [u32; 5] {
        [self.a, self.b, self.r, self.z0, self.foot].map(f32::to_bits)
    }

    /// Radius of the cap's shadow on S2 (wider than the footprint when θ > 90°).
    pub fn extent(&self) -> f32 {
        if self.z0 > 0.0 {
            self.r
        } else {
            self.foot
        }
    }

    /// Whether `(a, b)` lies on its footprint.
    pub fn covers(&self, a: f32, b: f32) -> bool {
        (a - self.a).powi(2) + (b - self.b).powi(2) <= self.foot * self.foot
    }

    /// Height of the cap's surface above S2 at `(a, b)`, if the point is on
    /// its footprint.
    pub fn height_at(&self, a: f32, b: f32) -> Option<f32> {
        let d2 = (a - self.a).powi(2) + (b - self.b).powi(2);
        (d2 <= self.foot * self.foot).then(|| self.z0 + (self.r * self.r - d2).max(0.0).sqrt())
    }
}

fn hash01(seed: u64, i: u64, j: u64, k: u64) -> f32 {
    crate::sim::hash01(seed, &[i, j, k])
}

/// Largest offset of a droplet from its lattice point, in pitches.
pub const JITTER: f32 = 0.3;

/// The fixed offset (in pitches) of lattice point `(i, j)`.
pub fn jitter(seed: u64, i: usize, j: usize) -> (f32, f32) {
    let dx = (hash01(seed, i as u64, j as u64, 1) * 2.0 - 1.0) * JITTER;
    let dy = (hash01(seed, i as u64, j as u64, 2) * 2.0 - 1.0) * JITTER;
    (dx, dy)
}

/// One cap per wet point.
pub fn caps_from_sim(sim: &Simulation) -> Vec<Cap> {
    let pitch = sim.params().pitch_cm;
    let seed = sim.seed();
    sim.droplets().filter_map(|d| cap_of(&d, seed, pitch)).collect()
}

/// The cap of one droplet (None for too little water to have one) of a
/// simulation of `seed` and lattice pitch `pitch` (cm).
pub fn cap_of(d: &crate::sim::Droplet, seed: u64, pitch: f32) -> Option<Cap> {
    (d.radius > 0.0).then(|| {
        let (dx, dy) = jitter(seed, d.i, d.j);
        let a = (d.i as f32 + 0.5 + dx) * pitch;
        let b = (d.j as f32 + 0.5 + dy) * pitch;
        Cap::new(a, b, d.radius, d.contact_angle)
    })
}

/// A uniform grid over the pane for exact union queries: which cap's
/// surface is highest at a point (the union of overlapping caps, §2.3).
pub struct CapGrid {
    caps: Vec<Cap>,
    /// Whether any cap is past 90° (its sphere overhangs its footprint):
    /// else `standing_or_over` has no overhang to look for.
    overhangs: bool,
    cell: f32,
    cols: usize,
    rows: usize,
    start: Vec<u32>,
    items: Vec<u32>,
}

impl CapGrid {
    pub fn new(caps: Vec<Cap>, width_cm: f32, height_cm: f32) -> CapGrid {
        let max_extent = caps.iter().map(|c| c.extent()).fold(0.05f32, f32::max);
        let cell = max_extent.max(0.05);
        let cols = ((width_cm / cell).ceil() as usize).clamp(1, 4096);
        let rows = ((height_cm / cell).ceil() as usize).clamp(1, 4096);
        let cell_of = |a: f32, b: f32| {
            let c = ((a / cell).floor() as i64).clamp(0, cols as i64 - 1) as usize;
            let r = ((b / cell).floor() as i64).clamp(0, rows as i64 - 1) as usize;
            r * cols + c
        };
        // Counting sort of caps by cell (each cap in the cell of its centre;
        // queries look at the 3×3 neighbourhood, enough since extent <= cell).
        let mut count = vec![0u32; cols * rows + 1];
        for c in &caps {
            count[cell_of(c.a, c.b) + 1] += 1;
        }
        for k in 1..count.len() {
            count[k] += count[k - 1];
        }
        let start = count.clone();
        let mut fill = count;
        let mut items = vec![0u32; caps.len()];
        for (n, c) in caps.iter().enumerate() {
            let k = cell_of(c.a, c.b);
            items[fill[k] as usize] = n as u32;
            fill[k] += 1;
        }
        CapGrid {
            overhangs: caps.iter().any(|c| c.z0 > 0.0),
            caps,
            cell,
            cols,
            rows,
            start,
            items,
        }
    }

    pub fn caps(&self) -> &[Cap] {
        &self.caps
    }

    /// Calls `f` with each cap whose centre lies in the cells within `k` of
    /// the one holding `(a, b)`, row by row.
    #[inline]
    fn around<'g>(&'g self, a: f32, b: f32, k: i64, mut f: impl FnMut(&'g Cap)) {
        let c = (a / self.cell).floor() as i64;
        let r = (b / self.cell).floor() as i64;
        for rr in (r - k).max(0)..=(r + k).min(self.rows as i64 - 1) {
            for cc in (c - k).max(0)..=(c + k).min(self.cols as i64 - 1) {
                let i = rr as usize * self.cols + cc as usize;
                for &n in &self.items[self.start[i] as usize..self.start[i + 1] as usize] {
                    f(&self.caps[n as usize]);
                }
            }
        }
    }

    /// The cap whose surface is highest at `(a, b)`, if any covers it.
    pub fn highest_at(&self, a: f32, b: f32) -> Option<&Cap> {
        let mut best: Option<(&Cap, f32)> = None;
        self.around(a, b, 1, |cap| {
            if let Some(h) = cap.height_at(a, b) {
                if best.map_or(true, |(_, bh)| h > bh) {
                    best = Some((cap, h));
                }
            }
        });
        best.map(|(c, _)| c)
    }

    /// The cap standing at `(a, b)` (`highest_at`), or else a bead past 90°
    /// whose sphere overhangs the point, the one whose footprint's edge is
    /// nearest: a ray leaving S2 there into the air may meet it from below
    /// (as the caps texture names it, `shaders/caps.wgsl`).
    pub fn standing_or_over(&self, a: f32, b: f32) -> Option<&Cap> {
        let standing = self.highest_at(a, b);
        if standing.is_some() || !self.overhangs {
            return standing;
        }
        let mut best: Option<(&Cap, f32)> = None;
        self.around(a, b, 1, |cap| {
            let d2 = (a - cap.a).powi(2) + (b - cap.b).powi(2);
            if cap.z0 > 0.0 && d2 <= cap.r * cap.r {
                let gap = d2.sqrt() - cap.foot;
                if best.map_or(true, |(_, g)| gap < g) {
                    best = Some((cap, gap));
                }
            }
        });
        best.map(|(c, _)| c)
    }

    /// The cap the caps texture names at `(a, b)` (`shaders/caps.wgsl`):
    /// the highest there, or where none covers the point, the one whose
    /// footprint's edge is nearest, if within `reach` (cm).
    pub fn near(&self, a: f32, b: f32, reach: f32) -> Option<&Cap> {
        if let Some(c) = self.highest_at(a, b) {
            return Some(c);
        }
        let k = 1 + (reach / self.cell).ceil() as i64;
        let mut best: Option<(&Cap, f32)> = None;
        self.around(a, b, k, |cap| {
            let gap = ((a - cap.a).powi(2) + (b - cap.b).powi(2)).sqrt() - cap.foot;
            if gap <= reach && best.map_or(true, |(_, g)| gap < g) {
                best = Some((cap, gap));
            }
        });
        best.map(|(c, _)| c)
    }
}
