//! The GPU path of §3 on wgpu: built from a device, a queue and a target
//! format; `resize`, then each frame `prepare` (the simulation's state) and
//! `render` (recorded into the caller's encoder, as egui-wgpu does). It
//! knows no window, canvas or DOM, so native tests render offscreen with it
//! and the page draws on a canvas with it.
//!
//! A frame is these passes, each a file that owns its resources, so that
//! its cost follows the water on the pane rather than the number of
//! droplets or the canvas's size:
//! 1. `caps_pass`: every wet point's cap as a quad into a pane-space
//!    texture (the union of §2.3), drawn again only where caps changed.
//! 2. `dry_pass`: the pane without water, traced in full, only when the
//!    view, the scene or the size change.
//! 3. `trace_pass`: the ray of Fig. 6 traced over the screen spans whose
//!    rays can meet water, the pane without water copied elsewhere.
//! 4. `compose_pass`: with the lens out of focus at the glass, fog or mist,
//!    the water's picture blurred and laid over the pane without water.
//!
//! The teaching views (`lattice_pass`) show the lattice's mass or affinity
//! instead. `background` holds the cuboid's faces or a video background;
//! `pane_bindings` the pane shader's bindings the passes share; `uniforms`
//! the shaders' uniform blocks as Rust structs. Everything stays within
//! `Limits::downlevel_webgl2_defaults()`: no compute, no storage buffers.

use crate::optics::Cuboid;
use background::BackgroundTextures;
use caps_pass::CapsPass;
use compose_pass::ComposePass;
use dry_pass::DryPass;
pub use gpu_timer::{GpuTimer, GPU_TIMED_EVERY};
use lattice_pass::LatticePass;
use pane_bindings::{PaneBindings, PaneTextures};
use resources::{plain_texture, shader_module};
use std::fmt;
use trace_pass::TracePass;

pub use crate::optics::ViewMode;
pub use video::VIDEO_FORMAT;

mod background;
mod caps_layer;
mod caps_pass;
mod capture;
mod compose_pass;
mod dry_pass;
mod faces;
mod frame;
mod gpu_timer;
mod lattice_pass;
mod mips;
#[cfg(not(target_arch = "wasm32"))]
mod offscreen;
mod pane_bindings;
mod resources;
mod trace_pass;
mod trace_pipelines;
pub mod uniforms;
mod video;
pub use capture::{Capture, MAX_PICTURE};
#[cfg(not(target_arch = "wasm32"))]
pub use offscreen::Offscreen;

/// The water's picture: premultiplied linear colour and cover, filterable
/// and renderable on WebGPU and WebGL2 (EXT_color_buffer_half_float /
/// _float, which the caps pass already needs).
pub(super) const WATER_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

/// The WGSL sources as the renderer compiles them (WGSL has no includes:
/// `common.wgsl` goes before the full-screen shaders, pane.wgsl's parts
/// after it), without their comments (`build.rs`), validated by naga in a
/// native test.
pub const CAPS_WGSL: &str = include_str!(concat!(env!("OUT_DIR"), "/shaders/caps.wgsl"));
pub const PANE_WGSL: &str = concat!(
    include_str!(concat!(env!("OUT_DIR"), "/shaders/common.wgsl")),
    include_str!(concat!(env!("OUT_DIR"), "/shaders/pane.wgsl")),
    include_str!(concat!(env!("OUT_DIR"), "/shaders/pane/lookup.wgsl")),
    include_str!(concat!(env!("OUT_DIR"), "/shaders/pane/trace.wgsl")),
    include_str!(concat!(env!("OUT_DIR"), "/shaders/pane/cover.wgsl")),
    include_str!(concat!(env!("OUT_DIR"), "/shaders/pane/compose.wgsl")),
    include_str!(concat!(env!("OUT_DIR"), "/shaders/pane/curve.wgsl")),
);
pub const LATTICE_WGSL: &str = concat!(
    include_str!(concat!(env!("OUT_DIR"), "/shaders/common.wgsl")),
    include_str!(concat!(env!("OUT_DIR"), "/shaders/lattice.wgsl"))
);
pub const MIP_WGSL: &str = concat!(
    include_str!(concat!(env!("OUT_DIR"), "/shaders/common.wgsl")),
    include_str!(concat!(env!("OUT_DIR"), "/shaders/mip.wgsl"))
);

