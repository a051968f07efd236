// Part of shaders/pane.wgsl (its uniforms and bindings are there): the
// picture in layers.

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
    var dn = dot(d, n);
    var t1 = -dot(u.eye.xyz, n) / max(dn, 1e-6);
    if (CURVED) {
        if (curved_on()) {
            t1 = slab_hit(u.eye.xyz, d, 0.0);
            dn = select(0.0, 1.0, t1 < NO_HIT);
        }
    }
    let p1 = u.eye.xyz + t1 * d;
    let ab1 = to_pane(p1);
    let on = (dn > 1e-6) & (t1 > 0.0) & on_pane(ab1);
    // The lens's disc at the glass, in pixels.
    var level = 0.0;
    if ((u.lens.x > 0.0) & (dn > 1e-6) & (t1 > 0.0)) {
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
        var c1 = choose(d, -n, 1.0, u.optics.x);
        var p2 = p1 + (u.pane_n.w / max(dot(c1.dir, n), 1e-6)) * c1.dir;
        if (CURVED) {
            if (curved_on()) {
                c1 = choose(d, -slab_normal(p1, 0.0), 1.0, u.optics.x);
                let t2 = slab_hit(p1, c1.dir, u.pane_n.w);
                p2 = p1 + select(0.0, t2, t2 < NO_HIT) * c1.dir;
            }
        }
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
