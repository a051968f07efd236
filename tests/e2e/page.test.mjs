// End-to-end: the demo page in Debian's Chromium, driven by playwright-core.
// `cargo xtask test` serves www/ and sets RAINPANE_URL; screenshots go to
// artifacts/ (RAINPANE_ARTIFACTS).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { chromium } from 'playwright-core';

const url = process.env.RAINPANE_URL || 'http://127.0.0.1:8080/';
const out = process.env.RAINPANE_ARTIFACTS || 'artifacts';
mkdirSync(out, { recursive: true });

let browser;
before(async () => {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-dev-shm-usage', '--enable-unsafe-swiftshader',
      '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
});
after(async () => { await browser?.close(); });

async function open(query = '') {
  const page = await browser.newPage({ viewport: { width: 1200, height: 820 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url + query);
  await page.waitForFunction(() => window.rainpane && window.rainpane.sim());
  return { page, errors };
}

const stats = (page) => page.evaluate(() => {
  const s = window.rainpane.sim().stats();
  return { ...s };
});

test('the page animates the rain preset at once', async () => {
  const { page, errors } = await open();
  const a = await stats(page);
  await page.waitForTimeout(1500);
  const b = await stats(page);
  assert.ok(b.steps > a.steps + 10, `steps ${a.steps} → ${b.steps}`);
  assert.ok(b.fedMass > a.fedMass, 'rain is falling');
  await page.screenshot({ path: `${out}/page-rain.png` });
  assert.deepEqual(errors, []);
  await page.close();
});

test('angle and rain controls steer the simulation', async () => {
  const { page } = await open();
  await page.locator('#angle').fill('35');
  await page.locator('#rain').fill('2000');
  const s = await stats(page);
  assert.equal(s.angle, 35);
  assert.equal(s.rainRate, 2000);
  assert.match(page.url(), /angle=35/);
  await page.close();
});

test('a click puts a droplet on the pane', async () => {
  const { page } = await open('?preset=fig8');
  await page.locator('#pause').click();
  const before = await stats(page);
  await page.locator('#pane').click({ position: { x: 200, y: 300 } });
  const after = await stats(page);
  assert.ok(after.fedMass > before.fedMass + 0.29, `fed ${before.fedMass} → ${after.fedMass}`);
  await page.close();
});

test('the figure presets draw the mass lattice', async () => {
  for (const preset of ['fig8', 'fig9', 'fig10', 'fig12']) {
    const { page, errors } = await open(`?preset=${preset}`);
    // A preset brings its own weather: only Fig. 12 has rain.
    assert.equal((await stats(page)).rainRate > 0, preset === 'fig12', `${preset} rain`);
    await page.waitForFunction(() => window.rainpane.sim().stats().time > 3, null, { timeout: 20000 });
    await page.screenshot({ path: `${out}/page-${preset}.png` });
    const lit = await page.evaluate(() => {
      const c = document.getElementById('pane');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let k = 0; k < d.length; k += 4) if (d[k + 2] > 0) n++;
      return n;
    });
    assert.ok(lit > 20, `${preset}: ${lit} lit points`);
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('bad values from JavaScript are refused with an Error and change nothing', async () => {
  const { page } = await open();
  const r = await page.evaluate(() => {
    const sim = window.rainpane.sim();
    const angle = sim.angle();
    const thrown = [];
    for (const f of [() => sim.setAngle(NaN), () => sim.setAngle(400), () => sim.setRainRate(-3), () => sim.step(Infinity)]) {
      try { f(); thrown.push(null); } catch (e) { thrown.push(e instanceof Error ? e.message : String(e)); }
    }
    return { thrown, angle, after: sim.angle() };
  });
  for (const m of r.thrown) assert.ok(m && m.length > 5, `an Error with a message: ${m}`);
  assert.equal(r.after, r.angle);
  // The animation goes on.
  const a = await stats(page);
  await page.waitForTimeout(300);
  assert.ok((await stats(page)).steps > a.steps);
  await page.close();
});
