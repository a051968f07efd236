//! The GPU path against the CPU reference, on a native offscreen device
//! (lavapipe where there is no GPU: `cargo xtask test` installs Debian's
//! `mesa-vulkan-drivers`). 512 × 395 frames, the paper's size, of states with
//! at least 200 droplets, over the test pattern and the default scene, at 90°
//! and at 35°: the mean absolute difference at most 2/255 per channel and the
//! 99th percentile at most 16/255. A failing comparison leaves the images in
//! `artifacts/render/` to be looked at.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::gpu::{compare, day, diff, offscreen, save_failure, sim_after, with_gpu};

use image::RgbaImage;
use rainpane::optics::{render_reference, Cuboid, RayRule, StreetScene, TimeOfDay, View};
use rainpane::render::ViewMode;
use rainpane::sim::coating::{Coating, SUPERHYDROPHOBIC, TREATED};
use rainpane::sim::{Preset, Simulation};

#[test]
fn gpu_matches_reference_windowpane_test_pattern() {
    let sim = sim_after(Preset::Fig11, 12.0);
    compare("fig11-test", &sim, &View::windowpane(), &Cuboid::test_pattern(256));
}

#[test]
fn gpu_matches_reference_windowpane_default_scene() {
    let sim = sim_after(Preset::Fig11, 12.0);
    let view = View::windowpane();
    compare("fig11-day", &sim, &view, &day(&view, 400.0));
}

#[test]
fn gpu_matches_reference_windshield_test_pattern() {
    let sim = sim_after(Preset::Fig12, 6.0);
    assert_eq!(sim.params().angle_deg, 35.0);
    compare("fig12-test", &sim, &View::windshield(), &Cuboid::test_pattern(256));
}

#[test]
fn gpu_matches_reference_windshield_default_scene() {
    let sim = sim_after(Preset::Fig12, 6.0);
    let view = View::windshield();
    compare("fig12-day", &sim, &view, &day(&view, 120.0));
}

/// `preset` on `coating` after `seconds`.
fn coated_after(preset: Preset, coating: Coating, seconds: f32) -> Simulation {
    let mut sim = preset.build(1);
    let mut p = sim.params().clone();
    coating.apply(&mut p);
    sim.set_params(p).unwrap();
    for _ in 0..(seconds * 60.0) as usize {
        sim.step(1.0 / 60.0).unwrap();
    }
    sim
}

#[test]
fn gpu_matches_reference_beads_past_a_half_sphere_on_treated_glass() {
    // θ = 105°: each cap more than half a sphere, wider than its contact
    // circle, its silhouette the sphere's equator.
    let sim = coated_after(Preset::Fig10, TREATED, 0.0);
    assert!(sim.droplets().all(|d| d.contact_angle > std::f32::consts::FRAC_PI_2));
    compare(
        "fig10-treated-test",
        &sim,
        &View::windowpane(),
        &Cuboid::test_pattern(256),
    );
    let sim = coated_after(Preset::Fig12, TREATED, 6.0);
    let view = View::windshield();
    compare("fig12-treated-day", &sim, &view, &day(&view, 120.0));
}

#[test]
fn gpu_matches_reference_superhydrophobic_beads() {
    let sim = coated_after(Preset::Fig10, SUPERHYDROPHOBIC, 0.0);
    compare(
        "fig10-superhydrophobic-test",
        &sim,
        &View::windowpane(),
        &Cuboid::test_pattern(256),
    );
    let view = View::windowpane();
    compare("fig10-superhydrophobic-day", &sim, &view, &day(&view, 400.0));
}

#[test]
fn gpu_matches_reference_with_the_fresnel_blend() {
    let sim = sim_after(Preset::Fig11, 12.0);
    let view = View {
        rule: RayRule::FresnelBlend,
        ..View::windowpane()
    };
    compare(
        "fig11-blend",
        &sim,
        &view,
        &StreetScene::new(TimeOfDay::Night, 400.0).cuboid(view.cuboid_half_extents, 768),
    );
}

