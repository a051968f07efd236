// The main page: one full-window <rain-pane>, its state kept in the URL so a
// view can be shared as a link (?preset=fig12&angle=35&rain=600&scene=night&
// view=rendered&rule=paper&seed=1&wiper=high&backend=webgl2&aperture=0.4&
// focus=50&humidity=0.8&mist=0.5&wind=100&wind-dir=180&roll=0&tilt=device).
const pane = document.getElementById('pane');
const q = new URLSearchParams(location.search);
const attr = { preset: 'preset', angle: 'angle', rain: 'rain-rate', scene: 'scene', view: 'view', rule: 'rule', seed: 'seed', backend: 'backend', wiper: 'wiper', wind: 'wind-speed', 'wind-dir': 'wind-direction', roll: 'roll', tilt: 'tilt' };
for (const [k, a] of Object.entries(attr)) if (q.has(k)) pane.setAttribute(a, q.get(k));
// Define the element only now, so it starts with the URL's settings.
await import('./rain-pane.js');

function toUrl() {
  if (!pane.app) return;
  const p = pane.params();
  const s = pane.stats();
  const out = new URLSearchParams({ preset: p.preset, angle: Math.round(p.angle * 100) / 100, rain: Math.round(p.rainRate), scene: ['day', 'night', 'test'].includes(s.scene) ? s.scene : 'day', view: p.view, rule: p.rule, seed: s.seed });
  if (p.wiper !== 'off') out.set('wiper', p.wiper);
  out.set('aperture', Math.round(p.aperture * 100) / 100);
  out.set('focus', Math.round(p.focus));
  if (p.humidity > 0) out.set('humidity', Math.round(p.humidity * 100) / 100);
  if (p.mist > 0) out.set('mist', Math.round(p.mist * 100) / 100);
  if (p.windSpeed > 0) { out.set('wind', Math.round(p.windSpeed)); out.set('wind-dir', Math.round(p.windDirection)); }
  if (q.has('tilt')) out.set('tilt', q.get('tilt'));
  else if (p.roll !== 0) out.set('roll', Math.round(p.roll * 10) / 10);
  if (q.has('backend')) out.set('backend', q.get('backend'));
  const next = '?' + out;
  if (next !== location.search) history.replaceState(null, '', next);
}

pane.addEventListener('ready', () => {
  // The lens and the film from the URL, numbers as setParams takes them.
  const extra = {};
  for (const k of ['aperture', 'focus', 'humidity', 'mist']) if (q.has(k)) extra[k] = Number(q.get(k));
  try { if (Object.keys(extra).length) pane.setParams(extra); } catch (e) { console.error(e.message); }
  toUrl();
  setInterval(toUrl, 500);
});
pane.addEventListener('error', (e) => { if (e.detail.fatal) console.error(e.detail.message); });
window.rainpane = pane;
