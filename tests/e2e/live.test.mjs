// End-to-end: live backgrounds: a canvas of the page and its captureStream,
// frame by frame; a video file and the webcam (Chromium's stand-in camera).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { centrePixel, out, stats, url, useBrowser, waitSteps } from './helpers.mjs';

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
    await waitSteps(page, 6, null, 'frames');
    const blue = await centre();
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

test('a video file and the webcam as the background', async () => {
  const { page, errors } = await open('?backend=webgl2&preset=fig11');
  // A real WebM file, recorded in the page from an animated canvas.
  const file = await page.evaluate(async () => {
    const c = document.createElement('canvas');
    c.width = 320; c.height = 180;
    const g = c.getContext('2d');
    let k = 0;
    const t = setInterval(() => { g.fillStyle = `hsl(${(k += 20) % 360}, 70%, 50%)`; g.fillRect(0, 0, 320, 180); }, 40);
    const rec = new MediaRecorder(c.captureStream(25), { mimeType: 'video/webm' });
    const parts = [];
    rec.ondataavailable = (e) => parts.push(e.data);
    rec.start();
    await new Promise((r) => setTimeout(r, 1200));
    await new Promise((r) => { rec.onstop = r; rec.stop(); });
    clearInterval(t);
    window.recorded = new File(parts, 'clip.webm', { type: 'video/webm' });
    return { size: window.recorded.size, type: window.recorded.type };
  });
  assert.ok(file.size > 1000, JSON.stringify(file));
  const v = await page.evaluate(() => window.rainpane.setBackground(window.recorded));
  assert.deepEqual([v.ok, v.kind, v.width, v.height], [true, 'video', 320, 180], JSON.stringify(v));
  await waitSteps(page, 3, null, 'frames');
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
