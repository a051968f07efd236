//! The CPU reference renderer: slow, exact, and what the GPU path is tested
//! against; also what renders stills natively.

use super::caps::{caps_from_sim, Cap, CapGrid};
use super::compose::{self, Pyramid};
use super::cuboid::{linear_to_srgb, Cuboid, LinearCuboid};
use super::curved_slab::CurvedSlab;
use super::film::{room_light, FilmCover, FOG_CONE_RAD};
use super::sampling::{sample_pixel, Sampling};
use super::trace::Tracer;
use super::view::{Pane, View};
use crate::sim::Simulation;
use glam::Vec3;
use image::RgbaImage;

/// The largest picture side a page may ask for, pixels (a device may allow
/// less): the element's `toBlob` and `record` check against it too.
pub const MAX_PICTURE: u32 = 4096;

/// The pane of `sim` (its angle, lattice size and curve) with the view's
/// glass.
pub fn pane_of(sim: &Simulation, view: &View) -> Pane {
    let (w, h) = sim.size_cm();
    let t = view.glass.thickness_cm;
    Pane::new(sim.params().angle_deg, w, h, t).with_curve(CurvedSlab::of(sim.params(), t))
}

/// Renders the view through the pane with `sim`'s droplets, by the paper's
/// extended environment mapping, as an sRGB image.
pub fn render_reference(sim: &Simulation, view: &View, cuboid: &Cuboid, width: u32, height: u32) -> RgbaImage {
    render_reference_video(sim, view, cuboid, None, width, height)
}

/// The caps on both surfaces of a simulation's pane as the tracer looks
/// them up: on S2, and on S1 where fog beaded up (`Simulation::inside`).
pub struct SurfaceGrids {
    pub pane: Pane,
    pub outer: CapGrid,
    pub inner: Option<CapGrid>,
}

impl SurfaceGrids {
    pub fn of(sim: &Simulation, view: &View) -> SurfaceGrids {
        let pane = pane_of(sim, view);
        let grid = |s: &Simulation| CapGrid::new(caps_from_sim(s), pane.width_cm, pane.height_cm);
        SurfaceGrids {
            pane,
            outer: grid(sim),
            inner: sim.inside().map(grid),
        }
    }

    /// The ray tracer through them, with `sim`'s wiper blades lit by the
    /// sky of `cuboid` (whose faces in linear light are `linear`).
    pub fn tracer<'a>(
        &'a self,
        view: &'a View,
        linear: &'a LinearCuboid,
        sim: &Simulation,
        cuboid: &Cuboid,
    ) -> Tracer<'a, impl Fn(f32, f32) -> Option<Cap> + 'a> {
        let mut tracer = Tracer::new(view, self.pane, linear, |a, b| {
            self.outer.standing_or_over(a, b).copied()
        })
        .with_wipers(sim.wiper_blades(), super::wipers::sky_light(cuboid));
        tracer.inner = self.inner.as_ref();
        tracer.outer = Some(&self.outer);
        tracer.cover_reach = super::coverage::COVER_PITCHES * sim.params().pitch_cm;
        tracer
    }
}

/// As `render_reference`, over a video background (`backgrounds::PhotoLook`)
/// where one is given, as the GPU shows one set with `Renderer::set_video`.
pub fn render_reference_video(
    sim: &Simulation,
    view: &View,
    cuboid: &Cuboid,
    video: Option<&super::backgrounds::PhotoLook>,
    width: u32,
    height: u32,
) -> RgbaImage {
    render_reference_sampled(sim, view, cuboid, video, width, height, Sampling::Centre)
}

