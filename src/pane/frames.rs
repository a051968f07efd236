//! What a host counts as it draws a pane: the frames shown and drawn, the
//! running rates `stats()` reports, where the start-up's time went, and the
//! rule for trying WebGPU again after a device is lost. Times arrive as
//! numbers from the host's clock (ms); nothing here reads one.

use super::stats::HostStats;

/// A lost device needs this many frames drawn after it started for WebGPU
/// to be tried again; a device lost sooner sends the next try to WebGL2
/// (a device that dies at once would otherwise be made again and again).
pub const FRAMES_TO_TRUST_WEBGPU: u64 = 3;

/// The host's frame and device counts, and its running means.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameLog {
    /// Frames a second, a running mean of `1 / dt` (5 % a frame).
    pub fps: f64,
    /// The frame call's own time and the simulation's share of it, ms,
    /// running means (10 % a frame).
    pub frame_ms: f64,
    pub sim_ms: f64,
    /// Frames shown in all (drawn, or kept where nothing changed).
    pub frames: u64,
    /// Frames that drew (the others showed the same picture again).
    pub frames_drawn: u64,
    /// Frames drawn since the current device started.
    device_frames: u64,
    /// Devices replaced after a loss or a release.
    pub recoveries: u32,
    /// Why the last device that was replaced was lost.
    pub last_loss: Option<String>,
    /// When the first frame was shown, on the host's clock.
    pub first_frame_ms: Option<f64>,
    /// Where the start-up's time went, ms: the pane and its scene's first
    /// face, the adapter and device, the pipelines, the first frame's call.
    pub startup: [f64; 4],
    /// WebGPU is not tried again: the page asked for WebGL2, or WebGPU did
    /// not start (or was lost before it drew `FRAMES_TO_TRUST_WEBGPU` frames).
    pub webgpu_failed: bool,
}

impl FrameLog {
    /// A log for a pane made in `pane_ms`; `webgl2_only`: the page asked
    /// for WebGL2.
    pub fn new(pane_ms: f64, webgl2_only: bool) -> FrameLog {
        FrameLog {
            startup: [pane_ms, 0.0, 0.0, 0.0],
            webgpu_failed: webgl2_only,
            ..FrameLog::default()
        }
    }

    /// The first device's adapter-and-device and pipeline times, ms.
    pub fn device_made(&mut self, made_ms: [f64; 2]) {
        self.startup[1..3].copy_from_slice(&made_ms);
    }

    /// A frame begins, `dt` seconds after the last (0: no time passed).
    pub fn begin(&mut self, dt: f64) {
        if dt > 0.0 {
            let inst = 1.0 / dt.max(1e-3);
            self.fps = if self.fps == 0.0 {
                inst
            } else {
                self.fps * 0.95 + inst * 0.05
            };
        }
    }

    /// The simulation took `ms` of this frame.
    pub fn simulated(&mut self, ms: f64) {
        self.sim_ms = self.sim_ms * 0.9 + ms * 0.1;
    }

    /// A frame was shown, drawn or kept, from `began` to `now`.
    pub fn shown(&mut self, drew: bool, began: f64, now: f64) {
        if drew {
            self.frames_drawn += 1;
            self.device_frames += 1;
        }
        self.frames += 1;
        if self.first_frame_ms.is_none() {
            self.first_frame_ms = Some(now);
            self.startup[3] = now - began;
        }
        self.frame_ms = self.frame_ms * 0.9 + (now - began) * 0.1;
    }

    /// A new device started drawing.
    pub fn device_started(&mut self) {
        self.device_frames = 0;
    }

    /// The device was given up: `webgpu`, whether it was a WebGPU device;
    /// `lost`, whether it was lost (not given back); `why`, the loss's
    /// reason. Says whether the next device may be a WebGPU one.
    pub fn device_replaced(&mut self, webgpu: bool, lost: bool, why: String) -> bool {
        if webgpu && lost && self.device_frames < FRAMES_TO_TRUST_WEBGPU {
            self.webgpu_failed = true;
        }
        self.recoveries += 1;
        self.last_loss = Some(why);
        !self.webgpu_failed
    }

    /// The stats this log holds; the host adds what its GPU knows.
    pub fn host_stats(&self) -> HostStats {
        HostStats {
            fps: self.fps,
            frame_ms: self.frame_ms,
            sim_ms: self.sim_ms,
            lost_reason: self.last_loss.clone(),
            frames: self.frames,
            frames_drawn: self.frames_drawn,
            recoveries: self.recoveries,
            first_frame_ms: self.first_frame_ms,
            ..HostStats::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_webgpu_device_lost_before_it_drew_three_frames_is_not_made_again() {
        let mut log = FrameLog::new(1.0, false);
        log.device_started();
        log.shown(true, 0.0, 1.0);
        log.shown(true, 1.0, 2.0);
        assert!(!log.device_replaced(true, true, "unknown".into()));
        assert!(log.webgpu_failed);
        assert_eq!(log.recoveries, 1);
    }

    #[test]
    fn a_webgpu_device_that_drew_is_made_again_after_a_loss() {
        let mut log = FrameLog::new(1.0, false);
        log.device_started();
        for i in 0..FRAMES_TO_TRUST_WEBGPU {
            log.shown(true, i as f64, i as f64 + 1.0);
        }
        assert!(log.device_replaced(true, true, "destroyed".into()));
        // The count starts again with the new device; frames kept (not
        // drawn) do not count towards trusting it.
        log.device_started();
        for i in 0..10 {
            log.shown(false, i as f64, i as f64 + 1.0);
        }
        assert!(!log.device_replaced(true, true, "unknown".into()));
        assert_eq!((log.recoveries, log.last_loss.as_deref()), (2, Some("unknown")));
    }

    #[test]
    fn a_released_or_webgl2_device_does_not_count_against_webgpu() {
        let mut log = FrameLog::new(1.0, false);
        log.device_started();
        assert!(log.device_replaced(true, false, "released".into()));
        log.device_started();
        assert!(log.device_replaced(false, true, "webgl2 context lost".into()));
        assert!(!FrameLog::new(1.0, true).device_replaced(false, true, String::new()));
    }

    #[test]
    fn the_first_frame_and_the_running_means() {
        let mut log = FrameLog::new(5.0, false);
        log.device_made([7.0, 11.0]);
        log.begin(0.0);
        assert_eq!(log.fps, 0.0);
        log.begin(1.0 / 50.0);
        assert!((log.fps - 50.0).abs() < 1e-9);
        log.begin(1.0 / 100.0);
        assert!((log.fps - 52.5).abs() < 1e-9);
        log.simulated(2.0);
        log.shown(false, 100.0, 104.0);
        log.shown(true, 200.0, 210.0);
        assert_eq!(log.startup, [5.0, 7.0, 11.0, 4.0]);
        assert_eq!(log.first_frame_ms, Some(104.0));
        assert!((log.sim_ms - 0.2).abs() < 1e-12);
        assert!((log.frame_ms - (0.4 * 0.9 + 1.0)).abs() < 1e-12);
        let s = log.host_stats();
        assert_eq!((s.frames, s.frames_drawn, s.first_frame_ms), (2, 1, Some(104.0)));
    }
}
