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
