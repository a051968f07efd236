//! The crate's shape, checked from its sources: the layers' dependencies
//! point one way (decode ← optics, sim ← optics ← pane, optics ← render,
//! everything ← web; `src/decode` is the photo decoder's crate),
//! the browser and GPU crates stay in their layers, no two files import
//! each other round a circle, and files and functions stay a readable size.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The longest a file under `src/` may be, and a function in it, lines.
const MAX_FILE_LINES: usize = 600;
const MAX_FN_LINES: usize = 100;

/// Each layer and the layers it must not name.
const LAYERS: &[(&str, &[&str])] = &[
    ("decode", &["sim", "optics", "pane", "render", "web"]),
    ("sim", &["optics", "pane", "render", "web"]),
    ("optics", &["pane", "render", "web"]),
    ("pane", &["render", "web"]),
    ("render", &["pane", "web"]),
];

/// Crates only some layers (or modules, `decode::web`) may use: the browser
/// glue is the pane's `web` and the decoding worker's one call.
const CRATES: &[(&str, &[&str])] = &[
    ("wgpu", &["render", "web", "bin"]),
    ("wasm_bindgen", &["web", "decode::web"]),
    ("web_sys", &["web"]),
    ("js_sys", &["web", "decode::web"]),
];

struct File {
    path: PathBuf,
    /// Its module path, `["render", "caps_pass"]`.
    module: Vec<String>,
    /// Its text with comments, strings and characters blanked out.
    code: String,
    lines: usize,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn files() -> Vec<File> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    let mut paths = Vec::new();
    walk(&root(), &mut paths);
    paths.sort();
    paths
        .into_iter()
        .map(|path| {
            let rel = path.strip_prefix(root()).unwrap().with_extension("");
            let mut module: Vec<String> = rel.iter().map(|s| s.to_string_lossy().into_owned()).collect();
            if matches!(module.last().map(String::as_str), Some("mod" | "lib")) {
                module.pop();
            }
            let text = std::fs::read_to_string(&path).unwrap();
            File {
                lines: text.lines().count(),
                code: blank(&text),
                module,
                path,
            }
        })
        .collect()
}

