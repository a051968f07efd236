//! The teaching views (Figs. 8–10): the lattice's mass or affinity as an
//! image made on the CPU (`optics::lattice_view`), drawn point for point and
//! letterboxed (shaders/lattice.wgsl) instead of the view through the pane.

use super::resources::{
    bind_group, cleared, colour_pass, render_pipeline, shader_module, texture_2d, texture_entry, uniform_buffer,
    uniform_entry, write_texels, PipelineSpec,
};
use super::uniforms::LatticeUniforms;
use super::{ViewMode, LATTICE_WGSL};
use crate::optics::lattice_view;
use crate::sim::Simulation;

pub(super) struct LatticePass {
    /// Made when first drawn or ahead (`make`): a pane that starts in the
    /// view through the glass does not wait for it.
    pipeline: Option<wgpu::RenderPipeline>,
    format: wgpu::TextureFormat,
    layout: wgpu::BindGroupLayout,
    uniforms: wgpu::Buffer,
    /// The image's texture, its bind group and size (points), once made.
    image: Option<(wgpu::Texture, wgpu::BindGroup, (u32, u32))>,
    pixels: Vec<u8>,
}

impl LatticePass {
    pub(super) fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> LatticePass {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("lattice"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::FRAGMENT), texture_entry(1, false)],
        });
        LatticePass {
            pipeline: None,
            format,
            layout,
            uniforms: uniform_buffer::<LatticeUniforms>(device, "lattice uniforms"),
            image: None,
            pixels: Vec::new(),
        }
    }

    /// Makes its pipeline if it is not yet.
    pub(super) fn make(&mut self, device: &wgpu::Device) {
        if self.pipeline.is_some() {
            return;
        }
        let module = shader_module(device, "lattice.wgsl", LATTICE_WGSL);
        let targets = [self.format];
        let spec = PipelineSpec::full_screen("lattice", &module, "fs", &targets);
        self.pipeline = Some(render_pipeline(device, &self.layout, spec));
    }

    /// Whether its pipeline is made.
    pub(super) fn made(&self) -> bool {
        self.pipeline.is_some()
    }

    /// The image for `mode` (mass, or affinity), uploaded for a target of
    /// `size` (`encode`: the shader encodes sRGB).
    pub(super) fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        sim: &Simulation,
        mode: ViewMode,
        size: (u32, u32),
        encode: bool,
    ) {
        self.make(device);
        match mode {
            ViewMode::Mass => lattice_view::mass_rgba(sim, &mut self.pixels),
            _ => lattice_view::affinity_rgba(sim, &mut self.pixels),
        }
        let points = (sim.width() as u32, sim.height() as u32);
        if self.image.as_ref().map(|t| t.2) != Some(points) {
            let usage = wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST;
            let tex = texture_2d(device, "lattice", wgpu::TextureFormat::Rgba8UnormSrgb, points, usage);
            let view = tex.create_view(&Default::default());
            let bind = bind_group(device, "lattice", &self.layout, &self.uniforms, &[&view]);
            self.image = Some((tex, bind, points));
        }
        let (tex, _, _) = self.image.as_ref().expect("made above");
        write_texels(queue, tex, &self.pixels, 4, points);
        let u = LatticeUniforms {
            sizes: [size.0 as f32, size.1 as f32, points.0 as f32, points.1 as f32],
            misc: [if encode { 1.0 } else { 0.0 }, 0.0, 0.0, 0.0],
        };
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&u));
    }

    /// Whether `prepare` has made an image to draw.
    pub(super) fn ready(&self) -> bool {
        self.image.is_some()
    }

    /// The image into `target`, cleared to `clear` around it.
    pub(super) fn record(&self, enc: &mut wgpu::CommandEncoder, target: &wgpu::TextureView, clear: wgpu::Color) {
        let (Some((_, bind, _)), Some(pipeline)) = (&self.image, &self.pipeline) else {
            return;
        };
        let colour = [cleared(target, clear)];
        let mut pass = colour_pass(enc, "lattice", &colour);
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind, &[]);
        pass.draw(0..3, 0..1);
    }
}
