// The controls panel of <rain-pane> (none, basic or full): built from the
// attribute, bound to the element's public API, and kept in step with
// params() and stats(). Mixed into RainPaneElement's prototype; `this` is
// the element.
import { FACES, num } from './pane-backgrounds.js';
import { Ledger, allPlots } from './plots.js';

const PRESETS = [
  ['rain', 'Rainy window (Table 1 with rain)'],
  ['fig8', 'Fig. 8 — droplets of increasing mass'],
  ['fig9', 'Fig. 9 — ten sources fed every second'],
  ['fig10', 'Fig. 10 — random water in advance'],
  ['fig11', 'Fig. 11 — windowpane, 90°, Table 1'],
  ['fig12', 'Fig. 12 — windshield, 35°, rain'],
];
// The advanced panel: every Table 1 parameter, [key, label, min, max, step].
const ADVANCED = [
  ['mcs', 'm<sub>c</sub><sup>s</sup>(90°) g', 0.01, 2, 0.01],
  ['mcd', 'm<sub>c</sub><sup>d</sup>(90°) g', 0.01, 2, 0.01],
  ['mMin', 'm<sub>min</sub> g', 0.0001, 0.05, 0.0001],
  ['mMax', 'm<sub>max</sub> g', 0.01, 1, 0.01],
  ['w2', 'w<sub>2</sub>', 0.01, 1, 0.01],
  ['ad', 'a<sub>d</sub>(90°) cm/s²', 0, 50, 0.5],
  ['adPrime', "a'<sub>d</sub> cm/s²", 0, 50, 0.5],
  ['aw', 'a<sub>w</sub>(90°) cm/s²', 0, 50, 0.5],
  ['theta', 'θ °', 5, 120, 1],
  ['thetaA', 'θ<sub>A</sub> °', 5, 120, 1],
  ['thetaR', 'θ<sub>R</sub> °', 5, 120, 1],
  ['affinityContrast', 'affinity contrast', 0, 1, 0.05],
];

// The focus control: 0 on the glass to 100 at 20 m, evenly in log distance.
const FAR_FOCUS_CM = 2000;
const focusFromSlider = (glass, v) => glass * (FAR_FOCUS_CM / glass) ** (v / 100);
const sliderFromFocus = (focus, glass) => Math.round(100 * Math.log(Math.max(focus, glass) / glass) / Math.log(FAR_FOCUS_CM / glass));

