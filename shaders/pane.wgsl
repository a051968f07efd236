// Pass 2: the view through the pane by the paper's extended environment
// mapping (§3). One full-screen triangle; per pixel the ray of Fig. 6 is
// traced through the slab and the droplet found in the caps texture, and its
// colour is looked up in the cuboid of background textures (§3.3).
//
// This is src/optics/trace.rs, step for step; the CPU reference is what it
// is tested against. Within WebGL2's limits: no storage buffers, seven
// sampled textures, one uniform buffer, textureSampleLevel only (the faces
// are sampled in non-uniform control flow).

struct Uniforms {
    eye: vec4<f32>,      // xyz eye (cm); w tan(fov_y / 2)
    right: vec4<f32>,    // xyz camera right; w aspect
    up: vec4<f32>,       // xyz camera up; w 1 = Fresnel blend, 0 = the paper's rule
    fwd: vec4<f32>,      // xyz camera forward; w 1 = encode sRGB in the shader
    pane_u: vec4<f32>,   // xyz across the pane; w pane width (cm)
    pane_v: vec4<f32>,   // xyz down the slope; w pane height (cm)
    pane_n: vec4<f32>,   // xyz outward normal; w thickness (cm)
    optics: vec4<f32>,   // x glass ior, y water ior, zw caps texel size (cm)
    half: vec4<f32>,     // xyz cuboid half extents (camera frame, cm)
    sizes: vec4<f32>,    // xy target size (px), zw caps texture size (texels)
};

@group(0) @binding(0) var<uniform> u: Uniforms;
@group(0) @binding(1) var caps: texture_2d<f32>;
@group(0) @binding(2) var face_right: texture_2d<f32>;
@group(0) @binding(3) var face_left: texture_2d<f32>;
@group(0) @binding(4) var face_top: texture_2d<f32>;
@group(0) @binding(5) var face_bottom: texture_2d<f32>;
@group(0) @binding(6) var face_front: texture_2d<f32>;
@group(0) @binding(7) var face_back: texture_2d<f32>;
@group(0) @binding(8) var face_sampler: sampler;

const MAX_EVENTS: i32 = 8;

