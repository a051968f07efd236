// The ray inspector's drawing: one pixel's ray as the paper's Fig. 6 side
// view — the eye's ray arriving, S1 and S2, the droplet's cross-section, the
// points P1, P2, P3 … — with each interface's angles and Fresnel shares and
// the cuboid face and texel it reached (Fig. 7). Every number comes from the
// app's inspectRay (the CPU reference's trace); this only draws them.

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b, k = 1) => [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]];
const unit = (a) => { const l = Math.hypot(...a) || 1; return a.map((v) => v / l); };
const fmt = (v, d = 1) => (v === null || v === undefined ? '—' : Number(v).toFixed(d));

/** SVG markup of `ray` (inspectRay's object), `w × h` pixels. */
export function sideView(ray, w = 340, h = 210) {
  const g = ray.geometry;
  const n = g.normal;
  // The drawing's plane: the pane's normal, and the ray's direction across it.
  let e = sub(g.direction, n.map((v) => v * dot(g.direction, n)));
  if (Math.hypot(...e) < 1e-6) e = [1, 0, 0];
  e = unit(e);
  const p1 = ray.events[0]?.point || g.eye;
  const toPlane = (p) => [dot(p, n), dot(sub(p, p1), e)];
  // Near the glass: depth from 1.2 cm before S1 to 1.8 cm beyond S2.
  const z0 = -1.2, z1 = g.thickness + 1.8, span = z1 - z0;
  const sx = (z) => 20 + ((z - z0) / span) * (w - 40);
  const sy = (u) => h / 2 - (u / span) * (w - 40);
  const pt = (p) => { const [z, u] = toPlane(p); return `${sx(z).toFixed(1)},${sy(u).toFixed(1)}`; };
  const parts = [];
  parts.push(`<rect x="${sx(0)}" y="0" width="${sx(g.thickness) - sx(0)}" height="${h}" fill="#9cc7e8" opacity=".35"/>`);
  for (const [z, name] of [[0, 'S1'], [g.thickness, 'S2']]) {
    parts.push(`<line x1="${sx(z)}" y1="0" x2="${sx(z)}" y2="${h}" stroke="#7fb7e6"/><text x="${sx(z) + 3}" y="12" fill="#9cc7e8" font-size="10">${name}</text>`);
  }
  if (ray.cap) {
    // The sphere's section by the drawing's plane, beyond S2 (eq. 9–10).
    const c = ray.cap.centre;
    const off = dot(sub(c, p1), unit([n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2], n[0] * e[1] - n[1] * e[0]]));
    const r = Math.sqrt(Math.max(ray.cap.r * ray.cap.r - off * off, 0));
    const [cz, cu] = toPlane(c);
    const k = (w - 40) / span;
    parts.push(`<clipPath id="beyond"><rect x="${sx(g.thickness)}" y="0" width="${w}" height="${h}"/></clipPath>`);
    parts.push(`<circle cx="${sx(cz)}" cy="${sy(cu)}" r="${r * k}" fill="#4a90c8" opacity=".45" stroke="#9cc7e8" clip-path="url(#beyond)"/>`);
  }
  // The ray: in from the eye's side, through each interface, out.
  const first = ray.events[0];
  const path = [];
  if (first) {
    const back = (z0 - dot(first.point, n)) / Math.max(dot(g.direction, n), 1e-6);
    path.push(pt(add(first.point, g.direction, back)));
    for (const ev of ray.events) path.push(pt(ev.point));
    // On from the last interface in the direction followed, to the frame's edge.
    const last = ray.events[ray.events.length - 1];
    path.push(pt(add(last.point, last.outgoing, 2 * span)));
  }
  parts.push(`<polyline points="${path.join(' ')}" fill="none" stroke="#ffd75e" stroke-width="1.6"/>`);
  ray.events.forEach((ev, k) => {
    const [x, y] = pt(ev.point).split(',').map(Number);
    parts.push(`<circle cx="${x}" cy="${y}" r="2.5" fill="${ev.tir ? '#ff6b6b' : '#fff'}"/><text x="${x + 4}" y="${y - 4}" fill="#fff" font-size="10">P${k + 1}</text>`);
  });
  parts.push(`<text x="6" y="${h - 6}" fill="#ccc" font-size="10">eye ←  (not to scale: the eye is ${fmt(-dot(g.eye, n), 0)} cm away)</text>`);
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${w} ${h}" width="${w}" height="${h}" role="img" aria-label="The ray of Fig. 6">${parts.join('')}</svg>`;
}

/** One line per interface, and where the ray ended (Fig. 7). */
export function legend(ray) {
  const rows = ray.events.map((ev, k) => {
    const what = ev.tir ? 'total internal reflection' : ev.followed;
    return `<li>P${k + 1} ${ev.surface}: n ${fmt(ev.n1, 3)} → ${fmt(ev.n2, 3)}, θ<sub>i</sub> ${fmt(ev.incidenceDeg)}°, θ<sub>t</sub> ${ev.tir ? '—' : `${fmt(ev.refractionDeg)}°`}, R ${fmt(ev.reflectance, 3)}, T ${fmt(ev.transmittance, 3)}: <b>${what}</b></li>`;
  });
  const end = `${ray.endedInRoom ? 'back into the room' : 'out to the scene'}: the ${ray.face} face, texel (${ray.texel.join(', ')})`;
  return `<ol>${rows.join('')}</ol><p>${ray.hitPane ? '' : 'misses the pane; '}${end}</p>`;
}

/** The followed droplet (§2): its mass against the critical masses, and its last rows with eq. 2's weighing. */
export function droplet(f) {
  if (!f.following) return '';
  const head = f.left
    ? '<p>The droplet ran off the bottom of the pane.</p>'
    : `<p>Droplet at (${f.i}, ${f.j}): m ${fmt(f.mass, 3)} g; the glass at φ ${fmt(f.phiDeg)}° here, the force on it ${fmt(f.forceDyn, 1)} dyn at ${fmt(f.forceDeg)}° from down the pane; m<sub>c</sub><sup>s</sup>(φ) ${fmt(f.mcs, 3)} g, m<sub>c</sub><sup>d</sup>(φ) ${fmt(f.mcd, 3)} g (eq. 1, 7);
       ${f.running ? `running at ${fmt(f.velocity, 2)} cm/s` : 'resting'}; contact angle ${fmt(f.contactAngleDeg)}°</p>`;
  const rows = f.moves.slice(-6).map((m) => {
    const cands = m.candidates.map((c, k) => (c ? `${k === m.chosen ? '<b>' : ''}${['↙', '↓', '↘'][k]} ${fmt(c.d, 3)}${c.wet ? ' wet' : ''}${k === m.chosen ? '</b>' : ''}` : '—')).join(' · ');
    return `<li>row ${m.from[1]}: ${m.waterAhead ? 'follows the water' : 'eq. 2: w₁·f'} ${cands}; leaves m′ ${fmt(m.residual, 4)} g (f ${fmt(m.affinity, 2)}); v ${fmt(m.vBefore, 2)} → ${fmt(m.vAfter, 2)} cm/s</li>`;
  });
  return `${head}<ol>${rows.join('')}</ol>`;
}

