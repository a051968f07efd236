//! `www/custom-elements.json` (the Custom Elements Manifest, schema 2.1.0),
//! from the parameter table and the lists of `pane::spec`.

use super::{default_of, defaults, param_doc, ts_type, value_json, EVENTS, FIELDS, METHODS, READONLY_FIELDS};
use crate::pane::param_table::{Scope, TABLE};
use serde_json::{json, Value};

/// `www/custom-elements.json` (schema 2.1.0).
pub fn manifest() -> String {
    let defaults = defaults();
    let text = |t: &str| json!({ "text": t });
    let attributes: Vec<Value> = TABLE
        .iter()
        .filter_map(|s| {
            let mut a = json!({
                "name": s.attribute?,
                "type": text(&ts_type(&s.kind)),
                "description": param_doc(s, &defaults),
            });
            if let Some(d) = default_of(&defaults, s.name) {
                a["default"] = value_json(d).into();
            }
            if s.scope == Scope::Params {
                a["fieldName"] = s.name.into();
            }
            Some(a)
        })
        .collect();
    let mut members: Vec<Value> = FIELDS
        .iter()
        .map(|f| {
            let mut field = json!({ "kind": "field", "name": f.name, "type": text(f.ts), "description": f.doc });
            if READONLY_FIELDS.contains(&f.name) {
                field["readonly"] = json!(true);
            }
            field
        })
        .collect();
    members.push(json!({
        "kind": "field", "name": "paramSpec", "static": true, "readonly": true,
        "type": text("readonly RainPaneParamSpec[]"),
        "description": "Every public parameter, for building controls.",
    }));
    members.extend(METHODS.iter().map(|m| {
        let parameters: Vec<Value> = m
            .args
            .iter()
            .map(|(n, t)| json!({ "name": n, "type": text(t) }))
            .collect();
        json!({
            "kind": "method", "name": m.name, "parameters": parameters,
            "return": { "type": text(m.ts) }, "description": m.doc,
        })
    }));
    let events: Vec<Value> = EVENTS
        .iter()
        .map(|e| json!({ "name": e.name, "type": text(&format!("CustomEvent<{}>", e.ts)), "description": e.doc }))
        .collect();
    let element = json!({ "name": "RainPaneElement", "module": "rain-pane.js" });
    let manifest = json!({
        "schemaVersion": "2.1.0",
        "readme": "README.md",
        "modules": [{
            "kind": "javascript-module",
            "path": "rain-pane.js",
            "declarations": [{
                "kind": "class",
                "name": "RainPaneElement",
                "tagName": "rain-pane",
                "customElement": true,
                "superclass": { "name": "HTMLElement" },
                "description": "Water droplets running down a glass pane (Kaneda, Kagawa and Yamashita), simulated and drawn with WebGPU or WebGL2.",
                "attributes": attributes,
                "members": members,
                "events": events,
            }],
            "exports": [
                { "kind": "js", "name": "RainPaneElement", "declaration": element },
                { "kind": "custom-element-definition", "name": "rain-pane", "declaration": element },
            ],
        }],
    });
    serde_json::to_string_pretty(&manifest).expect("a JSON value") + "\n"
}
