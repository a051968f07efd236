//! Build, serve, test and bench orchestration (`cargo xtask …`), the
//! convention wgpu itself uses. Std only, so it builds in seconds.
//!
//! Every command first installs what it needs and is missing, and skips what
//! is already there, so it works on a bare machine and on a warm one alike.

mod serve;

use serve::serve_forever;
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const WASM_BINDGEN_VERSION: &str = "0.2.130";
const WASM_TARGET: &str = "wasm32-unknown-unknown";

const USAGE: &str = "\
cargo xtask <command>

  serve [--port N] [--debug]  install what is missing, build the wasm demo and
                              serve www/ on http://127.0.0.1:8080
  build [--debug]             build the wasm demo into www/pkg
  test                        install what is missing and run every test:
                              native, then wasm-bindgen-test in headless Chromium
  bench                       run the benchmarks (release builds)
  still <preset> [s] [out]    render a preset's mass lattice after s seconds to PNG
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("serve") => serve(&args[1..]),
        Some("build") => build_web(!args.iter().any(|a| a == "--debug")),
        Some("test") => test(),
        Some("bench") => bench(),
        Some("still") => still(&args[1..]),
        _ => {
            eprint!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

type Result<T = ()> = std::result::Result<T, String>;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

/// Runs a command in the repository root, failing on a non-zero exit.
fn run(cmd: &mut Command) -> Result {
    let shown = format!("{cmd:?}");
    eprintln!("xtask: $ {shown}");
    if cmd.get_current_dir().is_none() {
        cmd.current_dir(root());
    }
    let status = cmd.status().map_err(|e| format!("cannot start {shown}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{shown} failed with {status}"))
    }
}

