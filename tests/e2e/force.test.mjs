// End-to-end: the force in the pane's plane (sim::force) from the page —
// wind over a windshield at speed with the wipers on, a phone's tilt from
// synthetic orientation events, bad values refused by name — and the rainy
// window that opens on minutes of rain. On both backends.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, open as openIn, out, panesProgress, stats, waitFor, waitSteps } from './helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser?.close(); });

const open = (...args) => openIn(browser, ...args);
const params = (page) => page.evaluate(() => window.rainpane.params());
// Progress for waits on what the running simulation does: its time, and how
// far the rained-on window has been made.
const simTime = () => window.rainpane.stats().time;
const weathered = () => window.rainpane.stats().weathering;

/** Puts a droplet at the canvas's centre and follows it until it has made `n` moves. */
async function followMoves(page, mass, n) {
  await page.evaluate((mass) => {
    const pane = window.rainpane;
    const c = pane.canvas;
    const [x, y] = [c.width / 2, c.height / 2];
    if (!pane.addDroplet(x, y, mass)) throw new Error('the centre does not see the pane');
    pane.followDroplet(x, y);
  }, mass);
  await waitFor(page, (n) => window.rainpane.followed().moves.length >= n, { arg: n, progress: simTime, what: `${n} moves followed` });
  return page.evaluate(() => window.rainpane.followed().moves);
}

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: a windshield at 100 km/h sends a droplet up the glass, the wipers sweeping`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig12&wiper=low&wind=100`);
    const p = await params(page);
    assert.equal(p.windSpeed, 100);
    assert.equal(p.windDirection, 180);
    const speed = page.locator('rain-pane input[data-k=windSpeed]');
    assert.ok(await speed.isVisible(), 'the windshield has a speed control');
    assert.equal(await speed.inputValue(), '100');
    const moves = await followMoves(page, 0.3, 6);
    const up = moves.filter((m) => m.to && m.to[1] < m.from[1]).length;
    assert.ok(up >= moves.length - 1, `up the pane: ${JSON.stringify(moves.map((m) => [m.from, m.to]))}`);
    // The wipers work against the wind.
    await waitFor(page, () => window.rainpane.stats().wiperPhase > 0.1, { progress: simTime, what: 'the wipers sweeping' });
    assert.equal((await stats(page)).backend, backend);
    await page.screenshot({ path: `${out}/force-windshield-100kmh-${backend}.png` });
    // The panel's speed control steers it; the URL follows.
    await speed.fill('0');
    assert.equal((await params(page)).windSpeed, 0);
    await page.waitForFunction(() => !location.search.includes('wind='));
    assert.deepEqual(errors, []);
    await page.close();
  });

  test(`${backend}: tilt="device" follows the phone's orientation; flat, the drops stop`, async () => {
    const { page, errors } = await open(`?backend=${backend}&preset=fig11&tilt=device`);
    const tilt = (beta, gamma) => page.evaluate(([beta, gamma]) => {
      window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: 0, beta, gamma }));
    }, [beta, gamma]);
    // The pane eases towards the sensor's angles, a little each frame.
    const settled = (angle, roll) => waitFor(page, ([a, r]) => {
      const p = window.rainpane.params();
      return Math.abs(p.angle - a) < 0.6 && (r === null || Math.abs(p.roll - r) < 0.6);
    }, { arg: [angle, roll], progress: panesProgress, what: `the pane at ${angle}°, roll ${roll}°` });
    // Held upright, then on its side (the screen's right edge down).
    await tilt(90, 0);
    await settled(90, 0);
    await tilt(0, 90);
    await settled(90, 90);
    const moves = await followMoves(page, 0.6, 5);
    const right = moves.filter((m) => m.to && m.to[0] > m.from[0]).length;
    assert.ok(right >= moves.length - 1, `sideways along +i: ${JSON.stringify(moves.map((m) => [m.from, m.to]))}`);
    await page.screenshot({ path: `${out}/force-tilt-sideways-${backend}.png` });
    // Leaning back 30° from flat; then flat on a table, where nothing runs.
    await tilt(30, 0);
    await settled(30, 0);
    await tilt(0, 0);
    await settled(0, null);
    const before = await stats(page);
    await waitSteps(page, 20);
    const s = await stats(page);
    assert.equal(s.running, 0, 'flat, no droplet runs (eq. 1: m_c^s(0) is infinite)');
    assert.ok(s.steps > before.steps);
    // tilt="off" lets go of the sensor: the angle stays where code puts it.
    await page.evaluate(() => { window.rainpane.setAttribute('tilt', 'off'); window.rainpane.setParams({ angle: 60 }); });
    await tilt(90, 0);
    await waitSteps(page, 5, null, 'frames');
    assert.equal((await params(page)).angle, 60);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('roll, windSpeed and windDirection: set, read back, and refused by name when bad', async () => {
  const { page, errors } = await open('embed.html?backend=webgl2&preset=fig12&roll=30&wind-speed=80&wind-dir=170');
  const p = await params(page);
  assert.deepEqual([p.roll, p.windSpeed, p.windDirection], [30, 80, 170], 'from the URL through the attributes');
  const r = await page.evaluate(() => {
    const pane = window.rainpane;
    const before = JSON.stringify(pane.params());
    const thrown = [];
    for (const f of [() => pane.setParams({ roll: NaN }), () => pane.setParams({ windSpeed: -1 }), () => pane.setParams({ windSpeed: 1e9 }),
      () => pane.setParams({ windDirection: 'up' }), () => pane.setParams({ roll: Infinity })]) {
      try { f(); thrown.push(null); } catch (e) { thrown.push(e.message); }
    }
    const events = [];
    pane.addEventListener('error', (e) => events.push(e.detail.message));
    pane.setAttribute('tilt', 'sideways');
    pane.setAttribute('wind-speed', 'fast');
    return { thrown, events, same: before === JSON.stringify(pane.params()) };
  });
  assert.match(r.thrown[0], /^roll = NaN is invalid/);
  assert.match(r.thrown[1], /^windSpeed = -1 is invalid: expected km\/h in 0..=500/);
  assert.match(r.thrown[2], /^windSpeed = 1000000000 is invalid/);
  assert.match(r.thrown[3], /^windDirection must be a number/);
  assert.match(r.thrown[4], /^roll = inf is invalid: expected a finite number/);
  assert.match(r.events[0], /tilt="sideways" is invalid/);
  assert.match(r.events[1], /wind-speed must be a finite number/);
  assert.ok(r.same, 'nothing changed');
  await page.evaluate(() => window.rainpane.setParams({ roll: 0, windSpeed: 0 }));
  assert.deepEqual(errors, []);
  await page.close();
});

