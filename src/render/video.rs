//! A moving background on the GPU: a video's frames, the webcam or a page
//! element copied straight into a texture (`copyExternalImageToTexture` on
//! WebGPU, `texSubImage2D` from the element on WebGL2, both through wgpu),
//! then its mip levels made by `shaders/mip.wgsl`. The pane shader looks it
//! up by direction from the eye as `optics::backgrounds::PhotoLook` does for
//! a still photo, the levels standing in for its pyramid.

use super::mips::{Chain, MipMaker};
use super::resources::write_texels;
use crate::optics::backgrounds::photo_levels;

/// A video, the webcam or a page element behind the pane, its frames
/// copied in as they come.
pub(super) struct VideoTexture {
    pub(super) texture: wgpu::Texture,
    /// Every level, for the pane shader.
    pub(super) view: wgpu::TextureView,
    chain: Chain,
    pub(super) size: (u32, u32),
    pub(super) mips: u32,
    /// Tangent of half the horizontal field of view.
    pub(super) tan_x: f32,
    /// A new frame arrived: the levels (and the pane without water) are due.
    pub(super) stale: bool,
}

/// The video texture's format: sRGB, so sampling and mip making are in linear light.
pub const VIDEO_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

impl VideoTexture {
    pub(super) fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        fov_deg: f32,
        sampler: &wgpu::Sampler,
        maker: &MipMaker,
    ) -> VideoTexture {
        let limit = device.limits().max_texture_dimension_2d;
        let size = (width.clamp(1, limit), height.clamp(1, limit));
        let mips = photo_levels(size.0, size.1);
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("video background"),
            size: wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: 1,
            },
            mip_level_count: mips,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: VIDEO_FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_DST
                | wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let chain = Chain::new(device, maker, &texture, 0, mips, sampler);
        VideoTexture {
            texture,
            view,
            chain,
            size,
            mips,
            tan_x: (0.5 * fov_deg).to_radians().tan(),
            stale: true,
        }
    }

    /// Level 0 from RGBA bytes (a still image, or native tests).
    pub(super) fn upload(&mut self, queue: &wgpu::Queue, rgba: &[u8]) {
        let (w, h) = self.size;
        if rgba.len() != (w * h * 4) as usize {
            return;
        }
        write_texels(queue, &self.texture, rgba, 4, self.size);
        self.stale = true;
    }

    /// Makes every level from the one above it.
    pub(super) fn make_levels(&mut self, enc: &mut wgpu::CommandEncoder, maker: &MipMaker) {
        self.chain.record(maker, enc);
        self.stale = false;
    }
}
