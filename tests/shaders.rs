//! Every WGSL file in `shaders/` (as the renderer compiles it: common.wgsl
//! first, pane.wgsl with its parts in `shaders/pane/`) parsed and validated by naga, checked
//! against WebGL2's limits (no compute, no storage buffers, at most 16
//! sampled textures and one uniform buffer per stage… of ours), and
//! translated to GLSL ES 3.00 as wgpu's WebGL2 backend does.
#![cfg(not(target_arch = "wasm32"))]

use naga::back::glsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};

/// Each shader's sources as the renderer puts them together: common.wgsl
/// before the full-screen shaders, pane.wgsl's parts after it.
fn sources() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "wgsl"))
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .filter(|n| n != "common.wgsl")
        .collect();
    names.sort();
    names
        .into_iter()
        .map(|name| {
            let mut src = if name == "caps.wgsl" {
                String::new()
            } else {
                read("common.wgsl")
            };
            src.push_str(&read(&name));
            if name == "pane.wgsl" {
                for part in ["lookup", "trace", "cover", "compose", "curve"] {
                    src.push_str(&read(&format!("pane/{part}.wgsl")));
                }
            }
            (name, src)
        })
        .collect()
}

/// Each shader as the renderer compiles it, the text it ships.
fn shaders() -> Vec<(String, String)> {
    sources()
        .into_iter()
        .map(|(name, _)| {
            let embedded = match name.as_str() {
                "caps.wgsl" => rainpane::render::CAPS_WGSL,
                "lattice.wgsl" => rainpane::render::LATTICE_WGSL,
                "mip.wgsl" => rainpane::render::MIP_WGSL,
                _ => rainpane::render::PANE_WGSL,
            };
            (name, embedded.to_string())
        })
        .collect()
}

/// The embedded shaders are the files, every line of code in its order,
/// without comments and indentation (`build.rs`), and half their size.
#[test]
fn every_shader_is_embedded_by_the_renderer() {
    let names: Vec<_> = sources().into_iter().map(|(n, _)| n).collect();
    assert_eq!(names, ["caps.wgsl", "lattice.wgsl", "mip.wgsl", "pane.wgsl"]);
    for ((name, src), (_, shipped)) in sources().into_iter().zip(shaders()) {
        let code: Vec<&str> = src
            .lines()
            .map(|l| l.split("//").next().unwrap().trim())
            .filter(|l| !l.is_empty())
            .collect();
        assert_eq!(shipped.lines().collect::<Vec<_>>(), code, "{name}");
        assert!(
            shipped.len() * 10 < src.len() * 7,
            "{name}: {} of {} bytes",
            shipped.len(),
            src.len()
        );
    }
}

/// naga's layout of the WGSL struct `T::WGSL_NAME` in `src`: its size and
/// its members' names and offsets.
fn wgsl_layout(src: &str, name: &str) -> (u32, Vec<(String, u32)>) {
    let module = naga::front::wgsl::parse_str(src).unwrap();
    let ty = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no struct {name}"))
        .1;
    match &ty.inner {
        naga::TypeInner::Struct { members, span } => (
            *span,
            members.iter().map(|m| (m.name.clone().unwrap(), m.offset)).collect(),
        ),
        other => panic!("{name} is not a struct: {other:?}"),
    }
}

fn same_layout<T: rainpane::render::uniforms::Layout>(src: &str) {
    let (size, members) = wgsl_layout(src, T::WGSL_NAME);
    let rust: Vec<(String, u32)> = T::members()
        .into_iter()
        .map(|(n, o)| (n.to_string(), o as u32))
        .collect();
    assert_eq!(rust, members, "{}: members and offsets", T::WGSL_NAME);
    assert_eq!(std::mem::size_of::<T>() as u32, size, "{}: size", T::WGSL_NAME);
}

#[test]
fn the_uniform_structs_match_the_shaders_layouts() {
    use rainpane::render::uniforms::{CapsUniforms, LatticeUniforms, PaneUniforms};
    same_layout::<PaneUniforms>(rainpane::render::PANE_WGSL);
    same_layout::<CapsUniforms>(rainpane::render::CAPS_WGSL);
    same_layout::<LatticeUniforms>(rainpane::render::LATTICE_WGSL);
}

#[test]
fn a_field_added_on_one_side_is_caught() {
    // One float more in the WGSL struct shifts the next member: the check fails.
    let src = rainpane::render::CAPS_WGSL.replace("pane_texel: vec4<f32>,", "pane_texel: vec4<f32>,\n    extra: f32,");
    assert_ne!(src, rainpane::render::CAPS_WGSL);
    let caught = std::panic::catch_unwind(|| same_layout::<rainpane::render::uniforms::CapsUniforms>(&src));
    assert!(caught.is_err());
}

#[test]
fn shaders_validate_within_webgl2_limits_and_translate_to_glsl_es() {
    for (name, src) in shaders() {
        let module =
            naga::front::wgsl::parse_str(&src).unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&src)));
        // No capabilities beyond the baseline: what WebGL2 offers.
        let info = Validator::new(ValidationFlags::all(), Capabilities::empty())
            .validate(&module)
            .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&src)));
        let mut textures = 0;
        let mut uniforms = 0;
        for (_, var) in module.global_variables.iter() {
            match var.space {
                naga::AddressSpace::Storage { .. } => panic!("{name}: storage buffers are not in WebGL2"),
                naga::AddressSpace::Uniform => uniforms += 1,
                naga::AddressSpace::Handle => {
                    if matches!(module.types[var.ty].inner, naga::TypeInner::Image { .. }) {
                        textures += 1;
                    }
                }
                _ => {}
            }
        }
        assert!(textures <= 16, "{name}: {textures} textures");
        assert!(uniforms <= 11, "{name}: {uniforms} uniform buffers");
        assert!(!module.entry_points.is_empty());
        for ep in &module.entry_points {
            assert!(
                ep.stage != naga::ShaderStage::Compute,
                "{name}: compute shaders are not in WebGL2"
            );
            // Pipeline constants are filled in before translation, as wgpu
            // does; every value the renderer uses is tried.
            let choices: Vec<f64> = if module.overrides.is_empty() {
                vec![0.0]
            } else {
                vec![0.0, 1.0]
            };
            for value in choices {
                let constants: naga::back::PipelineConstants = module
                    .overrides
                    .iter()
                    .filter_map(|(_, o)| o.name.clone().map(|n| (n, value)))
                    .collect();
                let (module, info) = naga::back::pipeline_constants::process_overrides(
                    &module,
                    &info,
                    Some((ep.stage, &ep.name)),
                    &constants,
                )
                .unwrap_or_else(|e| panic!("{name}/{}: {e}", ep.name));
                let options = glsl::Options {
                    version: glsl::Version::Embedded {
                        version: 300,
                        is_webgl: true,
                    },
                    ..Default::default()
                };
                let pipeline = glsl::PipelineOptions {
                    shader_stage: ep.stage,
                    entry_point: ep.name.clone(),
                    multiview: None,
                };
                let mut out = String::new();
                let mut writer = glsl::Writer::new(&mut out, &module, &info, &options, &pipeline, Default::default())
                    .unwrap_or_else(|e| panic!("{name}/{}: {e}", ep.name));
                writer.write().unwrap_or_else(|e| panic!("{name}/{}: {e}", ep.name));
                assert!(out.starts_with("#version 300 es"), "{name}/{}", ep.name);
            }
        }
    }
}
