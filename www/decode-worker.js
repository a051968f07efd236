// Decodes cubemap photos off the main thread with the project's wasm
// (the `image` crate under its limits), so large photos never stall the
// animation. Messages: { id, bytes } in, { id, width, height, rgba } or
// { id, error } out.
import init, { decodePhoto } from './pkg/rainpane.js';

const ready = init();

self.onmessage = async (e) => {
  const { id, bytes } = e.data;
  try {
    await ready;
    const img = decodePhoto(bytes);
    const rgba = img.rgba;
    self.postMessage({ id, width: img.width, height: img.height, rgba }, [rgba.buffer]);
  } catch (err) {
    self.postMessage({ id, error: err && err.message ? err.message : String(err) });
  }
};
