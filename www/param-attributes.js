// The element's attributes, read through the one parameter table
// (src/pane/param_table.rs, through param-spec.js).
import { PARAMS, fromText } from './param-spec.js';

/** The parameters by attribute. */
export const BY_ATTRIBUTE = Object.fromEntries(PARAMS.filter((p) => p.attribute).map((p) => [p.attribute, p]));
/** Each parameter's default, from the same table. */
export const DEFAULT = Object.fromEntries(PARAMS.map((p) => [p.name, p.default]));

/** A parameter's value from its attribute's text (null: the attribute is absent). */
export function fromAttribute(p, text) {
  const v = fromText(p, text);
  if (typeof v === 'number' && !Number.isFinite(v)) throw new Error(`${p.attribute} must be a finite number, not ${JSON.stringify(text)}`);
  return v;
}
