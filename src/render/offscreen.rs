//! A native offscreen renderer for tests, stills and benchmarks: its own
//! instance, adapter and device (any backend, software ones included, e.g.
//! lavapipe), under WebGL2's limits so that what passes here fits the
//! browser's fallback too.

use super::{RenderError, Renderer};
use crate::optics::{Cuboid, View};
use crate::sim::Simulation;
use image::RgbaImage;

pub struct Offscreen {
    renderer: Renderer,
    adapter_info: wgpu::AdapterInfo,
    target: Option<(wgpu::Texture, wgpu::TextureView, u32, u32)>,
    cuboid_version: Option<u64>,
}

const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

impl Offscreen {
    /// An error, not a panic, when no adapter exists.
    pub fn new() -> Result<Offscreen, RenderError> {
        pollster::block_on(Self::new_async())
    }

    async fn new_async() -> Result<Offscreen, RenderError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        desc.backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY);
        let instance = wgpu::Instance::new(desc);
        let adapter = instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: None,
                apply_limit_buckets: false,
            })
            .await
            .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let (device, queue) = adapter
            .request_device(&super::device_descriptor(&adapter))
            .await
            .map_err(|e| RenderError::Device(e.to_string()))?;
        let f32_ok = crate::render::caps_float32_supported(&adapter);
        Ok(Offscreen {
            renderer: Renderer::new(&device, &queue, FORMAT, f32_ok),
            adapter_info: adapter.get_info(),
            target: None,
            cuboid_version: None,
        })
    }

    /// The adapter in use (name, backend, device type).
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.adapter_info
    }

    pub fn renderer(&mut self) -> &mut Renderer {
        &mut self.renderer
    }

    /// Renders one frame of `sim` through `view` over `cuboid`, returning
    /// sRGB pixels.
    pub fn render(
        &mut self,
        sim: &Simulation,
        view: &View,
        cuboid: &Cuboid,
        width: u32,
        height: u32,
    ) -> Result<RgbaImage, RenderError> {
        self.draw(sim, view, cuboid, width, height)?;
        self.read()
    }

    /// Renders without reading back (for timing the GPU frame).
    pub fn draw(
        &mut self,
        sim: &Simulation,
        view: &View,
        cuboid: &Cuboid,
        width: u32,
        height: u32,
    ) -> Result<(), RenderError> {
        self.frame(sim, view, cuboid, (width, height), false).map(|_| ())
    }

    fn frame(
        &mut self,
        sim: &Simulation,
        view: &View,
        cuboid: &Cuboid,
        (width, height): (u32, u32),
        only_if_due: bool,
    ) -> Result<bool, RenderError> {
        let max = self.renderer.device().limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::BadSize { width, height, max });
        }
        if self.target.as_ref().map(|t| (t.2, t.3)) != Some((width, height)) {
            let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
            let tex = super::resources::texture_2d(self.renderer.device(), "offscreen", FORMAT, (width, height), usage);
            let view = tex.create_view(&Default::default());
            self.target = Some((tex, view, width, height));
        }
        // Upload the faces only when the cuboid changes.
        if self.cuboid_version != Some(cuboid.version()) {
            self.renderer.set_cuboid(cuboid);
            self.cuboid_version = Some(cuboid.version());
        }
        if self.renderer.size() != (width, height) {
            self.renderer.resize(width, height);
        }
        self.renderer.prepare(sim, view);
        if only_if_due && !self.renderer.due() {
            return Ok(false);
        }
        let (_, target, _, _) = self.target.as_ref().expect("made above");
        let mut enc = self
            .renderer
            .device()
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        self.renderer.render(&mut enc, target);
        self.renderer.queue().submit([enc.finish()]);
        Ok(true)
    }

    /// Draws only if the frame is due (`Renderer::due`), as a pane on a
    /// page does: the target keeps the last frame drawn otherwise. True if
    /// it drew; `read` then gives what the target shows.
    pub fn draw_if_due(
        &mut self,
        sim: &Simulation,
        view: &View,
        cuboid: &Cuboid,
        width: u32,
        height: u32,
    ) -> Result<bool, RenderError> {
        self.frame(sim, view, cuboid, (width, height), true)
    }

    /// Waits for the GPU to finish what was submitted.
    pub fn finish(&self) -> Result<(), RenderError> {
        self.renderer
            .device()
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| RenderError::Readback(e.to_string()))
    }

    /// What the target holds (the last frame drawn), as sRGB pixels.
    pub fn read(&mut self) -> Result<RgbaImage, RenderError> {
        let (tex, _, w, h) = self
            .target
            .as_ref()
            .ok_or(RenderError::Readback("nothing rendered".into()))?;
        let (w, h) = (*w, *h);
        let device = self.renderer.device();
        let mut enc = device.create_command_encoder(&Default::default());
        let capture = super::Capture::record(device, &mut enc, tex, (w, h), FORMAT);
        self.renderer.queue().submit([enc.finish()]);
        self.wait_for(&capture)
    }

    /// A capture's pixels, once the GPU has made them.
    pub fn wait_for(&self, capture: &super::Capture) -> Result<RgbaImage, RenderError> {
        let (tx, rx) = std::sync::mpsc::channel();
        capture.map(move |r| {
            let _ = tx.send(r);
        });
        self.finish()?;
        rx.recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let (w, h) = capture.size();
        let data = capture
            .rgba()
            .ok_or(RenderError::Readback("the read-back was not mapped".into()))?;
        let img = RgbaImage::from_raw(w, h, data).ok_or(RenderError::Readback("a short read-back".into()))?;
        Ok(img)
    }
}
