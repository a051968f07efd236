// End-to-end: <rain-pane> as a guest on someone else's page — panes out of
// sight rest and go on where they were, twenty-four panes on one page each
// show their water with a bounded number of live GPU contexts, reduced
// motion starts paused with a play button, the automatic render scale keeps
// a tight budget and comes back, and a hundred removals and hidings leave
// memory and devices bounded, and a still pane draws nothing. Chromium;
// both backends where it matters.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SMALL, animationFrames, launch, open, paneFrames, paneState, useBrowser, waitFor, waitFrames } from './helpers.mjs';

const chromium = useBrowser();
const anyProgress = () => window.panes.filter((p) => p.ready).reduce((n, p) => n + p.stats().frames + 1, 0);

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: panes out of sight rest, and go on where they were when scrolled to`, async () => {
    const { page, errors } = await chromium.open(`examples/many.html?backend=${backend}`, { width: 900, height: 700 }, () => window.panes?.[0]?.ready);
    // Pane 0 in view runs; pane 23, far below, never started (nor stepped).
    await waitFor(page, () => window.panes[0].stats().frames > 10, { progress: anyProgress, what: 'the first pane runs' });
    const far = await page.evaluate(() => ({ started: window.panes[23].ready }));
    assert.equal(far.started, false, 'a pane far below has not started');
    // Pane 2 (near, below the fold) started and drew its first frame, then rests.
    await waitFor(page, () => window.panes[4].ready && window.panes[4].stats().frames >= 1, { progress: anyProgress, what: 'a near pane drew once' });
    const before = await page.evaluate(() => window.panes[4].stats());
    // Ninety of the page's frames: the pane would have stepped in each.
    await animationFrames(page, 90);
    const rest = await page.evaluate((before) => {
      const after = window.panes[4].stats();
      return { visible: after.visible, steps: after.steps - before.steps, frames: after.frames - before.frames, time: after.time };
    }, before);
    assert.deepEqual([rest.visible, rest.steps, rest.frames], [false, 0, 0], 'unseen: no steps, no frames');
    await page.evaluate(() => window.panes[4].scrollIntoView());
    await waitFor(page, () => window.panes[4].stats().visible && window.panes[4].stats().frames > 5, { progress: anyProgress, what: 'seen again, it runs' });
    const on = await page.evaluate(() => window.panes[4].stats().time);
    assert.ok(on >= rest.time && on < rest.time + 5, `its time went on from ${rest.time} (now ${on}), not the time it rested`);
    assert.deepEqual(errors, []);
    await page.close();
  });

  test(`${backend}: 24 panes each show their water when scrolled to, with few GPU contexts alive`, async (t) => {
    // A browser of its own: two dozen GPU contexts come and go here.
    const browser = await launch();
    t.after(() => browser.close());
    const { page, errors } = await open(browser, `examples/many.html?backend=${backend}&release=500`, { width: 900, height: 700 }, () => window.panes?.[0]?.ready, true);
    let most = 0;
    for (let k = 0; k < 24; k++) {
      await page.evaluate((k) => window.panes[k].scrollIntoView({ block: 'center' }), k);
      await waitFor(page, (k) => {
        const p = window.panes[k];
        if (!p.ready) return false;
        const s = p.stats();
        return s.visible && s.frames > 2 && s.wetPoints > 0 && !s.lost && !s.gpuReleased;
      }, { arg: k, progress: anyProgress, what: `pane ${k} shows its water` });
      const live = await page.evaluate(() => window.__gpu.live());
      most = Math.max(most, live.devices + live.contexts);
    }
    const lost = await page.evaluate(() => window.panes.filter((p) => p.ready && p.stats().lost).length);
    assert.equal(lost, 0, 'no pane lost its context');
    assert.ok(most <= 14, `at most 14 GPU devices or contexts alive at once, under Chromium's 16 (${most})`);
    // Back to the top: the first pane comes back with its own water.
    await page.evaluate(() => window.scrollTo(0, 0));
    await waitFor(page, () => { const s = window.panes[0].stats(); return s.visible && !s.gpuReleased && s.frames > 2 && s.wetPoints > 0; }, { progress: anyProgress, what: 'the first pane back' });
    console.log(`# ${backend}: 24 panes, at most ${most} GPU devices/contexts alive`);
    assert.deepEqual(errors, []);
  });
}