#[test]
fn gpu_mass_view_shows_the_lattice() {
    let sim = sim_after(Preset::Fig9, 6.0);
    let view = View::windowpane();
    let cuboid = Cuboid::test_pattern(64);
    let img = with_gpu(|g| {
        g.renderer().set_mode(ViewMode::Mass);
        let img = g.render(&sim, &view, &cuboid, sim.width() as u32, sim.height() as u32);
        g.renderer().set_mode(ViewMode::Rendered);
        img
    })
    .unwrap();
    // At the lattice's own size, pixel (i, j) is point (i, j): as lattice_view draws it.
    let mut want = Vec::new();
    rainpane::pane::lattice_view::mass_rgba(&sim, &mut want);
    let want = RgbaImage::from_raw(sim.width() as u32, sim.height() as u32, want).unwrap();
    let d = diff(&img, &want);
    assert!(d.max <= 1, "mass view differs by up to {}/255", d.max);
    assert!(img.pixels().filter(|p| p[0] > 40).count() >= sim.wet_count() / 2);
}

#[test]
fn offscreen_refuses_bad_sizes() {
    let sim = sim_after(Preset::Fig8, 0.1);
    let r = with_gpu(|g| g.render(&sim, &View::windowpane(), &Cuboid::test_pattern(16), 0, 10));
    assert!(r.is_err());
}

#[test]
fn gpu_follows_the_water_from_frame_to_frame_over_one_dry_image() {
    // The pane without water is drawn once for a view and a scene, then
    // reused while the water moves; a new view draws it again.
    let view = View::windowpane();
    let cuboid = Cuboid::test_pattern(128);
    let (w, h) = (320, 247);
    let early = sim_after(Preset::Fig11, 4.0);
    let late = sim_after(Preset::Fig11, 12.0);
    let (before, after_late, after_view, late_img, tilted_img) = with_gpu(|g| {
        g.render(&early, &view, &cuboid, w, h).unwrap();
        let before = g.renderer().dry_draws();
        let late_img = g.render(&late, &view, &cuboid, w, h).unwrap();
        let after_late = g.renderer().dry_draws();
        let tilted = View::windshield();
        let tilted_img = g.render(&late, &tilted, &cuboid, w, h).unwrap();
        (before, after_late, g.renderer().dry_draws(), late_img, tilted_img)
    });
    assert_eq!(
        after_late, before,
        "the water moved, the dry image should not be redrawn"
    );
    assert_eq!(after_view, before + 1, "a new view draws the dry image again");
    for (name, img, v) in [
        ("late", &late_img, view.clone()),
        ("tilted", &tilted_img, View::windshield()),
    ] {
        let cpu = render_reference(&late, &v, &cuboid, w, h);
        let d = diff(img, &cpu);
        assert!(
            d.mean <= 2.0 && d.p99 <= 16,
            "{name}: mean {:.3}, p99 {}",
            d.mean,
            d.p99
        );
    }
    // The traced spans are a part of the frame, not all of it.
    let (traced, all) = with_gpu(|g| g.renderer().traced_pixels());
    assert!(traced > 0 && traced < all, "{traced} of {all} pixels traced");
}

#[test]
fn gpu_draws_again_only_the_caps_that_changed_and_ends_as_a_full_draw() {
    // The caps textures are drawn again only over the tiles where caps
    // changed; the frame must be the one a fresh renderer draws in full.
    let view = View::windowpane();
    let cuboid = Cuboid::test_pattern(128);
    let (w, h) = (320, 247);
    let mut sim = sim_after(Preset::Fig11, 4.0);
    let (first, moved, still, inc, again) = with_gpu(|g| {
        g.render(&sim, &view, &cuboid, w, h).unwrap();
        let first = g.renderer().caps_drawn();
        for _ in 0..30 {
            sim.step(1.0 / 60.0).unwrap();
        }
        let inc = g.render(&sim, &view, &cuboid, w, h).unwrap();
        let moved = g.renderer().caps_drawn();
        let again = g.render(&sim, &view, &cuboid, w, h).unwrap();
        (first, moved, g.renderer().caps_drawn(), inc, again)
    });
    let all = rainpane::optics::caps_from_sim(&sim).len() as u32;
    assert!(all >= 200, "{all} caps");
    assert!(first > 0, "the first frame draws caps");
    assert!(
        moved > 0 && moved < all,
        "half a second later {moved} of {all} caps drawn again, not all"
    );
    assert_eq!(still, 0, "nothing changed, nothing drawn");
    assert!(again == inc, "a frame with nothing drawn is the frame before");
    let full = offscreen().render(&sim, &view, &cuboid, w, h).unwrap();
    let d = diff(&inc, &full);
    assert!(
        d.max == 0,
        "drawn again where caps changed against a full draw: mean {:.4}, max {}",
        d.mean,
        d.max
    );
}

