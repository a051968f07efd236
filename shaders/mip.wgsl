// One mip level of a live background (a video frame, the webcam, a page
// element) from the level above it: each texel the mean of the 2 × 2 it
// covers, as optics::backgrounds' pyramid for a photo. A bilinear sample at
// the block's centre is that mean (in linear light: the texture is sRGB).

@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var smp: sampler;

@vertex
fn vs(@builtin(vertex_index) vi: u32) -> @builtin(position) vec4<f32> {
    let x = f32((vi << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(vi & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 0.0, 1.0);
}

@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(src, 0));
    let uv = (2.0 * floor(pos.xy) + vec2<f32>(1.0)) / size;
    return textureSampleLevel(src, smp, uv, 0.0);
}
