// Live backgrounds for <rain-pane>: a video file, the webcam, a MediaStream,
// or an <img>, <video> or <canvas> of the page, turned into an element whose
// frames the app copies straight to the GPU (app.liveFrame), and a pump that
// hands it each new frame: requestVideoFrameCallback for video, every
// animation frame for a canvas, once for an image.

/** The element for `source`, ready to copy from, and how to let it go. */
export async function openSource(source) {
  if (typeof source === 'string' && source !== 'webcam') {
    const el = document.querySelector(source);
    if (!el) throw new Error(`no element matches ${JSON.stringify(source)}`);
    source = el;
  }
  if (source === 'webcam') {
    if (!navigator.mediaDevices?.getUserMedia) throw new Error('this browser offers no camera (navigator.mediaDevices)');
    let stream;
    try {
      stream = await navigator.mediaDevices.getUserMedia({ video: true, audio: false });
    } catch (e) {
      throw new Error(`the camera was not given: ${e.message || e.name}`);
    }
    const v = await videoOf(stream);
    return { element: v, stop: () => stream.getTracks().forEach((t) => t.stop()) };
  }
  if (typeof MediaStream !== 'undefined' && source instanceof MediaStream) return { element: await videoOf(source), stop: () => {} };
  if (source instanceof Blob) {
    if (!/^video\//.test(source.type || '')) throw new Error(`not a video: ${source.type || 'unknown type'} (use loadPhoto or loadPanorama for pictures)`);
    const url = URL.createObjectURL(source);
    try {
      return { element: await videoOf(url), stop: () => URL.revokeObjectURL(url) };
    } catch (e) {
      URL.revokeObjectURL(url);
      throw e;
    }
  }
  if (source instanceof HTMLVideoElement) {
    if (source.readyState < 1) await once(source, 'loadedmetadata');
    return { element: source, stop: () => {} };
  }
  if (source instanceof HTMLImageElement) {
    await source.decode().catch(() => { throw new Error('the image did not load'); });
    return { element: source, stop: () => {} };
  }
  if (source instanceof HTMLCanvasElement) return { element: source, stop: () => {} };
  throw new Error('setBackground expects an element (or a CSS selector), a MediaStream, a video File, or "webcam"');
}

function once(el, event) {
  return new Promise((resolve, reject) => {
    el.addEventListener(event, resolve, { once: true });
    el.addEventListener('error', () => reject(new Error('the video cannot be played here')), { once: true });
  });
}

/** A muted, looping, inline <video> playing a MediaStream or a URL. */
async function videoOf(src) {
  const v = document.createElement('video');
  v.muted = true;
  v.loop = true;
  v.playsInline = true;
  if (typeof src === 'string') v.src = src;
  else v.srcObject = src;
  if (v.readyState < 1) await once(v, 'loadedmetadata');
  await v.play().catch((e) => { throw new Error(`the video does not play: ${e.message || e.name}`); });
  return v;
}

/**
 * The element's size in pixels.
 * @returns {[number, number]}
 */
export function sizeOf(el) {
  if (el instanceof HTMLVideoElement) return [el.videoWidth, el.videoHeight];
  if (el instanceof HTMLImageElement) return [el.naturalWidth, el.naturalHeight];
  return [el.width, el.height];
}

/**
 * Throws a clear Error where the browser will not let the element's pixels
 * be uploaded (cross-origin without CORS), instead of leaving a blank pane.
 */
export function checkReadable(el) {
  const c = document.createElement('canvas');
  c.width = c.height = 1;
  const g = c.getContext('2d');
  try {
    g.drawImage(el, 0, 0, 1, 1);
    g.getImageData(0, 0, 1, 1);
  } catch (e) {
    if (e.name === 'SecurityError') {
      throw new Error('the browser will not upload this cross-origin element: serve it with CORS and crossorigin="anonymous"');
    }
    throw e;
  }
}

/** Calls `frame()` for each new frame of `el` until the returned stop() is called. */
export function pump(el, frame) {
  let on = true;
  if (el instanceof HTMLVideoElement && el.requestVideoFrameCallback) {
    const next = () => el.requestVideoFrameCallback(() => { if (on) { frame(); next(); } });
    // Its current frame now if it has one decoded; else its first one comes
    // with the callback.
    if (el.readyState >= HTMLMediaElement.HAVE_CURRENT_DATA) frame();
    next();
  } else if (el instanceof HTMLImageElement) {
    frame();
  } else {
    const tick = () => { if (on) { frame(); requestAnimationFrame(tick); } };
    tick();
  }
  return () => { on = false; };
}
