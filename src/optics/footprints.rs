//! The caps' footprints on S2 seen on the screen: for each disc on S2 (a
//! cap's footprint, or any of `marks`), the screen quadrilateral whose
//! pixels' rays can meet S2 inside it; the spans that cover the quads are
//! what the GPU traces, the gaps between them where it copies the pane
//! without water. A pixel's colour depends on the water only through the
//! point where its ray meets S2 (a slab with parallel faces never reflects
//! a ray back to S2 that it let in at S1: by Fresnel's reciprocity R at S2
//! equals R at S1), so a pixel outside every quad shows the pane without
//! water.
//!
//! The map from a pixel to its S2 point is projective up to the slab's
//! lateral shift, which changes by parts of a percent across a droplet:
//! the quad is the disc's bounding square on S2 (with `SLACK_CM`) mapped
//! corner by corner, each corner solved for the S1 point whose refracted
//! ray reaches it (two steps for the disc's centre, one more from there
//! for each corner: a miss of microns, tested), so its straight edges stay
//! outside the disc.

use super::caps::Cap;
use super::view::{Pane, View};
use crate::sim::WiperBlade;
use glam::{Vec2, Vec3};

/// Slack (cm) around each disc: the edges' bend between the exact corners
/// (well under a micron for a 1 cm square) and f32 rounding, many times over.
pub const SLACK_CM: f32 = 0.005;

/// The discs on S2 whose rays can meet water or a blade, seen from `eye`:
/// the caps on S2 (`outer`), those on S1 where the rays meet S2 (near
/// enough, with the slab's thickness to spare for the rays' slant), and the
/// blades' footprints (`wipers::footprints`). What the renderer traces.
pub fn marks(pane: &Pane, outer: Vec<Cap>, inner: &[Cap], blades: &[WiperBlade], eye: Vec3) -> Vec<Cap> {
    let mut marks = outer;
    marks.extend(inner.iter().map(|c| inner_mark(pane, c)));
    marks.extend(blade_marks(pane, blades, eye));
    marks
}

/// The disc on S2 that a cap on S1 may be seen through.
pub fn inner_mark(pane: &Pane, c: &Cap) -> Cap {
    Cap {
        foot: c.foot + pane.thickness_cm,
        r: c.r + pane.thickness_cm,
        ..*c
    }
}

/// The blades' footprints as discs on S2 (`wipers::footprints`).
pub fn blade_marks(pane: &Pane, blades: &[WiperBlade], eye: Vec3) -> impl Iterator<Item = Cap> {
    super::wipers::footprints(pane, blades, eye)
        .into_iter()
        .map(|(a, b, r)| Cap {
            a,
            b,
            r,
            z0: 0.0,
            foot: r,
        })
}

/// The point where the ray `d` from the eye, refracted at S1, meets S2.
fn s2_of(view: &View, pane: &Pane, p1: Vec3) -> Option<Vec3> {
    let d = (p1 - view.camera.eye).normalize();
    pane.s2_through(p1, d, view.glass.ior).map(|(p2, _)| p2)
}

/// The S1 point whose refracted ray meets S2 at `p2`, from a first guess:
/// each step moves the S1 point by the miss at S2, which the slab shrinks
/// a hundredfold (the shift's change across the miss is that small).
fn s1_for(view: &View, pane: &Pane, p2: Vec3, guess: Vec3, steps: usize) -> Option<Vec3> {
    let mut p1 = guess;
    for _ in 0..steps {
        let q2 = s2_of(view, pane, p1)?;
        let miss = p2 - q2;
        let n = pane.normal_at(p1, 0.0);
        p1 += miss - miss.dot(n) * n;
        if pane.curve.is_some() {
            // Back onto the curved S1, along the line of sight.
            p1 = pane.enter(view.camera.eye, (p1 - view.camera.eye).normalize())?.1;
        }
    }
    Some(p1)
}

