//! One caps texture (the droplets on S2, or those on S1) of the caps pass,
//! drawn again only where its caps changed since it was last drawn.
//!
//! Most droplets on a pane stand still (below the static critical mass,
//! §2.2) while a few run or arrive, so a frame redraws only the tiles that
//! the changed caps touch (a cap gone, new, or moved): each such tile is
//! cleared (no cap, depth 1) and every cap over it drawn again, with the
//! depth test that keeps the highest surface. A cap drawn again where its
//! tile was not cleared writes what is there already (an equal depth fails
//! the test), so the texture ends as a full redraw would leave it.

use super::resources::{texture_2d, upload_vertices, vertex_buffer};
use crate::optics::{Cap, CapSet};

/// Side of a tile, caps texels.
const TILE: u32 = 32;
/// Beyond this share of the tiles, the whole texture is drawn again (fewer
/// triangles than clearing most of it tile by tile).
const FULL_SHARE: f32 = 0.5;
/// Per-vertex data of the tiles' clears: texel corners.
pub(super) const CLEAR_VERTEX_BYTES: u64 = 8;
/// Per-vertex data, six vertices a cap: pane cm (a, b), r, z0. Not
/// instanced: software rasterisers (SwiftShader) pay a draw's setup for
/// every instance, which thousands of caps made the frame's largest cost.
pub(super) const CAP_VERTEX_BYTES: u64 = 16;
pub(super) const CAP_VERTICES: usize = 6;

/// The next draw: clear `clears` tile runs (or all, `full`), then draw
/// `caps`; the texture then holds the caps over a pane of `pane` (bits of
/// its width and height, cm).
struct Plan {
    full: bool,
    clears: u32,
    caps: u32,
    pane: [u32; 3],
}

/// One caps texture (the droplets on S2, or those on S1) and its depth.
pub(super) struct CapsLayer {
    pub(super) view: wgpu::TextureView,
    depth: wgpu::TextureView,
    size: (u32, u32),
    vertices: wgpu::Buffer,
    clear_corners: wgpu::Buffer,
    /// The pane the texture's caps were drawn over (None: a new texture).
    drawn_pane: Option<[u32; 3]>,
    next: Option<Plan>,
    /// Each slot's tiles (`tile_box`), for the texel and size they were
    /// found for.
    boxes: Vec<Option<[usize; 4]>>,
    boxes_for: Option<([u32; 3], (u32, u32))>,
    tile_slots: Vec<Vec<u32>>,
    /// Caps drawn in the last frame.
    pub(super) drawn: u32,
    /// How far beyond its footprint a texel keeps a cap (cm): a change
    /// draws the texture again in full.
    pub(super) widen: f32,
}

/// The tiles (first and last across, first and last down) of a cap's
/// texels with one to spare each way: the quad the caps pass draws for it
/// (its footprint widened by `widen`), or None when it lies off the
/// texture (or has a NaN edge: then only full redraws draw it).
fn tile_box(c: &Cap, texel: (f32, f32), size: (u32, u32), widen: f32) -> Option<[usize; 4]> {
    let Cap { a, b, r, z0, .. } = *c;
    // As shaders/caps.wgsl: a bead past 90° out to its sphere's shadow.
    let reach = ((r * r - z0 * z0).max(0.0).sqrt() + widen * 1.001).max(if z0 > 0.0 { r * 1.001 } else { 0.0 });
    let lo = |p: f32, t: f32| (p / t).floor() - 1.0;
    let hi = |p: f32, t: f32| (p / t).floor() + 1.0;
    let (x0, x1) = (lo(a - reach, texel.0), hi(a + reach, texel.0));
    let (y0, y1) = (lo(b - reach, texel.1), hi(b + reach, texel.1));
    let (w, h) = (size.0 as f32, size.1 as f32);
    if !(x1 >= 0.0 && y1 >= 0.0 && x0 < w && y0 < h) {
        return None;
    }
    let tile = |t: f32| t as usize / TILE as usize;
    Some([
        tile(x0.max(0.0)),
        tile(x1.min(w - 1.0)),
        tile(y0.max(0.0)),
        tile(y1.min(h - 1.0)),
    ])
}

/// The tiles (indices, rows of `across`) of a tile box.
fn box_tiles([x0, x1, y0, y1]: [usize; 4], across: usize) -> impl Iterator<Item = usize> {
    (y0..=y1).flat_map(move |ty| (x0..=x1).map(move |tx| ty * across + tx))
}

/// One upload's drawing: the whole texture (`full`) or the caps in `slots`,
/// after clearing the texel `runs`; `pane` the texture's size in texels.
struct Draw<'r, I> {
    full: bool,
    runs: &'r [f32],
    pane: [u32; 3],
    slots: I,
}

