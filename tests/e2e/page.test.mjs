// End-to-end: the demo in Debian's Chromium, driven by playwright-core.
// `cargo xtask test` serves www/ and sets RAINPANE_URL; screenshots of every
// case go to artifacts/e2e/ (RAINPANE_ARTIFACTS).
//
// Chromium runs with the flags that give a working WebGPU canvas here
// (SwiftShader Vulkan); WebGL2 works with them too. Both render in software,
// so the viewport is kept small.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { centrePixel, launch, open as openIn, out, stats, url, waitSteps } from './helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser?.close(); });

const open = (...args) => openIn(browser, ...args);

test('the page animates the rainy window at once', async () => {
  const { page, errors } = await open();
  const a = await stats(page);
  await waitSteps(page, 8);
  const b = await stats(page);
  assert.ok(b.steps > a.steps, `steps ${a.steps} → ${b.steps}`);
  assert.ok(b.fedMass > a.fedMass, 'rain is falling');
  assert.ok(['webgpu', 'webgl2'].includes(b.backend), b.backend);
  assert.equal(b.preset, 'rain');
  await page.screenshot({ path: `${out}/page-${b.backend}.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

for (const backend of ['webgl2', 'webgpu']) {
  test(`?backend=${backend} forces ${backend}`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig12&scene=night`);
    await waitSteps(page, 4);
    const s = await stats(page);
    assert.equal(s.backend, backend);
    assert.equal(s.preset, 'fig12');
    assert.equal(s.scene, 'night');
    await page.screenshot({ path: `${out}/page-forced-${backend}.png` });
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('angle and rain controls steer the simulation, and the URL follows', async () => {
  const { page } = await open('?backend=webgl2');
  await page.locator('rain-pane input[data-k=angle]').fill('35');
  await page.locator('rain-pane input[data-k=rainRate]').fill('2000');
  const p = await page.evaluate(() => window.rainpane.params());
  assert.equal(p.angle, 35);
  assert.equal(p.rainRate, 2000);
  await page.waitForFunction(() => location.search.includes('angle=35') && location.search.includes('rain=2000'));
  await page.locator('rain-pane select[data-k=view]').selectOption('mass');
  assert.equal((await page.evaluate(() => window.rainpane.params())).view, 'mass');
  await waitSteps(page, 2);
  await page.screenshot({ path: `${out}/page-controls-mass-view.png` });
  await page.close();
});

test('a click puts a droplet on the pane', async () => {
  const { page } = await open('?backend=webgl2&preset=fig8');
  await page.evaluate(() => window.rainpane.pause());
  const before = await stats(page);
  await page.mouse.click(300, 220);
  const after = await stats(page);
  assert.ok(after.fedMass > before.fedMass + 0.29, `fed ${before.fedMass} → ${after.fedMass}`);
  await page.close();
});

/** Six small images made in the page (one colour each; PNG, or the type given), as Playwright file payloads. */
async function photos(page, names, type = 'image/png') {
  const data = await page.evaluate(([names, type]) => names.map((n, k) => {
    const c = document.createElement('canvas');
    c.width = 64; c.height = 48;
    const g = c.getContext('2d');
    g.fillStyle = `hsl(${k * 60}, 80%, 55%)`;
    g.fillRect(0, 0, 64, 48);
    g.fillStyle = '#fff';
    g.fillRect(8, 8, 20, 20);
    return c.toDataURL(type).split(',')[1];
  }), [names, type]);
  return names.map((name, k) => ({ name, mimeType: type, buffer: Buffer.from(data[k], 'base64') }));
}

test('six photos change the picture; broken files get a message while it goes on', async () => {
  const { page, errors } = await open('?backend=webgl2&preset=fig11');
  await page.locator('rain-pane details summary', { hasText: 'photos' }).click();
  await waitSteps(page, 2);
  const before = await page.locator('rain-pane').screenshot();
  const files = await photos(page, ['px.png', 'nx.png', 'py.png', 'ny.png', 'pz.png', 'nz.png']);
  await page.locator('rain-pane input[data-a=files]').setInputFiles(files);
  await page.waitForFunction(() => window.rainpane.stats().scene === 'photos' &&
    [...window.rainpane.shadowRoot.querySelectorAll('[data-fs]')].filter((e) => e.textContent.startsWith('✓')).length === 6, null, { timeout: 30000 });
  await waitSteps(page, 3);
  const after = await page.locator('rain-pane').screenshot();
  assert.notDeepEqual(before, after, 'the picture changed');
  await page.screenshot({ path: `${out}/page-photos.png` });

  // Broken: not an image, a truncated PNG, an unknown name.
  const good = files[0].buffer;
  await page.locator('rain-pane input[data-a=files]').setInputFiles([
    { name: 'front.png', mimeType: 'image/png', buffer: Buffer.from('this is not a picture') },
    { name: 'back.png', mimeType: 'image/png', buffer: good.subarray(0, 40) },
    { name: 'holiday.png', mimeType: 'image/png', buffer: good },
  ]);
  await page.waitForFunction(() => [...window.rainpane.shadowRoot.querySelectorAll('[data-fs]')].filter((e) => e.textContent.startsWith('✗')).length === 3, null, { timeout: 30000 });
  const messages = await page.evaluate(() => [...window.rainpane.shadowRoot.querySelectorAll('[data-fs]')].map((e) => e.textContent).filter((t) => t.startsWith('✗')));
  assert.ok(messages.some((m) => m.includes('front.png') && /PNG, JPEG|damaged/.test(m)), messages.join(' | '));
  assert.ok(messages.some((m) => m.includes('back.png') && /damaged/.test(m)), messages.join(' | '));
  assert.ok(messages.some((m) => m.includes('holiday.png') && /no face/.test(m)), messages.join(' | '));
  // The other faces stay, and the animation goes on.
  assert.equal((await stats(page)).scene, 'photos');
  await waitSteps(page, 3);
  await page.screenshot({ path: `${out}/page-broken-photos.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('WebP photos are taken on the WebGL2 page too; a GIF is named as not supported', async () => {
  const { page, errors } = await open('?backend=webgl2&preset=fig11');
  await page.locator('rain-pane details summary', { hasText: 'photos' }).click();
  const files = await photos(page, ['px.webp', 'nx.webp', 'py.webp', 'ny.webp', 'pz.webp', 'nz.webp'], 'image/webp');
  assert.equal(files[0].buffer.subarray(8, 12).toString(), 'WEBP', 'Chromium made WebP files');
  await page.locator('rain-pane input[data-a=files]').setInputFiles(files);
  await page.waitForFunction(() => window.rainpane.stats().scene === 'photos' &&
    [...window.rainpane.shadowRoot.querySelectorAll('[data-fs]')].filter((e) => e.textContent.startsWith('✓')).length === 6, null, { timeout: 30000 });
  const gif = Buffer.from('R0lGODlhAQABAIAAAP///wAAACH5BAAAAAAALAAAAAABAAEAAAICRAEAOw==', 'base64');
  await page.locator('rain-pane input[data-a=files]').setInputFiles([{ name: 'front.gif', mimeType: 'image/gif', buffer: gif }]);
  await page.waitForFunction(() => window.rainpane.shadowRoot.querySelector('[data-fs=front]').textContent.startsWith('✗'), null, { timeout: 30000 });
  const m = await page.evaluate(() => window.rainpane.shadowRoot.querySelector('[data-fs=front]').textContent);
  assert.match(m, /not supported: GIF/);
  assert.doesNotMatch(m, /damaged/);
  // A cut WebP (decoded by the browser in the worker) says it is damaged.
  await page.locator('rain-pane input[data-a=files]').setInputFiles([{ name: 'back.webp', mimeType: 'image/webp', buffer: files[0].buffer.subarray(0, 40) }]);
  await page.waitForFunction(() => window.rainpane.shadowRoot.querySelector('[data-fs=back]').textContent.startsWith('✗'), null, { timeout: 30000 });
  assert.match(await page.evaluate(() => window.rainpane.shadowRoot.querySelector('[data-fs=back]').textContent), /damaged/);
  await waitSteps(page, 2);
  await page.screenshot({ path: `${out}/page-webp-photos.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('bad values from JavaScript are refused with an Error and change nothing', async () => {
  const { page } = await open('?backend=webgl2');
  const r = await page.evaluate(() => {
    const pane = window.rainpane;
    const before = JSON.stringify(pane.params());
    const thrown = [];
    for (const f of [() => pane.setParams({ angle: NaN }), () => pane.setParams({ angle: 400 }), () => pane.setParams({ rainRate: '9' }),
      () => pane.setParams({ nonsense: 1 }), () => pane.setParams(null), () => pane.step(Infinity), () => pane.reset(-1)]) {
      try { f(); thrown.push(null); } catch (e) { thrown.push(e instanceof Error ? e.message : String(e)); }
    }
    return { thrown, same: before === JSON.stringify(pane.params()) };
  });
  for (const m of r.thrown) assert.ok(m && m.length > 5, `an Error with a message: ${m}`);
  assert.ok(r.same, 'nothing changed');
  await waitSteps(page, 2);
  await page.close();
});

test('two elements embed on one page, each independent', async () => {
  const { page, errors } = await open('examples/teaching.html', { width: 900, height: 700 },
    () => document.getElementById('left').app && document.getElementById('right').app);
  await waitSteps(page, 3, '#left');
  await waitSteps(page, 3, '#right');
  await page.evaluate(() => document.getElementById('left').setParams({ angle: 40 }));
  const [l, r] = await page.evaluate(() => ['left', 'right'].map((id) => document.getElementById(id).params()));
  assert.equal(l.angle, 40);
  assert.equal(r.angle, 90, 'the other element is untouched');
  assert.equal(r.scene, 'test');
  await page.screenshot({ path: `${out}/teaching-two-elements.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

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
  test(`${backend}: Fig. 12 with the wipers on high, from the URL and the panel`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig12&wiper=high`);
    assert.equal((await page.evaluate(() => window.rainpane.params())).wiper, 'high');
    const select = page.locator('rain-pane select[data-k=wiper]');
    assert.ok(await select.isVisible(), 'the panel offers wipers on the windshield');
    assert.equal(await select.inputValue(), 'high');
    // Mid-sweep: the blades carry water and the phase moves.
    await page.waitForFunction(() => { const s = window.rainpane.stats(); return s.wiperPhase > 0.2 && s.wiperPhase < 0.45; }, null, { timeout: 60000, polling: 'raf' });
    await page.evaluate(() => window.rainpane.pause());
    const s = await stats(page);
    assert.equal(s.backend, backend);
    assert.ok(s.wiperBead > 0, 'the blades carry water mid-sweep');
    // A few frames of the paused state, so the screenshot shows it.
    await waitSteps(page, 3, null, 'frames');
    await page.screenshot({ path: `${out}/wipers-mid-sweep-${backend}.png` });
    await page.evaluate(() => window.rainpane.play());
    await page.waitForFunction(() => location.search.includes('wiper=high'));
    // Bad values are refused by name and change nothing.
    const r = await page.evaluate(() => {
      const pane = window.rainpane;
      const before = JSON.stringify(pane.params());
      const thrown = [];
      for (const f of [() => pane.setParams({ wiper: 'turbo' }), () => pane.setParams({ wiper: 3 }), () => pane.setParams({ wiperLength: 2, wiperBlade: 1 }), () => pane.setParams({ wiperBlades: 3 })]) {
        try { f(); thrown.push(null); } catch (e) { thrown.push(e.message); }
      }
      return { thrown, same: before === JSON.stringify(pane.params()) };
    });
    assert.match(r.thrown[0], /wiper "turbo"/);
    assert.match(r.thrown[1], /wiper must be a string/);
    assert.match(r.thrown[2], /wiper_length_cm/);
    assert.match(r.thrown[3], /wiperBlades/);
    assert.ok(r.same, 'nothing changed');
    // Another preset without wipers hides the control; off again.
    await page.evaluate(() => { window.rainpane.setParams({ wiper: 'off' }); window.rainpane.setPreset('fig11', 1); });
    assert.equal(await select.isVisible(), false);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

/** A 2:1 panorama (one colour per region) and a 3:2 photo, made in the page as PNG files. */
async function backgrounds(page) {
  const data = await page.evaluate(() => {
    const pano = document.createElement('canvas');
    pano.width = 512; pano.height = 256;
    const g = pano.getContext('2d');
    const band = (x0, x1, c) => { g.fillStyle = c; g.fillRect(x0, 64, x1 - x0, 128); };
    band(0, 512, '#c83030');            // behind and the sides
    band(192, 320, '#28b040');          // ahead, ±45° about the centre
    g.fillStyle = '#f0f0f0'; g.fillRect(0, 0, 512, 64);
    g.fillStyle = '#505050'; g.fillRect(0, 192, 512, 64);
    const photo = document.createElement('canvas');
    photo.width = 300; photo.height = 200;
    const h = photo.getContext('2d');
    h.fillStyle = '#2040d0'; h.fillRect(0, 0, 300, 200);
    h.fillStyle = '#f0c020'; h.fillRect(0, 0, 150, 200);
    return [pano.toDataURL('image/png'), photo.toDataURL('image/png')].map((u) => u.split(',')[1]);
  });
  return data.map((b, k) => ({ name: ['pano.png', 'holiday.png'][k], mimeType: 'image/png', buffer: Buffer.from(b, 'base64') }));
}

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: a panorama and a photo as the background; a photo given as a panorama is refused`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig11`);
    const [pano, photo] = await backgrounds(page);
    const centre = () => centrePixel(page);
    // Dropped as one file with no face in its name: 2:1, so a panorama.
    await page.locator('rain-pane input[data-a=files]').setInputFiles([pano]);
    await page.waitForFunction(() => window.rainpane.stats().scene === 'panorama', null, { timeout: 30000 });
    await waitSteps(page, 3, null, 'frames');
    const green = await centre();
    assert.ok(green[1] > green[0] + 40 && green[1] > green[2] + 40, `ahead is the panorama's green: ${green}`);
    await page.screenshot({ path: `${out}/background-panorama-${backend}.png` });
    // A photo by the API: the view ahead is the photo (its left half yellow, right half blue).
    const r = await page.evaluate(async (b64) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const bad = await window.rainpane.loadPanorama(new Blob([bytes]));
      const good = await window.rainpane.loadPhoto(new Blob([bytes]), { fov: 50 });
      return { bad, good };
    }, photo.buffer.toString('base64'));
    assert.equal(r.bad.ok, false);
    assert.match(r.bad.error, /not a 360° panorama: 300×200 is 1\.500:1/);
    assert.deepEqual([r.good.ok, r.good.kind, r.good.width, r.good.height], [true, 'photo', 300, 200]);
    assert.equal((await stats(page)).scene, 'photo');
    await waitSteps(page, 3, null, 'frames');
    await page.screenshot({ path: `${out}/background-photo-${backend}.png` });
    // The built-in street again, by name; the photo can be chosen back.
    await page.evaluate(() => window.rainpane.setParams({ scene: 'day' }));
    assert.equal((await stats(page)).scene, 'day');
    await page.evaluate(() => window.rainpane.setParams({ scene: 'photo' }));
    assert.equal((await stats(page)).scene, 'photo');
    assert.deepEqual(errors, []);
    await page.close();
  });
}

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: the transparent layer is clear on dry glass and covers the drops`, async () => {
    const { page, errors } = await open(`embed.html?backend=${backend}&preset=fig11&transparent=1&page=%23d04080`, { width: 480, height: 300 });
    const p = await page.evaluate(() => window.rainpane.params());
    assert.equal(p.transparent, true);
    // A big droplet in the middle, paused, drawn and read back in one task.
    const px = await page.evaluate(() => {
      const pane = window.rainpane;
      pane.pause();
      const c = pane.app.canvas();
      pane.app.addDropletAt(c.width / 2, c.height / 2, 0.4);
      pane.app.frame(0);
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

for (const backend of ['webgl2', 'webgpu']) test(`${backend}: a small pane with the basic controls keeps them below the picture, not over it`, async () => {
  const { page, errors } = await open(`embed.html?backend=${backend}&controls=basic&preset=fig9`, { width: 400, height: 300 });
  await waitSteps(page, 2, null, 'frames');
  const boxes = await page.evaluate(() => {
    const pane = window.rainpane;
    const box = (el) => { const r = el.getBoundingClientRect(); return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, h: r.height }; };
    const c = pane.app.canvas();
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
  const ctx = await browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true });
  const page = await ctx.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${url}?backend=webgl2&preset=fig8`);
  await page.waitForFunction(() => window.rainpane?.app && window.rainpane.stats().frames > 1, null, { timeout: 120000 });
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

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: the ray inspector: a dry pixel refracts twice to the front face, a droplet's rim reflects totally`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig8`);
    const r = await page.evaluate(() => {
      const pane = window.rainpane;
      pane.pause();
      const c = pane.app.canvas();
      pane.app.addDropletAt(c.width / 2, c.height / 2, 0.6);
      const dry = pane.inspectRay(4, c.height - 4);
      // Across the droplet through its middle row.
      const row = [];
      for (let x = 0; x < c.width; x += 1) {
        const ray = pane.inspectRay(x, c.height / 2);
        if (ray.enteredWater) row.push({ x, tir: ray.events.some((e) => e.surface === 'cap' && e.tir), room: ray.endedInRoom });
      }
      return { dry, row };
    });
    assert.deepEqual(r.dry.events.map((e) => [e.surface, e.followed]), [['S1', 'refracted'], ['S2', 'refracted']]);
    assert.equal(r.dry.face, 'front');
    assert.ok(r.row.length > 10, `the droplet spans ${r.row.length} pixels`);
    const tir = r.row.filter((p) => p.tir);
    assert.ok(tir.length > 0, 'rays near the rim are totally reflected');
    const [first, last] = [r.row[0].x, r.row.at(-1).x];
    assert.ok(tir.every((p) => p.x - first < (last - first) / 3 || last - p.x < (last - first) / 3), `TIR near the rim: ${JSON.stringify(tir.map((p) => p.x))} within ${first}..${last}`);
    // In inspect mode a click shows the ray and fires the event; no water is added.
    const before = (await stats(page)).fedMass;
    await page.evaluate(() => {
      window.rainpane.setAttribute('inspect', '');
      window.rainpane.addEventListener('inspect', (e) => { window.lastRay = e.detail; });
    });
    const box = await page.locator('rain-pane canvas').boundingBox();
    await page.mouse.click(box.x + box.width / 2 + 2, box.y + box.height / 2);
    assert.equal((await stats(page)).fedMass, before, 'no water added in inspect mode');
    const got = await page.evaluate(() => window.lastRay && window.lastRay.enteredWater);
    assert.equal(got, true);
    assert.ok(await page.locator('rain-pane .inspector svg').isVisible());
    await page.screenshot({ path: `${out}/inspector-${backend}.png` });
    assert.deepEqual(errors, []);
    await page.close();
  });
}

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: the droplet inspector follows a running droplet; eq. 2 takes the largest w1·f where no water is ahead`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig8`);
    const f = await page.evaluate(() => {
      const pane = window.rainpane;
      pane.pause();
      pane.setAttribute('inspect', '');
      const c = pane.app.canvas();
      const [x, y] = [c.width * 0.4, c.height * 0.35];
      pane.app.addDropletAt(x, y, 0.5);
      window.follows = 0;
      pane.addEventListener('follow', () => { window.follows += 1; });
      const start = pane.followDroplet(x, y);
      pane.step(180);
      return { start, now: pane.app.followed(), events: window.follows };
    });
    assert.equal(f.start.following, true);
    assert.ok(f.start.mass > f.start.mcs, `heavier than m_c^s: ${f.start.mass} > ${f.start.mcs}`);
    assert.ok(f.now.moves.length > 10, `${f.now.moves.length} rows followed`);
    assert.ok(f.events >= 2, `follow events: ${f.events}`);
    let dry = 0;
    for (const m of f.now.moves) {
      if (m.waterAhead || m.to === null) continue;
      dry += 1;
      const ds = m.candidates.filter(Boolean).map((c) => c.d);
      assert.equal(m.candidates[m.chosen].d, Math.max(...ds), `row ${m.from[1]}: chose ${JSON.stringify(m.candidates[m.chosen])} of ${JSON.stringify(m.candidates)}`);
    }
    assert.ok(dry > 5, `${dry} moves onto dry glass`);
    await page.waitForTimeout(100);
    assert.ok(await page.locator('rain-pane .inspector .follow li').first().isVisible());
    await page.screenshot({ path: `${out}/follow-${backend}.png` });
    assert.deepEqual(errors, []);
    await page.close();
  });
}

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: the lesson page: its three steps through the public API, with live plots`, async () => {
    const { page, errors } = await open(`examples/lesson.html?backend=${backend}`, { width: 1000, height: 1600 }, () => window.lesson && window.lesson.ready);
    assert.ok(await page.locator('#mcs-plot svg polyline').count() >= 1, 'the m_c^s(φ) plot');
    assert.ok(await page.locator('#w1-plot svg polyline').count() === 3, 'w1(φ, k) for k = −1, 0, +1');
    const fed = await page.evaluate(() => window.lesson.panes[0].stats().fedMass);
    await page.click('#drop');
    assert.ok(await page.evaluate((f) => window.lesson.panes[0].stats().fedMass > f + 0.19, fed));
    await page.click('#run');
    assert.ok(await page.evaluate(() => window.lesson.panes[1].stats().time >= 10));
    await page.click('#rim');
    const rim = await page.evaluate(() => window.lesson.rim);
    assert.ok(rim && rim.events.some((e) => e.tir), 'a ray near the rim, totally reflected');
    assert.match(await page.locator('#rim-out').textContent(), /total internal reflection/);
    assert.ok(await page.locator('#rims').evaluate((p) => !p.shadowRoot.querySelector('.inspector').hidden));
    await page.waitForFunction(() => document.querySelector('#ledger-plot svg'), null, { timeout: 10000 });
    await page.screenshot({ path: `${out}/lesson-${backend}.png`, fullPage: true });
    assert.deepEqual(errors, []);
    await page.close();
  });
}
