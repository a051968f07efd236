//! Pass 1: every wet point's cap (eq. 9–10) drawn as a quad into a
//! pane-space texture (`shaders/caps.wgsl`), a depth test on the cap's
//! height keeping the highest surface per texel: the union of §2.3. Two
//! layers: the droplets on S2 and those on the inner surface S1 (fog beaded
//! up, `Simulation::inside`), each drawn again only where its caps changed
//! (`caps_layer`).

use super::caps_layer::{CapsLayer, CAP_VERTEX_BYTES, CLEAR_VERTEX_BYTES};
use super::resources::{render_pipeline, shader_module, uniform_buffer, uniform_entry, PipelineSpec};
use super::uniforms::CapsUniforms;
use super::{CAPS_TEXELS_PER_POINT, CAPS_WGSL};
use crate::optics::{CapSet, Pane};

/// Height (cm) that maps to depth 0 in the caps pass; caps are well under it.
const CAPS_MAX_HEIGHT: f32 = 8.0;

pub(super) struct CapsPass {
    pipeline: wgpu::RenderPipeline,
    clear_pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind: wgpu::BindGroup,
    format: wgpu::TextureFormat,
    /// The droplets on S2.
    pub(super) outer: CapsLayer,
    /// The droplets on S1.
    pub(super) inner: CapsLayer,
    /// The caps texture's size (texels) and a texel's size (cm).
    pub(super) size: (u32, u32),
    pub(super) texel: (f32, f32),
    /// The uniforms the buffer holds.
    written: Option<CapsUniforms>,
    /// The texture's largest side: the device's limit, asked once (on
    /// WebGPU each ask is a round of calls into the browser).
    max_side: u32,
}

impl CapsPass {
    /// Rgba32Float where it is renderable (WebGPU; WebGL2 with
    /// EXT_color_buffer_float), else Rgba16Float: the caps are stored
    /// relative to their texel, so half floats keep their precision.
    pub(super) fn new(device: &wgpu::Device, float32: bool) -> CapsPass {
        let format = if float32 {
            wgpu::TextureFormat::Rgba32Float
        } else {
            wgpu::TextureFormat::Rgba16Float
        };
        let module = shader_module(device, "caps.wgsl", CAPS_WGSL);
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("caps"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT)],
        });
        let uniforms = uniform_buffer::<CapsUniforms>(device, "caps uniforms");
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("caps"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        let depth = |compare| wgpu::DepthStencilState {
            format: wgpu::TextureFormat::Depth32Float,
            depth_write_enabled: Some(true),
            depth_compare: Some(compare),
            stencil: Default::default(),
            bias: Default::default(),
        };
        let pipeline = render_pipeline(
            device,
            &layout,
            PipelineSpec {
                label: "caps",
                module: &module,
                vs: "vs",
                fs: "fs",
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: CAP_VERTEX_BYTES,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x4],
                })],
                constants: &[],
                targets: &[format],
                depth: Some(depth(wgpu::CompareFunction::Less)),
            },
        );
        let clear_pipeline = render_pipeline(
            device,
            &layout,
            PipelineSpec {
                label: "caps clear",
                module: &module,
                vs: "vs_clear",
                fs: "fs_clear",
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: CLEAR_VERTEX_BYTES,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x2],
                })],
                constants: &[],
                targets: &[format],
                depth: Some(depth(wgpu::CompareFunction::Always)),
            },
        );
        CapsPass {
            pipeline,
            clear_pipeline,
            uniforms,
            bind,
            format,
            outer: CapsLayer::new(device, format, "cap vertices"),
            inner: CapsLayer::new(device, format, "inner cap vertices"),
            size: (1, 1),
            texel: (1.0, 1.0),
            written: None,
            max_side: device.limits().max_texture_dimension_2d.min(2048),
        }
    }

    /// Plans the next draw of both layers for a lattice of `points`
    /// (`CAPS_TEXELS_PER_POINT` texels a point, within WebGL2's 2048); true
    /// when their textures are new (to bind again).
    pub(super) fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        points: (usize, usize),
        pane: &Pane,
        outer: &CapSet,
        inner: &CapSet,
        cover_reach: f32,
    ) -> bool {
        let max = self.max_side;
        self.size = (
            (points.0 as u32 * CAPS_TEXELS_PER_POINT).clamp(1, max),
            (points.1 as u32 * CAPS_TEXELS_PER_POINT).clamp(1, max),
        );
        let resized =
            self.outer.resize(device, self.format, self.size) | self.inner.resize(device, self.format, self.size);
        self.texel = (pane.width_cm / self.size.0 as f32, pane.height_cm / self.size.1 as f32);
        let pane_cm = (pane.width_cm, pane.height_cm);
        // Each texel nearest a footprint's point keeps its cap: half a
        // texel's diagonal; anti-aliased, as far as `cover_reach` too.
        let widen = (0.5 * self.texel.0.hypot(self.texel.1)).max(cover_reach);
        (self.outer.widen, self.inner.widen) = (widen, widen);
        self.outer.plan(device, queue, outer, pane_cm);
        self.inner.plan(device, queue, inner, pane_cm);
        let u = CapsUniforms {
            pane_texel: [pane.width_cm, pane.height_cm, self.texel.0, self.texel.1],
            misc: [CAPS_MAX_HEIGHT, widen, 0.0, 0.0],
        };
        if self.written != Some(u) {
            queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&u));
            self.written = Some(u);
        }
        resized
    }

    /// Records the planned draws, if any.
    pub(super) fn record(&mut self, enc: &mut wgpu::CommandEncoder) {
        for layer in [&mut self.outer, &mut self.inner] {
            layer.draw(enc, &self.pipeline, &self.clear_pipeline, &self.bind);
        }
    }

    /// Whether a draw is planned (the caps changed, or a texture is new).
    pub(super) fn planned(&self) -> bool {
        self.outer.planned() || self.inner.planned()
    }

    /// Nothing drawn this frame (the teaching views draw no caps).
    pub(super) fn skip(&mut self) {
        self.outer.drawn = 0;
        self.inner.drawn = 0;
    }

    /// Caps drawn in the last frame, on S2 and S1.
    pub(super) fn drawn(&self) -> u32 {
        self.outer.drawn + self.inner.drawn
    }
}
