//! The CPU reference's anti-aliasing (`optics::sampling`) against the
//! ground truth of the paper's own optics: the same frame with 4 × 4 rays
//! a pixel averaged in linear light, the error measured as
//! `optics::image_error` measures it. At 320 × 180 on the default street,
//! for the rained-on window, the windshield of Fig. 12 and the same with
//! its wipers mid-sweep: at most a mean of 2.5/255, a 99th percentile of
//! 24/255 and 2 % of pixels off by more than 16/255, where one ray a pixel
//! is several times further off.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::optics::image_error::ImageError;
use rainpane::optics::{render_reference, render_reference_sampled, Sampling};
use rainpane::pane::param_values::Value;
use rainpane::pane::{Background, RainPane};
use rainpane::sim::Preset;

/// The pane as `rainpane-still --preset P --scene day` makes it.
fn pane(preset: Preset) -> RainPane {
    let mut pane = RainPane::new(preset, 1, Background::Test).unwrap();
    pane.weather_now();
    pane.set_params(vec![("scene".into(), Value::Text("day".into()))])
        .unwrap();
    pane.finish_scene();
    pane.step((preset.showcase_seconds() * 60.0).round() as usize).unwrap();
    pane
}

fn check(preset: Preset) {
    measure(&pane(preset), preset.name());
}

fn measure(pane: &RainPane, name: &str) {
    let (sim, view, cuboid) = (pane.simulation(), pane.preset_view(), pane.cuboid());
    let (w, h) = (320, 180);
    let truth = render_reference_sampled(sim, view, cuboid, None, w, h, Sampling::Grid(4));
    let centre = ImageError::between(&render_reference(sim, view, cuboid, w, h), &truth).unwrap();
    let aa = render_reference_sampled(sim, view, cuboid, None, w, h, Sampling::Antialiased);
    let aa = ImageError::between(&aa, &truth).unwrap();
    eprintln!("{name}: one ray {centre}; anti-aliased {aa}");
    assert!(
        centre.mean > 2.0 && centre.over16 > 0.04,
        "{name}: one ray a pixel is off ({centre})"
    );
    assert!(
        aa.mean <= 2.5 && aa.p99 <= 24.0 && aa.over16 <= 0.02,
        "{name}: anti-aliased {aa}"
    );
}

#[test]
fn the_rained_on_window_is_close_to_its_ground_truth() {
    check(Preset::Rain);
}

#[test]
fn the_windshield_is_close_to_its_ground_truth() {
    check(Preset::Fig12);
}

#[test]
fn the_wiper_blades_are_close_to_their_ground_truth() {
    let mut pane = RainPane::new(Preset::Fig12, 1, Background::Test).unwrap();
    pane.set_params(vec![
        ("scene".into(), Value::Text("day".into())),
        ("wiper".into(), Value::Text("high".into())),
    ])
    .unwrap();
    pane.finish_scene();
    pane.step((7.75f32 * 60.0).round() as usize).unwrap();
    assert!(!pane.simulation().wiper_blades().is_empty());
    measure(&pane, "fig12 with the wipers on high");
}

#[test]
fn one_ray_a_pixel_is_the_reference_bit_for_bit() {
    let pane = pane(Preset::Fig12);
    let (sim, view, cuboid) = (pane.simulation(), pane.preset_view(), pane.cuboid());
    let one = render_reference(sim, view, cuboid, 96, 54);
    assert_eq!(
        one,
        render_reference_sampled(sim, view, cuboid, None, 96, 54, Sampling::Centre)
    );
    assert_eq!(
        one,
        render_reference_sampled(sim, view, cuboid, None, 96, 54, Sampling::Grid(1))
    );
}

#[test]
fn grids_outside_one_to_sixteen_are_refused_by_name() {
    for bad in ["0", "17", "x", "NaN", "-1", "2.5", ""] {
        let e = Sampling::parse_grid(bad).unwrap_err();
        assert!(e.contains("1..=16"), "{bad:?}: {e}");
    }
    assert_eq!(Sampling::parse_grid("16"), Ok(Sampling::Grid(16)));
    assert!(Sampling::grid(0).is_err() && Sampling::grid(17).is_err());
}

