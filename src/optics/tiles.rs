//! Which screen tiles can see water: the coarse selection the GPU traced
//! before `footprints` (whose spans take 0.6–0.8 of these tiles' pixels),
//! kept as the baseline `tests/tiles.rs` holds the spans to. A pixel's
//! colour depends on the water only through the point where
//! its ray meets S2 (a slab with parallel faces never reflects a ray back to
//! S2 that it let in at S1: by Fresnel's reciprocity R at S2 equals R at S1),
//! so a tile needs tracing only when the S2 points of its pixels come near a
//! cap's footprint.
//!
//! The selection is conservative: every pixel whose ray meets water lies in
//! a selected tile (tested against the CPU reference's trace). Software
//! rasterisers run a fragment shader for every covered pixel whatever its
//! branches do, so leaving pixels out by geometry is what makes a frame's
//! cost follow the water.

use super::caps::Cap;
use super::view::{Pane, View};
use glam::Vec3;

/// Tile side, pixels.
pub const TILE_PX: u32 = 4;

/// Slack (cm) on both sides of a test: a tile's S2 image is its corners'
/// box up to a curvature far below this (the map from pixels to S1 is
/// projective, so straight edges stay straight; the slab's shift to S2
/// bends them by parts of a micron), and f32 footprints agree with the
/// shader's to well within it.
const SLACK_CM: f32 = 0.005;

/// Occupancy cells a lattice pitch: finer than the lattice, so that a small
/// cap marks little more than its footprint.
pub const CELLS_PER_POINT: usize = 2;

/// Where a tile's rays can meet S2: a box in pane cm, or every frame, or never.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Reach {
    Never,
    Always,
    Box { a0: f32, b0: f32, a1: f32, b1: f32 },
}

/// Per tile of a `width × height` frame, where its rays meet S2.
pub struct TileMap {
    tiles_x: u32,
    tiles_y: u32,
    reach: Vec<Reach>,
}

/// The point (pane cm, unbounded) where the ray `d` from `eye`, refracted at
/// S1, meets S2; None where it does not reach the slab.
fn s2_point(view: &View, pane: &Pane, d: Vec3) -> Option<(f32, f32)> {
    let eye = view.camera.eye;
    let n = pane.n;
    let dn = d.dot(n);
    if dn <= 1e-6 {
        return None;
    }
    let t1 = -eye.dot(n) / dn;
    if t1 <= 0.0 {
        return None;
    }
    let p1 = eye + t1 * d;
    let t = super::fresnel::refract(d, -n, 1.0, view.glass.ior)?;
    let tn = t.dot(n);
    if tn <= 1e-6 {
        return None;
    }
    let p2 = p1 + ((pane.thickness_cm - p1.dot(n)) / tn) * t;
    Some(pane.to_pane(p2))
}

impl TileMap {
    /// The tiles of a `width × height` frame of `view` through `pane`: the
    /// S2 points of each tile's corner rays, boxed.
    pub fn new(view: &View, pane: &Pane, width: u32, height: u32) -> TileMap {
        let (width, height) = (width.max(1), height.max(1));
        let tiles_x = width.div_ceil(TILE_PX);
        let tiles_y = height.div_ceil(TILE_PX);
        // Corner rays, shared by neighbouring tiles. primary_ray takes pixel
        // centres, so a corner at (x, y) is the "centre" of (x − ½, y − ½).
        let cols = tiles_x as usize + 1;
        let corners: Vec<Option<(f32, f32)>> = (0..=tiles_y)
            .flat_map(|ty| (0..=tiles_x).map(move |tx| (tx, ty)))
            .map(|(tx, ty)| {
                let x = (tx * TILE_PX).min(width) as f32 - 0.5;
                let y = (ty * TILE_PX).min(height) as f32 - 0.5;
                s2_point(view, pane, view.primary_ray(x, y, width, height))
            })
            .collect();
        let reach = (0..tiles_y as usize)
            .flat_map(|ty| (0..tiles_x as usize).map(move |tx| (tx, ty)))
            .map(|(tx, ty)| {
                let c = [
                    corners[ty * cols + tx],
                    corners[ty * cols + tx + 1],
                    corners[(ty + 1) * cols + tx],
                    corners[(ty + 1) * cols + tx + 1],
                ];
                let hits: Vec<(f32, f32)> = c.iter().flatten().copied().collect();
                match hits.len() {
                    0 => Reach::Never,
                    // The tile sees the slab's edge-on horizon: no box bounds it.
                    1..=3 => Reach::Always,
                    _ => {
                        let (mut a0, mut b0, mut a1, mut b1) = (f32::MAX, f32::MAX, f32::MIN, f32::MIN);
                        for (a, b) in hits {
                            a0 = a0.min(a);
                            b0 = b0.min(b);
                            a1 = a1.max(a);
                            b1 = b1.max(b);
                        }
                        if a1 < 0.0 || b1 < 0.0 || a0 > pane.width_cm || b0 > pane.height_cm {
                            Reach::Never
                        } else {
                            Reach::Box { a0, b0, a1, b1 }
                        }
                    }
                }
            })
            .collect();
        TileMap {
            tiles_x,
            tiles_y,
            reach,
        }
    }

