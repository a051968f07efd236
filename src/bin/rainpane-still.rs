//! Renders a still of a preset to PNG: the mass lattice (Figs. 8–10), or the
//! view through the pane by the CPU reference renderer or the GPU renderer.
//! The preset's view, eye, lens and street are the page's (`app::pane`), so
//! a still shows what the page shows.
//!
//! cargo run --release --bin rainpane-still -- [options]   (or `cargo xtask still …`)
//!   --preset NAME    fig8 fig9 fig10 fig11 fig12 rain        (fig11)
//!   --seconds S      simulated seconds before the still      (the figure's own)
//!   --seed N                                                 (1)
//!   --view V         lattice | cpu | gpu                     (cpu)
//!   --scene S        day | night | test | street-panorama | street-photo
//!                    | panorama:FILE | photo:FILE            (day)
//!   --fov F          a photo's horizontal field of view, °  (60)
//!   --rule R         paper | blend                           (paper)
//!   --wiper M        off | intermittent | low | high         (off)
//!   --aperture A     the lens's diameter, cm; 0 = pinhole     (the preset's, as the page)
//!   --focus F        cm from the eye; default the glass
//!   --humidity H     fog inside, 0..1                        (0)
//!   --mist M         the rain's fine spray outside, 0..1     (0)
//!   --wipe X0,Y0,X1,Y1   a finger's trail through the fog, cm on the pane, at the end
//!   --wind KMH       air over the glass, km/h                (0)
//!   --wind-dir D     its direction on the pane, °; 180 = up  (180)
//!   --roll D         the pane turned in its plane, °         (0)
//!   --size WxH                                               (512x395, the paper's)
//!   --out FILE                                               (<preset>-<view>.png)
//!   --frames N       a sequence of N stills, FILE-0001.png…, 1/F s apart (1)
//!   --fps F          the sequence's frames a second: each a step of 1/F s (30)
#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> Result<(), Box<dyn std::error::Error>> {
    use rainpane::app::{lattice_view, pane, Background};
    use rainpane::optics::{Cuboid, RayRule};
    use rainpane::sim::Preset;
    use std::time::Instant;

    let mut preset = Preset::Fig11;
    let mut seconds: Option<f32> = None;
    let mut seed = 1u64;
    let mut view_kind = "cpu".to_string();
    let mut scene = "day".to_string();
    let mut rule = RayRule::OneDirection;
    let (mut width, mut height) = (512u32, 395u32);
    let mut out: Option<String> = None;
    let mut wiper = rainpane::sim::WiperMode::Off;
    let mut fov = rainpane::optics::backgrounds::DEFAULT_PHOTO_FOV_DEG;
    let (mut aperture, mut focus, mut humidity, mut mist, mut wipe) = (None::<f32>, None::<f32>, 0.0f32, 0.0f32, None);
    let (mut wind, mut wind_dir, mut roll) = (0.0f32, 180.0f32, 0.0f32);
    let (mut frames, mut fps) = (1usize, 30.0f32);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--preset" => {
                let v = val()?;
                preset = Preset::from_name(&v).ok_or(format!("unknown preset {v:?}"))?;
            }
            "--seconds" => seconds = Some(val()?.parse()?),
            "--seed" => seed = val()?.parse()?,
            "--view" => view_kind = val()?,
            "--scene" => scene = val()?,
            "--rule" => {
                let v = val()?;
                rule = RayRule::from_name(&v).ok_or(format!("unknown rule {v:?}"))?;
            }
            "--size" => {
                let v = val()?;
                let (w, h) = v.split_once('x').ok_or("--size wants WxH")?;
                (width, height) = (w.parse()?, h.parse()?);
            }
            "--out" => out = Some(val()?),
            "--fov" => fov = val()?.parse()?,
            "--wiper" => {
                let v = val()?;
                wiper = rainpane::sim::WiperMode::from_name(&v).ok_or(format!("unknown wiper mode {v:?}"))?;
            }
            "--aperture" => aperture = Some(val()?.parse()?),
            "--focus" => focus = Some(val()?.parse()?),
            "--humidity" => humidity = val()?.parse()?,
            "--mist" => mist = val()?.parse()?,
            "--wipe" => {
                let v: Vec<f32> = val()?.split(',').map(|x| x.parse()).collect::<Result<_, _>>()?;
                if v.len() != 4 {
                    return Err("--wipe wants X0,Y0,X1,Y1".into());
                }
                wipe = Some([v[0], v[1], v[2], v[3]]);
            }
            "--wind" => wind = val()?.parse()?,
            "--wind-dir" => wind_dir = val()?.parse()?,
            "--roll" => roll = val()?.parse()?,
            "--frames" => frames = val()?.parse()?,
            "--fps" => fps = val()?.parse()?,
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    if !(1..=100_000).contains(&frames) {
        return Err(format!("--frames {frames}: expected 1..=100000").into());
    }
    if !(fps.is_finite() && (1.0..=120.0).contains(&fps)) {
        return Err(format!("--fps {fps}: expected 1..=120").into());
    }
    let seconds = seconds.unwrap_or(preset.showcase_seconds());
    let out = out.unwrap_or_else(|| format!("{}-{}.png", preset.name(), view_kind));
    // The `rain` preset as the page shows it: a window that has been raining.
    let mut sim = preset.build_weathered(seed);
    if wiper != rainpane::sim::WiperMode::Off || humidity > 0.0 || mist > 0.0 || wind > 0.0 || roll != 0.0 {
        let p = rainpane::sim::Params {
            wiper,
            humidity,
            mist,
            wind_kmh: wind,
            wind_dir_deg: wind_dir,
            roll_deg: roll,
            ..sim.params().clone()
        };
        sim.set_params(p)?;
    }
    for _ in 0..(seconds * 60.0).round() as usize {
        sim.step(1.0 / 60.0)?;
    }
    let mut view = pane::view_for(preset);
    view.rule = rule;
    if let Some(a) = aperture {
        view = view.focused_on_glass(a);
    }
    if let Some(f) = focus {
        view.camera.focus_cm = f;
    }
    if let Some([x0, y0, x1, y1]) = wipe {
        sim.wipe_fog(x0, y0, x1, y1, rainpane::app::finger::FINGER_RADIUS_CM)?;
    }
    let half = view.cuboid_half_extents;
    let street = |b: Background| b.street(preset).expect("a street");
    let front = pane::STREET_FRONT;
    let t0 = Instant::now();
    let cuboid = match scene.as_str() {
        "day" => street(Background::Day).cuboid(half, front),
        "night" => street(Background::Night).cuboid(half, front),
        "test" => Cuboid::test_pattern(512),
        // The built-in street as a panorama or a photo would bring it: through
        // the projections of optics::backgrounds.
        "street-panorama" => Cuboid::from_equirect(&street(Background::Night).equirect(2048), half, front)?,
        "street-photo" => {
            let street = street(Background::Day).cuboid(half, front);
            // A 3:2 picture of the street at that field of view, with no glass
            // between (a pane of one lattice point, 2 mm across).
            let speck = rainpane::sim::Simulation::new(1, 1, rainpane::sim::Params::paper_table1(), 1)?;
            let mut camera = view.clone();
            camera.camera.fov_y_deg = 2.0 * ((fov.to_radians() * 0.5).tan() * 2.0 / 3.0).atan().to_degrees();
            camera.camera.aperture_cm = 0.0;
            let photo = rainpane::optics::render_reference(&speck, &camera, &street, 900, 600);
            Cuboid::from_photo(&photo, fov, half, view.eye_in_cuboid(), front)?
        }
        other => match other.split_once(':') {
            Some(("panorama", path)) => {
                let img = rainpane::optics::photos::decode_photo(&std::fs::read(path)?)?;
                Cuboid::from_equirect(&img, half, front)?
            }
            Some(("photo", path)) => {
                let img = rainpane::optics::photos::decode_photo(&std::fs::read(path)?)?;
                Cuboid::from_photo(&img, fov, half, view.eye_in_cuboid(), front)?
            }
            _ => return Err(format!("unknown scene {other:?}").into()),
        },
    };
    let scene_ms = t0.elapsed().as_secs_f64() * 1e3;
    let t1 = Instant::now();
    let mut off = match view_kind.as_str() {
        "gpu" => Some(rainpane::render::Offscreen::new()?),
        "lattice" | "cpu" => None,
        other => return Err(format!("unknown view {other:?}").into()),
    };
    let mut render = |sim: &rainpane::sim::Simulation| -> Result<image::RgbaImage, Box<dyn std::error::Error>> {
        Ok(match &mut off {
            Some(off) => off.render(sim, &view, &cuboid, width, height)?,
            None if view_kind == "lattice" => {
                let mut rgba = Vec::new();
                lattice_view::mass_rgba(sim, &mut rgba);
                let img =
                    image::RgbaImage::from_raw(sim.width() as u32, sim.height() as u32, rgba).ok_or("bad size")?;
                image::imageops::resize(
                    &img,
                    img.width() * 2,
                    img.height() * 2,
                    image::imageops::FilterType::Nearest,
                )
            }
            None => rainpane::optics::render_reference(sim, &view, &cuboid, width, height),
        })
    };
    // One still, or a sequence at a fixed step: the same run on any machine.
    let path = |k: usize| {
        if frames == 1 {
            return out.clone();
        }
        let p = std::path::Path::new(&out);
        let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or("frame");
        let ext = p.extension().and_then(|s| s.to_str()).unwrap_or("png");
        p.with_file_name(format!("{stem}-{:04}.{ext}", k + 1))
            .display()
            .to_string()
    };
    for k in 0..frames {
        if k > 0 {
            sim.step(1.0 / fps)?;
        }
        render(&sim)?.save(path(k))?;
    }
    let last = path(frames - 1);
    eprintln!(
        "{}: {:.1} s simulated, {} running, {} wet points; scene {scene_ms:.0} ms, {view_kind} render {:.0} ms for {frames} → {last}",
        preset.title(),
        sim.time(),
        sim.running_count(),
        sim.wet_count(),
        t1.elapsed().as_secs_f64() * 1e3
    );
    Ok(())
}
