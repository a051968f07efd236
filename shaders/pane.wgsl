// The view through the pane by the paper's extended environment mapping
// (§3): per pixel the ray of Fig. 6 is traced through the slab and the
// droplet found in the caps texture, and its colour is looked up in the
// cuboid of background textures (§3.3).
//
// This is src/optics/trace.rs, step for step; the CPU reference is what it
// is tested against. This file holds the uniforms, the bindings and the
// entry points; the renderer appends its parts (WGSL has no includes):
// shaders/pane/lookup.wgsl (what a ray sees: Fresnel, the cuboid, the
// wipers), shaders/pane/trace.wgsl (the droplets and the ray of Fig. 6),
// shaders/pane/cover.wgsl (anti-aliasing: a droplet's share of a pixel),
// shaders/pane/compose.wgsl (the picture in layers), shaders/pane/curve.wgsl
// (curved glass: the slab's two quadrics and the lattice on them), after
// shaders/common.wgsl (the full-screen `vs`, `encode_srgb`). The draws:
// - `fs_dry` (or `fs_dry_wide`, with the fog's cone too), only when the
//   view, the scene or the size change: the pane without water;
// - `fs_s2` with it on curved glass: each pixel's way to S2, where `fs`
//   and `fs_layer` take the ray up;
// - `vs_span` + `fs`, every frame: the full trace over the screen spans
//   whose rays can meet water (src/optics/footprints.rs chooses them), so
//   a frame's cost follows the water on the pane, not the canvas's size;
// - `vs_span` + `fs_copy`, every frame: that texture over the rest;
// - with the lens out of focus at the glass, or fog or mist: `fs_layer`
//   over the spans into the water's picture, then `fs_compose` full screen.
// Within WebGL2's limits: no storage buffers, nine sampled textures, one
// uniform buffer, textureSampleLevel only (the faces are sampled in
// non-uniform control flow).

struct PaneUniforms {
    eye: vec4<f32>,      // xyz eye (cm); w tan(fov_y / 2)
    right: vec4<f32>,    // xyz camera right; w aspect
    up: vec4<f32>,       // xyz camera up; w 1 = anti-aliased (with ANTIALIAS)
    fwd: vec4<f32>,      // xyz camera forward; w 1 = encode sRGB in the shader
    pane_u: vec4<f32>,   // xyz across the pane; w pane width (cm)
    pane_v: vec4<f32>,   // xyz down the slope; w pane height (cm)
    pane_n: vec4<f32>,   // xyz outward normal; w thickness (cm)
    optics: vec4<f32>,   // x glass ior, y water ior, zw caps texel size (cm)
    half: vec4<f32>,     // xyz cuboid half extents (camera frame, cm); w 1 = transparent where dry
    sizes: vec4<f32>,    // xy target size (px), zw caps texture size (texels)
    face_sizes: array<vec4<f32>, 3>, // per face (w, h) in texels, two a vec4
    face_layer: vec4<f32>,           // xy the layers' size (texels)
    wipers: array<vec4<f32>, 2>,     // per blade: xy pivot (pane cm), zw cos and sin of its angle
    wiper: vec4<f32>,                // x pivot to tip (cm), y rubber length (cm), z blades (0 = none)
    wiper_light: vec4<f32>,          // rgb the sky's light on the blades (linear)
    video: vec4<f32>,                // a video background: x tan(fov_x / 2), y tan(fov_y / 2), z last mip level, w 1 = on
    video_eye: vec4<f32>,            // xyz the eye in the cuboid's frame; w the video texels per radian
    lens: vec4<f32>,                 // x aperture (cm, 0 = pinhole), y focus (cm), z pixels per radian, w the water picture's last level
    film: vec4<f32>,                 // x 1 = fog or mist on, y the fog's cone (rad), z the fog's backscatter share, w the mist's rim share
    room: vec4<f32>,                 // rgb the room's light on the glass (linear)
    face_last: array<vec4<f32>, 2>,  // per face its last mip level
    curve: vec4<f32>,                // curved glass: x S2's ring radius (cm, 0 = flat), y its meridian radius (0 = a cylinder), z 1 = rings down the pane
    surround: vec4<f32>,             // rgb what the eye sees beside the glass (linear: a car's body); w 1 = there is one
};

@group(0) @binding(0) var<uniform> u: PaneUniforms;
@group(0) @binding(1) var caps: texture_2d<f32>;
// The six faces, one a layer in `Face` order (right, left, top, bottom,
// front, back), each in its layer's corner at its own size.
@group(0) @binding(2) var faces: texture_2d_array<f32>;
@group(0) @binding(3) var face_sampler: sampler;
// The pane without water, from `fs_dry`.
@group(0) @binding(4) var dry: texture_2d<f32>;
// A video background (src/render/video.rs), with its mip levels; a stand-in
// texel when there is none.
@group(0) @binding(5) var video: texture_2d<f32>;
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
// Curved glass: each pixel's dry ray as far as S2 (`fs_s2`), where the
// spans' trace takes it up (FROM_S2); a stand-in texel else.
@group(0) @binding(10) var s2_start: texture_2d<f32>;