/// As `render_reference_video`, each pixel sampled as `sampling` says
/// (`optics::sampling`): one ray, a grid of them, or anti-aliased.
pub fn render_reference_sampled(
    sim: &Simulation,
    view: &View,
    cuboid: &Cuboid,
    video: Option<&super::backgrounds::PhotoLook>,
    width: u32,
    height: u32,
    sampling: Sampling,
) -> RgbaImage {
    let grids = SurfaceGrids::of(sim, view);
    let pane = grids.pane;
    let linear = cuboid.linear();
    let (width, height) = (width.max(1), height.max(1));
    let mut tracer = grids.tracer(view, &linear, sim, cuboid);
    tracer.video = video.map(|l| (l, view.eye_in_cuboid()));
    tracer.footprint = sampling.footprint(view, height);
    let mut img = RgbaImage::new(width, height);
    let enc = |v: f32| (linear_to_srgb(v) * 255.0 + 0.5) as u8;
    let cover = FilmCover::new(sim);
    let last = compose::pane_last_level(view, &pane, width, height);
    if cover.is_none() && last == 0 {
        for (x, y, px) in img.enumerate_pixels_mut() {
            // Clamped or not, the same sRGB: linear_to_srgb clamps.
            let c = sample_pixel(&tracer, sampling, x, y, width, height).colour;
            *px = image::Rgba([enc(c.x), enc(c.y), enc(c.z), 255]);
        }
        return img;
    }
    // In layers (optics::compose): the water's picture alone, the pane
    // without water, and with fog or mist that gathered over the fog's cone.
    let mut dry_tracer = Tracer::new(view, pane, &linear, |_: f32, _: f32| None);
    dry_tracer.video = tracer.video;
    dry_tracer.footprint = tracer.footprint;
    let n = (width * height) as usize;
    let (mut water, mut dry, mut wide) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
    for y in 0..height {
        for x in 0..width {
            let d = view.primary_ray(x as f32, y as f32, width, height);
            water.push(sample_pixel(&tracer, sampling, x, y, width, height).water);
            // The dry glass passes at most the light that reaches it: 0..1.
            dry.push(sample_pixel(&dry_tracer, sampling, x, y, width, height).colour);
            wide.push(if cover.is_some() {
                dry_tracer.trace_cone(d, FOG_CONE_RAD)
            } else {
                Vec3::ZERO
            });
        }
    }
    let water = Pyramid::new(width, height, water, last);
    let room = room_light(cuboid);
    for (x, y, px) in img.enumerate_pixels_mut() {
        let k = (y * width + x) as usize;
        let d = view.primary_ray(x as f32, y as f32, width, height);
        let level = compose::pane_level(view, &pane, d, height, last);
        let (u, v) = ((x as f32 + 0.5) / width as f32, (y as f32 + 0.5) / height as f32);
        let (fog, mist) = cover
            .as_ref()
            .map_or((0.0, 0.0), |c| compose::film_along(view, &pane, c, d));
        let layers = compose::Layers {
            dry: dry[k],
            wide: wide[k],
            water: water.sample(u, v, level),
            fog,
            mist,
        };
        let c = compose::compose(&layers, room);
        *px = image::Rgba([enc(c.x), enc(c.y), enc(c.z), 255]);
    }
    img
}

/// The lattice point seen at pixel `(x, y)` of a `width × height` frame
/// (where the primary ray meets the pane's inner surface), if the pane is
/// there: for putting droplets where the user clicks.
pub fn pick(sim: &Simulation, view: &View, x: f32, y: f32, width: u32, height: u32) -> Option<(usize, usize)> {
    let (a, b) = pane_point(sim, view, x, y, width, height)?;
    let pitch = sim.params().pitch_cm;
    let i = ((a / pitch) as usize).min(sim.width() - 1);
    let j = ((b / pitch) as usize).min(sim.height() - 1);
    Some((i, j))
}

/// The pane point (cm from its top-left corner) seen at pixel `(x, y)`,
/// where the primary ray meets S1, if the pane is there.
pub fn pane_point(sim: &Simulation, view: &View, x: f32, y: f32, width: u32, height: u32) -> Option<(f32, f32)> {
    let pane = pane_of(sim, view);
    let d = view.primary_ray(x - 0.5, y - 0.5, width.max(1), height.max(1));
    let (_, p1) = pane.enter(view.camera.eye, d)?;
    let (a, b) = pane.to_pane(p1);
    pane.contains(a, b).then_some((a, b))
}
