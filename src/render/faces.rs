//! The cuboid's faces on the GPU: one texture array, a face a layer.

use super::mips::{Chain, MipMaker};
use crate::optics::Cuboid;

/// The cuboid's six faces as the layers of one texture array, so that a
/// look-up is one sample whichever face the ray meets (software rasterisers
/// pay for every sampling site in a shader). Each face keeps its own size in
/// the corner of its layer; the shader clamps to it, as clamp-to-edge would.
pub(super) struct Faces {
    pub(super) view: wgpu::TextureView,
    /// Per face (in `Face` order) its width and height in texels.
    pub(super) sizes: [f32; 12],
    /// The layers' size.
    pub(super) layer: (u32, u32),
    /// Mip levels of the layers (`optics::cuboid::LinearCuboid` makes the
    /// same on the CPU; each face is sampled down to its own last level).
    pub(super) levels: u32,
}

/// Largest side of a face layer, and most bytes for the six: a face larger
/// than that is scaled down to fit (a 12-megapixel photo on WebGL2, say).
const FACE_SIDE_MAX: u32 = 4096;
const FACES_BYTES_MAX: u64 = 160 << 20;

impl Faces {
    /// The six faces uploaded, with their mip levels.
    pub(super) fn upload(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        cuboid: &Cuboid,
        maker: &MipMaker,
        sampler: &wgpu::Sampler,
    ) -> Faces {
        let limit = device.limits().max_texture_dimension_2d.min(FACE_SIDE_MAX);
        let mut layer = cuboid.faces().iter().fold((1, 1), |(w, h), f| {
            (w.max(f.width().min(limit)), h.max(f.height().min(limit)))
        });
        let bytes = 6 * 4 * layer.0 as u64 * layer.1 as u64;
        if bytes > FACES_BYTES_MAX {
            let k = (FACES_BYTES_MAX as f64 / bytes as f64).sqrt();
            layer = (
                ((layer.0 as f64 * k) as u32).max(1),
                ((layer.1 as f64 * k) as u32).max(1),
            );
        }
        // wgpu's GL backend makes a square six-layer texture a cube map.
        if layer.0 == layer.1 {
            layer.0 += 1;
        }
        let levels = 32 - layer.0.max(layer.1).leading_zeros();
        let tex = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("cuboid faces"),
            size: wgpu::Extent3d {
                width: layer.0,
                height: layer.1,
                depth_or_array_layers: 6,
            },
            mip_level_count: levels,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8UnormSrgb,
            usage: wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_DST
                | wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let mut sizes = [0.0; 12];
        for (k, face) in cuboid.faces().iter().enumerate() {
            let (w, h) = face.dimensions();
            let fit = (layer.0 as f32 / w as f32).min(layer.1 as f32 / h as f32);
            let scaled;
            let img = if fit < 1.0 {
                let (sw, sh) = (((w as f32 * fit) as u32).max(1), ((h as f32 * fit) as u32).max(1));
                scaled = image::imageops::resize(face, sw, sh, image::imageops::FilterType::Triangle);
                &scaled
            } else {
                face
            };
            let (w, h) = img.dimensions();
            sizes[2 * k] = w as f32;
            sizes[2 * k + 1] = h as f32;
            queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &tex,
                    mip_level: 0,
                    origin: wgpu::Origin3d {
                        x: 0,
                        y: 0,
                        z: k as u32,
                    },
                    aspect: wgpu::TextureAspect::All,
                },
                img.as_raw(),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(4 * w),
                    rows_per_image: Some(h),
                },
                wgpu::Extent3d {
                    width: w,
                    height: h,
                    depth_or_array_layers: 1,
                },
            );
        }
        let mut enc = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("face levels"),
        });
        for k in 0..6 {
            Chain::new(device, maker, &tex, k, levels, sampler).record(maker, &mut enc);
        }
        queue.submit([enc.finish()]);
        let view = tex.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::D2Array),
            ..Default::default()
        });
        Faces {
            view,
            sizes,
            layer,
            levels,
        }
    }
}