/// Caps texels per lattice pitch: four, so a texel is 0.05 cm at the default
/// pitch, finer than a pixel of the paper's 512 × 395 frame.
pub const CAPS_TEXELS_PER_POINT: u32 = 4;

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
/// resolution limits); timestamp queries where the adapter has them
/// (`GpuTimer`), nothing else optional. Used natively and in the page.
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    wgpu::DeviceDescriptor {
        label: Some("rainpane"),
        required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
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
    /// Anti-aliased as `optics::Sampling::Covered` samples (else one ray
    /// through each pixel's centre, `Sampling::Centre`).
    antialias: bool,
    sampler: wgpu::Sampler,
    /// Bound in the dry pass where the textures it draws into would be (a
    /// texture can't be sampled and drawn to in one pass).
    stand_in: wgpu::TextureView,
    background: BackgroundTextures,
    bindings: PaneBindings,
    groups: PaneGroups,
    caps: CapsPass,
    dry: DryPass,
    trace: TracePass,
    /// The caps on S2 and on S1, kept from frame to frame.
    outer_caps: crate::optics::CapSet,
    inner_caps: crate::optics::CapSet,
    compose: ComposePass,
    lattice: LatticePass,
    /// This frame's: the Fresnel blend (else the paper's rule); drawn in
    /// layers (`compose_pass`).
    blend: bool,
    layered: bool,
    /// The picture on the target is not this state's: something that the
    /// frame reads changed since it was last drawn (`due`).
    redraw: bool,
}

/// The pane shader's bind groups, one a pass (none samples a texture it
/// draws into).
struct PaneGroups {
    trace: wgpu::BindGroup,
    dry: wgpu::BindGroup,
    compose: wgpu::BindGroup,
}

/// What the bind groups are made of: the layout, the sampler, a stand-in
/// texture, and the textures the background and the passes hold.
struct GroupSources<'a> {
    bindings: &'a PaneBindings,
    sampler: &'a wgpu::Sampler,
    stand_in: &'a wgpu::TextureView,
    background: &'a BackgroundTextures,
    caps: &'a CapsPass,
    dry: &'a DryPass,
    compose: &'a ComposePass,
}

