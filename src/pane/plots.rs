//! What the live plots draw, from the simulation and its current
//! parameters: the water's ledger, the droplets' masses, and the paper's
//! curves (eq. 1's critical mass, eq. 2's weights, eq. 3's residue) at the
//! pane's own values.

use super::RainPane;
use crate::sim::{residual_mass, Params};

/// The ledger of the water, g, at `time` s.
#[derive(Clone, Debug, PartialEq)]
pub struct Ledger {
    pub fed: f64,
    pub on_pane: f64,
    pub drained: f64,
    pub evaporated: f64,
    pub time: f64,
}

/// The plots' data.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotData {
    pub ledger: Ledger,
    /// Droplet masses (g): log-spaced bin edges from 1 mg to 2 g, and the
    /// count of wet points in each bin.
    pub edges: Vec<f64>,
    pub counts: Vec<f64>,
    /// Eq. 3: masses m (g), affinities f, and m'(m) for each f.
    pub m: Vec<f64>,
    pub f: Vec<f64>,
    pub m_prime: Vec<Vec<f64>>,
    /// Eq. 2's weights against the angle φ (degrees), for k = −1, 0, +1.
    pub phi: Vec<f64>,
    pub w1: Vec<Vec<f64>>,
    /// Eq. 1's critical mass m_c^s(φ) against φ (degrees).
    pub mcs_phi: Vec<f64>,
    pub mcs: Vec<f64>,
    /// The pane's angle, degrees.
    pub angle: f64,
}

/// Bins of the mass histogram.
const BINS: usize = 24;

impl RainPane {
    pub fn plot_data(&self) -> PlotData {
        let s = &self.sim;
        let p = s.params().clone();
        let (lo, hi) = (1.0e-3f64.ln(), 2.0f64.ln());
        let edges = (0..=BINS)
            .map(|k| (lo + (hi - lo) * k as f64 / BINS as f64).exp())
            .collect();
        let mut counts = vec![0.0f64; BINS];
        for d in s.droplets() {
            let m = (d.mass as f64).max(1e-12).ln();
            let k = (((m - lo) / (hi - lo)) * BINS as f64)
                .floor()
                .clamp(0.0, BINS as f64 - 1.0) as usize;
            counts[k] += 1.0;
        }
        let m: Vec<f64> = (0..=60).map(|k| 1.2 * p.m_min as f64 + k as f64 / 60.0 * 1.5).collect();
        let f = vec![0.25, 0.5, 0.75, 1.0];
        let m_prime = f
            .iter()
            .map(|&f| m.iter().map(|&m| residual_mass(m, f, &p)).collect())
            .collect();
        let at = |phi: f64| Params {
            angle_deg: phi as f32,
            ..p.clone()
        };
        let phi: Vec<f64> = (0..=18).map(|k| 5.0 * k as f64).collect();
        let w1 = [-1, 0, 1]
            .iter()
            .map(|&k| phi.iter().map(|&phi| at(phi).w1_at(k) as f64).collect())
            .collect();
        let mcs_phi: Vec<f64> = (1..=18).map(|k| 5.0 * k as f64).collect();
        let mcs = mcs_phi
            .iter()
            .map(|&phi| at(phi).static_critical_mass_at() as f64)
            .collect();
        PlotData {
            ledger: Ledger {
                fed: s.fed_mass(),
                on_pane: s.total_mass(),
                drained: s.drained_mass(),
                evaporated: s.evaporated_mass(),
                time: s.time(),
            },
            edges,
            counts,
            m,
            f,
            m_prime,
            phi,
            w1,
            mcs_phi,
            mcs,
            angle: p.angle_deg as f64,
        }
    }
}
