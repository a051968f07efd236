// The controls panel of <rain-pane> (none, basic or full): built from the
// attribute, bound to the element's public API, and kept in step with
// params() and stats(). Mixed into RainPaneElement's prototype; `this` is
// the element.
import { FACES } from './pane-backgrounds.js';
import { num } from './checks.js';
import { PARAMS, VISITOR_SCENES } from './param-spec.js';

/** @type {typeof import('./plots.js') | null} */
let plotting = null;
/** plots.js, loaded when the plots are first opened. */
let loadingPlots = null;

const P = Object.fromEntries(PARAMS.map((p) => [p.name, p]));
// The panel's controls, from the parameter table (src/pane/param_table.rs).
const inPanel = (panel, type) => PARAMS.filter((p) => p.control?.panel === panel && (!type || type.includes(p.type)));
const unitOf = (p) => (p.unit === '°' || !p.unit ? '' : ` ${p.unit}`);
const decimals = (p) => (p.control.step < 1 ? Math.min(4, String(p.control.step).split('.')[1]?.length ?? 0) : 0);
// Controls shown only where they belong: the wind and the wipers on the
// windshield (or wherever they were set).
const WRAP = { windSpeed: 'data-wind', wiper: 'data-windshield' };
const slider = (p) => `<label ${WRAP[p.name] ?? ''}><span>${p.control.label} <output data-o="${p.name}"></output>${unitOf(p)}</span><input data-k="${p.name}" type="range" min="${p.control.min}" max="${p.control.max}" step="${p.control.step}"></label>`;
// Backgrounds the visitor brings are chosen by bringing them, not here.
const select = (p) => `<label ${WRAP[p.name] ?? ''}>${p.control.label}<select data-k="${p.name}">${p.values.map(({ value, label }) => `<option value="${value}"${p.name === 'scene' && VISITOR_SCENES.includes(value) ? ' disabled' : ''}>${label}</option>`).join('')}</select></label>`;
const advanced = (p) => (p.type === 'numbers'
  ? `<label class="inline">${p.control.label} ${[0, 1, 2].map((n) => `<input data-w1="${n}" type="number" min="${p.control.min}" max="${p.control.max}" step="${p.control.step}">`).join('')}</label>`
  : `<label class="inline" style="justify-content:space-between"><span>${p.control.label}</span><input data-k="${p.name}" type="number" min="${p.control.min}" max="${p.control.max}" step="${p.control.step}"></label>`);

// The focus control: 0 on the glass to 100 at 20 m, evenly in log distance.
const FAR_FOCUS_CM = 2000;
const focusFromSlider = (glass, v) => glass * (FAR_FOCUS_CM / glass) ** (v / 100);
const sliderFromFocus = (focus, glass) => Math.round(100 * Math.log(Math.max(focus, glass) / glass) / Math.log(FAR_FOCUS_CM / glass));

/** @typedef {import('./pane-parts.js').Pane} Pane */

