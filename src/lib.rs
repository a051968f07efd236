//! rainpane: water droplets running down a glass pane, after Kaneda, Kagawa
//! and Yamashita, *Animation of Water Droplets on a Glass Plate*.
//!
//! - [`sim`]: the paper's §2, the lattice simulation, pure Rust.
//! - [`optics`]: the paper's §3, geometry and light, and the CPU reference renderer.
//! - [`app`]: what a pane is, whatever draws it (presets → view, saved
//!   states, the parameters' names and checks, the teaching views), pure.
//! - [`render`]: the GPU path on wgpu (no DOM), and a native offscreen renderer.
//! - `web` (wasm only): the browser glue, the only module that touches
//!   wasm-bindgen, web-sys and js-sys.

pub mod app;
pub mod optics;
pub mod render;
pub mod sim;

#[cfg(target_arch = "wasm32")]
pub mod web;
