// End-to-end: the view behind the glass from the user's pictures: six cube
// faces (PNG, WebP; broken and unsupported files named), a 2:1 panorama and
// a photo, on both backends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { centrePixel, out, stats, useBrowser, waitFor, waitSteps } from './helpers.mjs';

const { open } = useBrowser();

// Pictures are decoded in a worker: waited for as long as they keep coming
// (a face's ✓ or ✗ is progress), a minute for each.
const settled = () => [...window.rainpane.shadowRoot.querySelectorAll('[data-fs]')].filter((e) => /^[✓✗]/.test(e.textContent)).length;
const decoding = { progress: settled, stallMs: 60000 };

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
  await waitFor(page, () => window.rainpane.stats().scene === 'photos' &&
    [...window.rainpane.shadowRoot.querySelectorAll('[data-fs]')].filter((e) => e.textContent.startsWith('✓')).length === 6, decoding);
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
  await waitFor(page, () => [...window.rainpane.shadowRoot.querySelectorAll('[data-fs]')].filter((e) => e.textContent.startsWith('✗')).length === 3, decoding);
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
  await waitFor(page, () => window.rainpane.stats().scene === 'photos' &&
    [...window.rainpane.shadowRoot.querySelectorAll('[data-fs]')].filter((e) => e.textContent.startsWith('✓')).length === 6, decoding);
  const gif = Buffer.from('R0lGODlhAQABAIAAAP///wAAACH5BAAAAAAALAAAAAABAAEAAAICRAEAOw==', 'base64');
  await page.locator('rain-pane input[data-a=files]').setInputFiles([{ name: 'front.gif', mimeType: 'image/gif', buffer: gif }]);
  await waitFor(page, () => window.rainpane.shadowRoot.querySelector('[data-fs=front]').textContent.startsWith('✗'), decoding);
  const m = await page.evaluate(() => window.rainpane.shadowRoot.querySelector('[data-fs=front]').textContent);
  assert.match(m, /not supported: GIF/);
  assert.doesNotMatch(m, /damaged/);
  // A cut WebP (decoded by the browser in the worker) says it is damaged.
  await page.locator('rain-pane input[data-a=files]').setInputFiles([{ name: 'back.webp', mimeType: 'image/webp', buffer: files[0].buffer.subarray(0, 40) }]);
  await waitFor(page, () => window.rainpane.shadowRoot.querySelector('[data-fs=back]').textContent.startsWith('✗'), decoding);
  assert.match(await page.evaluate(() => window.rainpane.shadowRoot.querySelector('[data-fs=back]').textContent), /damaged/);
  await waitSteps(page, 2);
  await page.screenshot({ path: `${out}/page-webp-photos.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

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
    // Each background put in place says so as a "change".
    await page.evaluate(() => {
      window.__changes = [];
      window.rainpane.addEventListener('change', (e) => window.__changes.push(e.detail));
    });
    // Dropped as one file with no face in its name: 2:1, so a panorama.
    await page.locator('rain-pane input[data-a=files]').setInputFiles([pano]);
    await waitFor(page, () => window.rainpane.stats().scene === 'panorama', decoding);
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
    // The refused panorama changed nothing and said nothing.
    assert.deepEqual(await page.evaluate(() => window.__changes.filter((d) => d.source === 'background')),
      [{ changed: { scene: 'panorama' }, source: 'background' }, { changed: { scene: 'photo' }, source: 'background' }]);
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
