// Part of shaders/pane.wgsl (its uniforms and bindings are there): how much
// of a pixel a droplet covers, from its cap's footprint, and the pixel's
// one ray moved into the covered part (src/optics/coverage.rs, and
// optics::Sampling::Covered in src/optics/sampling.rs).

struct Slab {
    ok: bool,
    s1: vec2<f32>,   // pane cm where the ray crosses S1
    s2: vec2<f32>,   // and S2, through the flat slab
};

// Where the ray along d from the eye crosses S1 and S2 of the slab:
// coverage::slab_points.
fn slab_at(d: vec3<f32>) -> Slab {
    let n = u.pane_n.xyz;
    let eye = u.eye.xyz;
    let dn = dot(d, n);
    let t1 = -dot(eye, n) / dn;
    let p1 = eye + t1 * d;
    // Into the glass through S1, whose normal facing the ray is −n.
    let eta = 1.0 / u.optics.x;
    let k = 1.0 - eta * eta * (1.0 - dn * dn);
    // (Unit, as d is: no normalize.)
    let g = eta * d - (eta * dn - sqrt(max(k, 0.0))) * n;
    let gn = dot(g, n);
    let p2 = p1 + ((u.pane_n.w - dot(p1, n)) / gn) * g;
    var s: Slab;
    s.ok = (dn > 1e-6) & (t1 > 0.0) & (k > 0.0) & (gn > 1e-6);
    if (CURVED) {
        if (curved_on()) {
            // Pane::s2_through on curved glass.
            let c1 = slab_hit(eye, d, 0.0);
            let q1 = eye + c1 * d;
            let m = -slab_normal(q1, 0.0);
            let ci = -dot(d, m);
            let kc = 1.0 - eta * eta * (1.0 - ci * ci);
            let gc = eta * d + (eta * ci - sqrt(max(kc, 0.0))) * m;
            let c2 = slab_hit(q1, gc, u.pane_n.w);
            s.ok = (c1 < NO_HIT) & (kc > 0.0) & (c2 < NO_HIT);
            s.s1 = slab_to_pane(q1);
            s.s2 = slab_to_pane(q1 + c2 * gc);
            return s;
        }
    }
    s.s1 = to_pane(p1);
    s.s2 = to_pane(p2);
    return s;
}

// A cap's share of a pixel, and the offset (pixels) of the ray through the
// middle of the part it covers.
struct Cover {
    share: f32,
    offset: vec2<f32>,
};

// The share of a parallelogram on the near side of a straight edge x beyond
// its centre, its sides reaching wa and wb across the edge:
// coverage::straight_edge, the sum of two boxes' distribution.
fn straight_edge(x: f32, wa: f32, wb: f32) -> f32 {
    let a = max(wa, wb);
    let b = min(wa, wb);
    let t = clamp(x + 0.5 * (a + b), 0.0, a + b);
    let ab2 = max(2.0 * a * b, 1e-30);
    var f = (t - 0.5 * b) / max(a, 1e-30);
    f = select(f, t * t / ab2, t < b);
    f = select(f, 1.0 - (a + b - t) * (a + b - t) / ab2, t > a);
    f = select(f, t / max(a, 1e-30), b <= 1e-6 * a);
    return clamp(f, 0.0, 1.0);
}

// The share of the pixel whose centre lands at p, its sides e1 and e2 apart,
// that the footprint of radius `foot` about `centre` covers: coverage::cover.
fn cover_of(centre: vec2<f32>, foot: f32, p: vec2<f32>, e1: vec2<f32>, e2: vec2<f32>) -> Cover {
    let v = p - centre;
    let s = length(v);
    let n = select(vec2<f32>(1.0, 0.0), v / s, s > 1e-7);
    let wa = abs(dot(e1, n));
    let wb = abs(dot(e2, n));
    let half = 0.5 * (wa + wb);
    let det = e1.x * e2.y - e1.y * e2.x;
    let lo = s - half;
    let edge = straight_edge(foot - s, wa, wb);
    let disc = 3.14159265 * foot * foot / abs(det);
    var out: Cover;
    out.share = min(edge, disc);
    let hi = min(s + half, foot);
    let mid = clamp(0.5 * (max(lo, -foot) + hi), -foot, foot);
    let dv = centre + n * mid - p;
    let x = (dv.x * e2.y - dv.y * e2.x) / det;
    let y = (e1.x * dv.y - e1.y * dv.x) / det;
    out.offset = clamp(vec2<f32>(x, y), vec2<f32>(-0.5), vec2<f32>(0.5));
    if ((half <= 0.0) | (abs(det) <= 0.0)) {
        out.share = select(0.0, 1.0, s <= foot);
        out.offset = vec2<f32>(0.0);
    }
    return out;
}

