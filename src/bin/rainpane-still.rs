//! Renders a still of a preset to PNG: the mass lattice (Figs. 8–10), or the
//! view through the pane by the CPU reference renderer or the GPU renderer.
//! The pane is the page's own (`pane::RainPane`: the preset's view, eye,
//! lens and street, the weathered window, the parameters checked by the
//! same table), so a still shows what the page shows.
//!
//! cargo run --release --bin rainpane-still -- [options]   (or `cargo xtask still …`);
//! `--help` lists the options.

/// The options, a line each: the flag, what its value looks like, what it
/// does, and (after the last `;`) its default. The usage text and the
/// check for unknown flags are made from this list.
const OPTIONS: &str = "\
--preset NAME: fig8 fig9 fig10 fig11 fig12 rain; fig11
--seconds S: simulated seconds before the still; the figure's own
--seed N: the run's seed; 1
--view V: lattice | cpu | gpu; cpu
--scene S: day | night | test | street-panorama | street-photo | panorama:FILE | photo:FILE; day
--fov F: a photo's horizontal field of view, °; 60
--rule R: paper | blend; paper
--wiper M: off | intermittent | low | high; off
--coating C: paper | treated | superhydrophobic: the glass's coating (sim::coating); the preset's
--aperture A: the lens's diameter, cm, focused on the glass (0: a pinhole); the preset's
--focus F: cm from the eye; the preset's
--humidity H: fog inside, 0..1; 0
--mist M: the rain's fine spray outside, 0..1; 0
--wipe X0,Y0,X1,Y1: a finger's trail through the fog at the end, cm on the pane; none
--wind KMH: air over the glass, km/h; 0
--wind-dir D: its direction on the pane, ° (180: up); 180
--roll D: the pane turned in its plane, °; 0
--size WxH: the picture's size in pixels; 512x395, the paper's
--out FILE: where the PNG goes; <preset>-<view>.png
--antialias A: on | covered | off: the anti-aliasing (optics::sampling: on, extra rays at the edges; covered, one ray and the drops' share of each pixel, as the GPU draws it); on
--supersample N: N×N rays a pixel, averaged in linear light (the ground truth), 1..16; none
--compare FILE: print how far the still is from the PNG in FILE (optics::image_error); none
--frames N: a sequence of N stills, FILE-0001.png…, 1/F s apart; 1
--fps F: the sequence's frames a second, each a step of 1/F s; 30";

/// The flags `OPTIONS` lists.
#[cfg(not(target_arch = "wasm32"))]
fn flags() -> impl Iterator<Item = &'static str> {
    OPTIONS.lines().filter_map(|l| l.split(' ').next())
}

/// The usage text, from `OPTIONS`.
fn usage() -> String {
    let mut s = String::from("rainpane-still [options]: a still of a preset as PNG\n\n");
    for line in OPTIONS.lines() {
        let (head, rest) = line.split_once(": ").unwrap_or((line, ""));
        let (help, default) = rest.rsplit_once("; ").unwrap_or((rest, ""));
        s += &format!("  {head:<24}{help} ({default})\n");
    }
    s + "  --help                  this text\n"
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--help" || a == "-h") {
        print!("{}", usage());
        return std::process::ExitCode::SUCCESS;
    }
    match still::run(&args) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("rainpane-still: {e}\n\n{}", usage());
            std::process::ExitCode::FAILURE
        }
    }
}

