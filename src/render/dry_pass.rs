//! Pass 2: the pane without water, traced in full (`fs_dry` of
//! shaders/pane.wgsl) into a texture at the target's size, drawn only when
//! what it shows changes (the view, the scene, the size: its uniforms'
//! `dry_key`) or a video background's frame comes. With fog or mist,
//! `fs_dry_wide` draws what the pane shows through the fog's cone too. On
//! curved glass `fs_s2` draws with it each pixel's way to S2 (float32, 8
//! bytes a pixel), where the spans' trace takes the ray up.

use super::resources::{cleared, colour_pass, plain_texture, render_pipeline, PipelineSpec};
use super::uniforms::PaneUniforms;

/// A pixel's way to S2: its t to S1, the t on to S2.
const S2_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rg32Float;

pub(super) struct DryPass {
    /// Per [alone, with the fog's cone] and ray rule [the paper's, the
    /// Fresnel blend], made when first drawn or ahead (`make_next`): a
    /// first frame waits only for its own.
    pipelines: [[Option<wgpu::RenderPipeline>; 2]; 2],
    module: wgpu::ShaderModule,
    layout: wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
    pub(super) view: wgpu::TextureView,
    pub(super) size: (u32, u32),
    /// Each pixel's way to S2 on curved glass (`fs_s2`), at `s2_size`: the
    /// target's size while it is drawn, one texel else.
    pub(super) s2: wgpu::TextureView,
    s2_size: (u32, u32),
    s2_pipeline: Option<wgpu::RenderPipeline>,
    /// Due again: the view, the pane or the size changed, not just the
    /// scene behind the glass (a video's frame), which the way to S2
    /// does not see.
    s2_stale: bool,
    /// The device draws into float32 textures (else no way to S2 is kept).
    float32: bool,
    /// What it was drawn from (None: draw it).
    key: Option<(PaneUniforms, bool)>,
    pub(super) stale: bool,
    pub(super) draws: u64,
}

impl DryPass {
    pub(super) fn new(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        layout: &wgpu::BindGroupLayout,
        format: wgpu::TextureFormat,
        float32: bool,
    ) -> DryPass {
        DryPass {
            s2: plain_texture(device, "way to S2", S2_FORMAT, (1, 1)),
            s2_size: (1, 1),
            s2_pipeline: None,
            s2_stale: false,
            float32,
            pipelines: Default::default(),
            module: module.clone(),
            layout: layout.clone(),
            format,
            view: plain_texture(device, "pane without water", format, (1, 1)),
            size: (1, 1),
            key: None,
            stale: true,
            draws: 0,
        }
    }

    /// A texture of `size`; true when it is a new one (to bind again).
    pub(super) fn resize(&mut self, device: &wgpu::Device, format: wgpu::TextureFormat, size: (u32, u32)) -> bool {
        if size == self.size {
            return false;
        }
        self.size = size;
        self.view = plain_texture(device, "pane without water", format, size);
        self.key = None;
        true
    }

    /// Keeps each pixel's way to S2 (on curved glass, where the device
    /// draws into float32) or not, at the size of the pane without water:
    /// whether its texture is a new one (to bind again), and whether the
    /// spans' trace may begin at S2.
    pub(super) fn keep_s2(&mut self, device: &wgpu::Device, curved: bool) -> (bool, bool) {
        let on = curved && self.float32;
        let size = if on { self.size } else { (1, 1) };
        if size == self.s2_size {
            return (false, on);
        }
        self.s2_size = size;
        self.s2 = plain_texture(device, "way to S2", S2_FORMAT, size);
        self.s2_stale = true;
        (true, on)
    }

    /// The pipeline for the fog's cone or not (`wide`) and the ray rule
    /// (`blend`), made now if it is not yet.
    fn pipeline(&mut self, device: &wgpu::Device, wide: bool, blend: bool) -> &wgpu::RenderPipeline {
        let (module, layout, format) = (&self.module, &self.layout, self.format);
        self.pipelines[wide as usize][blend as usize].get_or_insert_with(|| {
            let constants = [("FRESNEL_BLEND", if blend { 1.0 } else { 0.0 })];
            let (one, two) = ([format], [format, format]);
            let spec = if wide {
                PipelineSpec::full_screen("pane without water, and through fog", module, "fs_dry_wide", &two)
            } else {
                PipelineSpec::full_screen("pane without water", module, "fs_dry", &one)
            };
            render_pipeline(
                device,
                layout,
                PipelineSpec {
                    constants: &constants,
                    ..spec
                },
            )
        })
    }

    /// Makes one pipeline not yet made, if any.
    pub(super) fn make_next(&mut self, device: &wgpu::Device) {
        if let Some(i) = (0..4).find(|&i| self.pipelines[i / 2][i % 2].is_none()) {
            self.pipeline(device, i / 2 == 1, i % 2 == 1);
        }
    }

    /// How many of its pipelines are made.
    pub(super) fn made(&self) -> usize {
        self.pipelines.iter().flatten().filter(|p| p.is_some()).count()
    }

    /// How many of its pipelines are not made yet.
    pub(super) fn left(&self) -> usize {
        self.pipelines.iter().flatten().count() - self.made()
    }

    /// Due again if `uniforms` (as far as it reads them) or the rule changed.
    pub(super) fn prepare(&mut self, uniforms: &PaneUniforms, blend: bool) {
        let key = (uniforms.dry_key(), blend);
        if self.key != Some(key) {
            self.key = Some(key);
            self.stale = true;
            self.s2_stale = true;
        }
    }

    /// Due again: the scene behind the pane changed.
    pub(super) fn invalidate(&mut self) {
        self.stale = true;
    }

    /// Draws it if due, and `wide` (the fog's cone) with it when given.
    pub(super) fn record(
        &mut self,
        device: &wgpu::Device,
        enc: &mut wgpu::CommandEncoder,
        bind: &wgpu::BindGroup,
        wide: Option<&wgpu::TextureView>,
        blend: bool,
    ) {
        self.record_s2(device, enc, bind);
        if !self.stale {
            return;
        }
        self.stale = false;
        self.draws += 1;
        self.pipeline(device, wide.is_some(), blend);
        let both = [
            cleared(&self.view, wgpu::Color::BLACK),
            wide.and_then(|w| cleared(w, wgpu::Color::BLACK)),
        ];
        let colour = if wide.is_some() { &both[..] } else { &both[..1] };
        let pipeline = self.pipelines[wide.is_some() as usize][blend as usize]
            .as_ref()
            .expect("made above");
        let mut pass = colour_pass(enc, "pane without water", colour);
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind, &[]);
        pass.draw(0..3, 0..1);
    }

    /// Draws each pixel's way to S2 if it is kept and due.
    fn record_s2(&mut self, device: &wgpu::Device, enc: &mut wgpu::CommandEncoder, bind: &wgpu::BindGroup) {
        if self.s2_stale && self.s2_size != (1, 1) {
            self.s2_stale = false;
            let (module, layout) = (&self.module, &self.layout);
            let pipeline = self.s2_pipeline.get_or_insert_with(|| {
                let spec = PipelineSpec::full_screen("way to S2", module, "fs_s2", &[S2_FORMAT]);
                render_pipeline(device, layout, spec)
            });
            // (Every texel is drawn; one that were not would read as no way.)
            let none = wgpu::Color {
                r: -1.0,
                ..wgpu::Color::BLACK
            };
            let target = [cleared(&self.s2, none)];
            let mut pass = colour_pass(enc, "way to S2", &target);
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, bind, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}
