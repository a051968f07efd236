// Part of shaders/pane.wgsl (its uniforms and bindings are there): the
// droplets found in the caps textures and the ray of Fig. 6 traced through
// them and the slab.

// ----- the droplets (src/optics/caps.rs) --------------------------------------

struct CapHit {
    found: bool,
    centre: vec2<f32>,   // pane cm
    r: f32,
    z0: f32,
};

// The cap at pane point (a, b): the one its nearest texel keeps (the
// highest there, shaders/caps.wgsl), if the point is in its footprint; on
// S2, or (`inner`) on S1. One texel: software rasterisers pay for every
// texel fetch in every lane, and four cost a sixth of the frame.
fn cap_at(ab: vec2<f32>, inner: bool) -> CapHit {
    let texel = u.optics.zw;
    let dims = vec2<i32>(u.sizes.zw);
    let q = clamp(vec2<i32>(floor(ab / texel)), vec2<i32>(0), dims - vec2<i32>(1));
    var c = textureLoad(caps, q, 0);
    if (inner) {
        c = textureLoad(caps_in, q, 0);
    }
    var hit: CapHit;
    hit.centre = (vec2<f32>(q) + vec2<f32>(0.5)) * texel + c.xy;
    hit.r = c.z;
    hit.z0 = c.w;
    let dv = ab - hit.centre;
    hit.found = (c.z > 0.0) & (dot(dv, dv) <= c.z * c.z - c.w * c.w);
    return hit;
}

fn to_pane(p: vec3<f32>) -> vec2<f32> {
    return vec2<f32>(dot(p, u.pane_u.xyz) + 0.5 * u.pane_u.w, dot(p, u.pane_v.xyz) + 0.5 * u.pane_v.w);
}

// `&` and `|` on bools, not `&&` and `||`, wherever both sides are cheap
// and safe to evaluate: Tint (WebGPU) compiles each short circuit into
// blocks of their own, which software rasterisers pay for in every lane
// (a frame of 10,000 droplets 8 % faster on WebGPU).
fn on_pane(ab: vec2<f32>) -> bool {
    return all(ab >= vec2<f32>(0.0)) & all(ab <= vec2<f32>(u.pane_u.w, u.pane_v.w));
}

fn to_world(ab: vec2<f32>, h: f32) -> vec3<f32> {
    return (ab.x - 0.5 * u.pane_u.w) * u.pane_u.xyz + (ab.y - 0.5 * u.pane_v.w) * u.pane_v.xyz + h * u.pane_n.xyz;
}

// ----- the ray of Fig. 6 (src/optics/trace.rs) --------------------------------

// The Fresnel blend: the weaker branch's share as a direct look-up from the
// interface; the followed branch keeps the rest.
fn blend_minor(blend: bool, colour: ptr<function, vec3<f32>>, weight: ptr<function, f32>, p: vec3<f32>, c: Choice, water: bool, wet: bool) {
    if (blend) {
        *colour += *weight * c.minor * see(p, c.minor_dir, water, wet).rgb;
        *weight *= 1.0 - c.minor;
    }
}

// The media a ray can be in: the air on the eye's side, the glass, a drop
// on S2, a drop on S1.
const AIR: i32 = 0;
const GLASS: i32 = 1;
const WATER: i32 = 2;
const WATER_IN: i32 = 3;

// One interface per iteration, so the shader has two look-up sites (the
// Fresnel blend's and the final one) instead of one per branch: software
// rasterisers run every site a SIMD lane needs, and real GPUs keep fewer
// registers live.
// The colour, and in w whether the ray went through water or met a wiper
// blade (the transparent layer's coverage); where it left for the cuboid.
struct Traced {
    c: vec4<f32>,
    pos: vec3<f32>,
    dir: vec3<f32>,
};

fn trace(d0: vec3<f32>, water: bool) -> vec4<f32> {
    return trace_to(d0, water).c;
}