#[test]
fn the_measure_counts_what_it_says() {
    let a = image::RgbaImage::from_pixel(10, 10, image::Rgba([100, 100, 100, 255]));
    assert_eq!(
        ImageError::between(&a, &a).unwrap(),
        ImageError {
            mean: 0.0,
            p99: 0.0,
            over16: 0.0
        }
    );
    // Three pixels of a hundred off by 30 in every channel, one by 3 in one channel.
    let mut b = a.clone();
    for x in 0..3 {
        b.put_pixel(x, 0, image::Rgba([130, 130, 130, 255]));
    }
    b.put_pixel(5, 5, image::Rgba([103, 100, 100, 255]));
    let e = ImageError::between(&a, &b).unwrap();
    assert!((e.mean - (3.0 * 30.0 + 1.0) / 100.0).abs() < 1e-9, "{e:?}");
    assert_eq!(e.over16, 0.03);
    assert_eq!(e.p99, 30.0);
    assert!(ImageError::between(&a, &image::RgbaImage::new(5, 5)).is_err());
}

/// A footprint's share of a pixel (`optics::coverage::cover`) against the
/// share counted on a fine grid over the pixel's parallelogram on the
/// glass, for rims crossing the pixel at every angle and pixels sheared as
/// an oblique view shears them, and for drops smaller than the pixel; and
/// the moved ray lands inside the footprint.
#[test]
fn a_footprints_share_of_a_pixel_is_the_share_it_covers() {
    use glam::Vec2;
    use rainpane::optics::caps::Cap;
    use rainpane::optics::coverage::{cover, PixelOnGlass};
    let counted = |cap: &Cap, px: &PixelOnGlass| {
        let n = 200;
        let mut inside = 0;
        for j in 0..n {
            for i in 0..n {
                let (x, y) = ((i as f32 + 0.5) / n as f32 - 0.5, (j as f32 + 0.5) / n as f32 - 0.5);
                let q = px.p + x * px.e1 + y * px.e2;
                inside += ((q - Vec2::new(cap.a, cap.b)).length() <= cap.foot) as u32;
            }
        }
        inside as f32 / (n * n) as f32
    };
    let mut worst: f32 = 0.0;
    for (k, shear) in [0.0f32, 0.3, 0.6].iter().enumerate() {
        for step in 0..24 {
            let angle = step as f32 * std::f32::consts::TAU / 24.0;
            for offset in [-0.4f32, -0.15, 0.0, 0.2, 0.45] {
                // A drop 0.5 cm across; the pixel 0.04 cm wide, its centre
                // `offset` pixels from the rim.
                let cap = Cap::new(3.0, 2.0, 0.3, 1.2);
                let e1 = Vec2::new(0.04, 0.0);
                let e2 = Vec2::new(shear * 0.04, 0.04 + 0.01 * k as f32);
                let dir = Vec2::new(angle.cos(), angle.sin());
                let pixel = PixelOnGlass {
                    p: Vec2::new(cap.a, cap.b) + dir * (cap.foot + offset * 0.04),
                    e1,
                    e2,
                };
                let c = cover(&cap, &pixel);
                let truth = counted(&cap, &pixel);
                worst = worst.max((c.share - truth).abs());
                if c.share > 0.0 && c.share < 1.0 {
                    let q = pixel.p + c.offset.x * e1 + c.offset.y * e2;
                    assert!(
                        (q - Vec2::new(cap.a, cap.b)).length() <= cap.foot,
                        "moved ray off the drop"
                    );
                }
            }
        }
    }
    assert!(worst < 0.05, "share off by {worst}");
    // A drop a tenth of the pixel across, inside it: its area's share.
    let tiny = Cap::new(1.0, 1.0, 0.002, 1.2);
    let pixel = PixelOnGlass {
        p: Vec2::new(1.001, 1.0),
        e1: Vec2::new(0.04, 0.0),
        e2: Vec2::new(0.0, 0.04),
    };
    let c = cover(&tiny, &pixel);
    assert!((c.share - counted(&tiny, &pixel)).abs() < 0.002, "{}", c.share);
}

/// The GPU's way (`Sampling::Covered`): nearer the truth than one ray a
/// pixel, and its figures printed beside the grid's.
#[test]
fn covered_pixels_are_nearer_the_truth_than_one_ray() {
    let pane = pane(Preset::Rain);
    let (sim, view, cuboid) = (pane.simulation(), pane.preset_view(), pane.cuboid());
    let (w, h) = (320, 180);
    let truth = render_reference_sampled(sim, view, cuboid, None, w, h, Sampling::Grid(4));
    let off =
        |s: Sampling| ImageError::between(&render_reference_sampled(sim, view, cuboid, None, w, h, s), &truth).unwrap();
    let (one, covered) = (off(Sampling::Centre), off(Sampling::Covered));
    eprintln!("rain: one ray {one}; covered {covered}");
    assert!(
        covered.mean < 0.6 * one.mean && covered.p99 < 0.5 * one.p99 && covered.over16 < 0.5 * one.over16,
        "covered {covered}, one ray {one}"
    );
}
