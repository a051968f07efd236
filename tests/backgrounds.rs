//! Backgrounds people have: a 360° panorama and one photo on
//! the cuboid, against their conventions, seamless, and seen through a dry
//! pane as they should be.
#![cfg(not(target_arch = "wasm32"))]

use glam::Vec3;
use image::{Rgba, RgbaImage};
use rainpane::optics::backgrounds::{equirect_uv, lon_lat};
use rainpane::optics::cuboid::{face_point, intersect};
use rainpane::optics::{render_reference, BackgroundError, Cuboid, Face, View};
use rainpane::sim::{Params, Simulation};
use std::f32::consts::PI;

/// A smooth panorama whose colour says its direction: r from sin λ, g from
/// cos λ, b from sin φ (sRGB code values).
fn direction_colour(d: Vec3) -> [f32; 3] {
    let (lon, lat) = lon_lat(d);
    [
        128.0 + 100.0 * lon.sin(),
        128.0 + 100.0 * lon.cos(),
        128.0 + 100.0 * lat.sin(),
    ]
}

fn smooth_panorama(w: u32) -> RgbaImage {
    RgbaImage::from_fn(w, w / 2, |x, y| {
        let lon = ((x as f32 + 0.5) / w as f32 - 0.5) * 2.0 * PI;
        let lat = (0.5 - (y as f32 + 0.5) / (w / 2) as f32) * PI;
        let d = Vec3::new(lat.cos() * lon.sin(), lat.sin(), lat.cos() * lon.cos());
        let c = direction_colour(d);
        Rgba([c[0] as u8, c[1] as u8, c[2] as u8, 255])
    })
}

fn half() -> Vec3 {
    View::windowpane().cuboid_half_extents
}

/// The texel of `face` nearest to (s, t).
fn texel(c: &Cuboid, face: Face, s: f32, t: f32) -> Rgba<u8> {
    let img = c.face(face);
    let x = ((s * img.width() as f32) as u32).min(img.width() - 1);
    let y = ((t * img.height() as f32) as u32).min(img.height() - 1);
    *img.get_pixel(x, y)
}

fn close(a: Rgba<u8>, b: [f32; 3], tol: f32) -> bool {
    (0..3).all(|k| (a[k] as f32 - b[k]).abs() <= tol)
}

#[test]
fn a_panorama_direction_lands_where_the_convention_says() {
    let pano = smooth_panorama(2048);
    let cub = Cuboid::from_equirect(&pano, half(), 256).unwrap();
    // The named directions: ahead is the panorama's centre on the front
    // face, up its top row on the top face, right a quarter turn to the
    // right, behind its left and right edges.
    for (face, want) in [
        (Face::Front, [128.0, 228.0, 128.0]),
        (Face::Right, [228.0, 128.0, 128.0]),
        (Face::Left, [28.0, 128.0, 128.0]),
        (Face::Back, [128.0, 28.0, 128.0]),
        (Face::Top, [f32::NAN, f32::NAN, 228.0]),
        (Face::Bottom, [f32::NAN, f32::NAN, 28.0]),
    ] {
        let px = texel(&cub, face, 0.5, 0.5);
        for k in 0..3 {
            if want[k].is_finite() {
                assert!(
                    (px[k] as f32 - want[k]).abs() <= 3.0,
                    "{face:?} centre {px:?}, want {want:?}"
                );
            }
        }
    }
    // And every texel, on every face: the colour of its own direction.
    for face in Face::ALL {
        for (s, t) in [(0.1, 0.1), (0.3, 0.8), (0.5, 0.5), (0.9, 0.2), (0.75, 0.6)] {
            let img = cub.face(face);
            let (x, y) = ((s * img.width() as f32) as u32, (t * img.height() as f32) as u32);
            let (sc, tc) = (
                (x as f32 + 0.5) / img.width() as f32,
                (y as f32 + 0.5) / img.height() as f32,
            );
            let d = face_point(face, sc, tc, half()).normalize();
            let (u, v) = equirect_uv(d);
            assert!((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v));
            let px = *img.get_pixel(x, y);
            assert!(
                close(px, direction_colour(d), 3.0),
                "{face:?} ({s}, {t}): {px:?} vs {:?}",
                direction_colour(d)
            );
        }
    }
}

