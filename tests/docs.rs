//! The README and `docs/` against the tree: every file they name or link
//! exists, `docs/architecture.md` names every source file, and no history
//! ("issue N", "session", "tried and dropped") is told outside git and
//! `CHANGELOG.md`.
#![cfg(not(target_arch = "wasm32"))]

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn read(rel: &str) -> String {
    std::fs::read_to_string(root().join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// Files under `dir` (relative to the root) whose names end with one of `exts`.
fn tree(dir: &str, exts: &[&str]) -> Vec<String> {
    fn walk(base: &Path, dir: &Path, exts: &[&str], out: &mut Vec<String>) {
        let Ok(entries) = std::fs::read_dir(dir) else { return };
        for e in entries {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            if p.is_dir() {
                if !["node_modules", "pkg", "pkg-webgl", "pkg-decode", "vendor", "target"].contains(&name.as_str()) {
                    walk(base, &p, exts, out);
                }
            } else if exts.iter().any(|x| name.ends_with(x)) {
                out.push(p.strip_prefix(base).unwrap().to_string_lossy().replace('\\', "/"));
            }
        }
    }
    let mut out = Vec::new();
    walk(&root(), &root().join(dir), exts, &mut out);
    out.sort();
    out
}

/// The text between backticks, and the targets of Markdown links.
fn named(md: &str) -> (Vec<String>, Vec<String>) {
    let mut ticks = Vec::new();
    let mut in_fence = false;
    for line in md.lines() {
        if line.trim_start().starts_with("```") {
            in_fence = !in_fence;
            continue;
        }
        if in_fence {
            continue;
        }
        let mut parts = line.split('`');
        parts.next();
        while let Some(inside) = parts.next() {
            ticks.push(inside.to_string());
            parts.next();
        }
    }
    let mut links = Vec::new();
    let mut rest = md;
    while let Some(at) = rest.find("](") {
        rest = &rest[at + 2..];
        let end = rest.find(')').unwrap_or(rest.len());
        let target = rest[..end].split('#').next().unwrap().trim();
        if !target.is_empty() && !target.contains("://") && !target.starts_with("mailto:") {
            links.push(target.to_string());
        }
    }
    (ticks, links)
}

/// Where the tree's own top-level folders and files start a name.
const TOP: &[&str] = &[
    "src/", "tests/", "www/", "xtask/", "docs/", "shaders/", ".ci/", ".cargo/",
];
/// What the build makes, named by the docs but never committed.
const BUILT: &[&str] = &[
    "www/pkg",
    "www/vendor",
    "artifacts/",
    "target/",
    "xtask/wasm-opt/node_modules",
];

/// A backticked name that should be a path in the tree: starts with a
/// top-level folder, has no placeholders, spaces or globs.
fn tree_path(tick: &str) -> Option<&str> {
    let t = tick.trim();
    let plain = !t.contains(['<', '>', '*', ' ', '…', '(', '{']);
    (plain && TOP.iter().any(|top| t.starts_with(top)) && !BUILT.iter().any(|b| t.starts_with(b))).then_some(t)
}

fn missing_in(doc: &str) -> Vec<String> {
    let md = read(doc);
    let dir = Path::new(doc).parent().unwrap();
    let (ticks, links) = named(&md);
    let mut missing = Vec::new();
    for link in links {
        let p = root().join(dir).join(&link);
        if !p.exists() {
            missing.push(format!("{doc}: link {link}"));
        }
    }
    for t in ticks.iter().filter_map(|t| tree_path(t)) {
        let p = t.split(':').next().unwrap();
        if !root().join(p).exists() {
            missing.push(format!("{doc}: `{t}`"));
        }
    }
    missing
}

fn docs() -> Vec<String> {
    let mut d = vec!["README.md".to_string(), "xtask/package/README.md".to_string()];
    d.extend(tree("docs", &[".md"]));
    d
}

#[test]
fn every_file_the_readme_and_docs_name_exists() {
    let missing: Vec<String> = docs().iter().flat_map(|d| missing_in(d)).collect();
    assert!(missing.is_empty(), "named but not in the tree:\n{}", missing.join("\n"));
}

#[test]
fn the_architecture_names_every_source_file_and_only_files_that_exist() {
    let md = read("docs/architecture.md");
    let (ticks, _) = named(&md);
    let mut files = tree("src", &[".rs"]);
    files.extend(tree("shaders", &[".wgsl"]));
    files.extend(
        tree("www", &[".js", ".html", ".ts"])
            .into_iter()
            .filter(|f| !f.starts_with("www/stills")),
    );
    files.extend(tree("xtask/src", &[".rs"]));
    // A file is named by its path's tail (`pane/trace.wgsl`, `app/run.rs`),
    // its file name, or, inside a folder's list, its stem (`feeding`).
    let unnamed: Vec<&String> = files
        .iter()
        .filter(|f| {
            let name = f.rsplit('/').next().unwrap();
            let stem = name.split('.').next().unwrap();
            let said = |w: &str| w == name || w == stem || w.contains('/') && f.ends_with(w.trim_end_matches('/'));
            !["mod.rs", "lib.rs", "main.rs"].contains(&name) && !ticks.iter().any(|t| t.split([',', ' ']).any(said))
        })
        .collect();
    assert!(
        unnamed.is_empty(),
        "docs/architecture.md does not say where these live:\n{unnamed:#?}"
    );
    // And each file name it gives is a file somewhere in the tree.
    let all: Vec<String> = [
        tree("src", &[""]),
        tree("shaders", &[""]),
        tree("www", &[""]),
        tree("tests", &[""]),
        tree("xtask", &[""]),
    ]
    .concat();
    let exts = [".rs", ".wgsl", ".js", ".mjs", ".html", ".ts", ".json"];
    let ghosts: Vec<&String> = ticks
        .iter()
        .filter(|t| exts.iter().any(|x| t.ends_with(x)) && !t.contains(['<', '*', ' ']))
        .filter(|t| !all.iter().any(|f| f.ends_with(t.as_str())))
        .collect();
    assert!(
        ghosts.is_empty(),
        "docs/architecture.md names files that are not there:\n{ghosts:#?}"
    );
}

/// Words that tell the project's history, which belongs in git and the changelog.
fn history(text: &str) -> Vec<String> {
    let lower = text.to_lowercase();
    let mut found = Vec::new();
    for (n, line) in lower.lines().enumerate() {
        let words: Vec<&str> = line
            .split(|c: char| !c.is_alphanumeric() && c != '#')
            .filter(|w| !w.is_empty())
            .collect();
        for (i, w) in words.iter().enumerate() {
            let numbered = |s: &str| {
                s.trim_start_matches('#')
                    .chars()
                    .next()
                    .is_some_and(|c| c.is_ascii_digit())
            };
            let hit = (*w == "issue" || *w == "issues") && words.get(i + 1).is_some_and(|n| numbered(n))
                || *w == "session"
                || *w == "sessions"
                || w.starts_with('#') && (2..=3).contains(&w.len()) && w[1..].chars().all(|c| c.is_ascii_digit())
                || *w == "tried" && words.get(i + 1) == Some(&"and") && words.get(i + 2) == Some(&"dropped");
            if hit {
                found.push(format!("line {}: {}", n + 1, line.trim()));
                break;
            }
        }
    }
    found
}

#[test]
fn no_history_is_told_in_the_readme_docs_or_code() {
    let mut files = docs();
    files.extend(tree("src", &[".rs"]));
    files.extend(tree("shaders", &[".wgsl"]));
    files.extend(tree("www", &[".js", ".html", ".ts", ".css"]));
    let told: Vec<String> = files
        .iter()
        .flat_map(|f| history(&read(f)).into_iter().map(move |h| format!("{f} {h}")))
        .collect();
    assert!(
        told.is_empty(),
        "history outside git and CHANGELOG.md:\n{}",
        told.join("\n")
    );
}

#[test]
fn the_checks_catch_what_they_look_for() {
    assert_eq!(history("as in issue 12 we").len(), 1);
    assert_eq!(history("since #23's budgets").len(), 1);
    assert_eq!(history("This session moved it").len(), 1);
    assert_eq!(history("Tried and dropped: X").len(), 1);
    assert!(history("the issue is the rim; colour #fff; 3 sessionStorage").is_empty());
    let (ticks, links) = named("see [a](docs/x.md#y) and `src/sim/` and `a b`\n```\n`not`\n```\n");
    assert_eq!(links, ["docs/x.md"]);
    assert_eq!(ticks, ["src/sim/", "a b"]);
    assert_eq!(tree_path("www/pkg/rainpane.js"), None);
    assert_eq!(tree_path("src/pane/"), Some("src/pane/"));
}
