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

// atan(y / x) for x > 0: the argument halved twice, below tan(π/8) for
// the glass's turns of up to 90°.
fn atan_glass(y: f32, x: f32) -> f32 {
    let h1 = y / (x + sqrt(x * x + y * y));
    let h2 = h1 / (1.0 + sqrt(1.0 + h1 * h1));
    let w = h2 * h2;
    let s = h2 * (1.0 + w * (-1.0 / 3.0 + w * (1.0 / 5.0 + w * (-1.0 / 7.0 + w * (1.0 / 9.0 + w * (-1.0 / 11.0 + w * (1.0 / 13.0)))))));
    return 4.0 * s;
}

fn curved_on() -> bool {
    return u.curve.x > 0.0;
}

// The curved slab's frame and radii, read from the uniforms once (software
// rasterisers load and bounds-check a uniform at every use).
struct Bent {
    u: vec3<f32>,
    v: vec3<f32>,
    n: vec3<f32>,
    half: vec2<f32>,   // half the pane's width and height, cm
    thick: f32,
    r: f32,            // S2's ring radius R
    r2: f32,           // its meridian radius R' (0: a cylinder)
    down: bool,        // the rings run down the pane
    k1: vec2<f32>,     // S1's quadric: κ_r and κ_m (b_quadric)
    k2: vec2<f32>,     // S2's
    b: f32,            // S2's meridian B (0: straight)
};

fn bent() -> Bent {
    var s: Bent;
    s.u = u.pane_u.xyz;
    s.v = u.pane_v.xyz;
    s.n = u.pane_n.xyz;
    s.half = 0.5 * vec2<f32>(u.pane_u.w, u.pane_v.w);
    s.thick = u.pane_n.w;
    s.r = u.curve.x;
    s.r2 = u.curve.y;
    s.down = u.curve.z > 0.5;
    s.k1 = b_quadric(s, 0.0);
    s.k2 = b_quadric(s, s.thick);
    s.b = b_radii(s, s.thick).y;
    return s;
}

// A world point in the pane's frame, ring-first (ring, meridian, out), and
// back.
fn b_local(s: Bent, p: vec3<f32>) -> vec3<f32> {
    let l = vec3<f32>(dot(p, s.u), dot(p, s.v), dot(p, s.n));
    return select(l, l.yxz, s.down);
}

fn b_global(s: Bent, q: vec3<f32>) -> vec3<f32> {
    let l = select(q, q.yxz, s.down);
    return l.x * s.u + l.y * s.v + l.z * s.n;
}

// The rings' radius and the meridian's B (0: straight) at height h above S1.
fn b_radii(s: Bent, h: f32) -> vec2<f32> {
    let shift = h - s.thick;
    let r = s.r + shift;
    var b = 0.0;
    if (CROWN) {
        b = select(sqrt(max(r * (s.r2 + shift), 0.0)), 0.0, s.r2 <= 0.0);
    }
    return vec2<f32>(r, b);
}

// The quadric's κ_r = 1/R_h and κ_m = R_h/B_h² (0: straight) of the
// surface h above S1.
fn b_quadric(s: Bent, h: f32) -> vec2<f32> {
    let rb = b_radii(s, h);
    return vec2<f32>(1.0 / rb.x, select(rb.x / (rb.y * rb.y), 0.0, rb.y <= 0.0));
}

// CurvedSlab::hit: the nearest t past the point o stands on where o + t·d
// meets the surface h above S1 on its front; NO_HIT where it does not.
fn b_hit(s: Bent, o_w: vec3<f32>, d_w: vec3<f32>, h: f32) -> f32 {
    return b_hit_k(s, o_w, d_w, h, b_quadric(s, h));
}

// The same on S1 (false) or S2, their quadrics made once.
fn b_hit_at(s: Bent, o_w: vec3<f32>, d_w: vec3<f32>, on_s2: bool) -> f32 {
    return b_hit_k(s, o_w, d_w, select(0.0, s.thick, on_s2), select(s.k1, s.k2, on_s2));
}

fn b_hit_k(s: Bent, o_w: vec3<f32>, d_w: vec3<f32>, h: f32, k: vec2<f32>) -> f32 {
    return b_hit_local(b_local(s, o_w), b_local(s, d_w), h, k);
}

