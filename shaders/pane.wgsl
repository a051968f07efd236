// The view through the pane by the paper's extended environment mapping
// (§3): per pixel the ray of Fig. 6 is traced through the slab and the
// droplet found in the caps texture, and its colour is looked up in the
// cuboid of background textures (§3.3).
//
// This is src/optics/trace.rs, step for step; the CPU reference is what it
// is tested against. Three draws share it:
// - `fs_dry`, only when the view, the scene or the size change: the pane
//   without water, into a texture;
// - `fs_copy`, every frame: that texture, full screen;
// - `vs_tile` + `fs`, every frame: the full trace over the screen tiles
//   whose rays can meet water (src/optics/tiles.rs chooses them), so a
//   frame's cost follows the water on the pane, not the canvas's size.
// Within WebGL2's limits: no storage buffers, five sampled textures, one
// uniform buffer, textureSampleLevel only (the faces are sampled in
// non-uniform control flow).

struct Uniforms {
    eye: vec4<f32>,      // xyz eye (cm); w tan(fov_y / 2)
    right: vec4<f32>,    // xyz camera right; w aspect
    up: vec4<f32>,       // xyz camera up; w 1 = Fresnel blend, 0 = the paper's rule (as FRESNEL_BLEND)
    fwd: vec4<f32>,      // xyz camera forward; w 1 = encode sRGB in the shader
    pane_u: vec4<f32>,   // xyz across the pane; w pane width (cm)
    pane_v: vec4<f32>,   // xyz down the slope; w pane height (cm)
    pane_n: vec4<f32>,   // xyz outward normal; w thickness (cm)
    optics: vec4<f32>,   // x glass ior, y water ior, zw caps texel size (cm)
    half: vec4<f32>,     // xyz cuboid half extents (camera frame, cm); w 1 = transparent where dry
    sizes: vec4<f32>,    // xy target size (px), zw caps texture size (texels)
    tile: vec4<f32>,     // x tile side (px); y 1 = droplets on S1 (as INNER_CAPS)
    face_sizes: array<vec4<f32>, 3>, // per face (w, h) in texels, two a vec4
    face_layer: vec4<f32>,           // xy the layers' size (texels)
    wipers: array<vec4<f32>, 2>,     // per blade: xy pivot (pane cm), zw cos and sin of its angle
    wiper: vec4<f32>,                // x pivot to tip (cm), y rubber length (cm), z blades (0 = none)
    wiper_light: vec4<f32>,          // rgb the sky's light on the blades (linear)
    live: vec4<f32>,                 // a live background: x tan(fov_x / 2), y tan(fov_y / 2), z last mip level, w 1 = on
    live_eye: vec4<f32>,             // xyz the eye in the cuboid's frame; w the live texels per radian
    lens: vec4<f32>,                 // x aperture (cm, 0 = pinhole), y focus (cm), z pixels per radian, w the water picture's last level
    film: vec4<f32>,                 // x 1 = fog or mist on, y the fog's cone (rad), z the fog's backscatter share, w the mist's rim share
    room: vec4<f32>,                 // rgb the room's light on the glass (linear)
    face_last: array<vec4<f32>, 2>,  // per face its last mip level
};

@group(0) @binding(0) var<uniform> u: Uniforms;
@group(0) @binding(1) var caps: texture_2d<f32>;
// The six faces, one a layer in `Face` order (right, left, top, bottom,
// front, back), each in its layer's corner at its own size.
@group(0) @binding(2) var faces: texture_2d_array<f32>;
@group(0) @binding(3) var face_sampler: sampler;
// The pane without water, from `fs_dry`.
@group(0) @binding(4) var dry: texture_2d<f32>;
// A live background (src/render/live.rs), with its mip levels; a stand-in
// texel when there is none.
@group(0) @binding(5) var live: texture_2d<f32>;
// The picture of the water (premultiplied, linear, with mip levels) from
// `fs_layer`, what the pane without water shows gathered over the fog's
// cone from `fs_dry_wide`, and the fog (r, on S1) and the mist (g, on S2)
// over the pane, a texel a lattice point (src/render/compose.rs).
@group(0) @binding(6) var water_layer: texture_2d<f32>;
@group(0) @binding(7) var wide: texture_2d<f32>;
@group(0) @binding(8) var film: texture_2d<f32>;
// The droplets on the inner surface S1 (fog beaded up), as `caps` holds
// those on S2; their spheres' centres lie −z0 beyond S1.
@group(0) @binding(9) var caps_in: texture_2d<f32>;

