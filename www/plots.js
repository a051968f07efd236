// Small live plots for teaching (SVG, no charting library): the mass ledger
// over time, the histogram of droplet masses, and the paper's functions at
// the current parameters — m'(m) of eq. 3, w1(φ, k) of eq. 2, m_c^s(φ) of
// eq. 1 — all from pane.plotData() (the simulation's own numbers).

const W = 260, H = 120, L = 34, R = 6, T = 14, B = 20;
const COLOURS = ['#7fb7e6', '#ffd75e', '#ff8a65', '#9fe0a8'];

function frame(title, xlab, ylab) {
  return `<text x="${L}" y="10" fill="#ccc" font-size="10">${title}</text>`
    + `<text x="${W - R}" y="${H - 4}" fill="#999" font-size="9" text-anchor="end">${xlab}</text>`
    + `<text x="2" y="${T + 8}" fill="#999" font-size="9">${ylab}</text>`
    + `<line x1="${L}" y1="${H - B}" x2="${W - R}" y2="${H - B}" stroke="#555"/><line x1="${L}" y1="${T}" x2="${L}" y2="${H - B}" stroke="#555"/>`;
}

function scale(lo, hi, a, b) { const k = (b - a) / ((hi - lo) || 1); return (v) => a + (v - lo) * k; }

/** Lines of `series` ([[y…]…]) over `xs`, with a legend. */
export function lines(title, xs, series, names, xlab = '', ylab = '', { logY = false } = {}) {
  const f = logY ? (v) => Math.log10(Math.max(v, 1e-9)) : (v) => v;
  const ys = series.flat().map(f);
  const sx = scale(Math.min(...xs), Math.max(...xs), L, W - R);
  const sy = scale(Math.min(...ys, 0), Math.max(...ys), H - B, T);
  const paths = series.map((s, k) => `<polyline fill="none" stroke="${COLOURS[k % 4]}" stroke-width="1.5" points="${s.map((y, i) => `${sx(xs[i]).toFixed(1)},${sy(f(y)).toFixed(1)}`).join(' ')}"/>`);
  const legend = names.map((n, k) => `<text x="${W - R - 4}" y="${T + 10 + 10 * k}" fill="${COLOURS[k % 4]}" font-size="9" text-anchor="end">${n}</text>`);
  return `<svg viewBox="0 0 ${W} ${H}" width="${W}" height="${H}" role="img" aria-label="${title}">${frame(title, xlab, ylab)}${paths.join('')}${legend.join('')}</svg>`;
}

/** Bars of `counts` over log-spaced `edges`. */
export function bars(title, edges, counts, xlab = '') {
  const max = Math.max(...counts, 1);
  const n = counts.length;
  const bw = (W - L - R) / n;
  const rects = counts.map((c, k) => `<rect x="${(L + k * bw).toFixed(1)}" y="${(H - B - (c / max) * (H - B - T)).toFixed(1)}" width="${(bw - 1).toFixed(1)}" height="${((c / max) * (H - B - T)).toFixed(1)}" fill="#7fb7e6"/>`);
  const lab = (k) => `<text x="${L + k * bw}" y="${H - B + 10}" fill="#999" font-size="8">${edges[k] < 0.01 ? `${(edges[k] * 1000).toFixed(0)} mg` : `${edges[k].toFixed(2)} g`}</text>`;
  return `<svg viewBox="0 0 ${W} ${H}" width="${W}" height="${H}" role="img" aria-label="${title}">${frame(title, xlab, `${max}`)}${rects.join('')}${lab(0)}${lab(Math.floor(n / 2))}</svg>`;
}

/** Keeps the ledger's history; call with each plotData(). */
export class Ledger {
  constructor(keep = 240) { this.keep = keep; this.rows = []; }
  push(l) { this.rows.push(l); if (this.rows.length > this.keep) this.rows.shift(); }
  svg() {
    const t = this.rows.map((r) => r.time);
    if (t.length < 2) return lines('mass ledger (g)', [0, 1], [[0, 0]], ['waiting…']);
    const k = ['fed', 'onPane', 'drained', 'evaporated'];
    return lines('mass ledger (g): fed = on the pane + drained + evaporated', t, k.map((n) => this.rows.map((r) => r[n])), ['fed', 'on the pane', 'drained', 'evaporated'], 's');
  }
}

/** All four plots from one plotData() and a Ledger. */
export function allPlots(data, ledger) {
  ledger.push(data.ledger);
  return [
    ledger.svg(),
    bars('droplet masses (count per bin)', data.histogram.edges, data.histogram.counts),
    lines("eq. 3: residual m'(m), g", data.residual.m, data.residual.mPrime, data.residual.f.map((f) => `f = ${f}`), 'm (g)'),
    lines(`eq. 2: w1(φ, k); eq. 1: m_c^s(φ) — now φ = ${Math.round(data.angle)}°`, data.w1.phi, data.w1.k, ['k = −1', 'k = 0', 'k = +1'], 'φ (°)'),
  ];
}
