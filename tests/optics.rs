//! Analytic cases a correct optics must satisfy (§3), each with its reason.
#![cfg(not(target_arch = "wasm32"))]

use glam::Vec3;
use image::RgbaImage;
use rainpane::optics::cuboid::{face_point, intersect};
use rainpane::optics::fresnel::{critical_angle, reflectance, refract, transmittance};
use rainpane::optics::scene::TEST_COLOURS;
use rainpane::optics::*;
use rainpane::sim::{Params, Simulation};

fn dry_sim(angle: f32) -> Simulation {
    let p = Params {
        angle_deg: angle,
        ..Params::paper_table1()
    };
    Simulation::new(256, 198, p, 1).unwrap()
}

/// Textbook: at normal incidence R = ((n1 − n2)/(n1 + n2))², 4 % for
/// air–glass and 2 % for water–air, whichever side the light comes from.
#[test]
fn fresnel_at_normal_incidence() {
    assert!((reflectance(1.0, 1.0, 1.5) - 0.04).abs() < 1e-6);
    assert!((reflectance(1.0, 1.5, 1.0) - 0.04).abs() < 1e-6);
    let w = ((1.333f32 - 1.0) / 2.333).powi(2);
    assert!((reflectance(1.0, 1.333, 1.0) - w).abs() < 1e-6);
    // At grazing incidence everything is reflected.
    assert!(reflectance(0.0, 1.0, 1.5) > 0.999);
}

/// Beyond the critical angle (48.6° from water into air) light is totally
/// reflected; just below it, mostly transmitted (Fig. 5).
#[test]
fn total_internal_reflection_beyond_the_critical_angle() {
    let c = critical_angle(1.333, 1.0).unwrap();
    assert!((c.to_degrees() - 48.61).abs() < 0.05);
    assert_eq!(reflectance((c + 0.01).cos(), 1.333, 1.0), 1.0);
    assert!(reflectance((c - 0.05).cos(), 1.333, 1.0) < 0.5);
    assert!(refract(
        Vec3::new((c + 0.01).sin(), (c + 0.01).cos(), 0.0) * Vec3::new(1.0, -1.0, 1.0),
        Vec3::Y,
        1.333,
        1.0
    )
    .is_none());
    assert!(
        critical_angle(1.0, 1.5).is_none(),
        "no critical angle into a denser medium"
    );
}

/// The paper's Fig. 5: from water into air, light is almost all transmitted
/// or almost all reflected; the range where both matter is narrow, which is
/// why following one direction is a fair approximation (§3.2).
#[test]
fn fig5_transmission_water_to_air_switches_within_a_narrow_range() {
    let mut between = 0;
    for deg10 in 0..900 {
        let t = transmittance((deg10 as f32 / 10.0).to_radians().cos(), 1.333, 1.0);
        if t > 0.1 && t < 0.9 {
            between += 1;
        }
    }
    let width_deg = between as f32 / 10.0;
    // Measured: about 5° (43.6°–48.6°) of the 90°.
    assert!(width_deg < 6.0, "T in (0.1, 0.9) over {width_deg}°");
    assert!(transmittance(30f32.to_radians().cos(), 1.333, 1.0) > 0.95);
}

/// Snell's law: n1 sin θ1 = n2 sin θ2.
#[test]
fn snell_law_holds() {
    for deg in [5.0f32, 20.0, 40.0, 60.0, 80.0] {
        let th = deg.to_radians();
        let d = Vec3::new(th.sin(), -th.cos(), 0.0);
        let t = refract(d, Vec3::Y, 1.0, 1.5).unwrap();
        assert!((th.sin() - 1.5 * t.x).abs() < 1e-5, "{deg}°");
        assert!((t.length() - 1.0).abs() < 1e-5);
    }
}

