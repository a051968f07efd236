//! Where a pixel's rays go in the CPU reference: one through its centre
//! (the paper's), a regular grid of them (the ground truth anti-aliasing is
//! measured against), or anti-aliased — more rays only where the pixel
//! straddles a droplet's edge, and every look-up into the cuboid gathered
//! over the light the pixel's rays spread over.
//!
//! A pixel straddles an edge where the droplets found at its four corners
//! differ from the one at its centre (on S2, and on S1 where drops beaded
//! up there), or a wiper blade is met at some of them and not at others:
//! each corner's ray is followed through the flat slab only, to the S2
//! point a ray through the glass reaches there, and the caps looked up as
//! the full trace looks them up. Such a pixel takes an
//! `EDGE_GRID × EDGE_GRID` grid of full traces, averaged in linear light,
//! each filtering over its share of the pixel. The rest take the centre
//! ray, whose look-up is gathered over the pixel's bundle of rays followed
//! to first order through the droplet (`Tracer::footprint`); where that
//! bundle leaves spread wider than `WIDE_SPREAD` (the rims, where rays
//! turn from refraction to reflection within a pixel), the pixel takes the
//! grid as well.
//!
//! Or covered, as the GPU draws it (`Sampling::Covered`): one ray a pixel,
//! its look-ups filtered the same way, and where a droplet's footprint
//! covers only part of the pixel, that share found from the footprint's
//! circle (`optics::coverage`), the ray moved into it, and the rest of the
//! pixel the pane without water.

use super::caps::Cap;
use super::coverage::{cover, slab_points, Covered, PixelOnGlass};
use super::trace::Tracer;
use super::view::View;
use glam::{Vec2, Vec3, Vec4};

/// The most rays a side `Sampling::Grid` takes a pixel (16 × 16).
pub const MAX_GRID: u32 = 16;

/// Rays a side where an anti-aliased pixel straddles an edge.
pub const EDGE_GRID: u32 = 3;

/// Where the pixel's rays leave the pane spread over more than this
/// (radians), the first-order bundle of `Tracer::footprint` is no longer a
/// fair stand-in for them (a rim where rays turn from refraction to
/// reflection): the pixel takes the grid too.
pub const WIDE_SPREAD: f32 = 0.1;

/// How the CPU reference samples a pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sampling {
    /// One ray through the pixel's centre: the paper's, and what the GPU
    /// draws.
    Centre,
    /// `n × n` rays on a regular grid, averaged in linear light: the same
    /// as rendering `n` times the width and height and averaging each
    /// `n × n` block, which is the ground truth the anti-aliasing is
    /// measured against (`optics::image_error`).
    Grid(u32),
    /// Extra rays only where the pixel straddles an edge, filtered look-ups
    /// elsewhere (this module's text).
    Antialiased,
    /// One ray, filtered look-ups, a droplet's share of the pixel from its
    /// footprint (this module's text): what the GPU draws anti-aliased.
    Covered,
}

impl Sampling {
    /// `n × n` rays a pixel, `n` in `1..=MAX_GRID`; anything else refused by name.
    pub fn grid(n: u32) -> Result<Sampling, String> {
        if (1..=MAX_GRID).contains(&n) {
            Ok(Sampling::Grid(n))
        } else {
            Err(format!("{n} rays a side: expected 1..={MAX_GRID}"))
        }
    }

    /// A grid's side as text (`--supersample N`): a whole number in `1..=MAX_GRID`.
    pub fn parse_grid(text: &str) -> Result<Sampling, String> {
        let n: u32 = text
            .trim()
            .parse()
            .map_err(|_| format!("{text:?}: expected a whole number of rays a side, 1..={MAX_GRID}"))?;
        Sampling::grid(n)
    }

    /// The angle one pixel subtends at the centre of a `height`-pixel frame
    /// (radians), where this sampling filters its look-ups; 0 elsewhere.
    pub fn footprint(self, view: &View, height: u32) -> f32 {
        match self {
            Sampling::Antialiased | Sampling::Covered => {
                1.0 / super::lens::pixels_per_radian(&view.camera, height.max(1))
            }
            _ => 0.0,
        }
    }
}

/// A pixel's rays averaged in linear light: the colour (each ray clamped
/// to 0..1, as it is shown), and the water's picture (premultiplied, the
/// share of rays that met water or a blade in alpha) for the picture in
/// layers (`optics::compose`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PixelRays {
    pub colour: Vec3,
    pub water: Vec4,
}