export const controlMethods = {
  _buildControls() {
    const mode = this.getAttribute('controls') || 'none';
    const panel = this._panel;
    panel.hidden = mode === 'none';
    panel.className = `panel ${mode}`;
    if (mode === 'none') { panel.innerHTML = ''; return; }
    const full = mode === 'full';
    panel.innerHTML = `
      ${full ? `<button data-a="collapse" type="button" aria-expanded="true" style="justify-self:end">Hide controls</button>` : ''}
      ${full ? `<label>Preset (the paper's figures)<select data-k="preset">${PRESETS.map(([v, t]) => `<option value="${v}">${t}</option>`).join('')}</select></label>` : ''}
      <label><span>Pane angle φ <output data-o="angle"></output></span><input data-k="angle" type="range" min="0" max="90" step="1"></label>
      <label><span>Rain <output data-o="rainRate"></output> drops/s/m²</span><input data-k="rainRate" type="range" min="0" max="5000" step="50"></label>
      <label data-wind><span>Speed <output data-o="windSpeed"></output> km/h (air up the glass)</span><input data-k="windSpeed" type="range" min="0" max="130" step="5"></label>
      ${full ? `<label><span>Pane turned in its plane <output data-o="roll"></output></span><input data-k="roll" type="range" min="-180" max="180" step="5"></label>` : ''}
      ${full ? `
      <label><span>Focus <output data-o="focusTo"></output></span><input data-f="focus" type="range" min="0" max="100" step="1" aria-label="Focus, from the glass to the street"></label>
      <label><span>Aperture <output data-o="aperture"></output> cm</span><input data-k="aperture" type="range" min="0" max="3" step="0.05"></label>
      <label><span>Humidity inside <output data-o="humidity"></output> (drag to wipe)</span><input data-k="humidity" type="range" min="0" max="1" step="0.05"></label>
      <label><span>Mist <output data-o="mist"></output></span><input data-k="mist" type="range" min="0" max="1" step="0.05"></label>` : ''}
      ${full ? `
      <label>Background<select data-k="scene"><option value="day">street, day</option><option value="night">street, night</option><option value="test">test pattern (faces)</option><option value="photos" disabled>your photos</option><option value="panorama" disabled>your panorama</option><option value="photo" disabled>your photo</option><option value="video" disabled>a video or live source</option></select></label>
      <label>View<select data-k="view"><option value="rendered">rendered (§3)</option><option value="mass">mass mᵢⱼ (Figs. 8–10)</option><option value="affinity">affinity fᵢⱼ</option></select></label>
      <label>Rays<select data-k="rule"><option value="paper">paper: one direction</option><option value="blend">Fresnel blend</option></select></label>
      <label data-windshield>Wipers<select data-k="wiper"><option value="off">off</option><option value="intermittent">intermittent</option><option value="low">low (45 a minute)</option><option value="high">high (65 a minute)</option></select></label>` : ''}
      <div class="row"><button data-a="pause" type="button"></button>${full ? `<button data-a="step" type="button">Step</button>
        <label class="inline">seed <input data-k="seed" type="number" min="0" step="1" value="1"></label><button data-a="reset" type="button">Reset</button>` : ''}</div>
      ${full ? `
      <details><summary>Your cubemap photos</summary>
        <p style="margin:4px 0;font-size:12px;color:#9aa7b4">Drop one photo or a 360° panorama (2:1) on the pane, or six cube faces named px/nx/py/ny/pz/nz, posx…, right/left/top/bottom/front/back. Or one face at a time:</p>
        <input data-a="files" type="file" accept="image/png,image/jpeg,image/webp" multiple aria-label="Six cubemap photos">
        <div class="faces">${FACES.map((f) => `<label class="inline" style="grid-column:1">${f}</label><span style="grid-column:2" class="row"><input data-face="${f}" type="file" accept="image/png,image/jpeg,image/webp" aria-label="${f} face" style="width:100%"><span data-fs="${f}"></span></span>`).join('')}</div>
        <div data-fs="other" style="font-size:12px"></div>
        <div class="row" style="font-size:12px">A video behind the glass: <input data-a="video" type="file" accept="video/*" aria-label="A video file"><button data-a="webcam" type="button">Webcam</button></div>
      </details>
      <details><summary>Advanced: Table 1 parameters</summary>
        <div style="display:grid;gap:4px">${ADVANCED.map(([k, l, mn, mx, st]) => `<label class="inline" style="justify-content:space-between"><span>${l}</span><input data-k="${k}" type="number" min="${mn}" max="${mx}" step="${st}"></label>`).join('')}
        <label class="inline">w<sub>1</sub>(90°, k) <input data-w1="0" type="number" min="0.01" max="1" step="0.05"><input data-w1="1" type="number" min="0.01" max="1" step="0.05"><input data-w1="2" type="number" min="0.01" max="1" step="0.05"></label></div>
      </details>
      <details data-plots><summary>Live plots: the ledger, the masses, eq. 1–3</summary><div class="plots"></div></details>
      <dl class="stats"></dl>` : ''}`;
    panel.querySelectorAll('[data-k]').forEach((el) => {
      const k = el.dataset.k;
      const ev = el.tagName === 'SELECT' || el.type === 'number' ? 'change' : 'input';
      el.addEventListener(ev, () => {
        try {
          if (k === 'preset') this.setPreset(el.value, this.app.stats().seed);
          else if (k === 'seed') {}
          else if (['scene', 'view', 'rule', 'wiper'].includes(k)) this.setParams({ [k]: el.value });
          else this.setParams({ [k]: num(k, el.value) });
        } catch (e) { this._error(e); this._syncControls(); }
      });
    });
    panel.querySelector('[data-f=focus]')?.addEventListener('input', (e) => {
      try { this.setParams({ focus: focusFromSlider(this.app.stats().glassDistance, num('focus', e.target.value)) }); } catch (err) { this._error(err); this._syncControls(); }
    });
    panel.querySelectorAll('[data-w1]').forEach((el) => el.addEventListener('change', () => {
      try {
        const w1 = [...panel.querySelectorAll('[data-w1]')].map((x) => num('w1', x.value));
        this.setParams({ w1 });
      } catch (e) { this._error(e); this._syncControls(); }
    }));
    panel.querySelector('[data-a=pause]')?.addEventListener('click', () => (this._paused ? this.play() : this.pause()));
    // On a phone-sized pane the full panel starts folded, out of the picture.
    if (full && this.clientWidth > 0 && this.clientWidth <= 520) {
      panel.classList.add('collapsed');
      const b = panel.querySelector('[data-a=collapse]');
      b.textContent = 'Show controls';
      b.setAttribute('aria-expanded', 'false');
    }
    panel.querySelector('[data-a=collapse]')?.addEventListener('click', (e) => {
      const collapsed = panel.classList.toggle('collapsed');
      e.target.textContent = collapsed ? 'Show controls' : 'Hide controls';
      e.target.setAttribute('aria-expanded', String(!collapsed));
    });
    panel.querySelector('[data-a=step]')?.addEventListener('click', () => { this.pause(); this.step(1); });
    panel.querySelector('[data-a=reset]')?.addEventListener('click', () => {
      try { this.reset(num('seed', panel.querySelector('[data-k=seed]').value)); } catch (e) { this._error(e); }
    });
    panel.querySelector('[data-a=files]')?.addEventListener('change', (e) => this.loadFaces(e.target.files));
    panel.querySelector('[data-a=video]')?.addEventListener('change', (e) => e.target.files[0] && this.setBackground(e.target.files[0]));
    // Asked only now, on the visitor's click.
    panel.querySelector('[data-a=webcam]')?.addEventListener('click', () => this.setBackground('webcam'));
    panel.querySelectorAll('[data-face]').forEach((el) => el.addEventListener('change', () => {
      if (el.files[0]) this.loadFaces({ [el.dataset.face]: el.files[0] });
    }));
    if (full) {
      this.addEventListener('dragover', (e) => { e.preventDefault(); this._stage.classList.add('drop'); });
      this.addEventListener('dragleave', () => this._stage.classList.remove('drop'));
      this.addEventListener('drop', (e) => {
        e.preventDefault();
        this._stage.classList.remove('drop');
        if (e.dataTransfer?.files?.length) this.loadFaces(e.dataTransfer.files);
      });
    }
    this._syncControls();
  },

  _syncControls() {
    if (!this.app || this._panel.hidden) return;
    const p = this.app.params();
    const s = this.app.stats();
    const q = (sel) => this._panel.querySelector(sel);
    for (const [k, v] of Object.entries(p)) {
      const el = q(`[data-k="${k}"]`);
      if (el && document.activeElement !== this && el.type !== 'file') el.value = v;
    }
    p.w1?.forEach((v, n) => { const el = q(`[data-w1="${n}"]`); if (el) el.value = v; });
    const focus = q('[data-f=focus]');
    if (focus) focus.value = sliderFromFocus(p.focus, s.glassDistance);
    const focusTo = q('[data-o=focusTo]');
    if (focusTo) focusTo.textContent = p.focus <= s.glassDistance * 1.05 ? 'on the glass' : `${(p.focus / 100).toFixed(1)} m`;
    const seed = q('[data-k=seed]');
    if (seed) seed.value = s.seed;
    const scene = q('[data-k=scene]');
    if (scene) scene.value = s.scene;
    // Wipers belong to the windshield (Fig. 12), or wherever they were set.
    const wipers = q('[data-windshield]');
    if (wipers) wipers.hidden = p.preset !== 'fig12' && p.wiper === 'off';
    // The car's speed, likewise: on the windshield, or wherever wind was set.
    const wind = q('[data-wind]');
    if (wind) wind.hidden = p.preset !== 'fig12' && p.windSpeed === 0;
    q('[data-o=windSpeed]') && (q('[data-o=windSpeed]').textContent = `${Math.round(p.windSpeed)}`);
    q('[data-o=roll]') && (q('[data-o=roll]').textContent = `${Math.round(p.roll)}°`);
    q('[data-o=angle]') && (q('[data-o=angle]').textContent = `${Math.round(p.angle)}°`);
    q('[data-o=rainRate]') && (q('[data-o=rainRate]').textContent = `${Math.round(p.rainRate)}`);
    for (const k of ['aperture', 'humidity', 'mist']) { const o = q(`[data-o=${k}]`); if (o) o.textContent = p[k].toFixed(2); }
    const pause = q('[data-a=pause]');
    if (pause) pause.textContent = this._paused ? 'Play' : 'Pause';
  },

  _renderStats() {
    const plots = this._panel.querySelector('[data-plots]');
    if (plots?.open && this.app) {
      this._ledger ||= new Ledger();
      plots.querySelector('.plots').innerHTML = allPlots(this.app.plotData(), this._ledger).join('');
    }
    const dl = this._panel.querySelector('.stats');
    if (!dl || !this.app) return;
    const s = this.app.stats();
    const rows = [
      ['backend', s.backend], ['fps', s.fps.toFixed(0)], ['frame', `${s.frameMs.toFixed(2)} ms`], ['simulation', `${s.simMs.toFixed(2)} ms`],
      ['running', s.running], ['wet points', s.wetPoints], ['on the pane', `${s.totalMass.toFixed(2)} g`], ['simulated', `${s.time.toFixed(1)} s`],
      ['background', s.sceneReady ? s.scene : `${s.scene} (sharpening…)`],
    ];
    dl.innerHTML = rows.map(([k, v]) => `<dt>${k}</dt><dd>${v}</dd>`).join('');
  },

  _renderFaces() {
    for (const [key, st] of Object.entries(this._faceStatus)) {
      const el = this._panel.querySelector(`[data-fs="${FACES.includes(key) ? key : 'other'}"]`);
      if (!el) continue;
      el.className = st.pending ? '' : st.ok ? 'ok' : 'bad';
      el.textContent = st.pending ? 'decoding…' : st.ok ? `✓ ${st.kind ? `${st.kind} ` : ''}${st.width}×${st.height}` : `✗ ${st.file}: ${st.error}`;
    }
    const scene = this._panel.querySelector('[data-k=scene]');
    if (scene && this.app) scene.value = this.app.stats().scene;
  },
};
