//! The pane shader's bindings (shaders/pane.wgsl), shared by the passes
//! that draw with it: the uniforms, the caps on S2 and S1, the faces and
//! their sampler, the pane without water, a video background, the water's
//! picture, the pane through the fog's cone, the fog and the mist, the
//! rays' way to S2 on curved glass.

use super::resources::{texture_entry, uniform_buffer, uniform_entry};
use super::uniforms::PaneUniforms;

/// The textures bound, in the shader's binding order after the uniforms
/// (binding 2, the faces, and 3, their sampler, come with them).
pub(super) struct PaneTextures<'a> {
    pub caps: &'a wgpu::TextureView,
    pub faces: &'a wgpu::TextureView,
    pub sampler: &'a wgpu::Sampler,
    pub dry: &'a wgpu::TextureView,
    pub video: &'a wgpu::TextureView,
    pub water: &'a wgpu::TextureView,
    pub wide: &'a wgpu::TextureView,
    pub film: &'a wgpu::TextureView,
    pub caps_in: &'a wgpu::TextureView,
    pub s2: &'a wgpu::TextureView,
}

pub(super) struct PaneBindings {
    pub(super) layout: wgpu::BindGroupLayout,
    uniforms: wgpu::Buffer,
    /// What the buffer holds: the same again is not written.
    written: std::cell::Cell<Option<PaneUniforms>>,
}

impl PaneBindings {
    pub(super) fn new(device: &wgpu::Device) -> PaneBindings {
        let mut faces = texture_entry(2, true);
        if let wgpu::BindingType::Texture { view_dimension, .. } = &mut faces.ty {
            *view_dimension = wgpu::TextureViewDimension::D2Array;
        }
        let entries = [
            uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT),
            texture_entry(1, false),
            faces,
            wgpu::BindGroupLayoutEntry {
                binding: 3,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
            texture_entry(4, false),
            texture_entry(5, true),
            texture_entry(6, true),
            texture_entry(7, false),
            texture_entry(8, true),
            texture_entry(9, false),
            texture_entry(10, false),
        ];
        PaneBindings {
            layout: device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("pane"),
                entries: &entries,
            }),
            uniforms: uniform_buffer::<PaneUniforms>(device, "pane uniforms"),
            written: std::cell::Cell::new(None),
        }
    }

    /// Writes `u` unless it is what the buffer holds; true if it wrote.
    pub(super) fn write(&self, queue: &wgpu::Queue, u: &PaneUniforms) -> bool {
        if self
            .written
            .get()
            .is_some_and(|w| bytemuck::bytes_of(&w) == bytemuck::bytes_of(u))
        {
            return false;
        }
        queue.write_buffer(&self.uniforms, 0, bytemuck::bytes_of(u));
        self.written.set(Some(*u));
        true
    }

    /// A bind group of these textures: none may be one the pass draws into.
    pub(super) fn group(&self, device: &wgpu::Device, label: &str, t: &PaneTextures) -> wgpu::BindGroup {
        let tex = |binding, view| wgpu::BindGroupEntry {
            binding,
            resource: wgpu::BindingResource::TextureView(view),
        };
        let entries = [
            wgpu::BindGroupEntry {
                binding: 0,
                resource: self.uniforms.as_entire_binding(),
            },
            tex(1, t.caps),
            tex(2, t.faces),
            wgpu::BindGroupEntry {
                binding: 3,
                resource: wgpu::BindingResource::Sampler(t.sampler),
            },
            tex(4, t.dry),
            tex(5, t.video),
            tex(6, t.water),
            tex(7, t.wide),
            tex(8, t.film),
            tex(9, t.caps_in),
            tex(10, t.s2),
        ];
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout: &self.layout,
            entries: &entries,
        })
    }
}
