// tilt="device"'s arithmetic and its manners, in Node (no browser): the
// pane's angle and roll from a phone's orientation, and a tilt the pane
// refuses (a windshield raked past its limit) said once, not at every
// reading the sensor sends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { tiltFromOrientation, tiltMethods } from '../../www/tilt.js';

test('upright, on its side, flat: the angle and the roll', () => {
  const near = (a, b) => Math.abs(a - b) < 1e-9;
  const up = tiltFromOrientation(90, 0);
  assert.ok(near(up.angle, 90) && near(up.roll, 0), JSON.stringify(up));
  const side = tiltFromOrientation(0, 90);
  assert.ok(near(side.angle, 90) && near(side.roll, 90), JSON.stringify(side));
  assert.ok(near(tiltFromOrientation(0, 0).angle, 0));
  // The screen turned a quarter: the same phone, its down along the screen's right.
  const turned = tiltFromOrientation(90, 0, 90);
  assert.ok(near(turned.angle, 90) && near(Math.abs(turned.roll), 90), JSON.stringify(turned));
});

/** An element as tilt.js sees it: a pane that refuses angles past `limit`. */
function element(limit) {
  const params = { angle: 60, roll: 0 };
  const el = {
    ...tiltMethods,
    _tiltMode: 'device',
    _tiltReading: null,
    _tiltRefused: false,
    errors: /** @type {string[]} */ ([]),
    app: { params: () => ({ ...params }) },
    setParams(next) {
      if (next.angle !== undefined && next.angle > limit) throw new Error(`parameter \`angle\` = ${next.angle} is invalid`);
      Object.assign(params, next);
    },
    _error(e) { el.errors.push(e.message); },
    read(angle) { el._tiltReading = { angle, roll: 0 }; el._applyTilt(); },
  };
  return el;
}

test('a refused tilt is said once, until a tilt is taken again', () => {
  const el = element(70);
  for (const a of [75, 76, 77.5, 80, 79]) el.read(a);
  assert.equal(el.errors.length, 1, el.errors.join('\n'));
  assert.match(el.errors[0], /angle/);
  el.read(65);
  assert.equal(el.app.params().angle, 65, 'a tilt within the limit is taken');
  el.read(72);
  el.read(74);
  assert.equal(el.errors.length, 2, 'refused again after one was taken: said again, once');
  // A reading too close to the pane's angle to matter is not a tilt at all.
  el.read(65.2);
  assert.equal(el.errors.length, 2);
});
