//! The trace's pipelines, one for each set of its optional features that a
//! frame uses, made when first needed.
//!
//! Why: a software rasteriser (SwiftShader, under Chromium's WebGL2 and
//! WebGPU alike) emits every block of a shader for every SIMD lane, taken
//! or not, uniform condition or not; only its loops stop when no lane goes
//! on. A feature the frame doesn't use (a video background, the lens's blur,
//! the wiper blades, drops on S1, the Fresnel blend) therefore costs its
//! whole code in every traced pixel unless it is left out of the pipeline,
//! which a pipeline constant does (the driver folds the dead branch away).
//! Measured: leaving out the video background, the lens and the blades
//! took the WebGL2 frame at 1280 × 720 with 10,000 droplets from 554 ms to
//! 384 ms. The passes drawn only when the view changes keep every feature,
//! chosen by the uniforms.

use super::resources::{render_pipeline, PipelineSpec};
use super::WATER_FORMAT;
use std::collections::HashMap;

/// The vertices of the traced spans and of the gaps between them: a
/// corner's (x, y) in pixels (`optics::footprints`).
pub(super) const SPAN_BUFFER: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: 4,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![0 => Uint16x2],
};

/// The trace's optional features, as pipeline constants of shaders/pane.wgsl.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub(super) struct TraceFeatures {
    /// RayRule::FresnelBlend (else the paper's rule).
    pub blend: bool,
    /// Droplets on S1.
    pub inner: bool,
    /// A video background instead of the cuboid's faces.
    pub video: bool,
    /// A lens with an aperture (blurring dry rays).
    pub lens: bool,
    /// Wiper blades on the glass.
    pub wipers: bool,
    /// Anti-aliased (`optics::Sampling::Covered`).
    pub antialias: bool,
    /// Beads past 90°, overhanging the glass beyond their footprints.
    pub overhang: bool,
    /// Curved glass (`optics::CurvedSlab`).
    pub curved: bool,
    /// Curved glass whose meridian curves too (a windshield's crown).
    pub crown: bool,
    /// Curved glass's rays begun at S2, the way the pane without water
    /// found (`dry_pass`).
    pub from_s2: bool,
}

impl TraceFeatures {
    pub fn constants(self) -> [(&'static str, f64); 10] {
        let f = |b: bool| if b { 1.0 } else { 0.0 };
        [
            ("FRESNEL_BLEND", f(self.blend)),
            ("INNER_CAPS", f(self.inner)),
            ("VIDEO", f(self.video)),
            ("LENS", f(self.lens)),
            ("WIPERS", f(self.wipers)),
            ("ANTIALIAS", f(self.antialias)),
            ("OVERHANG", f(self.overhang)),
            ("CURVED", f(self.curved)),
            ("CROWN", f(self.crown)),
            ("FROM_S2", f(self.from_s2)),
        ]
    }
}

/// What the trace draws into.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum TraceTarget {
    /// `fs` over the spans, into the target.
    Screen,
    /// `fs_layer` over the spans, into the water's picture (`compose_pass`).
    WaterPicture,
}

pub(super) struct TracePipelines {
    module: wgpu::ShaderModule,
    layout: wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
    made: HashMap<(TraceTarget, TraceFeatures), wgpu::RenderPipeline>,
}

impl TracePipelines {
    pub fn new(module: wgpu::ShaderModule, layout: wgpu::BindGroupLayout, format: wgpu::TextureFormat) -> Self {
        TracePipelines {
            module,
            layout,
            format,
            made: HashMap::new(),
        }
    }

    /// Makes the pipeline for `which` with `features` unless it is made.
    pub fn make(&mut self, device: &wgpu::Device, which: TraceTarget, features: TraceFeatures) {
        if self.made.contains_key(&(which, features)) {
            return;
        }
        let (fs, format) = match which {
            TraceTarget::Screen => ("fs", self.format),
            TraceTarget::WaterPicture => ("fs_layer", WATER_FORMAT),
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
                constants: &features.constants(),
                targets: &[format],
                depth: None,
            },
        );
        self.made.insert((which, features), pipeline);
    }

    /// Makes one pipeline a frame may switch to from `which` with
    /// `features` (`next_ones`) unless all are made; how many are left.
    pub fn make_next(&mut self, device: &wgpu::Device, which: TraceTarget, features: TraceFeatures) -> usize {
        let left: Vec<_> = next_ones(which, features)
            .filter(|k| !self.made.contains_key(k))
            .collect();
        if let Some(&(w, f)) = left.first() {
            self.make(device, w, f);
        }
        left.len().saturating_sub(1)
    }

    /// How many of the pipelines a frame may switch to from `which` with
    /// `features` are not made yet.
    pub fn left(&self, which: TraceTarget, features: TraceFeatures) -> usize {
        next_ones(which, features)
            .filter(|k| !self.made.contains_key(k))
            .count()
    }

    /// How many pipelines are made.
    pub fn count(&self) -> usize {
        self.made.len()
    }

    /// The pipeline `make` made.
    pub fn get(&self, which: TraceTarget, features: TraceFeatures) -> &wgpu::RenderPipeline {
        &self.made[&(which, features)]
    }
}

/// The pipelines a page may switch to next from `which` with `features`:
/// each feature turned on or off (a lens, fog beading up inside, the
/// wipers, a video, the blend), and each of those into the water's picture
/// (a lens or fog lays the frame in layers), the likeliest first.
pub(super) fn next_ones(
    which: TraceTarget,
    features: TraceFeatures,
) -> impl Iterator<Item = (TraceTarget, TraceFeatures)> {
    let toggles: [fn(&mut TraceFeatures); 5] = [
        |f| f.lens = !f.lens,
        |f| f.wipers = !f.wipers,
        |f| f.inner = !f.inner,
        |f| f.video = !f.video,
        |f| f.blend = !f.blend,
    ];
    let other = match which {
        TraceTarget::Screen => TraceTarget::WaterPicture,
        TraceTarget::WaterPicture => TraceTarget::Screen,
    };
    let flipped = move |t: fn(&mut TraceFeatures)| {
        let mut f = features;
        t(&mut f);
        f
    };
    std::iter::once((which, features))
        .chain(toggles.into_iter().map(move |t| (which, flipped(t))))
        .chain(std::iter::once((other, features)))
        .chain(toggles.into_iter().map(move |t| (other, flipped(t))))
}