impl Renderer {
    /// A renderer drawing into targets of `format`, from a device created
    /// with at least `Limits::downlevel_webgl2_defaults()` (`device_descriptor`);
    /// `caps_float32` from `caps_float32_supported`.
    pub fn new(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        format: wgpu::TextureFormat,
        caps_float32: bool,
    ) -> Renderer {
        let (device, queue) = (device.clone(), queue.clone());
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("faces"),
            address_mode_u: wgpu::AddressMode::ClampToEdge,
            address_mode_v: wgpu::AddressMode::ClampToEdge,
            address_mode_w: wgpu::AddressMode::ClampToEdge,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            // Between mip levels (a video background's, the faces', the water's).
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            ..Default::default()
        });
        let pane = shader_module(&device, "pane.wgsl", PANE_WGSL);
        let bindings = PaneBindings::new(&device);
        let background = BackgroundTextures::new(&device, &queue, &sampler);
        let caps = CapsPass::new(&device, caps_float32);
        let dry = DryPass::new(&device, &pane, &bindings.layout, format, caps_float32);
        let trace = TracePass::new(&device, &pane, &bindings.layout, format);
        let compose = ComposePass::new(&device, &pane, &bindings.layout, &sampler, format);
        let lattice = LatticePass::new(&device, format);
        let stand_in = plain_texture(&device, "stand-in", format, (1, 1));
        let groups = Self::groups(
            &device,
            GroupSources {
                bindings: &bindings,
                sampler: &sampler,
                stand_in: &stand_in,
                background: &background,
                caps: &caps,
                dry: &dry,
                compose: &compose,
            },
        );
        Renderer {
            device,
            queue,
            format,
            width: 1,
            height: 1,
            mode: ViewMode::Rendered,
            transparent: false,
            antialias: false,
            sampler,
            stand_in,
            background,
            bindings,
            groups,
            caps,
            dry,
            trace,
            outer_caps: Default::default(),
            inner_caps: Default::default(),
            compose,
            lattice,
            blend: false,
            layered: false,
            redraw: true,
        }
    }

    fn groups(device: &wgpu::Device, sources: GroupSources) -> PaneGroups {
        let GroupSources {
            bindings,
            sampler,
            stand_in,
            background,
            caps,
            dry,
            compose,
        } = sources;
        let textures = |dry, water, wide, s2| PaneTextures {
            caps: &caps.outer.view,
            faces: &background.faces.view,
            sampler,
            dry,
            video: background.video_view(),
            water,
            wide,
            film: compose.film_view(),
            caps_in: &caps.inner.view,
            s2,
        };
        let layers = &compose.layers;
        PaneGroups {
            trace: bindings.group(
                device,
                "trace",
                &textures(&dry.view, &compose.water_stand_in, &layers.wide, &dry.s2),
            ),
            dry: bindings.group(
                device,
                "pane without water",
                &textures(stand_in, &compose.water_stand_in, stand_in, stand_in),
            ),
            compose: bindings.group(
                device,
                "layers",
                &textures(&dry.view, &layers.water, &layers.wide, &dry.s2),
            ),
        }
    }

    /// The bind groups again, after any of their textures changed.
    fn rebind(&mut self) {
        self.redraw = true;
        self.groups = Self::groups(
            &self.device,
            GroupSources {
                bindings: &self.bindings,
                sampler: &self.sampler,
                stand_in: &self.stand_in,
                background: &self.background,
                caps: &self.caps,
                dry: &self.dry,
                compose: &self.compose,
            },
        );
    }

    /// The target's size in pixels. A target given a size again (a canvas
    /// whose size is set is cleared) is drawn again at the next frame.
    pub fn resize(&mut self, width: u32, height: u32) {
        self.width = width.max(1);
        self.height = height.max(1);
        self.redraw = true;
    }

    /// Whether the frame `prepare` took would draw a picture other than the
    /// one last drawn by `render`: the caps, spans, uniforms, film, pane
    /// without water, background, features, size or mode changed. When not,
    /// a target that still holds the last frame needs no drawing (a still
    /// pane submits nothing); the picture is the same bit for bit.
    pub fn due(&self) -> bool {
        self.redraw
    }

    /// The next frame is drawn even if nothing it shows changed (a
    /// benchmark's frame time; a target something else drew over).
    pub fn invalidate(&mut self) {
        self.redraw = true;
    }

    /// The frame `prepare` took is not drawn (it was not due): it drew no
    /// caps.
    pub fn keep_last(&mut self) {
        self.caps.skip();
    }

    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    pub fn set_mode(&mut self, mode: ViewMode) {
        self.redraw |= self.mode != mode;
        self.mode = mode;
    }

    /// A video background (a video, the webcam, a page element) of `width ×
    /// height` texels spanning `fov_deg` across, as
    /// `optics::backgrounds::PhotoLook` shows a photo; its frames go into
    /// `video_texture` (level 0), then `video_frame` says one arrived.
    pub fn set_video(&mut self, width: u32, height: u32, fov_deg: f32) {
        self.background
            .set_video(&self.device, &self.sampler, width, height, fov_deg);
        self.dry.invalidate();
        self.rebind();
    }

    /// Back to the cuboid's faces.
    pub fn clear_video(&mut self) {
        if self.background.video.take().is_some() {
            self.dry.invalidate();
            self.rebind();
        }
    }

    /// The texture a video's frames are copied into (level 0).
    pub fn video_texture(&self) -> Option<&wgpu::Texture> {
        self.background.video.as_ref().map(|v| &v.texture)
    }

    /// A new frame is in `video_texture`: its levels and the pane without
    /// water are made again before the next frame is drawn.
    pub fn video_frame(&mut self) {
        if let Some(v) = &mut self.background.video {
            v.stale = true;
            self.redraw = true;
        }
    }

    /// A frame from RGBA bytes (`width × height × 4`, as `set_video` said).
    pub fn upload_video_frame(&mut self, rgba: &[u8]) {
        if let Some(v) = &mut self.background.video {
            v.upload(&self.queue, rgba);
            self.redraw = true;
        }
    }

    /// Frames transparent where the glass is dry, premultiplied: the canvas
    /// must then be composited with premultiplied alpha.
    pub fn set_transparent(&mut self, on: bool) {
        self.redraw |= self.transparent != on;
        self.transparent = on;
    }

    pub fn transparent(&self) -> bool {
        self.transparent
    }

    /// Each pixel anti-aliased (`optics::Sampling::Covered`) or one ray
    /// through its centre (`Sampling::Centre`, the default).
    pub fn set_antialias(&mut self, on: bool) {
        self.redraw |= self.antialias != on;
        self.antialias = on;
    }

    pub fn antialias(&self) -> bool {
        self.antialias
    }

    pub fn mode(&self) -> ViewMode {
        self.mode
    }

    /// Uploads six new faces.
    pub fn set_cuboid(&mut self, cuboid: &Cuboid) {
        self.background
            .set_cuboid(&self.device, &self.queue, &self.sampler, cuboid);
        self.dry.invalidate();
        self.rebind();
    }

    /// Makes ahead, between frames, one of the pipelines the next frames
    /// may switch to (a lens, fog, the wipers, a video turned on or off, the
    /// Fresnel blend, a teaching view), so the frame that first uses it does
    /// not wait for its compiling; how many are left (0: all made). A page
    /// calls it when idle.
    pub fn warm_up(&mut self) -> usize {
        let target = self.trace_target();
        if self.trace.pipelines_left(target) > 0 {
            self.trace.make_next_pipeline(&self.device, target);
        } else if !self.lattice.made() {
            self.lattice.make(&self.device);
        } else {
            self.dry.make_next(&self.device);
        }
        self.trace.pipelines_left(target) + self.dry.left() + usize::from(!self.lattice.made())
    }

    /// What the trace draws into this frame: the water's own picture when
    /// the frame is laid in layers (fog, a lens), else the screen.
    fn trace_target(&self) -> trace_pipelines::TraceTarget {
        if self.layered {
            trace_pipelines::TraceTarget::WaterPicture
        } else {
            trace_pipelines::TraceTarget::Screen
        }
    }

    /// How many of the pipelines made when first used are made: the
    /// trace's, the pane without water's and the teaching views'.
    pub fn pipelines_made(&self) -> usize {
        self.trace.pipelines_made() + self.dry.made() + usize::from(self.lattice.made())
    }

    /// How many of the trace's pipelines are made (one per set of features
    /// and target, `warm_up`).
    pub fn trace_pipelines_made(&self) -> usize {
        self.trace.pipelines_made()
    }

    /// Pixels traced in the last frame, and all of them (the rest were
    /// copied from the pane without water).
    pub fn traced_pixels(&self) -> (u64, u64) {
        (
            self.trace.traced_pixels(),
            u64::from(self.width) * u64::from(self.height),
        )
    }

    /// Caps drawn in the last frame's caps pass (on S2 and S1): all of them
    /// when their textures were drawn afresh, those over the tiles where
    /// caps changed otherwise, none when nothing changed.
    pub fn caps_drawn(&self) -> u32 {
        self.caps.drawn()
    }

    /// How many times the pane without water has been drawn: once, then
    /// again only when the view, the scene or the size change.
    pub fn dry_draws(&self) -> u64 {
        self.dry.draws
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
