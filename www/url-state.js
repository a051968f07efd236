// A pane's settings in the page's address, by the URL keys of the parameter
// table (param-spec.js, made from src/pane/param_table.rs): read into the
// element's attributes before it starts, written back when they change, and
// read again (as setParams, source 'url') when the address changes.
import { PARAMS, BUILT_IN_SCENES, fromText } from './param-spec.js';

const WITH_URL = PARAMS.filter((p) => p.url);

/** The value of `p` in `query`, by its URL key or its attribute's name. */
function raw(p, query) {
  for (const k of [p.url, p.attribute]) if (k && query.has(k)) return query.get(k);
  return null;
}

/** Sets the attributes the address gives (before the element is defined, so it starts with them). */
export function urlToAttributes(pane, query) {
  for (const p of WITH_URL) {
    const v = raw(p, query);
    if (v === null || !p.attribute) continue;
    if (p.type === 'boolean') { if (fromText(p, v)) pane.setAttribute(p.attribute, ''); else pane.removeAttribute(p.attribute); }
    else pane.setAttribute(p.attribute, v);
  }
}

/** The setParams keys the address gives, typed by the table. */
export function urlToParams(query) {
  const out = {};
  for (const p of WITH_URL.filter((q) => q.setParams)) {
    const v = raw(p, query);
    if (v === null) continue;
    out[p.name] = fromText(p, v);
  }
  return out;
}

const round = (x) => Math.round(x * 100) / 100;

/**
 * The address for the pane's state: the preset and the seed always, every
 * other parameter with a URL key where it differs from the table's default
 * (the visitor's own backgrounds, which a link cannot carry, left out);
 * `keep` names keys copied from `query` as they are (the element's own:
 * backend, tilt, controls, motion, render-scale, …).
 */
const ELEMENT_KEYS = WITH_URL.filter((p) => !p.setParams && p.name !== 'seed').map((p) => p.url);

export function paneToUrl(pane, query, keep = ELEMENT_KEYS) {
  const p = pane.params();
  const s = pane.stats();
  const out = new URLSearchParams({ preset: p.preset, seed: s.seed });
  for (const spec of WITH_URL.filter((q) => q.setParams && q.name !== 'preset')) {
    let v = p[spec.name];
    if (spec.name === 'scene' && !BUILT_IN_SCENES.includes(v)) continue;
    if (typeof v === 'number') v = round(v);
    if (JSON.stringify(v) === JSON.stringify(typeof spec.default === 'number' ? round(spec.default) : spec.default)) continue;
    out.set(spec.url, spec.type === 'boolean' ? (v ? '1' : '0') : String(v));
  }
  for (const k of keep) if (query.has(k)) out.set(k, query.get(k));
  return out;
}
