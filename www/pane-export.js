// Keeping what the pane shows: toBlob draws the current view again at the
// asked size (not the canvas scaled) and encodes it as PNG, JPEG or WebP.
// Mixed into RainPaneElement's prototype; `this` is the element.

const TYPES = ['image/png', 'image/jpeg', 'image/webp'];
const MAX_SIDE = 4096;

/** A picture side: a whole number of pixels in 1..=4096 (or the canvas's, when not given). */
function side(name, v, fallback) {
  if (v === undefined) return fallback;
  if (typeof v !== 'number' || !Number.isInteger(v) || v < 1 || v > MAX_SIDE) {
    throw new Error(`toBlob: ${name} = ${JSON.stringify(v)} is invalid: expected a whole number of pixels in 1..=${MAX_SIDE}`);
  }
  return v;
}

/** Waits for `promise` while polling the GPU (WebGL2 maps a read-back only when polled). */
async function polled(promise, poll) {
  let done = false;
  const settled = promise.finally(() => { done = true; });
  while (!done) {
    poll();
    await Promise.race([settled.catch(() => {}), new Promise((r) => setTimeout(r, 4))]);
  }
  return settled;
}

export const exportMethods = {
  /**
   * A picture of the current view: { type ('image/png'), width, height (the
   * canvas's), quality (0..1, JPEG and WebP) } → Promise<Blob>. Bad options
   * reject naming the option; the animation goes on as it was.
   */
  async toBlob(options = {}) {
    if (options === null || typeof options !== 'object') throw new Error('toBlob: options must be an object');
    const known = ['type', 'width', 'height', 'quality'];
    for (const k of Object.keys(options)) if (!known.includes(k)) throw new Error(`toBlob: unknown option "${k}" (expected ${known.join(', ')})`);
    const type = options.type ?? 'image/png';
    if (!TYPES.includes(type)) throw new Error(`toBlob: type = ${JSON.stringify(type)} is invalid: expected one of ${TYPES.join(', ')}`);
    const { quality } = options;
    if (quality !== undefined && !(typeof quality === 'number' && quality >= 0 && quality <= 1)) {
      throw new Error(`toBlob: quality = ${JSON.stringify(quality)} is invalid: expected a number in 0..=1`);
    }
    const app = this._need();
    const canvas = app.canvas();
    const width = side('width', options.width, canvas.width);
    const height = side('height', options.height, canvas.height);
    const pixels = await polled(app.renderPicture(width, height), () => app.gpuIdle());
    // The transparent layer is premultiplied; ImageData is not.
    if (this.params().transparent) {
      for (let k = 0; k < pixels.length; k += 4) {
        const a = pixels[k + 3];
        if (a > 0 && a < 255) for (let c = k; c < k + 3; c++) pixels[c] = Math.min(255, Math.round((pixels[c] * 255) / a));
      }
    }
    const out = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(width, height) : Object.assign(document.createElement('canvas'), { width, height });
    out.getContext('2d').putImageData(new ImageData(pixels, width, height), 0, 0);
    if (out.convertToBlob) return out.convertToBlob({ type, quality });
    return new Promise((resolve, reject) => out.toBlob((b) => (b ? resolve(b) : reject(new Error('toBlob: the browser could not encode the picture'))), type, quality));
  },

  /** The panel's "Save picture": a PNG at twice the canvas's size (4096 at most), downloaded. */
  async _savePicture() {
    try {
      const c = this._need().canvas();
      const k = Math.min(2, MAX_SIDE / c.width, MAX_SIDE / c.height);
      const blob = await this.toBlob({ width: Math.max(1, Math.floor(c.width * k)), height: Math.max(1, Math.floor(c.height * k)) });
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = `rainpane-${this.stats().preset}-${Date.now()}.png`;
      a.click();
      setTimeout(() => URL.revokeObjectURL(a.href), 10000);
    } catch (e) {
      this._error(e);
    }
  },
};
