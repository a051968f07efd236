//! The view through curved glass (`optics::curved_slab`) against an
//! independent ray–cylinder refraction, the slab's lattice against the
//! simulation's, and the caps standing on the curve.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::gpu::diff;
use glam::{DVec3, Vec3};
use rainpane::optics::*;
use rainpane::sim::{Curve, CurveAxis, Params, Patch, Simulation};

fn bus(angle_deg: f32, radius_cm: f32) -> Params {
    Params {
        curve: Curve::Cylinder,
        curve_axis: CurveAxis::Down,
        curve_radius_cm: radius_cm,
        angle_deg,
        ..Params::paper_table1()
    }
}

fn car() -> Params {
    Params {
        curve: Curve::Windshield,
        curve_radius_cm: 150.0,
        crown_radius_cm: 600.0,
        angle_deg: 35.0,
        ..Params::paper_table1()
    }
}

/// Snell's law in vector form, f64: `d` unit, `n` unit facing `d`.
fn refract64(d: DVec3, n: DVec3, n1: f64, n2: f64) -> DVec3 {
    let eta = n1 / n2;
    let cos_i = -d.dot(n);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    assert!(k >= 0.0, "no total internal reflection on these rays");
    eta * d + (eta * cos_i - k.sqrt()) * n
}

/// Where the ray `o + t·d` meets the cylinder of radius `r` about the axis
/// along world `y` through `(0, ·, c)`, nearest on the eye's side.
fn cylinder_hit(o: DVec3, d: DVec3, c: f64, r: f64) -> DVec3 {
    // In the x–z plane: |(o + t d) − (0, c)|² = r².
    let (ox, oz) = (o.x, o.z - c);
    let a = d.x * d.x + d.z * d.z;
    let b = ox * d.x + oz * d.z;
    let cc = ox * ox + oz * oz - r * r;
    let disc = b * b - a * cc;
    assert!(disc >= 0.0);
    // From inside the cylinder (the room's side is inside: the glass bulges
    // out towards the street) the ray leaves through the far root.
    let t = (-b + disc.sqrt()) / a;
    o + t * d
}

/// A vertical bus window curved across, seen straight on: the tracer's ray
/// out of the glass against the two refractions worked out here, at three
/// points across the pane. A flat slab sends every ray out parallel to how
/// it came; the curved one bends a straight line of the scene, more towards
/// the edges.
#[test]
fn the_view_through_a_cylinder_bends_as_the_two_refractions_give() {
    let (r, thick) = (40.0f64, 0.5f64);
    let sim = Simulation::new(256, 198, bus(90.0, r as f32), 1).unwrap();
    let view = View::windowpane();
    assert_eq!(view.glass.thickness_cm as f64, thick);
    let cuboid = Cuboid::test_pattern(64);
    let lin = cuboid.linear();
    let pane = pane_of(&sim, &view);
    assert!(pane.curve.is_some());
    let tracer = Tracer::new(&view, pane, &lin, |_, _| None);
    let eye = view.camera.eye.as_dvec3();
    // The axis: R behind S2's centre, which is `thick` beyond S1's (the
    // world origin); at 90° the pane's normal is world +z.
    let axis_z = thick - r;
    let mut bends = Vec::new();
    for x in [-20.0f64, 0.0, 18.0] {
        let d = (DVec3::new(x, 4.0, 0.0) - eye).normalize();
        let (_, info) = tracer.trace(d.as_vec3());
        assert!(info.hit_pane && !info.entered_water && !info.ended_in_room);
        let p1 = cylinder_hit(eye, d, axis_z, r - thick);
        let n1 = DVec3::new(p1.x, 0.0, p1.z - axis_z).normalize();
        let g = refract64(d, -n1, 1.0, 1.5);
        let p2 = cylinder_hit(p1, g, axis_z, r);
        let n2 = DVec3::new(p2.x, 0.0, p2.z - axis_z).normalize();
        let out = refract64(g, -n2, 1.5, 1.0);
        let (end_dir, end_pos) = (info.end_dir.as_dvec3(), info.end_pos.as_dvec3());
        assert!(
            (end_pos - p2).length() < 1e-3,
            "x = {x}: leaves at {end_pos}, expected {p2}"
        );
        assert!(
            (end_dir - out).length() < 1e-4,
            "x = {x}: leaves along {end_dir}, expected {out}"
        );
        bends.push(d.angle_between(out));
    }
    eprintln!("bend of the line of sight (rad) at x = -20, 0, 18 cm: {bends:?}");
    assert!(bends[1] < 1e-5, "straight through the centre: {}", bends[1]);
    // A thin concentric shell is a weak lens: the line of sight turns by
    // a few tenths of a milliradian at these edges, more the further out.
    assert!(
        bends[0] > 2e-4 && bends[2] > 2e-4 && bends[0] > bends[2],
        "the edges bend: {bends:?}"
    );
}

