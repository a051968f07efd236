//! `cargo xtask test`: every test, in order — native, wasm-bindgen-test in
//! headless Chromium and Firefox, the end-to-end suite against the built
//! page (Chromium, with its core on Firefox and WebKitGTK too), and the npm
//! package as a user installs it.

use std::path::PathBuf;
use std::process::Command;

use super::install::{
    ensure_browser, ensure_e2e_deps, ensure_engines, ensure_geckodriver, ensure_vulkan, ensure_wasm_bindgen,
    ensure_wasm_target, path_with_cargo_bin,
};
use super::{build_web, cargo, package, root, run, spawn_server, target_dir, Result, WASM_TARGET};

pub(crate) fn test() -> Result {
    ensure_wasm_target()?;
    ensure_wasm_bindgen()?;
    ensure_browser()?;
    ensure_engines()?;
    ensure_vulkan()?;
    // Native: every test of the crate and of xtask.
    run(Command::new(cargo()).args(["test", "--workspace"]))?;
    // wasm-bindgen-test in headless Chromium; the runner reads webdriver.json.
    run(wasm_tests(Command::new(cargo())).env("CHROMEDRIVER", "/usr/bin/chromedriver"))?;
    // The same wasm tests in Firefox ESR (geckodriver; its options are in
    // webdriver.json too): WebGL2 there, and WebGPU refused by name. Its
    // WebGL needs an X display even headless: an Xvfb of its own.
    let gecko = ensure_geckodriver()?;
    let mut firefox = Command::new("xvfb-run");
    firefox.arg("-a").arg(cargo());
    run(wasm_tests(firefox).env_remove("CHROMEDRIVER").env("GECKODRIVER", gecko))?;
    // End-to-end: the built page in Chromium, driven by playwright-core, and
    // the core of it in Firefox ESR and WebKitGTK too (engines.test.mjs).
    ensure_e2e_deps()?;
    build_web(true)?;
    let clip = ensure_e2e_fixtures()?;
    let port = spawn_server()?;
    let artifacts = root().join("artifacts").join("e2e");
    run(Command::new("node")
        .args(["--test", "--test-concurrency=1", "tests/e2e/"])
        .env("RAINPANE_URL", format!("http://127.0.0.1:{port}/"))
        .env("RAINPANE_ARTIFACTS", &artifacts)
        .env("RAINPANE_CLIP", &clip))?;
    // The npm package as a user installs it: a Vite + TypeScript app outside
    // the repository type-checks, builds and shows it; a plain page loads it.
    let tarball = package::package(true)?;
    run(Command::new("node").arg("tests/consumer/check.mjs").arg(&tarball))?;
    eprintln!("xtask: all tests passed; screenshots in {}", artifacts.display());
    Ok(())
}

/// The e2e tests' fixtures, made where missing: a WebM clip of a moving
/// picture, encoded frame by frame in headless Chromium (so it does not
/// depend on how fast this machine is). Returns the clip's path.
fn ensure_e2e_fixtures() -> Result<PathBuf> {
    let clip = target_dir().join("fixtures").join("clip.webm");
    if !clip.exists() {
        run(Command::new("node").arg("tests/e2e/fixtures/make-clip.mjs").arg(&clip))?;
    }
    Ok(clip)
}

/// `cmd` (cargo, or a wrapper that runs it) made to run the crate's
/// wasm-bindgen tests (`tests/web.rs`); the caller names the driver.
fn wasm_tests(mut cmd: Command) -> Command {
    cmd.args([
        "test",
        "--target",
        WASM_TARGET,
        "-p",
        "rainpane",
        "--features",
        "webgl",
        "--test",
        "web",
    ])
    .env("PATH", path_with_cargo_bin());
    cmd
}
