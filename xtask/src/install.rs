//! Installing what is missing, each step skipped where it is done: the
//! wasm target, wasm-bindgen-cli and geckodriver from crates.io, Debian's
//! packages with apt (browsers, drivers, Xvfb, Mesa, lavapipe), Node.js and
//! the end-to-end suite's npm packages.

use std::path::{Path, PathBuf};
use std::process::Command;

use super::{cargo, output, root, run, Result, WASM_BINDGEN_VERSION, WASM_TARGET};

fn is_root() -> bool {
    output(Command::new("id").arg("-u")).is_some_and(|s| s.trim() == "0")
}

pub(crate) fn ensure_wasm_target() -> Result {
    let installed = output(Command::new("rustup").args(["target", "list", "--installed"])).unwrap_or_default();
    if installed.lines().any(|l| l.trim() == WASM_TARGET) {
        return Ok(());
    }
    run(Command::new("rustup").args(["target", "add", WASM_TARGET]))
}

pub(crate) fn cargo_bin(name: &str) -> PathBuf {
    let home = std::env::var("CARGO_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|_| PathBuf::from(std::env::var("HOME").unwrap_or_default()).join(".cargo"));
    home.join("bin").join(name)
}

/// wasm-bindgen's CLI must match the `wasm-bindgen` crate exactly.
pub(crate) fn ensure_wasm_bindgen() -> Result {
    let have = output(Command::new(cargo_bin("wasm-bindgen")).arg("--version")).unwrap_or_default();
    if have.split_whitespace().nth(1) == Some(WASM_BINDGEN_VERSION) {
        return Ok(());
    }
    eprintln!("xtask: installing wasm-bindgen-cli {WASM_BINDGEN_VERSION} (a few minutes, once)");
    // Not --locked: its lock file pins crates this registry lacks.
    run(Command::new(cargo()).args([
        "install",
        "wasm-bindgen-cli",
        "--version",
        &format!("={WASM_BINDGEN_VERSION}"),
        "--force",
    ]))
}

/// geckodriver, which wasm-bindgen-test-runner drives Firefox with: from
/// crates.io (Debian has no package of it), once.
const GECKODRIVER_VERSION: &str = "0.37.1";

pub(crate) fn ensure_geckodriver() -> Result<PathBuf> {
    let bin = cargo_bin("geckodriver");
    let have = output(Command::new(&bin).arg("--version")).unwrap_or_default();
    if have.split_whitespace().nth(1) != Some(GECKODRIVER_VERSION) {
        eprintln!("xtask: installing geckodriver {GECKODRIVER_VERSION} (a few minutes, once)");
        run(Command::new(cargo()).args([
            "install",
            "geckodriver",
            "--version",
            &format!("={GECKODRIVER_VERSION}"),
            "--force",
        ]))?;
    }
    Ok(bin)
}

/// Debian's packages, installed with apt when running as root; otherwise a
/// message that names them.
pub(crate) fn ensure_debian(packages: &[(&str, &str)]) -> Result {
    let missing: Vec<&str> = packages
        .iter()
        .filter(|(_, path)| !Path::new(path).exists())
        .map(|(p, _)| *p)
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    if !is_root() {
        return Err(format!(
            "missing Debian packages: {}. Install them with: sudo apt-get install -y {}",
            missing.join(", "),
            missing.join(" ")
        ));
    }
    run(Command::new("apt-get")
        .arg("update")
        .env("DEBIAN_FRONTEND", "noninteractive"))?;
    let mut cmd = Command::new("apt-get");
    cmd.args(["install", "-y", "--no-install-recommends"])
        .args(&missing)
        .env("DEBIAN_FRONTEND", "noninteractive");
    run(&mut cmd)
}

/// A Vulkan driver for the native GPU tests: Debian's lavapipe renders in
/// software where there is no GPU.
pub(crate) fn ensure_vulkan() -> Result {
    ensure_debian(&[("mesa-vulkan-drivers", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")])
}

pub(crate) fn ensure_browser() -> Result {
    ensure_debian(&[
        ("chromium", "/usr/bin/chromium"),
        ("chromium-driver", "/usr/bin/chromedriver"),
    ])
}

/// The other engines of the end-to-end matrix (tests/e2e/engines.mjs):
/// Firefox ESR, WebKitGTK's WebKitWebDriver and MiniBrowser, an X server
/// for them to draw into, and Mesa's software GL behind their WebGL2.
pub(crate) fn ensure_engines() -> Result {
    ensure_debian(&[
        ("firefox-esr", "/usr/bin/firefox-esr"),
        ("webkit2gtk-driver", "/usr/bin/WebKitWebDriver"),
        ("xvfb", "/usr/bin/Xvfb"),
        ("xauth", "/usr/bin/xauth"),
        // Recommended, not required, so named (apt runs without
        // recommends): the X server's default font, and the GL upload
        // WebKit's video path uses.
        ("xfonts-base", "/usr/share/fonts/X11/misc/10x20-ISO8859-1.pcf.gz"),
        (
            "gstreamer1.0-gl",
            "/usr/lib/x86_64-linux-gnu/gstreamer-1.0/libgstopengl.so",
        ),
        // firefox-esr's recommendation, there when the engine
        // table in docs/api.md was made: FFmpeg, which Firefox's media code loads if present.
        ("libavcodec59", "/usr/lib/x86_64-linux-gnu/libavcodec.so.59"),
        ("libgl1-mesa-dri", "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so"),
        ("libegl1", "/usr/lib/x86_64-linux-gnu/libEGL.so.1"),
    ])
}

pub(crate) fn ensure_e2e_node() -> Result {
    if output(Command::new("node").arg("--version")).is_none() || output(Command::new("npm").arg("--version")).is_none()
    {
        ensure_debian(&[("nodejs", "/usr/bin/node"), ("npm", "/usr/bin/npm")])?;
    }
    Ok(())
}

/// Node.js and npm for the end-to-end tests, and from npm playwright-core
/// (driving Debian's Chromium: Playwright's own browser download does not
/// work on these machines), puppeteer-core (Firefox over WebDriver BiDi),
/// mediabunny (the fixtures' WebM muxer) and TypeScript (the element's
/// type check).
pub(crate) fn ensure_e2e_deps() -> Result {
    ensure_e2e_node()?;
    let e2e = root().join("tests").join("e2e");
    if ["playwright-core", "puppeteer-core", "mediabunny", "typescript"]
        .iter()
        .all(|p| e2e.join("node_modules").join(p).join("package.json").exists())
    {
        return Ok(());
    }
    run(Command::new("npm")
        .args(["ci", "--no-audit", "--no-fund"])
        .current_dir(&e2e))
}

/// PATH with ~/.cargo/bin first, so cargo finds wasm-bindgen-test-runner.
pub(crate) fn path_with_cargo_bin() -> String {
    let bin = cargo_bin("");
    format!("{}:{}", bin.display(), std::env::var("PATH").unwrap_or_default())
}