/// Normalised device coordinates (x right, y up, ±1 at the frame's edges)
/// of world point `p`, or None behind the eye.
fn ndc(view: &View, aspect: f32, p: Vec3) -> Option<Vec2> {
    let (r, u, f) = view.basis();
    let t = (view.camera.fov_y_deg.to_radians() * 0.5).tan();
    let v = p - view.camera.eye;
    let z = v.dot(f);
    if z <= 1e-4 {
        return None;
    }
    Some(Vec2::new(v.dot(r) / z / (t * aspect), v.dot(u) / z / t))
}

/// The screen quads (NDC, two triangles, six vertices a disc) of `discs`
/// for a `width × height` frame, appended to `out`. A disc whose corners
/// can't be solved (seen edge-on) covers the whole frame.
pub fn quads(view: &View, pane: &Pane, discs: &[Cap], width: u32, height: u32, out: &mut Vec<Vec2>) {
    out.clear();
    for c in discs {
        out.extend_from_slice(&quad(view, pane, c, width, height));
    }
}

/// One disc's quad, as `quads` makes it: two triangles, six corners.
pub fn quad(view: &View, pane: &Pane, c: &Cap, width: u32, height: u32) -> [Vec2; 6] {
    let aspect = width.max(1) as f32 / height.max(1) as f32;
    let eye = view.camera.eye;
    let n = pane.n;
    let whole = [
        Vec2::new(-1.0, -1.0),
        Vec2::new(1.0, -1.0),
        Vec2::new(-1.0, 1.0),
        Vec2::new(1.0, 1.0),
    ];
    // A bead past 90° is seen out to its sphere's shadow (`Cap::extent`).
    let h = c.extent() + SLACK_CM;
    let centre = pane.to_world(c.a, c.b, pane.thickness_cm);
    // The S1 point for the centre: first on the straight line to it.
    let dn = (centre - eye).dot(n);
    let guess = match pane.curve {
        Some(_) => pane.enter(eye, (centre - eye).normalize()).map_or(centre, |(_, p)| p),
        None => eye + (-eye.dot(n) / dn) * (centre - eye),
    };
    let solved = if dn > 1e-6 || pane.curve.is_some() {
        s1_for(view, pane, centre, guess, 2).and_then(|p1c| {
            let mut q = [Vec2::ZERO; 4];
            for (k, (sa, sb)) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)]
                .into_iter()
                .enumerate()
            {
                let p2 = pane.to_world(c.a + sa * h, c.b + sb * h, pane.thickness_cm);
                let p1 = s1_for(view, pane, p2, p1c + (p2 - centre), 1)?;
                q[k] = ndc(view, aspect, p1)?;
            }
            Some(q)
        })
    } else {
        None
    };
    let q = solved.unwrap_or(whole);
    [q[0], q[1], q[2], q[2], q[1], q[3]]
}

/// Whether the pixel centre (x + ½, y + ½) lies in one of `quads` (as
/// `quads` made them): the rasteriser's coverage, for tests.
pub fn covers(quads: &[Vec2], x: u32, y: u32, width: u32, height: u32) -> bool {
    let p = Vec2::new(
        2.0 * (x as f32 + 0.5) / width as f32 - 1.0,
        1.0 - 2.0 * (y as f32 + 0.5) / height as f32,
    );
    let inside = |a: Vec2, b: Vec2, c: Vec2| {
        let e = |p0: Vec2, p1: Vec2| (p1 - p0).perp_dot(p - p0);
        let (e0, e1, e2) = (e(a, b), e(b, c), e(c, a));
        (e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0) || (e0 <= 0.0 && e1 <= 0.0 && e2 <= 0.0)
    };
    quads.chunks(3).any(|t| inside(t[0], t[1], t[2]))
}

/// Rows of pixels a span covers: SwiftShader shades 2 × 2 quads, so spans
/// two rows high waste no half quads and fit the footprints closely.
pub const SPAN_ROWS: u32 = 4;

/// The screen rows' spans that cover `quads` (as `quads` made them), as
/// two triangles each (corners in pixels from the top left) appended to
/// `out`, without overlap (so no pixel is traced twice), each widened to
/// even pixels. Returns the pixels they cover. (`SpanSet` makes the same
/// spans again only in the bands where quads changed.)
pub fn spans(quads: &[Vec2], width: u32, height: u32, out: &mut Vec<[u16; 2]>) -> u64 {
    out.clear();
    let mut per_band: Vec<Vec<(f32, f32)>> = vec![Vec::new(); height.div_ceil(SPAN_ROWS) as usize];
    for q in quads.chunks(6) {
        quad_bands(q, width, height, |b, x0, x1| per_band[b].push((x0, x1)));
    }
    let mut covered = 0;
    for (b, band) in per_band.iter_mut().enumerate() {
        covered += band_spans(b, band, width, height, out);
    }
    covered
}

