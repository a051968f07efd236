//! A frame read back by the CPU: pictures at any size (`Renderer::picture`,
//! the page's `toBlob`) and the native tests' and stills' read-backs. The
//! frame is drawn again from the same state into a texture of its own size
//! (not the canvas scaled), copied into a buffer with rows padded to 256
//! bytes, and handed out as RGBA once the buffer is mapped.

use super::Renderer;
use crate::optics::View;
use crate::sim::Simulation;

pub use crate::optics::reference::MAX_PICTURE;

/// A copy of a frame on its way to the CPU.
pub struct Capture {
    buffer: wgpu::Buffer,
    width: u32,
    height: u32,
    row: u32,
    bgra: bool,
}

impl Capture {
    /// Records the copy of `texture` (`width × height`, of `format`).
    pub(super) fn record(
        device: &wgpu::Device,
        enc: &mut wgpu::CommandEncoder,
        texture: &wgpu::Texture,
        (width, height): (u32, u32),
        format: wgpu::TextureFormat,
    ) -> Capture {
        let row = (4 * width).div_ceil(256) * 256;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("read-back"),
            size: u64::from(row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        enc.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(row),
                    rows_per_image: Some(height),
                },
            },
            super::resources::extent((width, height)),
        );
        let bgra = matches!(
            format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        );
        Capture {
            buffer,
            width,
            height,
            row,
            bgra,
        }
    }

    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Asks for the buffer to be mapped (after the copy was submitted);
    /// `done` is called once it is (the device must be polled for it).
    pub fn map(&self, done: impl FnOnce(Result<(), wgpu::BufferAsyncError>) + wgpu::WasmNotSend + 'static) {
        self.buffer.slice(..).map_async(wgpu::MapMode::Read, done);
    }

    /// The pixels as RGBA rows, top first, once mapped (None before).
    pub fn rgba(&self) -> Option<Vec<u8>> {
        let data = self.buffer.get_mapped_range(..).ok()?;
        let (w, row) = (4 * self.width as usize, self.row as usize);
        let mut out = Vec::with_capacity(w * self.height as usize);
        for y in 0..self.height as usize {
            out.extend_from_slice(&data[y * row..y * row + w]);
        }
        drop(data);
        self.buffer.unmap();
        if self.bgra {
            out.chunks_exact_mut(4).for_each(|p| p.swap(0, 2));
        }
        Some(out)
    }
}

impl Renderer {
    /// The frame of `sim` through `view` drawn at `width × height` into a
    /// texture of its own, copied for the CPU (`Capture::map`, then
    /// `rgba`); the renderer then goes back to its own size (its next frame
    /// makes its spans and dry image at that size again).
    pub fn picture(&mut self, sim: &Simulation, view: &View, width: u32, height: u32) -> Capture {
        let own = (self.width, self.height);
        self.resize(width, height);
        self.prepare(sim, view);
        let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
        let texture = super::resources::texture_2d(&self.device, "picture", self.format, (width, height), usage);
        let target = texture.create_view(&Default::default());
        let mut enc = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("picture") });
        self.render(&mut enc, &target);
        let capture = Capture::record(&self.device, &mut enc, &texture, (width, height), self.format);
        self.queue.submit([enc.finish()]);
        self.resize(own.0, own.1);
        capture
    }
}