// The same from o along d in the pane's frame (`b_local`): the trace's
// loop takes a point and a direction there once for every surface it
// meets them with (software rasterisers run every step in every lane).
fn b_hit_local(o: vec3<f32>, d: vec3<f32>, h: f32, k: vec2<f32>) -> f32 {
    let kr = k.x;
    let km = k.y;
    let r = 1.0 / kr;
    let oz = o.z - h;
    let a = kr * (d.x * d.x + d.z * d.z) + km * d.y * d.y;
    let bh = kr * (o.x * d.x + oz * d.z) + km * o.y * d.y + d.z;
    let c = kr * (o.x * o.x + oz * oz) + km * o.y * o.y + 2.0 * oz;
    let disc = bh * bh - a * c;
    let q = -(bh + select(-1.0, 1.0, bh >= 0.0) * sqrt(max(disc, 0.0)));
    let t1 = select(NO_HIT, q / a, a != 0.0);
    let t2 = select(NO_HIT, c / q, q != 0.0);
    let ok1 = (t1 > SELF_HIT_CM) & (t1 < NO_HIT) & (oz + t1 * d.z + r > 0.0);
    let ok2 = (t2 > SELF_HIT_CM) & (t2 < NO_HIT) & (oz + t2 * d.z + r > 0.0);
    let best = min(select(NO_HIT, t1, ok1), select(NO_HIT, t2, ok2));
    return select(NO_HIT, best, disc >= 0.0);
}

// The outward unit normal at p of the surface h above S1.
fn b_normal(s: Bent, p: vec3<f32>, h: f32) -> vec3<f32> {
    return b_normal_k(s, p, h, b_quadric(s, h));
}

// The same on S1 (false) or S2.
fn b_normal_at(s: Bent, p: vec3<f32>, on_s2: bool) -> vec3<f32> {
    return b_normal_k(s, p, select(0.0, s.thick, on_s2), select(s.k1, s.k2, on_s2));
}

fn b_normal_k(s: Bent, p: vec3<f32>, h: f32, k: vec2<f32>) -> vec3<f32> {
    return b_global(s, b_normal_l(b_local(s, p), h, k));
}

// The same at q, both in the pane's frame.
fn b_normal_l(q: vec3<f32>, h: f32, k: vec2<f32>) -> vec3<f32> {
    return normalize(vec3<f32>(q.x * k.x, q.y * k.y, (q.z - h) * k.x + 1.0));
}

// How far p lies above S1 along the glass's normal.
fn b_height(s: Bent, p: vec3<f32>) -> f32 {
    let q = b_local(s, p);
    return length(vec2<f32>(q.x, q.z - s.thick + s.r)) - (s.r - s.thick);
}

// Pane coordinates (cm from the top-left corner) of a point on or near the
// slab: those of the point of S2 whose normal goes through it.
fn b_to_pane(s: Bent, p: vec3<f32>) -> vec2<f32> {
    return b_pane_pt(s, b_local(s, p)).ab;
}

// A point's place on the lattice, and the angles it stands at on the ring
// and on the meridian (sin, cos, angle), from which `b_local_near` finds
// the places near it without sines and cosines of their own.
struct PanePt {
    ab: vec2<f32>,
    ring: vec3<f32>,
    meridian: vec3<f32>,
};

// `b_to_pane` of q in the pane's frame.
fn b_pane_pt(s: Bent, q: vec3<f32>) -> PanePt {
    let r = s.r;
    let zc = q.z - s.thick + r;
    let rho = length(vec2<f32>(q.x, zc));
    var pt: PanePt;
    pt.ring = vec3<f32>(q.x / rho, zc / rho, atan_glass(q.x, zc));
    pt.meridian = vec3<f32>(0.0, 1.0, 0.0);
    var v = q.y;
    if (CROWN) {
        let b = s.b;
        if (b > 0.0) {
            // The point's own angle on the meridian's ellipse (R cos t, B sin t),
            // then one Newton step for the foot of its normal there.
            let k = length(vec2<f32>(q.y / b, rho / r));
            let st = q.y / b / k;
            let ct = rho / r / k;
            let ex = rho - r * ct;
            let ey = q.y - b * st;
            let f = -ex * r * st + ey * b * ct;
            let df = -(r * r * st * st + b * b * ct * ct) - ex * r * ct - ey * b * st;
            pt.meridian = vec3<f32>(st, ct, atan_glass(q.y / b, rho / r));
            v = b * (pt.meridian.z - f / df);
        }
    }
    let l = select(vec2<f32>(r * pt.ring.z, v), vec2<f32>(v, r * pt.ring.z), s.down);
    pt.ab = l + s.half;
    return pt;
}