/// The bands of `SPAN_ROWS` rows that quad `q` (six corners, as `quad`
/// made it) crosses, each with the quad's extent across it in pixels:
/// `f(band, x_min, x_max)`.
pub fn quad_bands(q: &[Vec2], width: u32, height: u32, mut f: impl FnMut(usize, f32, f32)) {
    let bands = height.div_ceil(SPAN_ROWS) as usize;
    let (w, h) = (width as f32, height as f32);
    let rows = SPAN_ROWS as f32;
    // The corners in order around the quad, in pixels.
    let poly = [q[0], q[1], q[5], q[2]].map(|p| Vec2::new((p.x + 1.0) * 0.5 * w, (1.0 - p.y) * 0.5 * h));
    if poly.iter().any(|p| !p.is_finite()) {
        return;
    }
    let (y_min, y_max) = poly
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), p| (a.min(p.y), b.max(p.y)));
    if y_max < 0.0 || y_min > h {
        return;
    }
    let b0 = (y_min.max(0.0) / rows).floor() as usize;
    let b1 = ((y_max.min(h) / rows).floor() as usize).min(bands - 1);
    for b in b0..=b1 {
        let (y0, y1) = (b as f32 * rows, (b as f32 + 1.0) * rows);
        let (mut x_min, mut x_max) = (f32::MAX, f32::MIN);
        for k in 0..4 {
            let (p, r) = (poly[k], poly[(k + 1) % 4]);
            // The edge's part within the band's rows.
            let (lo, hi) = (p.y.min(r.y), p.y.max(r.y));
            if hi < y0 || lo > y1 {
                continue;
            }
            let at = |y: f32| {
                if (r.y - p.y).abs() < 1e-12 {
                    (p.x, r.x)
                } else {
                    let x = p.x + (r.x - p.x) * ((y - p.y) / (r.y - p.y));
                    (x, x)
                }
            };
            for (a, c) in [at(lo.max(y0)), at(hi.min(y1))] {
                x_min = x_min.min(a.min(c));
                x_max = x_max.max(a.max(c));
            }
        }
        if x_max >= 0.0 && x_min <= w {
            f(b, x_min, x_max);
        }
    }
}

/// Sorts extents by where they start (heapsort: the merge below needs no
/// more order than that, and the standard library's sort for these pairs
/// costs 13 KB of wasm where this costs a few hundred bytes).
fn sort_by_start(v: &mut [(f32, f32)]) {
    let less = |a: &(f32, f32), b: &(f32, f32)| a.0.total_cmp(&b.0).is_lt();
    let sift = |v: &mut [(f32, f32)], mut root: usize, end: usize| loop {
        let mut child = 2 * root + 1;
        if child >= end {
            return;
        }
        if child + 1 < end && less(&v[child], &v[child + 1]) {
            child += 1;
        }
        if !less(&v[root], &v[child]) {
            return;
        }
        v.swap(root, child);
        root = child;
    };
    for start in (0..v.len() / 2).rev() {
        sift(v, start, v.len());
    }
    for end in (1..v.len()).rev() {
        v.swap(0, end);
        sift(v, 0, end);
    }
}

