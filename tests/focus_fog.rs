//! The camera and the glass beyond the paper: the thin lens (optics::lens),
//! and fog and mist (sim::film, optics::film, optics::compose), on the CPU
//! reference. The GPU is held to the same pictures in tests/render_gpu.rs.

use image::RgbaImage;
use rainpane::optics::{render_reference, Cuboid, Pane, StreetScene, TimeOfDay, View};
use rainpane::sim::{Params, Simulation};

const W: u32 = 256;
const H: u32 = 198;

fn street(view: &View) -> Cuboid {
    StreetScene::new(TimeOfDay::Day, 400.0).cuboid(view.cuboid_half_extents, 512)
}

/// The figure presets' 51.2 × 39.6 cm pane, still (no rain, no running).
fn pane_sim(params: Params) -> Simulation {
    Simulation::new(256, 198, params, 3).unwrap()
}

fn still() -> Params {
    Params {
        static_critical_mass: 100.0,
        dynamic_critical_mass: 50.0,
        ..Params::paper_table1()
    }
}

fn luma(img: &RgbaImage, x: u32, y: u32) -> f32 {
    let p = img.get_pixel(x, y);
    0.299 * p[0] as f32 + 0.587 * p[1] as f32 + 0.114 * p[2] as f32
}

/// Mean squared Laplacian of the luma over the pixels `inside` keeps: the
/// image's high-frequency energy there.
fn hf_energy(img: &RgbaImage, inside: impl Fn(u32, u32) -> bool) -> f32 {
    let (mut sum, mut n) = (0.0f64, 0u32);
    for y in 1..img.height() - 1 {
        for x in 1..img.width() - 1 {
            if !inside(x, y) {
                continue;
            }
            let l = 4.0 * luma(img, x, y)
                - luma(img, x - 1, y)
                - luma(img, x + 1, y)
                - luma(img, x, y - 1)
                - luma(img, x, y + 1);
            sum += (l * l) as f64;
            n += 1;
        }
    }
    assert!(n > 50, "too few pixels measured: {n}");
    (sum / n as f64) as f32
}

/// Local contrast: the mean absolute difference of neighbouring lumas.
fn contrast(img: &RgbaImage, inside: impl Fn(u32, u32) -> bool) -> f32 {
    let (mut sum, mut n) = (0.0f64, 0u32);
    for y in 0..img.height() - 1 {
        for x in 0..img.width() - 1 {
            if inside(x, y) {
                sum += ((luma(img, x, y) - luma(img, x + 1, y)).abs() + (luma(img, x, y) - luma(img, x, y + 1)).abs())
                    as f64;
                n += 1;
            }
        }
    }
    assert!(n > 50, "too few pixels measured: {n}");
    (sum / n as f64) as f32
}

/// The pixel where pane point (a, b) cm is seen, in a W × H frame.
fn pixel_of(view: &View, pane: &Pane, a: f32, b: f32) -> (f32, f32) {
    let q = pane.to_world(a, b, 0.0);
    let (r, u, f) = view.basis();
    let d = q - view.camera.eye;
    let t = (view.camera.fov_y_deg.to_radians() * 0.5).tan();
    let (x, y) = (d.dot(r) / d.dot(f) / (t * W as f32 / H as f32), d.dot(u) / d.dot(f) / t);
    ((x + 1.0) * 0.5 * W as f32, (1.0 - y) * 0.5 * H as f32)
}

fn pane_of(sim: &Simulation, view: &View) -> Pane {
    rainpane::optics::pane_of(sim, view)
}

#[test]
fn aperture_zero_is_the_pinhole_whatever_the_focus() {
    let mut sim = pane_sim(still());
    sim.scatter(300, 0.01, 0.08).unwrap();
    let view = View::windowpane();
    let cuboid = street(&view);
    let pinhole = render_reference(&sim, &view, &cuboid, W, H);
    let mut v = view.clone();
    v.camera.focus_cm = 700.0;
    assert_eq!(render_reference(&sim, &v, &cuboid, W, H), pinhole);
    // The lens closed down to nothing is the pinhole too.
    let v = view.focused_on_glass(0.0);
    assert_eq!(render_reference(&sim, &v, &cuboid, W, H), pinhole);
}

