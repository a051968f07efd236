//! Pass 2: the pane without water, traced in full (`fs_dry` of
//! shaders/pane.wgsl) into a texture at the target's size, drawn only when
//! what it shows changes (the view, the scene, the size: its uniforms'
//! `dry_key`) or a video background's frame comes. With fog or mist,
//! `fs_dry_wide` draws what the pane shows through the fog's cone too.

use super::resources::{cleared, colour_pass, plain_texture, render_pipeline, PipelineSpec};
use super::uniforms::PaneUniforms;

pub(super) struct DryPass {
    /// Per ray rule, [the paper's, the Fresnel blend]: alone, and with the
    /// fog's cone.
    pipelines: [wgpu::RenderPipeline; 2],
    wide_pipelines: [wgpu::RenderPipeline; 2],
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
        let blends = [[("FRESNEL_BLEND", 0.0)], [("FRESNEL_BLEND", 1.0)]];
        let pipeline = |label, fs, targets: &[wgpu::TextureFormat], constants: &[(&str, f64)]| {
            render_pipeline(
                device,
                layout,
                PipelineSpec {
                    constants,
                    ..PipelineSpec::full_screen(label, module, fs, targets)
                },
            )
        };
        DryPass {
            pipelines: blends.map(|c| pipeline("pane without water", "fs_dry", &[format], &c)),
            wide_pipelines: blends.map(|c| {
                pipeline(
                    "pane without water, and through fog",
                    "fs_dry_wide",
                    &[format, format],
                    &c,
                )
            }),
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
        let both = [
            cleared(&self.view, wgpu::Color::BLACK),
            wide.and_then(|w| cleared(w, wgpu::Color::BLACK)),
        ];
        let colour = if wide.is_some() { &both[..] } else { &both[..1] };
        let pipelines = if wide.is_some() {
            &self.wide_pipelines
        } else {
            &self.pipelines
        };
        let mut pass = colour_pass(enc, "pane without water", colour);
        pass.set_pipeline(&pipelines[blend as usize]);
        pass.set_bind_group(0, bind, &[]);
        pass.draw(0..3, 0..1);
    }
}
