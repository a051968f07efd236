//! The GPU path of §3 on wgpu: built from a device, a queue and a target
//! format, with `resize` and `render(target_view)`; it knows no window, canvas
//! or DOM, so native tests render offscreen with it and the page draws on a
//! canvas with it.
//!
//! A frame's passes, so that its cost follows the water on the pane rather
//! than the number of droplets or the canvas's size:
//! 1. `shaders/caps.wgsl`: every wet point's cap drawn as a quad (plain vertices)
//!    into a pane-space texture; a depth test on the cap's height keeps the
//!    highest surface per texel, which is the union of overlapping caps
//!    (each footprint widened by half a texel's diagonal, so that the
//!    trace needs only the texel nearest its point). Only the tiles where
//!    caps changed are drawn again (`caps`): most droplets stand still.
//! 2. `shaders/pane.wgsl`, `fs_dry`, only when the view, the scene or the
//!    size change: the pane without water, traced in full, into a texture.
//! 3. The view: that texture copied full screen, then the ray traced through
//!    the slab and the droplet found in the caps texture, looked up in the
//!    cuboid, over the screen spans whose rays can meet water
//!    (`optics::footprints`, on the CPU from the caps' footprints). Elsewhere
//!    the trace would give the copy's colour, so the frame is the full
//!    trace's, pixel for pixel. The trace's pipeline carries only the parts
//!    the frame uses (`variants`).
//!
//! The teaching view (`shaders/lattice.wgsl`) shows the lattice's mass or
//! affinity instead. Everything stays within `Limits::downlevel_webgl2_defaults()`:
//! no compute, no storage buffers, five sampled textures.

use crate::optics::{caps_from_sim, pane_of, Cuboid, RayRule, View};
use crate::sim::Simulation;
use faces::Faces;
use live::Live;
pub use live::LIVE_FORMAT;
pub use mips::MIP_WGSL;
use std::fmt;

mod caps;
mod compose;
mod faces;
mod frame;
mod lattice;
mod live;
mod mips;
#[cfg(not(target_arch = "wasm32"))]
mod offscreen;
mod setup;
mod update;
mod variants;
#[cfg(not(target_arch = "wasm32"))]
pub use offscreen::Offscreen;

/// The WGSL sources, validated by naga in a native test.
pub const CAPS_WGSL: &str = include_str!("../../shaders/caps.wgsl");
/// The pane shader: its uniforms, bindings and entry points, then its parts.
pub const PANE_WGSL: &str = concat!(
    include_str!("../../shaders/pane.wgsl"),
    include_str!("../../shaders/pane/lookup.wgsl"),
    include_str!("../../shaders/pane/trace.wgsl"),
    include_str!("../../shaders/pane/compose.wgsl"),
);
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

    /// The caps pass (and its clear of the tiles drawn again), and its
    /// textures: the droplets on S2, and those on the inner surface S1
    /// (fog beaded up, `Simulation::inside`), read when `inside_on`.
    caps_pipeline: wgpu::RenderPipeline,
    caps_clear_pipeline: wgpu::RenderPipeline,
    caps_uniforms: wgpu::Buffer,
    caps_bind: wgpu::BindGroup,
    caps_format: wgpu::TextureFormat,
    caps: caps::CapsLayer,
    caps_in: caps::CapsLayer,
    inside_on: bool,

    /// The trace over tiles (and into the water's picture), one pipeline
    /// per set of parts used (`variants`); the parts this frame uses; the
    /// dry pass per ray rule, [paper, Fresnel blend]; the copy of the dry image.
    traced: variants::TracedPipelines,
    parts: variants::Parts,
    dry_pipelines: [wgpu::RenderPipeline; 2],
    copy_pipeline: wgpu::RenderPipeline,
    blend: bool,
    /// The footprints' screen quads (`optics::footprints`), the spans that
    /// cover them as triangles (pixel corners), their pixels, and the buffer.
    quads: Vec<glam::Vec2>,
    span_corners: Vec<[u16; 2]>,
    spans: wgpu::Buffer,
    /// The rest of the frame, where the pane without water is copied.
    gap_corners: Vec<[u16; 2]>,
    gaps: wgpu::Buffer,
    pane_layout: wgpu::BindGroupLayout,
    pane_uniforms: wgpu::Buffer,
    /// The frame pass's bindings (the dry image included) and the dry
    /// pass's (a 1×1 stand-in where the dry image would be: a texture can't
    /// be sampled and drawn to in one pass).
    pane_bind: wgpu::BindGroup,
    dry_bind: wgpu::BindGroup,
    faces: Faces,
    sampler: wgpu::Sampler,
    /// Mip levels of sRGB textures (the faces, a live background).
    srgb_mips: mips::MipMaker,
    /// The same for the faces' layers.
    face_mips: mips::MipMaker,
    /// The picture in layers (`compose`): drawn when `layered`, with the
    /// water's levels to `water_last`; the fog's cone drawn with the pane
    /// without water when `film_on`.
    layered: bool,
    film_on: bool,
    water_last: u32,
    water_mips: mips::MipMaker,
    layers: compose::Layers,
    film: Option<compose::FilmTexture>,
    film_stand_in: wgpu::TextureView,
    water_stand_in: wgpu::TextureView,
    dry_wide_pipelines: [wgpu::RenderPipeline; 2],
    compose_pipeline: wgpu::RenderPipeline,
    compose_bind: wgpu::BindGroup,
    /// The room's light on the glass (the cuboid's back face), for the fog.
    room_light: glam::Vec3,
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

