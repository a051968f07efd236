//! The teaching views (Figs. 8–10): the lattice's mass or affinity as an
//! image, drawn point for point.

use super::{f32s, texture_2d, Renderer, ViewMode};
use crate::lattice_view;
use crate::sim::Simulation;

impl Renderer {
    /// The lattice image for the mass or affinity view, uploaded.
    pub(super) fn update_lattice(&mut self, sim: &Simulation, encode: f32) {
        match self.mode {
            ViewMode::Mass => lattice_view::mass_rgba(sim, &mut self.lattice_pixels),
            _ => lattice_view::affinity_rgba(sim, &mut self.lattice_pixels),
        }
        let lsize = (sim.width() as u32, sim.height() as u32);
        if self.lattice_tex.as_ref().map(|t| t.2) != Some(lsize) {
            let usage = wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST;
            let tex = texture_2d(
                &self.device,
                "lattice",
                wgpu::TextureFormat::Rgba8UnormSrgb,
                lsize,
                usage,
            );
            let view = tex.create_view(&Default::default());
            let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("lattice"),
                layout: &self.lattice_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: self.lattice_uniforms.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::TextureView(&view),
                    },
                ],
            });
            self.lattice_tex = Some((tex, bind, lsize));
        }
        let (tex, _, _) = self.lattice_tex.as_ref().expect("made above");
        self.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: tex,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &self.lattice_pixels,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * lsize.0),
                rows_per_image: Some(lsize.1),
            },
            wgpu::Extent3d {
                width: lsize.0,
                height: lsize.1,
                depth_or_array_layers: 1,
            },
        );
        self.queue.write_buffer(
            &self.lattice_uniforms,
            0,
            &f32s(&[
                self.width as f32,
                self.height as f32,
                lsize.0 as f32,
                lsize.1 as f32,
                encode,
                0.0,
                0.0,
                0.0,
            ]),
        );
    }
}