fn output(cmd: &mut Command) -> Option<String> {
    let out = cmd.output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

fn is_root() -> bool {
    output(Command::new("id").arg("-u")).is_some_and(|s| s.trim() == "0")
}

// ----- installing what is missing ---------------------------------------------

fn ensure_wasm_target() -> Result {
    let installed = output(Command::new("rustup").args(["target", "list", "--installed"])).unwrap_or_default();
    if installed.lines().any(|l| l.trim() == WASM_TARGET) {
        return Ok(());
    }
    run(Command::new("rustup").args(["target", "add", WASM_TARGET]))
}

fn cargo_bin(name: &str) -> PathBuf {
    let home = std::env::var("CARGO_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|_| PathBuf::from(std::env::var("HOME").unwrap_or_default()).join(".cargo"));
    home.join("bin").join(name)
}

/// wasm-bindgen's CLI must match the `wasm-bindgen` crate exactly.
fn ensure_wasm_bindgen() -> Result {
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

/// Debian's packages, installed with apt when running as root; otherwise a
/// message that names them.
fn ensure_debian(packages: &[(&str, &str)]) -> Result {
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
fn ensure_vulkan() -> Result {
    ensure_debian(&[("mesa-vulkan-drivers", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")])
}

fn ensure_browser() -> Result {
    ensure_debian(&[
        ("chromium", "/usr/bin/chromium"),
        ("chromium-driver", "/usr/bin/chromedriver"),
    ])
}

fn ensure_e2e_node() -> Result {
    if output(Command::new("node").arg("--version")).is_none() || output(Command::new("npm").arg("--version")).is_none()
    {
        ensure_debian(&[("nodejs", "/usr/bin/node"), ("npm", "/usr/bin/npm")])?;
    }
    Ok(())
}

/// Node.js and npm for the end-to-end tests, and playwright-core from npm
/// (driving Debian's Chromium: Playwright's own browser download does not
/// work on these machines).
fn ensure_e2e_deps() -> Result {
    ensure_e2e_node()?;
    let e2e = root().join("tests").join("e2e");
    if e2e
        .join("node_modules")
        .join("playwright-core")
        .join("package.json")
        .exists()
    {
        return Ok(());
    }
    run(Command::new("npm")
        .args(["ci", "--no-audit", "--no-fund"])
        .current_dir(&e2e))
}

// ----- build and serve ----------------------------------------------------------

/// Binaryen's wasm-opt from npm (xtask/wasm-opt), installed once; None with
/// a message where npm cannot provide it (the build goes on unoptimised).
fn ensure_wasm_opt() -> Option<PathBuf> {
    let dir = root().join("xtask").join("wasm-opt");
    let bin = dir.join("node_modules").join(".bin").join("wasm-opt");
    if !bin.exists() {
        if ensure_e2e_node().is_err()
            || run(Command::new("npm")
                .args(["ci", "--no-audit", "--no-fund"])
                .current_dir(&dir))
            .is_err()
        {
            eprintln!("xtask: wasm-opt (npm's binaryen) is not available: the wasm stays as wasm-bindgen wrote it");
            return None;
        }
    }
    Some(bin)
}

/// Builds the two wasm packages the page's loader chooses between:
/// `www/pkg` (WebGPU only, small) and `www/pkg-webgl` (with the WebGL2
/// fallback: wgpu's GL backend and naga's GLSL writer, about 3 MB more
/// before compression). Release builds then go through wasm-opt: `-O3` for
/// the WebGPU build, `-Oz` for the WebGL2 one, whose download budget needs
/// it (RAINPANE_WASM_OPT=0 skips it, for quick rebuilds).
fn build_web(release: bool) -> Result {
    ensure_wasm_target()?;
    ensure_wasm_bindgen()?;
    let wasm_opt = if release && std::env::var("RAINPANE_WASM_OPT").as_deref() != Ok("0") {
        ensure_wasm_opt()
    } else {
        None
    };
    for (webgl, dir) in [(false, "pkg"), (true, "pkg-webgl")] {
        let mut build = Command::new(cargo());
        build.args(["build", "--lib", "--target", WASM_TARGET, "-p", "rainpane"]);
        if release {
            build.arg("--release");
        }
        // Image codecs only where the page uses them: PNG and JPEG in pkg/,
        // whose wasm the decoding worker runs for every photo; none in the
        // WebGL2 build; WebP nowhere (the worker hands it to the browser's
        // own decoder, which saves 57 KB gzip on the WebGPU path).
        if webgl {
            build.args(["--no-default-features", "--features", "webgl"]);
        } else {
            build.args(["--no-default-features", "--features", "photos"]);
        }
        run(&mut build)?;
        let profile = if release { "release" } else { "debug" };
        let wasm = root()
            .join("target")
            .join(WASM_TARGET)
            .join(profile)
            .join("rainpane.wasm");
        let out = root().join("www").join(dir);
        run(Command::new(cargo_bin("wasm-bindgen"))
            .args(["--target", "web", "--no-typescript", "--out-dir"])
            .arg(&out)
            .arg(&wasm))?;
        let bg = out.join("rainpane_bg.wasm");
        if let Some(opt) = &wasm_opt {
            let level = if webgl { "-Oz" } else { "-O3" };
            // The features rustc's wasm32 target emits by default.
            run(Command::new(opt)
                .arg(level)
                .args([
                    "--enable-bulk-memory",
                    "--enable-nontrapping-float-to-int",
                    "--enable-sign-ext",
                    "--enable-mutable-globals",
                    "--enable-reference-types",
                    "--enable-multivalue",
                ])
                .arg(&bg)
                .arg("-o")
                .arg(&bg))?;
        }
        let size = std::fs::metadata(&bg).map(|m| m.len()).unwrap_or(0);
        eprintln!(
            "xtask: built www/{dir} ({} KB of wasm{})",
            size / 1024,
            if wasm_opt.is_some() { ", wasm-opt" } else { "" }
        );
    }
    Ok(())
}

fn serve(args: &[String]) -> Result {
    let mut port = 8080u16;
    let mut release = true;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--port" => {
                port = it.next().and_then(|p| p.parse().ok()).ok_or("--port needs a number")?;
            }
            "--debug" => release = false,
            other => return Err(format!("unknown argument {other:?}\n{USAGE}")),
        }
    }
    build_web(release)?;
    let listener =
        TcpListener::bind(("127.0.0.1", port)).map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
    println!("rainpane demo: http://127.0.0.1:{port}/  (Ctrl-C to stop)");
    serve_forever(listener, root().join("www"));
    Ok(())
}

/// Serves `www/` on a free loopback port in a background thread.
fn spawn_server() -> Result<u16> {
    let listener = TcpListener::bind("127.0.0.1:0").map_err(|e| format!("cannot listen on loopback: {e}"))?;
    let port = listener.local_addr().map_err(|e| e.to_string())?.port();
    std::thread::spawn(move || serve_forever(listener, root().join("www")));
    Ok(port)
}

// ----- tests and benches --------------------------------------------------------

fn test() -> Result {
    ensure_wasm_target()?;
    ensure_wasm_bindgen()?;
    ensure_browser()?;
    ensure_vulkan()?;
    // Native: every test of the crate and of xtask.
    run(Command::new(cargo()).args(["test", "--workspace"]))?;
    // wasm-bindgen-test in headless Chromium; the runner reads webdriver.json.
    let mut wasm = Command::new(cargo());
    wasm.args([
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
    .env("CHROMEDRIVER", "/usr/bin/chromedriver")
    .env("PATH", path_with_cargo_bin());
    run(&mut wasm)?;
    // End-to-end: the built page in Chromium, driven by playwright-core.
    ensure_e2e_deps()?;
    build_web(true)?;
    let port = spawn_server()?;
    let artifacts = root().join("artifacts").join("e2e");
    run(Command::new("node")
        .args(["--test", "--test-concurrency=1", "tests/e2e/"])
        .env("RAINPANE_URL", format!("http://127.0.0.1:{port}/"))
        .env("RAINPANE_ARTIFACTS", &artifacts))?;
    eprintln!("xtask: all tests passed; screenshots in {}", artifacts.display());
    Ok(())
}

fn bench() -> Result {
    run(Command::new(cargo()).args(["bench", "-p", "rainpane", "--bench", "sim_step"]))?;
    ensure_vulkan()?;
    run(Command::new(cargo()).args(["bench", "-p", "rainpane", "--bench", "render"]))?;
    // The browser half: wasm steps, frames per backend, start-up, sizes.
    ensure_browser()?;
    ensure_e2e_deps()?;
    build_web(true)?;
    // The peer effect, from npm (never committed).
    let bench_dir = root().join("tests").join("bench");
    if !bench_dir.join("node_modules/raindrop-fx/bundle/index.js").exists() {
        run(Command::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&bench_dir))?;
    }
    let port = spawn_server()?;
    let frames = std::env::var("BENCH_FRAMES").unwrap_or_else(|_| "300".into());
    run(Command::new("node")
        .arg("tests/bench/browser.mjs")
        .env("RAINPANE_URL", format!("http://127.0.0.1:{port}/"))
        .env("BENCH_FRAMES", frames)
        .env("BENCH_OUT", root().join("target/bench/browser.json")))
}

fn still(args: &[String]) -> Result {
    run(Command::new(cargo())
        .args(["run", "--release", "-p", "rainpane", "--bin", "rainpane-still", "--"])
        .args(args))
}

/// PATH with ~/.cargo/bin first, so cargo finds wasm-bindgen-test-runner.
fn path_with_cargo_bin() -> String {
    let bin = cargo_bin("");
    format!("{}:{}", bin.display(), std::env::var("PATH").unwrap_or_default())
}
