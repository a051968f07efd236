// Small live plots for teaching (SVG, no charting library): the mass ledger
// over time, the histogram of droplet masses, and the paper's functions at
// the current parameters — m'(m) of eq. 3, w1(φ, k) of eq. 2, m_c^s(φ) of
// eq. 1 — all from pane.plotData() (the simulation's own numbers).
//
// Readable at a glance: every axis has ticks with values and its unit, text
// is 12 px at least, and the legend is a row of swatches under the plot, so
// it never covers a curve or another label.

const W = 290, PH = 150, L = 52, R = 10, B = 34;
const FONT = 12;
const COLOURS = ['#7fb7e6', '#ffd75e', '#ff8a65', '#9fe0a8'];
/** Dashes by series, so that curves that coincide (w1 for k = −1 and +1) both show. */
const DASHES = ['', '', '6 3', '2 3'];
/** Text width estimate (px) at FONT, for laying out labels without overlap. */
const textWidth = (s) => 0.62 * FONT * String(s).length;
const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;');

function scale(lo, hi, a, b) { const k = (b - a) / ((hi - lo) || 1); return (v) => a + (v - lo) * k; }

/** About `n` round tick values covering lo..hi (1, 2 or 5 × a power of ten apart). */
export function ticks(lo, hi, n = 4) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / n;
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  return out;
}

/** Ticks of a log axis (exponents lo..hi): 1, 2 and 5 × a power of ten, thinned to five at most. */
function logTicks(lo, hi) {
  const at = (ms) => {
    const out = [];
    for (let k = Math.floor(lo); k <= Math.ceil(hi); k++) for (const m of ms) { const e = Math.log10(m) + k; if (e >= lo - 1e-9 && e <= hi + 1e-9) out.push(e); }
    return out;
  };
  return [at([1]), at([1, 5]), at([1, 2, 5])].reverse().find((t) => t.length <= 5 && t.length >= 2) || at([1, 2, 5]).slice(0, 5);
}

const fmt = (v) => {
  const a = Math.abs(v);
  if (a === 0) return '0';
  if (a >= 1000 || a < 0.01) return v.toExponential(0).replace('e+', 'e');
  return String(Number(v.toPrecision(3)));
};

/** The legend under the plot: swatches and names, wrapped to the width; its rows. */
function legend(names, y0) {
  const items = [];
  let x = L, y = y0;
  names.forEach((n, k) => {
    const w = 18 + textWidth(n) + 14;
    if (x + w > W - R && x > L) { x = L; y += FONT + 6; }
    items.push(`<line x1="${x}" y1="${y - 5}" x2="${x + 14}" y2="${y - 5}" stroke="${COLOURS[k % 4]}" stroke-width="2" stroke-dasharray="${DASHES[k % 4]}"/><text x="${x + 16}" y="${y}" fill="${COLOURS[k % 4]}" font-size="${FONT}">${esc(n)}</text>`);
    x += w;
  });
  return { svg: items.join(''), bottom: y + 6 };
}

/** Axes, ticks with values, the title and the axis labels (units) of a plot. */
/** The title in lines that fit the width. */
function titleLines(title) {
  const out = [''];
  for (const word of String(title).split(' ')) {
    const line = out[out.length - 1];
    if (line && textWidth(`${line} ${word}`) > W - 8) out.push(word);
    else out[out.length - 1] = line ? `${line} ${word}` : word;
  }
  return out;
}

