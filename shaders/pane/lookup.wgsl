// Part of shaders/pane.wgsl (its uniforms and bindings are there): what a
// ray sees where it leaves, Snell and Fresnel at the interfaces, the
// cuboid and its mip levels, a video background, the wiper blades.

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

// A video background seen along unit direction d from the eye (cuboid
// frame), gathered over a disc `texels` across: optics::backgrounds::
// PhotoLook::colour_gathered, the mip levels for its pyramid.
fn video_photo(d: vec3<f32>, texels: f32) -> vec3<f32> {
    var xy: vec2<f32>;
    if (d.z > 1e-4) {
        xy = d.xy / d.z / u.video.xy;
    } else {
        xy = d.xy / max(length(d.xy), 1e-6) * 1e4;
    }
    let out = max(max(abs(xy.x) - 1.0, abs(xy.y) - 1.0), 0.0);
    let uv = vec2<f32>(0.5 + 0.5 * clamp(xy.x, -1.0, 1.0), 0.5 - 0.5 * clamp(xy.y, -1.0, 1.0));
    let level = clamp(max(log2(1.0 + 16.0 * out), level_for_disc(texels)), 0.0, u.video.z);
    let c = textureSampleLevel(video, face_sampler, uv, level).rgb;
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
// cone of that angle from p (the fog's scattering); anti-aliased, over the
// pixel's beam too (x its width at p, cm; y its spread, rad: trace.rs's
// Beam), the two discs adding as variances.
fn lookup(p: vec3<f32>, d: vec3<f32>, wet: bool, cone: f32, beam: vec2<f32>) -> vec3<f32> {
    let o = vec3<f32>(dot(p, u.right.xyz), dot(p, u.up.xyz), dot(p, u.fwd.xyz));
    let dd = vec3<f32>(dot(d, u.right.xyz), dot(d, u.up.xyz), dot(d, u.fwd.xyz));
    let half = u.half.xyz;
    let tx = exit_t(o.x, dd.x, half.x);
    let ty = exit_t(o.y, dd.y, half.y);
    let tz = exit_t(o.z, dd.z, half.z);
    let t = max(min(tx, min(ty, tz)), 0.0);
    // The disc gathered at the cuboid, cm.
    var disc = cone * t;
    if (LENS && ((cone <= 0.0) & !wet & (u.lens.x > 0.0))) {
        let z = length(p - u.eye.xyz) + t;
        disc = u.lens.x * abs(z / u.lens.y - 1.0);
    }
    if (ANTIALIAS) {
        // A box of width w as the disc of the same variance (BOX_AS_DISC).
        let w = 1.1547005 * (beam.x + beam.y * t);
        disc = select(disc, sqrt(disc * disc + w * w), w > 0.0);
    }
    if (VIDEO && u.video.w > 0.5) {
        // What the eye sees at the point of the cuboid the ray reaches.
        let to = o + t * dd - u.video_eye.xyz;
        return video_photo(normalize(to), disc / length(to) * u.video_eye.w);
    }
    let q = (o + t * dd) / half;
    // The face and its (s, t), as cuboid::intersect: the branches only
    // choose, so there is one sampling site.
    var k = 5;
    var st = vec2<f32>((1.0 - q.x) * 0.5, (1.0 - q.y) * 0.5);
    if ((tz <= tx) & (tz <= ty)) {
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
    // LENS spelt out: without it disc is 0 · t, which a compiler may not fold
    // (t could be infinite), so the blurred path would stay in the pinhole's.
    if ((LENS | ANTIALIAS | (cone > 0.0)) & (disc > 0.0)) {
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

// How much of a box `w` across about pane point ab lies on blade k's strip
// from radius r0 to r1: each edge's share as a straight edge's, multiplied
// (wipers::strip_cover); for w 0, 1 on the strip and 0 off it.
fn strip_share(k: i32, ab: vec2<f32>, r0: f32, r1: f32, half_width: f32, w: f32) -> f32 {
    let bl = u.wipers[k];
    let dir = vec2<f32>(bl.z, -bl.w);
    let rel = ab - bl.xy;
    let along = dot(rel, dir);
    let across = -rel.x * dir.y + rel.y * dir.x;
    let inside = vec2<f32>(half_width - abs(across), min(along - r0, r1 - along));
    if (w <= 0.0) {
        return select(0.0, 1.0, all(inside >= vec2<f32>(0.0)));
    }
    let e = clamp(vec2<f32>(0.5) + inside / w, vec2<f32>(0.0), vec2<f32>(1.0));
    return e.x * e.y;
}

// How much of the ray's beam from p along d, on its way out of the glass,
// the strips `height` above S2 from r0 to r1 cover where it crosses their
// plane (any blade's: the most of them).
fn meets_strip(p: vec3<f32>, d: vec3<f32>, height: f32, r0: f32, r1: f32, half_width: f32, beam: vec2<f32>) -> f32 {
    let n = u.pane_n.xyz;
    let dn = dot(d, n);
    let plane = u.pane_n.w + height;
    let pn = dot(p, n);
    var t = (plane - pn) / dn;
    if (CURVED && curved_on()) {
        // The strips follow the curve, their height above S2.
        t = slab_hit(p, d, plane);
        if ((slab_height(p) > plane) | (t >= NO_HIT)) {
            return 0.0;
        }
    } else if ((dn <= 1e-6) | (pn > plane)) {
        return 0.0;
    }
    let ab = to_pane(p + t * d);
    let w = beam.x + beam.y * t;
    var share = 0.0;
    for (var k = 0; k < i32(u.wiper.z); k = k + 1) {
        share = max(share, strip_share(k, ab, r0, r1, half_width, w));
    }
    return share;
}

// What the ray from p along d sees: the blades where it meets them leaving
// the glass (never in the pane without water: the blades move every
// frame), over its beam, else the cuboid; w how much of the beam the
// blades cover (opaque in the transparent layer).
fn see(p: vec3<f32>, d: vec3<f32>, water: bool, wet: bool, beam: vec2<f32>) -> vec4<f32> {
    var blade = vec3<f32>(0.0);
    var share = 0.0;
    if (WIPERS && (water & (u.wiper.z > 0.5) & (height_of(p) >= 0.5 * u.pane_n.w))) {
        // The rubber, nearer the glass, covers the arm.
        let rubber = meets_strip(p, d, RUBBER_HEIGHT, u.wiper.x - u.wiper.y, u.wiper.x, RUBBER_HALF_WIDTH, beam);
        let arm = meets_strip(p, d, ARM_HEIGHT, 0.0, u.wiper.x, ARM_HALF_WIDTH, beam);
        blade = (rubber * RUBBER_ALBEDO + (1.0 - rubber) * arm * ARM_ALBEDO) * u.wiper_light.rgb;
        share = rubber + (1.0 - rubber) * arm;
        if (share >= 1.0) {
            return vec4<f32>(blade, 1.0);
        }
    }
    return vec4<f32>(blade + (1.0 - share) * lookup(p, d, wet, 0.0, beam), share);
}
