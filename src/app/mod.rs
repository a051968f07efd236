//! What a pane is, whatever draws it: a preset's view, eye and lens, the
//! background's rules, the saved-state framing, a reset that keeps the
//! parameters, the finger's geometry on the glass, a run's log and its
//! replay, the teaching views, and the public parameters' names and checks.
//! Pure Rust over `sim` and `optics` (no wgpu, no browser), so the page
//! (`web`), the still renderer (`bin/rainpane-still.rs`) and native tests
//! share it: a still and the page show the same picture for the same preset.

pub mod finger;
pub mod lattice_view;
pub mod pane;
pub mod param_table;
pub mod params;
pub mod replay;
pub mod run_log;
pub mod spec;
pub mod state;

pub use pane::{view_for, Background};

/// Which picture a pane draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewMode {
    /// The view through the pane (§3).
    Rendered,
    /// The lattice's mass as grey levels (Figs. 8–10).
    Mass,
    /// The affinity field, water drawn over it.
    Affinity,
}

impl ViewMode {
    pub const ALL: [ViewMode; 3] = [ViewMode::Rendered, ViewMode::Mass, ViewMode::Affinity];

    /// The name the page and the still renderer use.
    pub fn name(self) -> &'static str {
        match self {
            ViewMode::Rendered => "rendered",
            ViewMode::Mass => "mass",
            ViewMode::Affinity => "affinity",
        }
    }

    pub fn from_name(name: &str) -> Option<ViewMode> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}