#[test]
fn adjacent_faces_agree_along_their_shared_edges() {
    // More detail than the smooth one: six cycles around, three up and down.
    let pano = RgbaImage::from_fn(2048, 1024, |x, y| {
        let (a, b) = (x as f32 / 2048.0 * 2.0 * PI, y as f32 / 1024.0 * PI);
        Rgba([
            (128.0 + 90.0 * (6.0 * a).sin()) as u8,
            (128.0 + 90.0 * (3.0 * b).cos()) as u8,
            (128.0 + 60.0 * (6.0 * a + 3.0 * b).sin()) as u8,
            255,
        ])
    });
    let h = half();
    let cub = Cuboid::from_equirect(&pano, h, 512).unwrap();
    let lin = cub.linear();
    let mut worst = 0f32;
    // Each edge of the box: two axes at their extremes, the third along it.
    for (i, j, k) in [(0, 1, 2), (0, 2, 1), (1, 2, 0)] {
        for (si, sj) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            for q in 1..40 {
                let mut p = Vec3::ZERO;
                p[i] = si * h[i];
                p[j] = sj * h[j];
                p[k] = h[k] * (q as f32 / 20.0 - 1.0);
                // Just inside each of the two faces that meet here.
                let e = 0.2;
                let (mut a, mut b) = (p, p);
                a[i] -= si * e;
                b[j] -= sj * e;
                let look = |d: Vec3| {
                    let (f, s, t) = intersect(Vec3::ZERO, d, h);
                    (f, lin.faces[f as usize].sample(s, t))
                };
                let ((fa, ca), (fb, cb)) = (look(a), look(b));
                assert_ne!(fa, fb, "two faces meet at {p}");
                // As 8-bit sRGB, what the faces hold and the screen shows.
                let srgb = |c: glam::Vec4| {
                    (Vec3::new(c.x, c.y, c.z).map(rainpane::optics::cuboid::linear_to_srgb) * 255.0).round()
                };
                worst = worst.max((srgb(ca) - srgb(cb)).abs().max_element());
            }
        }
    }
    assert!(worst <= 2.0, "faces differ across an edge by {worst}/255");
}

/// One colour per region of the sphere: ahead green, left red, right blue,
/// behind yellow, up white, down grey.
fn regions() -> RgbaImage {
    let w = 1024;
    RgbaImage::from_fn(w, w / 2, |x, y| {
        let lon = ((x as f32 + 0.5) / w as f32 - 0.5) * 360.0;
        let lat = (0.5 - (y as f32 + 0.5) / (w / 2) as f32) * 180.0;
        Rgba(if lat > 45.0 {
            [250, 250, 250, 255]
        } else if lat < -45.0 {
            [90, 90, 90, 255]
        } else if lon.abs() < 45.0 {
            [40, 200, 60, 255]
        } else if lon.abs() > 135.0 {
            [230, 210, 40, 255]
        } else if lon < 0.0 {
            [210, 40, 40, 255]
        } else {
            [40, 60, 220, 255]
        })
    })
}

fn dry_pane() -> Simulation {
    Simulation::new(256, 198, Params::paper_table1(), 1).unwrap()
}

#[test]
fn a_panorama_shows_its_forward_colour_through_a_dry_pane() {
    let view = View::windowpane();
    let cub = Cuboid::from_equirect(&regions(), view.cuboid_half_extents, 256).unwrap();
    let img = render_reference(&dry_pane(), &view, &cub, 160, 120);
    let centre = img.get_pixel(80, 60);
    assert!(close(*centre, [40.0, 200.0, 60.0], 6.0), "the centre sees {centre:?}");
}

/// A photo: left half red, right half blue, a white line at three quarters
/// across and the bottom fifth darker.
fn photo(w: u32, h: u32) -> RgbaImage {
    RgbaImage::from_fn(w, h, |x, y| {
        if x == w * 3 / 4 || x + 1 == w * 3 / 4 {
            Rgba([255, 255, 255, 255])
        } else if y > h * 4 / 5 {
            Rgba([30, 30, 30, 255])
        } else if x < w / 2 {
            Rgba([210, 50, 40, 255])
        } else {
            Rgba([40, 60, 210, 255])
        }
    })
}

#[test]
fn a_photo_fills_the_view_through_a_dry_pane_undistorted() {
    let view = View::windowpane();
    let (w, h) = (300, 200);
    let fov = view.fov_x_deg(w as f32 / h as f32);
    let cub = Cuboid::from_photo(
        &photo(600, 400),
        fov,
        view.cuboid_half_extents,
        view.eye_in_cuboid(),
        1024,
    )
    .unwrap();
    let img = render_reference(&dry_pane(), &view, &cub, w, h);
    // The halves and the dark band where the photo has them.
    assert!(
        close(*img.get_pixel(75, 80), [210.0, 50.0, 40.0], 8.0),
        "{:?}",
        img.get_pixel(75, 80)
    );
    assert!(
        close(*img.get_pixel(200, 80), [40.0, 60.0, 210.0], 8.0),
        "{:?}",
        img.get_pixel(200, 80)
    );
    assert!(
        close(*img.get_pixel(150, 185), [30.0, 30.0, 30.0], 8.0),
        "{:?}",
        img.get_pixel(150, 185)
    );
    // The white line at three quarters across, give or take the slab's shift.
    let row = 60;
    let brightest = (0..w).max_by_key(|&x| img.get_pixel(x, row)[1]).unwrap();
    assert!(
        (brightest as i32 - (w * 3 / 4) as i32).abs() <= 3,
        "the line is at x = {brightest}"
    );
}