/// The curved slab lays the lattice where the simulation does: S2's point
/// at each lattice point is the patch's, and back again.
#[test]
fn the_slab_and_the_simulation_agree_on_the_lattice() {
    let (w, h) = (120, 90);
    for p in [
        bus(60.0, 20.0),
        car(),
        Params {
            curve_axis: CurveAxis::Across,
            ..bus(60.0, 30.0)
        },
    ] {
        let patch = Patch::new(&p, w, h).unwrap();
        let slab = CurvedSlab::of(&p, 0.5).unwrap();
        let pitch = p.pitch_cm;
        for (i, j) in [(0, 0), (w - 1, 0), (60, 45), (17, h - 1), (w - 1, h - 1)] {
            let f = patch.frame(i, j);
            let (x, y) = (
                (i as f32 + 0.5) * pitch - 0.5 * w as f32 * pitch,
                (j as f32 + 0.5) * pitch - 0.5 * h as f32 * pitch,
            );
            let s2 = slab.from_lattice(x, y, 0.5);
            let expected = Vec3::new(f.point[0] as f32, f.point[1] as f32, f.point[2] as f32 + 0.5);
            assert!(
                (s2 - expected).length() < 1e-4,
                "{:?} ({i}, {j}): {s2} vs {expected}",
                p.curve
            );
            let (bx, by) = slab.to_lattice(s2);
            assert!(
                (bx - x).abs() < 1e-3 && (by - y).abs() < 1e-3,
                "back: ({bx}, {by}) vs ({x}, {y})"
            );
            // S1 lies the thickness in along S2's normal, on S1's own quadric.
            let s1 = slab.from_lattice(x, y, 0.0);
            let n = Vec3::new(f.normal[0] as f32, f.normal[1] as f32, f.normal[2] as f32);
            assert!((s2 - s1 - 0.5 * n).length() < 1e-4);
            let down = s1 + 2.0 * n;
            let t = slab.hit(down, -n, 0.0).expect("S1 below");
            assert!((t - 2.0).abs() < 2e-3, "S1 {t} cm below, expected 2");
            let (tx, ty) = slab.to_lattice(s1);
            assert!(
                (tx - x).abs() < 1e-3 && (ty - y).abs() < 1e-3,
                "{:?} S1 back: ({tx}, {ty}) vs ({x}, {y})",
                p.curve
            );
        }
    }
}

/// A droplet's cap stands on the curve: a ray straight down the normal at
/// the droplet's point enters its water, and one at the same lattice point
/// on the flat pane's plane would miss it where the glass has turned away.
#[test]
fn a_droplet_on_curved_glass_is_seen_where_it_stands() {
    let mut sim = Simulation::new(256, 198, bus(90.0, 40.0), 1).unwrap();
    let (i, j) = (30usize, 99usize);
    sim.add_water(i, j, 0.1).unwrap();
    let view = View::windowpane();
    let cuboid = Cuboid::test_pattern(64);
    let lin = cuboid.linear();
    let grids = SurfaceGrids::of(&sim, &view);
    let tracer = grids.tracer(&view, &lin, &sim, &cuboid);
    let pane = grids.pane;
    let pitch = sim.params().pitch_cm;
    let (a, b) = ((i as f32 + 0.5) * pitch, (j as f32 + 0.5) * pitch);
    let top = pane.to_world(a, b, 0.5);
    let d = (top - view.camera.eye).normalize();
    let (_, info) = tracer.trace(d);
    assert!(
        info.hit_pane && info.entered_water,
        "the ray to the droplet's centre meets its water"
    );
    let flat = Pane::new(90.0, pane.width_cm, pane.height_cm, 0.5).to_world(a, b, 0.5);
    assert!((flat - top).length() > 1.0, "the glass has turned: {flat} vs {top}");
}

/// A cylinder of very large radius and no water shows what the flat pane
/// shows, within the GPU/CPU tolerance (mean 2/255, 99th percentile 16/255).
#[test]
fn a_dry_cylinder_of_very_large_radius_shows_what_the_flat_pane_shows() {
    let view = View::windowpane();
    let cuboid = StreetScene::new(TimeOfDay::Day, 400.0).cuboid(view.cuboid_half_extents, 256);
    let picture = |p: Params| render_reference(&Simulation::new(256, 198, p, 1).unwrap(), &view, &cuboid, 256, 198);
    let flat = picture(Params::paper_table1());
    let curved = picture(bus(90.0, 1.0e6));
    let d = diff(&flat, &curved);
    let (mean, p99) = (d.mean, d.p99);
    eprintln!("a 10 km cylinder against the flat pane, dry: mean {mean:.3}/255, p99 {p99}/255");
    assert!(mean <= 2.0 && p99 <= 16, "mean {mean}, p99 {p99}");
}
