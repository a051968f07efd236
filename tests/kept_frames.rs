//! A frame that is not due (`Renderer::due`) is not drawn, and the target
//! keeps the last frame drawn, as a pane's canvas does. These tests run two
//! renderers side by side on the same water: one draws only when due, the
//! other every frame; after each frame the first's target must hold the
//! second's picture bit for bit, through still water, rain, wipers, fog, a
//! moving eye, the lens, the transparent layer, the teaching views, a new
//! scene and a new size. And a still pane must draw nothing.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::gpu::offscreen;

use rainpane::optics::{Cuboid, StreetScene, TimeOfDay, View};
use rainpane::render::{Offscreen, ViewMode};
use rainpane::sim::{Preset, Simulation};

struct Pair {
    lazy: Offscreen,
    every: Offscreen,
    drawn: usize,
    frames: usize,
}

impl Pair {
    fn new() -> Pair {
        Pair {
            lazy: offscreen(),
            every: offscreen(),
            drawn: 0,
            frames: 0,
        }
    }

    /// One frame on both; the lazy one's target must show the other's picture.
    fn frame(&mut self, what: &str, sim: &Simulation, view: &View, cuboid: &Cuboid, size: (u32, u32)) -> bool {
        let drew = self.lazy.draw_if_due(sim, view, cuboid, size.0, size.1).unwrap();
        let shown = self.lazy.read().unwrap();
        let want = self.every.render(sim, view, cuboid, size.0, size.1).unwrap();
        let differ = shown.as_raw().iter().zip(want.as_raw()).filter(|(a, b)| a != b).count();
        assert_eq!(
            differ, 0,
            "frame {} ({what}, drew: {drew}): the kept picture differs in {differ} bytes",
            self.frames
        );
        self.frames += 1;
        self.drawn += drew as usize;
        drew
    }

    fn both(&mut self, f: impl Fn(&mut Offscreen)) {
        f(&mut self.lazy);
        f(&mut self.every);
    }
}

fn day(view: &View) -> Cuboid {
    StreetScene::new(TimeOfDay::Day, 400.0).cuboid(view.cuboid_half_extents, 256)
}

#[test]
fn still_water_is_drawn_once_and_kept_and_any_change_is_drawn() {
    // Fig. 11's droplets below m_c^s stay where they are: still water, as
    // in the benchmark's scene.
    let mut sim = Preset::Fig11.build(1);
    sim.scatter(400, 0.003, 0.07).unwrap();
    common::run(&mut sim, 1.0);
    let view = View::windowpane();
    let cuboid = day(&view);
    let size = (200, 154);
    let mut pair = Pair::new();
    let mut still = 0;
    for _ in 0..30 {
        sim.step(common::H).unwrap();
        if !pair.frame("still", &sim, &view, &cuboid, size) {
            still += 1;
        }
    }
    assert!(still >= 25, "a still pane drew {} of 30 frames", 30 - still);
    // Each change is drawn (and the pictures agree, checked in `frame`).
    let mut moved = view.clone();
    moved.camera.eye.x += 2.0;
    assert!(pair.frame("the eye moved", &sim, &moved, &cuboid, size));
    assert!(!pair.frame("then still", &sim, &moved, &cuboid, size));
    sim.add_water(30, 40, 0.05).unwrap();
    assert!(pair.frame("a droplet placed", &sim, &moved, &cuboid, size));
    let lens = moved.focused_on_glass(1.0);
    assert!(pair.frame("the lens", &sim, &lens, &cuboid, size));
    pair.both(|g| g.renderer().set_transparent(true));
    assert!(pair.frame("transparent", &sim, &lens, &cuboid, size));
    pair.both(|g| g.renderer().set_mode(ViewMode::Mass));
    assert!(pair.frame("the mass view", &sim, &lens, &cuboid, size));
    pair.both(|g| g.renderer().set_mode(ViewMode::Rendered));
    assert!(pair.frame("back to the picture", &sim, &lens, &cuboid, size));
    pair.both(|g| g.renderer().set_transparent(false));
    let night = StreetScene::new(TimeOfDay::Night, 400.0).cuboid(view.cuboid_half_extents, 256);
    assert!(pair.frame("a new scene", &sim, &lens, &night, size));
    assert!(pair.frame("a new size", &sim, &lens, &night, (180, 140)));
    assert!(!pair.frame("still again", &sim, &lens, &night, (180, 140)));
}

