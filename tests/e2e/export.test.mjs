// End-to-end: keeping what the pane shows. toBlob draws the view again at
// the asked size: at the canvas's size it is the canvas (against a
// screenshot of it); at twice the size, box-scaled down, it is that picture
// again, not the canvas scaled up; 1920 × 1080 decodes to 1920 × 1080; the
// transparent layer keeps its alpha in PNG; bad options are refused by name
// and the pane goes on. Both backends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitSteps, out } from './helpers.mjs';
import { writeFileSync, mkdirSync } from 'node:fs';

const chromium = useBrowser();

// In the page: a PNG (base64) or Blob decoded to RGBA.
const decode = async (src) => {
  const blob = typeof src === 'string' ? await (await fetch(`data:image/png;base64,${src}`)).blob() : src;
  const bmp = await createImageBitmap(blob);
  const c = new OffscreenCanvas(bmp.width, bmp.height);
  const g = c.getContext('2d');
  g.drawImage(bmp, 0, 0);
  return { w: bmp.width, h: bmp.height, px: g.getImageData(0, 0, bmp.width, bmp.height).data };
};

for (const backend of ['webgl2', 'webgpu']) {
  test(`toBlob draws the view again at the asked size (${backend})`, async () => {
    const { page, errors } = await chromium.open(`embed.html?backend=${backend}&preset=fig11&seed=2`);
    await waitSteps(page, 30);
    await page.evaluate(() => window.rainpane.pause());
    // A frame after the pause, so that the canvas shows the paused state.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const canvas = page.locator('rain-pane canvas').first();
    const shot = (await canvas.screenshot()).toString('base64');
    const r = await page.evaluate(async ({ shot, decodeSrc }) => {
      const decode = eval(decodeSrc);
      const pane = window.rainpane;
      const c = pane.app.canvas();
      const [w, h] = [c.width, c.height];
      const steps = pane.stats().steps;
      const same = await decode(await pane.toBlob());
      const big = await pane.toBlob({ width: 2 * w, height: 2 * h });
      const twice = await decode(big);
      const hd = await decode(await pane.toBlob({ width: 1920, height: 1080, type: 'image/webp', quality: 0.9 }));
      const jpeg = await pane.toBlob({ type: 'image/jpeg', quality: 0.8 });
      const screen = await decode(shot);
      // Mean absolute difference over RGB.
      const mad = (a, b) => { let s = 0; for (let k = 0; k < a.length; k += 4) s += Math.abs(a[k] - b[k]) + Math.abs(a[k + 1] - b[k + 1]) + Math.abs(a[k + 2] - b[k + 2]); return s / (3 * a.length / 4); };
      const down = new Uint8ClampedArray(4 * w * h);
      for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) for (let ch = 0; ch < 4; ch++) {
        let s = 0;
        for (const [dx, dy] of [[0, 0], [1, 0], [0, 1], [1, 1]]) s += twice.px[4 * ((2 * y + dy) * 2 * w + 2 * x + dx) + ch];
        down[4 * (y * w + x) + ch] = s / 4;
      }
      // The picture at twice the size holds detail of its own: it is not
      // the small one scaled up (its neighbouring pixels differ).
      let detail = 0;
      for (let y = 0; y < 2 * h; y += 2) for (let x = 0; x < 2 * w; x += 2) {
        const k = 4 * (y * 2 * w + x);
        detail += Math.abs(twice.px[k] - twice.px[k + 4]) + Math.abs(twice.px[k] - twice.px[k + 8 * w]);
      }
      const refusals = [];
      for (const bad of [{ width: 5000 }, { width: 0 }, { height: NaN }, { width: 10.5 }, { type: 'image/gif' }, { quality: 2 }, { size: 3 }]) {
        try { await pane.toBlob(bad); refusals.push(null); } catch (e) { refusals.push(e.message); }
      }
      return {
        w, h, steps, stepsAfter: pane.stats().steps,
        same: [same.w, same.h], twice: [twice.w, twice.h], hd: [hd.w, hd.h], bigType: big.type, jpegType: jpeg.type,
        vsScreen: mad(same.px, screen.px), screenSize: [screen.w, screen.h], vsDown: mad(same.px, down), detail: detail / (w * h),
        refusals, bigPng: Array.from(new Uint8Array(await big.arrayBuffer()).slice(0, 8)),
      };
    }, { shot, decodeSrc: `(${decode})` });
    mkdirSync(out, { recursive: true });
    writeFileSync(`${out}/export-${backend}.json`, JSON.stringify(r, null, 1));
    assert.deepEqual(r.same, [r.w, r.h]);
    assert.deepEqual(r.twice, [2 * r.w, 2 * r.h]);
    assert.deepEqual(r.hd, [1920, 1080]);
    assert.equal(r.bigType, 'image/png');
    assert.equal(r.jpegType, 'image/jpeg');
    assert.deepEqual(r.bigPng, [137, 80, 78, 71, 13, 10, 26, 10], 'a PNG');
    assert.equal(r.stepsAfter, r.steps, 'paused, the pictures are of one state');
    assert.deepEqual(r.screenSize, [r.w, r.h]);
    assert.ok(r.vsScreen <= 2, `the picture at the canvas's size against the canvas: ${r.vsScreen.toFixed(3)}`);
    assert.ok(r.vsDown <= 3, `twice the size, scaled down, against the canvas's size: ${r.vsDown.toFixed(3)}`);
    assert.ok(r.detail > 0.5, `the big picture has detail of its own: ${r.detail.toFixed(3)}`);
    r.refusals.forEach((m, k) => assert.ok(m && /toBlob: /.test(m), `refusal ${k}: ${m}`));
    assert.match(r.refusals[0], /width = 5000 .*1\.\.=4096/);
    assert.match(r.refusals[4], /type = "image\/gif"/);
    assert.match(r.refusals[6], /unknown option "size"/);
    await page.evaluate(() => window.rainpane.play());
    await waitSteps(page, 10);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('toBlob keeps the transparent layer\'s alpha in PNG (webgl2)', async () => {
  const { page, errors } = await chromium.open('?backend=webgl2&preset=fig11&transparent=1');
  await waitSteps(page, 20);
  const r = await page.evaluate(async ({ decodeSrc }) => {
    const decode = eval(decodeSrc);
    const pane = window.rainpane;
    const p = await decode(await pane.toBlob({ width: 400, height: 300 }));
    let clear = 0, opaque = 0;
    for (let k = 3; k < p.px.length; k += 4) { if (p.px[k] === 0) clear++; else opaque++; }
    return { clear: clear / (p.px.length / 4), opaque };
  }, { decodeSrc: `(${decode})` });
  assert.ok(r.clear > 0.3, `dry glass is clear: ${(100 * r.clear).toFixed(1)} %`);
  assert.ok(r.opaque > 0, 'the drops are not');
  assert.deepEqual(errors, []);
  await page.close();
});