#[test]
fn gpu_faces_of_unequal_sizes_match_the_reference() {
    // One texture array holds the six faces, each at its own size in its
    // layer's corner; clamping to it must match each face's own edges.
    let base = Cuboid::test_pattern(96);
    let sizes = [(40, 96), (96, 17), (64, 64), (23, 51), (96, 80), (8, 8)];
    let faces = std::array::from_fn(|k| {
        let (w, h) = sizes[k];
        image::imageops::resize(&base.faces()[k], w, h, image::imageops::FilterType::Triangle)
    });
    let cuboid = Cuboid::from_faces(faces).unwrap();
    let sim = sim_after(Preset::Fig11, 12.0);
    compare("unequal-faces", &sim, &View::windowpane(), &cuboid);
}

#[test]
fn gpu_scales_down_a_face_beyond_its_limit_instead_of_failing() {
    let base = Cuboid::test_pattern(64);
    let mut faces = base.faces().clone();
    faces[rainpane::optics::Face::Front as usize] =
        image::imageops::resize(&faces[4], 4500, 64, image::imageops::FilterType::Nearest);
    let cuboid = Cuboid::from_faces(faces).unwrap();
    let sim = sim_after(Preset::Fig11, 2.0);
    let img = with_gpu(|g| g.render(&sim, &View::windowpane(), &cuboid, 128, 99)).unwrap();
    let cpu = render_reference(&sim, &View::windowpane(), &cuboid, 128, 99);
    // Scaled, so not texel for texel; but the same picture.
    let d = diff(&img, &cpu);
    assert!(d.mean <= 8.0, "mean {:.3}", d.mean);
}

/// Fig. 12 with the wipers on high, stopped mid-sweep.
fn wiping_after(seconds: f32) -> Simulation {
    common::wiping(1, seconds)
}

#[test]
fn gpu_frame_after_frame_of_rain_and_wipers_ends_as_a_fresh_renderer_draws_it() {
    // The caps, their quads and the spans are kept from frame to frame and
    // redone where the water or the blades moved: after a second of frames
    // the picture is the one a fresh renderer draws, bit for bit.
    let view = View::windshield();
    let cuboid = Cuboid::test_pattern(128);
    let (w, h) = (320, 247);
    let mut sim = wiping_after(7.0);
    let kept = with_gpu(|g| {
        for _ in 0..60 {
            sim.step(1.0 / 60.0).unwrap();
            g.draw(&sim, &view, &cuboid, w, h).unwrap();
        }
        g.render(&sim, &view, &cuboid, w, h).unwrap()
    });
    let fresh = offscreen().render(&sim, &view, &cuboid, w, h).unwrap();
    let d = diff(&kept, &fresh);
    assert!(d.max == 0, "kept against fresh: mean {:.4}, max {}", d.mean, d.max);
}

/// The pixel of a `w × h` frame where the eye sees world point `q` (ignoring
/// the slab's small sideways shift).
fn pixel_of(view: &View, q: glam::Vec3, w: u32, h: u32) -> (u32, u32) {
    let (r, u, f) = view.basis();
    let v = q - view.camera.eye;
    let t = (view.camera.fov_y_deg.to_radians() * 0.5).tan();
    let (x, y) = (v.dot(r) / v.dot(f) / (t * w as f32 / h as f32), v.dot(u) / v.dot(f) / t);
    (((x + 1.0) * 0.5 * w as f32) as u32, ((1.0 - y) * 0.5 * h as f32) as u32)
}