/// One big droplet in the middle of the pane, and its footprint in pixels
/// (the middle half of its radius, where it shows the street inverted).
fn one_drop() -> (Simulation, impl Fn(u32, u32) -> bool, impl Fn(u32, u32) -> bool) {
    let mut sim = pane_sim(still());
    sim.add_water(128, 99, 6.0).unwrap();
    let view = View::windowpane();
    let pane = pane_of(&sim, &view);
    let d = sim.droplets().next().unwrap();
    let p = sim.params().pitch_cm;
    let foot = rainpane::sim::contact_radius(d.mass, d.contact_angle);
    let (cx, cy) = pixel_of(&view, &pane, (d.i as f32 + 0.5) * p, (d.j as f32 + 0.5) * p);
    let (ex, _) = pixel_of(&view, &pane, (d.i as f32 + 0.5) * p + foot, (d.j as f32 + 0.5) * p);
    let r = (ex - cx).abs();
    assert!(r > 8.0, "the droplet is {r} px across");
    let inner = move |x: u32, y: u32| ((x as f32 - cx).powi(2) + (y as f32 - cy).powi(2)).sqrt() < 0.5 * r;
    let outer = move |x: u32, y: u32| ((x as f32 - cx).powi(2) + (y as f32 - cy).powi(2)).sqrt() > 2.0 * r;
    (sim, inner, outer)
}

#[test]
fn focused_on_the_glass_the_street_blurs_and_the_droplet_stays_sharp() {
    let (sim, inner, outer) = one_drop();
    let view = View::windowpane();
    let cuboid = street(&view);
    let energies: Vec<(f32, f32)> = [0.0, 0.5, 2.0]
        .iter()
        .map(|&a| {
            let img = render_reference(&sim, &view.focused_on_glass(a), &cuboid, W, H);
            (hf_energy(&img, &outer), hf_energy(&img, &inner))
        })
        .collect();
    eprintln!("focused on the glass, (street, droplet) by aperture 0, 0.5, 2 cm: {energies:?}");
    assert!(energies[1].0 < 0.7 * energies[0].0, "{energies:?}");
    assert!(energies[2].0 < 0.5 * energies[1].0, "{energies:?}");
    // The droplet's picture of the street lies at the glass: as sharp.
    for e in &energies[1..] {
        assert!(e.1 > 0.9 * energies[0].1, "{energies:?}");
    }
}

#[test]
fn focused_on_the_street_the_droplet_blurs_and_the_street_stays_sharp() {
    let (sim, inner, outer) = one_drop();
    let view = View::windowpane();
    let cuboid = street(&view);
    let pinhole = render_reference(&sim, &view, &cuboid, W, H);
    let mut v = view.focused_on_glass(1.0);
    v.camera.focus_cm = 1000.0;
    let img = render_reference(&sim, &v, &cuboid, W, H);
    let (s0, d0) = (hf_energy(&pinhole, &outer), hf_energy(&pinhole, &inner));
    let (s1, d1) = (hf_energy(&img, &outer), hf_energy(&img, &inner));
    eprintln!("focused on the street: street {s0} → {s1}, droplet {d0} → {d1}");
    assert!(d1 < 0.5 * d0, "the droplet kept its detail: {d0} → {d1}");
    // The street's front face lies 1000 cm ahead, about where the focus is.
    assert!(s1 > 0.8 * s0, "the street lost its detail: {s0} → {s1}");
}

fn fogged(seconds: f32) -> Simulation {
    let mut sim = pane_sim(Params {
        humidity: 1.0,
        ..still()
    });
    for _ in 0..(seconds * 30.0) as usize {
        sim.step(1.0 / 30.0).unwrap();
    }
    sim
}

