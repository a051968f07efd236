// End-to-end: the inspectors, on both backends: the ray of a pixel (Fig. 6)
// and a running droplet followed row by row (eq. 2).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { out, stats, useBrowser } from './helpers.mjs';

const { open } = useBrowser();

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: the ray inspector: a dry pixel refracts twice to the front face, a droplet's rim reflects totally`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig8`);
    const r = await page.evaluate(() => {
      const pane = window.rainpane;
      pane.pause();
      const c = pane.canvas;
      pane.addDroplet(c.width / 2, c.height / 2, 0.6);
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
    // Drawn once inspector.js has loaded (it loads when first shown).
    await page.locator('rain-pane .inspector svg').waitFor({ state: 'visible' });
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
      const c = pane.canvas;
      const [x, y] = [c.width * 0.4, c.height * 0.35];
      pane.addDroplet(x, y, 0.5);
      window.follows = 0;
      pane.addEventListener('follow', () => { window.follows += 1; });
      const start = pane.followDroplet(x, y);
      pane.step(180);
      return { start, now: pane.followed(), events: window.follows };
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
    // The inspector lists the moves followed (drawn with each follow event).
    await page.locator('rain-pane .inspector .follow li').first().waitFor({ state: 'visible' });
    await page.screenshot({ path: `${out}/follow-${backend}.png` });
    assert.deepEqual(errors, []);
    await page.close();
  });
}