#[test]
fn kept_frames_through_rain_wipers_and_fog_show_what_drawing_shows() {
    let mut sim = common::wiping(3, 2.0);
    let mut p = sim.params().clone();
    p.humidity = 0.8;
    p.mist = 1.0;
    sim.set_params(p).unwrap();
    let view = View::windshield();
    let cuboid = day(&view);
    let mut pair = Pair::new();
    for k in 0..90 {
        // Frames with no time between them are kept; a finger in the fog.
        if k % 3 != 0 {
            sim.step(common::H).unwrap();
        }
        if k == 40 {
            sim.wipe_fog(10.0, 10.0, 40.0, 20.0, 1.5).unwrap();
        }
        pair.frame("rain and wipers", &sim, &view, &cuboid, (160, 124));
    }
    assert!(pair.drawn >= 50, "drew {} of 90", pair.drawn);
    assert!(
        pair.drawn < 90,
        "every frame drew, even those with no time between them"
    );
}

#[test]
fn a_finger_in_standing_fog_is_drawn_though_no_droplet_changed() {
    let mut sim = Preset::Fig11.build(2);
    let mut p = sim.params().clone();
    p.humidity = 1.0;
    sim.set_params(p).unwrap();
    common::run(&mut sim, 10.0);
    let view = View::windowpane();
    let cuboid = day(&view);
    let mut pair = Pair::new();
    let size = (200, 154);
    pair.frame("fog", &sim, &view, &cuboid, size);
    assert!(!pair.frame("the same fog", &sim, &view, &cuboid, size));
    let mark = sim.journal_mark();
    sim.wipe_fog(10.0, 10.0, 40.0, 25.0, 1.5).unwrap();
    assert_eq!(
        sim.touched_since(mark).map(<[u32]>::len),
        Some(0),
        "the wipe moved no droplet"
    );
    assert!(pair.frame("a finger's stroke", &sim, &view, &cuboid, size));
    assert!(!pair.frame("the stroke kept", &sim, &view, &cuboid, size));
}

#[test]
fn the_gpu_times_a_frame_where_the_device_has_timestamp_queries() {
    use rainpane::render::GpuTimer;
    let mut g = offscreen();
    let sim = common::wiping(1, 1.0);
    let view = View::windshield();
    let cuboid = day(&view);
    let (w, h) = (320, 247);
    g.draw(&sim, &view, &cuboid, w, h).unwrap();
    let has = g.adapter_info().clone();
    let r = g.renderer();
    let Some(mut timer) = GpuTimer::new(r.device(), r.queue()) else {
        assert!(
            !r.device().features().contains(wgpu::Features::TIMESTAMP_QUERY),
            "the device has timestamp queries but no timer was made"
        );
        eprintln!("{} has no timestamp queries: nothing to time", has.name);
        return;
    };
    let target = r.device().create_texture(&wgpu::TextureDescriptor {
        label: Some("timed"),
        size: wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: r.format(),
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    let target = target.create_view(&Default::default());
    // One drawn frame in `EVERY` is timed, the first among them.
    let every = rainpane::render::GPU_TIMED_EVERY as usize;
    for k in 0..2 * every {
        r.invalidate();
        r.prepare(&sim, &view);
        let mut enc = r.device().create_command_encoder(&Default::default());
        timer.begin(&mut enc);
        r.render(&mut enc, &target);
        timer.end(&mut enc);
        r.queue().submit([enc.finish()]);
        timer.submitted();
        r.device().poll(wgpu::PollType::wait_indefinitely()).unwrap();
        if k % every != 0 {
            assert_eq!(timer.take(), None, "frame {k} is not timed");
            continue;
        }
        let ms = timer.take().expect("the frame's time, once the GPU is done");
        eprintln!("{}: a frame of {w}×{h} took {ms:.3} ms on the GPU", has.name);
        assert!(ms > 0.0 && ms < 60_000.0, "{ms} ms");
        assert_eq!(timer.take(), None, "each time is read once");
    }
}
