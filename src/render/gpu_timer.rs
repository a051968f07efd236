//! The GPU's own time for a frame, from timestamp queries where the device
//! has them (WebGPU's "timestamp-query"; WebGL2 has none through wgpu): an
//! empty compute pass writes a timestamp before the frame's passes and
//! another after them; the two are resolved, copied to a buffer that is
//! mapped once the GPU is done, and read there. A frame's time arrives a
//! frame or more later, so the reader gets the latest one finished. One
//! drawn frame in `GPU_TIMED_EVERY` is timed: each read costs the page's thread a
//! buffer mapping and its callback (on WebGPU about 0.15 ms of a frame's
//! main-thread time), and the GPU's time changes slowly.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// Buffers in flight: a frame whose buffers are all still mapping is not timed.
const READS: usize = 3;
/// One drawn frame in this many is timed.
pub const GPU_TIMED_EVERY: u32 = 4;

struct Read {
    buffer: wgpu::Buffer,
    busy: Arc<AtomicBool>,
}

pub struct GpuTimer {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    reads: Vec<Read>,
    /// The read buffer the frame being recorded copies into, if any is free.
    pending: Option<usize>,
    period_ns: f32,
    latest: Arc<Mutex<Option<f64>>>,
    /// Drawn frames since the last one timed.
    since: u32,
}

impl GpuTimer {
    /// None where the device was made without `Features::TIMESTAMP_QUERY`.
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Option<GpuTimer> {
        if !device.features().contains(wgpu::Features::TIMESTAMP_QUERY) {
            return None;
        }
        let set = device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("frame time"),
            ty: wgpu::QueryType::Timestamp,
            count: 2,
        });
        let buffer = |label, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: 16,
                usage,
                mapped_at_creation: false,
            })
        };
        use wgpu::BufferUsages as U;
        Some(GpuTimer {
            set,
            resolve: buffer("frame time resolved", U::QUERY_RESOLVE | U::COPY_SRC),
            reads: (0..READS)
                .map(|_| Read {
                    buffer: buffer("frame time read", U::COPY_DST | U::MAP_READ),
                    busy: Arc::new(AtomicBool::new(false)),
                })
                .collect(),
            pending: None,
            period_ns: queue.get_timestamp_period(),
            latest: Arc::new(Mutex::new(None)),
            // The first frame drawn is timed.
            since: GPU_TIMED_EVERY - 1,
        })
    }

    fn mark(&self, enc: &mut wgpu::CommandEncoder, begin: Option<u32>, end: Option<u32>) {
        let _ = enc.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("frame time"),
            timestamp_writes: Some(wgpu::ComputePassTimestampWrites {
                query_set: &self.set,
                beginning_of_pass_write_index: begin,
                end_of_pass_write_index: end,
            }),
        });
    }

    /// Before the frame's passes.
    pub fn begin(&mut self, enc: &mut wgpu::CommandEncoder) {
        self.since += 1;
        if self.since < GPU_TIMED_EVERY {
            self.pending = None;
            return;
        }
        self.pending = self.reads.iter().position(|r| !r.busy.load(Ordering::SeqCst));
        if self.pending.is_some() {
            self.since = 0;
            self.mark(enc, Some(0), None);
        }
    }

    /// After them: the two timestamps resolved and copied for reading.
    pub fn end(&mut self, enc: &mut wgpu::CommandEncoder) {
        let Some(k) = self.pending else { return };
        self.mark(enc, None, Some(1));
        enc.resolve_query_set(&self.set, 0..2, &self.resolve, 0);
        enc.copy_buffer_to_buffer(&self.resolve, 0, &self.reads[k].buffer, 0, 16);
        self.reads[k].busy.store(true, Ordering::SeqCst);
    }

    /// After the frame was submitted: its copy is read once the GPU is done.
    pub fn submitted(&mut self) {
        let Some(k) = self.pending.take() else { return };
        let (buffer, busy, latest) = (
            self.reads[k].buffer.clone(),
            self.reads[k].busy.clone(),
            self.latest.clone(),
        );
        let period = self.period_ns as f64;
        self.reads[k].buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            if r.is_ok() {
                let ms = buffer.slice(..).get_mapped_range().ok().map(|bytes| {
                    let t: [u64; 2] = bytemuck::pod_read_unaligned(&bytes[..16]);
                    t[1].saturating_sub(t[0]) as f64 * period / 1.0e6
                });
                buffer.unmap();
                if let (Some(ms), Ok(mut l)) = (ms, latest.lock()) {
                    *l = Some(ms);
                }
            }
            busy.store(false, Ordering::SeqCst);
        });
    }

    /// The GPU time of the latest frame read since the last call, in ms.
    pub fn take(&self) -> Option<f64> {
        self.latest.lock().ok().and_then(|mut l| l.take())
    }
}
