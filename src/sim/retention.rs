//! Beyond the paper: how the contact line holds a droplet on the glass.
//!
//! The paper holds every droplet with the same force, `m_c^s(90°) g`
//! (eq. 1; `m_c^d(90°) g` once it runs, eq. 7), whatever its size: right for
//! the water-loving glass it models, where drops smear into streams.
//! Furmidge (*J. Colloid Sci.* 17 (1962) 309) found that a drop on a tilted
//! plate starts to slide when its weight's share along the plate reaches the
//! grip of its contact line,
//!
//! ```text
//! m g sin α = k γ w (cos θ_R − cos θ_A)
//! ```
//!
//! with `w` the contact line's width across the slope, `γ` water's surface
//! tension and `θ_A`, `θ_R` the glass's advancing and receding angles (his
//! own `k = 1`). Here `w` is the contact circle's diameter of eq. 9–11's cap
//! at the droplet's mass and resting angle θ, `w = 2 r(m, θ) sin θ ∝ m^(1/3)`,
//! so the grip grows with the droplet, more slowly than its weight: the
//! critical angle falls as `sin α_c ∝ m^(−2/3)`.
//!
//! `k = π/4` ([`FURMIDGE_K`]): the contact line a circle of diameter `w`,
//! along which the angle's cosine goes from `cos θ_R` at the rear to
//! `cos θ_A` at the front as the cosine of the azimuth ψ,
//! `cos θ(ψ) = c̄ + ½ Δ cos ψ` with `Δ = cos θ_R − cos θ_A`; the surface
//! tension's pull along the slope, summed round the circle, is
//! `∫ γ cos θ(ψ) cos ψ (w/2) dψ = (π/4) γ w Δ`. Furmidge's `k = 1` is the same
//! sum with the angle jumping from `θ_R` to `θ_A` at the sides.
//!
//! Eq. 7's counterpart: a running droplet with no water ahead slows once the
//! force on it falls below the grip times the paper's own ratio of its two
//! critical masses, `m_c^d(90°) / m_c^s(90°)` (a moving contact line holds
//! less than a resting one, as the paper's two masses say).
//!
//! The force it is compared with is `sim::force`'s: gravity's share and the
//! wind, so in wind the smallest beads stay put (their grip, `∝ m^(1/3)`,
//! beats the drag, `∝ m^(2/3)`), middling ones are blown up the glass and
//! the largest still fall (their weight, `∝ m`, wins).

use super::shape::droplet_radius;
use super::Params;

/// Water's surface tension at 20 °C, dyn/cm (72.8 mN/m).
pub const SURFACE_TENSION: f64 = 72.8;
/// Furmidge's shape factor for a circular contact line (module docs).
pub const FURMIDGE_K: f64 = std::f64::consts::FRAC_PI_4;

/// How the contact line holds a droplet.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Retention {
    /// The paper's: every droplet held by `m_c^s(90°) g` (eq. 1), running
    /// ones by `m_c^d(90°) g` (eq. 7).
    #[default]
    Paper,
    /// Furmidge's law: `k γ w (cos θ_R − cos θ_A)`, growing with the
    /// droplet's contact width (module docs).
    Furmidge,
}

impl Retention {
    pub const ALL: [Retention; 2] = [Retention::Paper, Retention::Furmidge];

    pub const fn name(self) -> &'static str {
        match self {
            Retention::Paper => "paper",
            Retention::Furmidge => "furmidge",
        }
    }

    pub fn from_name(name: &str) -> Option<Retention> {
        Retention::ALL.into_iter().find(|r| r.name().eq_ignore_ascii_case(name))
    }

    /// Its byte in a snapshot.
    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<Retention> {
        Retention::ALL.get(code as usize).copied()
    }
}

/// Furmidge's grip on a resting droplet, dyn per `g^(1/3)`:
/// `k γ (cos θ_R − cos θ_A) · w(1 g)`, with `w(m) = 2 r(m, θ) sin θ`.
pub fn grip_per_mass_1_3(p: &Params) -> f64 {
    let theta = p.contact_angle_deg.to_radians();
    let width_1g = 2.0 * droplet_radius(1.0, theta) as f64 * (theta as f64).sin();
    let (ta, tr) = (
        (p.advancing_angle_deg as f64).to_radians(),
        (p.receding_angle_deg as f64).to_radians(),
    );
    FURMIDGE_K * SURFACE_TENSION * (tr.cos() - ta.cos()) * width_1g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_codes_go_both_ways() {
        for r in Retention::ALL {
            assert_eq!(Retention::from_name(r.name()), Some(r));
            assert_eq!(Retention::from_code(r.code()), Some(r));
        }
        assert_eq!(Retention::from_name("glue"), None);
        assert_eq!(Retention::from_code(2), None);
    }
}