#[test]
fn a_photo_goes_on_beyond_its_edges_in_its_own_colours() {
    let view = View::windowpane();
    let cub = Cuboid::from_photo(
        &photo(600, 400),
        60.0,
        view.cuboid_half_extents,
        view.eye_in_cuboid(),
        256,
    )
    .unwrap();
    let right = texel(&cub, Face::Right, 0.5, 0.4);
    let left = texel(&cub, Face::Left, 0.5, 0.4);
    let front = texel(&cub, Face::Front, 0.75, 0.4);
    let back = texel(&cub, Face::Back, 0.5, 0.4);
    assert!(right[2] > right[0] + 30, "the right face continues the blue: {right:?}");
    assert!(left[0] > left[2] + 30, "the left face continues the red: {left:?}");
    let lum = |p: Rgba<u8>| p[0] as u32 + p[1] as u32 + p[2] as u32;
    assert!(lum(back) < lum(right).min(lum(left)), "darker behind: {back:?}");
    assert!(
        lum(right) < lum(front),
        "darker aside than ahead: {right:?} vs {front:?}"
    );
}

#[test]
fn bad_backgrounds_are_refused_with_their_reason() {
    let h = half();
    let e = Cuboid::from_equirect(&RgbaImage::new(1000, 600), h, 64).unwrap_err();
    assert_eq!(
        e,
        BackgroundError::NotPanorama {
            width: 1000,
            height: 600
        }
    );
    assert!(e.to_string().contains("1.667:1"), "{e}");
    // 2 % either way is a panorama.
    assert!(Cuboid::from_equirect(&RgbaImage::new(1020, 500), h, 16).is_ok());
    assert!(Cuboid::from_equirect(&RgbaImage::new(0, 0), h, 16).is_err());
    assert!(Cuboid::from_equirect(&RgbaImage::new(16384, 8192), h, 16).is_err());
    assert!(Cuboid::from_equirect(&RgbaImage::new(64, 32), h, 0).is_err());
    for fov in [f32::NAN, 0.0, 179.0] {
        let e = Cuboid::from_photo(&RgbaImage::new(8, 8), fov, h, Vec3::ZERO, 16).unwrap_err();
        assert!(matches!(e, BackgroundError::BadFov(_)), "{fov}: {e:?}");
    }
}

#[test]
fn the_built_in_street_builds_its_front_face_first_and_whole() {
    use rainpane::optics::scene_builder::SceneBuilder;
    use rainpane::optics::{StreetScene, TimeOfDay};
    let scene = StreetScene::new(TimeOfDay::Day, 400.0);
    let mut builder = SceneBuilder::new(scene, half(), 256);
    assert_eq!(builder.progress(), 0.0);
    let front = builder.front().clone();
    let share = builder.progress();
    let finished = scene.cuboid(half(), 256);
    assert_eq!(
        &front,
        finished.face(Face::Front),
        "the same front face as the finished street"
    );
    let (w, h) = front.dimensions();
    let total: u32 = Face::ALL
        .iter()
        .map(|&f| finished.face(f).width() * finished.face(f).height())
        .sum();
    assert!(
        (share - (w * h) as f32 / total as f32).abs() < 1e-6,
        "only the front is built: {share}"
    );
    assert!(w == 256 && share < 0.5);
}

#[test]
fn the_street_around_a_sharp_front_is_the_quick_street_with_that_front() {
    use rainpane::optics::scene_builder::SceneBuilder;
    use rainpane::optics::{StreetScene, TimeOfDay};
    for time in [TimeOfDay::Day, TimeOfDay::Night] {
        let scene = StreetScene::new(time, 400.0);
        let front = SceneBuilder::new(scene, half(), 256).front().clone();
        let around = scene.cuboid_around(front.clone(), half(), 64).unwrap();
        let mut quick = scene.cuboid(half(), 64);
        quick.set_face(Face::Front, front).unwrap();
        for f in Face::ALL {
            assert_eq!(around.face(f), quick.face(f), "{time:?}: face {f:?}");
        }
        assert_eq!(around.face(Face::Front).width(), 256);
    }
}
