//! rainpane: water droplets running down a glass pane, after Kaneda, Kagawa
//! and Yamashita, *Animation of Water Droplets on a Glass Plate*.
//!
//! - [`sim`]: the paper's §2, the lattice simulation, pure Rust.
//! - [`optics`]: the paper's §3, geometry and light, and the CPU reference renderer.
//! - [`pane`]: what a pane is and its rules, whatever draws it ([`pane::RainPane`]:
//!   presets → view, background, parameters as one step, saved states, the
//!   run's log and replay; the parameter table), pure.
//! - [`render`]: the GPU path on wgpu (no DOM), and a native offscreen renderer.
//! - `web` (wasm only): the browser glue, the only module that touches
//!   wasm-bindgen, web-sys and js-sys.

pub mod optics;
pub mod pane;
pub mod render;
pub mod sim;

#[cfg(target_arch = "wasm32")]
pub mod web;