fn trace_to(d0: vec3<f32>, water: bool) -> Traced {
    let eye = u.eye.xyz;
    let n = u.pane_n.xyz;
    let thick = u.pane_n.w;
    let glass_ior = u.optics.x;
    let water_ior = u.optics.y;
    let blend = FRESNEL_BLEND;
    var colour = vec3<f32>(0.0);
    var weight = 1.0;
    var pos = eye;
    var dir = d0;
    var medium = AIR;
    var cap: CapHit;
    var wet = false;

    // Rays that miss the pane see the cuboid directly.
    let dn0 = dot(d0, n);
    var done = dn0 <= 1e-6;
    var t1 = 0.0;
    if (!done) {
        t1 = -dot(eye, n) / dn0;
        done = (t1 <= 0.0) | !on_pane(to_pane(eye + t1 * d0));
    }

    // S1 from the air, before the loop (the loop's body would carry its
    // code at every iteration, and it happens once).
    let inner = INNER_CAPS && water;
    if (!done) {
        var p = eye + t1 * d0;
        var nrm = -n;
        var n2 = glass_ior;
        var beyond = GLASS;
        var hit: CapHit;
        hit.found = false;
        // Reflected off S1, the ray goes back to the eye's side. A drop
        // on S1 first, where the ray meets its sphere before the plane.
        if (inner) {
            let h = cap_at(to_pane(p), true);
            if (h.found) {
                let centre = to_world(h.centre, -h.z0);
                let oc = eye - centre;
                let bq = dot(oc, d0);
                let disc = bq * bq - (dot(oc, oc) - h.r * h.r);
                let t = -bq - sqrt(max(disc, 0.0));
                if ((disc >= 0.0) & (t > 0.0) & (t < t1)) {
                    p = eye + t * d0;
                    nrm = normalize((p - centre) / h.r);
                    n2 = water_ior;
                    beyond = WATER_IN;
                    hit = h;
                }
            }
        }
        let c = choose(d0, nrm, 1.0, n2);
        blend_minor(blend, &colour, &weight, p, c, water, wet);
        pos = p;
        dir = c.dir;
        if (c.reflected) {
            done = true;
        } else {
            if (beyond == WATER_IN) {
                cap = hit;
                wet = true;
            }
            medium = beyond;
        }
    }
    for (var e = 1; (e <= MAX_EVENTS) & !done; e = e + 1) {
        // The next interface: its point, the normal facing the ray, the two
        // indices, the medium beyond it, and whether beyond it is the air.
        var p = pos;
        var nrm = -n;
        var n1 = 1.0;
        var n2 = glass_ior;
        var beyond = GLASS;
        var out = false;
        var hit: CapHit;
        hit.found = false;
        if (medium == GLASS) {
            let dn = dot(dir, n);
            if (dn > 1e-7) {
                // S2: water if a cap stands here, else the air beyond.
                p = pos + ((thick - dot(pos, n)) / dn) * dir;
                let ab = to_pane(p);
                if (water & on_pane(ab)) {
                    hit = cap_at(ab, false);
                }
                n1 = glass_ior;
                n2 = select(1.0, water_ior, hit.found);
                beyond = WATER;
                out = !hit.found;
            } else if (dn < -1e-7) {
                // S1 from inside: into a drop there, or back to the eye's side.
                p = pos + (-dot(pos, n) / dn) * dir;
                nrm = n;
                n1 = glass_ior;
                let ab = to_pane(p);
                if (inner & on_pane(ab)) {
                    hit = cap_at(ab, true);
                }
                n2 = select(1.0, water_ior, hit.found);
                beyond = WATER_IN;
                out = !hit.found;
            } else {
                break;
            }
        } else {
            // In a drop on S2 (or on S1, in the room): back into the glass
            // through the plane it stands on, or out through its sphere.
            // Without droplets on S1, `outer` is a constant and the selects
            // fold away.
            let outer = !INNER_CAPS || medium == WATER;
            let centre = to_world(cap.centre, select(-cap.z0, thick + cap.z0, outer));
            let oc = pos - centre;
            let bq = dot(oc, dir);
            let cq = dot(oc, oc) - cap.r * cap.r;
            let t_sphere = -bq + sqrt(max(bq * bq - cq, 0.0));
            let dn = dot(dir, n);
            var t_plane = 3.0e38;
            if (select(dn > 1e-7, dn < -1e-7, outer)) {
                t_plane = select(-dot(pos, n), thick - dot(pos, n), outer) / dn;
            }
            n1 = water_ior;
            if (t_plane < t_sphere) {
                p = pos + t_plane * dir;
                nrm = select(-n, n, outer);
                n2 = glass_ior;
            } else {
                // The cap's surface: out into the air.
                p = pos + max(t_sphere, 0.0) * dir;
                nrm = -normalize((p - centre) / cap.r);
                n2 = 1.0;
                out = true;
            }
        }
        let c = choose(dir, nrm, n1, n2);
        blend_minor(blend, &colour, &weight, p, c, water, wet);
        pos = p;
        dir = c.dir;
        // Reflected, the ray stays where it is (S1 from the air, the only
        // reflection that ends a ray, comes before the loop).
        if (!c.reflected) {
            if (out) {
                done = true;
            } else {
                if ((beyond == WATER) | (beyond == WATER_IN)) {
                    cap = hit;
                    wet = true;
                }
                medium = beyond;
            }
        }
    }
    let last = see(pos, dir, water, wet);
    var out: Traced;
    out.c = vec4<f32>(colour + weight * last.rgb, max(select(0.0, 1.0, wet), last.w));
    out.pos = pos;
    out.dir = dir;
    return out;
}
