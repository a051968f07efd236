//! Pass 3: the view. The ray of Fig. 6 traced through the slab and the
//! droplet found in the caps texture, looked up in the cuboid (`fs` of
//! shaders/pane.wgsl), over the screen spans whose rays can meet water
//! (`optics::footprints`, on the CPU from the marks' footprints); over the
//! gaps between them the pane without water is copied (`fs_copy`), which
//! is what the trace would give there, so the frame is the full trace's,
//! pixel for pixel. Its pipelines carry only the features the frame uses
//! (`trace_pipelines`).

use super::resources::{render_pipeline, upload_vertices, vertex_buffer, PipelineSpec};
use super::trace_pipelines::{TraceFeatures, TracePipelines, TraceTarget};
use crate::optics::{footprints, Cap, Pane, View};

/// The vertices of the traced spans and of the gaps between them: a
/// corner's (x, y) in pixels (`optics::footprints`).
pub(super) const SPAN_BUFFER: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: 4,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![0 => Uint16x2],
};

pub(super) struct TracePass {
    pipelines: TracePipelines,
    copy_pipeline: wgpu::RenderPipeline,
    /// The features this frame uses.
    features: TraceFeatures,
    /// The marks' screen quads, the spans that cover them as triangles
    /// (pixel corners) and their buffer.
    quads: Vec<glam::Vec2>,
    span_corners: Vec<[u16; 2]>,
    spans: wgpu::Buffer,
    /// The rest of the frame, where the pane without water is copied.
    gap_corners: Vec<[u16; 2]>,
    gaps: wgpu::Buffer,
    /// What the spans were made from (the view, the pane, the size, the
    /// marks' bits): the same again (still water) makes the same spans, so
    /// the frame keeps them instead of solving every quad again.
    made_from: Option<(View, Pane, (u32, u32))>,
    made_marks: Vec<[u32; 5]>,
}

fn mark_bits(c: &Cap) -> [u32; 5] {
    [c.a, c.b, c.r, c.z0, c.foot].map(f32::to_bits)
}

fn corner_bytes(c: &[[u16; 2]]) -> &[u8] {
    bytemuck::cast_slice(c)
}

impl TracePass {
    pub(super) fn new(
        device: &wgpu::Device,
        module: &wgpu::ShaderModule,
        layout: &wgpu::BindGroupLayout,
        format: wgpu::TextureFormat,
    ) -> TracePass {
        let copy_pipeline = render_pipeline(
            device,
            layout,
            PipelineSpec {
                vs: "vs_span",
                buffers: &[Some(SPAN_BUFFER)],
                ..PipelineSpec::full_screen("pane copy", module, "fs_copy", &[format])
            },
        );
        TracePass {
            pipelines: TracePipelines::new(module.clone(), layout.clone(), format),
            copy_pipeline,
            features: TraceFeatures::default(),
            quads: Vec::new(),
            span_corners: Vec::new(),
            spans: vertex_buffer(device, "spans", 4 * 1024),
            gap_corners: Vec::new(),
            gaps: vertex_buffer(device, "gaps", 4 * 1024),
            made_from: None,
            made_marks: Vec::new(),
        }
    }

    /// The spans to trace at `size`: those of the discs on S2 (`marks`)
    /// whose rays can meet water or a blade.
    pub(super) fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        view: &View,
        pane: &Pane,
        marks: &[Cap],
        size: (u32, u32),
        features: TraceFeatures,
    ) {
        self.features = features;
        let same_view = self
            .made_from
            .as_ref()
            .is_some_and(|(v, p, s)| v == view && p == pane && *s == size);
        if same_view
            && self.made_marks.len() == marks.len()
            && self.made_marks.iter().zip(marks).all(|(m, c)| *m == mark_bits(c))
        {
            return;
        }
        if !same_view {
            self.made_from = Some((view.clone(), *pane, size));
            self.made_marks.clear();
        }
        // Each mark's quad: kept where the mark at that place in the list is
        // the one it was made for (most droplets stand still), solved anew
        // elsewhere.
        self.quads.resize(6 * marks.len(), glam::Vec2::ZERO);
        for (k, c) in marks.iter().enumerate() {
            let bits = mark_bits(c);
            if self.made_marks.get(k) != Some(&bits) {
                self.quads[6 * k..6 * k + 6].copy_from_slice(&footprints::quad(view, pane, c, size.0, size.1));
            }
        }
        self.made_marks.clear();
        self.made_marks.extend(marks.iter().map(mark_bits));
        let t0 = std::time::Instant::now();
        footprints::spans(&self.quads, size.0, size.1, &mut self.span_corners);
        footprints::gaps(&self.span_corners, size.0, size.1, &mut self.gap_corners);
        if std::env::var("PROF").is_ok() { eprintln!("  spans+gaps {:?}", t0.elapsed()); }
        upload_vertices(
            device,
            queue,
            &mut self.spans,
            "spans",
            corner_bytes(&self.span_corners),
        );
        upload_vertices(device, queue, &mut self.gaps, "gaps", corner_bytes(&self.gap_corners));
    }

    /// Makes the pipeline `record` will use for `target`, if any is needed.
    pub(super) fn make_pipeline(&mut self, device: &wgpu::Device, target: TraceTarget) {
        if !self.span_corners.is_empty() {
            self.pipelines.make(device, target, self.features);
        }
    }

    /// Into a pass over the target: the copy over the gaps (unless the
    /// frame is transparent where dry, showing only the water), then the
    /// trace over the spans.
    pub(super) fn record_screen(&self, pass: &mut wgpu::RenderPass, bind: &wgpu::BindGroup, transparent: bool) {
        pass.set_bind_group(0, bind, &[]);
        if !transparent && !self.gap_corners.is_empty() {
            pass.set_pipeline(&self.copy_pipeline);
            pass.set_vertex_buffer(0, self.gaps.slice(..));
            pass.draw(0..self.gap_corners.len() as u32, 0..1);
        }
        self.record_spans(pass, TraceTarget::Screen);
    }

    /// Into a pass over the water's picture: the trace over the spans.
    pub(super) fn record_water(&self, pass: &mut wgpu::RenderPass, bind: &wgpu::BindGroup) {
        pass.set_bind_group(0, bind, &[]);
        self.record_spans(pass, TraceTarget::WaterPicture);
    }

    fn record_spans(&self, pass: &mut wgpu::RenderPass, target: TraceTarget) {
        if !self.span_corners.is_empty() {
            pass.set_pipeline(self.pipelines.get(target, self.features));
            pass.set_vertex_buffer(0, self.spans.slice(..));
            pass.draw(0..self.span_corners.len() as u32, 0..1);
        }
    }

    /// Pixels traced in the last frame.
    pub(super) fn traced_pixels(&self) -> u64 {
        self.span_corners
            .chunks(6)
            .map(|s| u64::from(s[5][0] - s[0][0]) * u64::from(s[5][1] - s[0][1]))
            .sum()
    }
}