// The droplet (on S2, or on S1) that covers most of the pixel at `xy` where
// it covers part of it; else the whole pixel, unmoved (share 1): the cap
// its centre's texel names (shaders/caps.wgsl keeps a cap in the texels
// as far as coverage::COVER_PITCHES beyond its footprint).
fn cover_at(xy: vec2<f32>) -> Cover {
    var out: Cover;
    out.share = 1.0;
    out.offset = vec2<f32>(0.0);
    // The pixel's sides on the glass from the quad's neighbours (the CPU
    // takes the rays through the middles of the sides: the same to second
    // order, and four rays through the slab cheaper).
    let c = slab_at(ray_at(xy));
    let e1 = mat2x2<f32>(dpdxFine(c.s1), dpdxFine(c.s2));
    let e2 = mat2x2<f32>(dpdyFine(c.s1), dpdyFine(c.s2));
    if (!c.ok) {
        return out;
    }
    let texel = u.optics.zw;
    let last = vec2<i32>(u.sizes.zw) - vec2<i32>(1);
    let q2 = clamp(vec2<i32>(floor(c.s2 / texel)), vec2<i32>(0), last);
    let k2 = textureLoad(caps, q2, 0);
    var best: Cover;
    best.share = 0.0;
    best.offset = vec2<f32>(0.0);
    if (k2.z > 0.0) {
        let centre = (vec2<f32>(q2) + vec2<f32>(0.5)) * texel + k2.xy;
        // A bead past 90° (w > 0) is seen out to its sphere's equator.
        best = cover_of(centre, select(sqrt(max(k2.z * k2.z - k2.w * k2.w, 0.0)), k2.z, k2.w > 0.0), c.s2, e1[1], e2[1]);
    }
    if (INNER_CAPS) {
        let q1 = clamp(vec2<i32>(floor(c.s1 / texel)), vec2<i32>(0), last);
        let k1 = textureLoad(caps_in, q1, 0);
        if (k1.z > 0.0) {
            let centre = (vec2<f32>(q1) + vec2<f32>(0.5)) * texel + k1.xy;
            let inner = cover_of(centre, select(sqrt(max(k1.z * k1.z - k1.w * k1.w, 0.0)), k1.z, k1.w > 0.0), c.s1, e1[0], e2[0]);
            if (inner.share > best.share) {
                best = inner;
            }
        }
    }
    if ((best.share > 0.0) & (best.share < 1.0)) {
        out = best;
    }
    return out;
}

// The pixel at `pos` traced as this frame samples it: one ray through its
// centre, or anti-aliased (ANTIALIAS, with u.up.w on) one ray filtered
// over the pixel's beam, moved into the part a droplet covers where it
// covers part of it; `share` that part (1: the whole pixel).
struct Sampled {
    c: vec4<f32>,
    share: f32,
};

fn footprint() -> f32 {
    return select(0.0, 1.0 / u.lens.z, ANTIALIAS & (u.up.w > 0.5));
}

fn sample_pixel(pos: vec4<f32>) -> Sampled {
    var cv: Cover;
    cv.share = 1.0;
    cv.offset = vec2<f32>(0.0);
    let fp = footprint();
    if (ANTIALIAS & (fp > 0.0)) {
        cv = cover_at(pos.xy);
    }
    var s: Sampled;
    // The pixel's centre ray reaches S2 the way `fs_s2` found.
    var start = NO_START;
    if (FROM_S2 & all(cv.offset == vec2<f32>(0.0))) {
        start = textureLoad(s2_start, vec2<i32>(pos.xy), 0).xy;
    }
    s.c = trace_to(ray_at(pos.xy + cv.offset), true, fp * sqrt(cv.share), start).c;
    s.share = cv.share;
    return s;
}

// The pane without water at `pos`, in linear light: the sRGB curve's
// inverse fitted (least squares in c and √c, within 0.2/255 of the exact
// curve once encoded again, over 8-bit values) above its linear toe, as
// pow costs an exp2 and a log2 a channel in every lane.
fn dry_at(pos: vec4<f32>) -> vec3<f32> {
    let c = textureLoad(dry, vec2<i32>(pos.xy), 0).rgb;
    let r = sqrt(c);
    let fit = c * (0.10749723 + c * (1.2321177 + 0.3539967 * c)) - c * r * (0.3937713 + 0.29809342 * c);
    let linear = select(fit, c / 12.92, c <= vec3<f32>(0.04045));
    return select(c, linear, u.fwd.w > 0.5);
}
