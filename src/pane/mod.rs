//! What a pane is, whatever draws it: [`RainPane`] holds the simulation
//! with its preset, view (eye and lens), background, teaching view,
//! transparency, followed droplet, rained-on window and run log, and owns
//! their rules: parameters applied as one all-or-nothing step, the preset
//! switch, reset, saved states, replays. Beside it: the public parameters'
//! table, names and checks, the finger's geometry on the glass, the log and
//! its replay. Pure Rust over `sim` and `optics` (no wgpu, no browser, no
//! clock: time arrives as `dt` or from the caller's clock), so the page
//! (`web`), the still renderer (`bin/rainpane-still.rs`) and native tests
//! share it: a still and the page show the same picture for the same preset.

/// A refusal that is its own words (a `String` newtype): `Display` writes
/// them, and it is an `Error`.
macro_rules! words_error {
    ($t:ident) => {
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(&self.0)
            }
        }

        impl std::error::Error for $t {}
    };
}

pub mod background;
pub mod checks;
pub mod describe;
mod error;
pub mod finger;
pub mod follow;
pub mod frames;
pub mod hearing;
pub mod log_doc;
pub mod param_kinds;
pub mod param_modes;
pub mod param_table;
pub mod param_values;
pub mod plots;
pub mod preset_view;
mod rain_pane;
pub mod replay;
mod replayed;
pub mod reports;
mod run;
pub mod run_log;
mod settings;
pub mod spec;
pub mod state;
pub mod stats;
pub mod weathering;

pub use crate::optics::lattice_view::{self, ViewMode};
pub use background::{Background, VisitorBackground};
pub use error::PaneError;
pub use preset_view::view_for;
pub use rain_pane::{RainPane, DEFAULT_BACKGROUND, DEFAULT_PRESET, DEFAULT_SEED};
pub use replayed::ReplayFinished;