    /// Tiles across and down.
    pub fn tiles(&self) -> (u32, u32) {
        (self.tiles_x, self.tiles_y)
    }

    /// The tiles (x, y) to trace this frame, given the caps on the pane, into
    /// `out` (cleared first).
    pub fn select(&self, occupancy: &Occupancy, out: &mut Vec<[u16; 2]>) {
        out.clear();
        for (k, r) in self.reach.iter().enumerate() {
            let hit = match *r {
                Reach::Never => false,
                Reach::Always => true,
                Reach::Box { a0, b0, a1, b1 } => occupancy.any(a0, b0, a1, b1),
            };
            if hit {
                let k = k as u32;
                out.push([(k % self.tiles_x) as u16, (k / self.tiles_x) as u16]);
            }
        }
    }
}

/// The selected tiles (row-major, as `select` gives them) as triangles,
/// six corners (in tiles) per run of neighbours along a row: one draw with
/// few vertices. (Software rasterisers pay per instance of an instanced
/// draw, so tiles are not instances.)
pub fn runs_as_triangles(tiles: &[[u16; 2]], out: &mut Vec<[u16; 2]>) {
    out.clear();
    let mut k = 0;
    while k < tiles.len() {
        let [x0, y] = tiles[k];
        let mut x1 = x0 + 1;
        k += 1;
        while k < tiles.len() && tiles[k] == [x1, y] {
            x1 += 1;
            k += 1;
        }
        out.extend_from_slice(&[[x0, y], [x1, y], [x0, y + 1], [x0, y + 1], [x1, y], [x1, y + 1]]);
    }
}

/// Which cells of a pane-space grid any cap's footprint on S2 touches, as a
/// summed-area table so that a box asks in four reads.
pub struct Occupancy {
    cols: usize,
    rows: usize,
    cell: (f32, f32),
    /// (cols + 1) × (rows + 1) prefix sums.
    sat: Vec<u32>,
}

impl Occupancy {
    /// A grid of `cols × rows` cells over a pane `width_cm × height_cm`.
    pub fn new(cols: usize, rows: usize, width_cm: f32, height_cm: f32) -> Occupancy {
        let (cols, rows) = (cols.max(1), rows.max(1));
        Occupancy {
            cols,
            rows,
            cell: (width_cm / cols as f32, height_cm / rows as f32),
            sat: vec![0; (cols + 1) * (rows + 1)],
        }
    }

    /// The grid's columns and rows.
    pub fn grid(&self) -> (usize, usize) {
        (self.cols, self.rows)
    }

    /// The cells (col, row) that a pane box, grown by the slack, touches
    /// (clamped to the grid).
    fn cells(&self, a0: f32, b0: f32, a1: f32, b1: f32) -> (usize, usize, usize, usize) {
        let c = |v: f32, cell: f32, n: usize| ((v / cell).floor() as i64).clamp(0, n as i64 - 1) as usize;
        (
            c(a0 - SLACK_CM, self.cell.0, self.cols),
            c(b0 - SLACK_CM, self.cell.1, self.rows),
            c(a1 + SLACK_CM, self.cell.0, self.cols),
            c(b1 + SLACK_CM, self.cell.1, self.rows),
        )
    }

    /// Marks every cap's footprint (`Cap::foot` around its centre).
    pub fn fill(&mut self, caps: &[Cap]) {
        let (cols, rows) = (self.cols, self.rows);
        let w = cols + 1;
        self.sat.iter_mut().for_each(|v| *v = 0);
        // Marks at sat[(row + 1) * w + col + 1], then prefix sums in place.
        for cap in caps {
            if cap.foot <= 0.0 {
                continue;
            }
            let (c0, r0, c1, r1) = self.cells(cap.a - cap.foot, cap.b - cap.foot, cap.a + cap.foot, cap.b + cap.foot);
            for row in r0..=r1 {
                let base = (row + 1) * w + 1;
                self.sat[base + c0..=base + c1].iter_mut().for_each(|v| *v = 1);
            }
        }
        for row in 1..=rows {
            for col in 1..=cols {
                let k = row * w + col;
                self.sat[k] = self.sat[k] + self.sat[k - 1] + self.sat[k - w] - self.sat[k - w - 1];
            }
        }
    }

    /// Whether any marked cell lies in the box (pane cm).
    pub fn any(&self, a0: f32, b0: f32, a1: f32, b1: f32) -> bool {
        let (c0, r0, c1, r1) = self.cells(a0, b0, a1, b1);
        let w = self.cols + 1;
        let s = |r: usize, c: usize| self.sat[r * w + c];
        s(r1 + 1, c1 + 1) + s(r0, c0) - s(r0, c1 + 1) - s(r1 + 1, c0) > 0
    }
}
