// Pass 1: the droplets' caps (eq. 9–10) drawn as instanced quads into a
// pane-space texture. Each texel keeps the cap whose surface is highest
// there (depth test on the height): that is the union of §2.3. The texel
// stores the cap's sphere relative to the texel's centre, so half floats
// would keep their precision: (centre − texel, r, z0).

struct CapsUniforms {
    // Pane size (cm) and texel size (cm) in a (across) and b (down).
    pane_texel: vec4<f32>,
    // x: height (cm) that maps to depth 0.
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
    let foot = sqrt(max(r * r - z0 * z0, 0.0));
    let extent = select(foot, r, z0 > 0.0) + max(u.pane_texel.z, u.pane_texel.w);
    let p = cap.xy + corners[vi] * extent;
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
    if (d2 > r * r - z0 * z0) {
        discard;
    }
    let h = z0 + sqrt(max(r * r - d2, 0.0));
    var out: FsOut;
    out.cap = vec4<f32>(in.cap.xy - p, r, z0);
    out.depth = clamp(1.0 - h / u.misc.x, 0.0, 1.0);
    return out;
}

// Pass 1b: coverage, a coarser pane-space mask of where any cap's footprint
// on S2 lies, grown by one of its texels so that the texel holding a point
// of a footprint is always marked. The view pass skips the trace where it
// is clear. misc.yz: the coverage texel (cm).

struct CoverOut {
    @builtin(position) pos: vec4<f32>,
};

@vertex
fn vs_cover(@builtin(vertex_index) vi: u32, @location(0) cap: vec4<f32>) -> CoverOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(-1.0, 1.0),
        vec2<f32>(-1.0, 1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
    );
    let foot = sqrt(max(cap.z * cap.z - cap.w * cap.w, 0.0));
    let p = cap.xy + corners[vi] * (vec2<f32>(foot) + u.misc.yz);
    var out: CoverOut;
    out.pos = vec4<f32>(p.x / u.pane_texel.x * 2.0 - 1.0, 1.0 - p.y / u.pane_texel.y * 2.0, 0.0, 1.0);
    return out;
}

@fragment
fn fs_cover() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0);
}
