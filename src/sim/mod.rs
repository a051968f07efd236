//! The paper's §2 as pure Rust: the lattice of Fig. 1, the affinity field,
//! the flow rules (eq. 1–7), the droplet shape (eq. 9–11), feeding, the
//! wipers of the later windshield paper, and the presets of the paper's
//! figures.
//!
//! No GPU, no browser, no clock: time arrives as `dt`, randomness from a seed.

mod affinity;
pub mod coating;
pub mod curve;
mod error;
pub mod film;
pub mod force;
mod params;
pub mod presets;
pub mod retention;
mod rng;
pub mod scenarios;
mod shape;
mod simulation;
pub mod sounds;
pub mod wiper;
mod wiper_mode;

pub use curve::{Curve, CurveAxis, Patch};
pub use error::SimError;
pub use film::Film;
pub use params::{Params, DEFAULT_PITCH_CM, MAX_TURN_DEG, MAX_WIND_KMH};
pub use presets::{Preset, Weathering};
pub use retention::Retention;
pub use rng::{hash01, mix64, Rng};
pub use shape::{cap_height, cap_volume, contact_radius, droplet_radius};
pub use simulation::{
    residual_mass, Candidate, Droplet, JournalMark, MoveEvent, Simulation, Source, MAX_POINTS, MAX_STEP_DT,
    MAX_SUBSTEP, SNAPSHOT_VERSION,
};
pub use wiper::{WiperBlade, WiperMode};
