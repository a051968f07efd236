//! A live background on the GPU: a video frame, the webcam or a page
//! element copied straight into a texture (`copyExternalImageToTexture` on
//! WebGPU, `texSubImage2D` from the element on WebGL2, both through wgpu),
//! then its mip levels made by `shaders/mip.wgsl`. The pane shader looks it
//! up by direction from the eye as `optics::backgrounds::PhotoLook` does for
//! a still photo, the levels standing in for its pyramid.

use crate::optics::backgrounds::photo_levels;

pub const MIP_WGSL: &str = include_str!("../../shaders/mip.wgsl");

pub(super) struct Live {
    pub(super) texture: wgpu::Texture,
    /// Every level, for the pane shader.
    pub(super) view: wgpu::TextureView,
    /// Per level, as a render target.
    levels: Vec<wgpu::TextureView>,
    /// Per level from the second, the level above it to sample.
    binds: Vec<wgpu::BindGroup>,
    pipeline: wgpu::RenderPipeline,
    pub(super) size: (u32, u32),
    pub(super) mips: u32,
    /// Tangent of half the horizontal field of view.
    pub(super) tan_x: f32,
    /// A new frame arrived: the levels (and the pane without water) are due.
    pub(super) stale: bool,
}

/// The live texture's format: sRGB, so sampling and mip making are in linear light.
pub const LIVE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

impl Live {
    pub(super) fn new(device: &wgpu::Device, width: u32, height: u32, fov_deg: f32, sampler: &wgpu::Sampler) -> Live {
        let limit = device.limits().max_texture_dimension_2d;
        let size = (width.clamp(1, limit), height.clamp(1, limit));
        let mips = photo_levels(size.0, size.1);
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("live background"),
            size: wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: 1,
            },
            mip_level_count: mips,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: LIVE_FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_DST
                | wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let levels: Vec<wgpu::TextureView> = (0..mips)
            .map(|m| {
                texture.create_view(&wgpu::TextureViewDescriptor {
                    base_mip_level: m,
                    mip_level_count: Some(1),
                    ..Default::default()
                })
            })
            .collect();
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("live mips"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let binds = (1..mips as usize)
            .map(|m| {
                device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("live mip"),
                    layout: &layout,
                    entries: &[
                        wgpu::BindGroupEntry {
                            binding: 0,
                            resource: wgpu::BindingResource::TextureView(&levels[m - 1]),
                        },
                        wgpu::BindGroupEntry {
                            binding: 1,
                            resource: wgpu::BindingResource::Sampler(sampler),
                        },
                    ],
                })
            })
            .collect();
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mip"),
            source: wgpu::ShaderSource::Wgsl(MIP_WGSL.into()),
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("live mips"),
            layout: Some(&device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("live mips"),
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            })),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: LIVE_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        Live {
            texture,
            view,
            levels,
            binds,
            pipeline,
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
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &self.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            rgba,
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
        self.stale = true;
    }

    /// Makes every level from the one above it.
    pub(super) fn make_levels(&mut self, enc: &mut wgpu::CommandEncoder) {
        for m in 1..self.mips as usize {
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("live mip"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.levels[m],
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &self.binds[m - 1], &[]);
            pass.draw(0..3, 0..1);
        }
        self.stale = false;
    }
}