/// `text` with its comments, string and character literals replaced by
/// spaces (line breaks kept), so braces and paths in them do not count.
fn blank(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let keep = |out: &mut String, ch: char| out.push(if ch == '\n' { '\n' } else { ' ' });
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                keep(&mut out, c[i]);
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            while i < c.len() && !(c[i] == '*' && c.get(i + 1) == Some(&'/')) {
                keep(&mut out, c[i]);
                i += 1;
            }
            out.push_str("  ");
            i += 2;
        } else if c[i] == 'r' && (next == Some('"') || next == Some('#')) && !c[i.saturating_sub(1)].is_alphanumeric() {
            let hashes = c[i + 1..].iter().take_while(|&&x| x == '#').count();
            if c.get(i + 1 + hashes) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            let close: String = std::iter::once('"')
                .chain(std::iter::repeat('#').take(hashes))
                .collect();
            let start = i;
            i += 2 + hashes;
            while i < c.len() && !c[i..].iter().collect::<String>().starts_with(&close) {
                i += 1;
            }
            i += close.len();
            for &ch in &c[start..i.min(c.len())] {
                keep(&mut out, ch);
            }
        } else if c[i] == '"' {
            keep(&mut out, c[i]);
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    keep(&mut out, c[i]);
                    i += 1;
                }
                keep(&mut out, c[i]);
                i += 1;
            }
            out.push(' ');
            i += 1;
        } else if c[i] == '\'' && (c.get(i + 2) == Some(&'\'') || next == Some('\\')) {
            // A character literal ('{', '\n', '\u{7f}'), not a lifetime.
            let end = (i + 1..c.len())
                .find(|&k| c[k] == '\'' && c[k - 1] != '\\' || k > i + 1 && c[k] == '\'' && c[k - 2] == '\\')
                .unwrap_or(i + 2);
            for &ch in &c[i..=end] {
                keep(&mut out, ch);
            }
            i = end + 1;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// The module paths `code` names: `use` trees and inline `crate::…` and
/// `super::…` paths, made absolute from `module` (`is_dir`: the file is a
/// `mod.rs`, so `super` is its parent's parent).
fn named_paths(code: &str, module: &[String], is_dir: bool) -> Vec<Vec<String>> {
    let mut paths = Vec::new();
    let words: Vec<&str> = code
        .split(|ch: char| !(ch.is_alphanumeric() || ch == '_' || ch == ':' || ch == '{' || ch == '}' || ch == ','))
        .filter(|w| !w.is_empty())
        .collect();
    // A `use` tree's braces may span words; join each use statement whole.
    let mut joined = Vec::new();
    let mut rest = code;
    while let Some(k) = rest.find("use ") {
        let before_ok = k == 0 || !rest.as_bytes()[k - 1].is_ascii_alphanumeric() && rest.as_bytes()[k - 1] != b'_';
        rest = &rest[k + 4..];
        if !before_ok {
            continue;
        }
        let end = rest.find(';').unwrap_or(rest.len());
        joined.push(rest[..end].split_whitespace().collect::<String>());
    }
    for tree in joined {
        expand(&tree, &mut Vec::new(), &mut paths);
    }
    for w in words {
        if w.starts_with("crate::") || w.starts_with("super::") {
            paths.push(w.split("::").map(String::from).collect());
        }
    }
    let base: Vec<String> = if is_dir {
        module.to_vec()
    } else {
        module[..module.len().saturating_sub(1)].to_vec()
    };
    paths
        .into_iter()
        .filter_map(|p| {
            let mut abs = match p.first().map(String::as_str) {
                Some("crate") => Vec::new(),
                Some("super") => base.clone(),
                Some("self") => module.to_vec(),
                _ => return None,
            };
            let mut segs = p.into_iter().skip(1).peekable();
            while segs.peek().map(String::as_str) == Some("super") {
                abs.pop();
                segs.next();
            }
            abs.extend(segs.filter(|s| !s.is_empty() && s != "self" && s != "*"));
            Some(abs)
        })
        .collect()
}

/// The paths of a `use` tree such as `super::{a::B, c::{D, E}}`.
fn expand(tree: &str, prefix: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    let tree = tree.trim_start_matches("::");
    if let Some(open) = tree.find('{') {
        let head: Vec<String> = tree[..open]
            .split("::")
            .filter(|s| !s.is_empty())
            .map(String::from)
            .collect();
        let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
        let n = prefix.len();
        prefix.extend(head);
        let mut depth = 0;
        let mut start = 0;
        for (k, ch) in inner.char_indices() {
            match ch {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    expand(&inner[start..k], prefix, out);
                    start = k + 1;
                }
                _ => {}
            }
        }
        expand(&inner[start..], prefix, out);
        prefix.truncate(n);
    } else if !tree.is_empty() {
        let name = tree.split(" as ").next().unwrap_or(tree);
        let mut p = prefix.clone();
        p.extend(name.split("::").filter(|s| !s.is_empty()).map(String::from));
        out.push(p);
    }
}

/// The file a module path lands in: its longest prefix that is a file.
fn resolve<'a>(path: &[String], by_module: &'a BTreeMap<Vec<String>, usize>) -> Option<&'a usize> {
    (0..=path.len()).rev().find_map(|n| by_module.get(&path[..n]))
}

