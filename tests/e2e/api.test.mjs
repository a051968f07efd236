// End-to-end: the element's API as a framework uses it — paramSpec, the
// params() round trip, the change event from each source, a named refusal
// with the nearest known key, and the panel following code after a click in
// the pane.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitFor } from './helpers.mjs';

const chromium = useBrowser();

test('paramSpec lists every parameter the element takes, with attributes and URL keys', async () => {
  const { page, errors } = await chromium.open('?backend=webgl2');
  const r = await page.evaluate(() => {
    const spec = customElements.get('rain-pane').paramSpec;
    const pane = window.rainpane;
    return {
      names: spec.map((p) => p.name),
      setParams: spec.filter((p) => p.setParams).map((p) => p.name).sort(),
      params: Object.keys(pane.params()).sort(),
      observed: customElements.get('rain-pane').observedAttributes,
      attributes: spec.filter((p) => p.attribute).map((p) => p.attribute),
      wiper: spec.find((p) => p.name === 'wiper'),
    };
  });
  assert.deepEqual(r.params, r.setParams, 'params() is paramSpec\'s setParams keys');
  assert.deepEqual([...r.observed].sort(), [...r.attributes].sort());
  assert.deepEqual(r.wiper.values.map((v) => v.value), ['off', 'intermittent', 'low', 'high']);
  assert.equal(r.wiper.attribute, 'wiper');
  assert.deepEqual(errors, []);
});

test('setParams(params()) changes nothing; a change event names what changed and where from', async () => {
  const { page, errors } = await chromium.open('?backend=webgl2&controls=full');
  const r = await page.evaluate(() => {
    const pane = window.rainpane;
    const events = [];
    pane.addEventListener('change', (e) => events.push(e.detail));
    pane.pause();
    const before = pane.saveState();
    pane.setParams(pane.params());
    const same = pane.saveState().every((b, i) => b === before[i]) && pane.saveState().length === before.length;
    const quiet = events.length;
    pane.setParams({ angle: 40 });
    pane.setAttribute('wind-speed', '30');
    pane.setParams({ mist: 0.5 }, { source: 'url' });
    const angle = pane.shadowRoot.querySelector('input[data-k=angle]');
    angle.value = '55';
    angle.dispatchEvent(new Event('input'));
    let refused = null;
    try { pane.setParams({ angel: 3 }); } catch (e) { refused = e.message; }
    let typed = null;
    try { pane.setParams({ angle: '35' }); } catch (e) { typed = e.message; }
    return { same, quiet, events, refused, typed, angle: pane.params().angle };
  });
  assert.ok(r.same, 'the same water, byte for byte');
  assert.equal(r.quiet, 0, 'no change event for a round trip');
  assert.deepEqual(r.events.map((e) => e.source), ['api', 'attribute', 'url', 'panel']);
  assert.deepEqual(r.events[0].changed, { angle: 40 });
  assert.deepEqual(r.events[1].changed, { windSpeed: 30 });
  assert.deepEqual(r.events[3].changed, { angle: 55 });
  assert.equal(r.refused, 'unknown parameter "angel" (did you mean "angle"?)');
  assert.equal(r.typed, 'angle must be a number (degrees in 0..=90), not string');
  assert.equal(r.angle, 55);
  assert.deepEqual(errors, []);
});

test('after a click in the pane, the panel still follows changes made from code', async () => {
  const { page, errors } = await chromium.open('?backend=webgl2&controls=full');
  await page.locator('rain-pane canvas').click({ position: { x: 200, y: 150 } });
  const r = await page.evaluate(() => {
    const pane = window.rainpane;
    const focused = pane.shadowRoot.activeElement?.tagName;
    pane.setParams({ angle: 20, rainRate: 1500, view: 'mass' });
    const q = (s) => pane.shadowRoot.querySelector(s).value;
    return { focused, angle: q('input[data-k=angle]'), rain: q('input[data-k=rainRate]'), view: q('select[data-k=view]') };
  });
  assert.equal(r.focused, 'CANVAS', 'the click focused the canvas, inside the shadow root');
  assert.deepEqual([r.angle, r.rain, r.view], ['20', '1500', 'mass']);
  assert.deepEqual(errors, []);
});

test('a new preset through setParams starts its own water; its other keys apply on top', async () => {
  const { page, errors } = await chromium.open('?backend=webgl2');
  const r = await page.evaluate(() => {
    const pane = window.rainpane;
    pane.setParams({ preset: 'fig12', rainRate: 123 });
    const p = pane.params();
    return { preset: p.preset, angle: p.angle, rain: p.rainRate, steps: pane.stats().steps < 5 };
  });
  assert.deepEqual(r, { preset: 'fig12', angle: 35, rain: 123, steps: true });
  assert.deepEqual(errors, []);
});

// What a screen reader meets: the canvas named and described by what it
// shows, the description following the pane, and a polite status line,
// there from the start, that reports the changes worth hearing.
test('a screen reader hears what the pane shows and what changed', async () => {
  const { page, errors } = await chromium.open('?backend=webgl2');
  const read = () => page.evaluate(() => {
    const root = window.rainpane.shadowRoot;
    const c = root.querySelector('canvas');
    const d = root.getElementById(c.getAttribute('aria-describedby'));
    const s = root.querySelector('[role=status]');
    return { name: c.getAttribute('aria-label'), description: d?.textContent, live: s?.getAttribute('aria-live'), status: s?.textContent, api: window.rainpane.describe() };
  });
  const first = await read();
  assert.match(first.name, /Rain on a glass pane/);
  assert.equal(first.live, 'polite', 'the status line is there from the start');
  assert.equal(first.status, '', 'and says nothing until something changes');
  assert.match(first.api, /droplets?, \d[\d,]* running, \d+ % of the glass wet; wipers off\./);
  await waitFor(page, () => {
    const root = window.rainpane.shadowRoot;
    return root.getElementById('described').textContent === window.rainpane.describe();
  }, { what: 'the description follows the pane' });
  assert.ok(await page.getByRole('status').count() >= 1, 'a status role Playwright finds');
  await page.evaluate(() => window.rainpane.setPreset('fig12', 1));
  await waitFor(page, () => window.rainpane.shadowRoot.getElementById('described').textContent.startsWith('Fig. 12'), { what: 'the description names the new preset' });
  await waitFor(page, () => /Now: Fig\. 12/.test(window.rainpane.shadowRoot.querySelector('[role=status]').textContent), { what: 'the status line says the preset changed' });
  await page.evaluate(() => window.rainpane.setParams({ rainRate: 0, wiper: 'high' }));
  await waitFor(page, () => /The rain stopped\. Wipers on, high\./.test(window.rainpane.shadowRoot.querySelector('[role=status]').textContent), { what: 'the status line says the rain stopped and the wipers started' });
  assert.deepEqual(errors, []);
  await page.close();
});
