// End-to-end: the example pages: two elements on one page (teaching.html)
// and the lesson (lesson.html).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { out, useBrowser, waitSteps } from './helpers.mjs';

const { open } = useBrowser();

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
