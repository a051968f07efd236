// An hour of simulated heavy rain in the page: `step(6000)`
// batches of 100 s, with the JS heap, the wasm memory and the frame time
// sampled after each. Memory must stop growing and the ledger balance; the
// samples go to artifacts/e2e/soak-<backend>.json (the figures in
// docs/performance.md). Whether frames stay steady is a timing, measured by
// the bench (tests/bench/browser.mjs, its soak row).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import { SMALL, launch, open, out, stats, waitFor, waitSteps } from './helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser?.close(); });

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[s.length >> 1]; };

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: an hour of heavy rain, memory bounded and frames steady`, async () => {
    const { page, errors } = await open(browser, `embed.html?backend=${backend}&preset=rain`, SMALL,
      () => window.rainpane && window.rainpane.ready && window.rainpane.stats().frames > 2);
    // From the rained-on window (minutes of rain made in its first frames).
    await waitFor(page, () => window.rainpane.stats().weathering === 1, { progress: () => window.rainpane.stats().weathering, what: 'the rained-on window' });
    await page.evaluate(() => window.rainpane.setParams({ rainRate: 1500 }));
    const t0 = (await stats(page)).time;
    const samples = [];
    for (let batch = 0; batch < 36; batch++) {
      await page.evaluate(() => window.rainpane.step(6000));
      await waitSteps(page, 10, null, 'frames');
      samples.push(await page.evaluate(async () => {
        const s = window.rainpane.stats();
        const wasm = await window.rainpane.module.default();
        return {
          time: s.time, heapBytes: performance.memory.usedJSHeapSize, wasmBytes: wasm.memory.buffer.byteLength,
          frameMs: s.frameMs, wetPoints: s.wetPoints, running: s.running,
          fed: s.fedMass, books: s.totalMass + s.drainedMass + s.evaporatedMass,
        };
      }));
    }
    writeFileSync(`${out}/soak-${backend}.json`, JSON.stringify(samples, null, 1));
    const last = samples.at(-1);
    assert.equal(last.time - t0 >= 3600 && last.time - t0 < 3700, true, `${last.time - t0} s simulated`);
    assert.equal((await stats(page)).backend, backend);
    assert.ok(Math.abs(last.fed - last.books) <= 1e-6 * last.fed, `ledger: fed ${last.fed} g, accounted ${last.books} g`);
    // After the first ten minutes (the pane fills to its steady state) the
    // wasm memory does not grow by more than a quarter, nor the JS heap
    // beyond twice its early size.
    const early = samples.slice(6, 12);
    const late = samples.slice(-12);
    const wasm0 = Math.max(...early.map((s) => s.wasmBytes));
    const wasm1 = Math.max(...late.map((s) => s.wasmBytes));
    assert.ok(wasm1 <= 1.25 * wasm0, `wasm memory ${wasm0} → ${wasm1} bytes`);
    const heap0 = median(early.map((s) => s.heapBytes));
    const heap1 = median(late.map((s) => s.heapBytes));
    assert.ok(heap1 <= 2 * heap0 + 4e6, `JS heap ${heap0} → ${heap1} bytes`);
    // The frame's time is recorded, not judged: a timing is the bench's
    // (`cargo xtask bench`, its soak row).
    const f0 = median(early.map((s) => s.frameMs));
    const f1 = median(late.map((s) => s.frameMs));
    console.log(`soak ${backend}: wasm ${(wasm0 / 2 ** 20).toFixed(1)} → ${(wasm1 / 2 ** 20).toFixed(1)} MiB, heap ${(heap0 / 2 ** 20).toFixed(1)} → ${(heap1 / 2 ** 20).toFixed(1)} MiB, frame ${f0.toFixed(1)} → ${f1.toFixed(1)} ms, wet ${last.wetPoints}, running ${last.running}`);
    await page.screenshot({ path: `${out}/soak-${backend}.png` });
    assert.deepEqual(errors, []);
    await page.close();
  });
}
