//! Furmidge's retention and the coatings (`sim::retention`, `sim::coating`):
//! the critical angle's law measured by tilting the simulation's pane, the
//! size window of beads in wind, the ledger, and the paper's glass as it was.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::sim::coating::{Coating, PAPER_GLASS, SUPERHYDROPHOBIC, TREATED};
use rainpane::sim::force::{cross_section_per_mass_2_3, drag_coefficient, AIR_DENSITY, GRAVITY};
use rainpane::sim::retention::{grip_per_mass_1_3, FURMIDGE_K, SURFACE_TENSION};
use rainpane::sim::*;

mod common;
use common::{ledger_error, run, H};

/// `coating` on glass of uniform affinity, no rain, strict paper mode.
fn coated(coating: Coating, p: Params) -> Params {
    let mut p = Params {
        affinity_mean: 0.5,
        affinity_contrast: 0.0,
        ..p
    };
    coating.apply(&mut p);
    p
}

/// The pane's angle, raised 0.05° a step from 0.05°, at which a droplet of
/// `m` grams first runs.
fn critical_angle(coating: Coating, m: f32) -> f32 {
    let mut p = coated(
        coating,
        Params {
            angle_deg: 0.05,
            ..Params::paper_table1()
        },
    );
    let mut sim = Simulation::new(21, 21, p.clone(), 1).unwrap();
    sim.add_water(10, 10, m).unwrap();
    while p.angle_deg < 90.0 {
        sim.step(H).unwrap();
        if sim.running_count() > 0 {
            return p.angle_deg;
        }
        p.angle_deg = (p.angle_deg + 0.05).min(90.0);
        sim.set_params(p.clone()).unwrap();
    }
    90.0
}