const MAX_EVENTS: i32 = 8;

// RayRule::FresnelBlend, else the paper's rule: a pipeline constant, not a
// uniform, so that the paper's rule carries no blend look-ups at all
// (software rasterisers would run them for every masked-off lane).
override FRESNEL_BLEND: bool = false;
// Droplets on S1 (caps_in): a pipeline constant too, so that a pane with
// none pays nothing for their code (software rasterisers slowed by half with
// it as a uniform branch never taken).
override INNER_CAPS: bool = false;

// One triangle covering the target.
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

// The mip level whose bilinear look-up spreads light as a disc d texels
// across does (src/optics/lens.rs).
fn level_for_disc(d: f32) -> f32 {
    return log2(max(0.5 * d, 1.0));
}

// A live background seen along unit direction d from the eye (cuboid
// frame), gathered over a disc `texels` across: optics::backgrounds::
// PhotoLook::colour_gathered, the mip levels for its pyramid.
fn live_photo(d: vec3<f32>, texels: f32) -> vec3<f32> {
    var xy: vec2<f32>;
    if (d.z > 1e-4) {
        xy = d.xy / d.z / u.live.xy;
    } else {
        xy = d.xy / max(length(d.xy), 1e-6) * 1e4;
    }
    let out = max(max(abs(xy.x) - 1.0, abs(xy.y) - 1.0), 0.0);
    let uv = vec2<f32>(0.5 + 0.5 * clamp(xy.x, -1.0, 1.0), 0.5 - 0.5 * clamp(xy.y, -1.0, 1.0));
    let level = clamp(max(log2(1.0 + 16.0 * out), level_for_disc(texels)), 0.0, u.live.z);
    let c = textureSampleLevel(live, face_sampler, uv, level).rgb;
    let behind = 0.5 * (1.0 - d.z);
    return c * (1.0 - 0.5 * behind * min(out, 1.0)) / (1.0 + 0.35 * min(out, 8.0));
}

// Face k at (s, t), level l (an integer) at that level's own size, clamped
// to the face's texels (each face sits in its layer's corner).
fn face_texel(k: i32, size0: vec2<f32>, st: vec2<f32>, l: f32) -> vec3<f32> {
    let s = exp2(-l);
    let size = max(floor(size0 * s), vec2<f32>(1.0));
    let layer = max(floor(u.face_layer.xy * s), vec2<f32>(1.0));
    let texel = clamp(st * size, vec2<f32>(0.5), size - vec2<f32>(0.5));
    return textureSampleLevel(faces, face_sampler, texel / layer, k, l).rgb;
}

// Face k between its mip levels: cuboid::LinearCuboid::sample_level.
fn face_at_level(k: i32, size0: vec2<f32>, st: vec2<f32>, level: f32) -> vec3<f32> {
    let lv = clamp(level, 0.0, u.face_last[k >> 2u][k & 3]);
    let l0 = floor(lv);
    var c = face_texel(k, size0, st, l0);
    let f = lv - l0;
    if (f > 0.0) {
        c = mix(c, face_texel(k, size0, st, l0 + 1.0), f);
    }
    return c;
}

// The side of a texel of face k, cm: cuboid::texel_cm.
fn face_texel_cm(k: i32, size0: vec2<f32>) -> f32 {
    var hs = u.half.xy;
    if (k < 2) {
        hs = u.half.zy;
    } else if (k < 4) {
        hs = u.half.xz;
    }
    return max(2.0 * hs.x / size0.x, 2.0 * hs.y / size0.y);
}

