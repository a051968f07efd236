//! rainpane: water droplets running down a glass pane, after Kaneda, Kagawa
//! and Yamashita, *Animation of Water Droplets on a Glass Plate*.
//!
//! - [`sim`]: the paper's §2, the lattice simulation, pure Rust.
//! - [`optics`]: the paper's §3, geometry and light, and the CPU reference renderer.
//! - [`render`]: the GPU path on wgpu (no DOM), and a native offscreen renderer.
//! - [`lattice_view`]: the mass and affinity as images (Figs. 8–10).
//! - `web` (wasm only): the browser glue, the only module that touches
//!   wasm-bindgen, web-sys and js-sys.

pub mod lattice_view;
pub mod optics;
pub mod render;
pub mod sim;

#[cfg(target_arch = "wasm32")]
pub mod web;
