//! Build, serve, test and bench orchestration (`cargo xtask …`), the
//! convention wgpu itself uses. Std and serde_json only, so it builds in seconds.
//!
//! Every command first installs what it needs and is missing, and skips what
//! is already there, so it works on a bare machine and on a warm one alike.

mod install;
mod minify;
mod package;
mod serve;
mod test;

pub(crate) use install::ensure_e2e_node;
use install::{cargo_bin, ensure_browser, ensure_e2e_deps, ensure_vulkan, ensure_wasm_bindgen, ensure_wasm_target};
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
                  --debug) and serve www/ on http://127.0.0.1:N (8080), its
                  modules and styles minified as the package ships them
                  (--debug: as written); --no-build serves www/ as it was
                  last built
  build [--debug] install what is missing and build the wasm demo into
                  www/pkg (WebGPU), www/pkg-webgl (with the WebGL2 fallback)
                  and www/pkg-decode (the photo-decoding worker's)
  test [--only STAGE] [FILE…]
                  install what is missing and run every test: native, then
                  wasm-bindgen-test in headless Chromium and Firefox, then the
                  end-to-end tests (tests/e2e/*.test.mjs) against the built
                  page (making the e2e fixtures first where missing,
                  <target>/fixtures/), then the npm package in a Vite +
                  TypeScript app and a plain page (tests/consumer/check.mjs);
                  --only native|wasm|e2e|engines|consumer runs one
                  stage, FILE names
                  pick end-to-end test files (`guest`, `engines`)
  bench           run the benchmarks (release builds); the browser half
                  writes <target>/bench/browser.json, the npm package's size
                  <target>/bench/package.json
  still [options] render a still to PNG with the rainpane-still binary
                  (release): --preset NAME --seconds S --seed N --view V
                  --scene S --fov F --rule R --wiper M --aperture A --focus F
                  --humidity H --mist M --wipe X0,Y0,X1,Y1 --wind KMH
                  --wind-dir D --roll D --size WxH --out FILE
                  --antialias on|off --supersample N --compare FILE
                  (src/bin/rainpane-still.rs says what each takes)
  stills          render every still the README and docs show into
                  www/stills/ (anti-aliased CPU reference, 512 × 395)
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
        Some("test") => test::test(&args[1..]),
        Some("bench") => no_args(&args[1..]).and_then(|()| bench()),
        Some("still") => still(&args[1..]),
        Some("stills") => no_args(&args[1..]).and_then(|()| stills()),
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
    let started = std::time::Instant::now();
    let status = cmd.status().map_err(|e| format!("cannot start {shown}: {e}"))?;
    // Each long command's time in the log: where a slow suite spends it.
    let took = started.elapsed().as_secs_f64();
    if took >= 5.0 {
        let program = cmd.get_program().to_string_lossy();
        eprintln!(
            "xtask: {took:.0} s for {} {}",
            program.rsplit('/').next().unwrap_or(&program),
            cmd.get_args().next().map(|a| a.to_string_lossy()).unwrap_or_default()
        );
    }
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

// ----- build and serve ----------------------------------------------------------

/// Binaryen's wasm-opt from npm (xtask/wasm-opt), installed once; None with
/// a message where npm cannot provide it (the build goes on unoptimised).
fn ensure_wasm_opt() -> Option<PathBuf> {
    npm_tool(
        "wasm-opt",
        "wasm-opt",
        "wasm-opt (npm's binaryen) is not available: the wasm stays as wasm-bindgen wrote it",
    )
}

/// The command `bin` from the npm packages pinned in xtask/`dir`, installed
/// once; None, saying `missing`, where npm cannot provide it.
pub(crate) fn npm_tool(dir: &str, bin: &str, missing: &str) -> Option<PathBuf> {
    let dir = root().join("xtask").join(dir);
    let path = dir.join("node_modules").join(".bin").join(bin);
    if !path.exists() && !npm_ci(&dir) {
        eprintln!("xtask: {missing}");
        return None;
    }
    Some(path)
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

/// One of the pane's two wasm builds: its Cargo profile (Cargo.toml) and
/// the feature of its one backend. `build_web` makes them; the browser
/// tests run as each.
#[derive(Clone, Copy)]
pub(crate) struct PaneBuild {
    pub(crate) profile: &'static str,
    pub(crate) features: &'static str,
}

/// www/pkg-webgl: WebGL2, its dependencies built for size.
pub(crate) const WEBGL_BUILD: PaneBuild = PaneBuild {
    profile: "wasm-webgl",
    features: "webgl",
};

/// www/pkg: WebGPU.
pub(crate) const WEBGPU_BUILD: PaneBuild = PaneBuild {
    profile: "release",
    features: "webgpu",
};

/// The wasm builds' folders under www/, as `build_web` makes them: the
/// pane's two and the decoding worker's.
pub(crate) const BUILDS: [&str; 3] = ["pkg-webgl", "pkg", "pkg-decode"];

/// The page's wasm packages: `www/pkg` (WebGPU only, small), `www/pkg-webgl`
/// (with the WebGL2 fallback: wgpu's GL backend and naga, about 3 MB more
/// before compression) for the page's loader to choose between, and
/// `www/pkg-decode` (rainpane-decode: the photo codecs), which only the
/// decoding worker loads. `release` or debug, and with the bench's hook
/// (`bench`) or as published. Release builds then go through wasm-opt
/// (RAINPANE_WASM_OPT=0 skips it, for quick rebuilds): `-O3` for the
/// WebGPU build and the decoder, `-Oz` for the WebGL2 one, whose download
/// budget needs it.
pub(crate) fn build_web(release: bool, bench: bool) -> Result {
    ensure_wasm_target()?;
    ensure_wasm_bindgen()?;
    let wasm_opt = if release && std::env::var("RAINPANE_WASM_OPT").as_deref() != Ok("0") {
        ensure_wasm_opt()
    } else {
        None
    };
    // The WebGL2 build first: its wasm-bindgen and wasm-opt, the longer
    // ones, run on a thread of their own while cargo builds the next one
    // (cargo's last crate and link use one core of two).
    let mut finishing = Vec::new();
    // Each, for its folder in BUILDS: its package, features, profile
    // (Cargo.toml) and wasm-opt level.
    let pane = |b: PaneBuild, level| {
        let features = if bench {
            format!("{},bench", b.features)
        } else {
            b.features.to_string()
        };
        ("rainpane", features, b.profile, level)
    };
    let builds = [
        pane(WEBGL_BUILD, "-Oz"),
        pane(WEBGPU_BUILD, "-O3"),
        ("rainpane-decode", "wasm".to_string(), "release", "-O3"),
    ];
    for (dir, (package, features, profile, level)) in BUILDS.into_iter().zip(builds) {
        let profile = if release { profile } else { "debug" };
        let mut build = Command::new(cargo());
        build.args(["build", "--lib", "--target", WASM_TARGET, "-p", package]);
        if release {
            build.args(["--profile", profile]);
        }
        // No image codecs in the pane's builds: the worker decodes.
        build.arg("--no-default-features");
        build.args(["--features", &features]);
        run(&mut build)?;
        let built_in = target_dir().join(WASM_TARGET).join(profile);
        let built = built_in.join(format!("{}.wasm", package.replace('-', "_")));
        // A copy of its own: the next build of the package writes the same file.
        let wasm = built_in.join(format!("rainpane-{dir}.wasm"));
        std::fs::copy(&built, &wasm).map_err(|e| format!("{}: {e}", built.display()))?;
        let wasm_opt = wasm_opt.clone().map(|bin| (bin, level));
        finishing.push(std::thread::spawn(move || finish_build(&wasm, dir, wasm_opt)));
    }
    for t in finishing {
        t.join()
            .map_err(|_| "xtask: a build's wasm-bindgen step panicked".to_string())??;
    }
    vendor_mediabunny();
    Ok(())
}

/// A build's wasm made into www/`dir`: wasm-bindgen's glue and types, then
/// wasm-opt at its level where it is installed.
fn finish_build(wasm: &Path, dir: &str, wasm_opt: Option<(PathBuf, &str)>) -> Result {
    let out = root().join("www").join(dir);
    run(Command::new(cargo_bin("wasm-bindgen"))
        // Its types beside it: `tsc` checks the element against them.
        .args(["--target", "web", "--out-name", "rainpane", "--out-dir"])
        .arg(&out)
        .arg(wasm))?;
    let bg = out.join("rainpane_bg.wasm");
    if let Some((opt, level)) = &wasm_opt {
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
        std::fs::copy(dist.join("LICENSE"), vendor.join("mediabunny-LICENSE.txt"))?;
        // Its types beside it, for `tsc` (www/tsconfig.json): the WebCodecs
        // types they reference are the DOM's own now, and two of the
        // capture ones are plain tracks.
        let types = std::fs::read_to_string(dist.join("dist/mediabunny.d.ts"))?;
        let types: String = types.lines().filter(|l| !l.starts_with("/// <reference types=")).map(|l| format!("{l}\n")).collect();
        std::fs::write(
            vendor.join("mediabunny.min.d.mts"),
            format!("{types}\ntype MediaStreamAudioTrack = MediaStreamTrack;\ntype MediaStreamVideoTrack = MediaStreamTrack;\n"),
        )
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
    build_web(release, false)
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
        build_web(release, false)?;
    } else if let Some(dir) = BUILDS
        .iter()
        .find(|d| !root().join("www").join(d).join("rainpane_bg.wasm").exists())
    {
        return Err(format!("--no-build: www/{dir} is not built yet (cargo xtask build)"));
    }
    let listener =
        TcpListener::bind(("127.0.0.1", port)).map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
    println!("rainpane demo: http://127.0.0.1:{port}/  (Ctrl-C to stop)");
    // A debug build's page is served as written, to step through.
    serve_forever(listener, root().join("www"), if release { minifier() } else { None });
    Ok(())
}

/// The page's modules and styles minified as served, as the package ships
/// them; None where esbuild is not to be had.
fn minifier() -> Option<std::sync::Arc<minify::Minifier>> {
    minify::ensure_esbuild().map(|e| std::sync::Arc::new(minify::Minifier::new(e)))
}

/// Serves `www/` on a free loopback port in a background thread.
fn spawn_server() -> Result<u16> {
    let listener = TcpListener::bind("127.0.0.1:0").map_err(|e| format!("cannot listen on loopback: {e}"))?;
    let port = listener.local_addr().map_err(|e| e.to_string())?.port();
    let minifier = minifier();
    std::thread::spawn(move || serve_forever(listener, root().join("www"), minifier));
    Ok(port)
}

// ----- benches and stills -------------------------------------------------------

fn bench() -> Result {
    run(Command::new(cargo()).args(["bench", "-p", "rainpane", "--bench", "sim_step"]))?;
    ensure_vulkan()?;
    run(Command::new(cargo()).args(["bench", "-p", "rainpane", "--bench", "render"]))?;
    // The browser half: wasm steps, frames per backend, start-up, sizes.
    ensure_browser()?;
    ensure_e2e_deps()?;
    build_web(true, true)?;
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

/// The stills the README and docs show (www/stills/NAME.png) and how each
/// is made: `rainpane-still` at its defaults (512 × 395, anti-aliased).
const STILLS: &[(&str, &str)] = &[
    ("fig11-day", "--preset fig11 --scene day"),
    ("fig11-night", "--preset fig11 --scene night"),
    ("fig12-day", "--preset fig12 --scene day"),
    ("fig12-night", "--preset fig12 --scene night"),
    ("fig11-test", "--preset fig11 --scene test"),
    ("fig11-night-blend", "--preset fig11 --scene night --rule blend"),
    ("fig11-panorama", "--preset fig11 --scene street-panorama"),
    ("fig11-photo", "--preset fig11 --scene street-photo"),
    ("fig12-wipers", "--preset fig12 --scene day --wiper high --seconds 7.75"),
    (
        "fig12-wipers-night",
        "--preset fig12 --scene night --wiper high --seconds 7.75",
    ),
    ("rain-focus-glass", "--preset rain --scene day --aperture 0.8"),
    (
        "rain-focus-street",
        "--preset rain --scene day --aperture 0.8 --focus 1500",
    ),
    (
        "rain-fog-wiped",
        "--preset rain --scene day --humidity 1 --wipe 6,14,44,24",
    ),
    ("rain-mist", "--preset rain --scene day --mist 1 --seconds 60"),
    ("fig12-wind-100kmh", "--preset fig12 --scene day --wind 100"),
    ("fig11-turned-90", "--preset fig11 --scene day --roll 90"),
    (
        "fig12-coating-paper",
        "--preset fig12 --scene day --seconds 8 --coating paper",
    ),
    (
        "fig12-coating-treated",
        "--preset fig12 --scene day --seconds 8 --coating treated",
    ),
    (
        "fig12-treated-100kmh",
        "--preset fig12 --scene day --seconds 8 --coating treated --wind 100",
    ),
    ("car-day", "--preset car --scene day"),
    ("bus-day", "--preset bus --scene day"),
    ("lattice-fig8", "--preset fig8 --view lattice"),
    ("lattice-fig9", "--preset fig9 --view lattice"),
    ("lattice-fig10", "--preset fig10 --view lattice"),
    ("lattice-fig12", "--preset fig12 --view lattice"),
];

fn stills() -> Result {
    run(Command::new(cargo()).args(["build", "--release", "-p", "rainpane", "--bin", "rainpane-still"]))?;
    let bin = target_dir().join("release").join("rainpane-still");
    let dir = root().join("www").join("stills");
    for (name, args) in STILLS {
        run(Command::new(&bin)
            .args(args.split(' '))
            .arg("--out")
            .arg(dir.join(format!("{name}.png"))))?;
    }
    Ok(())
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
