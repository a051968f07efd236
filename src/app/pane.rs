//! A preset as a pane shows it: its view (eye and lens), its background's
//! rules, and the same preset again from a seed.

use crate::optics::{StreetScene, TimeOfDay, View};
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
        Preset::Rain => View::windowpane().focused_on_glass(RAIN_APERTURE_CM),
        _ => View::windowpane(),
    }
}

/// The eye's height above the street (cm): a driver's for the windshield,
/// an upstairs window's for the others.
pub fn eye_height(preset: Preset) -> f32 {
    if preset == Preset::Fig12 {
        120.0
    } else {
        400.0
    }
}

/// What lies behind the pane.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Background {
    /// The built-in street by day or by night.
    Day,
    Night,
    /// The test pattern.
    Test,
    /// The visitor's six cube faces.
    Photos,
    /// A 360° panorama.
    Panorama,
    /// One photo.
    Photo,
    /// A video, the webcam, a page element.
    Video,
}

impl Background {
    pub const ALL: [Background; 7] = [
        Background::Day,
        Background::Night,
        Background::Test,
        Background::Photos,
        Background::Panorama,
        Background::Photo,
        Background::Video,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Background::Day => "day",
            Background::Night => "night",
            Background::Test => "test",
            Background::Photos => "photos",
            Background::Panorama => "panorama",
            Background::Photo => "photo",
            Background::Video => "video",
        }
    }

    /// The backgrounds a page may ask for by name (`scene`): the built-in
    /// ones, and a panorama or a photo (once one is loaded).
    pub fn from_name(name: &str) -> Option<Background> {
        Self::ALL
            .into_iter()
            .filter(|b| !matches!(b, Background::Photos | Background::Video))
            .find(|b| b.name() == name)
    }

    /// The built-in street it shows for `preset`, if it is one.
    pub fn street(self, preset: Preset) -> Option<StreetScene> {
        let time = match self {
            Background::Day => TimeOfDay::Day,
            Background::Night => TimeOfDay::Night,
            _ => return None,
        };
        Some(StreetScene::new(time, eye_height(preset)))
    }

    /// Whether it must be made again when the pane goes from preset `from`
    /// to `to`: the street where the eye's height changes, a photo (which is
    /// projected from the eye) wherever the eye moves.
    pub fn again_for(self, from: Preset, to: Preset) -> bool {
        match self {
            Background::Day | Background::Night => eye_height(from) != eye_height(to),
            Background::Photo => view_for(from).camera.eye != view_for(to).camera.eye,
            _ => false,
        }
    }
}

/// `preset` again from `seed`, keeping the parameters `params` (those set
/// on the running pane).
pub fn reset(preset: Preset, seed: u64, params: Params) -> Result<Simulation, SimError> {
    let mut sim = preset.build(seed);
    sim.set_params(params)?;
    Ok(sim)
}
