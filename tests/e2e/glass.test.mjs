// End-to-end: the camera and the glass beyond the paper — the lens's focus
// and aperture, fog inside wiped by a drag, mist outside — on both backends,
// with screenshots to look at in artifacts/ (RAINPANE_ARTIFACTS).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open as openIn, out, stats, waitSteps } from './helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser?.close(); });

const open = (...args) => openIn(browser, ...args);

/** Mean absolute difference of neighbouring pixels' luma over a band of the canvas (rows y0..y1 as fractions). */
const contrast = (page, y0, y1, x0 = 0.15, x1 = 0.85) => page.evaluate(([y0, y1, x0, x1]) => {
  const pane = window.rainpane;
  // Drawn in this task, even if nothing changed: a composited canvas reads back blank.
  pane.redraw();
  const c = pane.canvas;
  const g = document.createElement('canvas');
  g.width = c.width; g.height = c.height;
  const x = g.getContext('2d');
  x.drawImage(c, 0, 0);
  const [w, h] = [c.width, c.height];
  const d = x.getImageData(0, 0, w, h).data;
  const l = (i, j) => { const k = 4 * (j * w + i); return 0.299 * d[k] + 0.587 * d[k + 1] + 0.114 * d[k + 2]; };
  let sum = 0, n = 0;
  for (let j = Math.floor(y0 * h); j < Math.floor(y1 * h) - 1; j++) {
    for (let i = Math.floor(x0 * w); i < Math.floor(x1 * w) - 1; i++) {
      sum += Math.abs(l(i, j) - l(i + 1, j)) + Math.abs(l(i, j) - l(i, j + 1));
      n++;
    }
  }
  return sum / n;
}, [y0, y1, x0, x1]);

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: fog inside the glass, wiped by a drag, comes back; the lens and mist from the URL`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig11&humidity=1&mist=0.6&aperture=0.4`, { width: 480, height: 360 });
    let p = await page.evaluate(() => window.rainpane.params());
    const near = (a, b) => Math.abs(a - b) < 1e-5;
    assert.ok(near(p.humidity, 1) && near(p.mist, 0.6) && near(p.aperture, 0.4), JSON.stringify(p));
    assert.ok(near(p.focus, (await stats(page)).glassDistance), 'the preset focuses on the glass');
    const clear = await contrast(page, 0.45, 0.55);
    // 25 simulated seconds of fog, then paused.
    await page.evaluate(() => { const pane = window.rainpane; pane.pause(); pane.step(1500); });
    const s = await stats(page);
    assert.ok(s.fogMass > 0 && Math.abs(s.fogCondensed - s.fogEvaporated - s.fogWiped - s.fogMass) < 1e-9 + 1e-6 * s.fogCondensed, JSON.stringify(s));
    const fogged = await contrast(page, 0.45, 0.55);
    await page.screenshot({ path: `${out}/fog-${backend}.png` });
    // A finger dragged across the middle of the canvas.
    const box = await page.locator('rain-pane canvas').boundingBox();
    const y = box.y + box.height * 0.5;
    await page.mouse.move(box.x + box.width * 0.1, y);
    await page.mouse.down();
    for (let k = 1; k <= 12; k++) await page.mouse.move(box.x + box.width * (0.1 + 0.8 * k / 12), y);
    await page.mouse.up();
    const after = await stats(page);
    assert.ok(after.fogWiped > 0, 'the finger took some of the fog');
    assert.ok(after.wetPoints === s.wetPoints, 'a drag puts no droplet');
    const wiped = await contrast(page, 0.48, 0.52);
    const beside = await contrast(page, 0.2, 0.3);
    await page.screenshot({ path: `${out}/fog-wiped-${backend}.png` });
    console.log(`${backend}: contrast clear ${clear.toFixed(2)}, fogged ${fogged.toFixed(2)}, on the wiped trail ${wiped.toFixed(2)}, beside it ${beside.toFixed(2)}`);
    assert.ok(fogged < 0.7 * clear, `fog kept the contrast: ${clear} → ${fogged}`);
    assert.ok(wiped > 1.5 * beside, `the trail is no clearer than the fog beside it: ${wiped} vs ${beside}`);
    // Humid air fogs the trail again.
    await page.evaluate(() => window.rainpane.step(1800));
    const again = await contrast(page, 0.48, 0.52);
    assert.ok(again < 0.8 * wiped, `the trail stayed clear: ${wiped} → ${again}`);
    // What params() gives, setParams takes back (a rebuild on the other wasm build does that).
    await page.evaluate(() => { const { preset, scene, ...rest } = window.rainpane.params(); window.rainpane.setParams(rest); });
    // Bad values are refused and change nothing.
    for (const bad of [{ aperture: -1 }, { aperture: NaN }, { focus: 0 }, { humidity: 2 }, { mist: 'lots' }]) {
      await assert.rejects(page.evaluate((b) => window.rainpane.setParams(b), bad), undefined, JSON.stringify(bad));
    }
    await assert.rejects(page.evaluate(() => window.rainpane.wipe(NaN, 3)));
    p = await page.evaluate(() => window.rainpane.params());
    assert.ok(near(p.aperture, 0.4) && near(p.humidity, 1), JSON.stringify(p));
    assert.deepEqual(errors, []);
    await page.close();
  });

  test(`${backend}: focus on the glass or the street, from the panel`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig11`, { width: 720, height: 450 });
    await page.evaluate(() => { const pane = window.rainpane; pane.pause(); pane.step(600); });
    const pinhole = await contrast(page, 0.6, 0.9);
    await page.locator('rain-pane input[data-k=aperture]').fill('1.5');
    const glass = await contrast(page, 0.6, 0.9);
    await page.screenshot({ path: `${out}/focus-glass-${backend}.png` });
    await page.locator('rain-pane input[data-f=focus]').fill('100');
    const p = await page.evaluate(() => window.rainpane.params());
    assert.ok(Math.abs(p.focus - 2000) < 1, `focus ${p.focus}`);
    const street = await contrast(page, 0.6, 0.9);
    await page.screenshot({ path: `${out}/focus-street-${backend}.png` });
    console.log(`${backend}: street contrast pinhole ${pinhole.toFixed(2)}, focused on the glass ${glass.toFixed(2)}, on the street ${street.toFixed(2)}`);
    assert.ok(glass < 0.7 * pinhole, `the street stayed sharp with the glass in focus: ${pinhole} → ${glass}`);
    assert.ok(street > 1.3 * glass, `focusing on the street did not sharpen it: ${glass} → ${street}`);
    await page.waitForFunction(() => location.search.includes('aperture=1.5'));
    assert.deepEqual(errors, []);
    await page.close();
  });
}