@vertex
fn vs(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    let x = f32((vi << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(vi & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 0.0, 1.0);
}

// ----- Fresnel and Snell (src/optics/fresnel.rs) ------------------------------

fn reflectance(cos_in: f32, n1: f32, n2: f32) -> f32 {
    let cos_i = clamp(cos_in, 0.0, 1.0);
    let sin_t2 = (n1 / n2) * (n1 / n2) * (1.0 - cos_i * cos_i);
    if (sin_t2 >= 1.0) {
        return 1.0;
    }
    let cos_t = sqrt(1.0 - sin_t2);
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
    return 0.5 * (rs * rs + rp * rp);
}

struct Choice {
    dir: vec3<f32>,
    reflected: bool,
    minor: f32,
    minor_dir: vec3<f32>,
};

// At an interface with unit normal n facing the incoming ray d.
fn choose(d: vec3<f32>, n: vec3<f32>, n1: f32, n2: f32) -> Choice {
    let cos_i = -dot(d, n);
    let r = reflectance(cos_i, n1, n2);
    let refl = d - 2.0 * dot(d, n) * n;
    let eta = n1 / n2;
    let sin_t2 = eta * eta * (1.0 - cos_i * cos_i);
    var c: Choice;
    if (sin_t2 >= 1.0) {
        c.dir = refl;
        c.reflected = true;
        c.minor = 0.0;
        c.minor_dir = refl;
        return c;
    }
    let t = normalize(eta * d + (eta * cos_i - sqrt(1.0 - sin_t2)) * n);
    if (r <= 0.5) {
        c.dir = t;
        c.reflected = false;
        c.minor = r;
        c.minor_dir = refl;
    } else {
        c.dir = refl;
        c.reflected = true;
        c.minor = 1.0 - r;
        c.minor_dir = t;
    }
    return c;
}

// ----- the cuboid (src/optics/cuboid.rs) --------------------------------------

fn exit_t(o: f32, d: f32, h: f32) -> f32 {
    if (d > 1e-12) {
        return (h - o) / d;
    }
    if (d < -1e-12) {
        return (-h - o) / d;
    }
    return 3.0e38;
}

// Linear RGB of the cuboid seen from world point p along d.
fn lookup(p: vec3<f32>, d: vec3<f32>) -> vec3<f32> {
    let o = vec3<f32>(dot(p, u.right.xyz), dot(p, u.up.xyz), dot(p, u.fwd.xyz));
    let dd = vec3<f32>(dot(d, u.right.xyz), dot(d, u.up.xyz), dot(d, u.fwd.xyz));
    let half = u.half.xyz;
    let tx = exit_t(o.x, dd.x, half.x);
    let ty = exit_t(o.y, dd.y, half.y);
    let tz = exit_t(o.z, dd.z, half.z);
    let t = max(min(tx, min(ty, tz)), 0.0);
    let q = (o + t * dd) / half;
    if (tz <= tx && tz <= ty) {
        if (dd.z > 0.0) {
            return textureSampleLevel(face_front, face_sampler, vec2<f32>((q.x + 1.0) * 0.5, (1.0 - q.y) * 0.5), 0.0).rgb;
        }
        return textureSampleLevel(face_back, face_sampler, vec2<f32>((1.0 - q.x) * 0.5, (1.0 - q.y) * 0.5), 0.0).rgb;
    }
    if (tx <= ty) {
        if (dd.x > 0.0) {
            return textureSampleLevel(face_right, face_sampler, vec2<f32>((1.0 - q.z) * 0.5, (1.0 - q.y) * 0.5), 0.0).rgb;
        }
        return textureSampleLevel(face_left, face_sampler, vec2<f32>((q.z + 1.0) * 0.5, (1.0 - q.y) * 0.5), 0.0).rgb;
    }
    if (dd.y > 0.0) {
        return textureSampleLevel(face_top, face_sampler, vec2<f32>((q.x + 1.0) * 0.5, (1.0 + q.z) * 0.5), 0.0).rgb;
    }
    return textureSampleLevel(face_bottom, face_sampler, vec2<f32>((q.x + 1.0) * 0.5, (1.0 - q.z) * 0.5), 0.0).rgb;
}

// ----- the droplets (src/optics/caps.rs) --------------------------------------

struct CapHit {
    found: bool,
    centre: vec2<f32>,   // pane cm
    r: f32,
    z0: f32,
};

// The cap whose surface is highest at pane point (a, b), among those kept by
// the four texels around it.
fn cap_at(ab: vec2<f32>) -> CapHit {
    var best: CapHit;
    best.found = false;
    var best_h = -1.0e30;
    let texel = u.optics.zw;
    let dims = vec2<i32>(u.sizes.zw);
    let base = vec2<i32>(floor(ab / texel - vec2<f32>(0.5)));
    for (var k = 0; k < 4; k = k + 1) {
        let q = clamp(base + vec2<i32>(k & 1, k >> 1u), vec2<i32>(0), dims - vec2<i32>(1));
        let c = textureLoad(caps, q, 0);
        let r = c.z;
        if (r <= 0.0) {
            continue;
        }
        let centre = (vec2<f32>(q) + vec2<f32>(0.5)) * texel + c.xy;
        let dv = ab - centre;
        let d2 = dot(dv, dv);
        if (d2 > r * r - c.w * c.w) {
            continue;
        }
        let h = c.w + sqrt(max(r * r - d2, 0.0));
        if (h > best_h) {
            best_h = h;
            best.found = true;
            best.centre = centre;
            best.r = r;
            best.z0 = c.w;
        }
    }
    return best;
}

fn to_pane(p: vec3<f32>) -> vec2<f32> {
    return vec2<f32>(dot(p, u.pane_u.xyz) + 0.5 * u.pane_u.w, dot(p, u.pane_v.xyz) + 0.5 * u.pane_v.w);
}

fn on_pane(ab: vec2<f32>) -> bool {
    return ab.x >= 0.0 && ab.y >= 0.0 && ab.x <= u.pane_u.w && ab.y <= u.pane_v.w;
}

fn to_world(ab: vec2<f32>, h: f32) -> vec3<f32> {
    return (ab.x - 0.5 * u.pane_u.w) * u.pane_u.xyz + (ab.y - 0.5 * u.pane_v.w) * u.pane_v.xyz + h * u.pane_n.xyz;
}

// ----- the ray of Fig. 6 (src/optics/trace.rs) --------------------------------

// The Fresnel blend: the weaker branch's share as a direct look-up from the
// interface; the followed branch keeps the rest.
fn blend_minor(blend: bool, colour: ptr<function, vec3<f32>>, weight: ptr<function, f32>, p: vec3<f32>, c: Choice) {
    if (blend) {
        *colour += *weight * c.minor * lookup(p, c.minor_dir);
        *weight *= 1.0 - c.minor;
    }
}

fn trace(d0: vec3<f32>) -> vec3<f32> {
    let eye = u.eye.xyz;
    let n = u.pane_n.xyz;
    let thick = u.pane_n.w;
    let glass_ior = u.optics.x;
    let water_ior = u.optics.y;
    let blend = u.up.w > 0.5;
    var colour = vec3<f32>(0.0);
    var weight = 1.0;

    let dn0 = dot(d0, n);
    if (dn0 <= 1e-6) {
        return lookup(eye, d0);
    }
    let t1 = -dot(eye, n) / dn0;
    let p1 = eye + t1 * d0;
    if (t1 <= 0.0 || !on_pane(to_pane(p1))) {
        return lookup(eye, d0);
    }
    var c = choose(d0, -n, 1.0, glass_ior);
    blend_minor(blend, &colour, &weight, p1, c);
    if (c.reflected) {
        return colour + weight * lookup(p1, c.dir);
    }
    var pos = p1;
    var dir = c.dir;
    // 0: glass, 1: water.
    var medium = 0;
    var cap: CapHit;

    for (var e = 0; e < MAX_EVENTS; e = e + 1) {
        if (medium == 0) {
            let dn = dot(dir, n);
            if (dn > 1e-7) {
                let p = pos + ((thick - dot(pos, n)) / dn) * dir;
                let ab = to_pane(p);
                var hit: CapHit;
                hit.found = false;
                if (on_pane(ab)) {
                    hit = cap_at(ab);
                }
                let n2 = select(1.0, water_ior, hit.found);
                c = choose(dir, -n, glass_ior, n2);
                blend_minor(blend, &colour, &weight, p, c);
                pos = p;
                dir = c.dir;
                if (!c.reflected) {
                    if (hit.found) {
                        cap = hit;
                        medium = 1;
                    } else {
                        return colour + weight * lookup(pos, dir);
                    }
                }
            } else if (dn < -1e-7) {
                let p = pos + (-dot(pos, n) / dn) * dir;
                c = choose(dir, n, glass_ior, 1.0);
                blend_minor(blend, &colour, &weight, p, c);
                pos = p;
                dir = c.dir;
                if (!c.reflected) {
                    return colour + weight * lookup(pos, dir);
                }
            } else {
                break;
            }
        } else {
            let centre = to_world(cap.centre, thick + cap.z0);
            let oc = pos - centre;
            let bq = dot(oc, dir);
            let cq = dot(oc, oc) - cap.r * cap.r;
            let disc = max(bq * bq - cq, 0.0);
            let t_sphere = -bq + sqrt(disc);
            let dn = dot(dir, n);
            var t_plane = 3.0e38;
            if (dn < -1e-7) {
                t_plane = (thick - dot(pos, n)) / dn;
            }
            if (t_plane < t_sphere) {
                let p = pos + t_plane * dir;
                c = choose(dir, n, water_ior, glass_ior);
                blend_minor(blend, &colour, &weight, p, c);
                pos = p;
                dir = c.dir;
                if (!c.reflected) {
                    medium = 0;
                }
            } else {
                let p = pos + max(t_sphere, 0.0) * dir;
                let normal = normalize((p - centre) / cap.r);
                c = choose(dir, -normal, water_ior, 1.0);
                blend_minor(blend, &colour, &weight, p, c);
                pos = p;
                dir = c.dir;
                if (!c.reflected) {
                    return colour + weight * lookup(pos, dir);
                }
            }
        }
    }
    return colour + weight * lookup(pos, dir);
}

fn encode_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(max(c, vec3<f32>(0.0)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let size = u.sizes.xy;
    let x = (2.0 * pos.x / size.x - 1.0) * u.eye.w * u.right.w;
    let y = (1.0 - 2.0 * pos.y / size.y) * u.eye.w;
    let d = normalize(u.fwd.xyz + x * u.right.xyz + y * u.up.xyz);
    var c = clamp(trace(d), vec3<f32>(0.0), vec3<f32>(1.0));
    if (u.fwd.w > 0.5) {
        c = encode_srgb(c);
    }
    return vec4<f32>(c, 1.0);
}
