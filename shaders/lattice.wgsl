// The teaching view: the lattice's mass as grey levels (Figs. 8–10) or the
// affinity field, computed on the CPU (src/lattice_view.rs) and shown here
// point for point, letterboxed to keep the lattice's aspect.

struct LatticeUniforms {
    // Target size (px), lattice size (points).
    sizes: vec4<f32>,
    // x: 1 to encode sRGB in the shader (non-sRGB targets).
    misc: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: LatticeUniforms;
@group(0) @binding(1) var lattice: texture_2d<f32>;

@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let target_size = u.sizes.xy;
    let grid = u.sizes.zw;
    let scale = min(target_size.x / grid.x, target_size.y / grid.y);
    let offset = (target_size - grid * scale) * 0.5;
    let q = (pos.xy - offset) / scale;
    var c = vec3<f32>(0.04, 0.05, 0.06);
    if (q.x >= 0.0 && q.y >= 0.0 && q.x < grid.x && q.y < grid.y) {
        c = textureLoad(lattice, vec2<i32>(floor(q)), 0).rgb;
    }
    if (u.misc.x > 0.5) {
        c = encode_srgb(c);
    }
    return vec4<f32>(c, 1.0);
}
