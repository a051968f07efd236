// The element's life in a page and the GPU's: moved between
// parents as frameworks do, removed for longer than its grace period, a lost
// WebGPU device or WebGL2 context, and saved/loaded state. Each time the
// pane keeps animating with the same water, and the GPU objects it holds
// stay bounded (counted from outside the app by helpers.gpuProbe).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { SMALL, animationFrames, launch, open as openIn, out, paneState, stats, waitFrames, waitSteps } from './helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser?.close(); });

const open = (path, size = SMALL) =>
  openIn(browser, path, size, () => window.rainpane && window.rainpane.ready && window.rainpane.stats().frames > 2, true);
const live = (page) => page.evaluate(() => window.__gpu.live());
const frames = (page, n) => waitSteps(page, n, null, 'frames');

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: moved between parents and removed past its grace period, it animates on with its water`, async () => {
    const { page, errors } = await open(`embed.html?backend=${backend}&preset=rain`);
    assert.equal((await stats(page)).backend, backend);
    await page.evaluate(() => {
      window.rainpane.releaseDelayMs = 400;
      for (const id of ['a', 'b']) document.body.appendChild(Object.assign(document.createElement('div'), { id }));
    });
    // Reordered by a framework: many moves within one frame and across frames.
    const t0 = (await stats(page)).time;
    for (let k = 0; k < 20; k++) {
      await page.evaluate((k) => {
        const pane = window.rainpane;
        document.getElementById(k % 2 ? 'a' : 'b').appendChild(pane);
        if (k % 5 === 0) { document.body.appendChild(pane); document.getElementById('a').appendChild(pane); }
        return new Promise(requestAnimationFrame);
      }, k);
    }
    await frames(page, 5);
    let s = await stats(page);
    assert.equal(s.backend, backend, 'moves do not release the GPU');
    assert.ok(s.time > t0, `the same simulation goes on: time ${t0} → ${s.time}`);
    assert.deepEqual(await live(page), backend === 'webgpu' ? { devices: 1, contexts: 0 } : { devices: 0, contexts: 1 });

    // Removed for longer than the grace period, several times.
    for (let round = 0; round < 4; round++) {
      const before = await stats(page);
      await page.evaluate(() => window.rainpane.remove());
      await waitFrames(page, () => window.rainpane.stats().backend === 'none', { what: `round ${round}: the GPU given back`, state: paneState });
      // Given back: no device and no context left alive (counted from outside).
      await waitFrames(page, () => { const l = window.__gpu.live(); return l.devices + l.contexts === 0; }, { what: `round ${round}: nothing alive`, state: () => window.__gpu.live() });
      const gone = { stats: await stats(page) };
      // Away, it does not simulate: no step while the page draws ten frames
      // (in the document it steps once a frame).
      await animationFrames(page, 10);
      assert.equal((await stats(page)).steps, gone.stats.steps, 'no steps while removed');
      await page.evaluate((r) => document.getElementById(r % 2 ? 'a' : 'b').appendChild(window.rainpane), round);
      await frames(page, 3);
      s = await stats(page);
      assert.equal(s.backend, backend, `round ${round}: back on ${backend}`);
      assert.ok(s.time >= before.time && s.fedMass >= before.fedMass, `round ${round}: the water is kept (${before.time} s → ${s.time} s)`);
      assert.ok(s.wetPoints > 0);
    }
    assert.deepEqual(await live(page), backend === 'webgpu' ? { devices: 1, contexts: 0 } : { devices: 0, contexts: 1 },
      'one device or context, however often it was released');
    await page.screenshot({ path: `${out}/lifecycle-reattached-${backend}.png` });
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('a lost WebGPU device comes back on WebGPU with the water, and on WebGL2 only when WebGPU fails', async () => {
  const { page, errors } = await open('embed.html?preset=rain');
  await frames(page, 3);
  let s = await stats(page);
  assert.equal(s.backend, 'webgpu', 'auto picks WebGPU here');
  const before = s;
  // Destroyed from outside the app (as a driver reset or a tab in the background would lose it).
  await page.evaluate(() => window.__gpu.devices.find((r) => !r.lost).device.destroy());
  await waitFrames(page, (n) => window.rainpane.stats().recoveries > n, { arg: before.recoveries, what: 'a new WebGPU device', state: paneState });
  await frames(page, 3);
  s = await stats(page);
  assert.equal(s.backend, 'webgpu', 'recovered on WebGPU with a fresh device');
  assert.match(s.lostReason, /destroyed|unknown/);
  assert.ok(s.time >= before.time && s.fedMass >= before.fedMass, `water kept: ${before.time} s → ${s.time} s`);
  assert.deepEqual(await live(page), { devices: 1, contexts: 0 });

  // Now WebGPU cannot start again: WebGL2 (the other wasm build) with the same water.
  await frames(page, 3);
  const mid = await stats(page);
  await page.evaluate(() => { window.__gpu.failDevices = true; window.__gpu.devices.find((r) => !r.lost).device.destroy(); });
  await waitFrames(page, () => window.rainpane.stats().backend === 'webgl2', { what: 'on WebGL2', state: paneState });
  await frames(page, 3);
  s = await stats(page);
  assert.ok(s.time >= mid.time && s.fedMass >= mid.fedMass, `water kept across builds: ${mid.time} s → ${s.time} s`);
  assert.equal(s.preset, 'rain');
  assert.deepEqual(await live(page), { devices: 0, contexts: 1 });
  await page.screenshot({ path: `${out}/lifecycle-webgpu-lost-to-webgl2.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('a lost WebGL2 context comes back with the water', async () => {
  const { page, errors } = await open('embed.html?backend=webgl2&preset=fig9');
  const before = await stats(page);
  await page.evaluate(() => window.__gpu.contexts.find((r) => !r.ctx.isContextLost()).ctx.getExtension('WEBGL_lose_context').loseContext());
  await waitFrames(page, (n) => window.rainpane.stats().recoveries > n, { arg: before.recoveries, what: 'a new WebGL2 context', state: paneState });
  await frames(page, 3);
  const s = await stats(page);
  assert.equal(s.backend, 'webgl2');
  assert.ok(s.time >= before.time && s.fedMass >= before.fedMass, `water kept: ${before.time} s → ${s.time} s`);
  assert.deepEqual(await live(page), { devices: 0, contexts: 1 });
  await page.screenshot({ path: `${out}/lifecycle-webgl2-lost.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('saveState and loadState: the same water back, damaged bytes refused with nothing changed', async () => {
  const { page, errors } = await open('embed.html?backend=webgl2&preset=fig10');
  const r = await page.evaluate(async () => {
    const pane = window.rainpane;
    pane.pause();
    pane.step(60);
    const saved = pane.saveState();
    const at = pane.stats();
    pane.step(120);
    const later = pane.stats();
    const refusals = [];
    for (const bad of [new Uint8Array(0), new Uint8Array([1, 2, 3]), saved.slice(0, saved.length - 1),
      (() => { const b = saved.slice(); b[b.length >> 1] ^= 0xff; return b; })(), 'not bytes', null]) {
      try { pane.loadState(bad); refusals.push(null); } catch (e) { refusals.push(e instanceof Error ? e.message : String(e)); }
    }
    const unchanged = pane.stats().time === later.time;
    pane.loadState(saved);
    const back = pane.stats();
    pane.play();
    return { saved: saved.length, isBytes: saved instanceof Uint8Array, at, later, back, refusals, unchanged };
  });
  assert.ok(r.isBytes && r.saved > 100, `${r.saved} bytes`);
  assert.ok(r.later.time > r.at.time + 1.9);
  assert.equal(r.back.time, r.at.time, 'time as saved');
  assert.equal(r.back.totalMass, r.at.totalMass, 'water as saved');
  assert.equal(r.back.wetPoints, r.at.wetPoints);
  assert.ok(r.unchanged, 'refused loads changed nothing');
  for (const m of r.refusals) assert.ok(m && /snapshot|state|bytes/i.test(m), `a clear error: ${m}`);
  await waitSteps(page, 2);
  assert.deepEqual(errors, []);
  await page.close();
});
