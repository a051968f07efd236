//! The spans of `footprints::spans` kept from frame to frame: each quad
//! (by an id its maker keeps, one per cap slot or blade) leaves its extent
//! in the bands it crosses, and when quads change only the bands they
//! cross, before and after, are merged again. The spans are then exactly
//! those `footprints::spans` makes from all the quads (tests/spans.rs).

use super::footprints::{band_spans, quad_bands, SPAN_ROWS};
use glam::Vec2;

#[derive(Default)]
pub struct SpanSet {
    size: (u32, u32),
    /// Each id's bands (first, last), empty for none.
    bands_of: Vec<(u32, u32)>,
    /// Each band's extents: (x_min, x_max, id).
    extents: Vec<Vec<(f32, f32, u32)>>,
    /// Each band's spans, merged, as corners; whether it must be merged again.
    spans: Vec<Vec<[u16; 2]>>,
    dirty: Vec<bool>,
    any_dirty: bool,
    was_reset: bool,
    /// All bands' spans, top to bottom.
    corners: Vec<[u16; 2]>,
    scratch: Vec<(f32, f32)>,
    merged: Vec<[u16; 2]>,
}

const NO_BANDS: (u32, u32) = (1, 0);

impl SpanSet {
    pub fn new() -> SpanSet {
        SpanSet::default()
    }

    /// No quads, for a frame of `width × height`.
    pub fn reset(&mut self, width: u32, height: u32) {
        let bands = height.div_ceil(SPAN_ROWS) as usize;
        self.size = (width, height);
        self.bands_of.clear();
        self.extents.iter_mut().for_each(Vec::clear);
        self.extents.resize_with(bands, Vec::new);
        self.spans.iter_mut().for_each(Vec::clear);
        self.spans.resize_with(bands, Vec::new);
        self.dirty.clear();
        self.dirty.resize(bands, false);
        self.corners.clear();
        self.any_dirty = true;
        self.was_reset = true;
    }

    /// Quad `id` is now `quad` (six corners, as `footprints::quad` makes
    /// them), or gone (None).
    pub fn set(&mut self, id: u32, quad: Option<&[Vec2; 6]>) {
        let k = id as usize;
        if k >= self.bands_of.len() {
            self.bands_of.resize(k + 1, NO_BANDS);
        }
        let (b0, b1) = std::mem::replace(&mut self.bands_of[k], NO_BANDS);
        for b in b0..=b1 {
            self.extents[b as usize].retain(|e| e.2 != id);
            self.dirty[b as usize] = true;
            self.any_dirty = true;
        }
        let Some(q) = quad else { return };
        let mut crossed: Option<(u32, u32)> = None;
        let (extents, dirty) = (&mut self.extents, &mut self.dirty);
        quad_bands(q, self.size.0, self.size.1, |b, x0, x1| {
            // Kept in order across, so merging the band sorts a sorted list.
            let band = &mut extents[b];
            let at = band.partition_point(|e| e.0 < x0);
            band.insert(at, (x0, x1, id));
            dirty[b] = true;
            let b = b as u32;
            crossed = Some(crossed.map_or((b, b), |(f, l)| (f.min(b), l.max(b))));
        });
        if let Some(bands) = crossed {
            self.bands_of[k] = bands;
            self.any_dirty = true;
        }
    }

    /// Merges the bands that changed; true when the spans changed.
    pub fn finish(&mut self) -> bool {
        if !self.any_dirty {
            return false;
        }
        self.any_dirty = false;
        let (width, height) = self.size;
        let mut changed = std::mem::take(&mut self.was_reset);
        for b in 0..self.dirty.len() {
            if !std::mem::take(&mut self.dirty[b]) {
                continue;
            }
            self.scratch.clear();
            self.scratch.extend(self.extents[b].iter().map(|e| (e.0, e.1)));
            let mut spans = std::mem::take(&mut self.merged);
            spans.clear();
            band_spans(b, &mut self.scratch, width, height, &mut spans);
            if spans != self.spans[b] {
                changed = true;
                std::mem::swap(&mut spans, &mut self.spans[b]);
            }
            self.merged = spans;
        }
        if changed {
            self.corners.clear();
            for s in &self.spans {
                self.corners.extend_from_slice(s);
            }
        }
        changed
    }

    /// The spans, as `footprints::spans` makes them.
    pub fn corners(&self) -> &[[u16; 2]] {
        &self.corners
    }
}
