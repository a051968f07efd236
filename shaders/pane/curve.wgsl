// Part of shaders/pane.wgsl (its uniforms and bindings are there): curved
// glass, src/optics/curved_slab.rs step for step. S2 is the simulation's
// quadric patch, S1 the same surface the thickness further in about the
// same axis; a point's lattice coordinates are the simulation's, in closed
// form both ways. u.curve: x S2's ring radius R (0: flat glass), y its
// meridian radius R' (0: a cylinder), z 1 = the rings run down the pane.

const SELF_HIT_CM: f32 = 1.0e-3;
const NO_HIT: f32 = 3.0e38;

// sin, cos and atan of our own: WGSL allows the built-in sin and cos an
// absolute error of 2⁻¹¹ (and atan2 thousands of ULP), and software
// rasterisers use it — 0.1 cm on a ring of 2 m, more than a small
// droplet. These hold to about 1e-7 for the glass's angles, within ±π/2
// (`sim::curve::check_fit`): Taylor series, and atan on an argument halved
// twice (atan z = 2 atan(z / (1 + √(1 + z²)))).
fn sin_glass(x: f32) -> f32 {
    let x2 = x * x;
    return x * (1.0 + x2 * (-1.0 / 6.0 + x2 * (1.0 / 120.0 + x2 * (-1.0 / 5040.0 + x2 * (1.0 / 362880.0 + x2 * (-1.0 / 39916800.0))))));
}

fn cos_glass(x: f32) -> f32 {
    let x2 = x * x;
    return 1.0 + x2 * (-0.5 + x2 * (1.0 / 24.0 + x2 * (-1.0 / 720.0 + x2 * (1.0 / 40320.0 + x2 * (-1.0 / 3628800.0 + x2 * (1.0 / 479001600.0))))));
}

// atan(y / x) for x > 0.
fn atan_glass(y: f32, x: f32) -> f32 {
    let z = y / x;
    // Halved twice: |z| below tan(π/8) for |y/x| ≤ 1, and the series'
    // terms fall fast for any z the glass gives.
    let h1 = z / (1.0 + sqrt(1.0 + z * z));
    let h2 = h1 / (1.0 + sqrt(1.0 + h1 * h1));
    let w = h2 * h2;
    let s = h2 * (1.0 + w * (-1.0 / 3.0 + w * (1.0 / 5.0 + w * (-1.0 / 7.0 + w * (1.0 / 9.0 + w * (-1.0 / 11.0 + w * (1.0 / 13.0)))))));
    return 4.0 * s;
}

fn curved_on() -> bool {
    return u.curve.x > 0.0;
}

// Pane coordinates in ring-first order (ring, meridian, out), and back.
fn ring_first(p: vec3<f32>) -> vec3<f32> {
    return select(p, p.yxz, u.curve.z > 0.5);
}

// A world point in the pane's frame (across, down, out), and back.
fn to_local(p: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(dot(p, u.pane_u.xyz), dot(p, u.pane_v.xyz), dot(p, u.pane_n.xyz));
}

fn to_global(l: vec3<f32>) -> vec3<f32> {
    return l.x * u.pane_u.xyz + l.y * u.pane_v.xyz + l.z * u.pane_n.xyz;
}

// The rings' radius and the meridian's B (0: straight) at height h above S1.
fn slab_radii(h: f32) -> vec2<f32> {
    let shift = h - u.pane_n.w;
    let r = u.curve.x + shift;
    let b = select(sqrt(max(r * (u.curve.y + shift), 0.0)), 0.0, u.curve.y <= 0.0);
    return vec2<f32>(r, b);
}

