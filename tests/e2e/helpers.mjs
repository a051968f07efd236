// Shared by the e2e suites: Chromium with the flags that give a working
// WebGPU canvas here (SwiftShader Vulkan; WebGL2 works with them too), pages
// of the served www/, the pane's stats, and waits on what the page does
// rather than on the clock (the machine may be busy).
import { mkdirSync } from 'node:fs';
import { after, afterEach, before } from 'node:test';
import { chromium } from 'playwright-core';

export const url = process.env.RAINPANE_URL || 'http://127.0.0.1:8080/';
export const out = process.env.RAINPANE_ARTIFACTS || 'artifacts';
mkdirSync(out, { recursive: true });

export function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-dev-shm-usage', '--enable-unsafe-swiftshader',
      '--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
      // performance.memory with real (not bucketed) numbers, for the soak.
      '--enable-precise-memory-info',
      // A stand-in camera that needs no click, for setBackground('webcam').
      '--use-fake-device-for-media-stream', '--use-fake-ui-for-media-stream'],
  });
}

/**
 * Counts the GPU objects the page makes, from outside the app: every WebGPU
 * device (live until its `lost` promise settles) and every WebGL2 context
 * (live until it is lost). Tests also use it to lose them on purpose, and
 * `__gpu.failDevices = true` makes later WebGPU devices fail to start.
 */
export const gpuProbe = () => {
  window.__gpu = { devices: [], contexts: [], failDevices: false };
  if (window.GPUAdapter) {
    const request = GPUAdapter.prototype.requestDevice;
    GPUAdapter.prototype.requestDevice = async function (...args) {
      if (window.__gpu.failDevices) throw new Error('test: no more WebGPU devices');
      const device = await request.apply(this, args);
      const rec = { device, lost: false };
      device.lost.then(() => { rec.lost = true; });
      window.__gpu.devices.push(rec);
      return device;
    };
  }
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, ...args) {
    const ctx = getContext.call(this, type, ...args);
    if (ctx && type === 'webgl2' && !window.__gpu.contexts.some((r) => r.ctx === ctx)) window.__gpu.contexts.push({ ctx });
    return ctx;
  };
  window.__gpu.live = () => ({
    devices: window.__gpu.devices.filter((r) => !r.lost).length,
    contexts: window.__gpu.contexts.filter((r) => !r.ctx.isContextLost()).length,
  });
};

/**
 * One Chromium for a test file: launched before its tests, closed after.
 * `const chromium = useBrowser()`; `chromium.open(path, …)` is `open` in it
 * (each page it opens closes when its test ends), `chromium.browser` the
 * browser itself once launched.
 */
export function useBrowser() {
  const pages = [];
  const it = {
    browser: null,
    open: async (...args) => { const r = await open(it.browser, ...args); pages.push(r.page); return r; },
  };
  before(async () => { it.browser = await launch(); });
  // A test's pages close with it: a pane left animating would slow the next test.
  afterEach(async () => { for (const p of pages.splice(0)) await p.close().catch(() => {}); });
  after(async () => { await it.browser?.close(); });
  return it;
}

/**
 * The main and embedded pages at render-scale "full", so that pictures
 * compare at a fixed size (on software rendering the automatic scale would
 * sit at its floor); a path that names render-scale keeps its own.
 */
export function fullScale(path) {
  const [page, query = ''] = path.split('?');
  if (!['', 'index.html', 'embed.html'].includes(page) || /(^|&)render-scale=/.test(query)) return path;
  return `${page}?${query ? `${query}&` : ''}render-scale=full`;
}

/**
 * A small pane's viewport, for tests whose checks have their own sizes (a
 * ledger, toBlob's and a clip's pictures) or need no large canvas: software
 * rendering draws every frame, so a smaller page is a shorter test.
 */
export const SMALL = Object.freeze({ width: 480, height: 300 });

export async function open(browser, path = '', size = { width: 720, height: 450 }, ready = () => window.rainpane && window.rainpane.ready, probe = false) {
  const page = await browser.newPage({ viewport: size });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  // The page's console, for messages in failed assertions.
  page.logs = [];
  page.on('console', (m) => page.logs.push(`${m.type()}: ${m.text()}`));
  if (probe) await page.addInitScript(gpuProbe);
  await page.goto(url + fullScale(path));
  // Starting compiles the wasm build and the GPU pipelines, which takes long
  // on a busy machine: two minutes before a pane starts, then as long as the
  // panes go on drawing.
  await waitFor(page, ready, { progress: panesProgress, stallMs: 120000, what: `${path || 'the page'}: ${ready}` });
  return { page, errors };
}

export const stats = (page, sel = null) => page.evaluate((s) => (s ? document.querySelector(s) : window.rainpane).stats(), sel);

/** Waits until the pane has taken `n` more steps (or, with `key`, until that stat grew by n). */
export async function waitSteps(page, n, sel = null, key = 'steps', stallMs = 60000) {
  const start = (await stats(page, sel))[key];
  await waitFor(page, ([s, k, target]) => (s ? document.querySelector(s) : window.rainpane).stats()[k] >= target, {
    arg: [sel, key, start + n],
    // It fails only when the stat itself has stood still that long.
    progress: ([s, k]) => (s ? document.querySelector(s) : window.rainpane).stats()[k],
    stallMs,
    what: `${key} +${n}`,
  });
}

/**
 * The RGBA of the canvas's centre: a frame drawn and read back in one task,
 * before the page composites it (drawn even if nothing changed: a pane
 * draws only when something did, and a composited canvas reads back blank).
 */
