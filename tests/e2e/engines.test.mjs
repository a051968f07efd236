// End-to-end on every engine: Chromium, Firefox ESR and WebKitGTK
// (engines.mjs drives them). What matters to a visitor runs on each — the
// page loads and animates on the backend feature detection picks;
// setParams and its refusals; a photo, a panorama, a page canvas and a
// video file behind the glass; the transparent layer, the lens, fog, wipers; the
// inspector; a picture, a clip and a replay; the element removed, re-added,
// moved and given back; a lost WebGL context; the lesson page; a page that
// forces WebGPU. Where an engine lacks what a feature uses, the feature
// works another way or refuses with a named reason, and the cell says which.
// The cells make docs/api.md's engine table (RAINPANE_BLESS=1 writes it
// there; every run writes engines.md among the artifacts).
import { describe, test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync, readFileSync } from 'node:fs';
import { ENGINES, EngineHung, launchEngine, stopDisplay } from './engines.mjs';
import { out } from './helpers.mjs';

const ONLY = process.env.RAINPANE_ENGINES ? process.env.RAINPANE_ENGINES.split(',') : ENGINES;
const SIZE = { width: 640, height: 400 };
const table = {};
const versions = {};

// In the page: a Blob (or the pane's picture) as { w, h, px }.
const decode = async (blob) => {
  const bmp = await createImageBitmap(blob);
  const c = document.createElement('canvas');
  c.width = bmp.width;
  c.height = bmp.height;
  const g = c.getContext('2d');
  g.drawImage(bmp, 0, 0);
  return { w: bmp.width, h: bmp.height, px: g.getImageData(0, 0, bmp.width, bmp.height).data };
};
const DECODE = String(decode);

// Where the engine itself dies (a crash of its web process takes the whole
// WebDriver session with it), named rather than run.
const KNOWN_CRASHES = {
  webkit: { clip: ['WebKitGTK 2.50.6 (Debian 12) crashes its web process in WebCodecs\' VideoEncoder (constructing one, or isConfigSupported, with any codec) on these machines',
    '✗ not run: the engine\'s web process crashes in WebCodecs\' VideoEncoder'] },
};
for (const [engine, crashes] of Object.entries(KNOWN_CRASHES)) for (const [name, [, cell]] of Object.entries(crashes)) (table[engine] ||= {})[name] = cell;

// Started and drawing; or stopped, with the pane's words for why.
const ready = () => {
  const pane = window.rainpane;
  const msg = pane?.shadowRoot?.querySelector('.msg');
  if (pane?._failed && msg && !msg.hidden) return { failed: msg.textContent };
  return pane?.ready && pane.stats().frames >= 3 ? { ok: true } : null;
};
async function started(page, what) {
  const r = await page.waitFor(ready, null, what);
  if (r.failed) throw new Error(`${what}: ${r.failed}`);
}
const steps = () => window.rainpane.stats().steps;

