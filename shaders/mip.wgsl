// One mip level from the level above it: each texel the mean of the 2 × 2
// it covers, as optics' pyramids make them on the CPU (a live background's,
// the cuboid's faces', the water's picture). A bilinear sample at the
// block's centre is that mean (in linear light for sRGB textures).
//
// `fs` for a 2-D texture; `fs_layer` for one layer of the faces' array:
// WebGL2 cannot sample one layer of an array as a 2-D texture, so the
// array is sampled whole at the layer the uniform names.

@group(0) @binding(0) var src: texture_2d<f32>;
@group(0) @binding(1) var smp: sampler;
@group(0) @binding(2) var src_layers: texture_2d_array<f32>;
@group(0) @binding(3) var<uniform> layer: vec4<u32>;

@fragment
fn fs(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(src, 0));
    let uv = (2.0 * floor(pos.xy) + vec2<f32>(1.0)) / size;
    return textureSampleLevel(src, smp, uv, 0.0);
}

@fragment
fn fs_layer(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(src_layers, 0));
    let uv = (2.0 * floor(pos.xy) + vec2<f32>(1.0)) / size;
    return textureSampleLevel(src_layers, smp, uv, i32(layer.x), 0.0);
}
