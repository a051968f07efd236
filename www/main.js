// The demo page: the simulation (wasm) behind an opaque handle, JavaScript
// owning the animation loop (init / onResize / animate).
import init, { RainSim } from './pkg/rainpane.js';

const $ = (id) => document.getElementById(id);
const params = { preset: 'rain', angle: 90, rain: 400, view: 'mass', seed: 1, paused: false };

let sim = null;
let ctx = null;
let image = null;
let last = performance.now();
let frameMs = 0;
let fps = 0;

function showError(e) {
  const m = $('message');
  m.textContent = String(e && e.message ? e.message : e);
  m.hidden = false;
  clearTimeout(showError.timer);
  showError.timer = setTimeout(() => { m.hidden = true; }, 5000);
}

function fromUrl() {
  const q = new URLSearchParams(location.search);
  if (q.has('preset')) params.preset = q.get('preset');
  for (const k of ['angle', 'rain', 'seed']) if (q.has(k)) params[k] = Number(q.get(k));
  if (q.get('view') === 'affinity') params.view = 'affinity';
}

function toUrl() {
  const q = new URLSearchParams({ preset: params.preset, angle: params.angle, rain: params.rain, seed: params.seed, view: params.view });
  history.replaceState(null, '', '?' + q);
}

function makeSim() {
  const next = new RainSim(params.preset, params.seed);
  // A preset brings its own angle and rain; keep the page's sliders in step.
  params.angle = next.angle();
  params.rain = next.rainRate();
  if (sim) sim.free();
  sim = next;
  const c = $('pane');
  c.width = sim.width();
  c.height = sim.height();
  c.style.aspectRatio = `${sim.width()} / ${sim.height()}`;
  ctx = c.getContext('2d');
  image = ctx.createImageData(sim.width(), sim.height());
  syncControls();
}

function syncControls() {
  $('preset').value = params.preset;
  $('angle').value = params.angle;
  $('angle-out').textContent = `${params.angle}°`;
  $('rain').value = params.rain;
  $('rain-out').textContent = String(params.rain);
  $('view').value = params.view;
  $('seed').value = params.seed;
  $('pause').textContent = params.paused ? 'Play' : 'Pause';
  toUrl();
}

function draw() {
  image.data.set(sim.pixels(params.view === 'affinity'));
  ctx.putImageData(image, 0, 0);
}

function stats() {
  const s = sim.stats();
  const rows = [
    ['simulated', `${s.time.toFixed(1)} s`],
    ['running', s.running],
    ['wet points', s.wetPoints],
    ['on pane', `${s.totalMass.toFixed(2)} g`],
    ['fed', `${s.fedMass.toFixed(2)} g`],
    ['drained', `${s.drainedMass.toFixed(2)} g`],
    ['evaporated', `${s.evaporatedMass.toFixed(2)} g`],
    ['frame', `${frameMs.toFixed(2)} ms`],
    ['fps', fps.toFixed(0)],
  ];
  $('stats').innerHTML = rows.map(([k, v]) => `<dt>${k}</dt><dd>${v}</dd>`).join('');
}

function animate(now) {
  const dt = Math.min((now - last) / 1000, 0.1);
  last = now;
  fps = fps * 0.9 + (dt > 0 ? 0.1 / dt : 0);
  const t0 = performance.now();
  try {
    if (!params.paused) sim.step(dt);
    draw();
  } catch (e) {
    showError(e);
  }
  frameMs = frameMs * 0.9 + (performance.now() - t0) * 0.1;
  if ((animate.n = (animate.n || 0) + 1) % 10 === 0) stats();
  requestAnimationFrame(animate);
}

function bind() {
  for (const p of RainSim.presets()) {
    const o = document.createElement('option');
    o.value = p.name;
    o.textContent = p.title;
    $('preset').append(o);
  }
  $('preset').addEventListener('change', (e) => { params.preset = e.target.value; guarded(makeSim); });
  $('angle').addEventListener('input', (e) => guarded(() => {
    sim.setAngle(Number(e.target.value));
    params.angle = sim.angle();
    syncControls();
  }));
  $('rain').addEventListener('input', (e) => guarded(() => {
    sim.setRainRate(Number(e.target.value));
    params.rain = sim.rainRate();
    syncControls();
  }));
  $('view').addEventListener('change', (e) => { params.view = e.target.value; syncControls(); draw(); });
  $('pause').addEventListener('click', () => { params.paused = !params.paused; syncControls(); });
  $('step').addEventListener('click', () => guarded(() => { params.paused = true; sim.step(1 / 60); syncControls(); draw(); stats(); }));
  $('reset').addEventListener('click', () => guarded(() => {
    params.seed = Number($('seed').value);
    sim.reset(params.seed);
    syncControls();
  }));
  $('pane').addEventListener('pointerdown', (e) => guarded(() => {
    const r = e.currentTarget.getBoundingClientRect();
    const i = Math.floor((e.clientX - r.left) / r.width * sim.width());
    const j = Math.floor((e.clientY - r.top) / r.height * sim.height());
    sim.addDroplet(Math.min(Math.max(i, 0), sim.width() - 1), Math.min(Math.max(j, 0), sim.height() - 1), 0.3);
  }));
}

function guarded(f) {
  try { f(); } catch (e) { showError(e); }
}

async function main() {
  try {
    await init();
  } catch (e) {
    showError(`Could not load the WebAssembly module: ${e}`);
    return;
  }
  // Read the URL before makeSim rewrites it.
  const q = new URLSearchParams(location.search);
  fromUrl();
  const wanted = { angle: params.angle, rain: params.rain };
  bind();
  try {
    makeSim();
  } catch (e) {
    showError(e);
    params.preset = 'rain';
    params.seed = 1;
    makeSim();
  }
  // URL values override the preset's, when they are valid.
  if (q.has('angle')) guarded(() => { sim.setAngle(wanted.angle); params.angle = sim.angle(); });
  if (q.has('rain')) guarded(() => { sim.setRainRate(wanted.rain); params.rain = sim.rainRate(); });
  syncControls();
  stats();
  window.rainpane = { sim: () => sim, params };
  requestAnimationFrame((t) => { last = t; animate(t); });
}

main();
