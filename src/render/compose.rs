//! The picture in layers (`optics::compose`, `fs_compose` in
//! shaders/pane.wgsl), drawn only when the lens is out of focus at the
//! glass or there is fog or mist: the water's picture alone into a
//! half-float texture (`fs_layer`, over the traced tiles), its mip levels
//! as far as the lens's widest disc at the glass needs, then one full-screen
//! pass laying it, the mist and the fog over the pane without water (and
//! that gathered over the fog's cone, drawn with it by `fs_dry_wide`).
//! Otherwise the frame is the copy and the tiles, as before.

use super::mips::{Chain, MipMaker};
use super::*;

/// The water's picture: premultiplied linear colour and cover, filterable
/// and renderable on WebGPU and WebGL2 (EXT_color_buffer_half_float /
/// _float, which the caps pass already needs).
pub(super) const WATER_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;
/// The fog's and the mist's cover, a texel a lattice point.
pub(super) const FILM_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rg8Unorm;

/// The layers' textures at the target's size.
pub(super) struct Layers {
    /// Every level, for `fs_compose`.
    pub(super) water: wgpu::TextureView,
    chain: Chain,
    /// The pane without water gathered over the fog's cone.
    pub(super) wide: wgpu::TextureView,
}

impl Layers {
    pub(super) fn new(
        device: &wgpu::Device,
        maker: &MipMaker,
        sampler: &wgpu::Sampler,
        format: wgpu::TextureFormat,
        size: (u32, u32),
    ) -> Layers {
        let levels = 32 - size.0.max(size.1).max(1).leading_zeros();
        let tex = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("water picture"),
            size: wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: 1,
            },
            mip_level_count: levels,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: WATER_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        });
        Layers {
            water: tex.create_view(&Default::default()),
            chain: Chain::new(device, maker, &tex, 0, levels, sampler),
            wide: plain_texture(device, "through the fog", format, size),
        }
    }
}

/// The cover texture and its size in texels.
pub(super) struct FilmTexture {
    texture: wgpu::Texture,
    pub(super) view: wgpu::TextureView,
    size: (u32, u32),
}

impl Renderer {
    /// Takes the fog's and the mist's cover from `sim`; true if the bind
    /// groups must be made again (the texture came, went or changed size).
    pub(super) fn update_film(&mut self, sim: &Simulation) -> bool {
        let Some(bytes) = crate::optics::film::cover_texels(sim) else {
            return self.film.take().is_some();
        };
        let size = (sim.width() as u32, sim.height() as u32);
        let max = self.device.limits().max_texture_dimension_2d;
        if size.0 > max || size.1 > max {
            return self.film.take().is_some();
        }
        let mut rebind = false;
        if self.film.as_ref().map(|f| f.size) != Some(size) {
            let usage = wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST;
            let texture = texture_2d(&self.device, "fog and mist", FILM_FORMAT, size, usage);
            let view = texture.create_view(&Default::default());
            self.film = Some(FilmTexture { texture, view, size });
            rebind = true;
        }
        let f = self.film.as_ref().expect("made above");
        self.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &f.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &bytes,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(2 * size.0),
                rows_per_image: Some(size.1),
            },
            wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: 1,
            },
        );
        rebind
    }

    /// The water's picture over the tiles, its levels, and the layers laid
    /// into `target`.
    pub(super) fn record_layers(&self, enc: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        let attach = |view, clear| {
            [Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(clear),
                    store: wgpu::StoreOp::Store,
                },
            })]
        };
        {
            let colour = attach(self.layers.chain.base(), wgpu::Color::TRANSPARENT);
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("water picture"),
                color_attachments: &colour,
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            if !self.span_corners.is_empty() {
                pass.set_pipeline(self.traced.get(super::variants::Traced::Layer, self.parts));
                pass.set_bind_group(0, &self.pane_bind, &[]);
                pass.set_vertex_buffer(0, self.spans.slice(..));
                pass.draw(0..self.span_corners.len() as u32, 0..1);
            }
        }
        self.layers
            .chain
            .record_to(&self.water_mips, enc, self.water_last as usize + 1);
        let clear = if self.transparent {
            wgpu::Color::TRANSPARENT
        } else {
            wgpu::Color::BLACK
        };
        let colour = attach(target, clear);
        let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("layers"),
            color_attachments: &colour,
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.compose_pipeline);
        pass.set_bind_group(0, &self.compose_bind, &[]);
        pass.draw(0..3, 0..1);
    }
}
