//! Pass 4, only when the lens is out of focus at the glass or there is fog
//! or mist (`optics::compose`, `fs_compose` in shaders/pane.wgsl): the
//! water's picture alone into a half-float texture (`fs_layer`, over the
//! traced spans), its mip levels as far as the lens's widest disc at the
//! glass needs, then one full-screen pass laying it, the mist and the fog
//! over the pane without water (and over that gathered over the fog's cone,
//! which the dry pass draws with it). Otherwise the trace pass draws the
//! frame alone.

use super::mips::{Chain, MipMaker};
use super::resources::{
    cleared, colour_pass, extent, plain_texture, render_pipeline, texture_2d, write_texel_rows, PipelineSpec,
};
use super::WATER_FORMAT;
use crate::sim::Simulation;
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
    fn new(
        device: &wgpu::Device,
        maker: &MipMaker,
        sampler: &wgpu::Sampler,
        format: wgpu::TextureFormat,
        size: (u32, u32),
    ) -> Layers {
        let levels = 32 - size.0.max(size.1).max(1).leading_zeros();
        let tex = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("water picture"),
            size: extent(size),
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
struct FilmTexture {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    size: (u32, u32),
    /// The cover texels it holds.
    held: Vec<u8>,
}

pub(super) struct ComposePass {
    pipeline: wgpu::RenderPipeline,
    water_mips: MipMaker,
    pub(super) layers: Layers,
    film: Option<FilmTexture>,
    /// Bound where there is no film, and (in the passes that draw the
    /// water's picture) in the water's place.
    film_stand_in: wgpu::TextureView,
    pub(super) water_stand_in: wgpu::TextureView,
    /// The water picture's last level this frame uses.
    pub(super) water_last: u32,
}

impl ComposePass {
    pub(super) fn new(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        layout: &wgpu::BindGroupLayout,
        sampler: &wgpu::Sampler,
        format: wgpu::TextureFormat,
    ) -> ComposePass {
        let water_mips = MipMaker::new(device, WATER_FORMAT);
        ComposePass {
            pipeline: render_pipeline(
                device,
                layout,
                PipelineSpec::full_screen("layers", module, "fs_compose", &[format]),
            ),
            layers: Layers::new(device, &water_mips, sampler, format, (1, 1)),
            water_mips,
            film: None,
            film_stand_in: plain_texture(device, "film stand-in", FILM_FORMAT, (1, 1)),
            water_stand_in: plain_texture(device, "water stand-in", WATER_FORMAT, (1, 1)),
            water_last: 0,
        }
    }

    /// The layers at the target's new size.
    pub(super) fn resize(
        &mut self,
        device: &wgpu::Device,
        sampler: &wgpu::Sampler,
        format: wgpu::TextureFormat,
        size: (u32, u32),
    ) {
        self.layers = Layers::new(device, &self.water_mips, sampler, format, size);
    }

    /// The fog's and the mist's cover, or its stand-in.
    pub(super) fn film_view(&self) -> &wgpu::TextureView {
        self.film.as_ref().map_or(&self.film_stand_in, |f| &f.view)
    }

    /// Whether there is fog or mist to draw.
    pub(super) fn film_on(&self) -> bool {
        self.film.is_some()
    }

    /// Takes the fog's and the mist's cover from `sim`: whether the bind
    /// groups must be made again (the texture came, went or changed size),
    /// and whether the cover changed.
    pub(super) fn prepare_film(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        sim: &Simulation,
    ) -> (bool, bool) {
        let Some(bytes) = crate::optics::film::cover_texels(sim) else {
            let gone = self.film.take().is_some();
            return (gone, gone);
        };
        let size = (sim.width() as u32, sim.height() as u32);
        let max = device.limits().max_texture_dimension_2d;
        if size.0 > max || size.1 > max {
            let gone = self.film.take().is_some();
            return (gone, gone);
        }
        let mut rebind = false;
        if self.film.as_ref().map(|f| f.size) != Some(size) {
            let usage = wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST;
            let texture = texture_2d(device, "fog and mist", FILM_FORMAT, size, usage);
            let view = texture.create_view(&Default::default());
            self.film = Some(FilmTexture {
                texture,
                view,
                size,
                held: Vec::new(),
            });
            rebind = true;
        }
        let f = self.film.as_mut().expect("made above");
        // Only the rows whose cover changed (none while the fog stands).
        let row = 2 * size.0 as usize;
        let rows = if f.held.len() == bytes.len() {
            let differs = |r: &usize| bytes[r * row..(r + 1) * row] != f.held[r * row..(r + 1) * row];
            let first = (0..size.1 as usize).find(differs);
            first.map(|a| a..(0..size.1 as usize).rev().find(differs).unwrap_or(a) + 1)
        } else {
            Some(0..size.1 as usize)
        };
        let changed = rows.is_some();
        if let Some(rows) = rows {
            write_texel_rows(queue, &f.texture, &bytes, 2, size, rows.start as u32..rows.end as u32);
            f.held = bytes;
        }
        (rebind, changed)
    }

    /// The pass that draws the water's picture (the trace pass draws into it).
    pub(super) fn water_picture_pass<'e>(&self, enc: &'e mut wgpu::CommandEncoder) -> wgpu::RenderPass<'e> {
        let colour = [cleared(self.layers.chain.base(), wgpu::Color::TRANSPARENT)];
        colour_pass(enc, "water picture", &colour)
    }

    /// The water picture's levels, and the layers laid into `target` (with `bind`).
    pub(super) fn record_layers(
        &self,
        enc: &mut wgpu::CommandEncoder,
        bind: &wgpu::BindGroup,
        target: &wgpu::TextureView,
        clear: wgpu::Color,
    ) {
        self.layers
            .chain
            .record_to(&self.water_mips, enc, self.water_last as usize + 1);
        let colour = [cleared(target, clear)];
        let mut pass = colour_pass(enc, "layers", &colour);
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, bind, &[]);
        pass.draw(0..3, 0..1);
    }
}
