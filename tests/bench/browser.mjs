// The browser half of `cargo xtask bench`: wasm simulation steps, frame
// times per backend, start-up and download sizes, in Debian's Chromium
// driven by playwright-core. Prints a table and writes target/bench/browser.json.
//
// Env: RAINPANE_URL (the served www/), BENCH_FRAMES (timed frames per case,
// default 300), BENCH_OUT (JSON path).
// playwright-core is installed once, for the e2e tests.
import { chromium } from '../e2e/node_modules/playwright-core/index.mjs';
import { gzipSync } from 'node:zlib';
import { DOWNLOAD_KB } from '../e2e/budgets.mjs';
import { writeFileSync, mkdirSync, copyFileSync } from 'node:fs';
import { dirname } from 'node:path';

const url = process.env.RAINPANE_URL || 'http://127.0.0.1:8080/';
const frames = Number(process.env.BENCH_FRAMES || 300);
const outPath = process.env.BENCH_OUT || 'target/bench/browser.json';
const args = ['--no-sandbox', '--disable-dev-shm-usage', '--enable-unsafe-swiftshader',
  '--enable-unsafe-webgpu', '--enable-features=Vulkan', '--use-vulkan=swiftshader', '--use-angle=swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args });
const result = { frames, sim: [], startup: {}, sizes: {}, frame: [] };

async function bench(query, timeout = 900000, pageName = 'index.html') {
  const ctx = await browser.newContext({ viewport: { width: 2000, height: 1200 } });
  const page = await ctx.newPage();
  await page.goto(`${url}bench/${pageName}?${query}`);
  await page.waitForFunction(() => window.benchResult, null, { timeout, polling: 500 });
  const r = await page.evaluate(() => window.benchResult);
  await ctx.close();
  if (r.error) throw new Error(`${query}: ${r.error}`);
  return r;
}

// The main thread's part of a frame (the budgets in docs/performance.md): 1280×720, 2,000 and
// 10,000 droplets, both backends, median of 40 frames; as a pane runs (a
// frame draws only when the picture changes) and with every frame drawn;
// and 2,000 under falling rain, where every frame has new water to draw.
async function cpuRows() {
  const rows = [];
  for (const backend of ['webgpu', 'webgl2']) {
    for (const [drops, extra, name] of [[2000, '', 'still'], [10000, '', 'still'], [2000, '&rainRate=1500', 'rain falling'], [10000, '&rainRate=1500', 'rain falling']]) {
      const q = `case=frame&backend=${backend}&w=1280&h=720&drops=${drops}&frames=40&warm=10${extra}`;
      const due = await bench(`${q}&draw=due`);
      const every = await bench(q);
      rows.push({ backend, name, droplets: due.droplets, cpuMedianMs: due.cpuMedianMs, cpuMeanMs: due.cpuMeanMs, framesDrawn: due.framesDrawn,
        drawnCpuMedianMs: due.drawnCpuMedianMs, everyCpuMedianMs: every.cpuMedianMs, budget: name === 'still' ? (drops >= 5000 ? 1.5 : 0.5) : null });
    }
  }
  return rows;
}
function printCpu(rows) {
  console.log('| backend | water | droplets | CPU ms, as the pane runs: median (mean) | frames drawn (of 40) | CPU ms of a frame that draws | CPU ms, every frame drawn | budget |\n|---|---|---|---|---|---|---|---|');
  const f = (x) => (typeof x === 'number' ? x.toFixed(2) : '—');
  for (const r of rows) {
    const verdict = r.budget === null ? '—' : `≤ ${r.budget} ms: ${r.cpuMedianMs <= r.budget ? 'pass' : 'falls short'}`;
    console.log(`| ${r.backend} | ${r.name} | ${r.droplets} | ${f(r.cpuMedianMs)} (${f(r.cpuMeanMs)}) | ${r.framesDrawn} | ${f(r.drawnCpuMedianMs)} | ${f(r.everyCpuMedianMs)} | ${verdict} |`);
  }
}
if (process.env.BENCH_ONLY === 'cpu') {
  printCpu(await cpuRows());
  await browser.close();
  process.exit(0);
}

// The frame after an hour of simulated heavy rain against the frame ten
// minutes in (the soak test checks the memory; the frame's time is a
// timing, so it is measured here): embed.html at 480×300, 1,500 drops/s/m²,
// step(6000) batches of 100 s, median frame interval of 60 frames.
async function soakFrames() {
  const rows = [];
  for (const backend of ['webgl2', 'webgpu']) {
    const page = await (await browser.newContext({ viewport: { width: 480, height: 300 } })).newPage();
    await page.goto(`${url}embed.html?backend=${backend}&preset=rain`);
    await page.waitForFunction(() => window.rainpane?.ready && window.rainpane.stats().weathering === 1, null, { timeout: 900000, polling: 200 });
    await page.evaluate(() => window.rainpane.setParams({ rainRate: 1500 }));
    const frame = () => page.evaluate(() => new Promise((resolve) => {
      const t = [];
      const tick = (now) => { t.push(now); if (t.length < 61) requestAnimationFrame(tick); else resolve(t.slice(1).map((x, k) => x - t[k]).sort((a, b) => a - b)[30]); };
      requestAnimationFrame(tick);
    }));
    let early = 0;
    for (let batch = 0; batch < 36; batch++) {
      await page.evaluate(() => window.rainpane.step(6000));
      if (batch === 5) early = await frame();
    }
    rows.push({ backend, earlyMs: early, lateMs: await frame(), simulatedS: await page.evaluate(() => window.rainpane.stats().time) });
    await page.context().close();
  }
  return rows;
}

// The hitch when a part is first switched on: pipelines made when
// first needed, against made ahead as the element does when idle.
async function switches() {
  const rows = [];
  for (const backend of ['webgpu', 'webgl2']) {
    for (const part of ['lens', 'fog', 'wipers', 'video']) {
      const cold = await bench(`case=switch&backend=${backend}&part=${part}&ahead=0`);
      const ahead = await bench(`case=switch&backend=${backend}&part=${part}&ahead=1`);
      rows.push({ backend, part, steadyMs: cold.steadyMs, coldMs: cold.longestMs, aheadSteadyMs: ahead.steadyMs, aheadMs: ahead.longestMs, madeAhead: ahead.madeAhead });
    }
  }
  return rows;
}
function printSwitches(rows) {
  console.log('| backend | part switched on | steady frame ms | longest of the next 10, made when first needed | steady ms | longest, made ahead when idle | pipelines made ahead |\n|---|---|---|---|---|---|---|');
  for (const r of rows) console.log(`| ${r.backend} | ${r.part} | ${r.steadyMs.toFixed(1)} | ${r.coldMs.toFixed(1)} | ${r.aheadSteadyMs.toFixed(1)} | ${r.aheadMs.toFixed(1)} | ${r.madeAhead} |`);
}
// Anti-aliasing's cost (docs/performance.md): the frame at 1280×720 with
// 2,000 and 10,000 droplets on both backends, anti-aliased against one ray
// a pixel, alternated in rounds in one run (this VM's speed drifts), and the
// peer at 2,000 between the rounds; every frame drawn.
// BENCH_BACKENDS and BENCH_DROPS (comma-separated) narrow it; BENCH_PEER=0
// leaves the peer out.
const listEnv = (name, all) => (process.env[name] ? process.env[name].split(',').map((x) => (typeof all[0] === 'number' ? Number(x) : x)) : all);
async function antialiasRows(rounds = 3) {
  const rows = [];
  const peers = [];
  const [backends, counts] = [listEnv('BENCH_BACKENDS', ['webgpu', 'webgl2']), listEnv('BENCH_DROPS', [2000, 10000])];
  for (let k = 0; k < rounds; k++) {
    for (const backend of backends) {
      for (const drops of counts) {
        for (const aa of k % 2 ? [1, 0] : [0, 1]) {
          const r = await bench(`case=frame&backend=${backend}&w=1280&h=720&drops=${drops}&frames=${frames}&warm=10&antialias=${aa}`);
          rows.push({ round: k, backend, drops, aa, droplets: r.droplets, medianMs: r.medianMs });
          console.error(`round ${k} ${backend} ${drops} antialias=${aa}: ${r.medianMs.toFixed(1)} ms`);
        }
      }
    }
    if (process.env.BENCH_PEER === '0') continue;
    try {
      const pr = await bench(`w=1280&h=720&drops=2000&frames=${frames}&warm=10`, 900000, 'peer.html');
      peers.push(pr.medianMs);
      console.error(`round ${k} peer: ${pr.droplets} drops, ${pr.medianMs.toFixed(1)} ms`);
    } catch (e) {
      console.error(`round ${k} peer: failed: ${e.message || e}`);
    }
  }
  return { rows, peers };
}
if (process.env.BENCH_ONLY === 'antialias') {
  const { rows, peers } = await antialiasRows(Number(process.env.BENCH_ROUNDS || 3));
  const med = (a) => { const b = [...a].sort((x, y) => x - y); return b[Math.floor((b.length - 1) / 2)]; };
  const peer = peers.length ? med(peers) : NaN;
  console.log(`frames a row: ${frames}; the peer (raindrop-fx, 2,000 asked) median of rounds: ${peer.toFixed(1)} ms (${peers.map((x) => x.toFixed(1)).join(', ')})`);
  console.log('| backend | droplets | one ray: median ms (rounds) | anti-aliased | anti-aliased / one ray | anti-aliased / peer |\n|---|---|---|---|---|---|');
  for (const backend of listEnv('BENCH_BACKENDS', ['webgpu', 'webgl2'])) {
    for (const drops of listEnv('BENCH_DROPS', [2000, 10000])) {
      const at = (aa) => rows.filter((r) => r.backend === backend && r.drops === drops && r.aa === aa).map((r) => r.medianMs);
      const [one, aa] = [at(0), at(1)];
      const ratios = one.map((x, k) => aa[k] / x);
      console.log(`| ${backend} | ${rows.find((r) => r.backend === backend && r.drops === drops).droplets} | ${med(one).toFixed(1)} (${one.map((x) => x.toFixed(1)).join(', ')}) | ${med(aa).toFixed(1)} (${aa.map((x) => x.toFixed(1)).join(', ')}) | ${med(ratios).toFixed(3)} | ${(med(aa) / peer).toFixed(2)} |`);
    }
  }
  await browser.close();
  process.exit(0);
}

// Curved glass against flat at the same droplet count, every frame drawn,
// alternated in rounds in one run, two ways: the presets as a page gets
// them (`car`, its windshield seen from the driver's seat with its wipers
// and head wind, against `rain`, the flat pane; no rain falling, so that
// the count holds, and their own water topped up to the same count), and the same pane and view (Fig. 11 raked at 30°)
// flat and curved as the car's windshield (200 / 800 cm).
// BENCH_PAIRS=presets|pane picks one.
const CURVE_PAIRS = [
  { name: 'presets: car / rain', flat: '&preset=rain&rainRate=0&total=1', curved: '&preset=car&rainRate=0&total=1' },
  { name: 'the same pane: windshield / flat', flat: '&angle=30', curved: '&angle=30&curve=windshield&curveRadius=200&crownRadius=800' },
].filter((p) => !process.env.BENCH_PAIRS || p.name.startsWith(process.env.BENCH_PAIRS === 'pane' ? 'the same' : 'presets'));
async function curveRows(rounds = 3) {
  const rows = [];
  for (let k = 0; k < rounds; k++) {
    for (const pair of CURVE_PAIRS) {
      for (const backend of listEnv('BENCH_BACKENDS', ['webgpu', 'webgl2'])) {
        for (const drops of listEnv('BENCH_DROPS', [2000, 10000])) {
          for (const curved of k % 2 ? [true, false] : [false, true]) {
            const r = await bench(`case=frame&backend=${backend}&w=1280&h=720&drops=${drops}&frames=${frames}&warm=10${curved ? pair.curved : pair.flat}`);
            rows.push({ round: k, pair: pair.name, backend, drops, curved, droplets: r.droplets, medianMs: r.medianMs });
            console.error(`round ${k} ${pair.name} ${backend} ${drops} ${curved ? 'curved' : 'flat'}: ${r.droplets} droplets, ${r.medianMs.toFixed(1)} ms`);
          }
        }
      }
    }
  }
  return rows;
}
if (process.env.BENCH_ONLY === 'curve') {
  const rows = await curveRows(Number(process.env.BENCH_ROUNDS || 3));
  const med = (a) => { const b = [...a].sort((x, y) => x - y); return b[Math.floor((b.length - 1) / 2)]; };
  console.log(`frames a row: ${frames}\n| compared | backend | droplets (flat / curved) | flat: median ms (rounds) | curved | curved / flat (median of rounds) | budget ≤ 1.3× |\n|---|---|---|---|---|---|---|`);
  for (const pair of CURVE_PAIRS) {
    for (const backend of listEnv('BENCH_BACKENDS', ['webgpu', 'webgl2'])) {
      for (const drops of listEnv('BENCH_DROPS', [2000, 10000])) {
        const at = (c) => rows.filter((r) => r.pair === pair.name && r.backend === backend && r.drops === drops && r.curved === c);
        const [flat, curved] = [at(false), at(true)];
        const ratio = med(curved.map((r, k) => r.medianMs / flat[k].medianMs));
        const ms = (xs) => `${med(xs.map((r) => r.medianMs)).toFixed(1)} (${xs.map((r) => r.medianMs.toFixed(1)).join(', ')})`;
        console.log(`| ${pair.name} | ${backend} | ${flat[0].droplets} / ${curved[0].droplets} | ${ms(flat)} | ${ms(curved)} | ${ratio.toFixed(3)} | ${ratio <= 1.3 ? 'pass' : 'falls short'} |`);
      }
    }
  }
  await browser.close();
  process.exit(0);
}

if (process.env.BENCH_ONLY === 'switch') {
  printSwitches(await switches());
  await browser.close();
  process.exit(0);
}

// 1. The simulation step in wasm (BENCH_ONLY=startup leaves it out, and
// runs only section 2).
if (process.env.BENCH_ONLY !== 'startup') result.sim.push({ case: 'heavy rain', n: 1024, ...(await bench('case=sim&kind=heavy&steps=600')) });
if (process.env.BENCH_ONLY !== 'startup') for (const n of [512, 1024, 2048]) result.sim.push({ case: 'same water', n, ...(await bench(`case=sim&kind=same&n=${n}&steps=240`)) });

// 2. Start-up and what a visitor downloads, per backend: cold loads.
for (const backend of ['webgpu', 'webgl2']) {
  const times = [];
  const parts = [];
  let files = {};
  for (let k = 0; k < 5; k++) {
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await ctx.newPage();
    const got = {};
    page.on('response', async (res) => {
      try { const b = await res.body(); got[new URL(res.url()).pathname] = b; } catch { /* redirects, data: */ }
    });
    await page.goto(`${url}?backend=${backend}`);
    await page.waitForFunction(() => window.rainpane?.app?.stats().firstFrameMs > 0, null, { timeout: 120000, polling: 50 });
    const s = await page.evaluate(() => window.rainpane.stats());
    times.push(s.firstFrameMs);
    parts.push(s.firstFrame);
    await page.waitForTimeout(300);
    files = got;
    await ctx.close();
  }
  times.sort((a, b) => a - b);
  // Each part's median over the loads (where the first frame's time went).
  const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
  const breakdown = Object.fromEntries(Object.keys(parts[0] || {}).map((k) => [k, median(parts.map((p) => p[k] ?? NaN))]));
  result.startup[backend] = { medianMs: times[2], allMs: times, breakdown };
  const list = Object.entries(files).map(([path, b]) => ({ path, raw: b.length, gzip: gzipSync(b, { level: 9 }).length }));
  result.sizes[backend] = { files: list, raw: list.reduce((s, f) => s + f.raw, 0), gzip: list.reduce((s, f) => s + f.gzip, 0) };
}

if (process.env.BENCH_ONLY === 'startup') {
  const f = (x, d = 0) => (typeof x === 'number' ? x.toFixed(d) : String(x));
  for (const b of ['webgpu', 'webgl2']) {
    const st = result.startup[b];
    console.log(`${b}: first frame median ${f(st.medianMs)} ms (${st.allMs.map((x) => f(x)).join(', ')}); ${Object.entries(st.breakdown).map(([k, v]) => `${k.replace(/Ms$/, '')} ${f(v)}`).join(', ')}; ${f(result.sizes[b].gzip / 1024, 1)} KB gzip`);
  }
  await browser.close();
  process.exit(0);
}

// 3. Frame time per size: the peer, raindrop-fx (WebGL2, its only backend),
// then ours on each backend and droplet count, each size's runs minutes
// apart (this VM's speed drifts by tens of percent over half an hour, so a
// ratio compares runs made close together).
const www = new URL('../../www/bench/', import.meta.url);
copyFileSync(new URL('node_modules/raindrop-fx/bundle/index.js', import.meta.url), new URL('raindrop-fx.js', www));
result.peer = [];
async function peer(w, h, drops) {
  try {
    const r = await bench(`w=${w}&h=${h}&drops=${drops}&frames=${frames}&warm=10`, 900000, 'peer.html');
    result.peer.push({ ...r, asked: drops });
    console.error(`peer ${w}x${h} ${r.droplets} drops: median ${r.medianMs.toFixed(1)} ms`);
  } catch (e) {
    result.peer.push({ peer: 'raindrop-fx 1.0.8', w, h, asked: drops, error: String(e.message || e).split('\n')[0] });
    console.error(`peer ${w}x${h} ${drops} drops: failed: ${e.message || e}`);
  }
}
for (const [w, h] of [[1280, 720], [1920, 1080]]) {
  await peer(w, h, 2000);
  if (w === 1280) await peer(w, h, 200);
  for (const backend of ['webgpu', 'webgl2']) {
    for (const drops of [200, 2000, 10000]) {
      const r = await bench(`case=frame&backend=${backend}&w=${w}&h=${h}&drops=${drops}&frames=${frames}&warm=10`);
      result.frame.push(r);
      console.error(`frame ${backend} ${w}x${h} ${r.droplets} droplets: median ${r.medianMs.toFixed(1)} ms`);
    }
  }
}
// 3b. The camera and the glass beyond the paper, 1280×720, 2,000 droplets.
// Rain falling over 10,000 droplets: caps change every frame, so the caps
// pass draws again where they did (the rows above have still droplets).
const looks = [['lens on the glass (0.4 cm)', 'aperture=0.4&focus=50', 2000], ['lens on the street (0.8 cm, 15 m)', 'aperture=0.8&focus=1500', 2000],
  ['fog (20 s at humidity 1), lens on the glass', 'aperture=0.4&focus=50&humidity=1', 2000],
  ['rain falling (1,500 drops/s/m²)', 'rainRate=1500', 10000]];
result.looks = [];
for (const backend of ['webgpu', 'webgl2']) {
  for (const [name, query, drops] of looks) {
    const r = await bench(`case=frame&backend=${backend}&w=1280&h=720&drops=${drops}&frames=${frames}&warm=10&${query}`);
    result.looks.push({ name, ...r });
    console.error(`frame ${backend} 1280x720 ${name}: median ${r.medianMs.toFixed(1)} ms`);
  }
}
result.switches = await switches();
result.cpu = await cpuRows();
result.soak = await soakFrames();
await browser.close();

mkdirSync(dirname(outPath), { recursive: true });
writeFileSync(outPath, JSON.stringify(result, null, 2));

const f = (x, d = 2) => (typeof x === 'number' ? x.toFixed(d) : String(x));
const verdict = (ok) => (ok ? 'pass' : 'falls short');
console.log('\n## wasm simulation step (headless Chromium)\n');
console.log('| case | lattice | median ms | p95 ms | running | wet points |\n|---|---|---|---|---|---|');
for (const r of result.sim) console.log(`| ${r.case} | ${r.n}² | ${f(r.medianMs, 3)} | ${f(r.p95Ms, 3)} | ${r.running} | ${r.wet} |`);
const heavy = result.sim[0];
const ratio = result.sim[3].medianMs / result.sim[1].medianMs;
console.log(`\nbudget: ≤ 1.5 ms/step in wasm at 1024² (≥ 1,000 running, ≥ 50,000 wet): ${f(heavy.medianMs, 3)} ms — ${verdict(heavy.medianMs <= 1.5 && heavy.running >= 1000 && heavy.wet >= 50000)}`);
console.log(`budget: 2048² within 1.3× of 512² for the same water (wasm): ${f(ratio)}× — ${verdict(ratio <= 1.3)}`);
console.log('\n## start-up (navigation to first frame, median of 5 cold loads) and download\n');
console.log('| backend | first frame ms | downloaded raw KB | gzip KB |\n|---|---|---|---|');
for (const b of ['webgpu', 'webgl2']) console.log(`| ${b} | ${f(result.startup[b].medianMs, 0)} | ${f(result.sizes[b].raw / 1024, 0)} | ${f(result.sizes[b].gzip / 1024, 0)} |`);
for (const b of ['webgpu', 'webgl2']) console.log(`first frame (${b}), medians of its parts, ms: ${Object.entries(result.startup[b].breakdown).map(([k, v]) => `${k.replace(/Ms$/, '')} ${f(v, 0)}`).join(', ')}`);
for (const b of ['webgpu', 'webgl2']) console.log(`budget: first frame within 1.0 s (${b}): ${f(result.startup[b].medianMs, 0)} ms — ${verdict(result.startup[b].medianMs <= 1000)}`);
// The suite's budgets (tests/e2e/budgets.mjs), and the goals beyond them.
for (const [b, goal] of [['webgpu', 250], ['webgl2', 900]]) {
  const kb = result.sizes[b].gzip / 1024;
  console.log(`budget: ${b} path ≤ ${DOWNLOAD_KB[b]} KB gzip: ${f(kb, 0)} KB — ${verdict(kb <= DOWNLOAD_KB[b])}; goal ≤ ${goal} KB — ${verdict(kb <= goal)}`);
}
console.log(`\n## frame time in the page (frame's work to GPU completion, ${frames} frames after 10 warm-up)\n`);
console.log('| backend | size | droplets | median ms | p95 ms | simulation ms | rendering ms | pixels traced |\n|---|---|---|---|---|---|---|---|');
for (const r of result.frame) console.log(`| ${r.backend} | ${r.w}×${r.h} | ${r.droplets} | ${f(r.medianMs, 1)} | ${f(r.p95Ms, 1)} | ${f(r.simMedianMs, 2)} | ${f(r.renderMedianMs, 1)} | ${f(100 * r.tracedShare, 0)}% |`);
console.log('\n## the main thread\'s part of a frame (the frame call alone, the GPU idle before it; 1280×720, median of 40)\n');
printCpu(result.cpu);
console.log(`\n## the lens, fog and mist (1280×720, 2,000 droplets), rain falling (10,000): against the rows above\n`);
console.log('| backend | case | droplets | median ms | p95 ms | rendering ms | caps drawn (last frame) | ×still pinhole |\n|---|---|---|---|---|---|---|---|');
for (const r of result.looks) {
  const pin = result.frame.find((f) => f.backend === r.backend && f.w === 1280 && Math.abs(f.droplets - r.droplets) < r.droplets * 0.2);
  console.log(`| ${r.backend} | ${r.name} | ${r.droplets} | ${f(r.medianMs, 1)} | ${f(r.p95Ms, 1)} | ${f(r.renderMedianMs, 1)} | ${r.capsDrawn} | ${pin ? f(r.medianMs / pin.medianMs) : '—'}× |`);
}
console.log(`\n## against the peer (raindrop-fx 1.0.8, WebGL2), same run, each size's runs together\n`);
console.log('| size | peer droplets | peer median ms | ours: backend, droplets | ours median ms | ours / peer |\n|---|---|---|---|---|---|');
const peerAt = (w, asked) => result.peer.find((p) => !p.error && p.w === w && p.asked === asked);
const oursAt = (backend, w, drops) => result.frame.find((r) => r.backend === backend && r.w === w && Math.abs(r.droplets - drops) < drops * 0.2);
for (const p of result.peer) {
  if (p.error) { console.log(`| ${p.w}×${p.h} | ${p.asked} asked | failed: ${p.error} | | | |`); continue; }
  for (const backend of ['webgl2', 'webgpu']) {
    for (const drops of p.asked === 2000 ? [2000, 10000] : [200]) {
      const o = oursAt(backend, p.w, drops);
      if (o) console.log(`| ${p.w}×${p.h} | ${p.droplets} | ${f(p.medianMs, 1)} | ${backend}, ${o.droplets} | ${f(o.medianMs, 1)} | ${f(o.medianMs / p.medianMs)}× |`);
    }
  }
}
// The budgets against the peer: it is asked for 2,000 droplets (it keeps what its
// own merging leaves).
const budget = (what, backend, w, drops, peerW, limit) => {
  const p = peerAt(peerW, 2000), o = oursAt(backend, w, drops);
  if (!p || !o) { console.log(`budget: ${what} (${backend}): not measured`); return; }
  const ratio = o.medianMs / p.medianMs;
  console.log(`budget: ${what} (${backend}): ${f(o.medianMs, 1)} / ${f(p.medianMs, 1)} ms = ${f(ratio)}× (≤ ${limit}×) — ${verdict(ratio <= limit)}`);
};
for (const backend of ['webgl2', 'webgpu']) {
  budget('1280×720, 2,000 droplets, at most 0.7× the peer with 2,000', backend, 1280, 2000, 1280, 0.7);
  budget('1280×720, 10,000 droplets, at most 1.0× the peer with 2,000', backend, 1280, 10000, 1280, 1.0);
  budget('1920×1080, 2,000 droplets, at most 1.0× the peer at 1920×1080', backend, 1920, 2000, 1920, 1.0);
}
for (const r of result.soak) {
  console.log(`budget: the frame after an hour of heavy rain within 2× + 2 ms of ten minutes in (${r.backend}): ${f(r.earlyMs, 1)} → ${f(r.lateMs, 1)} ms — ${verdict(r.lateMs <= 2 * r.earlyMs + 2)}`);
}
console.log('\n## the longest frame when a part is first switched on (1280×720, Fig. 12, 2,000 droplets)\n');
printSwitches(result.switches);