test('under prefers-reduced-motion a pane draws its first frame and waits, with a play button; motion="always" runs', async () => {
  const { browser } = chromium;
  const page = await browser.newPage({ viewport: { width: 720, height: 450 }, reducedMotion: 'reduce' });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${process.env.RAINPANE_URL || 'http://127.0.0.1:8080/'}?backend=webgl2&render-scale=full&preset=fig11`);
  await waitFor(page, () => window.rainpane?.ready && window.rainpane.stats().frames >= 1, { progress: paneFrames, stallMs: 300000, what: 'the first frame' });
  const s0 = await page.evaluate(() => window.rainpane.stats());
  // Sixty of the page's frames: it would have stepped in each.
  await animationFrames(page, 60);
  const r = await page.evaluate((s0) => {
    const p = window.rainpane;
    const s1 = p.stats();
    const button = p.shadowRoot.querySelector('button.play');
    return { paused: s1.paused, steps: s1.steps - s0.steps, button: !!button && !button.hidden, tag: button?.tagName, label: button?.getAttribute('aria-label') };
  }, s0);
  assert.equal(r.paused, true);
  assert.equal(r.steps, 0, 'no steps while it waits');
  assert.ok(r.button && r.tag === 'BUTTON' && /reduced motion/.test(r.label), JSON.stringify(r));
  await page.locator('rain-pane button.play').click();
  await waitFor(page, () => window.rainpane.stats().steps > 10, { progress: paneFrames, what: 'steps after play' });
  assert.equal(await page.evaluate(() => window.rainpane.shadowRoot.querySelector('button.play').hidden), true);
  // motion="always": the same preference, running from the start.
  await page.goto(`${process.env.RAINPANE_URL || 'http://127.0.0.1:8080/'}?backend=webgl2&render-scale=full&motion=always`);
  await waitFor(page, () => window.rainpane?.ready && window.rainpane.stats().steps > 10, { progress: paneFrames, stallMs: 300000, what: 'motion="always" runs' });
  assert.equal(await page.evaluate(() => window.rainpane.stats().paused), false);
  // A bad value is refused by name, the setting kept.
  const msg = await page.evaluate(() => new Promise((res) => {
    window.rainpane.addEventListener('error', (e) => res(e.detail.message), { once: true });
    window.rainpane.setAttribute('motion', 'sometimes');
  }));
  assert.match(msg, /motion="sometimes" is invalid/);
  assert.deepEqual(errors, []);
  await page.close();
});

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: render-scale="auto" lowers the scale under a tight budget and raises it back`, async () => {
    // A small pane: the scale takes five windows of 30 frames down and five up, and each frame costs less.
    const { page, errors } = await chromium.open(`?backend=${backend}&render-scale=auto&frame-budget=4`, { width: 360, height: 225 });
    const scale = () => window.rainpane.stats().renderScale;
    const progress = () => window.rainpane.stats().frames;
    const full = await page.evaluate(() => Math.min(window.devicePixelRatio || 1, 2));
    await waitFor(page, () => window.rainpane.stats().renderScale <= 0.5, { progress, what: 'the scale at its floor' });
    const small = await page.evaluate(() => [window.rainpane.stats().width, window.rainpane.stats().renderScale]);
    await page.evaluate(() => window.rainpane.setAttribute('frame-budget', '1000'));
    await waitFor(page, (full) => window.rainpane.stats().renderScale >= full, { arg: full, progress, what: 'the scale back' });
    const big = await page.evaluate(() => window.rainpane.stats().width);
    assert.ok(big > small[0] * 1.5, `the canvas grew back: ${small[0]} → ${big}`);
    // Measured by the GPU's own clock where the device has timestamp queries.
    const by = await page.evaluate(async () => {
      const a = navigator.gpu && await navigator.gpu.requestAdapter();
      const s = window.rainpane.stats();
      return { timestamps: Boolean(a?.features.has('timestamp-query')), scaleBy: s.scaleBy, gpuMs: s.gpuMs, backend: s.backend };
    });
    const expect = by.backend === 'webgpu' && by.timestamps ? 'gpu' : 'cadence';
    assert.equal(by.scaleBy, expect, `measured by ${by.scaleBy} on ${by.backend}`);
    if (expect === 'gpu') assert.ok(by.gpuMs > 0, `the GPU's own time for a frame: ${by.gpuMs} ms`);
    const msg = await page.evaluate(() => new Promise((res) => {
      window.rainpane.addEventListener('error', (e) => res(e.detail.message), { once: true });
      window.rainpane.setAttribute('render-scale', 'tiny');
    }));
    assert.match(msg, /render-scale="tiny" is invalid/);
    assert.equal(await page.evaluate(scale), full, 'the setting kept');
    assert.deepEqual(errors, []);
    await page.close();
  });
}

