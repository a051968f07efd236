//! Pure geometry and light (§3): the slab and the caps, Snell and Fresnel,
//! the cuboid look-up, the background textures and the CPU reference
//! renderer. glam and image only; no GPU, no browser.

pub mod backgrounds;
pub mod cap_set;
pub mod caps;
pub mod compose;
pub mod coverage;
pub mod cuboid;
pub mod curved_slab;
pub mod film;
pub mod footprints;
pub mod fresnel;
pub mod image_error;
pub mod lattice_view;
pub mod lens;
pub mod photos;
pub mod reference;
pub mod sampling;
pub mod scene;
pub mod scene_builder;
pub mod seen;
pub mod span_set;
pub mod test_pattern;
pub mod trace;
pub mod view;
pub mod wipers;

pub use backgrounds::BackgroundError;
pub use cap_set::{CapChange, CapSet};
pub use caps::{cap_of, caps_from_sim, Cap, CapGrid};
pub use cuboid::{Cuboid, CuboidError, Face, FACE_NAMES};
pub use curved_slab::CurvedSlab;
pub use lattice_view::ViewMode;
pub use reference::{
    pane_of, pane_point, pick, render_reference, render_reference_sampled, render_reference_video, SurfaceGrids,
};
pub use sampling::Sampling;
pub use scene::{StreetScene, TimeOfDay};
pub use span_set::SpanSet;
pub use trace::{Interface, Surface, TraceInfo, Tracer};
pub use view::{Camera, Glass, Pane, RayRule, View};
