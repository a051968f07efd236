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
// S2, or (`inner`) on S1; `texel` the caps' texel size (cm), `last` their
// last texel. One texel: software rasterisers pay for every texel fetch in
// every lane, and four cost a sixth of the frame.
fn cap_at(ab: vec2<f32>, inner: bool, texel: vec2<f32>, last: vec2<i32>) -> CapHit {
    let q = clamp(vec2<i32>(floor(ab / texel)), vec2<i32>(0), last);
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

// The pane's frame (`pu`, `pv`: across and down, w their lengths), given
// so that the trace's loop reads its uniforms once (software rasterisers
// load and bounds-check a uniform at every use); `to_pane`, `on_pane`,
// `to_world` read them.
fn pane_at(p: vec3<f32>, pu: vec4<f32>, pv: vec4<f32>) -> vec2<f32> {
    return vec2<f32>(dot(p, pu.xyz), dot(p, pv.xyz)) + 0.5 * vec2<f32>(pu.w, pv.w);
}

fn in_pane(ab: vec2<f32>, pu: vec4<f32>, pv: vec4<f32>) -> bool {
    return all(ab >= vec2<f32>(0.0)) & all(ab <= vec2<f32>(pu.w, pv.w));
}

fn world_at(ab: vec2<f32>, h: f32, pu: vec4<f32>, pv: vec4<f32>, n: vec3<f32>) -> vec3<f32> {
    return (ab.x - 0.5 * pu.w) * pu.xyz + (ab.y - 0.5 * pv.w) * pv.xyz + h * n;
}

// On curved glass (CURVED, u.curve), the lattice's own coordinates and
// points (shaders/pane/curve.wgsl); the flat pane's frame else.
fn pane_pt(p: vec3<f32>, pu: vec4<f32>, pv: vec4<f32>) -> vec2<f32> {
    if (CURVED) {
        if (curved_on()) {
            return slab_to_pane(p);
        }
    }
    return pane_at(p, pu, pv);
}

fn world_pt(ab: vec2<f32>, h: f32, pu: vec4<f32>, pv: vec4<f32>, n: vec3<f32>) -> vec3<f32> {
    if (CURVED) {
        if (curved_on()) {
            return slab_to_world(ab, h);
        }
    }
    return world_at(ab, h, pu, pv, n);
}

fn to_pane(p: vec3<f32>) -> vec2<f32> {
    return pane_pt(p, u.pane_u, u.pane_v);
}

// How far p lies above S1.
fn height_of(p: vec3<f32>) -> f32 {
    if (CURVED) {
        if (curved_on()) {
            return slab_height(p);
        }
    }
    return dot(p, u.pane_n.xyz);
}

// `&` and `|` on bools, not `&&` and `||`, wherever both sides are cheap
// and safe to evaluate: Tint (WebGPU) compiles each short circuit into
// blocks of their own, which software rasterisers pay for in every lane
// (a frame of 10,000 droplets 8 % faster on WebGPU).
fn on_pane(ab: vec2<f32>) -> bool {
    return in_pane(ab, u.pane_u, u.pane_v);
}

fn to_world(ab: vec2<f32>, h: f32) -> vec3<f32> {
    return world_pt(ab, h, u.pane_u, u.pane_v, u.pane_n.xyz);
}

// ----- the ray of Fig. 6 (src/optics/trace.rs) --------------------------------

// The Fresnel blend: the weaker branch's share as a direct look-up from the
// interface; the followed branch keeps the rest.
fn blend_minor(blend: bool, colour: ptr<function, vec3<f32>>, weight: ptr<function, f32>, p: vec3<f32>, c: Choice, water: bool, wet: bool) {
    if (blend) {
        *colour += *weight * c.minor * see(p, c.minor_dir, water, wet, vec2<f32>(0.0)).rgb;
        *weight *= 1.0 - c.minor;
    }
}

// The media a ray can be in: the air on the eye's side, the glass, a drop
// on S2, a drop on S1.
const AIR: i32 = 0;
const GLASS: i32 = 1;
const WATER: i32 = 2;
const WATER_IN: i32 = 3;
// In the air just beyond S2, under a bead's overhang (OVERHANG).
const UNDER: i32 = 4;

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

// `footprint`: the angle one pixel subtends where the look-ups gather the
// light the pixel's rays spread over (anti-aliased; 0, one ray).
fn trace(d0: vec3<f32>, water: bool, footprint: f32) -> vec4<f32> {
    return trace_to(d0, water, footprint, NO_START).c;
}

// On curved glass, how a ray from the eye along d0 reaches S2 without
// water: x its t to S1 (< 0: beside the pane), y the t from there to S2
// in the glass (< 0: reflected off S1, or leaving it without meeting S2).
// The first steps of `trace_to`, the same operations on the same values.
const NO_START: vec2<f32> = vec2<f32>(-1.0, -1.0);

fn s2_way(d0: vec3<f32>) -> vec2<f32> {
    let s = bent();
    let eye = u.eye.xyz;
    let t1 = b_hit_at(s, eye, d0, false);
    if ((t1 >= NO_HIT) | !on_pane(b_to_pane(s, eye + t1 * d0))) {
        return NO_START;
    }
    let p = eye + t1 * d0;
    let c = choose(d0, -b_normal_at(s, p, false), 1.0, u.optics.x);
    let t2 = b_hit_local(b_local(s, p), b_local(s, c.dir), s.thick, s.k2);
    return vec2<f32>(t1, select(t2, -1.0, c.reflected | (t2 >= NO_HIT)));
}

// `start`: the ray's way to S2 (`s2_way`) where it is known, else NO_START.
fn trace_to(d0: vec3<f32>, water: bool, footprint: f32, start: vec2<f32>) -> Traced {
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
    // The pixel's beam about the ray (optics::trace::Beam): its width (cm)
    // and spread (rad), widened by the droplets' curved surfaces.
    var beam = vec2<f32>(0.0, footprint);

    // Rays that miss the pane see the cuboid directly.
    let curved = CURVED && curved_on();
    // Curved glass's frame, and the world centre of the drop's sphere the
    // ray is in (made once, where the ray enters the drop).
    var s: Bent;
    var cap_w = vec3<f32>(0.0);
    // Which surface the ray stands on (where it is in the glass).
    var on_s2 = false;
    if (curved) {
        s = bent();
    }
    let dn0 = dot(d0, n);
    var done = dn0 <= 1e-6;
    var t1 = 0.0;
    // Its way to S2 known, the two meetings are taken as they are (FROM_S2:
    // every pixel's way is known, and the S1 meeting is not worked out
    // here; beside the pane where it meets no S1 on it).
    var primed = curved & (start.y >= 0.0);
    if (curved) {
        if (FROM_S2) {
            t1 = start.x;
            done = start.x < 0.0;
        } else {
            t1 = b_hit_at(s, eye, d0, false);
            done = (t1 >= NO_HIT) | !on_pane(b_to_pane(s, eye + t1 * d0));
        }
    } else if (!done) {
        t1 = -dot(eye, n) / dn0;
        done = (t1 <= 0.0) | !on_pane(to_pane(eye + t1 * d0));
    }

    // Beside the glass: the view's surround, where it has one.
    let beside = done;
    // The pane's frame and the caps texels, read from the uniforms once.
    let pu = u.pane_u;
    let pv = u.pane_v;
    let texel = u.optics.zw;
    let last_texel = vec2<i32>(u.sizes.zw) - vec2<i32>(1);

    // S1 from the air, before the loop (the loop's body would carry its
    // code at every iteration, and it happens once).
    let inner = INNER_CAPS && water;
    if (!done) {
        var p = eye + t1 * d0;
        var nrm = -n;
        if (curved) {
            nrm = -b_normal_at(s, p, false);
        }
        var n2 = glass_ior;
        var beyond = GLASS;
        var hit: CapHit;
        hit.found = false;
        // Reflected off S1, the ray goes back to the eye's side. A drop
        // on S1 first, where the ray meets its sphere before the plane.
        if (inner) {
            var ab1 = pane_at(p, pu, pv);
            if (curved) {
                ab1 = b_to_pane(s, p);
            }
            let h = cap_at(ab1, true, texel, last_texel);
            if (h.found) {
                var centre = world_at(h.centre, -h.z0, pu, pv, n);
                if (curved) {
                    centre = b_to_world(s, h.centre, -h.z0);
                }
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
                    cap_w = centre;
                }
            }
        }
        let c = choose(d0, nrm, 1.0, n2);
        blend_minor(blend, &colour, &weight, p, c, water, wet);
        if (ANTIALIAS) {
            beam.x += beam.y * length(p - eye);
            if (beyond == WATER_IN) {
                beam.y += select(beam.x * (n2 - 1.0) / (n2 * hit.r), 2.0 * beam.x / hit.r, c.reflected);
            }
        }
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
    // Into a drop on S1 instead, the way is not the dry one.
    primed = primed & (medium == GLASS);
    // Curved: the walk in the pane's frame (`b_local`: a turn about the
    // pane's centre), and back to the world's after it.
    if (curved) {
        pos = b_local(s, pos);
        dir = b_local(s, dir);
        cap_w = b_local(s, cap_w);
    }
    for (var e = 1; (e <= MAX_EVENTS) & !done; e = e + 1) {
        // The next interface: its point, the normal facing the ray, the two
        // indices, the medium beyond it, and whether beyond it is the air.
        // In the glass, S2 (water there if a cap stands on it, else the
        // air) or S1 (into a drop there, or back to the eye's side); in a
        // drop on S2 (or on S1, in the room), the plane it stands on (into
        // the glass) or its sphere (out into the air). One plane, one
        // sphere and one caps look-up chosen between, not a branch for each
        // medium: software rasterisers run every branch for every lane.
        // Without droplets on S1, `outer` is a constant and its selects fold.
        let wet_now = medium != GLASS;
        // Under a bead's overhang: its sphere from outside, or the street.
        let under = OVERHANG & (medium == UNDER);
        let outer = !INNER_CAPS || (medium != WATER_IN);
        let dn = dot(dir, n);
        // (Written so that a NaN direction stops here too, as in trace.rs.)
        if (!curved & !wet_now & !(abs(dn) > 1e-7)) {
            break;
        }
        // The plane: S2 for the glass going out and for a drop on S2.
        var to_s2 = select(dn > 0.0, outer, wet_now);
        let towards = select(dn > 1e-7, dn < -1e-7, to_s2) | !wet_now;
        var t_plane = select(3.0e38, (select(0.0, thick, to_s2) - dot(pos, n)) / dn, towards);
        if (curved) {
            // Curved: from the glass, the other surface than the one the
            // ray stands on (the same one again where a grazing ray misses
            // it inside a convex shell); from a drop, the surface it
            // stands on (optics::trace::walk).
            var to2 = !on_s2;
            if (wet_now) {
                to2 = outer;
            }
            var tp = start.y;
            if (!(primed & (e == 1))) {
                let t12 = vec2<f32>(b_hit_local(pos, dir, 0.0, s.k1), b_hit_local(pos, dir, thick, s.k2));
                tp = select(t12.x, t12.y, to2);
                if (!wet_now & (tp >= NO_HIT)) {
                    to2 = !to2;
                    tp = select(t12.x, t12.y, to2);
                }
                if (!wet_now & (tp >= NO_HIT)) {
                    break;
                }
            }
            to_s2 = to2;
            t_plane = tp;
        }
        // The sphere, from inside: its far root (a drop only).
        var centre = world_at(cap.centre, select(-cap.z0, thick + cap.z0, outer), pu, pv, n);
        if (curved) {
            centre = cap_w;
        }
        let oc = pos - centre;
        let bq = dot(oc, dir);
        let cq = dot(oc, oc) - cap.r * cap.r;
        var t_sphere = select(3.0e38, -bq + sqrt(max(bq * bq - cq, 0.0)), wet_now);
        // From outside, the near root: none where the ray misses it.
        let near = -bq - sqrt(max(bq * bq - cq, 0.0));
        let missed = under & !((bq * bq - cq >= 0.0) & (near > 0.0));
        if (OVERHANG) {
            t_sphere = select(t_sphere, select(near, 0.0, missed), under);
        }
        let at_plane = (t_plane < t_sphere) & !under;
        let p = pos + select(max(t_sphere, 0.0), t_plane, at_plane) * dir;
        var plane_n = select(n, -n, dn > 0.0);
        if (curved & at_plane) {
            let ng = b_normal_l(p, select(0.0, thick, to_s2), select(s.k1, s.k2, to_s2));
            plane_n = select(ng, -ng, dot(dir, ng) > 0.0);
        }
        var nrm = select(select(-1.0, 1.0, under) * normalize((p - centre) / cap.r), plane_n, at_plane);
        // A drop beyond the plane, from the glass (the texel is read
        // whatever the ray meets: a branch around it would cost more).
        // (From a drop, the ray meets no cap: its point is not wanted.)
        var ab = pane_at(p, pu, pv);
        var pt: PanePt;
        if (curved & !wet_now) {
            pt = b_pane_pt(s, p);
            ab = pt.ab;
        }
        var hit = cap_at(ab, INNER_CAPS && !to_s2, texel, last_texel);
        // Out of S2 beside a footprint, under the sphere of the bead the
        // texel names (optics::caps::CapGrid::standing_or_over).
        let dv = ab - hit.centre;
        let overhung = OVERHANG & !wet_now & to_s2 & water & !hit.found & (hit.z0 > 0.0)
            & (dot(dv, dv) <= hit.r * hit.r) & in_pane(ab, pu, pv);
        hit.found = hit.found & !wet_now & water & (to_s2 | inner) & in_pane(ab, pu, pv);
        var n1 = select(glass_ior, water_ior, wet_now);
        var n2 = select(select(1.0, water_ior, hit.found), select(1.0, glass_ior, at_plane), wet_now);
        var beyond = select(select(WATER_IN, WATER, to_s2), GLASS, wet_now);
        var out = select(!hit.found, !at_plane, wet_now);
        if (OVERHANG) {
            // Missed, the ray goes on unturned: head-on between equal indices.
            nrm = select(nrm, -dir, missed);
            n1 = select(n1, 1.0, under);
            n2 = select(n2, select(water_ior, 1.0, missed), under);
            beyond = select(select(beyond, UNDER, overhung), WATER, under);
            out = select(out & !overhung, missed, under);
        }
        let c = choose(dir, nrm, n1, n2);
        if (blend) {
            var cw = c;
            var pw = p;
            if (curved) {
                cw.minor_dir = b_global(s, c.minor_dir);
                pw = b_global(s, p);
            }
            blend_minor(blend, &colour, &weight, pw, cw, water, wet);
        }
        if (ANTIALIAS) {
            // `dir` is a unit vector: the step's length is its t.
            beam.x += beam.y * select(max(t_sphere, 0.0), t_plane, at_plane);
            // Through a droplet's sphere, or reflected inside it.
            if (wet_now & !at_plane) {
                beam.y += select(beam.x * abs(n1 - n2) / (n2 * cap.r), 2.0 * beam.x / cap.r, c.reflected);
            }
        }
        pos = p;
        dir = c.dir;
        if (at_plane) {
            on_s2 = to_s2;
        }
        // Reflected, the ray stays where it is (S1 from the air, the only
        // reflection that ends a ray, comes before the loop).
        if (!c.reflected) {
            if (out) {
                done = true;
            } else {
                // Into a bead from under its overhang: the bead it was under.
                if (!under & ((beyond == WATER) | (beyond == WATER_IN) | (beyond == UNDER))) {
                    cap = hit;
                    if (curved) {
                        cap_w = b_local_near(s, pt, hit.centre, select(-hit.z0, thick + hit.z0, beyond != WATER_IN));
                    }
                }
                if ((beyond == WATER) | (beyond == WATER_IN)) {
                    wet = true;
                }
                medium = beyond;
            }
        }
    }
    if (curved) {
        pos = b_global(s, pos);
        dir = b_global(s, dir);
    }
    let last = see(pos, dir, water, wet, beam);
    var out: Traced;
    out.c = vec4<f32>(colour + weight * last.rgb, max(select(0.0, 1.0, wet), last.w));
    if (beside & (u.surround.w > 0.5)) {
        // View::surround_seen: lighter looking up than down.
        out.c = vec4<f32>(u.surround.rgb * (0.75 + 0.5 * d0.y), 1.0);
    }
    out.pos = pos;
    out.dir = dir;
    return out;
}
