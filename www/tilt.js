// tilt="device": the pane is the phone's screen, so the phone's own tilt sets
// the pane's inclination φ (`angle`) and its turn in its plane (`roll`), and
// the drops run the way down it is (sim::force). Gravity's direction in the
// screen's frame comes from DeviceOrientationEvent's β and γ and
// screen.orientation.angle; a phone lying flat (φ → 0) stops the drops, as
// eq. 1 says. Mixed into RainPaneElement's prototype; `this` is the element.

const MODES = ['off', 'device'];
/** Changes smaller than this (degrees) are not sent on: sensors jitter. */
const STEADY_DEG = 0.5;
/** Below this inclination the roll is kept: flat, gravity has no way down. */
const FLAT_DEG = 2;

/**
 * The pane's angle φ (0 flat … 90 upright) and roll (degrees from the
 * screen's down towards its right) from a device orientation's β, γ
 * (degrees) and the screen's rotation (degrees, screen.orientation.angle).
 */
export function tiltFromOrientation(beta, gamma, screenAngle = 0) {
  const r = Math.PI / 180;
  const [b, g, a] = [beta * r, gamma * r, screenAngle * r];
  // Gravity in the device's frame (x right, y up the screen, z out of it).
  const gx = Math.cos(b) * Math.sin(g);
  const gy = -Math.sin(b);
  // In the screen's frame, turned by the screen's rotation.
  const sx = Math.cos(a) * gx - Math.sin(a) * gy;
  const sy = Math.sin(a) * gx + Math.cos(a) * gy;
  // The lattice's i runs right, j down the screen.
  const [gi, gj] = [sx, -sy];
  const inPlane = Math.min(1, Math.hypot(gi, gj));
  return { angle: Math.asin(inPlane) / r, roll: Math.atan2(gi, gj) / r };
}

/** @typedef {import('./pane-parts.js').Pane} Pane */

export const tiltMethods = /** @satisfies {ThisType<Pane>} */ ({
  /** tilt="off" | "device"; anything else is refused and the mode stays. */
  _setTilt(mode) {
    if (!MODES.includes(mode)) {
      this._error(new Error(`tilt="${mode}" is invalid: expected "off" or "device"`));
      return;
    }
    this._tiltMode = mode;
    if (mode === 'device' && !window.isSecureContext) {
      this._error(new Error('tilt="device" needs a secure context (https or localhost): the browser gives no orientation here'));
    }
    this._tiltListen(mode === 'device' && this.isConnected);
  },

  _tiltListen(on) {
    if (on && !this._onOrientation) {
      this._onOrientation = (e) => {
        if (typeof e.beta !== 'number' || typeof e.gamma !== 'number') return;
        const angle = screen.orientation?.angle ?? window.orientation ?? 0;
        this._tiltReading = tiltFromOrientation(e.beta, e.gamma, angle);
      };
      window.addEventListener('deviceorientation', this._onOrientation);
    } else if (!on && this._onOrientation) {
      window.removeEventListener('deviceorientation', this._onOrientation);
      this._onOrientation = null;
      this._tiltReading = null;
    }
  },

  /** Once a frame: the latest reading, where it moved enough to matter. */
  _applyTilt() {
    const t = this._tiltReading;
    if (this._tiltMode !== 'device' || !t || !this.app) return;
    this._tiltReading = null;
    const p = this.app.params();
    const next = {};
    if (Math.abs(t.angle - p.angle) >= STEADY_DEG) next.angle = Math.round(t.angle * 10) / 10;
    const turn = Math.abs(((t.roll - p.roll + 540) % 360) - 180);
    if (t.angle >= FLAT_DEG && turn >= STEADY_DEG) next.roll = Math.round(t.roll * 10) / 10;
    if (Object.keys(next).length === 0) return;
    try {
      this.setParams(next);
      this._tiltRefused = false;
    } catch (e) {
      // A phone held past what the pane can take (a windshield raked to its
      // limit) sends such tilts many times a second: said once, until a
      // tilt is taken again.
      if (!this._tiltRefused) this._error(e);
      this._tiltRefused = true;
    }
  },

  /** iOS asks for motion access on a tap; elsewhere there is nothing to ask. */
  _askTiltPermission() {
    // Safari's own: not in the DOM's types.
    const ask = /** @type {any} */ (globalThis.DeviceOrientationEvent)?.requestPermission;
    if (this._tiltMode !== 'device' || this._tiltAsked || typeof ask !== 'function') return;
    this._tiltAsked = true;
    ask.call(DeviceOrientationEvent).then((answer) => {
      if (answer !== 'granted') this._error(new Error('tilt="device": motion and orientation access was not granted, so the pane keeps its angle'));
    }, (e) => this._error(e));
  },
});