/// A ray leaving the cuboid's centre along an axis hits that face's centre;
/// the face depends on where the ray starts, not on its direction alone
/// (Fig. 7), and `face_point` inverts the look-up.
#[test]
fn cuboid_lookup_uses_the_ray_not_just_its_direction() {
    let half = Vec3::new(800.0, 600.0, 1000.0);
    for (dir, face) in [
        (Vec3::X, Face::Right),
        (-Vec3::X, Face::Left),
        (Vec3::Y, Face::Top),
        (-Vec3::Y, Face::Bottom),
        (Vec3::Z, Face::Front),
        (-Vec3::Z, Face::Back),
    ] {
        let (f, s, t) = intersect(Vec3::ZERO, dir, half);
        assert_eq!(f, face);
        assert!((s - 0.5).abs() < 1e-6 && (t - 0.5).abs() < 1e-6);
    }
    let d = Vec3::new(0.7, 0.0, 1.0).normalize();
    assert_eq!(intersect(Vec3::ZERO, d, half).0, Face::Front);
    assert_eq!(intersect(Vec3::new(500.0, 0.0, 0.0), d, half).0, Face::Right);
    for face in Face::ALL {
        for &(s, t) in &[(0.1f32, 0.2f32), (0.5, 0.5), (0.9, 0.7)] {
            let p = face_point(face, s, t, half);
            let (f2, s2, t2) = intersect(Vec3::ZERO, p.normalize(), half);
            assert_eq!(f2, face);
            assert!(
                (s - s2).abs() < 1e-4 && (t - t2).abs() < 1e-4,
                "{face:?} {s},{t} → {s2},{t2}"
            );
        }
    }
    // Neighbouring faces meet: the front's top edge is the top face's bottom edge.
    let a = face_point(Face::Front, 0.5, 0.0, half);
    let b = face_point(Face::Top, 0.5, 1.0, half);
    assert!((a - b).length() < 1e-3);
}

/// A pane with no droplets shows the front face, shifted only by the slab:
/// the ray leaves parallel to how it came, displaced sideways by
/// `t·sin(θ − θ_t)/cos θ_t`.
#[test]
fn a_dry_pane_only_shifts_the_view() {
    let sim = dry_sim(90.0);
    let view = View::windowpane();
    let cuboid = Cuboid::test_pattern(64);
    let lin = cuboid.linear();
    let pane = pane_of(&sim, &view);
    let tracer = Tracer::new(&view, pane, &lin, |_, _| None);
    for &(px, py) in &[(256.0f32, 197.0f32), (10.0, 10.0), (500.0, 380.0), (100.0, 300.0)] {
        let d = view.primary_ray(px, py, 512, 395);
        let (_, info) = tracer.trace(d);
        assert!(info.hit_pane && !info.entered_water && !info.ended_in_room);
        assert_eq!(info.face, Some(Face::Front));
        assert!((info.end_dir - d).length() < 1e-4, "leaves parallel");
        // Lateral shift against the straight line from the eye.
        let th = d.dot(pane.n).acos();
        let tt = (th.sin() / 1.5).asin();
        let shift = 0.5 * (th - tt).sin() / tt.cos();
        let o = view.camera.eye;
        let along = info.end_pos - o;
        let off = (along - along.dot(d) * d).length();
        assert!((off - shift).abs() < 1e-3, "shift {off} vs {shift}");
    }
    // The whole frame shows the front face's colour family (grey).
    let img = render_reference(&sim, &view, &cuboid, 128, 99);
    let [r, g, b] = TEST_COLOURS[Face::Front as usize];
    for p in img.pixels() {
        // Grid lines and letters darken the grey but keep it grey.
        let grey = (p[0] as i32 - p[1] as i32).abs() < 6 && (p[1] as i32 - p[2] as i32).abs() < 6;
        assert!(grey, "{p:?} is not the front face ({r},{g},{b})");
    }
}