function axes(title, xs, ys, xlab, ylab, { logY = false, xTicks = null } = {}) {
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  const [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  const heads = titleLines(title);
  // Below the title: the y axis's unit, then the plot.
  const T = 14 * heads.length + 30;
  const ph = PH + T - 22;
  const sx = scale(x0, x1, L, W - R);
  const sy = scale(y0, y1, ph - B, T);
  const parts = heads.map((line, k) => `<text x="4" y="${14 + 14 * k}" fill="#ddd" font-size="${FONT}">${esc(line)}</text>`);
  const PB = ph;
  parts.push(`<line x1="${L}" y1="${PB - B}" x2="${W - R}" y2="${PB - B}" stroke="#666"/><line x1="${L}" y1="${T}" x2="${L}" y2="${PB - B}" stroke="#666"/>`);
  let last = -Infinity;
  for (const v of xTicks || ticks(x0, x1, 5)) {
    const x = sx(v);
    const label = fmt(v);
    if (x - textWidth(label) / 2 < last + 4) continue;
    last = x + textWidth(label) / 2;
    parts.push(`<line x1="${x.toFixed(1)}" y1="${PB - B}" x2="${x.toFixed(1)}" y2="${PB - B + 4}" stroke="#666"/><text x="${x.toFixed(1)}" y="${PB - B + 16}" fill="#aaa" font-size="${FONT}" text-anchor="middle">${label}</text>`);
  }
  for (const v of logY ? logTicks(y0, y1) : ticks(y0, y1, 3)) {
    const y = sy(v);
    parts.push(`<line x1="${L - 4}" y1="${y.toFixed(1)}" x2="${L}" y2="${y.toFixed(1)}" stroke="#666"/><text x="${L - 6}" y="${(y + 4).toFixed(1)}" fill="#aaa" font-size="${FONT}" text-anchor="end">${logY ? fmt(10 ** v) : fmt(v)}</text>`);
  }
  if (xlab) parts.push(`<text x="${W - R}" y="${PB - 2}" fill="#aaa" font-size="${FONT}" text-anchor="end">${esc(xlab)}</text>`);
  if (ylab) parts.push(`<text x="4" y="${T - 12}" fill="#aaa" font-size="${FONT}">${esc(ylab)}</text>`);
  return { sx, sy, bottom: PB, svg: parts.join('') };
}

const svgOf = (title, h, body) => `<svg viewBox="0 0 ${W} ${h}" width="${W}" height="${h}" role="img" aria-label="${esc(title)}">${body}</svg>`;

/** Lines of `series` ([[y…]…]) over `xs`, with ticks, units and a legend under it. */
export function lines(title, xs, series, names, xlab = '', ylab = '', { logY = false } = {}) {
  const f = logY ? (v) => Math.log10(Math.max(v, 1e-9)) : (v) => v;
  const ys = series.flat().map(f);
  const a = axes(title, xs, logY ? ys : [...ys, 0], xlab, ylab, { logY });
  const paths = series.map((s, k) => `<polyline fill="none" stroke="${COLOURS[k % 4]}" stroke-width="1.5" stroke-dasharray="${DASHES[k % 4]}" points="${s.map((y, i) => `${a.sx(xs[i]).toFixed(1)},${a.sy(f(y)).toFixed(1)}`).join(' ')}"/>`);
  const key = legend(names, a.bottom + 12);
  return svgOf(title, key.bottom, a.svg + paths.join('') + key.svg);
}

/** Bars of `counts` over log-spaced `edges` (g), with the mass at a few edges. */
export function bars(title, edges, counts, xlab = 'mass') {
  const max = Math.max(...counts, 1);
  const n = counts.length;
  const a = axes(title, [0, n], [0, max], xlab, 'droplets', { xTicks: [] });
  const bw = (W - L - R) / n;
  const rects = counts.map((c, k) => `<rect x="${(L + k * bw).toFixed(1)}" y="${a.sy(c).toFixed(1)}" width="${Math.max(bw - 1, 0.5).toFixed(1)}" height="${(a.bottom - B - a.sy(c)).toFixed(1)}" fill="#7fb7e6"/>`);
  const mass = (g) => (g < 0.01 ? `${(g * 1000).toFixed(0)} mg` : `${g.toFixed(2)} g`);
  const at = [0, Math.floor(n / 2), n].filter((k, i, all) => all.indexOf(k) === i && edges[k] !== undefined);
  const labs = at.map((k) => `<text x="${(L + k * bw).toFixed(1)}" y="${a.bottom - B + 16}" fill="#aaa" font-size="${FONT}" text-anchor="${k === 0 ? 'start' : k === n ? 'end' : 'middle'}">${mass(edges[k])}</text>`);
  return svgOf(title, a.bottom, a.svg + rects.join('') + labs.join(''));
}

/** Keeps the ledger's history; call with each plotData(). */
export class Ledger {
  constructor(keep = 240) { this.keep = keep; this.rows = []; }
  push(l) { this.rows.push(l); if (this.rows.length > this.keep) this.rows.shift(); }
  svg() {
    const t = this.rows.map((r) => r.time);
    if (t.length < 2) return lines('mass ledger', [0, 1], [[0, 0]], ['waiting…'], 'time (s)', 'g');
    const k = ['fed', 'onPane', 'drained', 'evaporated'];
    return lines('mass ledger: fed = on the pane + drained + evaporated', t, k.map((n) => this.rows.map((r) => r[n])), ['fed', 'on the pane', 'drained', 'evaporated'], 'time (s)', 'g');
  }
}

/** All four plots from one plotData() and a Ledger. */
export function allPlots(data, ledger) {
  ledger.push(data.ledger);
  return [
    ledger.svg(),
    bars('droplet masses (count per bin)', data.histogram.edges, data.histogram.counts),
    lines("eq. 3: residual m'(m)", data.residual.m, data.residual.mPrime, data.residual.f.map((f) => `f = ${f}`), 'm (g)', "m' (g)"),
    lines(`eq. 2: w1(φ, k), now φ = ${Math.round(data.angle)}°`, data.w1.phi, data.w1.k, ['k = −1', 'k = 0', 'k = +1'], 'φ (°)', 'w1'),
  ];
}