#[test]
fn fog_lowers_the_contrast_and_a_wipe_restores_it_along_its_path_only() {
    let view = View::windowpane();
    let cuboid = street(&view);
    let clear = render_reference(&pane_sim(still()), &view, &cuboid, W, H);
    let mut sim = fogged(30.0);
    let pane = pane_of(&sim, &view);
    // A finger across the middle, 10 cm to 40 cm, at 20 cm down.
    sim.wipe_fog(10.0, 20.0, 40.0, 20.0, 1.5).unwrap();
    let img = render_reference(&sim, &view, &cuboid, W, H);
    let (x0, y) = pixel_of(&view, &pane, 14.0, 20.0);
    let (x1, _) = pixel_of(&view, &pane, 36.0, 20.0);
    let (_, dy) = pixel_of(&view, &pane, 14.0, 20.8);
    let band = (dy - y).abs();
    let on_path = |x: u32, yy: u32| (x as f32) > x0 && (x as f32) < x1 && (yy as f32 - y).abs() < band;
    let (_, y_off) = pixel_of(&view, &pane, 14.0, 30.0);
    let off_path = |x: u32, yy: u32| (x as f32) > x0 && (x as f32) < x1 && (yy as f32 - y_off).abs() < band;
    let (c_clear_on, c_clear_off) = (contrast(&clear, on_path), contrast(&clear, off_path));
    let (c_on, c_off) = (contrast(&img, on_path), contrast(&img, off_path));
    eprintln!(
        "contrast clear {c_clear_on:.2} / {c_clear_off:.2}, fogged and wiped: on the path {c_on:.2}, off it {c_off:.2}"
    );
    assert!(
        c_off < 0.6 * c_clear_off,
        "fog left the contrast: {c_clear_off} → {c_off}"
    );
    assert!(
        c_on > 0.85 * c_clear_on,
        "the wipe did not clear: {c_clear_on} → {c_on}"
    );
    // Fog is pale: the room's light it sends back.
    let mean = |img: &RgbaImage| (0..W).map(|x| luma(img, x, y_off as u32)).sum::<f32>() / W as f32;
    assert!((mean(&img) - mean(&clear)).abs() > 1.0);
}

#[test]
fn fog_is_water_in_the_ledger_and_a_wipe_piles_it_at_the_trail_edges() {
    let mut sim = fogged(30.0);
    let film = sim.film().unwrap();
    let before = film.fog_mass();
    assert!(before > 0.0);
    let books = film.condensed() - film.fog_evaporated() - film.fingered() - film.beaded();
    assert!((books - before).abs() < 1e-9 + 1e-6 * before, "{books} vs {before}");
    let p = sim.params().pitch_cm;
    let at = |sim: &Simulation, cm_x: f32, cm_y: f32| sim.film().unwrap().fog((cm_x / p) as usize, (cm_y / p) as usize);
    let (mid, edge, far) = (at(&sim, 25.0, 20.0), at(&sim, 25.0, 21.8), at(&sim, 25.0, 30.0));
    sim.wipe_fog(10.0, 20.0, 40.0, 20.0, 1.5).unwrap();
    let film = sim.film().unwrap();
    let books = film.condensed() - film.fog_evaporated() - film.fingered() - film.beaded();
    assert!((books - film.fog_mass()).abs() < 1e-9 + 1e-6 * before);
    assert!(film.fingered() > 0.0 && film.fog_mass() < before);
    assert_eq!(at(&sim, 25.0, 20.0), 0.0, "the trail's middle keeps fog");
    assert!(
        at(&sim, 25.0, 21.8) > 1.5 * edge,
        "no pile at the edge: {edge} → {}",
        at(&sim, 25.0, 21.8)
    );
    assert_eq!(at(&sim, 25.0, 30.0), far, "fog away from the finger changed");
    assert!(mid > 0.0);
    // It fogs again: in 20 s at humidity 1 the trail's middle is back above half.
    for _ in 0..600 {
        sim.step(1.0 / 30.0).unwrap();
    }
    assert!(at(&sim, 25.0, 20.0) > 0.5 * mid, "{} of {mid}", at(&sim, 25.0, 20.0));
    // Dry air takes it away again.
    let mut p = sim.params().clone();
    p.humidity = 0.0;
    sim.set_params(p).unwrap();
    let was = sim.film().unwrap().fog_mass();
    for _ in 0..900 {
        sim.step(1.0 / 30.0).unwrap();
    }
    let film = sim.film().unwrap();
    assert!(film.fog_mass() < 0.5 * was);
    let books = film.condensed() - film.fog_evaporated() - film.fingered() - film.beaded();
    assert!((books - film.fog_mass()).abs() < 1e-9 + 1e-6 * film.condensed());
}