for (const backend of ['webgl2', 'webgpu']) {
  test(`${backend}: the rainy window opens on minutes of rain; reset goes back to it; the figures start fresh`, async () => {
    const { page, errors } = await open(`?backend=${backend}`);
    await waitFor(page, () => window.rainpane.stats().weathering === 1, { progress: weathered, what: 'the rained-on window' });
    const s = await stats(page);
    assert.equal(s.preset, 'rain');
    assert.ok(s.time >= 150, `it has been raining for ${s.time} s`);
    assert.ok(typeof s.weatheredMs === 'number' && s.weatheredMs > 0, `made in ${s.weatheredMs} ms of the main thread`);
    assert.ok(s.drainedMass > 0, 'streams have reached the bottom edge');
    assert.ok(s.firstFrameMs < s.weatheredAtMs, 'the first frame came before the swap');
    console.log(`rained-on ${backend}: first frame at ${s.firstFrameMs.toFixed(0)} ms, swapped in at ${s.weatheredAtMs.toFixed(0)} ms, ${s.weatheredMs.toFixed(0)} ms of main-thread work`);
    await waitSteps(page, 3, null, 'frames');
    await page.screenshot({ path: `${out}/force-rained-on-${backend}.png` });
    // Reset with the same seed: the same rained-on pane again.
    await page.evaluate(() => window.rainpane.setParams({ rainRate: 0 }));
    await page.evaluate(() => window.rainpane.reset(1));
    await waitFor(page, () => window.rainpane.stats().weathering === 1, { progress: weathered, what: 'the rained-on window' });
    const again = await stats(page);
    assert.ok(again.time >= 150 && again.time < s.time + 30, `${again.time} s`);
    assert.equal((await params(page)).rainRate, 0, 'the parameters set live are kept');
    // A figure preset starts as the paper says.
    await page.evaluate(() => window.rainpane.setPreset('fig10', 1));
    const f = await stats(page);
    assert.equal(f.weathering, 1);
    assert.ok(f.time < 1, `fig10 at ${f.time} s`);
    assert.deepEqual(errors, []);
    await page.close();
  });
}
