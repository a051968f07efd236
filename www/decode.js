// Photos and panoramas decoded off the main thread, in a worker running the
// decoder's wasm (decodePhoto: the image crate under its limits), so large
// images never stall the animation; and the bytes of a File, a Blob or a URL.

/** The bytes of a File, a Blob or a URL. */
export async function bytesOf(src) {
  if (typeof src === 'string') {
    const res = await fetch(src);
    if (!res.ok) throw new Error(`${res.status} ${res.statusText}`);
    return new Uint8Array(await res.arrayBuffer());
  }
  if (src instanceof Blob) return new Uint8Array(await src.arrayBuffer());
  throw new Error('expected a File, a Blob or a URL');
}

let worker = null;
let jobs = 0;
const pending = new Map();
export function decodeInWorker(bytes) {
  if (!worker) {
    // Literal, so that bundlers see the worker and bundle it too.
    worker = new Worker(new URL('./decode-worker.js', import.meta.url), { type: 'module' });
    worker.onmessage = (e) => {
      const { id, error, width, height, rgba } = e.data;
      const p = pending.get(id);
      pending.delete(id);
      if (p) error ? p.reject(new Error(error)) : p.resolve({ width, height, rgba });
    };
  }
  const id = ++jobs;
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject });
    worker.postMessage({ id, bytes }, [bytes.buffer]);
  });
}