// Linear RGB of the cuboid seen from world point p along d, gathered over
// the disc the lens blurs it to (src/optics/lens.rs; none for rays through
// water, `wet`: their image lies at the pane) or, with `cone` > 0, over a
// cone of that angle from p (the fog's scattering).
fn lookup(p: vec3<f32>, d: vec3<f32>, wet: bool, cone: f32) -> vec3<f32> {
    let o = vec3<f32>(dot(p, u.right.xyz), dot(p, u.up.xyz), dot(p, u.fwd.xyz));
    let dd = vec3<f32>(dot(d, u.right.xyz), dot(d, u.up.xyz), dot(d, u.fwd.xyz));
    let half = u.half.xyz;
    let tx = exit_t(o.x, dd.x, half.x);
    let ty = exit_t(o.y, dd.y, half.y);
    let tz = exit_t(o.z, dd.z, half.z);
    let t = max(min(tx, min(ty, tz)), 0.0);
    // The disc gathered at the cuboid, cm.
    var disc = cone * t;
    if (cone <= 0.0 && !wet && u.lens.x > 0.0) {
        let z = length(p - u.eye.xyz) + t;
        disc = u.lens.x * abs(z / u.lens.y - 1.0);
    }
    if (u.live.w > 0.5) {
        // What the eye sees at the point of the cuboid the ray reaches.
        let to = o + t * dd - u.live_eye.xyz;
        return live_photo(normalize(to), disc / length(to) * u.live_eye.w);
    }
    let q = (o + t * dd) / half;
    // The face and its (s, t), as cuboid::intersect: the branches only
    // choose, so there is one sampling site.
    var k = 5;
    var st = vec2<f32>((1.0 - q.x) * 0.5, (1.0 - q.y) * 0.5);
    if (tz <= tx && tz <= ty) {
        if (dd.z > 0.0) {
            k = 4;
            st = vec2<f32>((q.x + 1.0) * 0.5, (1.0 - q.y) * 0.5);
        }
    } else if (tx <= ty) {
        if (dd.x > 0.0) {
            k = 0;
            st = vec2<f32>((1.0 - q.z) * 0.5, (1.0 - q.y) * 0.5);
        } else {
            k = 1;
            st = vec2<f32>((q.z + 1.0) * 0.5, (1.0 - q.y) * 0.5);
        }
    } else if (dd.y > 0.0) {
        k = 2;
        st = vec2<f32>((q.x + 1.0) * 0.5, (1.0 + q.z) * 0.5);
    } else {
        k = 3;
        st = vec2<f32>((q.x + 1.0) * 0.5, (1.0 - q.z) * 0.5);
    }
    let pair = u.face_sizes[k >> 1u];
    let size = select(pair.xy, pair.zw, (k & 1) == 1);
    if (disc > 0.0) {
        return face_at_level(k, size, st, level_for_disc(disc / face_texel_cm(k, size)));
    }
    // The pinhole's look-up: one sample of level 0 (software rasterisers
    // pay for every instruction of the blurred path in every lane).
    let texel = clamp(st * size, vec2<f32>(0.5), size - vec2<f32>(0.5));
    return textureSampleLevel(faces, face_sampler, texel / u.face_layer.xy, k, 0.0).rgb;
}

// ----- the wiper blades (src/optics/wipers.rs) --------------------------------

// The rubber on the glass and the arm above it: flat strips parallel to S2,
// diffuse, lit by the sky.
const RUBBER_HEIGHT: f32 = 0.3;
const RUBBER_HALF_WIDTH: f32 = 0.4;
const RUBBER_ALBEDO: vec3<f32> = vec3<f32>(0.040, 0.040, 0.044);
const ARM_HEIGHT: f32 = 1.2;
const ARM_HALF_WIDTH: f32 = 0.6;
const ARM_ALBEDO: vec3<f32> = vec3<f32>(0.100, 0.105, 0.115);

// Whether pane point ab is on blade k's strip from radius r0 to r1.
fn on_strip(k: i32, ab: vec2<f32>, r0: f32, r1: f32, half_width: f32) -> bool {
    let w = u.wipers[k];
    let dir = vec2<f32>(w.z, -w.w);
    let rel = ab - w.xy;
    let along = dot(rel, dir);
    let across = -rel.x * dir.y + rel.y * dir.x;
    return along >= r0 && along <= r1 && abs(across) <= half_width;
}

