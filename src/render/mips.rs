//! Mip levels made on the GPU by `shaders/mip.wgsl`, each from the level
//! above it (the mean of the 2 × 2 it covers, in linear light for sRGB
//! formats): for a live background, the cuboid's faces (the lens's circles
//! of confusion and the fog's cone) and the picture of the water (the pane
//! out of focus). `optics` makes the same levels on the CPU.

use super::resources::{render_pipeline, uniform_entry, PipelineSpec};
use super::MIP_WGSL;

/// The pipeline that makes a level of `format`, of 2-D textures or (with
/// `layers`) of one layer of a texture array.
pub(super) struct MipMaker {
    layout: wgpu::BindGroupLayout,
    pipeline: wgpu::RenderPipeline,
    layers: bool,
}

impl MipMaker {
    pub(super) fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> MipMaker {
        Self::made(device, format, false)
    }

    /// For the layers of a texture array.
    pub(super) fn for_layers(device: &wgpu::Device, format: wgpu::TextureFormat) -> MipMaker {
        Self::made(device, format, true)
    }

    fn made(device: &wgpu::Device, format: wgpu::TextureFormat, layers: bool) -> MipMaker {
        let texture = |binding, view_dimension| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: true },
                view_dimension,
                multisampled: false,
            },
            count: None,
        };
        let sampler = wgpu::BindGroupLayoutEntry {
            binding: 1,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
            count: None,
        };
        let entries = if layers {
            vec![
                sampler,
                texture(2, wgpu::TextureViewDimension::D2Array),
                uniform_entry(3, wgpu::ShaderStages::FRAGMENT),
            ]
        } else {
            vec![texture(0, wgpu::TextureViewDimension::D2), sampler]
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("mips"),
            entries: &entries,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mip"),
            source: wgpu::ShaderSource::Wgsl(MIP_WGSL.into()),
        });
        let pipeline = render_pipeline(
            device,
            &layout,
            PipelineSpec {
                label: "mips",
                module: &module,
                vs: "vs",
                fs: if layers { "fs_layer" } else { "fs" },
                buffers: &[],
                constants: &[],
                targets: &[format],
                depth: None,
            },
        );
        MipMaker {
            layout,
            pipeline,
            layers,
        }
    }
}

/// One texture's (or one array layer's) levels, as targets and as the
/// sources of the levels below them.
pub(super) struct Chain {
    levels: Vec<wgpu::TextureView>,
    binds: Vec<wgpu::BindGroup>,
}

impl Chain {
    /// The first `count` levels of `texture` (of array layer `layer`).
    pub(super) fn new(
        device: &wgpu::Device,
        maker: &MipMaker,
        texture: &wgpu::Texture,
        layer: u32,
        count: u32,
        sampler: &wgpu::Sampler,
    ) -> Chain {
        let levels: Vec<wgpu::TextureView> = (0..count)
            .map(|m| {
                texture.create_view(&wgpu::TextureViewDescriptor {
                    dimension: Some(wgpu::TextureViewDimension::D2),
                    base_mip_level: m,
                    mip_level_count: Some(1),
                    base_array_layer: layer,
                    array_layer_count: Some(1),
                    ..Default::default()
                })
            })
            .collect();
        // For a layer: the whole array at the level above, and which layer.
        let layer_uniform = maker.layers.then(|| {
            let mut bytes = [0u8; 16];
            bytes[..4].copy_from_slice(&layer.to_le_bytes());
            let b = wgpu::util::DeviceExt::create_buffer_init(
                device,
                &wgpu::util::BufferInitDescriptor {
                    label: Some("mip layer"),
                    contents: &bytes,
                    usage: wgpu::BufferUsages::UNIFORM,
                },
            );
            (b, ())
        });
        let binds = (1..count as usize)
            .map(|m| {
                let sampler = wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(sampler),
                };
                match &layer_uniform {
                    None => device.create_bind_group(&wgpu::BindGroupDescriptor {
                        label: Some("mip"),
                        layout: &maker.layout,
                        entries: &[
                            wgpu::BindGroupEntry {
                                binding: 0,
                                resource: wgpu::BindingResource::TextureView(&levels[m - 1]),
                            },
                            sampler,
                        ],
                    }),
                    Some((buffer, _)) => {
                        let above = texture.create_view(&wgpu::TextureViewDescriptor {
                            dimension: Some(wgpu::TextureViewDimension::D2Array),
                            base_mip_level: m as u32 - 1,
                            mip_level_count: Some(1),
                            ..Default::default()
                        });
                        device.create_bind_group(&wgpu::BindGroupDescriptor {
                            label: Some("mip of a layer"),
                            layout: &maker.layout,
                            entries: &[
                                sampler,
                                wgpu::BindGroupEntry {
                                    binding: 2,
                                    resource: wgpu::BindingResource::TextureView(&above),
                                },
                                wgpu::BindGroupEntry {
                                    binding: 3,
                                    resource: buffer.as_entire_binding(),
                                },
                            ],
                        })
                    }
                }
            })
            .collect();

        Chain { levels, binds }
    }

    /// Records every level from the second, each from the one above it.
    pub(super) fn record(&self, maker: &MipMaker, enc: &mut wgpu::CommandEncoder) {
        self.record_to(maker, enc, self.levels.len());
    }

    /// As `record`, the levels before `count` only.
    pub(super) fn record_to(&self, maker: &MipMaker, enc: &mut wgpu::CommandEncoder, count: usize) {
        for m in 1..count.min(self.levels.len()) {
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("mip"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.levels[m],
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&maker.pipeline);
            pass.set_bind_group(0, &self.binds[m - 1], &[]);
            pass.draw(0..3, 0..1);
        }
    }

    /// Level 0, to draw into.
    pub(super) fn base(&self) -> &wgpu::TextureView {
        &self.levels[0]
    }
}
