//! Recording a frame: the live background's mip levels when a frame came,
//! the caps pass, the pane without water when its key changed, then the
//! copy and the trace over the tiles (or the teaching view).

use super::*;

impl Renderer {
    /// Records and submits the frame into `target` (of the renderer's format
    /// and size).
    pub fn render(&mut self, target: &wgpu::TextureView) {
        let mut enc = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        if let Some(l) = self.live.as_mut().filter(|l| l.stale) {
            l.make_levels(&mut enc, &self.srgb_mips);
            self.dry_stale = true;
        }
        // The lattice views need their image, made in update().
        let rendered = self.mode == ViewMode::Rendered || self.lattice_tex.is_none();
        let traced = if self.layered {
            variants::Traced::Layer
        } else {
            variants::Traced::View
        };
        if rendered && !self.span_corners.is_empty() {
            self.traced.make(&self.device, traced, self.parts);
        }
        if rendered {
            // The caps on S2 and on S1, where they changed.
            for layer in [&mut self.caps, &mut self.caps_in] {
                layer.draw(
                    &mut enc,
                    &self.caps_pipeline,
                    &self.caps_clear_pipeline,
                    &self.caps_bind,
                );
            }
            if self.dry_stale {
                self.dry_stale = false;
                self.dry_draws += 1;
                let attach = |view| {
                    Some(wgpu::RenderPassColorAttachment {
                        view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                            store: wgpu::StoreOp::Store,
                        },
                    })
                };
                // With fog or mist, what the pane shows through the fog's cone too.
                let both = [attach(&self.dry_view), attach(&self.layers.wide)];
                let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("pane without water"),
                    color_attachments: if self.film_on { &both } else { &both[..1] },
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                let pipelines = if self.film_on {
                    &self.dry_wide_pipelines
                } else {
                    &self.dry_pipelines
                };
                pass.set_pipeline(&pipelines[self.blend as usize]);
                pass.set_bind_group(0, &self.dry_bind, &[]);
                pass.draw(0..3, 0..1);
            }
        } else {
            // The teaching views draw no caps.
            self.caps.drawn = 0;
            self.caps_in.drawn = 0;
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
            _ if self.layered => self.record_layers(&mut enc, target),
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
                if !self.transparent && !self.gap_corners.is_empty() {
                    pass.set_pipeline(&self.copy_pipeline);
                    pass.set_vertex_buffer(0, self.gaps.slice(..));
                    pass.draw(0..self.gap_corners.len() as u32, 0..1);
                }
                if !self.span_corners.is_empty() {
                    pass.set_pipeline(self.traced.get(traced, self.parts));
                    pass.set_vertex_buffer(0, self.spans.slice(..));
                    pass.draw(0..self.span_corners.len() as u32, 0..1);
                }
            }
        }
        self.queue.submit([enc.finish()]);
    }
}