// Whether the ray from p along d, on its way out of the glass, crosses the
// plane `height` above S2 on any blade's strip from r0 to r1.
fn meets_strip(p: vec3<f32>, d: vec3<f32>, height: f32, r0: f32, r1: f32, half_width: f32) -> bool {
    let n = u.pane_n.xyz;
    let dn = dot(d, n);
    let plane = u.pane_n.w + height;
    let pn = dot(p, n);
    if (dn <= 1e-6 || pn > plane) {
        return false;
    }
    let ab = to_pane(p + ((plane - pn) / dn) * d);
    var hit = false;
    for (var k = 0; k < i32(u.wiper.z); k = k + 1) {
        hit = hit || on_strip(k, ab, r0, r1, half_width);
    }
    return hit;
}

// What the ray from p along d sees: a blade where it meets one leaving the
// glass (never in the pane without water: the blades move every frame),
// else the cuboid; w is 1 on a blade (opaque in the transparent layer).
fn see(p: vec3<f32>, d: vec3<f32>, water: bool, wet: bool) -> vec4<f32> {
    if (water && u.wiper.z > 0.5 && dot(p, u.pane_n.xyz) >= 0.5 * u.pane_n.w) {
        if (meets_strip(p, d, RUBBER_HEIGHT, u.wiper.x - u.wiper.y, u.wiper.x, RUBBER_HALF_WIDTH)) {
            return vec4<f32>(RUBBER_ALBEDO * u.wiper_light.rgb, 1.0);
        }
        if (meets_strip(p, d, ARM_HEIGHT, 0.0, u.wiper.x, ARM_HALF_WIDTH)) {
            return vec4<f32>(ARM_ALBEDO * u.wiper_light.rgb, 1.0);
        }
    }
    return vec4<f32>(lookup(p, d, wet, 0.0), 0.0);
}

// ----- the droplets (src/optics/caps.rs) --------------------------------------

struct CapHit {
    found: bool,
    centre: vec2<f32>,   // pane cm
    r: f32,
    z0: f32,
};