const MAX_EVENTS: i32 = 8;

// RayRule::FresnelBlend, else the paper's rule: a pipeline constant, not a
// uniform, so that the paper's rule carries no blend look-ups at all
// (software rasterisers would run them for every masked-off lane).
override FRESNEL_BLEND: bool = false;
// Droplets on S1 (caps_in): a pipeline constant too, so that a pane with
// none pays nothing for their code (software rasterisers slowed by half with
// it as a uniform branch never taken).
override INNER_CAPS: bool = false;
// The same for a video background, the lens's blur of dry rays and the
// wiper blades (src/render/trace_pipelines.rs): true leaves them to the uniforms.
override VIDEO: bool = true;
override LENS: bool = true;
override WIPERS: bool = true;
// Beads past 90° (z0 > 0), whose spheres overhang the glass beyond their
// footprints: a ray leaving S2 under one may meet it from below.
override OVERHANG: bool = false;
// Anti-aliased (optics::Sampling::Covered) where u.up.w says so: false
// leaves its code out, as one ray through each pixel's centre.
override ANTIALIAS: bool = true;
// Curved glass (shaders/pane/curve.wgsl) where u.curve.x says so: false
// leaves its code out, the flat slab's planes alone.
override CURVED: bool = true;
// Curved glass whose meridian curves too (a windshield, u.curve.y): false
// leaves the ellipse's code out (a cylinder's meridian is straight).
override CROWN: bool = true;
// Curved glass's spans begin at S2 from `s2_start` (a float32 texture the
// device can draw into; one ray a pixel, through its centre): the two
// quadric meetings and the lattice point a pixel's ray reaches S2 by are
// the same, water or not, frame after frame.
override FROM_S2: bool = false;

// The primary ray through the point `xy` of the target (pixels).
fn ray_at(xy: vec2<f32>) -> vec3<f32> {
    let size = u.sizes.xy;
    let x = (2.0 * xy.x / size.x - 1.0) * u.eye.w * u.right.w;
    let y = (1.0 - 2.0 * xy.y / size.y) * u.eye.w;
    return normalize(u.fwd.xyz + x * u.right.xyz + y * u.up.xyz);
}

fn primary_ray(pos: vec4<f32>) -> vec3<f32> {
    return ray_at(pos.xy);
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
    return vec4<f32>(shade(trace(primary_ray(pos), false, footprint()).rgb), 1.0);
}

struct DryOut {
    @location(0) dry: vec4<f32>,
    @location(1) wide: vec4<f32>,
};

// The pane without water, and what it shows gathered over the fog's cone
// where the ray leaves the glass (optics::Tracer::trace_cone).
@fragment
fn fs_dry_wide(@builtin(position) pos: vec4<f32>) -> DryOut {
    let t = trace_to(primary_ray(pos), false, footprint(), NO_START);
    var out: DryOut;
    out.dry = vec4<f32>(shade(t.c.rgb), 1.0);
    out.wide = vec4<f32>(shade(lookup(t.pos, t.dir, false, u.film.y, vec2<f32>(0.0))), 1.0);
    return out;
}

// Curved glass: where each pixel's dry ray meets S1 and S2 (`s2_way`),
// drawn with the pane without water.
@fragment
fn fs_s2(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(s2_way(primary_ray(pos)), 0.0, 0.0);
}

@fragment
fn fs_copy(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(dry, vec2<i32>(pos.xy), 0);
}

// The corners of the traced spans and of the gaps between them, in pixels
// from the top left.
@vertex
fn vs_span(@location(0) corner: vec2<u32>) -> @builtin(position) vec4<f32> {
    let px = vec2<f32>(corner);
    return vec4<f32>(2.0 * px.x / u.sizes.x - 1.0, 1.0 - 2.0 * px.y / u.sizes.y, 0.0, 1.0);
}

@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let s = sample_pixel(pos);
    var c = s.c.rgb;
    // The transparent layer: premultiplied, clear where the ray met no
    // water (and beside the part of the pixel a droplet covers).
    var a = 1.0;
    if (u.half.w > 0.5) {
        a = s.c.w * s.share;
    } else if (ANTIALIAS & (s.share < 1.0)) {
        c = s.share * clamp(c, vec3<f32>(0.0), vec3<f32>(1.0)) + (1.0 - s.share) * dry_at(pos);
    }
    return vec4<f32>(shade(c) * a, a);
}

// The picture of the water alone: premultiplied linear colour, coverage in
// alpha, for the compose pass to blur (the pane out of focus) and lay over
// the pane without water.
@fragment
fn fs_layer(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let s = sample_pixel(pos);
    let a = s.c.w * s.share;
    return vec4<f32>(clamp(s.c.rgb, vec3<f32>(0.0), vec3<f32>(1.0)) * a, a);
}
