// End-to-end: replays. A live run — uneven animation frames, the rain
// preset's weathering swapped in, parameters, a droplet by hand, a finger's
// wipe, steps, a pause — logged by pane.actions(), run again after a reset
// to another seed reaches the same stats() ledger and the same pixels at
// the same simulated time; a share link carries it to a fresh page, which
// replays it to the same state; damaged, over-long and other-version logs
// and links are refused by name, and the pane keeps its state. Both
// backends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SMALL, out, panesProgress, useBrowser, waitFor, waitSteps } from './helpers.mjs';
import { writeFileSync, mkdirSync } from 'node:fs';

const chromium = useBrowser();

const LEDGER = ['steps', 'time', 'totalMass', 'fedMass', 'drainedMass', 'evaporatedMass', 'fogMass', 'fogWiped', 'running', 'wetPoints', 'seed', 'preset', 'paused'];

// In the page: the pane's picture at a fixed size, as RGBA.
const picture = async (pane) => {
  const bmp = await createImageBitmap(await pane.toBlob({ width: 320, height: 200 }));
  const c = new OffscreenCanvas(bmp.width, bmp.height);
  const g = c.getContext('2d');
  g.drawImage(bmp, 0, 0);
  return Array.from(g.getImageData(0, 0, bmp.width, bmp.height).data);
};

const ledger = (s) => Object.fromEntries(LEDGER.map((k) => [k, s[k]]));

/** What differs between two pictures: the count of differing bytes, the largest difference. */
const differ = (a, b) => {
  let n = 0, max = 0;
  for (let k = 0; k < a.length; k++) { const d = Math.abs(a[k] - b[k]); if (d) { n++; max = Math.max(max, d); } }
  return { n, max, length: a.length };
};

/** A run with a bit of everything, then paused: its log, ledger and picture. */
async function liveRun(page) {
  // The weathered window comes in a few frames after the start; the street
  // behind sharpens over frames too (pictures compare only once it is done).
  await waitFor(page, () => window.rainpane.stats().weathering === 1 && window.rainpane.stats().sceneReady, { progress: panesProgress, what: 'the weathering and the street' });
  await waitSteps(page, 10);
  await page.evaluate(() => window.rainpane.setParams({ angle: 60, humidity: 0.95 }));
  await waitSteps(page, 20);
  return page.evaluate(async (src) => {
    const picture = eval(src.picture);
    const pane = window.rainpane;
    const c = pane.canvas;
    const dropped = pane.addDroplet(c.width / 2, c.height / 2, 0.4);
    const wiped = pane.wipe(c.width / 3, c.height / 2);
    pane.step(3);
    pane.setParams({ rainRate: 2 });
    pane.pause();
    const log = pane.actions();
    return { log, dropped, wiped, stats: pane.stats(), pixels: await picture(pane) };
  }, { picture: String(picture) });
}

