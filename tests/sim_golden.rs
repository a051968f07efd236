//! The simulation's whole state after many steps, as a digest of its
//! snapshot, against the digests recorded in `tests/golden/sim_states.txt`:
//! a change to the hot loops that is meant to be faster but not different
//! (a cache, an index, another order of the same sums) must leave every bit
//! of every state as it was. A change meant to alter the model rewrites the
//! file with `RAINPANE_BLESS=1 cargo test --test sim_golden`, and the diff
//! shows which states moved.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::sim::*;

const STEPS: usize = 10_000;
const H: f32 = 1.0 / 60.0;

/// FNV-1a, 64 bits: fixed by its definition, so the digests never move with
/// a dependency.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The states: every preset of the paper and the demo's, and the rain under
/// the extensions the presets leave off (wind and roll, wipers, fog and mist
/// with drops inside).
fn states() -> Vec<(String, Simulation)> {
    let mut out: Vec<(String, Simulation)> = Preset::ALL
        .into_iter()
        .map(|p| (p.name().to_string(), p.build(11)))
        .collect();
    let rain = Params::windowpane_rain();
    let extended = [
        (
            "rain, wind and roll",
            Params {
                wind_kmh: 30.0,
                wind_dir_deg: 20.0,
                roll_deg: 8.0,
                ..rain.clone()
            },
        ),
        (
            "rain, wipers",
            Params {
                angle_deg: 35.0,
                wiper: WiperMode::Low,
                ..rain.clone()
            },
        ),
        (
            "rain, fog and mist",
            Params {
                humidity: 0.9,
                mist: 0.5,
                ..rain.clone()
            },
        ),
    ];
    for (name, p) in extended {
        let mut sim = Simulation::new(256, 192, p, 11).expect("valid parameters");
        sim.scatter(2_000, 0.002, 0.1).unwrap();
        out.push((name.to_string(), sim));
    }
    out
}

#[test]
fn every_state_is_bit_for_bit_the_recorded_one() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/sim_states.txt");
    let mut lines = vec![format!(
        "# FNV-1a of Simulation::snapshot() after {STEPS} steps of 1/60 s (tests/sim_golden.rs)"
    )];
    for (name, mut sim) in states() {
        for _ in 0..STEPS {
            sim.step(H).unwrap();
        }
        sim.check_books().unwrap_or_else(|e| panic!("{name}: {e}"));
        lines.push(format!(
            "{name}: {:016x} ({} wet, {} running)",
            fnv1a(&sim.snapshot()),
            sim.wet_count(),
            sim.running_count()
        ));
    }
    let now = lines.join("\n") + "\n";
    if std::env::var_os("RAINPANE_BLESS").is_some() {
        std::fs::write(&path, &now).unwrap();
        return;
    }
    let recorded = std::fs::read_to_string(&path).expect("tests/golden/sim_states.txt (RAINPANE_BLESS=1 writes it)");
    if recorded != now {
        let diff: Vec<String> = recorded
            .lines()
            .zip(now.lines())
            .filter(|(a, b)| a != b)
            .map(|(a, b)| format!("recorded {a}\n     now {b}"))
            .collect();
        panic!("the simulation's states changed:\n{}", diff.join("\n"));
    }
}