/// Pixel `(x, y)` of a `width × height` frame through `tracer`, sampled as
/// `sampling` says.
pub fn sample_pixel<Q: Fn(f32, f32) -> Option<Cap>>(
    tracer: &Tracer<'_, Q>,
    sampling: Sampling,
    x: u32,
    y: u32,
    width: u32,
    height: u32,
) -> PixelRays {
    let (px, py) = (x as f32, y as f32);
    // A ray at `(ox, oy)` from the centre, filtering over `footprint`.
    let ray = |ox: f32, oy: f32, footprint: f32| {
        let d = tracer.view.primary_ray(px + ox, py + oy, width, height);
        let (c, info, spread) = tracer.trace_filtered(d, footprint);
        let c = c.clamp(Vec3::ZERO, Vec3::ONE);
        let a = if info.entered_water { 1.0 } else { info.blade_share };
        (
            PixelRays {
                colour: c,
                water: (c * a).extend(a),
            },
            spread,
        )
    };
    // `n × n` rays, each filtering over its share of the pixel.
    let grid = |n: u32| {
        let mut sum = PixelRays::default();
        for j in 0..n {
            for i in 0..n {
                let off = |k: u32| (k as f32 + 0.5) / n as f32 - 0.5;
                let (r, _) = ray(off(i), off(j), tracer.footprint / n as f32);
                sum.colour += r.colour;
                sum.water += r.water;
            }
        }
        let k = 1.0 / (n * n) as f32;
        PixelRays {
            colour: sum.colour * k,
            water: sum.water * k,
        }
    };
    match sampling {
        Sampling::Centre => ray(0.0, 0.0, 0.0).0,
        Sampling::Grid(n) => grid(n.clamp(1, MAX_GRID)),
        Sampling::Antialiased => {
            if straddles_edge(tracer, px, py, width, height) {
                return grid(EDGE_GRID);
            }
            let (r, spread) = ray(0.0, 0.0, tracer.footprint);
            if spread > WIDE_SPREAD {
                return grid(EDGE_GRID);
            }
            r
        }
        Sampling::Covered => {
            let centre = || ray(0.0, 0.0, tracer.footprint).0;
            let Some(covered) = covered(tracer, px, py, width, height) else {
                return centre();
            };
            if covered.share >= 1.0 {
                return centre();
            }
            let o = covered.offset;
            let wet = ray(o.x, o.y, tracer.footprint * covered.share.sqrt()).0;
            let d = tracer.view.primary_ray(px, py, width, height);
            let dry = tracer.trace_dry(d, tracer.footprint).clamp(Vec3::ZERO, Vec3::ONE);
            let k = covered.share;
            PixelRays {
                colour: k * wet.colour + (1.0 - k) * dry,
                water: k * wet.water,
            }
        }
    }
}

/// The droplet that covers most of pixel `(px, py)` where it covers part
/// of it, on S2 or on S1 (`optics::coverage`); None where none is near, or
/// the pixel's rays miss the glass.
fn covered<Q: Fn(f32, f32) -> Option<Cap>>(
    tracer: &Tracer<'_, Q>,
    px: f32,
    py: f32,
    width: u32,
    height: u32,
) -> Option<Covered> {
    let (pane, view) = (&tracer.pane, tracer.view);
    let at = |ox: f32, oy: f32| {
        slab_points(
            pane,
            view.glass.ior,
            view.camera.eye,
            view.primary_ray(px + ox, py + oy, width, height),
        )
    };
    let (c, l, r, t, b) = (
        at(0.0, 0.0)?,
        at(-0.5, 0.0)?,
        at(0.5, 0.0)?,
        at(0.0, -0.5)?,
        at(0.0, 0.5)?,
    );
    let on = |pick: fn(&(Vec2, Vec2)) -> Vec2| PixelOnGlass {
        p: pick(&c),
        e1: pick(&r) - pick(&l),
        e2: pick(&b) - pick(&t),
    };
    let (s1, s2) = (on(|p| p.0), on(|p| p.1));
    let reach = tracer.cover_reach;
    let outer = tracer
        .outer
        .and_then(|g| g.near(s2.p.x, s2.p.y, reach))
        .map(|cap| cover(cap, &s2));
    let inner = tracer
        .inner
        .and_then(|g| g.near(s1.p.x, s1.p.y, reach))
        .map(|cap| cover(cap, &s1));
    match (outer, inner) {
        (Some(o), Some(i)) => Some(if i.share > o.share { i } else { o }),
        (o, i) => o.or(i),
    }
    .filter(|c| c.share > 0.0)
}

/// What a ray through the slab finds along `d`: the cap on S2 where
/// it reaches S2 and the one on S1 where it meets S1, by their bits, and
/// which part of a wiper blade it goes on to meet (None off the pane, or where
/// it does not reach S2).
fn caps_along<Q: Fn(f32, f32) -> Option<Cap>>(
    tracer: &Tracer<'_, Q>,
    d: Vec3,
) -> Option<([u32; 5], [u32; 5], Option<[u32; 3]>)> {
    let (pane, glass) = (tracer.pane, &tracer.view.glass);
    let eye = tracer.view.camera.eye;
    let (_, p1) = pane.enter(eye, d)?;
    let (a1, b1) = pane.to_pane(p1);
    if !pane.contains(a1, b1) {
        return None;
    }
    let (p2, _) = pane.s2_through(p1, d, glass.ior)?;
    let (a2, b2) = pane.to_pane(p2);
    let none = [0u32; 5];
    let outer = pane.contains(a2, b2).then(|| (tracer.caps_at)(a2, b2)).flatten();
    let inner = tracer.inner.and_then(|grid| grid.highest_at(a1, b1));
    // Out of a flat slab the ray goes on along `d`; the rubber and the arm
    // tell apart by their light.
    let blade = super::wipers::wiper_hit(&pane, &tracer.wipers, tracer.wiper_light, p2, d)
        .map(|c| c.to_array().map(f32::to_bits));
    Some((
        outer.map_or(none, |c| c.bits()),
        inner.map_or(none, |c| c.bits()),
        blade,
    ))
}

/// Whether pixel `(px, py)` straddles a droplet's or a wiper blade's edge:
/// what its corners find differs from what its centre finds.
fn straddles_edge<Q: Fn(f32, f32) -> Option<Cap>>(
    tracer: &Tracer<'_, Q>,
    px: f32,
    py: f32,
    width: u32,
    height: u32,
) -> bool {
    let at = |ox: f32, oy: f32| caps_along(tracer, tracer.view.primary_ray(px + ox, py + oy, width, height));
    let centre = at(0.0, 0.0);
    [(-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5), (0.5, 0.5)]
        .iter()
        .any(|&(ox, oy)| at(ox, oy) != centre)
}