/// Least squares slope of `y` on `x`.
fn slope(xy: &[(f64, f64)]) -> f64 {
    let n = xy.len() as f64;
    let (mx, my) = (
        xy.iter().map(|p| p.0).sum::<f64>() / n,
        xy.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = xy.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xy.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// The contact width of eq. 9–11's cap, cm: `2 r(m, θ) sin θ`.
fn width(m: f64, theta_deg: f32) -> f64 {
    let t = theta_deg.to_radians();
    2.0 * droplet_radius(m as f32, t) as f64 * (t as f64).sin()
}

#[test]
fn on_treated_glass_the_critical_angle_falls_as_the_mass_to_the_minus_two_thirds() {
    let [theta, theta_a, theta_r] = TREATED.angles_deg;
    let dcos = (theta_r as f64).to_radians().cos() - (theta_a as f64).to_radians().cos();
    let mut points = Vec::new();
    // 5 µL to 50 µL: a decade of mass, critical angles from 44° down to 8°.
    for m in [0.005f32, 0.008, 0.0125, 0.02, 0.032, 0.05] {
        let alpha = critical_angle(TREATED, m);
        assert!(alpha < 90.0, "{m} g never ran");
        let sin_a = (alpha as f64).to_radians().sin();
        points.push(((m as f64).ln(), sin_a.ln()));
        // At the threshold the weight's share along the pane is the grip.
        let k = m as f64 * GRAVITY * sin_a / (SURFACE_TENSION * width(m as f64, theta) * dcos);
        assert!((k / FURMIDGE_K - 1.0).abs() < 0.05, "{m} g at {alpha}°: k = {k}");
    }
    let s = slope(&points);
    assert!((s + 2.0 / 3.0).abs() <= 0.07, "log sin α_c against log m: slope {s}");
    // A 20 µL bead slides at about 16° (the coating's docs).
    let a20 = critical_angle(TREATED, 0.02);
    assert!((15.0..17.0).contains(&a20), "20 µL at {a20}°");
}

#[test]
fn superhydrophobic_beads_roll_at_a_degree_or_less() {
    let a = critical_angle(SUPERHYDROPHOBIC, 0.02);
    assert!(a <= 1.0, "20 µL at {a}°");
}

#[test]
fn the_papers_retention_holds_every_droplet_with_the_same_force() {
    // m sin α_c = m_c^s(90°): the slope is −1, not −2/3.
    let mut points = Vec::new();
    for m in [0.2f32, 0.3, 0.5, 0.8, 1.2, 2.0] {
        let alpha = critical_angle(PAPER_GLASS, m);
        points.push(((m as f64).ln(), (alpha as f64).to_radians().sin().ln()));
    }
    let s = slope(&points);
    assert!((s + 1.0).abs() < 0.03, "slope {s}");
}

/// Where a bead of `m` grams on a vertical treated pane goes in air running
/// up it at `kmh`, seen at its first move within 3 s: -1 up, 0 nowhere,
/// +1 down.
fn outcome(m: f32, kmh: f32) -> i32 {
    let p = coated(
        TREATED,
        Params {
            wind_kmh: kmh,
            wind_dir_deg: 180.0,
            ..Params::paper_table1()
        },
    );
    let mut sim = Simulation::new(21, 81, p, 1).unwrap();
    sim.add_water(10, 40, m).unwrap();
    for _ in 0..180 {
        sim.step(H).unwrap();
        let d = sim
            .droplets()
            .max_by(|a, b| a.mass.total_cmp(&b.mass))
            .expect("still on the pane");
        if d.j != 40 {
            return if d.j < 40 { -1 } else { 1 };
        }
    }
    0
}

#[test]
fn in_wind_up_a_treated_pane_small_beads_stay_middling_ones_climb_and_large_ones_fall() {
    // 0.01 µL to 1 mL. Above about 25 km/h the drag (∝ m^(2/3)) beats
    // weight and grip together for a band of sizes; the grip (∝ m^(1/3))
    // holds the smallest, and weight (∝ m) pulls the largest down; between
    // the band and those, beads the two forces balance stay put too.
    let masses: Vec<f32> = (0..51).map(|n| 1.0e-5 * 1.26f32.powi(n)).collect();
    let mut bounds = Vec::new();
    for kmh in [30.0, 33.0, 36.0] {
        let seen: Vec<i32> = masses.iter().map(|&m| outcome(m, kmh)).collect();
        let first_up = seen
            .iter()
            .position(|&o| o == -1)
            .unwrap_or_else(|| panic!("none climbs at {kmh}: {seen:?}"));
        let last_up = seen.iter().rposition(|&o| o == -1).unwrap();
        let first_down = seen
            .iter()
            .position(|&o| o == 1)
            .unwrap_or_else(|| panic!("none falls at {kmh}: {seen:?}"));
        // Pinned, up, (pinned,) down: each in one band, in that order of size.
        assert!(0 < first_up && last_up < first_down, "{kmh} km/h: {seen:?}");
        assert!(seen[..first_up].iter().all(|&o| o == 0), "{kmh} km/h: {seen:?}");
        assert!(
            seen[first_up..=last_up].iter().all(|&o| o == -1),
            "{kmh} km/h: {seen:?}"
        );
        assert!(
            seen[last_up + 1..first_down].iter().all(|&o| o == 0),
            "{kmh} km/h: {seen:?}"
        );
        assert!(seen[first_down..].iter().all(|&o| o == 1), "{kmh} km/h: {seen:?}");
        bounds.push((masses[first_up], masses[last_up], masses[first_down]));
    }
    // Faster air frees smaller beads and carries up and holds larger ones.
    for w in bounds.windows(2) {
        assert!(w[1].0 <= w[0].0 && w[1].1 >= w[0].1 && w[1].2 >= w[0].2, "{bounds:?}");
    }
    let (slow, fast) = (bounds[0], bounds[2]);
    assert!(fast.0 < slow.0 && fast.1 > slow.1 && fast.2 > slow.2, "{bounds:?}");
}

/// The model's critical air speed for a bead of `ul` µL on a level pane of
/// `coating`, km/h: the drag `½ ρ C A(m) U²` equals the grip.
fn critical_speed_kmh(coating: Coating, ul: f64) -> f64 {
    let p = coated(coating, Params::paper_table1());
    let m = ul * 1e-3;
    let per_u2 = 0.5 * AIR_DENSITY * drag_coefficient() * cross_section_per_mass_2_3(p.contact_angle_deg);
    let grip = grip_per_mass_1_3(&p) * m.cbrt();
    (grip / (per_u2 * m.powf(2.0 / 3.0))).sqrt() / 100.0 * 3.6
}

/// The Weber-number estimate: `ρ_air U² V^(1/3) / γ = 7.9`, km/h.
fn weber_speed_kmh(ul: f64) -> f64 {
    let v13 = (ul * 1e-3).cbrt();
    (7.9 * SURFACE_TENSION / (AIR_DENSITY * v13)).sqrt() / 100.0 * 3.6
}

#[test]
fn the_critical_speeds_in_the_docs_are_the_models() {
    let docs = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/model.md")).unwrap();
    for ul in [10.0, 20.0, 50.0] {
        let (model, weber) = (critical_speed_kmh(TREATED, ul), weber_speed_kmh(ul));
        let row = format!("| {ul} µL | {model:.0} km/h | {weber:.0} km/h |");
        assert!(docs.contains(&row), "docs/model.md lacks the row {row}");
        // The same power of the volume: both fall as V^(−1/6).
        let ratio = critical_speed_kmh(TREATED, ul) / critical_speed_kmh(TREATED, 10.0);
        assert!((ratio - (ul / 10.0).powf(-1.0 / 6.0)).abs() < 1e-9);
    }
    // A simulated bead agrees with the formula: 20 µL on a level pane.
    let at = |kmh: f64| {
        let p = coated(
            TREATED,
            Params {
                angle_deg: 0.0,
                wind_kmh: kmh as f32,
                ..Params::paper_table1()
            },
        );
        let mut sim = Simulation::new(21, 21, p, 1).unwrap();
        sim.add_water(10, 10, 0.02).unwrap();
        sim.step(H).unwrap();
        sim.running_count() > 0
    };
    let u = critical_speed_kmh(TREATED, 20.0);
    assert!(at(u * 1.01) && !at(u * 0.99), "{u} km/h");
}

#[test]
fn the_ledger_holds_on_treated_glass_with_rain_wind_and_wipers() {
    for (coating, seed) in [(TREATED, 3), (SUPERHYDROPHOBIC, 4), (PAPER_GLASS, 5)] {
        let mut sim = Preset::Fig12.build(seed);
        let mut p = Params {
            wind_kmh: 80.0,
            wiper: WiperMode::Low,
            ..sim.params().clone()
        };
        coating.apply(&mut p);
        sim.set_params(p).unwrap();
        run(&mut sim, 8.0);
        assert!(sim.fed_mass() > 0.1, "{}: rain fell", coating.name);
        assert!(
            ledger_error(&sim) < 1e-6,
            "{}: ledger off by {}",
            coating.name,
            ledger_error(&sim)
        );
        sim.check_books().unwrap();
    }
}

#[test]
fn treated_glass_leaves_no_stream_behind_a_bead() {
    // The same bead down the same vertical pane: on the paper's glass it
    // leaves a stream, on treated glass specks a hundredth as heavy.
    let left = |coating: Coating| {
        let mut sim = Simulation::new(21, 121, coated(coating, Params::paper_table1()), 1).unwrap();
        sim.add_water(10, 5, 0.3).unwrap();
        run(&mut sim, 1.5);
        assert_eq!(
            sim.drained_mass(),
            0.0,
            "{}: the bead is still on the pane",
            coating.name
        );
        let bead = sim.droplets().map(|d| d.mass as f64).fold(0.0, f64::max);
        sim.total_mass() - bead
    };
    let (paper, treated) = (left(PAPER_GLASS), left(TREATED));
    assert!(paper > 0.05, "the paper's stream: {paper} g");
    assert!(
        treated < paper / 100.0,
        "treated glass kept {treated} g behind, the paper's {paper} g"
    );
}

#[test]
fn a_snapshot_keeps_the_retention() {
    let p = coated(TREATED, Params::paper_table1());
    let mut sim = Simulation::new(30, 30, p, 9).unwrap();
    sim.add_water(15, 15, 0.004).unwrap();
    let back = Simulation::restore(&sim.snapshot()).unwrap();
    assert_eq!(back.params().retention, Retention::Furmidge);
    let (mut a, mut b) = (sim, back);
    for _ in 0..120 {
        a.step(H).unwrap();
        b.step(H).unwrap();
    }
    assert_eq!(a.snapshot(), b.snapshot());
}

mod from_the_page {
    use rainpane::pane::param_values::Value;
    use rainpane::pane::{Background, RainPane};
    use rainpane::sim::{Preset, Retention};

    fn set(p: &mut RainPane, list: &[(&str, Value)]) -> Result<(), String> {
        p.set_params(list.iter().map(|(k, v)| (k.to_string(), v.clone())).collect())
            .map_err(|e| e.0)
    }

    fn read(p: &RainPane, key: &str) -> Value {
        p.params().into_iter().find(|(k, _)| *k == key).unwrap().1
    }

    fn text(s: &str) -> Value {
        Value::Text(s.into())
    }

    #[test]
    fn a_coating_sets_its_values_reads_back_and_survives_a_round_trip() {
        let mut p = RainPane::new(Preset::Fig12, 3, Background::Test).unwrap();
        assert_eq!(read(&p, "coating"), text("paper"));
        assert_eq!(read(&p, "retention"), text("paper"));
        set(&mut p, &[("coating", text("treated"))]).unwrap();
        assert_eq!(read(&p, "coating"), text("treated"));
        assert_eq!(read(&p, "retention"), text("furmidge"));
        assert_eq!(read(&p, "theta"), Value::Number(105.0));
        // params() taken back changes nothing.
        let (before, water) = (p.params(), p.simulation().snapshot());
        p.set_params(before.iter().map(|(k, v)| (k.to_string(), v.clone())).collect())
            .unwrap();
        assert_eq!((p.params(), p.simulation().snapshot()), (before, water));
        assert!(p.describe().contains("treated to repel water"), "{}", p.describe());
        // An angle changed afterwards keeps the coating's retention.
        set(&mut p, &[("thetaR", Value::Number(90.0))]).unwrap();
        assert_eq!(read(&p, "coating"), text("custom"));
        assert_eq!(p.simulation().params().retention, Retention::Furmidge);
        assert!(p.describe().contains("The glass repels water."), "{}", p.describe());
        // "custom" is what reads back; setting it changes nothing.
        let before = p.params();
        set(&mut p, &[("coating", text("custom"))]).unwrap();
        assert_eq!(p.params(), before);
    }

    #[test]
    fn bad_coatings_retentions_and_angles_are_refused_by_name_and_change_nothing() {
        let mut p = RainPane::new(Preset::Fig12, 3, Background::Test).unwrap();
        set(&mut p, &[("coating", text("treated"))]).unwrap();
        let (before, water) = (p.params(), p.simulation().snapshot());
        for (bad, named) in [
            (vec![("coating", text("teflon"))], "coating"),
            (vec![("retention", text("glue"))], "retention"),
            (vec![("theta", Value::Number(f64::NAN))], "theta"),
            (vec![("thetaA", Value::Number(180.0))], "thetaA"),
            (vec![("thetaR", Value::Number(0.0))], "thetaR"),
            (vec![("thetaR", Value::Number(120.0))], "θ_R"),
            (
                vec![("coating", text("paper")), ("retention", Value::Number(1.0))],
                "retention",
            ),
        ] {
            let e = set(&mut p, &bad).unwrap_err();
            assert!(e.contains(named), "{bad:?}: {e}");
            assert_eq!(p.params(), before, "{bad:?} changed a parameter");
            assert_eq!(p.simulation().snapshot(), water, "{bad:?} changed the water");
        }
    }
}