export const controlMethods = /** @satisfies {ThisType<Pane>} */ ({
  _buildControls() {
    const mode = this.getAttribute('controls') || 'none';
    const panel = this._panel;
    panel.hidden = mode === 'none';
    panel.className = `panel ${mode}`;
    if (mode === 'none') { panel.innerHTML = ''; return; }
    const full = mode === 'full';
    panel.innerHTML = `
      ${full ? `<button data-a="collapse" type="button" aria-expanded="true" style="justify-self:end">Hide controls</button>` : ''}
      ${full ? select(P.preset) : ''}
      ${inPanel('basic', ['number']).map(slider).join('')}
      ${full ? inPanel('full', ['number']).map(slider).join('') : ''}
      ${full ? `<label><span>Focus <output data-o="focusTo"></output></span><input data-f="focus" type="range" min="0" max="100" step="1" aria-label="Focus, from the glass to the street"></label>` : ''}
      ${full ? inPanel('full', ['mode']).filter((p) => p.name !== 'preset').map(select).join('') : ''}
      <div class="row"><button data-a="pause" type="button"></button><button data-a="sound" type="button" aria-pressed="false" title="The rain's own sound, made from the simulation">Sound</button>${full ? `<button data-a="step" type="button">Step</button>
        <label class="inline">seed <input data-k="seed" type="number" min="0" step="1" value="1"></label><button data-a="reset" type="button">Reset</button>
        <button data-a="picture" type="button" title="A PNG of the view at twice the canvas's size (up to 4096 pixels)">Save picture</button>
        <button data-a="clip" type="button" title="Ten seconds from now, rendered frame by frame (WebM)">Record 10 s</button>
        <progress data-o="clip" max="1" value="0" hidden aria-label="Recording"></progress>
        <button data-a="link" type="button" title="A link that replays this run, the same rain frame for frame">Copy link</button>
        <input data-o="link" type="text" readonly hidden aria-label="A link that replays this run" style="width:100%">` : ''}</div>
      ${full ? `
      <details><summary>Your cubemap photos</summary>
        <p style="margin:4px 0;font-size:12px;color:#9aa7b4">Drop one photo or a 360° panorama (2:1) on the pane, or six cube faces named px/nx/py/ny/pz/nz, posx…, right/left/top/bottom/front/back. Or one face at a time:</p>
        <input data-a="files" type="file" accept="image/png,image/jpeg,image/webp" multiple aria-label="Six cubemap photos">
        <div class="faces">${FACES.map((f) => `<label class="inline" style="grid-column:1">${f}</label><span style="grid-column:2" class="row"><input data-face="${f}" type="file" accept="image/png,image/jpeg,image/webp" aria-label="${f} face" style="width:100%"><span data-fs="${f}"></span></span>`).join('')}</div>
        <div data-fs="other" style="font-size:12px"></div>
        <div class="row" style="font-size:12px">A video behind the glass: <input data-a="video" type="file" accept="video/*" aria-label="A video file"><button data-a="webcam" type="button">Webcam</button></div>
      </details>
      <details><summary>Advanced: Table 1 parameters</summary>
        <div style="display:grid;gap:4px">${inPanel('advanced').map(advanced).join('')}</div>
      </details>
      <details data-plots><summary>Live plots: the ledger, the masses, eq. 1–3</summary><div class="plots"></div></details>
      <dl class="stats"></dl>` : ''}`;
    /** @type {NodeListOf<HTMLInputElement | HTMLSelectElement>} */ (panel.querySelectorAll('[data-k]')).forEach((el) => {
      const k = el.dataset.k;
      const ev = el.tagName === 'SELECT' || el.type === 'number' ? 'change' : 'input';
      el.addEventListener(ev, () => {
        try {
          if (k === 'seed') return;
          const v = P[k]?.type === 'mode' ? el.value : num(k, el.value);
          this._setParams({ [k]: v }, 'panel');
        } catch (e) { this._error(e); this._syncControls(); }
      });
    });
    panel.querySelector('[data-f=focus]')?.addEventListener('input', (e) => {
      try { this._setParams({ focus: focusFromSlider(this.app.stats().glassDistance, num('focus', /** @type {HTMLInputElement} */ (e.target).value)) }, 'panel'); } catch (err) { this._error(err); this._syncControls(); }
    });
    panel.querySelectorAll('[data-w1]').forEach((el) => el.addEventListener('change', () => {
      try {
        const w1 = [.../** @type {NodeListOf<HTMLInputElement>} */ (panel.querySelectorAll('[data-w1]'))].map((x) => num('w1', x.value));
        this._setParams({ w1 }, 'panel');
      } catch (e) { this._error(e); this._syncControls(); }
    }));
    panel.querySelector('[data-a=pause]')?.addEventListener('click', () => (this._paused ? this.play() : this.pause()));
    panel.querySelector('[data-a=sound]')?.addEventListener('click', () => this._toggleSound());
    // On a phone-sized pane the full panel starts folded, out of the picture.
    if (full && this.clientWidth > 0 && this.clientWidth <= 520) {
      panel.classList.add('collapsed');
      const b = /** @type {HTMLButtonElement} */ (panel.querySelector('[data-a=collapse]'));
      b.textContent = 'Show controls';
      b.setAttribute('aria-expanded', 'false');
    }
    panel.querySelector('[data-a=collapse]')?.addEventListener('click', (e) => {
      const collapsed = panel.classList.toggle('collapsed');
      const b = /** @type {HTMLButtonElement} */ (e.target);
      b.textContent = collapsed ? 'Show controls' : 'Hide controls';
      b.setAttribute('aria-expanded', String(!collapsed));
    });
    panel.querySelector('[data-a=step]')?.addEventListener('click', () => { this.pause(); this.step(1); });
    panel.querySelector('[data-a=reset]')?.addEventListener('click', () => {
      try { this.reset(num('seed', /** @type {HTMLInputElement} */ (panel.querySelector('[data-k=seed]')).value)); } catch (e) { this._error(e); }
    });
    /** The files an <input type=file> holds. */
    const files = (/** @type {Event} */ e) => /** @type {HTMLInputElement} */ (e.target).files;
    panel.querySelector('[data-a=files]')?.addEventListener('change', (e) => this.loadFaces(files(e)));
    panel.querySelector('[data-a=video]')?.addEventListener('change', (e) => files(e)[0] && this.setBackground(files(e)[0]));
    // Asked only now, on the visitor's click.
    panel.querySelector('[data-a=webcam]')?.addEventListener('click', () => this.setBackground('webcam'));
    panel.querySelector('[data-a=picture]')?.addEventListener('click', () => this._savePicture());
    panel.querySelector('[data-a=link]')?.addEventListener('click', () => this._copyLink(panel.querySelector('input[data-o=link]')));
    panel.querySelector('[data-a=clip]')?.addEventListener('click', (e) => this._saveClip(e.target, /** @type {HTMLProgressElement} */ (panel.querySelector('progress[data-o=clip]'))));
    /** @type {NodeListOf<HTMLInputElement>} */ (panel.querySelectorAll('[data-face]')).forEach((el) => el.addEventListener('change', () => {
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
      // The input the visitor is using is left as it is.
      if (el && this.shadowRoot.activeElement !== el && el.type !== 'file') el.value = v;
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
    // Wipers belong to the windshields (Fig. 12, the car), or wherever they were set.
    const windshield = p.preset === 'fig12' || p.preset === 'car';
    const wipers = q('[data-windshield]');
    if (wipers) wipers.hidden = !windshield && p.wiper === 'off';
    // The car's speed, likewise: on a windshield or a bus, or wherever wind was set.
    const wind = q('[data-wind]');
    if (wind) wind.hidden = !windshield && p.preset !== 'bus' && p.windSpeed === 0;
    for (const o of /** @type {NodeListOf<HTMLOutputElement>} */ (this._panel.querySelectorAll('output[data-o]'))) {
      const spec = P[o.dataset.o];
      if (spec?.control && typeof p[spec.name] === 'number') o.textContent = `${p[spec.name].toFixed(decimals(spec))}${spec.unit === '°' ? '°' : ''}`;
    }
    const pause = q('[data-a=pause]');
    if (pause) pause.textContent = this._paused ? 'Play' : 'Pause';
    // A toggle button: screen readers say "Sound, pressed" or "not pressed".
    const sound = q('[data-a=sound]');
    if (sound) sound.setAttribute('aria-pressed', String(this.getAttribute('sound') === 'on'));
  },

  _renderStats() {
    const plots = /** @type {HTMLDetailsElement | null} */ (this._panel.querySelector('[data-plots]'));
    if (plots?.open && this.app) {
      if (plotting) {
        this._ledger ||= new plotting.Ledger();
        plots.querySelector('.plots').innerHTML = plotting.allPlots(this.app.plotData(), this._ledger).join('');
      } else {
        loadingPlots ||= import('./plots.js').then((m) => { plotting = m; this._renderStats(); });
      }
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
    const scene = /** @type {HTMLSelectElement | null} */ (this._panel.querySelector('[data-k=scene]'));
    if (scene && this.app) scene.value = this.app.stats().scene;
  },
});