// The cap whose surface is highest at pane point (a, b), among those kept by
// the four texels around it: on S2, or (`inner`) on S1.
fn cap_at(ab: vec2<f32>, inner: bool) -> CapHit {
    var best: CapHit;
    best.found = false;
    var best_h = -1.0e30;
    let texel = u.optics.zw;
    let dims = vec2<i32>(u.sizes.zw);
    let base = vec2<i32>(floor(ab / texel - vec2<f32>(0.5)));
    for (var k = 0; k < 4; k = k + 1) {
        let q = clamp(base + vec2<i32>(k & 1, k >> 1u), vec2<i32>(0), dims - vec2<i32>(1));
        var c = textureLoad(caps, q, 0);
        if (inner) {
            c = textureLoad(caps_in, q, 0);
        }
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
        done = t1 <= 0.0 || !on_pane(to_pane(eye + t1 * d0));
    }

    for (var e = 0; e <= MAX_EVENTS && !done; e = e + 1) {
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
        let inner = INNER_CAPS && water;
        if (medium == AIR) {
            p = eye + t1 * d0;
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
                    if (disc >= 0.0 && t > 0.0 && t < t1) {
                        p = eye + t * d0;
                        nrm = normalize((p - centre) / h.r);
                        n2 = water_ior;
                        beyond = WATER_IN;
                        hit = h;
                    }
                }
            }
        } else if (medium == GLASS) {
            let dn = dot(dir, n);
            if (dn > 1e-7) {
                // S2: water if a cap stands here, else the air beyond.
                p = pos + ((thick - dot(pos, n)) / dn) * dir;
                let ab = to_pane(p);
                if (water && on_pane(ab)) {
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
                if (inner && on_pane(ab)) {
                    hit = cap_at(ab, true);
                }
                n2 = select(1.0, water_ior, hit.found);
                beyond = WATER_IN;
                out = !hit.found;
            } else {
                break;
            }
        } else if (INNER_CAPS && medium == WATER_IN) {
            // In a drop on S1: back into the glass, or out into the room.
            let centre = to_world(cap.centre, -cap.z0);
            let oc = pos - centre;
            let bq = dot(oc, dir);
            let cq = dot(oc, oc) - cap.r * cap.r;
            let t_sphere = -bq + sqrt(max(bq * bq - cq, 0.0));
            let dn = dot(dir, n);
            var t_plane = 3.0e38;
            if (dn > 1e-7) {
                t_plane = -dot(pos, n) / dn;
            }
            n1 = water_ior;
            if (t_plane < t_sphere) {
                p = pos + t_plane * dir;
                nrm = -n;
                n2 = glass_ior;
                beyond = GLASS;
            } else {
                p = pos + max(t_sphere, 0.0) * dir;
                nrm = -normalize((p - centre) / cap.r);
                n2 = 1.0;
                out = true;
            }
        } else {
            let centre = to_world(cap.centre, thick + cap.z0);
            let oc = pos - centre;
            let bq = dot(oc, dir);
            let cq = dot(oc, oc) - cap.r * cap.r;
            let t_sphere = -bq + sqrt(max(bq * bq - cq, 0.0));
            let dn = dot(dir, n);
            var t_plane = 3.0e38;
            if (dn < -1e-7) {
                t_plane = (thick - dot(pos, n)) / dn;
            }
            n1 = water_ior;
            if (t_plane < t_sphere) {
                // S2 from the water side: back into the glass.
                p = pos + t_plane * dir;
                nrm = n;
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
        if (c.reflected) {
            done = medium == AIR;
        } else if (out) {
            done = true;
        } else {
            if (beyond == WATER || beyond == WATER_IN) {
                cap = hit;
                wet = true;
            }
            medium = beyond;
        }
    }
    let last = see(pos, dir, water, wet);
    var out: Traced;
    out.c = vec4<f32>(colour + weight * last.rgb, max(select(0.0, 1.0, wet), last.w));
    out.pos = pos;
    out.dir = dir;
    return out;
}

// The sRGB curve, 1.055 c^(1/2.4) − 0.055 above the linear toe, fitted
// (minimax) in c and its square, fourth and eighth roots: within 0.012/255
// of the exact curve, and sqrt is cheap where pow is not (software
// rasterisers evaluate pow from exp2 and log2 for every lane).
fn encode_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let s1 = sqrt(max(c, vec3<f32>(0.0)));
    let s2 = sqrt(s1);
    let s3 = sqrt(s2);
    let hi = -0.017558932 * c + 0.64235139 * s1 + 0.71212825 * s2 - 0.33687768 * s3;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

fn primary_ray(pos: vec4<f32>) -> vec3<f32> {
    let size = u.sizes.xy;
    let x = (2.0 * pos.x / size.x - 1.0) * u.eye.w * u.right.w;
    let y = (1.0 - 2.0 * pos.y / size.y) * u.eye.w;
    return normalize(u.fwd.xyz + x * u.right.xyz + y * u.up.xyz);
}

fn shade(c: vec3<f32>) -> vec3<f32> {
    var o = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    if (u.fwd.w > 0.5) {
        o = encode_srgb(o);
    }
    return o;
}

@fragment
fn fs_dry(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(shade(trace(primary_ray(pos), false).rgb), 1.0);
}

struct DryOut {
    @location(0) dry: vec4<f32>,
    @location(1) wide: vec4<f32>,
};

// The pane without water, and what it shows gathered over the fog's cone
// where the ray leaves the glass (optics::Tracer::trace_cone).
@fragment
fn fs_dry_wide(@builtin(position) pos: vec4<f32>) -> DryOut {
    let t = trace_to(primary_ray(pos), false);
    var out: DryOut;
    out.dry = vec4<f32>(shade(t.c.rgb), 1.0);
    out.wide = vec4<f32>(shade(lookup(t.pos, t.dir, false, u.film.y)), 1.0);
    return out;
}

@fragment
fn fs_copy(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(dry, vec2<i32>(pos.xy), 0);
}

// The traced tiles' corners, in tiles from the top left.
@vertex
fn vs_tile(@location(0) corner: vec2<u32>) -> @builtin(position) vec4<f32> {
    let px = vec2<f32>(corner) * u.tile.x;
    return vec4<f32>(2.0 * px.x / u.sizes.x - 1.0, 1.0 - 2.0 * px.y / u.sizes.y, 0.0, 1.0);
}

@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let t = trace(primary_ray(pos), true);
    // The transparent layer: premultiplied, clear where the ray met no water.
    let a = select(1.0, t.w, u.half.w > 0.5);
    return vec4<f32>(shade(t.rgb) * a, a);
}