#[test]
fn gpu_draws_the_wipers_where_their_angle_says_as_the_reference_does() {
    let view = View::windshield();
    let scene = day(&view, 120.0);
    let (w, h) = (512, 395);
    // Parked low at the bottom edge (7.55 s), then well up the pane (7.75 s).
    let low = wiping_after(7.55);
    let up = wiping_after(7.75);
    for (name, sim) in [("low", &low), ("up", &up)] {
        assert_eq!(sim.wiper_blades().len(), 2);
        compare(&format!("fig12-wipers-{name}"), sim, &view, &scene);
        compare(
            &format!("fig12-wipers-{name}-test"),
            sim,
            &view,
            &Cuboid::test_pattern(256),
        );
    }
    let (img_low, img_up, d0, d1) = with_gpu(|g| {
        let img_low = g.render(&low, &view, &scene, w, h).unwrap();
        let d0 = g.renderer().dry_draws();
        let img_up = g.render(&up, &view, &scene, w, h).unwrap();
        (img_low, img_up, d0, g.renderer().dry_draws())
    });
    assert_eq!(d0, d1, "moving blades do not redraw the pane without water");
    // Along the left blade's rubber at 7.75 s, where the camera sees it: dark
    // then, and not at 7.55 s when that blade lay low.
    let pane = rainpane::optics::pane_of(&up, &view);
    let b = up.wiper_blades()[0];
    assert!(b.angle_rad.to_degrees() > 40.0, "{}°", b.angle_rad.to_degrees());
    let mut seen = 0;
    for q in 0..20 {
        let r = b.length_cm - b.blade_cm * (0.1 + 0.8 * q as f32 / 19.0);
        let (a, bb) = b.at(r);
        let world = pane.to_world(a, bb, pane.thickness_cm + rainpane::optics::wipers::RUBBER.height_cm);
        let (x, y) = pixel_of(&view, world, w, h);
        if !(8..w - 8).contains(&x) || !(8..h - 8).contains(&y) || !pane.contains(a, bb) {
            continue;
        }
        seen += 1;
        let (on, off) = (img_up.get_pixel(x, y), img_low.get_pixel(x, y));
        assert!(
            on[0] < 40 && on[1] < 40 && on[2] < 40,
            "the blade at ({x}, {y}) is {on:?}"
        );
        assert!(off[0] > 60, "without the blade ({x}, {y}) is {off:?}");
    }
    assert!(seen >= 5, "the blade is in view at {seen} points");
}

#[test]
fn gpu_matches_reference_over_a_panorama_and_a_photo() {
    let sim = sim_after(Preset::Fig11, 12.0);
    let view = View::windowpane();
    let half = view.cuboid_half_extents;
    // The day street as the two kinds of background would bring it.
    let street = StreetScene::new(TimeOfDay::Day, 400.0);
    let pano = street.equirect(1024);
    compare(
        "panorama",
        &sim,
        &view,
        &Cuboid::from_equirect(&pano, half, 512).unwrap(),
    );
    let photo = image::imageops::crop_imm(&pano, 384, 128, 256, 192).to_image();
    compare(
        "photo",
        &sim,
        &view,
        &Cuboid::from_photo(&photo, 60.0, half, view.eye_in_cuboid(), 512).unwrap(),
    );
}

