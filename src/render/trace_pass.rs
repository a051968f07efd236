//! Pass 3: the view. The ray of Fig. 6 traced through the slab and the
//! droplet found in the caps texture, looked up in the cuboid (`fs` of
//! shaders/pane.wgsl), over the screen spans whose rays can meet water
//! (`optics::footprints`, on the CPU from the marks' footprints); over the
//! gaps between them the pane without water is copied (`fs_copy`), which
//! is what the trace would give there, so the frame is the full trace's,
//! pixel for pixel. Its pipelines carry only the features the frame uses
//! (`trace_pipelines`).

use super::resources::{render_pipeline, upload_vertices, vertex_buffer, PipelineSpec};
use super::trace_pipelines::{TraceFeatures, TracePipelines, TraceTarget, SPAN_BUFFER};
use crate::optics::{footprints, Cap, CapSet, Pane, SpanSet, View};

pub(super) struct TracePass {
    pipelines: TracePipelines,
    copy_pipeline: wgpu::RenderPipeline,
    /// The features this frame uses.
    features: TraceFeatures,
    /// The spans that cover the marks' screen quads, kept from frame to
    /// frame (`optics::SpanSet`), and their buffer.
    spans: SpanSet,
    span_buffer: wgpu::Buffer,
    /// The rest of the frame, where the pane without water is copied.
    gap_corners: Vec<[u16; 2]>,
    gaps: wgpu::Buffer,
    /// What the spans were made for (the view, the pane, the size): while
    /// it stays, only the quads of caps that changed are solved again.
    made_from: Option<(View, Pane, (u32, u32))>,
    /// The blades' discs of the last frame.
    blades: Vec<Cap>,
}

/// A quad's id in the span set: the caps on S2 and S1 by slot, the blades
/// by number.
fn quad_id(layer: u32, slot: u32) -> u32 {
    slot * 3 + layer
}

fn corner_bytes(c: &[[u16; 2]]) -> &[u8] {
    bytemuck::cast_slice(c)
}

/// What the spans are made from: the view and the slab, the caps on S2
/// and on S1, the blades' marks, the target's size and the trace's features.
pub(super) struct SpanSources<'a> {
    pub view: &'a View,
    pub pane: &'a Pane,
    pub caps: (&'a CapSet, &'a CapSet),
    pub blades: Vec<Cap>,
    pub size: (u32, u32),
    pub features: TraceFeatures,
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
            spans: SpanSet::new(),
            span_buffer: vertex_buffer(device, "spans", 4 * 1024),
            gap_corners: Vec::new(),
            gaps: vertex_buffer(device, "gaps", 4 * 1024),
            made_from: None,
            blades: Vec::new(),
        }
    }

    /// The spans to trace at `size`: those of the discs on S2 whose rays
    /// can meet water (the caps on S2, `outer`, and on S1, `inner`) or a
    /// blade (`blades`, as `footprints::blade_marks` makes them); true if
    /// the spans or the features changed.
    pub(super) fn prepare(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, spans: SpanSources) -> bool {
        let SpanSources {
            view,
            pane,
            caps: (outer, inner),
            blades,
            size,
            features,
        } = spans;
        let mut changed = self.features != features;
        self.features = features;
        let quad = |c: &Cap| footprints::quad(view, pane, c, size.0, size.1);
        let inner_quad = |c: &Cap| quad(&footprints::inner_mark(pane, c));
        let same_view = self
            .made_from
            .as_ref()
            .is_some_and(|(v, p, s)| v == view && p == pane && *s == size);
        if !same_view || outer.full() || inner.full() {
            self.made_from = Some((view.clone(), *pane, size));
            self.spans.reset(size.0, size.1);
            for (layer, set) in [(0, outer), (1, inner)] {
                for (slot, c) in set.slots().iter().enumerate() {
                    if let Some(c) = c {
                        let q = if layer == 0 { quad(c) } else { inner_quad(c) };
                        self.spans.set(quad_id(layer, slot as u32), Some(&q));
                    }
                }
            }
            self.blades.clear();
        } else {
            for ch in outer.changes() {
                self.spans.set(quad_id(0, ch.slot), ch.new.as_ref().map(quad).as_ref());
            }
            for ch in inner.changes() {
                self.spans
                    .set(quad_id(1, ch.slot), ch.new.as_ref().map(inner_quad).as_ref());
            }
        }
        // The blades move while they wipe: those that did, solved again.
        for k in 0..self.blades.len().max(blades.len()) {
            let (old, new) = (self.blades.get(k), blades.get(k));
            if old.map(Cap::bits) != new.map(Cap::bits) {
                self.spans.set(quad_id(2, k as u32), new.map(quad).as_ref());
            }
        }
        self.blades = blades;
        if self.spans.finish() {
            changed = true;
            let spans = self.spans.corners();
            footprints::gaps(spans, size.0, size.1, &mut self.gap_corners);
            upload_vertices(device, queue, &mut self.span_buffer, "spans", corner_bytes(spans));
            upload_vertices(device, queue, &mut self.gaps, "gaps", corner_bytes(&self.gap_corners));
        }
        changed
    }

    /// Makes the pipeline `record` will use for `target`, if any is needed.
    pub(super) fn make_pipeline(&mut self, device: &wgpu::Device, target: TraceTarget) {
        if !self.spans.corners().is_empty() {
            self.pipelines.make(device, target, self.features);
        }
    }

    /// Makes ahead one pipeline the next frames may switch to (the last
    /// frame drawn into `target`); how many are left to make.
    pub(super) fn make_next_pipeline(&mut self, device: &wgpu::Device, target: TraceTarget) -> usize {
        self.pipelines.make_next(device, target, self.features)
    }

    /// How many pipelines the next frames may switch to from `target` are
    /// not made yet.
    pub(super) fn pipelines_left(&self, target: TraceTarget) -> usize {
        self.pipelines.left(target, self.features)
    }

    pub(super) fn pipelines_made(&self) -> usize {
        self.pipelines.count()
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
        let spans = self.spans.corners();
        if !spans.is_empty() {
            pass.set_pipeline(self.pipelines.get(target, self.features));
            pass.set_vertex_buffer(0, self.span_buffer.slice(..));
            pass.draw(0..spans.len() as u32, 0..1);
        }
    }

    /// Pixels traced in the last frame.
    pub(super) fn traced_pixels(&self) -> u64 {
        self.spans
            .corners()
            .chunks(6)
            .map(|s| u64::from(s[5][0] - s[0][0]) * u64::from(s[5][1] - s[0][1]))
            .sum()
    }
}