#[test]
fn mist_lands_with_the_rain_and_running_droplets_leave_clean_trails() {
    let mut sim = Simulation::new(
        256,
        198,
        Params {
            mist: 1.0,
            ..Params::windowpane_rain()
        },
        5,
    )
    .unwrap();
    for _ in 0..20 * 30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    let film = sim.film().unwrap();
    let mist = film.mist_mass();
    assert!(mist > 0.0 && film.mist_taken() > 0.0);
    let books = film.mist_landed() - film.mist_evaporated() - film.mist_taken();
    assert!(
        (books - mist).abs() < 1e-9 + 1e-6 * film.mist_landed(),
        "{books} vs {mist}"
    );
    // The lattice's ledger holds with the mist it took up counted as fed.
    let lattice = sim.total_mass() + sim.drained_mass() + sim.evaporated_mass();
    assert!((sim.fed_mass() - lattice).abs() < 1e-9 + 1e-6 * sim.fed_mass());
    // Where water stands or ran there is far less mist than on dry glass.
    let (mut wet, mut nw, mut dry, mut nd) = (0.0f64, 0, 0.0f64, 0);
    for j in 0..sim.height() {
        for i in 0..sim.width() {
            let m = film.mist(i, j) as f64;
            if sim.mass(i, j) > 0.0 {
                wet += m;
                nw += 1;
            } else {
                dry += m;
                nd += 1;
            }
        }
    }
    let (wet, dry) = (wet / nw as f64, dry / nd as f64);
    eprintln!("mist per point: under water {wet:e} g, on dry glass {dry:e} g");
    assert!(wet < 0.3 * dry, "{wet} vs {dry}");
}

#[test]
fn fog_and_mist_survive_a_snapshot() {
    let mut sim = fogged(5.0);
    sim.wipe_fog(5.0, 5.0, 20.0, 15.0, 1.5).unwrap();
    let back = Simulation::restore(&sim.snapshot()).unwrap();
    assert_eq!(back.film(), sim.film());
    let (mut a, mut b) = (sim, back);
    for _ in 0..30 {
        a.step(1.0 / 30.0).unwrap();
        b.step(1.0 / 30.0).unwrap();
    }
    assert_eq!(a.film(), b.film());
}

#[test]
fn bad_wipes_and_film_parameters_are_refused() {
    let mut sim = fogged(1.0);
    let before = sim.film().unwrap().clone();
    assert!(sim.wipe_fog(f32::NAN, 1.0, 2.0, 2.0, 1.5).is_err());
    assert!(sim.wipe_fog(1.0, 1.0, 2.0, 2.0, 0.0).is_err());
    assert!(sim.wipe_fog(1.0, 1.0, 2.0, f32::INFINITY, 1.5).is_err());
    assert_eq!(sim.film().unwrap(), &before);
    for (humidity, mist) in [(1.5, 0.0), (-0.1, 0.0), (0.0, f32::NAN), (0.0, 2.0)] {
        let p = Params {
            humidity,
            mist,
            ..Params::paper_table1()
        };
        assert!(sim.set_params(p).is_err(), "humidity {humidity}, mist {mist} accepted");
    }
}

#[test]
fn the_wipers_clear_the_mist_where_they_pass() {
    use rainpane::sim::WiperMode;
    let mut sim = Simulation::new(
        256,
        198,
        Params {
            mist: 1.0,
            rain_rate: 2000.0,
            ..Params::windshield()
        },
        9,
    )
    .unwrap();
    for _ in 0..10 * 30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    let before = sim.film().unwrap().mist_mass();
    let mut p = sim.params().clone();
    p.wiper = WiperMode::High;
    p.rain_rate = 0.0;
    sim.set_params(p).unwrap();
    for _ in 0..30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    let film = sim.film().unwrap();
    eprintln!("mist before the sweep {before:e} g, after {:e} g", film.mist_mass());
    assert!(film.mist_mass() < 0.6 * before, "{before} → {}", film.mist_mass());
    let books = film.mist_landed() - film.mist_evaporated() - film.mist_taken();
    assert!((books - film.mist_mass()).abs() < 1e-9 + 1e-6 * film.mist_landed());
    let lattice = sim.total_mass() + sim.drained_mass() + sim.evaporated_mass();
    assert!((sim.fed_mass() - lattice).abs() < 1e-9 + 1e-6 * sim.fed_mass());
}