for (const backend of ['webgl2', 'webgpu']) {
  test(`a replayed log reaches the same ledger and pixels (${backend})`, async () => {
    const { page, errors } = await chromium.open(`embed.html?backend=${backend}&preset=rain&seed=4`, SMALL);
    const run = await liveRun(page);
    assert.ok(run.dropped, 'the droplet landed on the pane');
    const names = new Set(run.log.actions.map((a) => a[0]));
    for (const n of ['steps', 'weathered', 'params', 'droplet', 'wipe', 'pause']) assert.ok(names.has(n), `the log holds ${n}: ${[...names]}`);
    assert.equal(run.log.preset, 'rain');
    assert.equal(run.log.seed, 4);
    const again = await page.evaluate(async ({ log, src }) => {
      const picture = eval(src.picture);
      const pane = window.rainpane;
      // Another run first, so that nothing of the first is left.
      pane.play();
      pane.reset(99);
      pane.step(5);
      const other = pane.stats();
      const events = [];
      pane.addEventListener('replay', (e) => events.push(e.detail));
      const info = await pane.replay(JSON.parse(JSON.stringify(log)));
      // A frame drawn: the replayed run as the canvas shows it, and still paused.
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      return { other, info, events: events.length, lastEvent: events.at(-1), stats: pane.stats(), pixels: await picture(pane), log: pane.actions() };
    }, { log: run.log, src: { picture: String(picture) } });
    mkdirSync(out, { recursive: true });
    writeFileSync(`${out}/replay-${backend}.json`, JSON.stringify({ log: run.log, before: ledger(run.stats), after: ledger(again.stats), info: again.info }, null, 1));
    assert.notEqual(again.other.seed, run.stats.seed, 'the pane ran another seed in between');
    assert.deepEqual(ledger(again.stats), ledger(run.stats), 'the same ledger at the same simulated time');
    assert.ok(again.stats.paused, 'the log ended paused, and so does its replay');
    const d = differ(again.pixels, run.pixels);
    assert.equal(d.n, 0, `the same pixels: ${d.n} of ${d.length} bytes differ, by up to ${d.max}`);
    assert.ok(again.events > 0 && again.lastEvent.step === again.lastEvent.steps, 'replay events up to the last step');
    assert.deepEqual(again.log, run.log, 'the pane goes on from the replayed log');
    assert.equal(again.info.backgroundKept, false);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

test('a share link replays the same run on a fresh page; damaged links and logs are refused by name', async () => {
  const { page, errors } = await chromium.open('index.html?backend=webgl2&preset=rain&seed=4', SMALL);
  const run = await liveRun(page);
  const link = await page.evaluate(() => window.rainpane.shareLink());
  assert.match(link, /#run=[A-Za-z0-9_-]+$/);
  const at = new URL(link);
  assert.match(at.search, /render-scale=full/, 'the link keeps the element\'s own settings');
  const fresh = await chromium.open(at.pathname.slice(1) + at.search + at.hash, SMALL);
  await waitFor(fresh.page, (steps) => { const s = window.rainpane.stats(); return s.paused && s.steps === steps && s.sceneReady; },
    { arg: run.stats.steps, progress: panesProgress, what: 'the linked run replayed' });
  const linked = await fresh.page.evaluate(async (src) => ({ stats: window.rainpane.stats(), pixels: await eval(src)(window.rainpane) }), String(picture));
  assert.deepEqual(ledger(linked.stats), ledger(run.stats), 'the link gives the same ledger');
  const d = differ(linked.pixels, run.pixels);
  assert.equal(d.n, 0, `the link gives the same pixels: ${d.n} of ${d.length} bytes differ, by up to ${d.max}`);
  assert.deepEqual(fresh.errors, []);
  await fresh.page.close();

  const r = await page.evaluate(async ({ log, link }) => {
    const pane = window.rainpane;
    const before = JSON.stringify(pane.stats().steps) + JSON.stringify(pane.params());
    const refusals = {};
    const tryIt = async (name, f) => {
      try { await f(); refusals[name] = null; } catch (e) { refusals[name] = e.message; }
      refusals[`${name}:same`] = JSON.stringify(pane.stats().steps) + JSON.stringify(pane.params()) === before;
    };
    const edit = (f) => { const l = structuredClone(log); f(l); return l; };
    await tryIt('version', () => pane.replay(edit((l) => { l.version = 99; })));
    await tryIt('model', () => pane.replay(edit((l) => { l.model = 0; })));
    await tryIt('format', () => pane.replay({ hello: 1 }));
    await tryIt('entry', () => pane.replay(edit((l) => { l.actions.splice(1, 0, ['droplet', 1e9, 0, 0.1]); })));
    await tryIt('shape', () => pane.replay(edit((l) => { l.actions.splice(1, 0, ['steps', 'x']); })));
    await tryIt('unknown', () => pane.replay(edit((l) => { l.actions.push(['teleport']); })));
    await tryIt('param', () => pane.replay(edit((l) => { l.actions.push(['params', { angle: 400 }]); })));
    await tryIt('long', () => pane.replay(edit((l) => { l.actions = Array.from({ length: 250001 }, () => ['pause']); })));
    await tryIt('steps', () => pane.replay(edit((l) => { l.actions = [['steps', 0.01, 4e9]]; })));
    const code = link.slice(link.indexOf('#run=') + 5);
    await tryIt('cut', () => pane.replayLink(link.slice(0, link.length - Math.floor(code.length / 2))));
    // Cut to whole base64 quads: it decodes, but does not unpack to a log.
    await tryIt('cut4', () => pane.replayLink(link.slice(0, link.indexOf('#run=') + 5 + 4 * Math.floor(code.length / 8))));
    await tryIt('chars', () => pane.replayLink('#run=abc$%'));
    await tryIt('huge', () => pane.replayLink('#run=' + 'A'.repeat(2_000_001)));
    const ctl = new AbortController();
    ctl.abort();
    await tryIt('abort', () => pane.replay(log, { signal: ctl.signal }));
    pane.loadState(pane.saveState());
    await tryIt('saved', () => pane.actions());
    // It goes on running.
    pane.play();
    const t0 = pane.stats().steps;
    await new Promise((res) => { const tick = () => (pane.stats().steps > t0 + 3 ? res() : requestAnimationFrame(tick)); tick(); });
    return refusals;
  }, { log: run.log, link });
  writeFileSync(`${out}/replay-refusals.json`, JSON.stringify(r, null, 1));
  const says = {
    version: /version 99: this build reads version 1/, model: /model 0/, format: /not a rainpane log/,
    entry: /actions\[1\] \(droplet\)/, shape: /actions\[1\]: expected \["steps", dt, n\]/, unknown: /unknown action "teleport"/,
    param: /params\): angle/, long: /too long: 250001 actions/, steps: /too long: 4000000000 steps/,
    cut: /run link: damaged/, cut4: /run link: damaged \((it does not unpack|not a log)\)/, chars: /run link: damaged \(not base64url/, huge: /run link: too long/, abort: /cancelled/, saved: /loadState/,
  };
  for (const [k, re] of Object.entries(says)) {
    assert.match(String(r[k]), re, `${k}: ${r[k]}`);
    if (k !== 'saved') assert.ok(r[`${k}:same`], `${k}: the pane kept its state`);
  }
  assert.deepEqual(errors, []);
});
