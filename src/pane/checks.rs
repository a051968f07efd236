//! The names and numbers a host hands a pane to start or restart it,
//! checked: a preset's name, a built-in scene's, a seed. A refusal names
//! the value and what was expected.

use super::error::{refuse, PaneError};
use super::Background;
use crate::sim::Preset;

pub use super::param_table::MAX_SEED;

/// A seed: a whole number in `0..=MAX_SEED`.
pub fn whole_seed(seed: f64) -> Option<u64> {
    (seed.is_finite() && seed >= 0.0 && seed.fract() == 0.0 && seed <= MAX_SEED).then_some(seed as u64)
}

pub fn seed_of(seed: f64) -> Result<u64, PaneError> {
    whole_seed(seed).map_or_else(
        || refuse(format!("seed = {seed} is invalid: expected a whole number >= 0")),
        Ok,
    )
}

/// One of the paper's figures (`fig8` … `fig12`) or `rain`.
pub fn preset_named(name: &str) -> Result<Preset, PaneError> {
    Preset::from_name(name).map_or_else(|| refuse(format!("unknown preset {name:?}")), Ok)
}

/// A scene the pane makes itself (not a visitor's photo or video).
pub fn built_in_scene(name: &str) -> Result<Background, PaneError> {
    Background::from_name(name)
        .filter(|b| b.built_in())
        .map_or_else(|| refuse(format!("scene {name:?}: expected day, night or test")), Ok)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_names_and_scenes_are_checked() {
        assert_eq!(seed_of(0.0), Ok(0));
        assert_eq!(seed_of(MAX_SEED), Ok(9_007_199_254_740_991));
        for bad in [-1.0, 0.5, f64::NAN, f64::INFINITY, MAX_SEED + 2.0] {
            assert!(seed_of(bad).unwrap_err().0.starts_with("seed = "), "{bad}");
        }
        assert_eq!(preset_named("fig12"), Ok(Preset::Fig12));
        assert_eq!(preset_named("fig99").unwrap_err().0, "unknown preset \"fig99\"");
        assert_eq!(built_in_scene("night"), Ok(Background::Night));
        assert!(built_in_scene("photo").is_err());
        assert!(built_in_scene("").is_err());
    }
}