/// Through a hemispherical droplet seen straight on, rays near its centre
/// meet its surface at small angles and pass; rays near its rim meet it
/// beyond the critical angle, reflect, and go back into the room: the dark
/// rim of the paper's droplets (Fig. 6 c, d, §4.2).
#[test]
fn droplet_rims_reflect_back_into_the_room() {
    let sim = dry_sim(90.0);
    let view = View::windowpane();
    let cuboid = Cuboid::test_pattern(64);
    let lin = cuboid.linear();
    let pane = pane_of(&sim, &view);
    let (cx, cy) = (pane.width_cm / 2.0, pane.height_cm / 2.0);
    let cap = Cap::new(cx, cy, 1.0, 90f32.to_radians());
    let tracer = Tracer::new(&view, pane, &lin, move |a, b| cap.height_at(a, b).map(|_| cap));
    let eye = view.camera.eye;
    let ray_to = |x: f32| {
        // Aim at the point x cm right of the droplet's centre on S1.
        let target = pane.to_world(cx + x, cy, 0.0);
        (target - eye).normalize()
    };
    let (_, centre) = tracer.trace(ray_to(0.05));
    assert!(centre.entered_water && !centre.ended_in_room && centre.reflections == 0);
    let (_, rim) = tracer.trace(ray_to(0.9));
    assert!(rim.entered_water);
    assert!(rim.reflections >= 1, "total internal reflection at the rim");
    assert!(rim.ended_in_room, "the rim shows the room");
    assert_eq!(rim.face, Some(Face::Back));
    // And a droplet acts as a lens: its centre shows a wider, inverted view,
    // here still the front face but from the other side of the axis.
    let (_, off) = tracer.trace(ray_to(0.4));
    assert!(off.entered_water && !off.ended_in_room);
    assert!(off.end_dir.x < 0.0, "a ray right of the axis is bent to the left");
}

/// At 35° the same geometry holds: a dry windshield shows only the front
/// face, through glass, parallel.
#[test]
fn a_dry_windshield_shows_the_front_face() {
    let sim = dry_sim(35.0);
    let view = View::windshield();
    let cuboid = Cuboid::test_pattern(64);
    let lin = cuboid.linear();
    let pane = pane_of(&sim, &view);
    let tracer = Tracer::new(&view, pane, &lin, |_, _| None);
    let mut on_pane = 0;
    for py in (0..395).step_by(20) {
        for px in (0..512).step_by(20) {
            let d = view.primary_ray(px as f32, py as f32, 512, 395);
            let (_, info) = tracer.trace(d);
            on_pane += info.hit_pane as u32;
            assert_eq!(info.face, Some(Face::Front));
            assert!((info.end_dir - d).length() < 1e-4);
        }
    }
    assert_eq!(on_pane, 26 * 20, "the windshield fills the frame");
}

/// The test pattern: each face its own colour, the labelled grid.
#[test]
fn test_pattern_faces_differ() {
    let c = Cuboid::test_pattern(64);
    let centre = |img: &RgbaImage| *img.get_pixel(img.width() / 8 + 2, 3);
    let colours: Vec<_> = Face::ALL.iter().map(|&f| centre(c.face(f))).collect();
    for a in 0..6 {
        for b in a + 1..6 {
            assert_ne!(colours[a], colours[b]);
        }
    }
    assert!(Cuboid::from_faces(std::array::from_fn(|_| RgbaImage::new(0, 4))).is_err());
}

/// The built-in scene: projected from the centre, brighter outside than in
/// the room by day, and lit windows and lamps by night.
#[test]
fn default_scene_reads_as_day_and_night() {
    let half = Vec3::new(800.0, 600.0, 1000.0);
    let day = StreetScene::new(TimeOfDay::Day, 400.0).cuboid(half, 128);
    let night = StreetScene::new(TimeOfDay::Night, 400.0).cuboid(half, 128);
    let mean = |img: &RgbaImage| {
        img.pixels()
            .map(|p| p[0] as f64 + p[1] as f64 + p[2] as f64)
            .sum::<f64>()
            / (3.0 * img.pixels().len() as f64)
    };
    let (df, db, nf) = (
        mean(day.face(Face::Front)),
        mean(day.face(Face::Back)),
        mean(night.face(Face::Front)),
    );
    assert!(df > 2.0 * db, "day: outside {df} brighter than the room {db}");
    assert!(df > 2.0 * nf, "night is darker: {nf} vs {df}");
    let bright = night.face(Face::Front).pixels().filter(|p| p[0] > 200).count();
    assert!(bright > 20, "lit windows and lamps at night: {bright} bright pixels");
    // Sizes: the front at full resolution, the others lower (§3.1).
    assert_eq!(day.face(Face::Front).width(), 128);
    assert!(day.face(Face::Back).width() < 128);
}
