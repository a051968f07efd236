//! The GPU path of §3 on wgpu: built from a device, a queue and a target
//! format, with `resize` and `render(target_view)`; it knows no window, canvas
//! or DOM, so native tests render offscreen with it and the page draws on a
//! canvas with it.
//!
//! A frame's passes, so that its cost follows the water on the pane rather
//! than the number of droplets or the canvas's size:
//! 1. `shaders/caps.wgsl`: every wet point's cap drawn as a quad (plain vertices)
//!    into a pane-space texture; a depth test on the cap's height keeps the
//!    highest surface per texel, which is the union of overlapping caps.
//! 2. `shaders/pane.wgsl`, `fs_dry`, only when the view, the scene or the
//!    size change: the pane without water, traced in full, into a texture.
//! 3. The view: that texture copied full screen, then the ray traced through
//!    the slab and the droplet found in the caps texture (its four texels
//!    around the ray's point), looked up in the cuboid, over the screen
//!    tiles whose rays can meet water (`optics::tiles`, on the CPU from the
//!    caps). Elsewhere the trace would give the copy's colour, so the frame
//!    is the full trace's, pixel for pixel.
//!
//! The teaching view (`shaders/lattice.wgsl`) shows the lattice's mass or
//! affinity instead. Everything stays within `Limits::downlevel_webgl2_defaults()`:
//! no compute, no storage buffers, five sampled textures.

use crate::optics::tiles::{Occupancy, TileMap, TILE_PX};
use crate::optics::{caps_from_sim, pane_of, Cuboid, RayRule, View};
use crate::sim::Simulation;
use faces::Faces;
use live::Live;
pub use live::{LIVE_FORMAT, MIP_WGSL};
use std::fmt;

mod faces;
mod lattice;
mod live;
#[cfg(not(target_arch = "wasm32"))]
mod offscreen;
#[cfg(not(target_arch = "wasm32"))]
pub use offscreen::Offscreen;

/// The WGSL sources, validated by naga in a native test.
pub const CAPS_WGSL: &str = include_str!("../../shaders/caps.wgsl");
pub const PANE_WGSL: &str = include_str!("../../shaders/pane.wgsl");
pub const LATTICE_WGSL: &str = include_str!("../../shaders/lattice.wgsl");

/// Caps texels per lattice pitch: four, so a texel is 0.05 cm at the default
/// pitch, finer than a pixel of the paper's 512 × 395 frame.
pub const CAPS_TEXELS_PER_POINT: u32 = 4;
/// Height (cm) that maps to depth 0 in the caps pass; caps are well under it.
const CAPS_MAX_HEIGHT: f32 = 8.0;

#[derive(Clone, Debug, PartialEq)]
pub enum RenderError {
    /// No GPU adapter (or software one) could be found.
    NoAdapter(String),
    /// The adapter refused the device we need.
    Device(String),
    /// Reading back a frame failed.
    Readback(String),
    /// Width or height zero or above the device's limit.
    BadSize { width: u32, height: u32, max: u32 },
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::NoAdapter(e) => write!(f, "no GPU adapter available: {e}"),
            RenderError::Device(e) => write!(f, "could not create the GPU device: {e}"),
            RenderError::Readback(e) => write!(f, "could not read the frame back: {e}"),
            RenderError::BadSize { width, height, max } => {
                write!(f, "a {width}×{height} frame is outside 1..={max} pixels a side")
            }
        }
    }
}

impl std::error::Error for RenderError {}

/// The device the renderer needs: WebGL2's limits (at the adapter's own
/// resolution limits), no optional features. Used natively and in the page.
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    wgpu::DeviceDescriptor {
        label: Some("rainpane"),
        required_features: wgpu::Features::empty(),
        required_limits: wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
        experimental_features: Default::default(),
        memory_hints: wgpu::MemoryHints::Performance,
        trace: Default::default(),
    }
}