#[test]
fn gpu_matches_reference_over_a_live_background() {
    // A "video frame": the day street as a 16:9 picture with a bright bar,
    // uploaded as a live source's frame, against the CPU's PhotoLook.
    let sim = sim_after(Preset::Fig11, 12.0);
    let view = View::windowpane();
    let street = StreetScene::new(TimeOfDay::Day, 400.0).equirect(1024);
    let mut frame = image::imageops::crop_imm(&street, 352, 160, 320, 180).to_image();
    for y in 60..80 {
        for x in 0..320 {
            frame.put_pixel(x, y, image::Rgba([250, 240, 60, 255]));
        }
    }
    let look = rainpane::optics::backgrounds::PhotoLook::new(&frame, 60.0).unwrap();
    let grey = Cuboid::test_pattern(16);
    let (w, h) = (512, 395);
    let (gpu, dry_draws) = with_gpu(|g| {
        g.renderer().set_video(320, 180, 60.0);
        g.renderer().upload_video_frame(frame.as_raw());
        let img = g.render(&sim, &view, &grey, w, h).unwrap();
        // The next frame of the source: the dry pane is drawn again.
        let before = g.renderer().dry_draws();
        g.renderer().video_frame();
        g.render(&sim, &view, &grey, w, h).unwrap();
        let again = g.renderer().dry_draws() - before;
        g.renderer().clear_video();
        (img, again)
    });
    assert_eq!(dry_draws, 1, "a new frame redraws the pane without water once");
    let cpu = rainpane::optics::render_reference_video(&sim, &view, &grey, Some(&look), w, h);
    let d = diff(&gpu, &cpu);
    eprintln!("live: mean {:.3}/255, p99 {}/255, max {}/255", d.mean, d.p99, d.max);
    if d.mean > 2.0 || d.p99 > 16 {
        let dir = save_failure("live", &gpu, &cpu);
        panic!("live: mean {:.3}, p99 {} (images in {dir})", d.mean, d.p99);
    }
    // The bar is where the frame has it: a third of the way down the view.
    let bar = cpu.get_pixel(w / 2, (h as f32 * 70.0 / 180.0) as u32);
    assert!(bar[0] > 200 && bar[2] < 120, "the bar at the centre column: {bar:?}");
}

#[test]
fn gpu_matches_reference_with_the_lens_focused_on_the_glass_and_on_the_street() {
    let sim = sim_after(Preset::Fig11, 12.0);
    let view = View::windowpane();
    let cuboid = day(&view, 400.0);
    compare("fig11-focus-glass", &sim, &view.focused_on_glass(1.5), &cuboid);
    let mut street = view.focused_on_glass(1.5);
    street.camera.focus_cm = 1000.0;
    compare("fig11-focus-street", &sim, &street, &cuboid);
}

#[test]
fn gpu_matches_reference_with_fog_wiped_by_a_finger_and_mist() {
    let mut sim = sim_after(Preset::Fig11, 12.0);
    let mut p = sim.params().clone();
    p.humidity = 1.0;
    p.mist = 1.0;
    p.rain_rate = 400.0;
    sim.set_params(p).unwrap();
    for _ in 0..20 * 30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    sim.wipe_fog(8.0, 12.0, 42.0, 26.0, 1.5).unwrap();
    let view = View::windowpane();
    compare("fig11-fog", &sim, &view, &day(&view, 400.0));
    // And through a windshield, the lens on the glass.
    let mut sim = sim_after(Preset::Fig12, 6.0);
    let mut p = sim.params().clone();
    p.humidity = 0.6;
    p.mist = 1.0;
    sim.set_params(p).unwrap();
    for _ in 0..10 * 30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    let view = View::windshield().focused_on_glass(0.8);
    compare("fig12-fog", &sim, &view, &day(&view, 400.0));
}

#[test]
fn gpu_matches_reference_with_droplets_on_the_inner_surface() {
    let sim = common::gpu::fog_beaded_inside();
    let inside = sim.inside().expect("droplets inside");
    assert!(inside.wet_count() >= 20, "{} droplets inside", inside.wet_count());
    let view = View::windowpane();
    compare("fig11-inside", &sim, &view, &day(&view, 400.0));
}

#[test]
fn a_picture_at_another_size_is_the_scene_drawn_at_that_size() {
    // Renderer::picture (the page's toBlob) draws the same state again at
    // the asked size: against the CPU reference at that size, within the
    // usual tolerance; and the renderer's own frames after it are unchanged.
    let view = View::windowpane();
    let cuboid = Cuboid::test_pattern(128);
    let sim = sim_after(Preset::Fig11, 4.0);
    let (w, h) = (240, 180);
    let (before, picture, after) = with_gpu(|g| {
        let before = g.render(&sim, &view, &cuboid, w, h).unwrap();
        let capture = g.renderer().picture(&sim, &view, 2 * w, 2 * h);
        let picture = g.wait_for(&capture).unwrap();
        let after = g.render(&sim, &view, &cuboid, w, h).unwrap();
        (before, picture, after)
    });
    assert_eq!(picture.dimensions(), (2 * w, 2 * h));
    let cpu = render_reference(&sim, &view, &cuboid, 2 * w, 2 * h);
    let d = diff(&picture, &cpu);
    assert!(
        d.mean <= 2.0 && d.p99 <= 16,
        "picture against the reference: mean {:.3}, p99 {}",
        d.mean,
        d.p99
    );
    assert_eq!(
        diff(&before, &after).max,
        0,
        "the frames after a picture are those before"
    );
}