impl CapsLayer {
    pub(super) fn new(device: &wgpu::Device, format: wgpu::TextureFormat, label: &str) -> CapsLayer {
        let (view, depth) = Self::targets(device, format, (1, 1));
        CapsLayer {
            view,
            depth,
            size: (1, 1),
            vertices: vertex_buffer(device, label, CAP_VERTEX_BYTES * CAP_VERTICES as u64 * 64),
            clear_corners: vertex_buffer(device, "caps clears", CLEAR_VERTEX_BYTES * 6 * 16),
            drawn_pane: None,
            next: None,
            boxes: Vec::new(),
            boxes_for: None,
            tile_slots: Vec::new(),
            drawn: 0,
            widen: 0.0,
        }
    }

    fn targets(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        size: (u32, u32),
    ) -> (wgpu::TextureView, wgpu::TextureView) {
        use wgpu::TextureUsages as U;
        let caps = texture_2d(device, "caps", format, size, U::RENDER_ATTACHMENT | U::TEXTURE_BINDING);
        let depth = texture_2d(
            device,
            "caps depth",
            wgpu::TextureFormat::Depth32Float,
            size,
            U::RENDER_ATTACHMENT,
        );
        (
            caps.create_view(&Default::default()),
            depth.create_view(&Default::default()),
        )
    }

    /// A texture of `size` texels; true when it is a new one (to bind).
    pub(super) fn resize(&mut self, device: &wgpu::Device, format: wgpu::TextureFormat, size: (u32, u32)) -> bool {
        if size == self.size {
            return false;
        }
        (self.view, self.depth) = Self::targets(device, format, size);
        self.size = size;
        self.drawn_pane = None;
        true
    }

    /// Plans the next draw of `set`'s caps over a pane of `pane_cm`, each
    /// kept `widen` cm beyond its footprint (`shaders/caps.wgsl`): nothing
    /// when the texture holds them already (or will, once the planned draw
    /// is recorded), the tiles where they changed when it holds the caps
    /// before this update, else all.
    pub(super) fn plan(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, set: &CapSet, pane_cm: (f32, f32)) {
        let (size, widen) = (self.size, self.widen);
        let pane = [pane_cm.0.to_bits(), pane_cm.1.to_bits(), widen.to_bits()];
        let texel = (pane_cm.0 / size.0 as f32, pane_cm.1 / size.1 as f32);
        // The slots' tiles, kept with the slots, and each tile's slots.
        let tiles = (size.0.div_ceil(TILE) as usize, size.1.div_ceil(TILE) as usize);
        let old_boxes = if set.full() || self.boxes_for != Some((pane, size)) {
            self.boxes_for = Some((pane, size));
            self.boxes.clear();
            self.boxes.extend(
                set.slots()
                    .iter()
                    .map(|c| c.as_ref().and_then(|c| tile_box(c, texel, size, widen))),
            );
            self.tile_slots.iter_mut().for_each(Vec::clear);
            self.tile_slots.resize_with(tiles.0 * tiles.1, Vec::new);
            for (slot, b) in self.boxes.iter().enumerate() {
                for t in b.iter().flat_map(|b| box_tiles(*b, tiles.0)) {
                    self.tile_slots[t].push(slot as u32);
                }
            }
            None
        } else {
            self.boxes.resize(set.slots().len(), None);
            let mut old = Vec::with_capacity(set.changes().len());
            for ch in set.changes() {
                let slot = ch.slot as usize;
                let new = ch.new.as_ref().and_then(|c| tile_box(c, texel, size, widen));
                let was = std::mem::replace(&mut self.boxes[slot], new);
                for t in was.iter().flat_map(|b| box_tiles(*b, tiles.0)) {
                    let list = &mut self.tile_slots[t];
                    if let Some(at) = list.iter().position(|&s| s == ch.slot) {
                        list.swap_remove(at);
                    }
                }
                for t in new.iter().flat_map(|b| box_tiles(*b, tiles.0)) {
                    self.tile_slots[t].push(ch.slot);
                }
                old.push(was);
            }
            Some(old)
        };
        let pending_full = matches!(&self.next, Some(p) if p.full && p.pane == pane);
        let held = self.drawn_pane == Some(pane) || pending_full;
        if held && !set.full() && set.changes().is_empty() {
            return;
        }
        let Some(old_boxes) = old_boxes.filter(|_| self.drawn_pane == Some(pane) && self.next.is_none()) else {
            return self.plan_full(device, queue, set, pane);
        };
        let mut dirty = vec![false; tiles.0 * tiles.1];
        let changed = set.changes().iter().map(|ch| self.boxes[ch.slot as usize]);
        for [x0, x1, y0, y1] in old_boxes.into_iter().chain(changed).flatten() {
            for row in dirty[y0 * tiles.0..=y1 * tiles.0 + x1].chunks_mut(tiles.0) {
                row[x0..=x1].fill(true);
            }
        }
        let count = dirty.iter().filter(|&&d| d).count();
        if count as f32 > FULL_SHARE * dirty.len() as f32 {
            return self.plan_full(device, queue, set, pane);
        }
        // The dirty tiles as runs along their rows, in texel corners.
        let mut runs = Vec::new();
        for ty in 0..tiles.1 {
            let mut tx = 0;
            while tx < tiles.0 {
                if !dirty[ty * tiles.0 + tx] {
                    tx += 1;
                    continue;
                }
                let start = tx;
                while tx < tiles.0 && dirty[ty * tiles.0 + tx] {
                    tx += 1;
                }
                let x0 = (start as u32 * TILE) as f32;
                let x1 = ((tx as u32 * TILE).min(size.0)) as f32;
                let y0 = (ty as u32 * TILE) as f32;
                let y1 = (((ty + 1) as u32 * TILE).min(size.1)) as f32;
                runs.extend_from_slice(&[x0, y0, x1, y0, x0, y1, x0, y1, x1, y0, x1, y1]);
            }
        }
        // The caps over the dirty tiles: each once.
        let mut slots: Vec<u32> = (0..dirty.len())
            .filter(|&t| dirty[t])
            .flat_map(|t| self.tile_slots[t].iter().copied())
            .collect();
        slots.sort_unstable();
        slots.dedup();
        let draw = Draw {
            full: false,
            runs: &runs,
            pane,
            slots: slots.into_iter(),
        };
        self.next = Some(self.upload(device, queue, set, draw));
    }