/// Whether the caps texture can be Rgba32Float (WebGPU; WebGL2 with
/// EXT_color_buffer_float) or must be Rgba16Float.
pub fn caps_float32_supported(adapter: &wgpu::Adapter) -> bool {
    adapter
        .get_texture_format_features(wgpu::TextureFormat::Rgba32Float)
        .allowed_usages
        .contains(wgpu::TextureUsages::RENDER_ATTACHMENT)
}

/// Which picture to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewMode {
    /// The view through the pane (§3).
    Rendered,
    /// The lattice's mass as grey levels (Figs. 8–10).
    Mass,
    /// The affinity field, water drawn over it.
    Affinity,
}

/// Per-vertex data of the caps pass, six vertices a cap: pane cm (a, b), r,
/// z0. Not instanced: software rasterisers (SwiftShader) pay a draw's setup
/// for every instance, which thousands of caps made the frame's largest cost.
const CAP_VERTEX_BYTES: u64 = 16;
const CAP_VERTICES: usize = 6;

pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
    mode: ViewMode,
    /// Transparent where the glass is dry (premultiplied alpha): a layer of
    /// drops over whatever lies under the canvas.
    transparent: bool,

    caps_pipeline: wgpu::RenderPipeline,
    caps_uniforms: wgpu::Buffer,
    caps_bind: wgpu::BindGroup,
    caps_format: wgpu::TextureFormat,
    caps_size: (u32, u32),
    caps_view: wgpu::TextureView,
    caps_depth: wgpu::TextureView,
    cap_vertices: wgpu::Buffer,
    cap_count: u32,

    /// The trace over tiles and the dry pass, per ray rule: [paper, Fresnel
    /// blend]; and the copy of the dry image.
    pane_pipelines: [wgpu::RenderPipeline; 2],
    dry_pipelines: [wgpu::RenderPipeline; 2],
    copy_pipeline: wgpu::RenderPipeline,
    blend: bool,
    /// Where each screen tile's rays meet S2 (made with the dry image), the
    /// caps' footprints on a lattice-sized grid, and the tiles to trace.
    tile_map: Option<TileMap>,
    occupancy: Option<Occupancy>,
    tile_list: Vec<[u16; 2]>,
    tile_corners: Vec<[u16; 2]>,
    tiles: wgpu::Buffer,
    pane_layout: wgpu::BindGroupLayout,
    pane_uniforms: wgpu::Buffer,
    /// The frame pass's bindings (the dry image included) and the dry
    /// pass's (a 1×1 stand-in where the dry image would be: a texture can't
    /// be sampled and drawn to in one pass).
    pane_bind: wgpu::BindGroup,
    dry_bind: wgpu::BindGroup,
    faces: Faces,
    sampler: wgpu::Sampler,
    /// The pane without water at the target's size, and the uniforms it was
    /// drawn with (None: draw it again).
    dry_view: wgpu::TextureView,
    dry_size: (u32, u32),
    dry_key: Option<Vec<f32>>,
    dry_stale: bool,
    dry_draws: u64,
    /// The sky's light on the wiper blades (from the cuboid's top face).
    wiper_light: glam::Vec3,
    stand_in: wgpu::TextureView,
    /// Bound where no live background is.
    live_stand_in: wgpu::TextureView,
    /// A live background (a video, the webcam, a page element), if any.
    live: Option<Live>,

    lattice_pipeline: wgpu::RenderPipeline,
    lattice_layout: wgpu::BindGroupLayout,
    lattice_uniforms: wgpu::Buffer,
    lattice_tex: Option<(wgpu::Texture, wgpu::BindGroup, (u32, u32))>,
    lattice_pixels: Vec<u8>,
}

