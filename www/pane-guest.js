// <rain-pane> as a guest on someone else's page: it starts when it comes
// near the viewport, steps and draws only while seen (IntersectionObserver,
// the tab's visibility), gives its GPU back when out of sight for
// `releaseDelayMs`, waits after its first frame where the visitor asked for
// reduced motion, and keeps each frame inside a budget by its render scale.
// Mixed into RainPaneElement's prototype; `this` is the element.

/** Where a pane counts as near (started early, its GPU kept): half a viewport above and below. */
const NEAR = '50% 0px 50% 0px';
/** The render scale's floor and its steps (canvas pixels per CSS pixel). */
const MIN_SCALE = 0.5;
const SCALE_STEP = 0.1;
/** Frames measured before the scale may change again. */
const WINDOW = 30;
/** The same where the GPU's own time is the measure: one drawn frame in four is timed (`render::GPU_TIMED_EVERY`). */
const GPU_WINDOW = 8;
const MOTIONS = ['auto', 'always'];
const SCALES = ['auto', 'full'];

const reducedMotion = () => window.matchMedia?.('(prefers-reduced-motion: reduce)');

/** @typedef {import('./pane-parts.js').Pane} Pane */

export const guestMethods = /** @satisfies {ThisType<Pane>} */ ({
  /** Watches where the pane is; `start` runs once it first comes near. */
  _guestWatch(start) {
    this._near = false;
    this._seen = false;
    const near = new IntersectionObserver((es) => {
      this._near = es[es.length - 1].isIntersecting;
      if (this._near && !this._startedOnce) { this._startedOnce = true; start(); }
      this._guestUpdate();
    }, { rootMargin: NEAR });
    const seen = new IntersectionObserver((es) => { this._seen = es[es.length - 1].isIntersecting; this._guestUpdate(); });
    near.observe(this);
    seen.observe(this);
    this._observers = [near, seen];
    this._onVisibility = () => this._guestUpdate();
    document.addEventListener('visibilitychange', this._onVisibility);
    this._motionQuery = reducedMotion();
    this._onMotion = () => this._applyMotion();
    this._motionQuery?.addEventListener?.('change', this._onMotion);
  },

  _guestUnwatch() {
    this._observers?.forEach((o) => o.disconnect());
    this._observers = null;
    document.removeEventListener('visibilitychange', this._onVisibility);
    this._motionQuery?.removeEventListener?.('change', this._onMotion);
  },

  /** Seen: in the viewport, in a visible tab, in the document. */
  _visible() {
    return this.isConnected && this._seen && document.visibilityState !== 'hidden';
  },

  /**
   * When the page is idle, the pipelines a switch would need (a lens, fog,
   * the wipers, a video turned on) made ahead, one at a time, so the frame
   * that first uses one does not stall on its compiling.
   */
  _warmSoon() {
    if (this._warming || !this.app) return;
    this._warming = true;
    const idle = window.requestIdleCallback || ((f) => setTimeout(f, 50));
    const step = () => {
      let left = 0;
      if (this.app && this._visible() && !this._released) {
        try { left = this.app.warmPipelines(); } catch { left = 0; }
      }
      if (left > 0) idle(step, { timeout: 1000 });
      else this._warming = false;
    };
    idle(step, { timeout: 1000 });
  },

  /** Runs or rests as the pane is seen; away from the viewport for long, gives its GPU back. */
  _guestUpdate() {
    if (!this.app || this._failed) return;
    if (this._visible()) this._run();
    else this._stop();
    clearTimeout(this._farTimer);
    if (this._near && document.visibilityState !== 'hidden') {
      if (this._released && this.isConnected) {
        this._queue(async () => {
          if (!this._released || !this._near || !this.isConnected) return;
          await this._rebuildGpu();
          this._drawOnce();
          this._run();
        });
      }
    } else {
      this._farTimer = setTimeout(() => this._queue(async () => {
        if (this.app && !this._released && !(this._near && document.visibilityState !== 'hidden')) this._releaseGpu();
      }), this.releaseDelayMs);
    }
  },

  /** One frame without stepping: a picture for a pane that rests. */
  _drawOnce() {
    if (!this.app || this._released) return;
    try { this.app.frame(0); } catch (e) { this._error(e); }
  },

  // ----- reduced motion --------------------------------------------------------

  /**
   * Under prefers-reduced-motion (unless motion="always") the pane waits
   * after its first frame, with a play button; motion="always", or the
   * preference gone, lets it run again.
   */
  _applyMotion() {
    const mode = this.getAttribute('motion') || 'auto';
    if (!MOTIONS.includes(mode)) {
      this._error(new Error(`motion="${mode}" is invalid: expected "auto" or "always"; keeping "${this._motion || 'auto'}"`));
      return;
    }
    this._motion = mode;
    if (!this.app) return;
    const reduce = mode === 'auto' && !!this._motionQuery?.matches;
    if (reduce) {
      if (!this._paused) { this.pause(); this._motionPaused = true; }
      this._showPlay(true);
    } else {
      this._showPlay(false);
      if (this._motionPaused) this.play();
    }
  },

  _showPlay(on) {
    let b = /** @type {HTMLButtonElement | null} */ (this.shadowRoot.querySelector('.play'));
    if (on && !b) {
      b = document.createElement('button');
      b.type = 'button';
      b.className = 'play';
      b.textContent = '▶ Play';
      b.setAttribute('aria-label', 'Play the rain (paused: your system asks for reduced motion)');
      b.onclick = () => { this.play(); this.app?.canvas()?.focus(); };
      this.shadowRoot.append(b);
    }
    if (b) b.hidden = !on;
  },

  // ----- the frame budget ------------------------------------------------------

  /** Canvas pixels per CSS pixel: the device pixel ratio (up to 2) in full, lowered by render-scale="auto" to keep the frame in budget. */
  _renderScale() {
    const full = Math.min(window.devicePixelRatio || 1, 2);
    if (this._scaleMode() === 'full') return full;
    if (this._scale === null) this._scale = full;
    return Math.min(this._scale, full);
  },

  _scaleMode() {
    const mode = this.getAttribute('render-scale') || 'auto';
    if (SCALES.includes(mode)) { this._lastScaleMode = mode; return mode; }
    if (this._refusedScale !== mode) {
      this._refusedScale = mode;
      this._error(new Error(`render-scale="${mode}" is invalid: expected "auto" or "full"; keeping "${this._lastScaleMode || 'auto'}"`));
    }
    return this._lastScaleMode || 'auto';
  },

  /** The budget, ms: frame-budget="…" (4..1000), 16.7 by default. */
  _budget() {
    const text = this.getAttribute('frame-budget');
    if (text === null) return 16.7;
    const ms = Number(text);
    if (Number.isFinite(ms) && ms >= 4 && ms <= 1000) { this._lastBudget = ms; return ms; }
    if (this._refusedBudget !== text) {
      this._refusedBudget = text;
      this._error(new Error(`frame-budget="${text}" is invalid: expected milliseconds in 4..=1000; keeping ${this._lastBudget ?? 16.7}`));
    }
    return this._lastBudget ?? 16.7;
  },

  /**
   * After each frame: the GPU's own time for a drawn frame where the device
   * has timestamp queries (WebGPU; `stats().scaleBy` "gpu"), else the
   * frame's interval (the cadence, which includes the GPU's time, since a
   * frame waits for the last) goes into a window; a full window over budget
   * lowers the scale a step, one well under budget raises it back.
   */
  _measureFrame(interval) {
    // Read every frame: each time is given once.
    const timed = Boolean(this.app?.timesGpu());
    const gpu = timed ? this.app.gpuTime() : undefined;
    this._scaleBy = timed ? 'gpu' : 'cadence';
    if (this._scaleMode() !== 'auto') return;
    const sample = timed ? gpu : interval;
    if (!(sample > 0)) return;
    this._intervals.push(sample);
    if (this._intervals.length < (timed ? GPU_WINDOW : WINDOW)) return;
    const sorted = [...this._intervals].sort((a, b) => a - b);
    const median = sorted[sorted.length >> 1];
    this._intervals = [];
    const budget = this._budget();
    const full = Math.min(window.devicePixelRatio || 1, 2);
    const now = this._renderScale();
    let next = now;
    if (median > budget * 1.1) next = Math.max(MIN_SCALE, now > 1 ? Math.max(1, now - 0.5) : now - SCALE_STEP);
    else if (median < budget * 0.6) next = Math.min(full, now >= 1 ? now + 0.5 : now + SCALE_STEP);
    next = Math.round(next * 100) / 100;
    if (next !== now) {
      this._scale = next;
      this._resize();
    }
  },
});
