// Pass 1: the droplets' caps (eq. 9–10) drawn as quads (six vertices each,
// not instances: software rasterisers pay per instance) into a
// pane-space texture. Each texel keeps the cap whose surface is highest
// there (depth test on the height): that is the union of §2.3. The texel
// stores the cap's sphere relative to the texel's centre, so half floats
// would keep their precision: (centre − texel, r, z0).

struct CapsUniforms {
    // Pane size (cm) and texel size (cm) in a (across) and b (down).
    pane_texel: vec4<f32>,
    // x: height (cm) that maps to depth 0; y: how far beyond its footprint
    // a texel keeps a cap (cm): half a texel's diagonal at least, more where
    // the trace anti-aliases (src/optics/coverage.rs).
    misc: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: CapsUniforms;

struct VsOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) @interpolate(flat) cap: vec4<f32>,
};

@vertex
fn vs(@builtin(vertex_index) vi: u32, @location(0) cap: vec4<f32>) -> VsOut {
    // Two triangles covering the cap's shadow on S2, one texel wider.
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(-1.0, 1.0),
        vec2<f32>(-1.0, 1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
    );
    let r = cap.z;
    let z0 = cap.w;
    // Only the footprint on S2 is kept, widened by `misc.y` (the fragment
    // discards the rest, and rays meet a cap only through it), so the quad
    // need not cover more: every texel centre within that reach lies in
    // it, and the texels it covers are the pass's cost.
    // A bead past 90° (z0 > 0) keeps its texels out to its sphere's
    // shadow, where rays leaving S2 may meet its overhang.
    let foot = sqrt(max(r * r - z0 * z0, 0.0));
    let extent = max(foot + u.misc.y * 1.001, select(0.0, r * 1.001, z0 > 0.0));
    let p = cap.xy + corners[vi % 6u] * extent;
    var out: VsOut;
    out.pos = vec4<f32>(p.x / u.pane_texel.x * 2.0 - 1.0, 1.0 - p.y / u.pane_texel.y * 2.0, 0.0, 1.0);
    out.cap = cap;
    return out;
}

struct FsOut {
    @location(0) cap: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

@fragment
fn fs(in: VsOut) -> FsOut {
    let p = in.pos.xy * u.pane_texel.zw;
    let d = p - in.cap.xy;
    let d2 = dot(d, d);
    let r = in.cap.z;
    let z0 = in.cap.w;
    // Every texel nearest to a point of the footprint keeps a cap (the
    // trace reads one texel, the nearest): the footprint widened by half a
    // texel's diagonal, or as far as the anti-aliasing looks for the drop
    // that covers part of a pixel. Depths [0, ½] are the caps' surfaces over their
    // footprints, the highest winning (the union); (½, 1) the widening,
    // which only a texel no footprint covers keeps, for the footprint
    // whose edge is nearest. So a texel on a footprint's edge finds that
    // cap, not one whose surface merely overhangs it (θ > 90°), and two
    // caps tie only where their surfaces or edges meet exactly.
    let foot2 = max(r * r - z0 * z0, 0.0);
    let foot = sqrt(foot2);
    let widen = u.misc.y;
    let reach = max(foot + widen, select(0.0, r, z0 > 0.0));
    if (d2 > reach * reach) {
        discard;
    }
    var depth = 0.5 + 0.49 * clamp((sqrt(d2) - foot) / widen, 0.0, 1.0);
    if (d2 <= foot2) {
        let h = z0 + sqrt(max(r * r - d2, 0.0));
        depth = clamp(0.5 - 0.5 * h / u.misc.x, 0.0, 0.5);
    }
    var out: FsOut;
    out.cap = vec4<f32>(in.cap.xy - p, r, z0);
    out.depth = depth;
    return out;
}

// The tiles to draw again (src/render/caps.rs): cleared to no cap at the
// far depth, as the pass's clear leaves the whole texture. Corners in texels.
@vertex
fn vs_clear(@location(0) corner: vec2<f32>) -> @builtin(position) vec4<f32> {
    let p = corner * u.pane_texel.zw;
    return vec4<f32>(p.x / u.pane_texel.x * 2.0 - 1.0, 1.0 - p.y / u.pane_texel.y * 2.0, 0.0, 1.0);
}

@fragment
fn fs_clear() -> FsOut {
    var out: FsOut;
    out.cap = vec4<f32>(0.0);
    out.depth = 1.0;
    return out;
}