    /// The whole texture drawn again.
    fn plan_full(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, set: &CapSet, pane: [u32; 3]) {
        let all = 0..set.slots().len() as u32;
        let draw = Draw {
            full: true,
            runs: &[],
            pane,
            slots: all,
        };
        self.next = Some(self.upload(device, queue, set, draw));
    }

    fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        set: &CapSet,
        draw: Draw<impl Iterator<Item = u32>>,
    ) -> Plan {
        let Draw {
            full,
            runs,
            pane,
            slots,
        } = draw;
        let mut data: Vec<[f32; 4]> = Vec::new();
        let mut caps = 0;
        for slot in slots {
            if let Some(c) = &set.slots()[slot as usize] {
                data.extend((0..CAP_VERTICES).map(|_| [c.a, c.b, c.r, c.z0]));
                caps += 1;
            }
        }
        upload_vertices(
            device,
            queue,
            &mut self.vertices,
            "cap vertices",
            bytemuck::cast_slice(&data),
        );
        upload_vertices(
            device,
            queue,
            &mut self.clear_corners,
            "caps clears",
            bytemuck::cast_slice(runs),
        );
        Plan {
            full,
            clears: (runs.len() / 12) as u32,
            caps,
            pane,
        }
    }

    /// Whether a draw is planned (the texture does not hold the caps yet).
    pub(super) fn planned(&self) -> bool {
        self.next.is_some()
    }

    /// Records the planned draw, if any: the texture then holds the caps.
    pub(super) fn draw(
        &mut self,
        enc: &mut wgpu::CommandEncoder,
        pipeline: &wgpu::RenderPipeline,
        clear_pipeline: &wgpu::RenderPipeline,
        bind: &wgpu::BindGroup,
    ) {
        self.drawn = 0;
        let Some(plan) = self.next.take() else {
            return;
        };
        let (colour, depth) = if plan.full {
            (wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT), wgpu::LoadOp::Clear(1.0))
        } else {
            (wgpu::LoadOp::Load, wgpu::LoadOp::Load)
        };
        let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("caps"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &self.view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: colour,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &self.depth,
                depth_ops: Some(wgpu::Operations {
                    load: depth,
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, bind, &[]);
        if plan.clears > 0 {
            pass.set_pipeline(clear_pipeline);
            pass.set_vertex_buffer(0, self.clear_corners.slice(..));
            pass.draw(0..plan.clears * 6, 0..1);
        }
        if plan.caps > 0 {
            pass.set_pipeline(pipeline);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.draw(0..plan.caps * CAP_VERTICES as u32, 0..1);
        }
        self.drawn = plan.caps;
        self.drawn_pane = Some(plan.pane);
    }
}
