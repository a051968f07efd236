// The state a <rain-pane>'s parts share (the lifecycle in pane-core.js, the
// backgrounds, controls, manners as a guest, pictures and clips, replays,
// tilt), each field declared once here with its type and first value, so
// that `tsc` checks every part's use of it (pane-parts.d.ts puts the parts
// together as one type).

/** @typedef {import('./pkg/rainpane.js').RainApp} RainApp */
/** @typedef {typeof import('./pkg/rainpane.js')} RainModule */

// On a server (Node, a framework's server build) there is no DOM: the class
// is made over a stand-in and never defined, so that importing the element
// there does nothing and throws nothing.
const ElementBase = /** @type {typeof HTMLElement} */ (globalThis.HTMLElement ?? class {});

export class PaneState extends ElementBase {
  /** Whether it has started (its "ready" event has fired); the methods throw until then. */
  get ready() { return this.app !== null; }

  /** The canvas it draws on, in its shadow root (a fresh one after a lost device). */
  get canvas() { return this.app ? this.app.canvas() : this.shadowRoot?.querySelector('canvas') ?? null; }

  constructor() {
    super();
    // ----- the app and its GPU (pane-core.js) -----
    /** The wasm app; null until started. @type {RainApp | null} */
    this.app = null;
    /** The wasm build the app came from. @type {RainModule | null} */
    this.module = null;
    /** Milliseconds out of the document before the GPU device is given back. */
    this.releaseDelayMs = 3000;
    /** Which build is loaded. @type {'webgpu' | 'webgl' | null} */
    this._kind = null;
    /** When the start began and its build was ready (performance.now()), and the first frame's parts once found. @type {{ begin: number, loaded: number, parts: import('./rain-pane.js').RainPaneStats['firstFrame'] } | null} */
    this._startup = null;
    /** GPU and start-up work, one job at a time. @type {Promise<unknown>} */
    this._jobs = Promise.resolve();
    /** Jobs queued and not yet done (a stuck one shows here). */
    this._waiting = 0;
    /** Could not start; the message says why. */
    this._failed = false;
    /** The GPU device was given back while out of sight or out of the page. */
    this._released = false;
    /** WebGL2's context was lost (wgpu does not see it). */
    this._contextLost = false;
    /** The water stands still (pause()), whoever paused it. */
    this._paused = false;
    /** Paused for reduced motion after the first frame, not by the page. */
    this._motionPaused = false;
    /** The animation frame asked for; 0 when none. */
    this._raf = 0;
    /** The last frame's time, ms. */
    this._last = 0;
    /** Frames run, for the few things done every so many. */
    this._n = 0;
    /** The frame call's main-thread milliseconds, the last 60 frames. @type {number[]} */
    this._cpu = [];
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this._releaseTimer = undefined;
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this._msgTimer = undefined;
    /** @type {ResizeObserver | null} */
    this._ro = null;
    // ----- the shadow DOM (rain-pane.js builds it) -----
    /** @type {HTMLDivElement} */
    this._stage = null;
    /** @type {HTMLParagraphElement} */
    this._msg = null;
    /** @type {HTMLDivElement} */
    this._panel = null;
    /** @type {HTMLDivElement} */
    this._inspector = null;
    /** What the pane shows in words, the canvas's description (pane-api.js `_speak`). @type {HTMLParagraphElement} */
    this._described = null;
    /** The polite live region: changes worth hearing, at most one line every 5 s. @type {HTMLParagraphElement} */
    this._status = null;
    /** The pane's live sound (pane-sound.js), once on and heard. @type {import('./pane-sound.js').Voice | null} */
    this._voice = null;
    /** Cancels the wait for the visitor's gesture that sound="on" began. @type {(() => void) | null} */
    this._soundWait = null;
    /** Changes not yet said. @type {string[]} */
    this._news = [];
    /** When the status line last spoke (performance.now()). */
    this._saidAt = -Infinity;
    // ----- a guest on the page (pane-guest.js) -----
    /** Near the viewport (started early, the GPU kept). */
    this._near = false;
    /** In the viewport. */
    this._seen = false;
    /** It came near once and started. */
    this._startedOnce = false;
    /** @type {IntersectionObserver[] | null} */
    this._observers = null;
    /** @type {(() => void) | null} */
    this._onVisibility = null;
    /** @type {MediaQueryList | null | undefined} */
    this._motionQuery = null;
    /** @type {(() => void) | null} */
    this._onMotion = null;
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this._farTimer = undefined;
    /** Pipelines are being made ahead of need. */
    this._warming = false;
    /** The motion attribute's last good value. @type {string | undefined} */
    this._motion = undefined;
    /** Canvas pixels per CSS pixel; null until first chosen. @type {number | null} */
    this._scale = null;
    /** What the scale follows: the GPU's timer or the frames' cadence. @type {'gpu' | 'cadence' | undefined} */
    this._scaleBy = undefined;
    /** @type {string | undefined} */
    this._lastScaleMode = undefined;
    /** @type {string | undefined} */
    this._refusedScale = undefined;
    /** @type {number | undefined} */
    this._lastBudget = undefined;
    /** @type {string | undefined} */
    this._refusedBudget = undefined;
    /** Frame intervals measured for the scale, ms. @type {number[]} */
    this._intervals = [];
    // ----- backgrounds and controls -----
    /** Each face's or picture's last report, by key. @type {Record<string, import('./rain-pane.js').RainPaneFaceStatus>} */
    this._faceStatus = {};
    /** The live source's width, height and field of view. @type {[number, number, number] | null} */
    this._live = null;
    /** Stops the live source. @type {(() => void) | null} */
    this._stopLive = null;
    /** The plots' running ledger. @type {import('./plots.js').Ledger | null} */
    this._ledger = null;
    // ----- pictures, clips, replays -----
    /** A clip is being made; it steps and draws the water itself. */
    this._recording = false;
    /** @type {AbortController | null} */
    this._clipAbort = null;
    /** A replay is being watched; it moves the water itself. */
    this._replaying = false;
    // ----- tilt (tilt.js) -----
    /** @type {string} */
    this._tiltMode = 'off';
    /** @type {boolean} */
    this._tiltAsked = false;
    /** @type {{ angle: number, roll: number } | null} */
    this._tiltReading = null;
    /** The latest tilt was refused (and said): the next refusals are not. */
    this._tiltRefused = false;
    /** @type {((e: DeviceOrientationEvent) => void) | null} */
    this._onOrientation = null;
  }
}

/**
 * The app's water and the run that made it, to put back later: what a clip,
 * a watched replay and a move to the WebGL2 build keep.
 * @param {RainApp} app
 */
export function keepRun(app) {
  const state = app.saveState();
  let log = null;
  try { log = app.actions(); } catch { /* its water came from loadState: no run to go on with */ }
  return {
    state,
    /**
     * Puts it back into `target` (this app or another); `between` runs
     * after the water and before the run goes on, unlogged.
     * @param {RainApp} target
     * @param {() => void} [between]
     */
    into(target, between) {
      target.loadState(state);
      between?.();
      if (log) target.continueLog(log);
    },
  };
}
