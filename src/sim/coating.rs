//! Beyond the paper: what the glass is coated with, each coating a row of
//! named values that sets the retention (`sim::retention`), the three
//! contact angles of eq. 8–11 and eq. 3's residual water. Changing one of
//! those afterwards keeps the rest (the pane then reads back `custom`).
//!
//! - **The paper's glass** (its Table 1): θ = 60°, θ_A = 70°, θ_R = 50°,
//!   the paper's constant retention and residual water.
//! - **A treated windshield** (the fluorinated or silicone coatings sold as
//!   water repellents): θ = 105°, θ_A = 110°, θ_R = 95°, within the
//!   100–110° and the small hysteresis such coatings are sold with; under
//!   Furmidge's law these angles let a 20 µL bead slide at 16° and make
//!   2.9 µL the smallest bead that runs down a vertical pane
//!   (`tests/retention.rs` measures both in the simulation). Residual water
//!   `m_max` = 0.1 mg a point (`m_min` = 0.01 mg, `w2` = 0.01): chosen, not
//!   measured, so that a bead loses under 0.5 % of its mass a row and runs
//!   off without a stream behind it, leaving specks a running bead sweeps up.
//! - **Superhydrophobic** (textured coatings, θ over 150°, almost no
//!   hysteresis): θ = 160°, θ_A = 162°, θ_R = 157°; a 20 µL bead rolls at
//!   under 1°. Residual water a tenth of the treated glass's.

use super::{Params, Retention};

/// One coating's values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coating {
    pub name: &'static str,
    pub doc: &'static str,
    pub retention: Retention,
    /// θ, θ_A, θ_R, degrees.
    pub angles_deg: [f32; 3],
    /// Eq. 3: `m_min`, `m_max` (g) and `w2`.
    pub residual: [f32; 3],
}

pub const PAPER_GLASS: Coating = Coating {
    name: "paper",
    doc: "the paper's glass (Table 1)",
    retention: Retention::Paper,
    angles_deg: [60.0, 70.0, 50.0],
    residual: [0.001, 0.1, 0.1],
};

pub const TREATED: Coating = Coating {
    name: "treated",
    doc: "a water-repellent windshield (θ 105°)",
    retention: Retention::Furmidge,
    angles_deg: [105.0, 110.0, 95.0],
    residual: [1.0e-5, 1.0e-4, 0.01],
};

pub const SUPERHYDROPHOBIC: Coating = Coating {
    name: "superhydrophobic",
    doc: "superhydrophobic (θ 160°)",
    retention: Retention::Furmidge,
    angles_deg: [160.0, 162.0, 157.0],
    residual: [1.0e-6, 1.0e-5, 0.01],
};

pub const COATINGS: [Coating; 3] = [PAPER_GLASS, TREATED, SUPERHYDROPHOBIC];

/// What `Coating::of` reads where the values are no coating's.
pub const CUSTOM: &str = "custom";

impl Coating {
    pub fn from_name(name: &str) -> Option<Coating> {
        COATINGS.into_iter().find(|c| c.name.eq_ignore_ascii_case(name))
    }

    /// Puts this coating's values into `p`.
    pub fn apply(&self, p: &mut Params) {
        p.retention = self.retention;
        [p.contact_angle_deg, p.advancing_angle_deg, p.receding_angle_deg] = self.angles_deg;
        [p.m_min, p.m_max, p.w2] = self.residual;
    }

    /// The coating whose values `p` holds, if any.
    pub fn of(p: &Params) -> Option<Coating> {
        COATINGS.into_iter().find(|c| {
            c.retention == p.retention
                && c.angles_deg == [p.contact_angle_deg, p.advancing_angle_deg, p.receding_angle_deg]
                && c.residual == [p.m_min, p.m_max, p.w2]
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_1_is_the_papers_glass_and_each_coating_reads_back() {
        let mut p = Params::paper_table1();
        assert_eq!(Coating::of(&p), Some(PAPER_GLASS));
        for c in COATINGS {
            c.apply(&mut p);
            assert_eq!(Coating::of(&p), Some(c));
            assert_eq!(Coating::from_name(c.name), Some(c));
            p.validate().unwrap();
        }
        p.contact_angle_deg += 1.0;
        assert_eq!(Coating::of(&p), None);
        assert_eq!(p.retention, Retention::Furmidge);
    }
}