#[test]
fn the_layers_depend_one_way_and_the_crates_stay_in_theirs() {
    let mut wrong = Vec::new();
    for f in files() {
        let Some(layer) = f.module.first() else { continue };
        let is_dir = f.path.file_name().is_some_and(|n| n == "mod.rs");
        let named = named_paths(&f.code, &f.module, is_dir);
        if let Some((_, banned)) = LAYERS.iter().find(|(l, _)| l == layer) {
            for p in &named {
                if p.first().is_some_and(|top| banned.contains(&top.as_str())) {
                    wrong.push(format!("{}: names {}", f.path.display(), p.join("::")));
                }
            }
        }
        for (krate, allowed) in CRATES {
            let used = f.code.contains(&format!("{krate}::"));
            let place = f.module.join("::");
            let inside = |a: &&str| *a == layer.as_str() || place == *a || place.starts_with(&format!("{a}::"));
            if used && !allowed.iter().any(inside) {
                wrong.push(format!("{}: uses {krate}", f.path.display()));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "dependencies against the layers:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn no_files_import_each_other_round_a_circle() {
    let files = files();
    let by_module: BTreeMap<Vec<String>, usize> =
        files.iter().enumerate().map(|(k, f)| (f.module.clone(), k)).collect();
    // Edges to a file's own ancestors do not count: a module may use what its
    // parent declares or re-exports, as the parent declares it.
    let mut edges: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); files.len()];
    for (k, f) in files.iter().enumerate() {
        let is_dir = f.path.file_name().is_some_and(|n| n == "mod.rs" || n == "lib.rs");
        for p in named_paths(&f.code, &f.module, is_dir) {
            if let Some(&t) = resolve(&p, &by_module) {
                if t != k && !f.module.starts_with(&files[t].module) {
                    edges[k].insert(t);
                }
            }
        }
    }
    // Tarjan's strongly connected components: any with two files or more is a circle.
    struct Scc<'a> {
        edges: &'a [BTreeSet<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        found: Vec<Vec<usize>>,
    }
    fn visit(s: &mut Scc, v: usize) {
        s.index[v] = Some(s.next);
        s.low[v] = s.next;
        s.next += 1;
        s.stack.push(v);
        s.on[v] = true;
        for &w in s.edges[v].clone().iter() {
            match s.index[w] {
                None => {
                    visit(s, w);
                    s.low[v] = s.low[v].min(s.low[w]);
                }
                Some(iw) if s.on[w] => s.low[v] = s.low[v].min(iw),
                _ => {}
            }
        }
        if Some(s.low[v]) == s.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on[w] = false;
                comp.push(w);
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                s.found.push(comp);
            }
        }
    }
    let n = files.len();
    let mut s = Scc {
        edges: &edges,
        index: vec![None; n],
        low: vec![0; n],
        on: vec![false; n],
        stack: Vec::new(),
        next: 0,
        found: Vec::new(),
    };
    for v in 0..n {
        if s.index[v].is_none() {
            visit(&mut s, v);
        }
    }
    let circles: Vec<String> = s
        .found
        .iter()
        .map(|c| {
            c.iter()
                .map(|&k| files[k].path.strip_prefix(root()).unwrap().display().to_string())
                .collect::<Vec<_>>()
                .join(" ↔ ")
        })
        .collect();
    assert!(
        circles.is_empty(),
        "files that import each other round a circle:\n{}",
        circles.join("\n")
    );
}

#[test]
fn files_and_functions_stay_a_readable_size() {
    let mut long = Vec::new();
    for f in files() {
        if f.lines > MAX_FILE_LINES {
            long.push(format!("{}: {} lines", f.path.display(), f.lines));
        }
        for (name, start, lines) in functions(&f.code) {
            if lines > MAX_FN_LINES {
                long.push(format!("{}:{start}: fn {name} is {lines} lines", f.path.display()));
            }
        }
    }
    assert!(
        long.is_empty(),
        "past {MAX_FILE_LINES} lines a file or {MAX_FN_LINES} a function:\n{}",
        long.join("\n")
    );
}

/// Each `fn` with a body in `code`: its name, first line and length in lines.
fn functions(code: &str) -> Vec<(String, usize, usize)> {
    let bytes = code.as_bytes();
    let mut out = Vec::new();
    let mut at = 0;
    while let Some(k) = code[at..].find("fn ") {
        let k = at + k;
        at = k + 3;
        if k > 0 && (bytes[k - 1].is_ascii_alphanumeric() || bytes[k - 1] == b'_') {
            continue;
        }
        let name: String = code[k + 3..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if name.is_empty() {
            continue;
        }
        // The body opens at the first `{` before any `;` (a declaration has none).
        let Some(open) = code[k..].find(['{', ';']).map(|o| k + o) else {
            continue;
        };
        if bytes[open] == b';' {
            continue;
        }
        let mut depth = 0i32;
        let mut end = open;
        for (o, b) in code[open..].bytes().enumerate() {
            match b {
                b'{' => depth += 1,
                b'}' => {
                    depth -= 1;
                    if depth == 0 {
                        end = open + o;
                        break;
                    }
                }
                _ => {}
            }
        }
        let line = |pos: usize| code[..pos].matches('\n').count() + 1;
        out.push((name, line(k), line(end) - line(k) + 1));
    }
    out
}

#[test]
fn the_checks_see_what_they_look_for() {
    // A circle, a function's length and a blanked string, on made-up code.
    let code = blank("fn a() {\n let s = \"{ fn b() {\";\n let c = '{';\n}\n// fn d() {\n");
    assert_eq!(functions(&code), vec![("a".to_string(), 1, 4)]);
    let m = vec!["render".to_string(), "caps_pass".to_string()];
    let named = named_paths(
        "use super::{caps_layer::{A, B}, Renderer};\nlet x = crate::sim::Params::new();",
        &m,
        false,
    );
    assert!(named.contains(&vec!["render".into(), "caps_layer".into(), "A".into()]));
    assert!(named.contains(&vec!["render".into(), "Renderer".into()]));
    assert!(named.contains(&vec!["sim".into(), "Params".into(), "new".into()]));
}
