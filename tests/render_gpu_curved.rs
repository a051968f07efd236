//! The GPU path against the CPU reference through curved glass
//! (`optics::curved_slab`, `shaders/pane/curve.wgsl`): a bus's window, a
//! windshield, and the car from the driver's seat with its body round the
//! glass; the same tolerance as `tests/render_gpu.rs`.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::gpu::{compare, day, sim_after};

use rainpane::optics::{Cuboid, View};
use rainpane::sim::{Curve, CurveAxis, Params, Preset, Simulation};

/// `preset` on curved glass from the start, after `seconds`.
fn curved_after(preset: Preset, curve: Params, seconds: f32) -> Simulation {
    let mut sim = preset.build(1);
    let p = sim.params().clone();
    sim.set_params(Params {
        curve: curve.curve,
        curve_radius_cm: curve.curve_radius_cm,
        curve_axis: curve.curve_axis,
        crown_radius_cm: curve.crown_radius_cm,
        ..p
    })
    .unwrap();
    for _ in 0..(seconds * 60.0) as usize {
        sim.step(1.0 / 60.0).unwrap();
    }
    sim
}

#[test]
fn gpu_matches_reference_through_a_bus_window_curved_across() {
    let bus = Params {
        curve: Curve::Cylinder,
        curve_axis: CurveAxis::Down,
        curve_radius_cm: 40.0,
        ..Params::paper_table1()
    };
    let sim = curved_after(Preset::Fig11, bus, 12.0);
    let view = View::windowpane();
    compare("fig11-bus-day", &sim, &view, &day(&view, 400.0));
}

#[test]
fn gpu_matches_reference_through_a_windshield_curved_both_ways() {
    let car = Params {
        curve: Curve::Windshield,
        curve_radius_cm: 150.0,
        crown_radius_cm: 600.0,
        ..Params::paper_table1()
    };
    let sim = curved_after(Preset::Fig12, car, 6.0);
    compare("fig12-car-test", &sim, &View::windshield(), &Cuboid::test_pattern(256));
}

#[test]
fn gpu_matches_reference_from_the_drivers_seat() {
    let sim = sim_after(Preset::Car, 4.0);
    compare("car-driver-test", &sim, &View::driver(), &Cuboid::test_pattern(256));
}
