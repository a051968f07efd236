// End-to-end: the demo page in Debian's Chromium, driven by playwright-core:
// it animates at once, takes its settings from the URL and its controls
// (which the URL follows), refuses bad values, and runs the wipers.
// `cargo xtask test` serves www/ and sets RAINPANE_URL; screenshots of every
// case go to artifacts/e2e/ (RAINPANE_ARTIFACTS).
//
// Chromium runs with the flags that give a working WebGPU canvas here
// (SwiftShader Vulkan); WebGL2 works with them too. Both render in software,
// so the viewport is kept small. The other suites, by idea: embed (layouts
// and embedding), photos, live (live and video backgrounds), inspector,
// examples (the teaching and lesson pages), glass, force, lifecycle, soak.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { out, stats, useBrowser, waitSteps } from './helpers.mjs';

const { open } = useBrowser();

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

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: Fig. 12 with the wipers on high, from the URL and the panel`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig12&wiper=high`);
    assert.equal((await page.evaluate(() => window.rainpane.params())).wiper, 'high');
    const select = page.locator('rain-pane select[data-k=wiper]');
    assert.ok(await select.isVisible(), 'the panel offers wipers on the windshield');
    assert.equal(await select.inputValue(), 'high');
    // Mid-sweep, reached by steps of 1/60 s rather than by waiting for frames:
    // the blades carry water and the phase moves.
    const sweep = await page.evaluate(() => {
      const pane = window.rainpane;
      pane.pause();
      const from = pane.stats().wiperPhase;
      for (let k = 0; k < 600; k++) {
        const { wiperPhase } = pane.stats();
        if (wiperPhase > 0.2 && wiperPhase < 0.45) return { from, to: wiperPhase, steps: k };
        pane.step(1);
      }
      return { from, to: pane.stats().wiperPhase, steps: null };
    });
    assert.ok(sweep.steps !== null, `mid-sweep within 10 simulated seconds: ${JSON.stringify(sweep)}`);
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
    // The page's name for it, not the simulation's field (wiper_length_cm).
    assert.match(r.thrown[2], /^parameter `wiperLength` = 2 is invalid/);
    assert.match(r.thrown[3], /wiperBlades/);
    assert.ok(r.same, 'nothing changed');
    // Another preset without wipers hides the control; off again.
    await page.evaluate(() => { window.rainpane.setParams({ wiper: 'off' }); window.rainpane.setPreset('fig11', 1); });
    assert.equal(await select.isVisible(), false);
    assert.deepEqual(errors, []);
    await page.close();
  });
}
