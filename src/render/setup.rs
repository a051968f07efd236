//! Making the renderer: its pipelines (caps, the pane without water, the
//! view over the traced tiles, the copy, the teaching view), buffers and the
//! first textures, from a device, a queue and a surface format.

use super::*;

impl Renderer {
    /// A renderer drawing into targets of `format`, from a device created
    /// with at least `Limits::downlevel_webgl2_defaults()`.
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        format: wgpu::TextureFormat,
        caps_float32: bool,
    ) -> Renderer {
        let device = device.clone();
        let queue = queue.clone();
        let module = |label: &str, src: &str| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(src.into()),
            })
        };
        let caps_module = module("caps.wgsl", CAPS_WGSL);
        let pane_module = module("pane.wgsl", PANE_WGSL);
        let lattice_module = module("lattice.wgsl", LATTICE_WGSL);
        // Rgba32Float is renderable on WebGPU and on WebGL2 with
        // EXT_color_buffer_float; the caps are stored relative to their texel
        // so Rgba16Float would do where it is not.
        let caps_format = if caps_float32 {
            wgpu::TextureFormat::Rgba32Float
        } else {
            wgpu::TextureFormat::Rgba16Float
        };

        // Pass 1: caps.
        let caps_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("caps"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT)],
        });
        let caps_uniforms = uniform_buffer(&device, "caps uniforms", 32);
        let caps_bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("caps"),
            layout: &caps_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: caps_uniforms.as_entire_binding(),
            }],
        });
        let caps_depth = |compare| wgpu::DepthStencilState {
            format: wgpu::TextureFormat::Depth32Float,
            depth_write_enabled: Some(true),
            depth_compare: Some(compare),
            stencil: Default::default(),
            bias: Default::default(),
        };
        let caps_pipeline = render_pipeline(
            &device,
            &caps_layout,
            PipelineSpec {
                label: "caps",
                module: &caps_module,
                vs: "vs",
                fs: "fs",
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: CAP_VERTEX_BYTES,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x4],
                })],
                constants: &[],
                targets: &[caps_format],
                depth: Some(caps_depth(wgpu::CompareFunction::Less)),
            },
        );
        let caps_clear_pipeline = render_pipeline(
            &device,
            &caps_layout,
            PipelineSpec {
                label: "caps clear",
                module: &caps_module,
                vs: "vs_clear",
                fs: "fs_clear",
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: caps::CLEAR_VERTEX_BYTES,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x2],
                })],
                constants: &[],
                targets: &[caps_format],
                depth: Some(caps_depth(wgpu::CompareFunction::Always)),
            },
        );

        // Pass 2: the view through the pane.
        let mut face_entry = texture_entry(2, true);
        if let wgpu::BindingType::Texture { view_dimension, .. } = &mut face_entry.ty {
            *view_dimension = wgpu::TextureViewDimension::D2Array;
        }
        let entries = [
            uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT),
            texture_entry(1, false),
            face_entry,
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
        ];
        let pane_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("pane"),
            entries: &entries,
        });
        let target = [format];
        let dry_wide_targets = [format, format];
        let fullscreen_to = |label: &str,
                             module: &wgpu::ShaderModule,
                             vs: &str,
                             fs: &str,
                             layout: &wgpu::BindGroupLayout,
                             buffers: &[Option<wgpu::VertexBufferLayout>],
                             constants: &[(&str, f64)],
                             targets: &[wgpu::TextureFormat]| {
            render_pipeline(
                &device,
                layout,
                PipelineSpec {
                    label,
                    module,
                    vs,
                    fs,
                    buffers,
                    constants,
                    targets,
                    depth: None,
                },
            )
        };
        let fullscreen_with = |label: &str,
                               module: &wgpu::ShaderModule,
                               vs: &str,
                               fs: &str,
                               layout: &wgpu::BindGroupLayout,
                               buffers: &[Option<wgpu::VertexBufferLayout>],
                               constants: &[(&str, f64)]| {
            fullscreen_to(label, module, vs, fs, layout, buffers, constants, &target)
        };
        let fullscreen = |label: &str, module: &wgpu::ShaderModule, fs: &str, layout: &wgpu::BindGroupLayout| {
            fullscreen_with(label, module, "vs", fs, layout, &[], &[])
        };
        // [the paper's rule, the Fresnel blend]
        let blends = [[("FRESNEL_BLEND", 0.0)], [("FRESNEL_BLEND", 1.0)]];
        let dry_pipelines = blends.map(|c| {
            fullscreen_with(
                "pane without water",
                &pane_module,
                "vs",
                "fs_dry",
                &pane_layout,
                &[],
                &c,
            )
        });
        // Over the gaps between the traced spans (optics::footprints::gaps).
        let copy_pipeline = fullscreen_with(
            "pane copy",
            &pane_module,
            "vs_span",
            "fs_copy",
            &pane_layout,
            &[Some(SPAN_BUFFER)],
            &[],
        );
        let dry_wide_pipelines = blends.map(|c| {
            fullscreen_to(
                "pane without water, and through fog",
                &pane_module,
                "vs",
                "fs_dry_wide",
                &pane_layout,
                &[],
                &c,
                &dry_wide_targets,
            )
        });
        let compose_pipeline = fullscreen("layers", &pane_module, "fs_compose", &pane_layout);
        let pane_uniforms = uniform_buffer(&device, "pane uniforms", PANE_UNIFORM_FLOATS as u64 * 4);
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("faces"),
            address_mode_u: wgpu::AddressMode::ClampToEdge,
            address_mode_v: wgpu::AddressMode::ClampToEdge,
            address_mode_w: wgpu::AddressMode::ClampToEdge,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            // Between a live background's mip levels (the faces have one).
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });

        let lattice_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("lattice"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::FRAGMENT), texture_entry(1, false)],
        });
        let lattice_pipeline = fullscreen("lattice", &lattice_module, "fs", &lattice_layout);
        let lattice_uniforms = uniform_buffer(&device, "lattice uniforms", 32);

        let grey = Cuboid::from_faces(std::array::from_fn(|_| {
            image::RgbaImage::from_pixel(1, 1, image::Rgba([128, 128, 128, 255]))
        }))
        .expect("1×1 faces are valid");
        let srgb_mips = mips::MipMaker::new(&device, LIVE_FORMAT);
        let face_mips = mips::MipMaker::for_layers(&device, LIVE_FORMAT);
        let faces = Self::upload_faces(&device, &queue, &grey, &face_mips, &sampler);
        let caps = caps::CapsLayer::new(&device, caps_format, "cap vertices");
        let caps_in = caps::CapsLayer::new(&device, caps_format, "inner cap vertices");
        let dry_view = plain_texture(&device, "pane without water", format, (1, 1));
        let stand_in = plain_texture(&device, "stand-in", format, (1, 1));
        let live_stand_in = plain_texture(&device, "live stand-in", LIVE_FORMAT, (1, 1));
        let water_stand_in = plain_texture(&device, "water stand-in", compose::WATER_FORMAT, (1, 1));
        let film_stand_in = plain_texture(&device, "film stand-in", compose::FILM_FORMAT, (1, 1));
        let water_mips = mips::MipMaker::new(&device, compose::WATER_FORMAT);
        let layers = compose::Layers::new(&device, &water_mips, &sampler, format, (1, 1));
        let spans = vertex_buffer(&device, "spans", 4 * 1024);
        let gaps = vertex_buffer(&device, "gaps", 4 * 1024);
        let bind = |dry, water, wide| {
            pane_bind_group(
                &device,
                &pane_layout,
                &pane_uniforms,
                [
                    &caps.view,
                    dry,
                    &live_stand_in,
                    water,
                    wide,
                    &film_stand_in,
                    &caps_in.view,
                ],
                &faces,
                &sampler,
            )
        };
        let pane_bind = bind(&dry_view, &water_stand_in, &layers.wide);
        let dry_bind = bind(&stand_in, &water_stand_in, &stand_in);
        let compose_bind = bind(&dry_view, &layers.water, &layers.wide);
        let traced = variants::TracedPipelines::new(pane_module.clone(), pane_layout.clone(), format);
        Renderer {
            device,
            queue,
            format,
            width: 1,
            height: 1,
            mode: ViewMode::Rendered,
            transparent: false,
            caps_pipeline,
            caps_clear_pipeline,
            caps_uniforms,
            caps_bind,
            caps_format,
            caps,
            caps_in,
            inside_on: false,
            traced,
            parts: variants::Parts::default(),
            dry_pipelines,
            copy_pipeline,
            blend: false,
            quads: Vec::new(),
            gap_corners: Vec::new(),
            gaps,
            span_corners: Vec::new(),
            spans,
            pane_layout,
            pane_uniforms,
            pane_bind,
            dry_bind,
            faces,
            sampler,
            srgb_mips,
            face_mips,
            layered: false,
            film_on: false,
            water_last: 0,
            water_mips,
            layers,
            film: None,
            film_stand_in,
            water_stand_in,
            dry_wide_pipelines,
            compose_pipeline,
            compose_bind,
            room_light: glam::Vec3::ZERO,
            dry_view,
            dry_size: (1, 1),
            dry_key: None,
            dry_stale: true,
            dry_draws: 0,
            wiper_light: glam::Vec3::ZERO,
            stand_in,
            live_stand_in,
            live: None,
            lattice_pipeline,
            lattice_layout,
            lattice_uniforms,
            lattice_tex: None,
            lattice_pixels: Vec::new(),
        }
    }
}