// The picture of the water alone: premultiplied linear colour, coverage in
// alpha, for the compose pass to blur (the pane out of focus) and lay over
// the pane without water.
@fragment
fn fs_layer(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let t = trace(primary_ray(pos), true);
    return vec4<f32>(clamp(t.rgb, vec3<f32>(0.0), vec3<f32>(1.0)) * t.w, t.w);
}

// ----- the lens at the pane, the mist and the fog (src/optics/compose.rs) -----

fn decode_srgb(c: vec3<f32>) -> vec3<f32> {
    return select(pow((c + vec3<f32>(0.055)) / 1.055, vec3<f32>(2.4)), c / 12.92, c <= vec3<f32>(0.04045));
}

// A texel of a target-format texture in linear light.
fn load_linear(t: texture_2d<f32>, px: vec2<i32>) -> vec3<f32> {
    let c = textureLoad(t, px, 0).rgb;
    if (u.fwd.w > 0.5) {
        return decode_srgb(c);
    }
    return c;
}

// Eye to pane, in order: the fog on S1 scatters part of the light, a share
// of it back from the room; behind it the water's picture, blurred by the
// lens's disc at the glass; between the drops the mist, tiny lenses whose
// rims show the room (Fig. 6 c, d) and whose middles a wide cone of what is
// behind; behind all the pane without water (the lens's disc at the
// cuboid already in it).
@fragment
fn fs_compose(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let px = vec2<i32>(pos.xy);
    let transparent = u.half.w > 0.5;
    var base = load_linear(dry, px);
    if (transparent) {
        base = vec3<f32>(0.0);
    }
    let d = primary_ray(pos);
    let n = u.pane_n.xyz;
    let dn = dot(d, n);
    let t1 = -dot(u.eye.xyz, n) / max(dn, 1e-6);
    let p1 = u.eye.xyz + t1 * d;
    let ab1 = to_pane(p1);
    let on = dn > 1e-6 && t1 > 0.0 && on_pane(ab1);
    // The lens's disc at the glass, in pixels.
    var level = 0.0;
    if (u.lens.x > 0.0 && dn > 1e-6 && t1 > 0.0) {
        level = clamp(level_for_disc(u.lens.x * abs(1.0 / u.lens.y - 1.0 / t1) * u.lens.z), 0.0, u.lens.w);
    }
    let w = textureSampleLevel(water_layer, face_sampler, pos.xy / u.sizes.xy, level);
    var c = base;
    var a = w.a;
    var fog = 0.0;
    if (on) {
        let wide_c = load_linear(wide, px);
        let pane_size = vec2<f32>(u.pane_u.w, u.pane_v.w);
        // The mist where the ray meets S2 after S1's refraction.
        let c1 = choose(d, -n, 1.0, u.optics.x);
        let p2 = p1 + (u.pane_n.w / max(dot(c1.dir, n), 1e-6)) * c1.dir;
        let mist = textureSampleLevel(film, face_sampler, to_pane(p2) / pane_size, 0.0).g;
        let mist_look = mix(wide_c, u.room.rgb, u.film.w);
        c = mix(base, mist_look, mist);
        a = a + (1.0 - a) * mist;
        fog = textureSampleLevel(film, face_sampler, ab1 / pane_size, 0.0).r;
        c = w.rgb + (1.0 - w.a) * c;
        if (transparent) {
            // Over a page only the room's light the fog sends back is drawn.
            c = c * (1.0 - fog) + fog * u.film.z * u.room.rgb;
            a = a * (1.0 - fog) + fog * u.film.z;
        } else {
            c = mix(c, mix(wide_c, u.room.rgb, u.film.z), fog);
        }
    } else {
        c = w.rgb + (1.0 - w.a) * c;
    }
    if (transparent) {
        return vec4<f32>(shade(c / max(a, 1e-4)) * a, a);
    }
    return vec4<f32>(shade(c), 1.0);
}