// What a still pane submits to the GPU: WebGPU queue submits, or WebGL2
// draw calls and flushes, counted from here on.
const countSubmits = () => {
  window.__submits = 0;
  const count = (proto, names) => {
    for (const n of names) {
      const f = proto?.[n];
      if (typeof f !== 'function') continue;
      proto[n] = function (...a) { window.__submits++; return f.apply(this, a); };
    }
  };
  if (window.GPUQueue) count(GPUQueue.prototype, ['submit']);
  count(WebGL2RenderingContext.prototype, ['drawArrays', 'drawArraysInstanced', 'drawElements', 'drawElementsInstanced', 'flush']);
};

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: a pane whose water is still draws nothing and keeps its picture; a change is drawn at once`, async () => {
    const { page, errors } = await chromium.open(`embed.html?backend=${backend}&preset=fig11`, { width: 480, height: 320 },
      () => window.rainpane?.ready && window.rainpane.stats().sceneReady && window.rainpane.stats().frames > 2);
    const pane = await page.$('rain-pane');
    const progress = () => window.rainpane.stats().frames;
    await page.evaluate(() => window.rainpane.pause());
    // A frame in flight when it paused lands first.
    await animationFrames(page, 5);
    await page.evaluate(countSubmits);
    const before = await page.evaluate(() => window.rainpane.stats());
    await waitFor(page, (n) => window.rainpane.stats().frames >= n + 30, { arg: before.frames, progress, what: '30 frames' });
    const still = await page.evaluate(() => ({ drawn: window.rainpane.stats().framesDrawn, submits: window.__submits }));
    assert.deepEqual([still.drawn - before.framesDrawn, still.submits], [0, 0], 'thirty still frames: none drawn, nothing submitted');
    const kept = await pane.screenshot();
    // The same frame drawn afresh is the picture the canvas kept.
    await page.evaluate(() => window.rainpane.redraw());
    await waitFor(page, (n) => window.rainpane.stats().framesDrawn > n, { arg: still.drawn, progress, what: 'one frame drawn' });
    await waitFor(page, (n) => window.rainpane.stats().frames >= n + 3, { arg: (await page.evaluate(progress)), progress, what: 'three frames' });
    assert.equal(await page.evaluate(() => window.rainpane.stats().framesDrawn), still.drawn + 1, 'one redraw, then still again');
    assert.ok(await page.evaluate(() => window.__submits) > 0, 'the redraw submitted');
    const drawn = await pane.screenshot();
    assert.ok(kept.equals(drawn), 'the kept picture is the frame drawn afresh');
    // A change the picture shows (the lens) is drawn at the next frame.
    await page.evaluate(() => window.rainpane.setParams({ aperture: 0.4, focus: 50 }));
    await waitFor(page, (n) => window.rainpane.stats().framesDrawn > n, { arg: still.drawn + 1, progress, what: 'the lens drawn' });
    assert.ok(!(await pane.screenshot()).equals(drawn), 'the lens changed the picture');
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('a hundred removals and moves and a hundred hidings leave memory and GPU devices bounded', async () => {
  const { page, errors } = await chromium.open('embed.html?backend=webgl2&preset=fig11', SMALL,
    () => window.rainpane?.ready && window.rainpane.stats().frames > 2, true);
  // The wasm instance's memory, from its exports (the glue's init returns them).
  const sample = () => page.evaluate(async () => ({
    wasm: (await window.rainpane.module.default()).memory.buffer.byteLength,
    heap: performance.memory ? performance.memory.usedJSHeapSize : 0,
    live: window.__gpu.live(),
  }));
  const cycle = async (kind, k) => {
    const release = k % 10 === 0; // every tenth time away long enough to give the GPU back
    await page.evaluate(([kind, release]) => {
      const p = window.rainpane;
      p.releaseDelayMs = release ? 0 : 60000;
      if (kind === 'remove') p.remove();
      else p.style.display = 'none';
    }, [kind, release]);
    const at = `${kind} ${k}`;
    const why = (e) => { throw new Error(`${at}: ${e.message}\n${page.logs.slice(-5).join('\n')}`); };
    if (release) {
      await waitFrames(page, () => window.rainpane.stats().gpuReleased, { what: `${at}: the GPU given back`, state: paneState });
    }
    // The frames drawn once it is back, counted from the moment it comes
    // back: frames drawn before its observers noticed it go would otherwise
    // pass for drawing again, and the next cycle would start on a pane
    // that still thinks it is away.
    const before = await page.evaluate(([kind, k]) => {
      const p = window.rainpane;
      if (kind === 'remove') (k % 2 ? document.body : document.documentElement).appendChild(p);
      else p.style.display = '';
      return p.stats().frames;
    }, [kind, k]);
    await waitFor(page, (n) => { const s = window.rainpane.stats(); return s.visible && !s.gpuReleased && s.frames > n; }, { arg: before, progress: paneFrames, what: `${at}: drawing again` }).catch(why);
  };
  for (let k = 0; k < 10; k++) await cycle('remove', k + 1); // warm-up
  const warm = await sample();
  for (let k = 0; k < 100; k++) await cycle('remove', k);
  for (let k = 0; k < 100; k++) await cycle('hide', k);
  const end = await sample();
  console.log(`# 200 cycles: wasm ${(warm.wasm / 2 ** 20).toFixed(1)} → ${(end.wasm / 2 ** 20).toFixed(1)} MiB, JS heap ${(warm.heap / 2 ** 20).toFixed(1)} → ${(end.heap / 2 ** 20).toFixed(1)} MiB, live ${JSON.stringify(end.live)}`);
  assert.deepEqual(end.live, { devices: 0, contexts: 1 }, 'one WebGL2 context alive at the end');
  assert.ok(end.wasm <= warm.wasm * 1.25 + 4 * 2 ** 20, `wasm memory bounded: ${warm.wasm} → ${end.wasm}`);
  if (warm.heap) assert.ok(end.heap <= warm.heap * 2 + 16 * 2 ** 20, `JS heap bounded: ${warm.heap} → ${end.heap}`);
  assert.deepEqual(errors, []);
  await page.close();
});
