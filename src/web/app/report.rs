//! What the app reports to the page: its stats (`pane::stats`, with what
//! the GPU host measured) and its parameters, as plain objects under the
//! names `setParams` takes.

use std::sync::atomic::Ordering;

use wasm_bindgen::prelude::*;

use super::params_to_js;
use super::RainApp;
use crate::pane::stats::{HostStats, Reading};

impl RainApp {
    /// What the host measured and holds, for `stats()`.
    fn host_stats(&self) -> HostStats {
        let renderer = self.gpu.as_ref().map(|g| &g.renderer);
        let (traced, pixels) = renderer.map_or((0, 0), |r| r.traced_pixels());
        let reason = self.lost_reason.lock().ok().and_then(|r| r.clone());
        // The log's first frame is on performance.now(), which counts from
        // the navigation's start.
        let logged = self.log.host_stats();
        HostStats {
            backend: self.gpu.as_ref().map_or("none", |g| g.backend),
            lost: self.lost.load(Ordering::SeqCst),
            lost_reason: reason.or(logged.lost_reason.clone()),
            gpu_ms: self.gpu_ms,
            gpu_released: self.gpu.is_none(),
            traced_pixels: traced,
            pixels,
            caps_drawn: renderer.map_or(0, |r| r.caps_drawn()) as u64,
            dry_draws: renderer.map_or(0, |r| r.dry_draws()),
            last_error: self.last_error.clone(),
            ..logged
        }
    }
}

#[wasm_bindgen]
impl RainApp {
    /// What the pane shows, in words (`pane::describe`).
    pub fn describe(&self) -> String {
        self.pane.describe()
    }

    /// The changes a listener would want to hear about since the last call,
    /// as sentences (none on the first).
    pub fn news(&mut self) -> Vec<String> {
        let now = self.pane.heard();
        let said = self.heard.as_ref().map_or_else(Vec::new, |before| now.news(before));
        self.heard = Some(now);
        said
    }

    /// The stats `pane::stats::STATS` lists (the `.d.ts`'s `RainPaneStats`,
    /// less what the element adds), those marked optional only where there
    /// is one.
    #[wasm_bindgen(
        unchecked_return_type = "Omit<RainPaneStats, 'visible' | 'renderScale' | 'scaleBy' | 'cpuMs' | 'firstFrame'>"
    )]
    pub fn stats(&self) -> js_sys::Object {
        let o = js_sys::Object::new();
        for (k, v) in self.pane.stats(&self.host_stats()) {
            let v = match v {
                Reading::Number(x) => JsValue::from(x),
                Reading::Bool(b) => b.into(),
                Reading::Text(s) => s.into(),
                Reading::Null => JsValue::NULL,
            };
            crate::web::set(&o, k, &v);
        }
        o
    }

    /// All parameters, in `setParams`'s names.
    #[wasm_bindgen(unchecked_return_type = "RainPaneParams")]
    pub fn params(&self) -> js_sys::Object {
        params_to_js(&self.pane.params())
    }
}

#[wasm_bindgen]
impl RainApp {
    /// Where `createApp` and the first frame spent their time, ms:
    /// `{ sceneMs, deviceMs, pipelinesMs, drawMs }` (the pane with its
    /// first frame's scene; the adapter and device; the pipelines; the first
    /// frame's call), or undefined before the first frame.
    #[wasm_bindgen(js_name = startupMs, unchecked_return_type = "{ sceneMs: number; deviceMs: number; pipelinesMs: number; drawMs: number } | undefined")]
    pub fn startup_ms(&self) -> JsValue {
        if self.log.first_frame_ms.is_none() {
            return JsValue::UNDEFINED;
        }
        let o = js_sys::Object::new();
        for (k, v) in ["sceneMs", "deviceMs", "pipelinesMs", "drawMs"]
            .into_iter()
            .zip(self.log.startup)
        {
            crate::web::set(&o, k, &v.into());
        }
        o.into()
    }
}