/// One bead of 0.5 g in the pane's middle at contact angle `theta_deg`
/// (held by the paper's retention, below a critical mass of 2 g), and the
/// reference's and the GPU's pictures of it and of the dry glass.
fn bead(theta_deg: f32) -> (RgbaImage, RgbaImage, RgbaImage) {
    let p = rainpane::sim::Params {
        contact_angle_deg: theta_deg,
        advancing_angle_deg: theta_deg + 2.0,
        receding_angle_deg: theta_deg - 3.0,
        static_critical_mass: 2.0,
        dynamic_critical_mass: 1.0,
        ..rainpane::sim::Params::paper_table1()
    };
    p.validate().unwrap();
    let dry = Simulation::new(200, 200, p.clone(), 1).unwrap();
    let mut sim = dry.clone();
    sim.add_water(100, 100, 0.5).unwrap();
    sim.step(1.0 / 60.0).unwrap();
    assert_eq!(sim.running_count(), 0);
    let (view, cuboid) = (View::windowpane(), Cuboid::test_pattern(256));
    let (w, h) = (1024, 790);
    let cpu = render_reference(&sim, &view, &cuboid, w, h);
    let gpu = with_gpu(|g| g.render(&sim, &view, &cuboid, w, h)).unwrap();
    (cpu, gpu, render_reference(&dry, &view, &cuboid, w, h))
}

/// How many pixels across the middle row differ from the dry glass.
fn drawn_width(img: &RgbaImage, dry: &RgbaImage) -> usize {
    let y = img.height() / 2;
    (0..img.width())
        .filter(|&x| {
            let (a, b) = (img.get_pixel(x, y).0, dry.get_pixel(x, y).0);
            (0..3).any(|c| a[c].abs_diff(b[c]) > 8)
        })
        .count()
}

#[test]
fn a_bead_past_90_degrees_is_drawn_out_to_its_spheres_width_on_both_paths() {
    // 0.5 g: at 90° a half sphere 1.24 cm wide; at 160° a sphere 0.99 cm
    // wide standing on a contact circle of 0.34 cm.
    let (cpu90, gpu90, dry) = bead(90.0);
    let (cpu110, gpu110, _) = bead(110.0);
    let (cpu160, gpu160, _) = bead(160.0);
    if std::env::var_os("RAINPANE_SAVE_RENDERS").is_some() {
        save_failure("bead-dry", &dry, &cpu90);
        save_failure("bead-160", &gpu160, &cpu160);
    }
    let (w90, w160) = (drawn_width(&cpu90, &dry), drawn_width(&cpu160, &dry));
    let ratio = w160 as f64 / w90 as f64;
    assert!(
        (0.69..0.89).contains(&ratio),
        "160° against 90°: {w160} and {w90} pixels (sphere 0.79, contact circle 0.27)"
    );
    for (name, gpu, cpu) in [
        ("bead-90", &gpu90, &cpu90),
        ("bead-110", &gpu110, &cpu110),
        ("bead-160", &gpu160, &cpu160),
    ] {
        let d = diff(gpu, cpu);
        eprintln!(
            "{name}: mean {:.3}/255, p99 {}/255, max {}/255; width {}",
            d.mean,
            d.p99,
            d.max,
            drawn_width(gpu, &dry)
        );
        if d.mean > 2.0 || d.p99 > 16 {
            let dir = save_failure(name, gpu, cpu);
            panic!(
                "{name}: GPU differs from the reference: mean {:.3}, p99 {} (images in {dir})",
                d.mean, d.p99
            );
        }
    }
    assert!(drawn_width(&gpu160, &dry).abs_diff(w160) <= 2);
}
