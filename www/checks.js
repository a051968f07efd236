// The checks every part of <rain-pane> makes of what a page hands it: a
// value that is not finite, out of range, of the wrong type or an unknown
// option is refused with an Error that names it, before anything changes.

/** A value as a message shows it (JSON would say null for NaN and the infinities). */
const shown = (v) => (typeof v === 'number' && !Number.isFinite(v) ? String(v) : JSON.stringify(v));

/** A finite number from a number or a numeric string, or an Error naming it. */
export function num(name, v) {
  const x = typeof v === 'string' && v.trim() !== '' ? Number(v) : v;
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new Error(`${name} must be a finite number, not ${shown(v)}`);
  return x;
}

/** `options` is an object whose keys are all in `known`. */
export function checkOptions(name, options, known) {
  if (options === null || typeof options !== 'object') throw new Error(`${name}: options must be an object`);
  for (const k of Object.keys(options)) if (!known.includes(k)) throw new Error(`${name}: unknown option "${k}" (expected ${known.join(', ')})`);
}

/**
 * `v` in lo..=hi (above: lo excluded; whole: an integer), or `fallback` when not given.
 * @param {string} name
 * @param {unknown} v
 * @param {number | undefined} fallback
 * @param {number} lo
 * @param {number} hi
 * @param {{ above?: boolean, whole?: boolean }} [how]
 * @returns {number}
 */
export function inRange(name, v, fallback, lo, hi, { above = false, whole = false } = {}) {
  if (v === undefined) return fallback;
  const ok = typeof v === 'number' && Number.isFinite(v) && (above ? v > lo : v >= lo) && v <= hi && (!whole || Number.isInteger(v));
  if (!ok) throw new Error(`${name} = ${shown(v)} is invalid: expected ${whole ? 'a whole number' : 'a number'} in ${above ? `(${lo}, ${hi}]` : `${lo}..=${hi}`}`);
  return v;
}

/**
 * An optional AbortSignal.
 * @param {string} name
 * @param {unknown} signal
 * @returns {AbortSignal | undefined}
 */
export function signalOption(name, signal) {
  if (signal !== undefined && !(signal instanceof AbortSignal)) throw new Error(`${name}: signal must be an AbortSignal`);
  return /** @type {AbortSignal | undefined} */ (signal);
}

/** The Error a cancelled job rejects with (name "AbortError", as fetch's). */
export const aborted = (name) => Object.assign(new Error(`${name}: cancelled`), { name: 'AbortError' });