for (const engine of ONLY) describe(engine, () => {
  let browser = null;
  let page = null;
  const cells = (table[engine] ||= {});
  // An engine whose own process stops answering (EngineHung) is started
  // afresh, and the check runs once more there; the cell says so. Any other
  // failure, or a second hang, fails the check.
  const check = (name, f) => test(`${engine}: ${name}`, { skip: KNOWN_CRASHES[engine]?.[name]?.[0] }, async (t) => {
    assert.ok(browser, `${engine} did not start`);
    for (let attempt = 1; ; attempt++) {
      try {
        cells[name] = await f();
        if (attempt > 1) cells[name] += ` (after a restart: ${engine}'s process hung once)`;
        return;
      } catch (e) {
        if (e instanceof EngineHung && attempt === 1) {
          t.diagnostic(`${engine} hung in "${name}" (${e.message}); started afresh, the check runs again`);
          await Promise.race([browser.close().catch(() => {}), new Promise((r) => setTimeout(r, 30000))]);
          browser = null;
          await startEngine();
          continue;
        }
        cells[name] = `✗ ${String(e.message).split('\n')[0].slice(0, 80)}`;
        // What the page said on its console (a Rust panic's message among it).
        const said = e instanceof EngineHung ? [] : await page?.evaluate(() => window.__said ?? []).catch(() => []);
        if (said?.length) e.message += `\n  the page said: ${said.slice(-5).join('\n  ')}`;
        throw e;
      }
    }
  });
  const waitSteps = async (n) => {
    const s = await page.evaluate(steps);
    await page.waitFor((t) => window.rainpane.stats().steps >= t, s + n, `${n} more steps`);
  };

  /** The engine, and the page most checks share, started and drawing. */
  async function startEngine() {
    browser = await launchEngine(engine);
    versions[engine] = browser.version;
    page = await browser.open('embed.html?preset=fig12&seed=3&render-scale=full', SIZE);
    await page.evaluate(() => {
      // Kept for a failing check's message: the engines' drivers do not all pass the console on.
      window.__said = [];
      const keep = (what) => { window.__said.push(what); };
      const error = console.error.bind(console);
      console.error = (...a) => { keep(a.map(String).join(' ')); error(...a); };
      addEventListener('error', (e) => keep(String(e.message)));
      addEventListener('unhandledrejection', (e) => keep(String(e.reason)));
      return true;
    });
    await started(page, `${engine}: the pane started`);
  }
  before(startEngine);
  after(async () => {
    await browser?.close();
  });

  check('backend', async () => {
    await waitSteps(5);
    const r = await page.evaluate(async (src) => {
      const { px } = await eval(src)(await window.rainpane.toBlob({ width: 320, height: 200 }));
      let s = 0, s2 = 0;
      for (let k = 0; k < px.length; k += 4) { const y = (px[k] + px[k + 1] + px[k + 2]) / 3; s += y; s2 += y * y; }
      const n = px.length / 4;
      return { backend: window.rainpane.stats().backend, spread: Math.sqrt(s2 / n - (s / n) ** 2), webgpu: Boolean(navigator.gpu) };
    }, DECODE);
    await page.screenshot(`${out}/engine-${engine}.png`);
    assert.ok(r.spread > 8, `a picture, not a blank pane (spread ${r.spread})`);
    assert.ok(['webgpu', 'webgl2'].includes(r.backend));
    return r.backend;
  });

  check('setParams', async () => {
    const r = await page.evaluate(() => {
      const pane = window.rainpane;
      pane.setParams({ angle: 40, rainRate: 300 });
      let refused = null;
      try { pane.setParams({ angle: NaN, rainRate: 5 }); } catch (e) { refused = e.message; }
      const p = pane.params();
      return { angle: p.angle, rain: p.rainRate, refused };
    });
    assert.equal(r.angle, 40);
    assert.equal(r.rain, 300, 'all or nothing');
    assert.match(String(r.refused), /angle/);
    return '✓';
  });

  // Paused, nothing the picture shows changes: no frame draws, and the
  // canvas the engine composites keeps the last one (a screenshot before
  // and after drawing that frame afresh is the same).
  check('still pane', async () => {
    const frames = () => window.rainpane.stats().frames;
    await page.evaluate(() => { window.rainpane.pause(); });
    try { return await stillPane(frames); } finally { await page.evaluate(() => { window.rainpane.play(); }); }
  });
  const stillPane = async (frames) => {
    // The street behind is made a slice a frame until it is whole.
    await page.waitFor(() => window.rainpane.stats().sceneReady, null, 'the whole street');
    let f = await page.evaluate(frames);
    await page.waitFor((n) => window.rainpane.stats().frames >= n + 5, f, 'five paused frames');
    const drawn = await page.evaluate(() => window.rainpane.stats().framesDrawn);
    f = await page.evaluate(frames);
    await page.waitFor((n) => window.rainpane.stats().frames >= n + 20, f, 'twenty still frames');
    assert.equal(await page.evaluate(() => window.rainpane.stats().framesDrawn), drawn, 'no still frame drew');
    const [a, b] = [`${out}/engine-${engine}-kept.png`, `${out}/engine-${engine}-redrawn.png`];
    await page.screenshot(a);
    await page.evaluate(() => window.rainpane.redraw());
    await page.waitFor((n) => window.rainpane.stats().framesDrawn > n, drawn, 'the frame drawn again');
    f = await page.evaluate(frames);
    await page.waitFor((n) => window.rainpane.stats().frames >= n + 3, f, 'three more frames');
    await page.screenshot(b);
    assert.ok(readFileSync(a).equals(readFileSync(b)), 'the kept picture is the frame drawn again');
    return '✓';
  };

  // A picture made in the page, handed over as a File (as an <input type=file> gives it).
  const file = (w, h, type, name) => `(() => new Promise((resolve) => {
    const c = document.createElement('canvas'); c.width = ${w}; c.height = ${h};
    const g = c.getContext('2d');
    const grad = g.createLinearGradient(0, 0, ${w}, ${h}); grad.addColorStop(0, '#36c'); grad.addColorStop(1, '#fc3');
    g.fillStyle = grad; g.fillRect(0, 0, ${w}, ${h});
    for (let k = 0; k < 12; k++) { g.fillStyle = k % 2 ? '#fff' : '#222'; g.fillRect(k * ${w} / 12, ${h} / 3, ${w} / 24, ${h} / 3); }
    c.toBlob((b) => resolve(new File([b], '${name}', { type: '${type}' })), '${type}', 0.9);
  }))()`;

  for (const [name, method, w, h, type, scene] of [
    ['photo upload', 'loadPhoto', 640, 360, 'image/jpeg', 'photo'],
    ['panorama', 'loadPanorama', 1024, 512, 'image/png', 'panorama'],
  ]) {
    check(name, async () => {
      const r = await page.evaluate(async ({ src, method }) => {
        const f = await eval(src);
        const res = await window.rainpane[method](f);
        return { res, scene: window.rainpane.stats().scene };
      }, { src: file(w, h, type, `test.${type.split('/')[1]}`), method });
      assert.ok(r.res.ok, `${method}: ${r.res.error}`);
      assert.equal(r.scene, scene);
      return `✓ ${r.res.width}×${r.res.height}`;
    });
  }

  check('live canvas', async () => {
    // A page element as a live background (a canvas drawn each frame).
    const r = await page.evaluate(async () => {
      const c = document.createElement('canvas');
      c.id = 'live-bg';
      c.width = 320; c.height = 180;
      c.style.cssText = 'position:fixed;left:0;top:0;width:32px;height:18px;opacity:0.01';
      document.body.append(c);
      let k = 0;
      const draw = () => { const g = c.getContext('2d'); g.fillStyle = `hsl(${(k++ * 5) % 360} 70% 50%)`; g.fillRect(0, 0, 320, 180); requestAnimationFrame(draw); };
      draw();
      const res = await window.rainpane.setBackground(c);
      return { res, scene: window.rainpane.stats().scene };
    });
    assert.ok(r.res.ok, r.res.error);
    assert.equal(r.scene, 'video');
    await waitSteps(3);
    await page.evaluate(() => window.rainpane.setParams({ scene: 'day' }));
    return `✓ ${r.res.width}×${r.res.height}`;
  });

  check('video', async () => {
    // The suite's WebM fixture (fixtures/make-clip.mjs), handed over as a File.
    const clip = readFileSync(process.env.RAINPANE_CLIP || new URL('../../target/fixtures/clip.webm', import.meta.url)).toString('base64');
    const r = await page.evaluate(async (b64) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const res = await window.rainpane.setBackground(new File([bytes], 'clip.webm', { type: 'video/webm' }));
      const scene = window.rainpane.stats().scene;
      window.rainpane.setParams({ scene: 'day' });
      return { res, scene };
    }, clip);
    if (!r.res.ok) {
      // Where the engine cannot play WebM: refused in words, the pane as it was.
      assert.ok(engine === 'webkit' && r.res.error, `${engine}: ${JSON.stringify(r.res)}`);
      return `refused: ${r.res.error}`;
    }
    assert.equal(r.scene, 'video');
    return `✓ WebM ${r.res.width}×${r.res.height}`;
  });

  check('transparent layer', async () => {
    const r = await page.evaluate(async (src) => {
      const pane = window.rainpane;
      pane.setParams({ transparent: true });
      const { px } = await eval(src)(await pane.toBlob({ width: 320, height: 200 }));
      pane.setParams({ transparent: false });
      let clear = 0, solid = 0;
      for (let k = 3; k < px.length; k += 4) { if (px[k] === 0) clear++; else if (px[k] === 255) solid++; }
      return { clear, solid };
    }, DECODE);
    assert.ok(r.clear > 0 && r.solid > 0, `clear where dry, solid drops: ${JSON.stringify(r)}`);
    return '✓';
  });

  check('lens', async () => {
    await page.evaluate(() => window.rainpane.setParams({ aperture: 0.8 }));
    await waitSteps(3);
    const err = await page.evaluate(() => window.rainpane.stats().lastError ?? null);
    await page.evaluate(() => window.rainpane.setParams({ aperture: 0 }));
    assert.equal(err, null);
    return '✓';
  });

  check('fog', async () => {
    const r = await page.evaluate(() => {
      const pane = window.rainpane;
      pane.setParams({ humidity: 1 });
      pane.step(240);
      const c = pane.canvas;
      const on = pane.wipe(c.width / 2, c.height / 2);
      const s = pane.stats();
      pane.setParams({ humidity: 0 });
      return { on, fog: s.fogMass, wiped: s.fogWiped };
    });
    assert.ok(r.fog > 0 && r.on && r.wiped > 0, JSON.stringify(r));
    return '✓';
  });

  check('wipers', async () => {
    const p0 = await page.evaluate(() => { window.rainpane.setParams({ wiper: 'high' }); return window.rainpane.stats().wiperPhase; });
    await waitSteps(5);
    const p1 = await page.evaluate(() => window.rainpane.stats().wiperPhase);
    await page.evaluate(() => window.rainpane.setParams({ wiper: 'off' }));
    assert.notEqual(p1, p0);
    return '✓';
  });

  check('curved glass', async () => {
    // The car: a windshield curved both ways, the car's body round it.
    await page.evaluate(() => window.rainpane.setParams({ preset: 'car' }));
    await waitSteps(5);
    const r = await page.evaluate(async (src) => {
      const pane = window.rainpane;
      const { px, w, h } = await eval(src)(await pane.toBlob({ width: 320, height: 180 }));
      const mean = (x0, y0, x1, y1) => {
        let s = 0, n = 0;
        for (let y = Math.floor(y0 * h); y < y1 * h; y++) for (let x = Math.floor(x0 * w); x < x1 * w; x++) {
          const k = 4 * (y * w + x);
          s += (px[k] + px[k + 1] + px[k + 2]) / 3; n++;
        }
        return s / n;
      };
      const p = pane.params();
      const out = { curve: p.curve, corner: mean(0, 0, 0.15, 0.12), middle: mean(0.4, 0.35, 0.6, 0.55) };
      pane.setParams({ preset: 'fig12' });
      return out;
    }, DECODE);
    assert.equal(r.curve, 'windshield');
    assert.ok(r.middle > r.corner + 40, `the street through the glass (${r.middle}) over the car's trim (${r.corner})`);
    return '✓ car';
  });

  check('inspector', async () => {
    const ray = await page.evaluate(() => { const c = window.rainpane.canvas; const r = window.rainpane.inspectRay(c.width / 2, c.height / 2); return { hit: r.hitPane, events: r.events.length }; });
    assert.ok(ray.hit && ray.events > 0, JSON.stringify(ray));
    return '✓';
  });

  check('picture', async () => {
    const r = await page.evaluate(async (src) => { const d = await eval(src)(await window.rainpane.toBlob({ width: 1280, height: 720 })); return [d.w, d.h]; }, DECODE);
    assert.deepEqual(r, [1280, 720]);
    return '✓ PNG';
  });

  check('clip', async () => {
    const r = await page.evaluate(async () => {
      const pane = window.rainpane;
      let last = null;
      const on = (e) => { last = e.detail; };
      pane.addEventListener('record', on);
      try {
        const blob = await pane.record({ seconds: 0.5, fps: 10, width: 160, height: 120 });
        return { size: blob.size, type: blob.type, last, webcodecs: typeof VideoEncoder === 'function' };
      } catch (e) {
        return { refused: e.message, webcodecs: typeof VideoEncoder === 'function' };
      } finally {
        pane.removeEventListener('record', on);
      }
    });
    if (r.refused) {
      // Only a named refusal, where the engine has neither way to encode.
      assert.match(r.refused, /^record: this browser (has neither|cannot encode)/);
      return `refused: ${r.refused.replace(/^record: /, '')}`;
    }
    assert.ok(r.size > 0, 'a clip');
    assert.equal(r.last.realtime, !r.webcodecs, 'WebCodecs where the engine has it, MediaRecorder otherwise');
    return r.last.realtime ? `✓ MediaRecorder, real time (${r.last.codec})` : `✓ WebCodecs, ${r.last.codec}`;
  });

  check('sound', async () => {
    // A run's sound rendered offline: one impact a raindrop the replayed run fed.
    const r = await page.evaluate(async () => {
      const pane = window.rainpane;
      const kept = pane.params();
      const s = pane.stats();
      const area = (s.paneWidthCm / 100) * (s.paneHeightCm / 100);
      pane.setParams({ rainRate: 15 / area });
      pane.reset(3);
      pane.step(120);
      try {
        const out = await pane.renderSound(pane.actions());
        return { raindrops: out.raindrops, impacts: out.impacts.length, length: out.buffer.length, rate: out.buffer.sampleRate, seconds: out.seconds };
      } catch (e) {
        return { refused: String(e.message || e), offline: typeof OfflineAudioContext === 'function' };
      } finally {
        pane.setParams({ rainRate: kept.rainRate });
      }
    });
    if (r.refused) throw new Error(`renderSound: ${r.refused} (OfflineAudioContext: ${r.offline})`);
    assert.ok(r.raindrops > 5, `raindrops fell: ${r.raindrops}`);
    assert.equal(r.impacts, r.raindrops, 'one impact a raindrop');
    assert.ok(Math.abs(r.length / r.rate - (r.seconds + 0.5)) < 0.01, 'the run and the ring after it');
    return `✓ ${r.impacts} impacts, ${r.raindrops} raindrops`;
  });

  check('replay', async () => {
    const r = await page.evaluate(async () => {
      const pane = window.rainpane;
      const c = pane.canvas;
      pane.addDroplet(c.width / 2, c.height / 3, 0.3);
      pane.step(10);
      pane.pause();
      const log = pane.actions();
      const want = pane.stats();
      pane.play();
      pane.reset(11);
      await pane.replay(log);
      const got = pane.stats();
      pane.play();
      const k = ['steps', 'time', 'totalMass', 'fedMass', 'drainedMass', 'running', 'wetPoints'];
      return { want: k.map((x) => want[x]), got: k.map((x) => got[x]) };
    });
    assert.deepEqual(r.got, r.want);
    return '✓';
  });

  check('element life', async () => {
    const r = await page.evaluate(async () => {
      const pane = window.rainpane;
      // Each wait bounded well inside one script call, and what it saw kept.
      const until = async (f, ms = 60000) => { const t0 = performance.now(); while (!f() && performance.now() - t0 < ms) await new Promise((res) => setTimeout(res, 50)); return f(); };
      const seen = () => { const s = pane.stats(); return { steps: s.steps, frames: s.frames, gpuReleased: s.gpuReleased, visible: s.visible, connected: pane.isConnected }; };
      const s0 = pane.stats();
      // Removed and put back at once, then moved under another parent.
      pane.remove();
      document.body.append(pane);
      const box = document.createElement('div');
      document.body.append(box);
      box.append(pane);
      const moved = await until(() => pane.stats().steps > s0.steps + 3);
      // Away longer than releaseDelayMs: the GPU given back, the same water when it returns.
      pane.releaseDelayMs = 100;
      pane.remove();
      const released = await until(() => pane.stats().gpuReleased);
      const away = pane.stats();
      box.append(pane);
      const back = await until(() => !pane.stats().gpuReleased && pane.stats().steps > away.steps + 3);
      const f = pane.stats().frames;
      const drawn = await until(() => pane.stats().frames >= f + 2);
      const s2 = pane.stats();
      pane.releaseDelayMs = 3000;
      return { moved, released, back, drawn, kept: s2.fedMass >= away.fedMass && s2.time >= away.time, at: seen() };
    });
    assert.deepEqual({ ...r, at: undefined }, { moved: true, released: true, back: true, drawn: true, kept: true, at: undefined }, JSON.stringify(r));
    return '✓';
  });

  check('lost WebGL context', async () => {
    const p = await browser.open('embed.html?backend=webgl2&preset=fig9&render-scale=full', SIZE);
    try {
      await started(p, `${engine}: the WebGL2 pane started`);
      const before = await p.evaluate(() => { const s = window.rainpane.stats(); window.rainpane.canvas.getContext('webgl2').getExtension('WEBGL_lose_context').loseContext(); return s; });
      await p.waitFor((n) => window.rainpane.stats().recoveries > n && window.rainpane.stats().frames > 0, before.recoveries, 'the pane came back');
      const s = await p.evaluate(() => window.rainpane.stats());
      assert.ok(s.time >= before.time && s.fedMass >= before.fedMass, `water kept: ${before.time} → ${s.time} s`);
      return `✓ ${s.backend} again`;
    } finally {
      await p.close();
    }
  });

  check('lesson page', async () => {
    const p = await browser.open('examples/lesson.html', { width: 1000, height: 1600 });
    try {
      await p.waitFor(() => window.lesson?.ready === true, null, `${engine}: the lesson's four panes`, 480000);
      const r = await p.evaluate(() => ({ plots: document.querySelectorAll('svg polyline').length, backends: window.lesson.panes.map((q) => q.stats().backend) }));
      assert.ok(r.plots >= 4, `plots drawn: ${r.plots}`);
      return `✓ ${r.backends.length} panes`;
    } finally {
      await p.close();
    }
  });

  check('backend=webgpu', async () => {
    const p = await browser.open('embed.html?backend=webgpu&preset=fig8&render-scale=full', SIZE);
    try {
      const first = await p.waitFor(() => {
        const pane = window.rainpane;
        if (pane?.ready && pane.stats().frames > 0) return { ran: pane.stats().backend };
        const msg = pane?.shadowRoot?.querySelector('.msg');
        return msg && !msg.hidden && msg.querySelector('[data-a=auto-backend]') ? { said: msg.textContent } : null;
      }, null, `${engine}: WebGPU, or words saying there is none`);
      if (first.ran) {
        assert.equal(first.ran, 'webgpu');
        return '✓ webgpu';
      }
      assert.match(first.said, /WebGPU/);
      // The way back: the automatic choice starts the pane.
      await p.evaluate(() => window.rainpane.shadowRoot.querySelector('[data-a=auto-backend]').click());
      await started(p, `${engine}: started again on the automatic choice`);
      const b = await p.evaluate(() => window.rainpane.stats().backend);
      return `no WebGPU: said so, then ${b}`;
    } finally {
      await p.close();
    }
  });
});

