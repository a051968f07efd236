//! Pass 2: the pane without water, traced in full (`fs_dry` of
//! shaders/pane.wgsl) into a texture at the target's size, drawn only when
//! what it shows changes (the view, the scene, the size: its uniforms'
//! `dry_key`) or a video background's frame comes. With fog or mist,
//! `fs_dry_wide` draws what the pane shows through the fog's cone too.

use super::resources::{cleared, colour_pass, plain_texture, render_pipeline, PipelineSpec};
use super::uniforms::PaneUniforms;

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
    ) -> DryPass {
        DryPass {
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
}
