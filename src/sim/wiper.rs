//! Windshield wipers on the lattice: beyond this paper, after its sequel
//! (Kaneda, Ikeda and Yamashita, *Animation of water droplets moving down a
//! surface*, 1999, which took the model to windshields with wipers).
//!
//! One or two blades turn about pivots below the pane's bottom edge, from
//! the parked position (pointing right, along and below the bottom edge) up
//! through `wiper_sweep_deg` and back, with `(1 − cos)/2` easing so they
//! start and stop gently. A blade collects the water of every lattice point
//! its rubber passes, all but a thin film (`wiper_film_g`), carries it as a
//! bead along its edge, and leaves it where the stroke ends: at the top of
//! the sweep as a line of water that runs by eq. 1–7 like any other, at the
//! parked position below the pane as drained water. Nothing is created or
//! lost: the bead is counted as water on the pane (`Simulation::total_mass`).
//!
//! The sweeping itself lives with the lattice (`simulation/wiping.rs`); this
//! module holds the modes and the geometry.

use super::{Params, SimError};

pub use super::wiper_mode::{WiperMode, HIGH_CYCLE_S, INTERMITTENT_PAUSE_S, LOW_CYCLE_S};

/// One blade as it stands now, in pane coordinates (cm from the pane's
/// top-left corner, `a` across, `b` down the slope).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WiperBlade {
    pub pivot_a: f32,
    pub pivot_b: f32,
    /// From the parked position (pointing along +a), turning up the pane
    /// (towards −b), radians.
    pub angle_rad: f32,
    /// Pivot to tip, cm (the arm).
    pub length_cm: f32,
    /// The rubber, cm, from the tip inwards.
    pub blade_cm: f32,
}

impl WiperBlade {
    /// Unit vector from the pivot towards the tip, in (a, b).
    pub fn dir(&self) -> (f32, f32) {
        (self.angle_rad.cos(), -self.angle_rad.sin())
    }

    /// The point `r` cm from the pivot along the blade.
    pub fn at(&self, r: f32) -> (f32, f32) {
        let (da, db) = self.dir();
        (self.pivot_a + r * da, self.pivot_b + r * db)
    }
}

/// The blades' pivots on a `width × height` cm pane: below the middle for
/// one blade, below the quarters for two.
pub fn pivots(p: &Params, width_cm: f32, height_cm: f32) -> Vec<(f32, f32)> {
    let n = p.wiper_blades.clamp(1, 2) as usize;
    (0..n)
        .map(|k| {
            (
                width_cm * (2 * k + 1) as f32 / (2 * n) as f32,
                height_cm + p.wiper_pivot_cm,
            )
        })
        .collect()
}

/// The blade angle (radians) at `phase` ∈ [0, 1] of a sweep: parked at 0,
/// the full sweep at ½, parked again at 1.
pub fn angle_at(phase: f64, sweep_rad: f64) -> f64 {
    sweep_rad * 0.5 * (1.0 - (std::f64::consts::TAU * phase.clamp(0.0, 1.0)).cos())
}

/// Refuses wipers whose blades cannot reach a `width × height` cm pane
/// (each blade's rubber must pass over it somewhere in the sweep) or are
/// absurdly long. Checked only while the wipers are on, so that small
/// lattices (tests, figures without a windshield) need no geometry of their
/// own.
pub fn check_fit(p: &Params, width_cm: f32, height_cm: f32) -> Result<(), SimError> {
    if p.wiper == WiperMode::Off {
        return Ok(());
    }
    let refuse = |expected| SimError::InvalidParam {
        name: "wiper_length_cm",
        value: p.wiper_length_cm as f64,
        expected,
    };
    if p.wiper_length_cm > 2.0 * (width_cm + height_cm) {
        return Err(refuse(
            "a blade no longer than twice the pane's width and height together",
        ));
    }
    let sweep = p.wiper_sweep_deg.to_radians();
    let r0 = p.wiper_length_cm - p.wiper_blade_cm;
    for (pa, pb) in pivots(p, width_cm, height_cm) {
        let reaches = (0..=32).any(|k| {
            let ang = sweep * k as f32 / 32.0;
            (0..=16).any(|q| {
                let r = r0 + p.wiper_blade_cm * q as f32 / 16.0;
                let (a, b) = (pa + r * ang.cos(), pb - r * ang.sin());
                (0.0..=width_cm).contains(&a) && (0.0..height_cm).contains(&b)
            })
        });
        if !reaches {
            return Err(refuse(
                "a blade whose rubber sweeps over the pane from its pivot below it (longer than the pivot's depth)",
            ));
        }
    }
    Ok(())
}
