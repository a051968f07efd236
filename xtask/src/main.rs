//! Build, serve, test and bench orchestration (`cargo xtask …`), the
//! convention wgpu itself uses. Std only, so it builds in seconds.
//!
//! Every command first installs what it needs and is missing, and skips what
//! is already there, so it works on a bare machine and on a warm one alike.

mod package;
mod serve;

use serve::serve_forever;
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::sync::OnceLock;

const WASM_BINDGEN_VERSION: &str = "0.2.130";
const WASM_TARGET: &str = "wasm32-unknown-unknown";

const USAGE: &str = "\
cargo xtask <command>

  serve [--port N] [--debug] [--no-build]
                  install what is missing, build the wasm demo (release, or
                  --debug) and serve www/ on http://127.0.0.1:N (8080);
                  --no-build serves www/ as it was last built
  build [--debug] install what is missing and build the wasm demo into
                  www/pkg (WebGPU) and www/pkg-webgl (with the WebGL2 fallback)
  test            install what is missing and run every test: native, then
                  wasm-bindgen-test in headless Chromium, then the end-to-end
                  tests (tests/e2e/*.test.mjs) against the built page (making
                  the e2e fixtures first where missing, <target>/fixtures/),
                  then the npm package in a Vite + TypeScript app and a plain
                  page (tests/consumer/check.mjs)
  bench           run the benchmarks (release builds); the browser half
                  writes <target>/bench/browser.json, the npm package's size
                  <target>/bench/package.json
  still [options] render a still to PNG with the rainpane-still binary
                  (release): --preset NAME --seconds S --seed N --view V
                  --scene S --fov F --rule R --wiper M --aperture A --focus F
                  --humidity H --mist M --wipe X0,Y0,X1,Y1 --wind KMH
                  --wind-dir D --roll D --size WxH --out FILE
                  (src/bin/rainpane-still.rs says what each takes)
  package         install what is missing, build the npm package `rainpane`
                  into <target>/package/rainpane/ and pack it to
                  <target>/package/rainpane-<version>.tgz (needs npm)
  help            this text

Environment: RAINPANE_WASM_OPT=0 skips wasm-opt in release builds;
BENCH_FRAMES=N frames per backend in the browser bench (300);
<target> is cargo's target directory (CARGO_TARGET_DIR, build.target-dir),
as `cargo metadata` reports it.
";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("serve") => serve(&args[1..]),
        Some("build") => build(&args[1..]),
        Some("test") => no_args(&args[1..]).and_then(|()| test()),
        Some("bench") => no_args(&args[1..]).and_then(|()| bench()),
        Some("still") => still(&args[1..]),
        Some("package") => no_args(&args[1..]).and_then(|()| package::package(false).map(|_| ())),
        Some("help" | "--help" | "-h") => {
            print!("{USAGE}");
            return ExitCode::SUCCESS;
        }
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

pub(crate) type Result<T = ()> = std::result::Result<T, String>;

pub(crate) fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

fn no_args(args: &[String]) -> Result {
    match args.first() {
        None => Ok(()),
        Some(a) => Err(format!("unknown argument {a:?}\n{USAGE}")),
    }
}

/// Cargo's target directory, where every build output is read from: what
/// `cargo metadata` reports (so CARGO_TARGET_DIR, `build.target-dir` in a
/// config file and the rest count as they do for cargo itself), asked once.
pub(crate) fn target_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let mut cmd = Command::new(cargo());
        cmd.current_dir(root());
        target_dir_of(&mut cmd).unwrap_or_else(|e| {
            let guess = std::env::var_os("CARGO_TARGET_DIR")
                .map(|d| std::env::current_dir().unwrap_or_else(|_| root()).join(d))
                .unwrap_or_else(|| root().join("target"));
            eprintln!("xtask: {e}; taking {} as the target directory", guess.display());
            guess
        })
    })
}

/// The target directory `cmd` (a cargo, set up as wanted) reports.
fn target_dir_of(cmd: &mut Command) -> Result<PathBuf> {
    cmd.args(["metadata", "--format-version", "1", "--no-deps"])
        .stderr(std::process::Stdio::inherit());
    let json = output(cmd).ok_or("`cargo metadata` failed")?;
    json_string_field(&json, "target_directory")
        .map(PathBuf::from)
        .ok_or_else(|| "`cargo metadata` reported no target_directory".into())
}

/// The string value of the first `"key":` in `json`. Only a key matches: a
/// quote inside a string value is escaped, so `"key"` then `:` is not found
/// there.
fn json_string_field(json: &str, key: &str) -> Option<String> {
    let quoted = format!("\"{key}\"");
    let value = json
        .match_indices(&quoted)
        .find_map(|(at, _)| json[at + quoted.len()..].trim_start().strip_prefix(':'))?;
    let mut chars = value.trim_start().strip_prefix('"')?.chars();
    let mut s = String::new();
    loop {
        match chars.next()? {
            '"' => return Some(s),
            '\\' => match chars.next()? {
                'n' => s.push('\n'),
                't' => s.push('\t'),
                'r' => s.push('\r'),
                'b' => s.push('\u{8}'),
                'f' => s.push('\u{c}'),
                'u' => {
                    let hex = |chars: &mut std::str::Chars| -> Option<u32> {
                        u32::from_str_radix(&chars.by_ref().take(4).collect::<String>(), 16).ok()
                    };
                    let mut c = hex(&mut chars)?;
                    if (0xD800..0xDC00).contains(&c) {
                        // A surrogate pair: \uD83D\uDE00.
                        if chars.next()? != '\\' || chars.next()? != 'u' {
                            return None;
                        }
                        let low = hex(&mut chars)?;
                        c = 0x10000 + ((c - 0xD800) << 10) + (low.checked_sub(0xDC00)?);
                    }
                    s.push(char::from_u32(c)?);
                }
                other => s.push(other), // \" \\ \/
            },
            c => s.push(c),
        }
    }
}

/// Runs a command in the repository root, failing on a non-zero exit.
pub(crate) fn run(cmd: &mut Command) -> Result {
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

pub(crate) fn output(cmd: &mut Command) -> Option<String> {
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

/// geckodriver, which wasm-bindgen-test-runner drives Firefox with: from
/// crates.io (Debian has no package of it), once.
const GECKODRIVER_VERSION: &str = "0.37.1";

fn ensure_geckodriver() -> Result<PathBuf> {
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

/// The other engines of the end-to-end matrix (tests/e2e/engines.mjs):
/// Firefox ESR, WebKitGTK's WebKitWebDriver and MiniBrowser, an X server
/// for them to draw into, and Mesa's software GL behind their WebGL2.
fn ensure_engines() -> Result {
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
        // firefox-esr's recommendation, there when the README's engine
        // table was made: FFmpeg, which Firefox's media code loads if present.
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
/// work on these machines), puppeteer-core (Firefox over WebDriver BiDi)
/// and mediabunny (the fixtures' WebM muxer).
fn ensure_e2e_deps() -> Result {
    ensure_e2e_node()?;
    let e2e = root().join("tests").join("e2e");
    if ["playwright-core", "puppeteer-core", "mediabunny"]
        .iter()
        .all(|p| e2e.join("node_modules").join(p).join("package.json").exists())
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
    if !bin.exists() && !npm_ci(&dir) {
        eprintln!("xtask: wasm-opt (npm's binaryen) is not available: the wasm stays as wasm-bindgen wrote it");
        return None;
    }
    Some(bin)
}

/// `npm ci` in `dir` (Node.js and npm installed first where missing);
/// whether it worked.
fn npm_ci(dir: &Path) -> bool {
    ensure_e2e_node().is_ok()
        && run(Command::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(dir))
        .is_ok()
}

/// Builds the two wasm packages the page's loader chooses between:
/// `www/pkg` (WebGPU only, small) and `www/pkg-webgl` (with the WebGL2
/// fallback: wgpu's GL backend and naga's GLSL writer, about 3 MB more
/// before compression). Release builds then go through wasm-opt: `-O3` for
/// the WebGPU build, `-Oz` for the WebGL2 one, whose download budget needs
/// it (RAINPANE_WASM_OPT=0 skips it, for quick rebuilds).
pub(crate) fn build_web(release: bool) -> Result {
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
        let wasm = target_dir().join(WASM_TARGET).join(profile).join("rainpane.wasm");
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
    vendor_mediabunny();
    Ok(())
}

/// mediabunny (MPL-2.0, pinned in xtask/mediabunny), the muxer the page
/// loads only when it records a clip: its browser bundle and licence into
/// www/vendor/. Where npm cannot provide it the page still works, and
/// `record()` says the muxer is missing.
fn vendor_mediabunny() {
    let dir = root().join("xtask").join("mediabunny");
    let dist = dir.join("node_modules").join("mediabunny");
    if !dist.join("package.json").exists() && !npm_ci(&dir) {
        eprintln!("xtask: mediabunny is not available from npm: the page cannot record clips");
        return;
    }
    let vendor = root().join("www").join("vendor");
    let copied = std::fs::create_dir_all(&vendor).and_then(|()| {
        std::fs::copy(
            dist.join("dist/bundles/mediabunny.min.mjs"),
            vendor.join("mediabunny.min.mjs"),
        )?;
        std::fs::copy(dist.join("LICENSE"), vendor.join("mediabunny-LICENSE.txt"))
    });
    if let Err(e) = copied {
        eprintln!("xtask: mediabunny not copied to www/vendor: {e}");
    }
}

fn build(args: &[String]) -> Result {
    let mut release = true;
    for a in args {
        match a.as_str() {
            "--debug" => release = false,
            other => return Err(format!("unknown argument {other:?}\n{USAGE}")),
        }
    }
    build_web(release)
}

fn serve(args: &[String]) -> Result {
    let mut port = 8080u16;
    let mut release = true;
    let mut build = true;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--port" => {
                port = it.next().and_then(|p| p.parse().ok()).ok_or("--port needs a number")?;
            }
            "--debug" => release = false,
            "--no-build" => build = false,
            other => return Err(format!("unknown argument {other:?}\n{USAGE}")),
        }
    }
    if build {
        build_web(release)?;
    } else if !root().join("www/pkg/rainpane_bg.wasm").exists()
        || !root().join("www/pkg-webgl/rainpane_bg.wasm").exists()
    {
        return Err("--no-build: www/pkg and www/pkg-webgl are not built yet (cargo xtask build)".into());
    }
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
    ensure_engines()?;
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
    // The same wasm tests in Firefox ESR (geckodriver; its options are in
    // webdriver.json too): WebGL2 there, and WebGPU refused by name. Its
    // WebGL needs an X display even headless: an Xvfb of its own.
    let gecko = ensure_geckodriver()?;
    let mut firefox = Command::new("xvfb-run");
    firefox
        .arg("-a")
        .arg(cargo())
        .args([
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
        .env_remove("CHROMEDRIVER")
        .env("GECKODRIVER", gecko)
        .env("PATH", path_with_cargo_bin());
    run(&mut firefox)?;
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
        .env("BENCH_OUT", target_dir().join("bench").join("browser.json")))?;
    // The npm package's size, as `npm pack` makes it.
    let tarball = package::package(true)?;
    let bytes = std::fs::metadata(&tarball).map_err(|e| e.to_string())?.len();
    let json = format!(
        "{{ \"tarball\": {:?}, \"bytes\": {bytes} }}\n",
        tarball.display().to_string()
    );
    std::fs::write(target_dir().join("bench").join("package.json"), json).map_err(|e| e.to_string())?;
    println!("npm package: {} KB ({})", bytes / 1024, tarball.display());
    Ok(())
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_string_fields() {
        let json = r#"{"packages":[{"name":"a","description":"says \"target_directory\": \"/no\""}],
            "target_directory" : "/w/t\u00e9st \ud83d\ude00 \"q\" \\ \/x","version":1}"#;
        assert_eq!(
            json_string_field(json, "target_directory").as_deref(),
            Some("/w/t\u{e9}st \u{1f600} \"q\" \\ /x")
        );
        assert_eq!(json_string_field(json, "version"), None, "not a string");
        assert_eq!(json_string_field(json, "missing"), None);
    }

    /// The target directory as cargo itself takes it: CARGO_TARGET_DIR wins
    /// over the workspace's target/.
    #[test]
    fn target_dir_follows_cargo() {
        let ask = |dir: Option<&str>| {
            let mut cmd = Command::new(cargo());
            cmd.current_dir(root()).env_remove("CARGO_TARGET_DIR");
            if let Some(d) = dir {
                cmd.env("CARGO_TARGET_DIR", d);
            }
            target_dir_of(&mut cmd).unwrap()
        };
        let elsewhere = std::env::temp_dir().join("rainpane-xtask-target");
        assert_eq!(ask(Some(elsewhere.to_str().unwrap())), elsewhere);
        let plain = ask(None);
        assert!(plain.is_absolute() && plain.ends_with("target"), "{}", plain.display());
    }
}