#[cfg(target_arch = "wasm32")]
mod still {
    pub fn run(_: &[String]) -> Result<(), Box<dyn std::error::Error>> {
        Err("the still renderer runs natively".into())
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod still {
    use rainpane::optics::{image_error::ImageError, lattice_view, Cuboid, Sampling};
    use rainpane::pane::param_values::Value;
    use rainpane::pane::{finger, preset_view, Background, RainPane};
    use rainpane::sim::{Preset, Simulation};
    use std::error::Error;
    use std::time::Instant;

    type Result<T> = std::result::Result<T, Box<dyn Error>>;

    /// What the command line asked for.
    struct Still {
        preset: Preset,
        seconds: Option<f32>,
        seed: u64,
        view: String,
        scene: String,
        fov: f32,
        size: (u32, u32),
        out: Option<String>,
        wipe: Option<[f32; 4]>,
        frames: usize,
        fps: f32,
        /// The pane's parameters, by the page's names (checked by the table).
        params: Vec<(String, Value)>,
        /// `--aperture` focuses on the glass unless `--focus` is given.
        focus_given: bool,
        /// How the CPU reference samples a pixel.
        sampling: Sampling,
        sampling_given: bool,
        compare: Option<String>,
    }

    impl Still {
        fn parse(args: &[String]) -> Result<Still> {
            let mut s = Still {
                preset: Preset::Fig11,
                seconds: None,
                seed: 1,
                view: "cpu".into(),
                scene: "day".into(),
                fov: rainpane::optics::backgrounds::DEFAULT_PHOTO_FOV_DEG,
                size: (512, 395),
                out: None,
                wipe: None,
                frames: 1,
                fps: 30.0,
                params: Vec::new(),
                focus_given: false,
                sampling: Sampling::Antialiased,
                sampling_given: false,
                compare: None,
            };
            let mut it = args.iter();
            while let Some(flag) = it.next() {
                if !super::flags().any(|f| f == flag) {
                    return Err(format!("unknown argument {flag:?}").into());
                }
                let v = it.next().ok_or(format!("{flag} needs a value"))?;
                s.set(flag, v).map_err(|e| format!("{flag} {v}: {e}"))?;
            }
            if !(1..=100_000).contains(&s.frames) {
                return Err(format!("--frames {}: expected 1..=100000", s.frames).into());
            }
            if !(s.fps.is_finite() && (1.0..=120.0).contains(&s.fps)) {
                return Err(format!("--fps {}: expected 1..=120", s.fps).into());
            }
            match s.view.as_str() {
                "cpu" => {}
                // The GPU anti-aliases as Sampling::Covered does, or not.
                "gpu" if matches!(s.sampling, Sampling::Grid(_)) => {
                    return Err("--supersample is the CPU reference's: use it with --view cpu".into());
                }
                "gpu" => {}
                _ if s.sampling_given => {
                    return Err("--antialias and --supersample draw the pane: use them with --view cpu or gpu".into());
                }
                _ => s.sampling = Sampling::Centre,
            }
            Ok(s)
        }

        fn set(&mut self, flag: &str, v: &str) -> Result<()> {
            let mut param = |name: &str, value: Value| self.params.push((name.into(), value));
            let number = |v: &str| -> Result<Value> { Ok(Value::Number(v.parse()?)) };
            match flag {
                "--preset" => self.preset = rainpane::pane::checks::preset_named(v)?,
                "--seconds" => self.seconds = Some(v.parse()?),
                "--seed" => self.seed = v.parse()?,
                "--view" => self.view = v.into(),
                "--scene" => self.scene = v.into(),
                "--fov" => self.fov = v.parse()?,
                "--size" => {
                    let (w, h) = v.split_once('x').ok_or("expected WxH")?;
                    self.size = (w.parse()?, h.parse()?);
                }
                "--out" => self.out = Some(v.into()),
                "--wipe" => {
                    let xs: Vec<f32> = v.split(',').map(str::parse).collect::<std::result::Result<_, _>>()?;
                    let xs: [f32; 4] = xs.try_into().map_err(|_| "expected X0,Y0,X1,Y1")?;
                    self.wipe = Some(xs);
                }
                "--antialias" => {
                    self.sampling_given = true;
                    self.sampling = match v {
                        "on" => Sampling::Antialiased,
                        "off" => Sampling::Centre,
                        "covered" => Sampling::Covered,
                        _ => return Err("expected on, off or covered".into()),
                    }
                }
                "--supersample" => {
                    self.sampling_given = true;
                    self.sampling = Sampling::parse_grid(v)?;
                }
                "--compare" => self.compare = Some(v.into()),
                "--frames" => self.frames = v.parse()?,
                "--fps" => self.fps = v.parse()?,
                "--rule" | "--wiper" | "--coating" => param(&flag[2..], Value::Text(v.into())),
                "--aperture" => param("aperture", number(v)?),
                "--focus" => {
                    param("focus", number(v)?);
                    self.focus_given = true;
                }
                "--humidity" | "--mist" | "--roll" => param(&flag[2..], number(v)?),
                "--wind" => param("windSpeed", number(v)?),
                "--wind-dir" => param("windDirection", number(v)?),
                _ => unreachable!("every flag of OPTIONS is handled"),
            }
            Ok(())
        }
    }

    /// The background the still asks for, made for the pane's view.
    fn background(s: &Still, pane: &mut RainPane) -> Result<Cuboid> {
        let view = pane.preset_view().clone();
        let (half, front) = (view.cuboid_half_extents, preset_view::STREET_FRONT);
        let street = |b: Background| b.street(s.preset).expect("a street");
        let photo = |path: &str| -> Result<image::RgbaImage> {
            Ok(rainpane::optics::photos::decode_photo(&std::fs::read(path)?)?)
        };
        match s.scene.as_str() {
            "test" => {}
            "day" | "night" => {
                pane.set_params(vec![("scene".into(), Value::Text(s.scene.clone()))])?;
                pane.finish_scene();
            }
            // The built-in street as a panorama or a photo would bring it:
            // through the projections of optics::backgrounds.
            "street-panorama" => pane.set_panorama(street(Background::Night).equirect(2048))?,
            "street-photo" => {
                let street = street(Background::Day).cuboid(half, front);
                // A 3:2 picture of the street at that field of view, with no
                // glass between (a pane of one lattice point, 2 mm across).
                let speck = Simulation::new(1, 1, rainpane::sim::Params::paper_table1(), 1)?;
                let mut camera = view.clone();
                camera.camera.fov_y_deg = 2.0 * ((s.fov.to_radians() * 0.5).tan() * 2.0 / 3.0).atan().to_degrees();
                camera.camera.aperture_cm = 0.0;
                let img = rainpane::optics::render_reference(&speck, &camera, &street, 900, 600);
                pane.set_photo(img, s.fov)?;
            }
            other => match other.split_once(':') {
                Some(("panorama", path)) => pane.set_panorama(photo(path)?)?,
                Some(("photo", path)) => pane.set_photo(photo(path)?, s.fov)?,
                _ => return Err(format!("unknown scene {other:?}").into()),
            },
        }
        Ok(pane.cuboid().clone())
    }

    pub fn run(args: &[String]) -> Result<()> {
        let mut s = Still::parse(args)?;
        let seconds = s.seconds.unwrap_or(s.preset.showcase_seconds());
        let out = s
            .out
            .clone()
            .unwrap_or_else(|| format!("{}-{}.png", s.preset.name(), s.view));
        // The `rain` preset as the page shows it: a window that has been raining.
        let mut pane = RainPane::new(s.preset, s.seed, Background::Test)?;
        pane.weather_now();
        if !s.focus_given && s.params.iter().any(|(k, _)| k == "aperture") {
            let glass = pane.preset_view().camera.eye.length();
            s.params.push(("focus".into(), Value::Number(f64::from(glass))));
        }
        pane.set_params(std::mem::take(&mut s.params))?;
        pane.step((seconds * 60.0).round() as usize)?;
        if let Some([x0, y0, x1, y1]) = s.wipe {
            pane.wipe_cm((x0, y0), (x1, y1), finger::FINGER_RADIUS_CM)?;
        }
        let t0 = Instant::now();
        let cuboid = background(&s, &mut pane)?;
        let scene_ms = t0.elapsed().as_secs_f64() * 1e3;
        let t1 = Instant::now();
        let view = pane.preset_view().clone();
        let (width, height) = s.size;
        let mut off = match s.view.as_str() {
            "gpu" => {
                let mut off = rainpane::render::Offscreen::new()?;
                off.renderer().set_antialias(s.sampling != Sampling::Centre);
                Some(off)
            }
            "lattice" | "cpu" => None,
            other => return Err(format!("unknown view {other:?}").into()),
        };
        let mut render = |sim: &Simulation| -> Result<image::RgbaImage> {
            Ok(match &mut off {
                Some(off) => off.render(sim, &view, &cuboid, width, height)?,
                None if s.view == "lattice" => {
                    let mut rgba = Vec::new();
                    lattice_view::mass_rgba(sim, &mut rgba);
                    let img =
                        image::RgbaImage::from_raw(sim.width() as u32, sim.height() as u32, rgba).ok_or("bad size")?;
                    let (w, h) = (img.width() * 2, img.height() * 2);
                    image::imageops::resize(&img, w, h, image::imageops::FilterType::Nearest)
                }
                None => {
                    rainpane::optics::render_reference_sampled(sim, &view, &cuboid, None, width, height, s.sampling)
                }
            })
        };
        // One still, or a sequence at a fixed step: the same run on any machine.
        let path = |k: usize| {
            if s.frames == 1 {
                return out.clone();
            }
            let p = std::path::Path::new(&out);
            let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or("frame");
            let ext = p.extension().and_then(|s| s.to_str()).unwrap_or("png");
            p.with_file_name(format!("{stem}-{:04}.{ext}", k + 1))
                .display()
                .to_string()
        };
        let mut last = None;
        for k in 0..s.frames {
            if k > 0 {
                pane.advance(1.0 / s.fps)?;
            }
            let img = render(pane.simulation())?;
            img.save(path(k))?;
            last = Some(img);
        }
        if let (Some(file), Some(img)) = (&s.compare, &last) {
            let truth = image::open(file)
                .map_err(|e| format!("--compare {file}: {e}"))?
                .to_rgba8();
            let e = ImageError::between(img, &truth).map_err(|e| format!("--compare {file}: {e}"))?;
            println!("{}: {e}", path(s.frames - 1));
        }
        let sim = pane.simulation();
        eprintln!(
            "{}: {:.1} s simulated, {} running, {} wet points; scene {scene_ms:.0} ms, {} render {:.0} ms for {} → {}",
            s.preset.title(),
            sim.time(),
            sim.running_count(),
            sim.wet_count(),
            s.view,
            t1.elapsed().as_secs_f64() * 1e3,
            s.frames,
            path(s.frames - 1)
        );
        Ok(())
    }
}