#[test]
fn fog_a_finger_gathers_past_the_critical_mass_beads_and_runs_down_inside() {
    let mut sim = pane_sim(Params {
        humidity: 1.0,
        ..Params::paper_table1()
    });
    for _ in 0..120 * 30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    // Strokes fanning in to one point, 22 cm long each, three times round:
    // the ridges they push up bead, and the next rounds gather the beads.
    let (ex, ey) = (25.0f32, 15.0f32);
    for k in 0..48 {
        // Each round between the last one's strokes.
        let a = std::f32::consts::PI * (0.1 + 0.8 * ((k % 16) as f32 + (k / 16) as f32 / 3.0) / 16.0);
        let (sx, sy) = (ex + 22.0 * a.cos(), ey + 22.0 * a.sin());
        // A drag, as the page sends it: short steps.
        let steps = 40;
        for s in 0..steps {
            let t0 = s as f32 / steps as f32;
            let t1 = (s + 1) as f32 / steps as f32;
            let at = |t: f32| (sx + t * (ex - sx), sy + t * (ey - sy));
            let (x0, y0) = at(t0);
            let (x1, y1) = at(t1);
            sim.wipe_fog(x0, y0, x1, y1, 0.75).unwrap();
        }
    }
    {
        let f = sim.film().unwrap().fog_field();
        let most = f.iter().cloned().fold(0.0f32, f32::max);
        let sum: f64 = f.iter().map(|&m| m as f64).sum();
        eprintln!(
            "after the strokes: the fullest point {most:e} g, fog {sum:.4} g, taken by the finger {:.4} g",
            sim.film().unwrap().fingered()
        );
    }
    // Where the finger stopped, the pile beads up.
    for _ in 0..30 {
        sim.step(1.0 / 30.0).unwrap();
    }
    let film = sim.film().unwrap();
    let inside = sim.inside().expect("the piles beaded up");
    eprintln!(
        "beaded {:.4} g into {} wet points inside, the heaviest {:.3} g (m_c^s {} g)",
        film.beaded(),
        inside.wet_count(),
        inside.droplets().map(|d| d.mass).fold(0.0, f32::max),
        inside.params().static_critical_mass
    );
    assert!((inside.fed_mass() - film.beaded()).abs() < 1e-9 + 1e-6 * film.beaded());
    let books = film.condensed() - film.fog_evaporated() - film.fingered() - film.beaded();
    assert!((books - film.fog_mass()).abs() < 1e-9 + 1e-6 * film.condensed());
    // It runs down by eq. 1–7, as the rain outside does.
    let start: f32 = inside.droplets().map(|d| d.mass * d.j as f32).sum::<f32>() / inside.total_mass() as f32;
    let mut ran = inside.running_count();
    for _ in 0..90 {
        sim.step(1.0 / 30.0).unwrap();
        ran = ran.max(sim.inside().unwrap().running_count());
    }
    let inside = sim.inside().unwrap();
    let end: f32 = inside.droplets().map(|d| d.mass * d.j as f32).sum::<f32>() / inside.total_mass().max(1e-12) as f32;
    eprintln!(
        "running at most {ran}; the water's mean row {start:.1} → {end:.1}, drained {:.4} g",
        inside.drained_mass()
    );
    assert!(ran > 0, "nothing ran inside");
    assert!(
        end > start + 2.0 || inside.drained_mass() > 0.0,
        "the water stayed: row {start} → {end}"
    );
    // And a snapshot carries it.
    let back = Simulation::restore(&sim.snapshot()).unwrap();
    assert_eq!(back.inside().unwrap().total_mass(), inside.total_mass());
}
