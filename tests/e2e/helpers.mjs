// Shared by the e2e suites: Chromium with the flags that give a working
// WebGPU canvas here (SwiftShader Vulkan; WebGL2 works with them too), pages
// of the served www/, and the pane's stats.
import { mkdirSync } from 'node:fs';
import { after, before } from 'node:test';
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
 * `const chromium = useBrowser()`; `chromium.open(path, …)` is `open` in it,
 * `chromium.browser` the browser itself once launched.
 */
export function useBrowser() {
  const it = { browser: null, open: (...args) => open(it.browser, ...args) };
  before(async () => { it.browser = await launch(); });
  after(async () => { await it.browser?.close(); });
  return it;
}

export async function open(browser, path = '', size = { width: 720, height: 450 }, ready = () => window.rainpane && window.rainpane.app, probe = false) {
  const page = await browser.newPage({ viewport: size });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  // The page's console, for messages in failed assertions.
  page.logs = [];
  page.on('console', (m) => page.logs.push(`${m.type()}: ${m.text()}`));
  if (probe) await page.addInitScript(gpuProbe);
  await page.goto(url + path);
  await page.waitForFunction(ready, null, { timeout: 60000 });
  return { page, errors };
}

export const stats = (page, sel = null) => page.evaluate((s) => (s ? document.querySelector(s) : window.rainpane).stats(), sel);

/** Waits until the pane has taken `n` more steps (or, with `key`, until that stat grew by n). */
export async function waitSteps(page, n, sel = null, key = 'steps', timeout = 60000) {
  const start = (await stats(page, sel))[key];
  await page.waitForFunction(([s, k, target]) => (s ? document.querySelector(s) : window.rainpane).stats()[k] >= target, [sel, key, start + n], { timeout });
}

/** The RGBA of the canvas's centre: a frame drawn and read back in one task, before the page composites it. */
export const centrePixel = (page) => page.evaluate(() => {
  window.rainpane.app.frame(0);
  const c = window.rainpane.app.canvas();
  const g = document.createElement('canvas');
  g.width = c.width; g.height = c.height;
  const x = g.getContext('2d');
  x.drawImage(c, 0, 0);
  return Array.from(x.getImageData(c.width >> 1, c.height >> 1, 1, 1).data);
});