export const centrePixel = (page) => page.evaluate(() => {
  window.rainpane.redraw();
  const c = window.rainpane.canvas;
  const g = document.createElement('canvas');
  g.width = c.width; g.height = c.height;
  const x = g.getContext('2d');
  x.drawImage(c, 0, 0);
  return Array.from(x.getImageData(c.width >> 1, c.height >> 1, 1, 1).data);
});

/**
 * Waits until `cond(arg)` holds in the page, however slow the machine: it
 * fails only when `progress(arg)` (a number the page makes grow while it
 * works: panes started, frames drawn, steps taken) has not grown for
 * `stallMs`, or after `limitMs` in all. The message says what was awaited,
 * the progress seen, and the page's console.
 */
export async function waitFor(page, cond, { arg = null, progress, stallMs = 60000, limitMs = 600000, what = String(cond) } = {}) {
  const start = Date.now();
  const measure = () => page.evaluate(progress, arg).catch(() => NaN);
  let last = await measure();
  for (;;) {
    const left = limitMs - (Date.now() - start);
    try {
      await page.waitForFunction(cond, arg, { timeout: Math.max(1, Math.min(stallMs, left)), polling: 100 });
      return;
    } catch (e) {
      if (e.name !== 'TimeoutError') throw e;
      const now = await measure();
      const why = !(now > last) ? `no progress for ${stallMs / 1000} s (${now})` : Date.now() - start >= limitMs ? `past ${limitMs / 1000} s (progress ${last} → ${now})` : null;
      if (why) throw new Error(`${what}: not after ${((Date.now() - start) / 1000).toFixed(0)} s: ${why}\n${(page.logs || []).join('\n')}`);
      last = now;
    }
  }
}

/**
 * Calls `check()` (in Node; it may evaluate in the page) once an animation
 * frame of the page until it gives something truthy, and returns that; fails
 * as `waitFor` does, when `progress` has not grown for `stallMs`. `what`
 * may be a function, for a message that says what was seen.
 */
export async function pollUntil(page, check, { progress = panesProgress, stallMs = 60000, limitMs = 600000, what = String(check) } = {}) {
  const start = Date.now();
  const say = () => (typeof what === 'function' ? what() : what);
  const measure = () => page.evaluate(progress).catch(() => NaN);
  let last = await measure();
  let since = Date.now();
  for (;;) {
    const got = await check();
    if (got) return got;
    if (Date.now() - since >= stallMs) {
      const now = await measure();
      if (!(now > last)) throw new Error(`${say()}: not after ${((Date.now() - start) / 1000).toFixed(0)} s: no progress for ${stallMs / 1000} s (${now})\n${(page.logs || []).join('\n')}`);
      [last, since] = [now, Date.now()];
    }
    if (Date.now() - start >= limitMs) throw new Error(`${say()}: not within ${limitMs / 1000} s\n${(page.logs || []).join('\n')}`);
    await animationFrames(page, 1);
  }
}

/** Waits for `n` animation frames of the page: time as the page lives it, however slow the machine. */
export const animationFrames = (page, n) => page.evaluate((n) => new Promise((resolve) => {
  let k = 0;
  const tick = () => (++k >= n ? resolve() : requestAnimationFrame(tick));
  requestAnimationFrame(tick);
}), n);

/** Progress for `waitFor`: how many of the page's panes have started, and the frames they have drawn. */
export const panesProgress = () => [...document.querySelectorAll('rain-pane')].reduce((n, p) => {
  if (!p.ready) return n;
  try { return n + 1e6 + p.stats().frames; } catch { return n + 1e6; }
}, 0);

/**
 * Waits until `cond(arg)` holds in the page, checked once an animation frame;
 * fails once the page has run `frames` animation frames without it: time as
 * the page lives it (a busy machine runs fewer a second), not the wall
 * clock's. For what no counter of the pane's shows coming (a device given
 * back while it rests, a lost context noticed). The message says what was
 * awaited, `state()`'s reading of the page, and the page's console.
 */
export async function waitFrames(page, cond, { arg = null, frames = 900, what = String(cond), state = null } = {}) {
  const ok = await page.evaluate(([src, arg, frames]) => new Promise((resolve) => {
    const f = (0, eval)(`(${src})`);
    let k = 0;
    const tick = () => {
      let v = false;
      try { v = f(arg); } catch { v = false; }
      if (v) resolve(true);
      else if (++k >= frames) resolve(false);
      else requestAnimationFrame(tick);
    };
    tick();
  }), [cond.toString(), arg, frames]);
  if (ok) return;
  const seen = state ? await page.evaluate(state).then((s) => JSON.stringify(s), (e) => String(e)) : '';
  throw new Error(`${what}: not within ${frames} of the page's animation frames ${seen}\n${(page.logs || []).join('\n')}`);
}

/** What a pane's lifecycle looks like from inside, for the messages of failed waits. */
export const paneState = () => {
  const p = window.rainpane;
  return {
    near: p._near, seen: p._seen, released: p._released, failed: p._failed, connected: p.isConnected, ready: p.ready,
    jobsWaiting: p._waiting, frames: p._n, releaseDelayMs: p.releaseDelayMs, farTimer: p._farTimer !== undefined, visibility: document.visibilityState,
  };
};

/** Progress for `waitFor`: the page's one pane's frames (0 before it starts). */
export const paneFrames = () => (window.rainpane?.ready ? window.rainpane.stats().frames : 0);
