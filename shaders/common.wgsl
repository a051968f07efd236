// What the full-screen shaders share (WGSL has no includes: the renderer
// puts this file before pane.wgsl, lattice.wgsl and mip.wgsl).

// One triangle covering the target.
@vertex
fn vs(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    let x = f32((vi << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(vi & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 0.0, 1.0);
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
