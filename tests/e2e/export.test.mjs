// End-to-end: keeping what the pane shows. toBlob draws the view again at
// the asked size: at the canvas's size it is the canvas (against a
// screenshot of it); at twice the size, box-scaled down, it is that picture
// again, not the canvas scaled up; 1920 × 1080 decodes to 1920 × 1080; the
// transparent layer keeps its alpha in PNG; bad options are refused by name
// and the pane goes on. Both backends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SMALL, out, useBrowser, waitSteps } from './helpers.mjs';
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
      const c = pane.canvas;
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

// In the page: a clip decoded by mediabunny (the page's own vendored copy).
const readClip = async (blob) => {
  const mb = await import('./vendor/mediabunny.min.mjs');
  const input = new mb.Input({ source: new mb.BlobSource(blob), formats: mb.ALL_FORMATS });
  const track = await input.getPrimaryVideoTrack();
  const sink = new mb.CanvasSink(track, { poolSize: 0 });
  const frames = [];
  for await (const { canvas, timestamp } of sink.canvases()) {
    const g = canvas.getContext('2d');
    frames.push({ t: timestamp, px: g.getImageData(0, 0, canvas.width, canvas.height).data });
  }
  const url = URL.createObjectURL(blob);
  const video = document.createElement('video');
  video.muted = true;
  video.src = url;
  await new Promise((resolve, reject) => { video.onloadedmetadata = resolve; video.onerror = () => reject(new Error('the <video> could not load the clip')); });
  return { codec: track.codec, w: track.displayWidth, h: track.displayHeight, duration: await input.computeDuration(), frames, video: [video.videoWidth, video.videoHeight, video.duration] };
};

for (const backend of ['webgl2', 'webgpu']) {
  test(`record makes a clip frame by frame at a fixed step, the same twice, the pane going on as it was (${backend})`, async () => {
    const { page, errors } = await chromium.open(`embed.html?backend=${backend}&preset=fig12&seed=3`, SMALL);
    await waitSteps(page, 30);
    const r = await page.evaluate(async ({ decodeSrc, readSrc }) => {
      const decode = eval(decodeSrc);
      const readClip = eval(readSrc);
      const pane = window.rainpane;
      pane.pause();
      const before = pane.stats();
      const first = await decode(await pane.toBlob({ width: 320, height: 240 }));
      const events = [];
      pane.addEventListener('record', (e) => events.push(e.detail));
      const a = await pane.record({ seconds: 2, fps: 30, width: 320, height: 240 });
      const firstEvents = events.slice();
      const after = pane.stats();
      const b = await pane.record({ seconds: 2, fps: 30, width: 320, height: 240 });
      const [ca, cb] = [await readClip(a), await readClip(b)];
      const mad = (x, y) => { let s = 0; for (let k = 0; k < x.length; k += 4) s += Math.abs(x[k] - y[k]) + Math.abs(x[k + 1] - y[k + 1]) + Math.abs(x[k + 2] - y[k + 2]); return s / (3 * x.length / 4); };
      const twice = ca.frames.map((f, k) => (cb.frames[k] ? mad(f.px, cb.frames[k].px) : 255));
      const moved = mad(ca.frames[0].px, ca.frames[59].px);
      // Cancelled after its third frame: rejected, the pane as before.
      const ctl = new AbortController();
      const onThird = (e) => { if (e.detail.frame === 3) ctl.abort(); };
      pane.addEventListener('record', onThird);
      let cancelled = null;
      try { await pane.record({ seconds: 1, fps: 30, width: 160, height: 120, signal: ctl.signal }); } catch (e) { cancelled = e.name; }
      pane.removeEventListener('record', onThird);
      const refusals = [];
      for (const bad of [{ seconds: 0 }, { seconds: 121 }, { fps: 0 }, { fps: 500 }, { type: 'video/avi' }, { width: 5000 }, { speed: 2 }]) {
        try { await pane.record(bad); refusals.push(null); } catch (e) { refusals.push(e.message); }
      }
      const end = pane.stats();
      pane.play();
      return {
        before: [before.time, before.steps, before.wetPoints], after: [after.time, after.steps, after.wetPoints], end: [end.time, end.steps],
        clip: { codec: ca.codec, w: ca.w, h: ca.h, duration: ca.duration, frames: ca.frames.length, video: ca.video, t1: ca.frames[1]?.t },
        firstVsPicture: mad(ca.frames[0].px, first.px), twiceWorst: Math.max(...twice), moved,
        events: firstEvents.length, last: firstEvents[firstEvents.length - 1], cancelled, refusals, sizes: [a.size, b.size], type: a.type,
      };
    }, { decodeSrc: `(${decode})`, readSrc: `(${readClip})` });
    mkdirSync(out, { recursive: true });
    writeFileSync(`${out}/record-${backend}.json`, JSON.stringify(r, null, 1));
    assert.equal(r.type, 'video/webm');
    assert.ok(['vp9', 'vp8'].includes(r.clip.codec), r.clip.codec);
    assert.deepEqual([r.clip.w, r.clip.h], [320, 240]);
    assert.equal(r.clip.frames, 60, 'two seconds at 30 frames a second');
    assert.ok(Math.abs(r.clip.duration - 2) <= 1 / 30 + 1e-6, `duration ${r.clip.duration}`);
    assert.ok(Math.abs(r.clip.t1 - 1 / 30) < 1e-3, `the second frame at 1/30 s: ${r.clip.t1}`);
    assert.deepEqual(r.clip.video.slice(0, 2), [320, 240], 'a <video> loads it at its size');
    assert.ok(Math.abs(r.clip.video[2] - 2) <= 1 / 30 + 0.01, `the <video>'s duration ${r.clip.video[2]}`);
    assert.ok(r.firstVsPicture <= 6, `the first frame against toBlob at the same time: ${r.firstVsPicture.toFixed(2)}`);
    // The frames fed to the encoder are the same; a software VP9 encoder
    // adapts its effort to the CPU time it gets, so on a busy machine the
    // decoded frames differ by its loss (0.77 seen), not by a step of water.
    assert.ok(r.twiceWorst <= 2, `the same clip twice, frame by frame: worst ${r.twiceWorst.toFixed(3)}`);
    assert.ok(r.moved > 0.05, `the water moved in two seconds: ${r.moved.toFixed(3)}`);
    assert.deepEqual(r.after, r.before, 'the pane goes on from where it was');
    assert.deepEqual(r.end, r.before.slice(0, 2), 'a cancelled clip leaves the pane as it was');
    assert.equal(r.events, 60);
    assert.equal(r.last.realtime, false);
    assert.equal(r.cancelled, 'AbortError');
    r.refusals.forEach((m, k) => assert.ok(m && /^record: /.test(m), `refusal ${k}: ${m}`));
    assert.match(r.refusals[0], /seconds = 0 is invalid/);
    assert.match(r.refusals[4], /type = "video\/avi"/);
    assert.match(r.refusals[5], /record: width = 5000/);
    assert.match(r.refusals[6], /unknown option "speed"/);
    assert.deepEqual(errors, []);
    await page.close();
  });
}
