//! What the app reports to the page: its stats and its parameters, as plain
//! objects under the names `setParams` takes.

use std::sync::atomic::Ordering;

use wasm_bindgen::prelude::*;

use super::params_to_js;
use super::RainApp;

impl RainApp {
    pub(super) fn stat_object(&self) -> js_sys::Object {
        let s = self.pane.simulation();
        let o = js_sys::Object::new();
        let put = |k: &str, v: JsValue| crate::web::set(&o, k, &v);
        put("backend", self.gpu.as_ref().map_or("none", |g| g.backend).into());
        put("fps", self.fps.into());
        // A window that has been raining (the `rain` preset).
        let w = self.pane.weathering();
        put("weathering", w.progress.into());
        let (ms, at) = w
            .done
            .map_or((JsValue::NULL, JsValue::NULL), |(ms, at)| (ms.into(), at.into()));
        put("weatheredMs", ms);
        put("weatheredAtMs", at);
        put("frameMs", self.frame_ms.into());
        put("simMs", self.sim_ms.into());
        put("running", (s.running_count() as f64).into());
        put("wetPoints", (s.wet_count() as f64).into());
        put("totalMass", s.total_mass().into());
        put("fedMass", s.fed_mass().into());
        put("drainedMass", s.drained_mass().into());
        put("evaporatedMass", s.evaporated_mass().into());
        // The fog inside and the mist outside (sim::film), and their ledger.
        let film = s.film();
        let g = |f: fn(&crate::sim::Film) -> f64| film.map_or(0.0, f).into();
        put("fogMass", g(crate::sim::Film::fog_mass));
        put("fogCondensed", g(crate::sim::Film::condensed));
        put("fogEvaporated", g(crate::sim::Film::fog_evaporated));
        put("fogWiped", g(crate::sim::Film::fingered));
        put("mistMass", g(crate::sim::Film::mist_mass));
        // Where the glass is, for a focus control (glass ↔ street), cm.
        put(
            "glassDistance",
            (self.pane.preset_view().camera.eye.length() as f64).into(),
        );
        put("steps", (s.steps() as f64).into());
        put("time", s.time().into());
        put("paused", self.pane.paused().into());
        put("preset", self.pane.preset().name().into());
        put("wiperPhase", s.wiper_phase().into());
        put("wiperBead", s.wiper_bead_mass().into());
        put("scene", self.pane.background().name().into());
        put("sceneReady", self.pane.scene_ready().into());
        put("width", self.pane.size().0.into());
        put("height", self.pane.size().1.into());
        put("seed", (s.seed() as f64).into());
        put("lost", self.lost.load(Ordering::SeqCst).into());
        let reason = self.lost_reason.lock().ok().and_then(|r| r.clone());
        if let Some(r) = reason.or_else(|| self.last_loss.clone()) {
            put("lostReason", r.into());
        }
        put("frames", (self.frames as f64).into());
        put("framesDrawn", (self.frames_drawn as f64).into());
        if let Some(ms) = self.gpu_ms {
            put("gpuMs", ms.into());
        }
        put("recoveries", self.recoveries.into());
        put("gpuReleased", self.gpu.is_none().into());
        let (traced, pixels) = self.gpu.as_ref().map_or((0, 0), |g| g.renderer.traced_pixels());
        put("tracedPixels", (traced as f64).into());
        put("pixels", (pixels as f64).into());
        put(
            "capsDrawn",
            (self.gpu.as_ref().map_or(0, |g| g.renderer.caps_drawn()) as f64).into(),
        );
        put(
            "dryDraws",
            (self.gpu.as_ref().map_or(0, |g| g.renderer.dry_draws()) as f64).into(),
        );
        if let Some(e) = &self.last_error {
            put("lastError", e.as_str().into());
        }
        if let Some(t) = self.first_frame_ms {
            // performance.now() counts from the navigation's start.
            put("firstFrameMs", t.into());
        }
        o
    }
}

#[wasm_bindgen]
impl RainApp {
    /// `{ backend, fps, weathering, weatheredMs, weatheredAtMs, frameMs,
    /// simMs, running, wetPoints, totalMass, fedMass, drainedMass,
    /// evaporatedMass, fogMass, fogCondensed, fogEvaporated, fogWiped,
    /// mistMass, glassDistance, steps, time, paused, preset, wiperPhase,
    /// wiperBead, scene, sceneReady, width, height, seed, lost, lostReason?,
    /// frames, framesDrawn, recoveries, gpuReleased, tracedPixels, pixels, capsDrawn,
    /// dryDraws, lastError?, firstFrameMs? }` (? only where there is one).
    pub fn stats(&self) -> js_sys::Object {
        self.stat_object()
    }

    /// All parameters, in `setParams`'s names.
    pub fn params(&self) -> js_sys::Object {
        params_to_js(&self.pane.params())
    }
}