/// A 2-D texture of one level.
fn texture_2d(
    device: &wgpu::Device,
    label: &str,
    format: wgpu::TextureFormat,
    size: (u32, u32),
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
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
        usage,
        view_formats: &[],
    })
}

/// A 2-D texture to draw into and sample, and its view.
fn plain_texture(
    device: &wgpu::Device,
    label: &str,
    format: wgpu::TextureFormat,
    size: (u32, u32),
) -> wgpu::TextureView {
    let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING;
    texture_2d(device, label, format, size, usage).create_view(&Default::default())
}

/// The view passes' bindings: uniforms, caps, faces, sampler, the dry image
/// (`views`: caps, dry, live, water, wide, film, the caps on S1).
fn pane_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    uniforms: &wgpu::Buffer,
    views: [&wgpu::TextureView; 7],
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
        tex(6, views[3]),
        tex(7, views[4]),
        tex(8, views[5]),
        tex(9, views[6]),
    ];
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("pane"),
        layout,
        entries: &entries,
    })
}

/// Floats in pane.wgsl's `Uniforms`.
const PANE_UNIFORM_FLOATS: usize = 104;
/// Where the lens, the film, the room's light and the faces' last levels
/// start in them.
const LENS_UNIFORMS: usize = 84;
/// Where the live background's uniforms start.
const LIVE_UNIFORMS: usize = 76;
/// Where the wiper blades start in them (two vec4 per blade, one shared,
/// one for the sky's light on them).
const WIPER_UNIFORMS: usize = 60;
/// Those of them that the dry image does not depend on (the caps texture's
/// sizes; the wipers, which it never shows), left out of its key.
/// (The water picture's last level and the room's light neither.)
/// (Nor whether there are droplets on S1.)
const DRY_KEY_SKIP: [usize; 25] = [
    30, 31, 38, 39, 41, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 87, 92, 93, 94,
];
/// The vertices of the traced spans and of the gaps between them: a
/// corner's (x, y) in pixels (`optics::footprints`).
const SPAN_BUFFER: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: 4,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![0 => Uint16x2],
};

/// What differs between the renderer's pipelines; the rest is the same in
/// all of them: triangle lists, one shader module and one bind group, no
/// blending, no multisampling, every channel written.
struct PipelineSpec<'a> {
    label: &'a str,
    module: &'a wgpu::ShaderModule,
    vs: &'a str,
    fs: &'a str,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    /// The fragment stage's pipeline constants.
    constants: &'a [(&'a str, f64)],
    targets: &'a [wgpu::TextureFormat],
    depth: Option<wgpu::DepthStencilState>,
}

fn render_pipeline(
    device: &wgpu::Device,
    bind_layout: &wgpu::BindGroupLayout,
    s: PipelineSpec,
) -> wgpu::RenderPipeline {
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(s.label),
        bind_group_layouts: &[Some(bind_layout)],
        immediate_size: 0,
    });
    let targets: Vec<_> = s
        .targets
        .iter()
        .map(|&format| {
            Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })
        })
        .collect();
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(s.label),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: s.module,
            entry_point: Some(s.vs),
            compilation_options: Default::default(),
            buffers: s.buffers,
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: s.depth,
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: s.module,
            entry_point: Some(s.fs),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: s.constants,
                ..Default::default()
            },
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}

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
    /// The view passes' bind groups, after any of their textures changed:
    /// none samples a texture it draws into.
    fn rebind(&mut self) {
        let film = self.film.as_ref().map_or(&self.film_stand_in, |f| &f.view);
        let bind = |dry, water, wide| {
            pane_bind_group(
                &self.device,
                &self.pane_layout,
                &self.pane_uniforms,
                [
                    &self.caps.view,
                    dry,
                    self.live.as_ref().map_or(&self.live_stand_in, |l| &l.view),
                    water,
                    wide,
                    film,
                    &self.caps_in.view,
                ],
                &self.faces,
                &self.sampler,
            )
        };
        self.pane_bind = bind(&self.dry_view, &self.water_stand_in, &self.layers.wide);
        self.dry_bind = bind(&self.stand_in, &self.water_stand_in, &self.stand_in);
        self.compose_bind = bind(&self.dry_view, &self.layers.water, &self.layers.wide);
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
        self.live = Some(Live::new(
            &self.device,
            width,
            height,
            fov_deg,
            &self.sampler,
            &self.srgb_mips,
        ));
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
        self.faces = Self::upload_faces(&self.device, &self.queue, cuboid, &self.face_mips, &self.sampler);
        self.wiper_light = crate::optics::wipers::sky_light(cuboid);
        self.room_light = crate::optics::film::room_light(cuboid);
        self.dry_stale = true;
        self.rebind();
    }

    /// Pixels traced in the last frame, and all of them (the rest were
    /// copied from the pane without water).
    pub fn traced_pixels(&self) -> (u64, u64) {
        let traced = self
            .span_corners
            .chunks(6)
            .map(|s| u64::from(s[5][0] - s[0][0]) * u64::from(s[5][1] - s[0][1]))
            .sum();
        (traced, u64::from(self.width) * u64::from(self.height))
    }

    /// Caps drawn in the last frame's caps pass (on S2 and S1): all of them
    /// when their textures were drawn afresh, those over the tiles where
    /// caps changed otherwise, none when nothing changed.
    pub fn caps_drawn(&self) -> u32 {
        self.caps.drawn + self.caps_in.drawn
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
