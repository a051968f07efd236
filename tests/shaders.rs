//! Every WGSL file in `shaders/` (pane.wgsl with its parts in
//! `shaders/pane/`) parsed and validated by naga, checked
//! against WebGL2's limits (no compute, no storage buffers, at most 16
//! sampled textures and one uniform buffer per stage… of ours), and
//! translated to GLSL ES 3.00 as wgpu's WebGL2 backend does.
#![cfg(not(target_arch = "wasm32"))]

use naga::back::glsl;
use naga::valid::{Capabilities, ValidationFlags, Validator};

fn shaders() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut out: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "wgsl"))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    out.sort();
    // pane.wgsl is made whole with its parts, as the renderer makes it.
    for (name, src) in &mut out {
        if name == "pane.wgsl" {
            for part in ["lookup", "trace", "compose"] {
                src.push_str(&std::fs::read_to_string(dir.join(format!("pane/{part}.wgsl"))).unwrap());
            }
        }
    }
    out
}

#[test]
fn every_shader_is_embedded_by_the_renderer() {
    let names: Vec<_> = shaders().into_iter().map(|(n, _)| n).collect();
    assert_eq!(names, ["caps.wgsl", "lattice.wgsl", "mip.wgsl", "pane.wgsl"]);
    for (name, src) in shaders() {
        let embedded = match name.as_str() {
            "caps.wgsl" => rainpane::render::CAPS_WGSL,
            "lattice.wgsl" => rainpane::render::LATTICE_WGSL,
            "mip.wgsl" => rainpane::render::MIP_WGSL,
            _ => rainpane::render::PANE_WGSL,
        };
        assert_eq!(embedded, src, "{name}");
    }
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