fn uniform_entry(binding: u32, vis: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: vis,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

fn texture_entry(binding: u32, filterable: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

fn uniform_buffer(device: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// A 2-D texture to draw into and sample, and its view.
fn plain_texture(
    device: &wgpu::Device,
    label: &str,
    format: wgpu::TextureFormat,
    size: (u32, u32),
) -> wgpu::TextureView {
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        })
        .create_view(&Default::default())
}

/// The view passes' bindings: uniforms, caps, faces, sampler, the dry image
/// (`views`: caps, dry).
fn pane_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    uniforms: &wgpu::Buffer,
    views: [&wgpu::TextureView; 3],
    faces: &Faces,
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    let tex = |binding, view| wgpu::BindGroupEntry {
        binding,
        resource: wgpu::BindingResource::TextureView(view),
    };
    let entries = [
        wgpu::BindGroupEntry {
            binding: 0,
            resource: uniforms.as_entire_binding(),
        },
        tex(1, views[0]),
        tex(2, &faces.view),
        wgpu::BindGroupEntry {
            binding: 3,
            resource: wgpu::BindingResource::Sampler(sampler),
        },
        tex(4, views[1]),
        tex(5, views[2]),
    ];
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("pane"),
        layout,
        entries: &entries,
    })
}

/// Floats in pane.wgsl's `Uniforms`.
const PANE_UNIFORM_FLOATS: usize = 84;
/// Where the live background's uniforms start.
const LIVE_UNIFORMS: usize = 76;
/// Where the wiper blades start in them (two vec4 per blade, one shared,
/// one for the sky's light on them).
const WIPER_UNIFORMS: usize = 60;
/// Those of them that the dry image does not depend on (the caps texture's
/// sizes; the wipers, which it never shows), left out of its key.
const DRY_KEY_SKIP: [usize; 20] = [
    30, 31, 38, 39, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75,
];
/// Per-vertex data of the tile draw: a corner's (x, y) in tiles.
const TILE_BYTES: u64 = 4;

/// Writes `bytes` to a vertex buffer, first growing it (to a power of two)
/// when they do not fit.
fn upload_vertices(device: &wgpu::Device, queue: &wgpu::Queue, buf: &mut wgpu::Buffer, label: &str, bytes: &[u8]) {
    if bytes.len() as u64 > buf.size() {
        *buf = vertex_buffer(device, label, (bytes.len() as u64).next_power_of_two());
    }
    if !bytes.is_empty() {
        queue.write_buffer(buf, 0, bytes);
    }
}

