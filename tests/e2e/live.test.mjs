// End-to-end: live backgrounds: a canvas of the page and its captureStream,
// frame by frame; a video file (a fixture clip, see fixtures/make-clip.mjs)
// and the webcam (Chromium's stand-in camera).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { ensureClip } from './fixtures/make-clip.mjs';
import { centrePixel, out, pollUntil, stats, url, useBrowser, waitSteps } from './helpers.mjs';

const { open } = useBrowser();

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: a live background from a canvas and from its captureStream, frame by frame; a cross-origin image refused`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig11`);
    const centre = () => centrePixel(page);
    const r = await page.evaluate(async () => {
      const src = document.createElement('canvas');
      src.width = 320; src.height = 180;
      window.paint = (colour) => { const g = src.getContext('2d'); g.fillStyle = colour; g.fillRect(0, 0, 320, 180); };
      window.paint('#e0c020');
      window.src = src;
      return window.rainpane.setBackground(src, { fov: 50 });
    });
    assert.deepEqual([r.ok, r.kind, r.width, r.height], [true, 'video', 320, 180], JSON.stringify(r));
    assert.equal((await stats(page)).scene, 'video');
    await waitSteps(page, 3, null, 'frames');
    const yellow = await centre();
    assert.ok(yellow[0] > 150 && yellow[1] > 120 && yellow[2] < 90, `the canvas's yellow: ${yellow}`);
    // The next frame of the source shows: green.
    await page.evaluate(() => window.paint('#20b040'));
    await waitSteps(page, 3, null, 'frames');
    const green = await centre();
    assert.ok(green[1] > green[0] + 60 && green[1] > green[2] + 60, `now green: ${green}`);
    await page.screenshot({ path: `${out}/background-live-${backend}.png` });
    // A MediaStream (what a video or the webcam gives): its frames come too.
    const s = await page.evaluate(async () => {
      window.paint('#3050e0');
      const stream = window.src.captureStream(30);
      return window.rainpane.setBackground(stream);
    });
    assert.ok(s.ok, JSON.stringify(s));
    await page.evaluate(() => window.paint('#3050e0'));
    // The stream's frames come as the browser captures them: waited for, not timed.
    const blue = await pollUntil(page, async () => { const c = await centre(); return c[2] > c[0] + 60 && c; }, { what: "the stream's blue at the centre" });
    assert.ok(blue[2] > blue[0] + 60, `the stream's blue: ${blue}`);
    // Another origin's image without CORS: a clear message, the background kept.
    const other = url.replace('127.0.0.1', 'localhost');
    const x = await page.evaluate(async (href) => {
      const img = new Image();
      img.src = href;
      await img.decode();
      return window.rainpane.setBackground(img);
    }, `${other}stills/fig11-day.png`);
    assert.equal(x.ok, false);
    assert.match(x.error, /cross-origin/);
    assert.equal((await stats(page)).scene, 'video');
    // A bad source says why.
    const bad = await page.evaluate(() => window.rainpane.setBackground('#no-such-element'));
    assert.match(bad.error, /no element matches/);
    // Back to the street: the live source stops.
    await page.evaluate(() => window.rainpane.setParams({ scene: 'day' }));
    await waitSteps(page, 3, null, 'frames');
    assert.equal((await stats(page)).scene, 'day');
    assert.deepEqual(errors, []);
    await page.close();
  });
}

/** How far apart two RGBA pixels are: the largest difference of a colour channel. */
const apart = (p, q) => Math.max(...[0, 1, 2].map((k) => Math.abs(p[k] - q[k])));

test('a video file and the webcam as the background', async () => {
  // A WebM clip made frame by frame, not recorded in real time (fixtures/make-clip.mjs;
  // `cargo xtask test` makes it before the tests and names it in RAINPANE_CLIP).
  const clip = await ensureClip();
  const { page, errors } = await open('?backend=webgl2&preset=fig11');
  await page.route('**/__fixtures/clip.webm', (r) => r.fulfill({ path: clip, contentType: 'video/webm' }));
  const file = await page.evaluate(async () => {
    const bytes = await (await fetch('/__fixtures/clip.webm')).blob();
    window.clip = new File([bytes], 'clip.webm', { type: 'video/webm' });
    return { size: window.clip.size, type: window.clip.type };
  });
  assert.ok(file.size > 1000, JSON.stringify(file));
  const v = await page.evaluate(() => window.rainpane.setBackground(window.clip));
  assert.deepEqual([v.ok, v.kind, v.width, v.height], [true, 'video', 320, 180], JSON.stringify(v));
  await waitSteps(page, 3, null, 'frames');
  // It plays: the clip's colour turns once a second, so the centre of the view
  // shows three colours in turn (however many of the clip's frames this machine drops).
  const seen = [await centrePixel(page)];
  await pollUntil(page, async () => {
    const c = await centrePixel(page);
    if (seen.every((s) => apart(s, c) > 40)) seen.push(c);
    return seen.length >= 3;
  }, { what: () => `the clip playing behind the glass: ${JSON.stringify(seen)} seen` });
  assert.equal((await stats(page)).scene, 'video');
  await page.screenshot({ path: `${out}/background-video.png` });
  // Not a video: refused, the video stays.
  const bad = await page.evaluate(() => window.rainpane.setBackground(new File(['text'], 'notes.txt', { type: 'text/plain' })));
  assert.match(bad.error, /not a video/);
  assert.equal((await stats(page)).scene, 'video');
  // The webcam (Chromium's stand-in camera here).
  const cam = await page.evaluate(() => window.rainpane.setBackground('webcam'));
  assert.ok(cam.ok && cam.width > 0, JSON.stringify(cam));
  await waitSteps(page, 3, null, 'frames');
  await page.screenshot({ path: `${out}/background-webcam.png` });
  assert.deepEqual(errors, []);
  await page.close();
});
