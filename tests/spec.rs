//! The files made from the parameter table (`pane::spec`) are the ones in
//! the repository: `www/param-spec.js`, the types, the manifest and the
//! docs/api.md's parameter table. `RAINPANE_BLESS=1 cargo test --test spec` writes them.

use rainpane::pane::param_table::{Scope, TABLE};
use rainpane::pane::spec;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn bless() -> bool {
    std::env::var_os("RAINPANE_BLESS").is_some_and(|v| v != "0")
}

fn same(path: &str, want: &str) {
    let file = root().join(path);
    if bless() {
        std::fs::write(&file, want).unwrap();
        return;
    }
    let have = std::fs::read_to_string(&file).unwrap_or_default();
    assert!(
        have == want,
        "{path} is not what src/pane/param_table.rs and src/pane/spec.rs make: RAINPANE_BLESS=1 cargo test --test spec"
    );
}

const BEGIN: &str = "<!-- params:begin (made by tests/spec.rs from src/pane/param_table.rs) -->\n";
const END: &str = "<!-- params:end -->";

#[test]
fn the_made_files_are_up_to_date() {
    same("www/param-spec.js", &spec::param_spec_js());
    same("www/rain-pane.d.ts", &spec::dts());
    same("www/react.d.ts", &spec::react_dts());
    same("www/custom-elements.json", &spec::manifest());
    let api = std::fs::read_to_string(root().join("docs/api.md")).unwrap();
    let (a, rest) = api.split_once(BEGIN).expect("docs/api.md's params:begin marker");
    let (_, b) = rest.split_once(END).expect("docs/api.md's params:end marker");
    same("docs/api.md", &format!("{a}{BEGIN}{}{END}{b}", spec::readme_table()));
}

#[test]
fn every_parameter_has_a_doc_and_unique_names() {
    let mut seen = std::collections::HashSet::new();
    for s in TABLE {
        assert!(s.doc.len() > 10, "{}: doc", s.name);
        assert!(seen.insert(s.name), "{} twice", s.name);
        if let Some(a) = s.attribute {
            assert!(seen.insert(a) || a == s.name, "attribute {a} twice");
            assert_eq!(a, a.to_ascii_lowercase(), "attributes are lower case");
        }
        if let Some(u) = s.url {
            assert!(!u.is_empty());
        }
    }
    // The element's own are never setParams' (the table says which).
    assert!(TABLE.iter().any(|s| s.scope == Scope::Element));
}

#[test]
fn the_manifest_is_json_and_names_every_attribute() {
    let m: serde_json::Value = serde_json::from_str(&spec::manifest()).expect("the manifest is JSON");
    let class = &m["modules"][0]["declarations"][0];
    assert_eq!(class["tagName"], "rain-pane");
    let attributes: Vec<&str> = class["attributes"]
        .as_array()
        .expect("attributes")
        .iter()
        .map(|a| a["name"].as_str().expect("a name"))
        .collect();
    let table: Vec<&str> = TABLE.iter().filter_map(|s| s.attribute).collect();
    assert_eq!(attributes, table, "every attribute of the table, in its order");
    for a in class["attributes"].as_array().unwrap() {
        if let Some(d) = a["default"].as_str() {
            serde_json::from_str::<serde_json::Value>(d)
                .unwrap_or_else(|e| panic!("{}: default {d:?}: {e}", a["name"]));
        }
    }
}