const ROWS = ['backend', 'setParams', 'still pane', 'photo upload', 'panorama', 'live canvas', 'video', 'transparent layer', 'lens', 'fog', 'wipers', 'curved glass',
  'inspector', 'picture', 'clip', 'sound', 'replay', 'element life', 'lost WebGL context', 'lesson page', 'backend=webgpu'];

after(() => {
  stopDisplay();
  const cols = ONLY.filter((e) => versions[e]);
  if (!cols.length) return;
  const md = [`| | ${cols.map((e) => versions[e]).join(' | ')} |`, `|---|${cols.map(() => '---').join('|')}|`,
    ...ROWS.map((r) => `| ${r} | ${cols.map((e) => table[e][r] ?? '✗ not run').join(' | ')} |`)].join('\n');
  mkdirSync(out, { recursive: true });
  writeFileSync(`${out}/engines.md`, `${md}\n`);
  writeFileSync(`${out}/engines.json`, JSON.stringify({ versions, table }, null, 1));
  if (process.env.RAINPANE_BLESS === '1' && cols.length === ENGINES.length) {
    const readme = new URL('../../docs/api.md', import.meta.url);
    const text = readFileSync(readme, 'utf8');
    const [a, rest] = text.split('<!-- engines:begin -->');
    const [, b] = rest.split('<!-- engines:end -->');
    writeFileSync(readme, `${a}<!-- engines:begin -->\n${md}\n<!-- engines:end -->${b}`);
  }
});
