//! `Simulation::snapshot` / `restore`: a restored pane goes on
//! exactly as the original, and anything that is not a sound snapshot is
//! refused with an error that says why.
#![cfg(not(target_arch = "wasm32"))]

use rainpane::sim::*;

mod common;
use common::run;

/// FNV-1a 64, as the format's trailer, to forge snapshots whose checksum
/// holds but whose contents do not.
fn resign(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 8;
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &x in &b[..n] {
        h ^= x as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    b[n..].copy_from_slice(&h.to_le_bytes());
    b
}

fn refused(bytes: &[u8]) -> String {
    match Simulation::restore(bytes) {
        Ok(_) => panic!("restored {} bytes that should be refused", bytes.len()),
        Err(e) => {
            assert!(matches!(e, SimError::BadSnapshot(_)), "{e:?}");
            e.to_string()
        }
    }
}

#[test]
fn a_restored_pane_goes_on_exactly_as_the_original() {
    for preset in [Preset::Rain, Preset::Fig9, Preset::Fig12] {
        let mut a = preset.build(3);
        run(&mut a, 5.0);
        a.set_affinity(4, 4, 0.9).unwrap();
        let snap = a.snapshot();
        let mut b = Simulation::restore(&snap).unwrap();
        assert_eq!(
            b.snapshot(),
            snap,
            "{}: restore then snapshot gives the same bytes",
            preset.name()
        );
        run(&mut a, 5.0);
        run(&mut b, 5.0);
        assert_eq!(a.snapshot(), b.snapshot(), "{}: the same future", preset.name());
        assert_eq!(a.total_mass(), b.total_mass());
        assert_eq!(a.raindrops(), b.raindrops());
        assert_eq!(b.affinity(4, 4), 0.9, "an edited affinity is kept");
        assert!(a.wet_count() > 0 && a.time() > 9.9);
    }
}

#[test]
fn a_snapshot_is_small_where_the_pane_is_dry() {
    let sim = Preset::Rain.build(1);
    let snap = sim.snapshot();
    // 13 bytes a wet point, no lattice-sized arrays unless the field was edited.
    assert!(
        snap.len() < 200 + 13 * sim.wet_count() + 12 * sim.running_count() + 4 * 4096,
        "{} bytes",
        snap.len()
    );
}

#[test]
fn every_damaged_byte_and_every_cut_is_refused() {
    let mut sim = Simulation::new(12, 10, Params::windowpane_rain(), 9).unwrap();
    sim.add_water(3, 2, 0.4).unwrap();
    sim.add_source(8, 1, 0.02, 0.05, 0.5).unwrap();
    run(&mut sim, 1.0);
    let snap = sim.snapshot();
    for k in 0..snap.len() {
        for bit in [0x01u8, 0x80] {
            let mut b = snap.clone();
            b[k] ^= bit;
            refused(&b);
        }
    }
    for n in 0..snap.len() {
        refused(&snap[..n]);
    }
    let mut longer = snap.clone();
    longer.push(0);
    refused(&longer);
}

#[test]
fn foreign_bytes_and_other_versions_are_named_as_such() {
    for foreign in [&b""[..], b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR", b"RAINPANE", &[0u8; 64]] {
        let e = refused(foreign);
        assert!(e.contains("not a rainpane simulation snapshot"), "{e}");
    }
    let mut snap = Preset::Fig8.build(1).snapshot();
    snap[12..16].copy_from_slice(&(SNAPSHOT_VERSION + 1).to_le_bytes());
    let e = refused(&resign(snap));
    assert!(e.contains(&format!("version {}", SNAPSHOT_VERSION + 1)), "{e}");
    let mut snap = Preset::Fig8.build(1).snapshot();
    snap[40] ^= 0x10;
    assert!(refused(&snap).contains("checksum"));
}

#[test]
fn forged_clocks_that_would_hang_a_step_are_refused() {
    let mut sim = Simulation::new(12, 10, Params::paper_table1(), 3).unwrap();
    sim.add_source(5, 2, 0.01, 0.02, 0.01).unwrap();
    sim.step(0.1).unwrap();
    let snap = sim.snapshot();
    // The source's next feed: the last value within a period after now
    // (wet points' masses, earlier, may fall in that range too).
    let t = sim.time();
    // Not in the trailer (the affinity flag and the checksum).
    let pos = (0..snap.len() - 17)
        .rev()
        .find(|&k| {
            let v = f64::from_le_bytes(snap[k..k + 8].try_into().unwrap());
            v > t && v <= t + 0.0101
        })
        .unwrap();
    for bad in [-1.0e300, 1.0e18, sim.time() - 1.0] {
        let mut b = snap.clone();
        b[pos..pos + 8].copy_from_slice(&bad.to_le_bytes());
        assert!(refused(&resign(b)).contains("next feed"));
    }
}

#[test]
fn forged_contents_with_a_sound_checksum_are_refused() {
    let mut sim = Simulation::new(16, 16, Params::paper_table1(), 2).unwrap();
    sim.add_water(5, 5, 0.05).unwrap();
    let snap = sim.snapshot();
    // Offsets: magic 12, version 4, width 4, height 4, seed 8, then φ.
    let at_angle = 32;
    let mut b = snap.clone();
    b[at_angle..at_angle + 4].copy_from_slice(&200f32.to_le_bytes());
    assert!(refused(&resign(b)).contains("angle_deg"));
    let mut b = snap.clone();
    b[16..20].copy_from_slice(&0u32.to_le_bytes());
    assert!(refused(&resign(b)).contains("lattice"));
    // The one wet point's mass, found by value (the last match: the fed
    // mass in the header has the same value).
    let m = 0.05f32 as f64;
    let pos = (0..snap.len() - 8)
        .rev()
        .find(|&k| snap[k..k + 8] == m.to_le_bytes())
        .unwrap();
    let mut b = snap.clone();
    b[pos..pos + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(refused(&resign(b)).contains("mass"));
    let mut b = snap.clone();
    b[pos..pos + 8].copy_from_slice(&(2.0 * m).to_le_bytes());
    assert!(refused(&resign(b)).contains("ledger"));
    let mut b = snap.clone();
    b[pos - 4..pos].copy_from_slice(&10_000u32.to_le_bytes());
    assert!(refused(&resign(b)).contains("off the lattice"));
}