// CurvedSlab::hit: the nearest t past the point o stands on where o + t·d
// meets the surface h above S1 on its front; NO_HIT where it does not.
fn slab_hit(o_w: vec3<f32>, d_w: vec3<f32>, h: f32) -> f32 {
    let o = ring_first(to_local(o_w));
    let d = ring_first(to_local(d_w));
    let rb = slab_radii(h);
    let kr = 1.0 / rb.x;
    let km = select(rb.x / (rb.y * rb.y), 0.0, rb.y <= 0.0);
    let oz = o.z - h;
    let a = kr * (d.x * d.x + d.z * d.z) + km * d.y * d.y;
    let bh = kr * (o.x * d.x + oz * d.z) + km * o.y * d.y + d.z;
    let c = kr * (o.x * o.x + oz * oz) + km * o.y * o.y + 2.0 * oz;
    let disc = bh * bh - a * c;
    let q = -(bh + select(-1.0, 1.0, bh >= 0.0) * sqrt(max(disc, 0.0)));
    let t1 = select(NO_HIT, q / a, a != 0.0);
    let t2 = select(NO_HIT, c / q, q != 0.0);
    let ok1 = (t1 > SELF_HIT_CM) & (t1 < NO_HIT) & (oz + t1 * d.z + rb.x > 0.0);
    let ok2 = (t2 > SELF_HIT_CM) & (t2 < NO_HIT) & (oz + t2 * d.z + rb.x > 0.0);
    let best = min(select(NO_HIT, t1, ok1), select(NO_HIT, t2, ok2));
    return select(NO_HIT, best, disc >= 0.0);
}

// The outward unit normal at p of the surface h above S1.
fn slab_normal(p: vec3<f32>, h: f32) -> vec3<f32> {
    let q = ring_first(to_local(p));
    let rb = slab_radii(h);
    let km = select(rb.x / (rb.y * rb.y), 0.0, rb.y <= 0.0);
    let g = normalize(vec3<f32>(q.x / rb.x, q.y * km, (q.z - h) / rb.x + 1.0));
    return to_global(ring_first(g));
}

// How far p lies above S1 along the glass's normal.
fn slab_height(p: vec3<f32>) -> f32 {
    let q = ring_first(to_local(p));
    let r = u.curve.x;
    return length(vec2<f32>(q.x, q.z - u.pane_n.w + r)) - (r - u.pane_n.w);
}

// Pane coordinates (cm from the top-left corner) of a point on or near the
// slab: those of the point of S2 whose normal goes through it.
fn slab_to_pane(p: vec3<f32>) -> vec2<f32> {
    let q = ring_first(to_local(p));
    let rb = slab_radii(u.pane_n.w);
    let r = rb.x;
    let b = rb.y;
    let zc = q.z - u.pane_n.w + r;
    let along = r * atan_glass(q.x, zc);
    var v = q.y;
    if (b > 0.0) {
        // Newton's method for the foot of the normal on the meridian's
        // ellipse (R cos t, B sin t).
        let rho = length(vec2<f32>(q.x, zc));
        var t = atan_glass(q.y / b, rho / r);
        for (var k = 0; k < 2; k = k + 1) {
            let st = sin_glass(t);
            let ct = cos_glass(t);
            let ex = rho - r * ct;
            let ey = q.y - b * st;
            let f = -ex * r * st + ey * b * ct;
            let df = -(r * r * st * st + b * b * ct * ct) - ex * r * ct - ey * b * st;
            t = t - f / df;
        }
        v = b * t;
    }
    let l = select(vec2<f32>(along, v), vec2<f32>(v, along), u.curve.z > 0.5);
    return l + 0.5 * vec2<f32>(u.pane_u.w, u.pane_v.w);
}

// The world point at pane coordinates ab and height h above S1, along S2's
// normal there.
fn slab_to_world(ab: vec2<f32>, h: f32) -> vec3<f32> {
    let l = ab - 0.5 * vec2<f32>(u.pane_u.w, u.pane_v.w);
    let uv = select(l, l.yx, u.curve.z > 0.5);
    let rb = slab_radii(u.pane_n.w);
    let r = rb.x;
    let b = rb.y;
    let sa = sin_glass(uv.x / r);
    let ca = cos_glass(uv.x / r);
    var rho = r;
    var my = uv.y;
    var d_rho = 0.0;
    var d_y = 1.0;
    if (b > 0.0) {
        let st = sin_glass(uv.y / b);
        let ct = cos_glass(uv.y / b);
        let speed = sqrt(r * r * st * st + b * b * ct * ct);
        rho = r * ct;
        my = b * st;
        d_rho = -r * st / speed;
        d_y = b * ct / speed;
    }
    let s2 = vec3<f32>(rho * sa, my, rho * ca - r + u.pane_n.w);
    let nn = vec3<f32>(d_y * sa, -d_rho, d_y * ca);
    return to_global(ring_first(s2 + (h - u.pane_n.w) * nn));
}
