// End-to-end: <rain-pane> embedded in pages of other sizes: embed.html's
// settings from the URL, a transparent layer over the page, a small pane
// with the basic controls below the picture, and a phone's touch screen.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SMALL, out, panesProgress, stats, url, useBrowser, waitFor, waitSteps } from './helpers.mjs';

const chromium = useBrowser();
const { open } = chromium;

test('embed.html takes its settings from the URL', async () => {
  const { page } = await open('embed.html?preset=fig12&angle=30&rain=900&scene=night&controls=basic&backend=webgl2', { width: 480, height: 320 });
  await waitSteps(page, 2);
  const p = await page.evaluate(() => window.rainpane.params());
  assert.equal(p.preset, 'fig12');
  assert.equal(p.angle, 30);
  assert.equal(p.rainRate, 900);
  assert.equal(p.scene, 'night');
  await page.screenshot({ path: `${out}/embed.png` });
  await page.close();
});

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: the transparent layer is clear on dry glass and covers the drops`, async () => {
    const { page, errors } = await open(`embed.html?backend=${backend}&preset=fig11&transparent=1&page=%23d04080`, SMALL);
    const p = await page.evaluate(() => window.rainpane.params());
    assert.equal(p.transparent, true);
    // A big droplet in the middle, paused, drawn and read back in one task.
    const px = await page.evaluate(() => {
      const pane = window.rainpane;
      pane.pause();
      const c = pane.canvas;
      pane.addDroplet(c.width / 2, c.height / 2, 0.4);
      pane.redraw();
      const g = document.createElement('canvas');
      g.width = c.width; g.height = c.height;
      const x = g.getContext('2d');
      x.drawImage(c, 0, 0);
      const at = (u, v) => Array.from(x.getImageData(Math.round(u * c.width), Math.round(v * c.height), 1, 1).data);
      return { drop: at(0.5, 0.5), dry: at(0.05, 0.95) };
    });
    assert.equal(px.dry[3], 0, `dry glass is clear: ${px.dry}`);
    assert.ok(px.drop[3] > 200, `the droplet covers: ${px.drop}`);
    await waitSteps(page, 3, null, 'frames');
    await page.screenshot({ path: `${out}/transparent-${backend}.png` });
    // Off again: opaque everywhere.
    await page.evaluate(() => window.rainpane.removeAttribute('transparent'));
    assert.equal((await page.evaluate(() => window.rainpane.params())).transparent, false);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

for (const backend of ['webgl2', 'webgpu']) test(`${backend}: a small pane with the basic controls keeps them below the picture, not over it`, async () => {
  const { page, errors } = await open(`embed.html?backend=${backend}&controls=basic&preset=fig9`, { width: 400, height: 300 });
  await waitSteps(page, 2, null, 'frames');
  const boxes = await page.evaluate(() => {
    const pane = window.rainpane;
    const box = (el) => { const r = el.getBoundingClientRect(); return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, h: r.height }; };
    const c = pane.canvas;
    return { canvas: box(c), panel: box(pane.shadowRoot.querySelector('.panel')), backing: [c.width, c.height] };
  });
  assert.ok(boxes.panel.h > 0 && boxes.panel.h < 80, `one row of controls: ${JSON.stringify(boxes.panel)}`);
  assert.ok(boxes.canvas.bottom <= boxes.panel.top + 0.5, `the controls do not cover the picture: ${JSON.stringify(boxes)}`);
  assert.ok(boxes.canvas.h > 200, `the picture keeps the rest: ${JSON.stringify(boxes.canvas)}`);
  assert.equal(boxes.backing[1], Math.round(boxes.canvas.h), 'the drawing buffer matches the canvas as shown');
  await page.screenshot({ path: `${out}/basic-controls-400x300-${backend}.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('on a phone: it renders, a tap puts a droplet, the controls open as a sheet within a thumb', async () => {
  const ctx = await chromium.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true });
  const page = await ctx.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.logs = [];
  page.on('console', (m) => page.logs.push(`${m.type()}: ${m.text()}`));
  await page.goto(`${url}?backend=webgl2&preset=fig8`);
  await waitFor(page, () => window.rainpane?.ready && window.rainpane.stats().frames > 1, { progress: panesProgress, stallMs: 120000, what: 'the phone page' });
  const s0 = await stats(page);
  assert.ok(s0.width >= 390 * 2 && s0.height >= 700, `drawn at the device's pixels (dpr capped at 2): ${s0.width}×${s0.height}`);
  await page.evaluate(() => window.rainpane.pause());
  const fed = (await stats(page)).fedMass;
  await page.touchscreen.tap(195, 300);
  assert.ok((await stats(page)).fedMass > fed + 0.29, 'a tap puts a droplet');
  // Folded to one button near the bottom; tapped, a sheet along the bottom.
  const button = page.locator('rain-pane button[data-a=collapse]');
  const b = await button.boundingBox();
  assert.ok(b.y > 844 * 0.6 && b.height >= 36, `the button within a thumb: ${JSON.stringify(b)}`);
  await button.tap();
  const sheet = await page.locator('rain-pane .panel').boundingBox();
  assert.ok(sheet.y > 844 * 0.4 && sheet.y + sheet.height <= 844 + 0.5 && sheet.width >= 389, `a bottom sheet: ${JSON.stringify(sheet)}`);
  const angle = await page.locator('rain-pane input[data-k=angle]').boundingBox();
  assert.ok(angle && angle.y > sheet.y && angle.y + angle.height <= 844, `the angle control in the sheet: ${JSON.stringify(angle)}`);
  await page.screenshot({ path: `${out}/phone.png` });
  assert.deepEqual(errors, []);
  await ctx.close();
});