/// Band `b`'s spans from the extents of the quads that cross it (sorted
/// here), appended to `out` as `spans` makes them; the pixels they cover.
pub fn band_spans(b: usize, extents: &mut [(f32, f32)], width: u32, height: u32, out: &mut Vec<[u16; 2]>) -> u64 {
    if extents.is_empty() {
        return 0;
    }
    let w = width as f32;
    sort_by_start(extents);
    let y0 = b as u32 * SPAN_ROWS;
    let y1 = (y0 + SPAN_ROWS).min(height);
    let mut covered = 0u64;
    let mut emit = |x0: f32, x1: f32| {
        let x0 = ((x0.max(0.0) / 2.0).floor() * 2.0) as u32;
        let x1 = (((x1.min(w) / 2.0).ceil() * 2.0) as u32).min(width);
        if x1 > x0 {
            covered += u64::from((x1 - x0) * (y1 - y0));
            let (x0, x1, ya, yb) = (x0 as u16, x1 as u16, y0 as u16, y1 as u16);
            out.extend_from_slice(&[[x0, ya], [x1, ya], [x0, yb], [x0, yb], [x1, ya], [x1, yb]]);
        }
    };
    let (mut s0, mut s1) = extents[0];
    for &(a, c) in &extents[1..] {
        // Spans closer than two quads merge (their rounding could meet).
        if a <= s1 + 4.0 {
            s1 = s1.max(c);
        } else {
            emit(s0, s1);
            (s0, s1) = (a, c);
        }
    }
    emit(s0, s1);
    covered
}

/// The rest of the frame, as `spans` left it (`spans` as it made them):
/// the gaps between each band's spans, and runs of bands with none as one
/// quad; two triangles each, appended to `out`. The pane without water is
/// copied there, so with `spans` every pixel is drawn once.
pub fn gaps(spans: &[[u16; 2]], width: u32, height: u32, out: &mut Vec<[u16; 2]>) {
    out.clear();
    let mut quad = |x0: u32, y0: u32, x1: u32, y1: u32| {
        if x1 > x0 && y1 > y0 {
            let (x0, x1, y0, y1) = (x0 as u16, x1 as u16, y0 as u16, y1 as u16);
            out.extend_from_slice(&[[x0, y0], [x1, y0], [x0, y1], [x0, y1], [x1, y0], [x1, y1]]);
        }
    };
    let spans: Vec<&[[u16; 2]]> = spans.chunks(6).collect();
    let (mut k, mut y, mut empty_from) = (0, 0, None);
    while y < height {
        let y1 = (y + SPAN_ROWS).min(height);
        let first = k;
        while k < spans.len() && u32::from(spans[k][0][1]) == y {
            k += 1;
        }
        if first == k {
            empty_from.get_or_insert(y);
        } else {
            if let Some(e) = empty_from.take() {
                quad(0, e, width, y);
            }
            let mut x = 0;
            for s in &spans[first..k] {
                quad(x, y, u32::from(s[0][0]), y1);
                x = u32::from(s[5][0]);
            }
            quad(x, y, width, y1);
        }
        y = y1;
    }
    if let Some(e) = empty_from {
        quad(0, e, width, height);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optics::View;
    use crate::sim::Preset;

    /// The corners' S1 points send their rays within a tenth of the slack
    /// of the corners asked for, through a pane seen square on and a
    /// windshield seen at a slant.
    #[test]
    fn corners_are_solved_to_well_within_the_slack() {
        let sim = Preset::Fig12.build(1);
        for view in [View::windowpane(), View::windshield()] {
            let pane = crate::optics::pane_of(&sim, &view);
            let mut worst: f32 = 0.0;
            for (a, b) in [(0.1, 0.1), (0.5, 0.5), (0.9, 0.2), (0.3, 0.95)] {
                let (a, b) = (a * pane.width_cm, b * pane.height_cm);
                let centre = pane.to_world(a, b, pane.thickness_cm);
                let eye = view.camera.eye;
                let guess = eye + (-eye.dot(pane.n) / (centre - eye).dot(pane.n)) * (centre - eye);
                let p1c = s1_for(&view, &pane, centre, guess, 2).unwrap();
                for (da, db) in [(-0.6, -0.6), (0.6, 0.6), (-0.6, 0.6)] {
                    let p2 = pane.to_world(a + da, b + db, pane.thickness_cm);
                    let p1 = s1_for(&view, &pane, p2, p1c + (p2 - centre), 1).unwrap();
                    worst = worst.max((s2_of(&view, &pane, p1).unwrap() - p2).length());
                }
            }
            assert!(worst < 0.1 * SLACK_CM, "a corner missed by {worst} cm");
        }
    }
}
