// Decodes photos off the main thread, so large ones never stall the
// animation: PNG and JPEG with the decoder's own small wasm (rainpane-decode:
// the `image` crate under its limits, EXIF orientation honoured), which only
// this worker loads; WebP with the browser's own decoder (every browser with
// WebGPU or WebGL2 has one). Messages: { id, bytes } in,
// { id, width, height, rgba } or { id, error } out.
import init, { decodePhoto } from './pkg-decode/rainpane.js';

const ready = init();
const MAX_SIDE = 8192;

const isWebp = (b) => b.length >= 12 && String.fromCharCode(...b.subarray(0, 4)) === 'RIFF' && String.fromCharCode(...b.subarray(8, 12)) === 'WEBP';

async function decodeWebp(bytes) {
  let bmp;
  try {
    bmp = await createImageBitmap(new Blob([bytes], { type: 'image/webp' }));
  } catch (e) {
    throw new Error(`the image data is damaged: the WebP does not decode (${e.name || e.message})`);
  }
  const { width, height } = bmp;
  if (width > MAX_SIDE || height > MAX_SIDE) throw new Error(`too large (at most ${MAX_SIDE}×${MAX_SIDE} pixels): ${width}×${height}`);
  const c = new OffscreenCanvas(width, height);
  const g = c.getContext('2d');
  g.drawImage(bmp, 0, 0);
  bmp.close();
  return { width, height, rgba: new Uint8Array(g.getImageData(0, 0, width, height).data.buffer) };
}

self.onmessage = async (e) => {
  const { id, bytes } = e.data;
  try {
    let img;
    if (isWebp(bytes)) {
      img = await decodeWebp(bytes);
    } else {
      await ready;
      const d = decodePhoto(bytes);
      img = { width: d.width, height: d.height, rgba: d.rgba };
    }
    self.postMessage({ id, width: img.width, height: img.height, rgba: img.rgba }, { transfer: [img.rgba.buffer] });
  } catch (err) {
    self.postMessage({ id, error: err && err.message ? err.message : String(err) });
  }
};
