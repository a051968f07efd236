//! A preset as a pane shows it: its view (eye and lens), the eye's height
//! over the street, and the same preset again from a seed.

use crate::optics::View;
use crate::sim::{Params, Preset, SimError, Simulation};

/// The `rain` preset's lens, cm: a phone's, wide open (the street soft, the
/// drops sharp).
pub const RAIN_APERTURE_CM: f32 = 0.4;

/// Front-face width of the built-in street at full resolution (texels).
pub const STREET_FRONT: u32 = 1024;

/// The view of `preset`: the paper's pinhole for its figures (the
/// windshield for Fig. 12); the rainy window as a camera sees it, focused on
/// the glass.
pub fn view_for(preset: Preset) -> View {
    match preset {
        Preset::Fig12 => View::windshield(),
        Preset::Car => View::driver(),
        Preset::Bus => View::passenger(),
        Preset::Rain => View::windowpane().focused_on_glass(RAIN_APERTURE_CM),
        _ => View::windowpane(),
    }
}

/// The eye's height above the street (cm): a driver's for the windshields,
/// a bus passenger's, an upstairs window's for the others.
pub fn eye_height(preset: Preset) -> f32 {
    match preset {
        Preset::Fig12 | Preset::Car => 120.0,
        Preset::Bus => 250.0,
        _ => 400.0,
    }
}

/// `preset` again from `seed`, keeping the parameters `params` (those set
/// on the running pane).
pub fn reset(preset: Preset, seed: u64, params: Params) -> Result<Simulation, SimError> {
    let mut sim = preset.build(seed);
    sim.set_params(params)?;
    Ok(sim)
}
