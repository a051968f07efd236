//! `www/custom-elements.json` (the Custom Elements Manifest, schema 2.1.0),
//! from the parameter table and the lists of `pane::spec`.

use super::{default_of, defaults, js, param_doc, ts_type, value_json, EVENTS, FIELDS, METHODS};
use crate::pane::param_table::{Scope, TABLE};

/// `www/custom-elements.json` (schema 2.1.0).
pub fn manifest() -> String {
    let defaults = defaults();
    let attrs: Vec<_> = TABLE
        .iter()
        .filter_map(|s| {
            let a = s.attribute?;
            let default =
                default_of(&defaults, s.name).map_or("".into(), |d| format!(", \"default\": {}", js(&value_json(d))));
            let field = if s.scope == Scope::Params {
                format!(", \"fieldName\": {}", js(s.name))
            } else {
                String::new()
            };
            Some(format!(
                "            {{ \"name\": {}, \"type\": {{ \"text\": {} }}, \"description\": {}{default}{field} }}",
                js(a),
                js(&ts_type(&s.kind)),
                js(&param_doc(s, &defaults))
            ))
        })
        .collect();
    let mut members: Vec<_> = FIELDS
        .iter()
        .map(|fd| {
            format!(
                "            {{ \"kind\": \"field\", \"name\": {}, \"type\": {{ \"text\": {} }}, \"description\": {} }}",
                js(fd.name),
                js(fd.ts),
                js(fd.doc)
            )
        })
        .collect();
    members.push("            { \"kind\": \"field\", \"name\": \"paramSpec\", \"static\": true, \"readonly\": true, \"type\": { \"text\": \"readonly RainPaneParamSpec[]\" }, \"description\": \"Every public parameter, for building controls.\" }".into());
    for me in METHODS {
        let params: Vec<_> = me
            .args
            .iter()
            .map(|(n, t)| format!("{{ \"name\": {}, \"type\": {{ \"text\": {} }} }}", js(n), js(t)))
            .collect();
        members.push(format!(
            "            {{ \"kind\": \"method\", \"name\": {}, \"parameters\": [{}], \"return\": {{ \"type\": {{ \"text\": {} }} }}, \"description\": {} }}",
            js(me.name),
            params.join(", "),
            js(me.ts),
            js(me.doc)
        ));
    }
    let events: Vec<_> = EVENTS
        .iter()
        .map(|e| {
            format!(
                "            {{ \"name\": {}, \"type\": {{ \"text\": {} }}, \"description\": {} }}",
                js(e.name),
                js(&format!("CustomEvent<{}>", e.ts)),
                js(e.doc)
            )
        })
        .collect();
    format!(
        "{{\n  \"schemaVersion\": \"2.1.0\",\n  \"readme\": \"README.md\",\n  \"modules\": [\n    {{\n      \"kind\": \"javascript-module\",\n      \"path\": \"rain-pane.js\",\n      \"declarations\": [\n        {{\n          \"kind\": \"class\",\n          \"name\": \"RainPaneElement\",\n          \"tagName\": \"rain-pane\",\n          \"customElement\": true,\n          \"superclass\": {{ \"name\": \"HTMLElement\" }},\n          \"description\": \"Water droplets running down a glass pane (Kaneda, Kagawa and Yamashita), simulated and drawn with WebGPU or WebGL2.\",\n          \"attributes\": [\n{}\n          ],\n          \"members\": [\n{}\n          ],\n          \"events\": [\n{}\n          ]\n        }}\n      ],\n      \"exports\": [\n        {{ \"kind\": \"js\", \"name\": \"RainPaneElement\", \"declaration\": {{ \"name\": \"RainPaneElement\", \"module\": \"rain-pane.js\" }} }},\n        {{ \"kind\": \"custom-element-definition\", \"name\": \"rain-pane\", \"declaration\": {{ \"name\": \"RainPaneElement\", \"module\": \"rain-pane.js\" }} }}\n      ]\n    }}\n  ]\n}}\n",
        attrs.join(",\n"),
        members.join(",\n"),
        events.join(",\n")
    )
}
