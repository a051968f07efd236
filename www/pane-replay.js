// Replays: the run since the last reset as its actions (the seed, the preset
// and every parameter at the reset, then each frame's step, parameter,
// droplet, wipe, pause…; src/pane/run_log.rs), run again to the same state —
// the same ledger, lattice and pixels at the same simulated time — and a
// share link that carries it (deflated, base64url, in the URL fragment).
// Mixed into RainPaneElement's prototype; `this` is the element.
import { aborted, checkOptions, inRange, signalOption } from './checks.js';
import { keepRun } from './pane-state.js';

/** The longest fragment a link may carry (characters) and the longest log it may unpack to (bytes). */
export const MAX_LINK = 2_000_000;
export const MAX_LOG_BYTES = 32_000_000;
/** Main-thread time a replay takes per slice before it lets the page draw, ms. */
const SLICE_MS = 8;

function toBase64url(bytes) {
  let s = '';
  for (let k = 0; k < bytes.length; k += 0x8000) s += String.fromCharCode(...bytes.subarray(k, k + 0x8000));
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64url(text) {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error('run link: damaged (not base64url text)');
  let bin;
  try {
    bin = atob(text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4));
  } catch {
    throw new Error('run link: damaged (not base64url text)');
  }
  return Uint8Array.from(bin, (c) => c.charCodeAt(0));
}

async function piped(bytes, stream, limit) {
  const out = new Blob([bytes]).stream().pipeThrough(stream).getReader();
  const parts = [];
  let size = 0;
  for (;;) {
    const { done, value } = await out.read();
    if (done) break;
    size += value.length;
    if (size > limit) { await out.cancel(); throw new Error(`run link: too long (the log unpacks to more than ${limit} bytes)`); }
    parts.push(value);
  }
  return new Uint8Array(await new Blob(parts).arrayBuffer());
}

/** A log (pane.actions()) as the text a link's fragment carries after "#run=". */
export async function encodeRun(log) {
  const json = new TextEncoder().encode(JSON.stringify(log));
  return toBase64url(await piped(json, new CompressionStream('deflate-raw'), Infinity));
}

/** The log a link's "#run=" text carries; a damaged or over-long text is refused by name. */
export async function decodeRun(text) {
  if (typeof text !== 'string') throw new Error('run link: expected the text after "#run="');
  if (text.length > MAX_LINK) throw new Error(`run link: too long (${text.length} characters; at most ${MAX_LINK})`);
  const packed = fromBase64url(text);
  let bytes;
  try {
    bytes = await piped(packed, new DecompressionStream('deflate-raw'), MAX_LOG_BYTES);
  } catch (e) {
    if (/too long/.test(e.message)) throw e;
    throw new Error('run link: damaged (it does not unpack)');
  }
  try {
    return JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes));
  } catch {
    throw new Error('run link: damaged (not a log)');
  }
}

/** @typedef {import('./pane-parts.js').Pane} Pane */

export const replayMethods = /** @satisfies {ThisType<Pane>} */ ({
  /**
   * The run since the last reset as its actions: { format, version, model,
   * preset, seed, params, actions: [["steps", dt, n], ["params", {…}],
   * ["droplet", i, j, grams], ["wipe", x0, y0, x1, y1, radiusCm], …] }, a
   * plain object that JSON keeps. Throws where the water came from
   * loadState (a saved state is not a run).
   */
  actions() { return this._need().actions(); },

  /**
   * Runs `log` (what actions() returned) again and puts the result in place
   * of the pane's run: the same water, parameters and time. Runs in slices,
   * the pane drawing its own run meanwhile; "replay" events bring { step,
   * steps }. { signal } cancels it. { pace } watches it as it went: that many
   * simulated seconds a second (1: as it was; 0, the default: at once).
   * A damaged log, one too long or from
   * another version rejects naming why, and the pane keeps its state.
   * Resolves with { steps, time, paused, backgroundKept }.
   */
  async replay(log, options = {}) {
    checkOptions('replay', options, ['signal', 'pace']);
    const signal = signalOption('replay', options.signal);
    const pace = inRange('replay: pace', options.pace, 0, 0, 100);
    if (signal?.aborted) throw aborted('replay');
    const job = this._need().startReplay(log);
    let restore = null;
    let finished = false;
    try {
      let done = false;
      if (pace > 0) {
        // Watched as it went: the replay's water shown each frame instead
        // of the pane's own, moving on by the frame's time (the pane's own
        // run kept aside, for a replay cancelled or refused part way).
        const kept = keepRun(this._need());
        restore = () => kept.into(this._need());
        this._replaying = true;
        let last = performance.now();
        while (!done) {
          const now = await new Promise((r) => requestAnimationFrame(r));
          done = job.advancePaced(Math.min(1, (Math.max(0, now - last) / 1000) * pace), 5000);
          last = now;
          if (!done) this._need().showReplay(job);
          this.dispatchEvent(new CustomEvent('replay', { detail: { step: job.step, steps: job.steps } }));
          if (signal?.aborted) throw aborted('replay');
        }
      }
      while (!done) {
        const t0 = performance.now();
        while (!done && performance.now() - t0 < SLICE_MS) done = job.advance(120);
        this.dispatchEvent(new CustomEvent('replay', { detail: { step: job.step, steps: job.steps } }));
        if (!done) await new Promise((r) => setTimeout(r, 0));
        if (signal?.aborted) throw aborted('replay');
      }
      // The pane's app now (a device may have been replaced meanwhile).
      let info;
      this._changing('replay', () => { info = this._need().finishReplay(job); });
      finished = true;
      this._paused = info.paused;
      if (!info.paused) this._motionPaused = false;
      this._showPlay?.(false);
      this._syncControls();
      return info;
    } finally {
      this._replaying = false;
      if (!finished && restore) restore();
      job.free();
    }
  },

  /** A link to this page that replays the run since the last reset (the log in its "#run=" fragment). */
  async shareLink() {
    const code = await encodeRun(this.actions());
    const url = new URL(location.href);
    url.hash = `run=${code}`;
    return url.href;
  },

  /**
   * Replays the run a link made by shareLink() carries (its "#run=" fragment,
   * or the text after it). A damaged or over-long link, or a log this build
   * cannot replay, rejects naming why, says so in the pane, and the pane
   * keeps its state.
   */
  async replayLink(link) {
    try {
      const text = String(link);
      const at = text.indexOf('#run=');
      return await this.replay(await decodeRun(at >= 0 ? text.slice(at + 5) : text));
    } catch (e) {
      if (e.name !== 'AbortError') this._error(e);
      throw e;
    }
  },

  /** The panel's "Copy link": the link on the clipboard, and shown for copying by hand. */
  async _copyLink(out) {
    try {
      const link = await this.shareLink();
      out.value = link;
      out.hidden = false;
      out.select();
      await navigator.clipboard?.writeText(link).catch(() => {});
    } catch (e) {
      this._error(e);
    }
  },
});
