//! The WGSL sources as they ship: comments and indentation taken out (they
//! are half the shaders' bytes, and the wasm carries every shader), lines
//! kept, so naga's and the browser's messages still name a line. Written to
//! `OUT_DIR/shaders/`, where `render` includes them; every build, native
//! tests included, compiles the same text.

use std::path::Path;

fn strip(wgsl: &str) -> String {
    let mut out = String::with_capacity(wgsl.len() / 2);
    for line in wgsl.lines() {
        // WGSL has no string literals, so `//` always starts a comment.
        let code = line.split("//").next().unwrap_or("").trim();
        if !code.is_empty() {
            out.push_str(code);
            out.push('\n');
        }
    }
    out
}

fn walk(dir: &Path, rel: &Path, out: &Path) {
    for entry in std::fs::read_dir(dir).expect("shaders/ is readable") {
        let path = entry.expect("shaders/ is readable").path();
        let name = rel.join(path.file_name().expect("a file name"));
        if path.is_dir() {
            walk(&path, &name, out);
        } else if path.extension().is_some_and(|x| x == "wgsl") {
            let text = std::fs::read_to_string(&path).expect("a WGSL file is UTF-8");
            let to = out.join(&name);
            std::fs::create_dir_all(to.parent().expect("a folder")).expect("OUT_DIR is writable");
            std::fs::write(&to, strip(&text)).expect("OUT_DIR is writable");
        }
    }
}

fn main() {
    println!("cargo:rerun-if-changed=shaders");
    let out = Path::new(&std::env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("shaders");
    walk(Path::new("shaders"), Path::new(""), &out);
}
