//! The trace's pipelines, one for each set of its optional parts that a
//! frame uses, made when first needed.
//!
//! Why: a software rasteriser (SwiftShader, under Chromium's WebGL2 and
//! WebGPU alike) emits every block of a shader for every SIMD lane, taken
//! or not, uniform condition or not; only its loops stop when no lane goes
//! on. A part the frame doesn't use (a live background, the lens's blur,
//! the wiper blades, drops on S1, the Fresnel blend) therefore costs its
//! whole code in every traced pixel unless it is left out of the pipeline,
//! which a pipeline constant does (the driver folds the dead branch away).
//! Measured: leaving out the live background, the lens and the blades
//! took the WebGL2 frame at 1280 × 720 with 10,000 droplets from 554 ms to
//! 384 ms. The passes drawn only when the view changes keep every part,
//! chosen by the uniforms.

use super::{compose, render_pipeline, PipelineSpec, SPAN_BUFFER};
use std::collections::HashMap;

/// The trace's optional parts, as pipeline constants of shaders/pane.wgsl.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub(super) struct Parts {
    /// RayRule::FresnelBlend (else the paper's rule).
    pub blend: bool,
    /// Droplets on S1.
    pub inner: bool,
    /// A live background instead of the cuboid's faces.
    pub live: bool,
    /// A lens with an aperture (blurring dry rays).
    pub lens: bool,
    /// Wiper blades on the glass.
    pub wipers: bool,
}

impl Parts {
    pub fn constants(self) -> [(&'static str, f64); 5] {
        let f = |b: bool| if b { 1.0 } else { 0.0 };
        [
            ("FRESNEL_BLEND", f(self.blend)),
            ("INNER_CAPS", f(self.inner)),
            ("LIVE", f(self.live)),
            ("LENS", f(self.lens)),
            ("WIPERS", f(self.wipers)),
        ]
    }
}

/// What the traced pipeline draws into.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Traced {
    /// `fs` over the tiles, into the target.
    View,
    /// `fs_layer` over the tiles, into the water's picture (compose).
    Layer,
}

pub(super) struct TracedPipelines {
    module: wgpu::ShaderModule,
    layout: wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
    made: HashMap<(Traced, Parts), wgpu::RenderPipeline>,
}

impl TracedPipelines {
    pub fn new(module: wgpu::ShaderModule, layout: wgpu::BindGroupLayout, format: wgpu::TextureFormat) -> Self {
        TracedPipelines {
            module,
            layout,
            format,
            made: HashMap::new(),
        }
    }

    /// Makes the pipeline for `which` with `parts` unless it is made.
    pub fn make(&mut self, device: &wgpu::Device, which: Traced, parts: Parts) {
        if self.made.contains_key(&(which, parts)) {
            return;
        }
        let (fs, format) = match which {
            Traced::View => ("fs", self.format),
            Traced::Layer => ("fs_layer", compose::WATER_FORMAT),
        };
        let pipeline = render_pipeline(
            device,
            &self.layout,
            PipelineSpec {
                label: fs,
                module: &self.module,
                vs: "vs_span",
                fs,
                buffers: &[Some(SPAN_BUFFER)],
                constants: &parts.constants(),
                targets: &[format],
                depth: None,
            },
        );
        self.made.insert((which, parts), pipeline);
    }

    /// The pipeline `make` made.
    pub fn get(&self, which: Traced, parts: Parts) -> &wgpu::RenderPipeline {
        &self.made[&(which, parts)]
    }
}