fn vertex_buffer(device: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn f32s(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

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
        let caps_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("caps"),
            bind_group_layouts: &[Some(&caps_layout)],
            immediate_size: 0,
        });
        let caps_pipeline_for = |label: &str, vs: &str, fs: &str, format, depth| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&caps_pipeline_layout),
                vertex: wgpu::VertexState {
                    module: &caps_module,
                    entry_point: Some(vs),
                    compilation_options: Default::default(),
                    buffers: &[Some(wgpu::VertexBufferLayout {
                        array_stride: CAP_VERTEX_BYTES,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: &wgpu::vertex_attr_array![0 => Float32x4],
                    })],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: depth,
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &caps_module,
                    entry_point: Some(fs),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let caps_pipeline = caps_pipeline_for(
            "caps",
            "vs",
            "fs",
            caps_format,
            Some(wgpu::DepthStencilState {
                format: wgpu::TextureFormat::Depth32Float,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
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
        ];
        let pane_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("pane"),
            entries: &entries,
        });
        let target = [Some(wgpu::ColorTargetState {
            format,
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
        })];
        let tile_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: TILE_BYTES,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![0 => Uint16x2],
        })];
        let fullscreen_with = |label: &str,
                               module: &wgpu::ShaderModule,
                               vs: &str,
                               fs: &str,
                               layout: &wgpu::BindGroupLayout,
                               buffers: &[Option<wgpu::VertexBufferLayout>],
                               constants: &[(&str, f64)]| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some(label),
                    bind_group_layouts: &[Some(layout)],
                    immediate_size: 0,
                })),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some(vs),
                    compilation_options: Default::default(),
                    buffers,
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some(fs),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants,
                        ..Default::default()
                    },
                    targets: &target,
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let fullscreen = |label: &str, module: &wgpu::ShaderModule, fs: &str, layout: &wgpu::BindGroupLayout| {
            fullscreen_with(label, module, "vs", fs, layout, &[], &[])
        };
        // [the paper's rule, the Fresnel blend]
        let blends = [[("FRESNEL_BLEND", 0.0)], [("FRESNEL_BLEND", 1.0)]];
        let pane_pipelines =
            blends.map(|c| fullscreen_with("pane", &pane_module, "vs_tile", "fs", &pane_layout, &tile_buffers, &c));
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
        let copy_pipeline = fullscreen("pane copy", &pane_module, "fs_copy", &pane_layout);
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

        let cap_vertices = vertex_buffer(&device, "cap vertices", CAP_VERTEX_BYTES * 1024);
        let grey = Cuboid::from_faces(std::array::from_fn(|_| {
            image::RgbaImage::from_pixel(1, 1, image::Rgba([128, 128, 128, 255]))
        }))
        .expect("1×1 faces are valid");
        let faces = Self::upload_faces(&device, &queue, &grey);
        let (caps_view, caps_depth) = Self::caps_targets(&device, caps_format, (1, 1));
        let dry_view = plain_texture(&device, "pane without water", format, (1, 1));
        let stand_in = plain_texture(&device, "stand-in", format, (1, 1));
        let live_stand_in = plain_texture(&device, "live stand-in", LIVE_FORMAT, (1, 1));
        let tiles = vertex_buffer(&device, "tiles", TILE_BYTES * 1024);
        let bind = |dry| {
            pane_bind_group(
                &device,
                &pane_layout,
                &pane_uniforms,
                [&caps_view, dry, &live_stand_in],
                &faces,
                &sampler,
            )
        };
        let (pane_bind, dry_bind) = (bind(&dry_view), bind(&stand_in));
        Renderer {
            device,
            queue,
            format,
            width: 1,
            height: 1,
            mode: ViewMode::Rendered,
            transparent: false,
            caps_pipeline,
            caps_uniforms,
            caps_bind,
            caps_format,
            caps_size: (1, 1),
            caps_view,
            caps_depth,
            cap_vertices,
            cap_count: 0,
            pane_pipelines,
            dry_pipelines,
            copy_pipeline,
            blend: false,
            tile_map: None,
            occupancy: None,
            tile_list: Vec::new(),
            tile_corners: Vec::new(),
            tiles,
            pane_layout,
            pane_uniforms,
            pane_bind,
            dry_bind,
            faces,
            sampler,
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

    fn caps_targets(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        size: (u32, u32),
    ) -> (wgpu::TextureView, wgpu::TextureView) {
        let extent = wgpu::Extent3d {
            width: size.0,
            height: size.1,
            depth_or_array_layers: 1,
        };
        let tex = |label, format, usage| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&Default::default())
        };
        (
            tex(
                "caps",
                format,
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            ),
            tex(
                "caps depth",
                wgpu::TextureFormat::Depth32Float,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            ),
        )
    }

    /// Both view passes' bind groups, after any of their textures changed.
    fn rebind(&mut self) {
        let bind = |dry| {
            pane_bind_group(
                &self.device,
                &self.pane_layout,
                &self.pane_uniforms,
                [
                    &self.caps_view,
                    dry,
                    self.live.as_ref().map_or(&self.live_stand_in, |l| &l.view),
                ],
                &self.faces,
                &self.sampler,
            )
        };
        (self.pane_bind, self.dry_bind) = (bind(&self.dry_view), bind(&self.stand_in));
    }

    /// The target's size in pixels.
    pub fn resize(&mut self, width: u32, height: u32) {
        self.width = width.max(1);
        self.height = height.max(1);
    }

    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    pub fn set_mode(&mut self, mode: ViewMode) {
        self.mode = mode;
    }

    /// Frames transparent where the glass is dry, premultiplied: the canvas
    /// must then be composited with premultiplied alpha.
    /// A live background of `width × height` texels spanning `fov_deg`
    /// across, as `optics::backgrounds::PhotoLook` shows a photo; its frames
    /// go into `live_texture` (level 0), then `live_frame` says one arrived.
    pub fn set_live(&mut self, width: u32, height: u32, fov_deg: f32) {
        self.live = Some(Live::new(&self.device, width, height, fov_deg, &self.sampler));
        self.dry_stale = true;
        self.rebind();
    }

    /// Back to the cuboid's faces.
    pub fn clear_live(&mut self) {
        if self.live.take().is_some() {
            self.dry_stale = true;
            self.rebind();
        }
    }

    /// The texture a live source's frames are copied into (level 0).
    pub fn live_texture(&self) -> Option<&wgpu::Texture> {
        self.live.as_ref().map(|l| &l.texture)
    }

    /// A new frame is in `live_texture`: its levels and the pane without
    /// water are made again before the next frame is drawn.
    pub fn live_frame(&mut self) {
        if let Some(l) = &mut self.live {
            l.stale = true;
        }
    }

    /// A frame from RGBA bytes (`width × height × 4`, as `set_live` said).
    pub fn upload_live(&mut self, rgba: &[u8]) {
        if let Some(l) = &mut self.live {
            l.upload(&self.queue, rgba);
        }
    }

    pub fn set_transparent(&mut self, on: bool) {
        self.transparent = on;
    }

    pub fn transparent(&self) -> bool {
        self.transparent
    }

    pub fn mode(&self) -> ViewMode {
        self.mode
    }

    /// Uploads six new faces.
    pub fn set_cuboid(&mut self, cuboid: &Cuboid) {
        self.faces = Self::upload_faces(&self.device, &self.queue, cuboid);
        self.wiper_light = crate::optics::wipers::sky_light(cuboid);
        self.dry_stale = true;
        self.rebind();
    }

    /// Takes the simulation's state for the next frame: the caps (and, in
    /// the teaching views, the lattice image), and the view's geometry.
    pub fn update(&mut self, sim: &Simulation, view: &View) {
        let pane = pane_of(sim, view);
        // Caps texture: four texels a lattice point, within WebGL2's 2048.
        let max = self.device.limits().max_texture_dimension_2d.min(2048);
        let size = (
            (sim.width() as u32 * CAPS_TEXELS_PER_POINT).clamp(1, max),
            (sim.height() as u32 * CAPS_TEXELS_PER_POINT).clamp(1, max),
        );
        let mut rebind = false;
        if size != self.caps_size {
            let (v, d) = Self::caps_targets(&self.device, self.caps_format, size);
            self.caps_view = v;
            self.caps_depth = d;
            self.caps_size = size;
            rebind = true;
        }
        if (self.width, self.height) != self.dry_size {
            self.dry_size = (self.width, self.height);
            self.dry_view = plain_texture(&self.device, "pane without water", self.format, self.dry_size);
            self.dry_key = None;
            rebind = true;
        }
        if rebind {
            self.rebind();
        }
        let texel = (pane.width_cm / size.0 as f32, pane.height_cm / size.1 as f32);

        let caps = caps_from_sim(sim);
        let mut data = Vec::with_capacity(caps.len() * 16 * CAP_VERTICES);
        for c in &caps {
            let v = f32s(&[c.a, c.b, c.r, c.z0]);
            for _ in 0..CAP_VERTICES {
                data.extend_from_slice(&v);
            }
        }
        upload_vertices(&self.device, &self.queue, &mut self.cap_vertices, "cap vertices", &data);
        self.cap_count = caps.len() as u32;
        self.queue.write_buffer(
            &self.caps_uniforms,
            0,
            &f32s(&[
                pane.width_cm,
                pane.height_cm,
                texel.0,
                texel.1,
                CAPS_MAX_HEIGHT,
                0.0,
                0.0,
                0.0,
            ]),
        );

        let (r, u, f) = view.basis();
        let tan = (view.camera.fov_y_deg.to_radians() * 0.5).tan();
        let e = view.camera.eye;
        let h = view.cuboid_half_extents;
        let encode = if self.format.is_srgb() { 0.0 } else { 1.0 };
        self.blend = view.rule == RayRule::FresnelBlend;
        let blend = if self.blend { 1.0 } else { 0.0 };
        let mut uniforms = [
            e.x,
            e.y,
            e.z,
            tan,
            r.x,
            r.y,
            r.z,
            self.width as f32 / self.height as f32,
            u.x,
            u.y,
            u.z,
            blend,
            f.x,
            f.y,
            f.z,
            encode,
            pane.u.x,
            pane.u.y,
            pane.u.z,
            pane.width_cm,
            pane.v.x,
            pane.v.y,
            pane.v.z,
            pane.height_cm,
            pane.n.x,
            pane.n.y,
            pane.n.z,
            pane.thickness_cm,
            view.glass.ior,
            view.glass.water_ior,
            texel.0,
            texel.1,
            h.x,
            h.y,
            h.z,
            if self.transparent { 1.0 } else { 0.0 },
            self.width as f32,
            self.height as f32,
            size.0 as f32,
            size.1 as f32,
            TILE_PX as f32,
            0.0,
            0.0,
            0.0,
            self.faces.sizes[0],
            self.faces.sizes[1],
            self.faces.sizes[2],
            self.faces.sizes[3],
            self.faces.sizes[4],
            self.faces.sizes[5],
            self.faces.sizes[6],
            self.faces.sizes[7],
            self.faces.sizes[8],
            self.faces.sizes[9],
            self.faces.sizes[10],
            self.faces.sizes[11],
            self.faces.layer.0 as f32,
            self.faces.layer.1 as f32,
            0.0,
            0.0,
        ]
        .to_vec();
        // The wipers (WIPER_UNIFORMS), filled below.
        uniforms.resize(PANE_UNIFORM_FLOATS, 0.0);
        if let Some(l) = &self.live {
            let e = view.eye_in_cuboid();
            let tan_y = l.tan_x * l.size.1 as f32 / l.size.0 as f32;
            uniforms[LIVE_UNIFORMS..LIVE_UNIFORMS + 8].copy_from_slice(&[
                l.tan_x,
                tan_y,
                (l.mips - 1) as f32,
                1.0,
                e.x,
                e.y,
                e.z,
                0.0,
            ]);
        }
        let blades = sim.wiper_blades();
        for (k, b) in blades.iter().take(2).enumerate() {
            let w = &mut uniforms[WIPER_UNIFORMS + 4 * k..WIPER_UNIFORMS + 4 * k + 4];
            w.copy_from_slice(&[b.pivot_a, b.pivot_b, b.angle_rad.cos(), b.angle_rad.sin()]);
        }
        if let Some(b) = blades.first() {
            uniforms[WIPER_UNIFORMS + 8] = b.length_cm;
            uniforms[WIPER_UNIFORMS + 9] = b.blade_cm;
            uniforms[WIPER_UNIFORMS + 10] = blades.len().min(2) as f32;
            let sky = self.wiper_light;
            uniforms[WIPER_UNIFORMS + 12..WIPER_UNIFORMS + 15].copy_from_slice(&[sky.x, sky.y, sky.z]);
        }
        self.queue.write_buffer(&self.pane_uniforms, 0, &f32s(&uniforms));
        let mut key = uniforms.to_vec();
        for k in DRY_KEY_SKIP {
            key[k] = 0.0;
        }
        if self.dry_key.as_ref() != Some(&key) {
            self.dry_key = Some(key);
            self.dry_stale = true;
            self.tile_map = Some(TileMap::new(view, &pane, self.width, self.height));
            self.occupancy = None;
        }
        // The tiles to trace: those whose rays come near a cap's footprint.
        let grid = (
            sim.width() * crate::optics::tiles::CELLS_PER_POINT,
            sim.height() * crate::optics::tiles::CELLS_PER_POINT,
        );
        if self.occupancy.as_ref().map(|o| o.grid()) != Some(grid) {
            self.occupancy = Some(Occupancy::new(grid.0, grid.1, pane.width_cm, pane.height_cm));
        }
        let occupancy = self.occupancy.as_mut().expect("made above");
        if blades.is_empty() {
            occupancy.fill(&caps);
        } else {
            // The tiles whose rays may meet a blade, as discs on S2.
            let mut marks = caps.clone();
            marks.extend(
                crate::optics::wipers::footprints(&pane, &blades, view.camera.eye)
                    .into_iter()
                    .map(|(a, b, r)| crate::optics::Cap {
                        a,
                        b,
                        r,
                        z0: 0.0,
                        foot: r,
                    }),
            );
            occupancy.fill(&marks);
        }
        let map = self.tile_map.as_ref().expect("made with the dry key");
        map.select(occupancy, &mut self.tile_list);
        crate::optics::tiles::runs_as_triangles(&self.tile_list, &mut self.tile_corners);
        let bytes: Vec<u8> = self
            .tile_corners
            .iter()
            .flat_map(|t| [t[0].to_le_bytes(), t[1].to_le_bytes()])
            .flatten()
            .collect();
        upload_vertices(&self.device, &self.queue, &mut self.tiles, "tiles", &bytes);

        if self.mode != ViewMode::Rendered {
            self.update_lattice(sim, encode);
        }
    }

    /// Records and submits the frame into `target` (of the renderer's format
    /// and size).
    pub fn render(&mut self, target: &wgpu::TextureView) {
        let mut enc = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        if let Some(l) = self.live.as_mut().filter(|l| l.stale) {
            l.make_levels(&mut enc);
            self.dry_stale = true;
        }
        // The lattice views need their image, made in update().
        let rendered = self.mode == ViewMode::Rendered || self.lattice_tex.is_none();
        if rendered {
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("caps"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.caps_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.caps_depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            if self.cap_count > 0 {
                pass.set_pipeline(&self.caps_pipeline);
                pass.set_bind_group(0, &self.caps_bind, &[]);
                pass.set_vertex_buffer(0, self.cap_vertices.slice(..));
                pass.draw(0..self.cap_count * CAP_VERTICES as u32, 0..1);
            }
            drop(pass);
            if self.dry_stale {
                self.dry_stale = false;
                self.dry_draws += 1;
                let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("pane without water"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &self.dry_view,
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
                pass.set_pipeline(&self.dry_pipelines[self.blend as usize]);
                pass.set_bind_group(0, &self.dry_bind, &[]);
                pass.draw(0..3, 0..1);
            }
        }
        let clear = wgpu::Operations {
            load: wgpu::LoadOp::Clear(if self.transparent {
                wgpu::Color::TRANSPARENT
            } else {
                wgpu::Color::BLACK
            }),
            store: wgpu::StoreOp::Store,
        };
        let colour = [Some(wgpu::RenderPassColorAttachment {
            view: target,
            depth_slice: None,
            resolve_target: None,
            ops: clear,
        })];
        match (rendered, &self.lattice_tex) {
            (false, Some((_, bind, _))) => {
                let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("lattice"),
                    color_attachments: &colour,
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                pass.set_pipeline(&self.lattice_pipeline);
                pass.set_bind_group(0, bind, &[]);
                pass.draw(0..3, 0..1);
            }
            _ => {
                let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("view"),
                    color_attachments: &colour,
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                pass.set_bind_group(0, &self.pane_bind, &[]);
                // The transparent layer shows only the water: no dry pane.
                if !self.transparent {
                    pass.set_pipeline(&self.copy_pipeline);
                    pass.draw(0..3, 0..1);
                }
                if !self.tile_corners.is_empty() {
                    pass.set_pipeline(&self.pane_pipelines[self.blend as usize]);
                    pass.set_vertex_buffer(0, self.tiles.slice(..));
                    pass.draw(0..self.tile_corners.len() as u32, 0..1);
                }
            }
        }
        self.queue.submit([enc.finish()]);
    }

    /// Tiles traced in the last frame, and all of them (the rest were
    /// copied from the pane without water).
    pub fn traced_tiles(&self) -> (usize, usize) {
        let all = self
            .tile_map
            .as_ref()
            .map_or(0, |m| (m.tiles().0 * m.tiles().1) as usize);
        (self.tile_list.len(), all)
    }

    /// How many times the pane without water has been drawn: once, then
    /// again only when the view, the scene or the size change.
    pub fn dry_draws(&self) -> u64 {
        self.dry_draws
    }

    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }
}