// The world point at pane coordinates ab and height h above S1, along S2's
// normal there.
fn b_to_world(s: Bent, ab: vec2<f32>, h: f32) -> vec3<f32> {
    let uv = b_uv(s, ab);
    let ring = vec2<f32>(sin_glass(uv.x / s.r), cos_glass(uv.x / s.r));
    var meridian = vec2<f32>(0.0, 1.0);
    if (CROWN & (s.b > 0.0)) {
        meridian = vec2<f32>(sin_glass(uv.y / s.b), cos_glass(uv.y / s.b));
    }
    return b_global(s, b_place(s, uv, ring, meridian, h));
}

// The same in the pane's frame for ab near the point `pt` (a droplet's
// centre from where the ray enters it): its angles turned from the
// point's by the small difference, to the same precision.
fn b_local_near(s: Bent, pt: PanePt, ab: vec2<f32>, h: f32) -> vec3<f32> {
    let uv = b_uv(s, ab);
    var meridian = vec2<f32>(0.0, 1.0);
    if (CROWN & (s.b > 0.0)) {
        meridian = turned(pt.meridian, uv.y / s.b);
    }
    return b_place(s, uv, turned(pt.ring, uv.x / s.r), meridian, h);
}

// (sin, cos) of the angle `to` from those of an angle `near` it (sin,
// cos, the angle): the sum's formulas, the difference's own by its series
// (below 0.1 rad across a droplet, the terms left out under 1e-9).
fn turned(near: vec3<f32>, to: f32) -> vec2<f32> {
    let d = to - near.z;
    let d2 = d * d;
    let sd = d * (1.0 + d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0)));
    let cd = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0)));
    return vec2<f32>(near.x * cd + near.y * sd, near.y * cd - near.x * sd);
}

// Pane coordinates as (ring, meridian) cm from the pane's centre.
fn b_uv(s: Bent, ab: vec2<f32>) -> vec2<f32> {
    let l = ab - s.half;
    return select(l, l.yx, s.down);
}

// The point h above S1 at the ring's and the meridian's angles given by
// their (sin, cos), in the pane's frame (the meridian's only on a crown).
fn b_place(s: Bent, uv: vec2<f32>, ring: vec2<f32>, meridian: vec2<f32>, h: f32) -> vec3<f32> {
    let r = s.r;
    let sa = ring.x;
    let ca = ring.y;
    var rho = r;
    var my = uv.y;
    var d_rho = 0.0;
    var d_y = 1.0;
    if (CROWN) {
        let b = s.b;
        if (b > 0.0) {
            let st = meridian.x;
            let ct = meridian.y;
            let speed = sqrt(r * r * st * st + b * b * ct * ct);
            rho = r * ct;
            my = b * st;
            d_rho = -r * st / speed;
            d_y = b * ct / speed;
        }
    }
    let s2 = vec3<f32>(rho * sa, my, rho * ca - r + s.thick);
    let nn = vec3<f32>(d_y * sa, -d_rho, d_y * ca);
    return s2 + (h - s.thick) * nn;
}

// The same, reading the uniforms (the cover, compose and look-up code).
fn slab_hit(o: vec3<f32>, d: vec3<f32>, h: f32) -> f32 {
    return b_hit(bent(), o, d, h);
}

fn slab_normal(p: vec3<f32>, h: f32) -> vec3<f32> {
    return b_normal(bent(), p, h);
}

fn slab_height(p: vec3<f32>) -> f32 {
    return b_height(bent(), p);
}

fn slab_to_pane(p: vec3<f32>) -> vec2<f32> {
    return b_to_pane(bent(), p);
}

fn slab_to_world(ab: vec2<f32>, h: f32) -> vec3<f32> {
    return b_to_world(bent(), ab, h);
}
