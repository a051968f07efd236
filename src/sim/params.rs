//! The model's parameters, named after the paper's symbols (Table 1).
//!
//! # Units
//! Mass in grams, lengths in centimetres, time in seconds, water density
//! 1 g/cm³. Then eq. 11 is exactly the volume of a spherical cap and Table 1's
//! masses give droplets a few millimetres to a centimetre across
//! (`m_c^s = 0.15 g` at θ = 60° is a cap 1.06 cm wide).
//!
//! # Angle dependence
//! Table 1 gives values at φ = 90° only. A droplet on a pane inclined at φ
//! feels the along-pane share of gravity, `m g sin φ`, against a retention
//! force set by the contact line that does not depend on φ. So:
//! - critical masses scale as `m_c(φ) = m_c(90°) / sin φ` (eq. 1, eq. 7);
//! - the accelerations driven by gravity scale as `a(φ) = a(90°) · sin φ`
//!   (`a_d`, `a_w`; eq. 5), while the deceleration `a'_d` (friction of the
//!   contact line) is constant;
//! - the sideways weights rise towards 1 as the pane flattens, since gravity's
//!   pull straight down weakens against the impurities:
//!   `w1(φ, ±1) = 1 − (1 − w1(90°, ±1)) · sin φ`, `w1(φ, 0) = w1(90°, 0)`;
//! - at φ = 0 nothing runs (the critical masses are infinite).

pub use super::curve::{Curve, CurveAxis};
pub use super::retention::Retention;
pub use super::wiper_mode::WiperMode;
use super::SimError;

/// Every parameter of the model. Fields hold the values at φ = 90° where the
/// paper's symbol depends on φ; the methods (`static_critical_mass_at`, …)
/// give the values at the current `angle_deg`.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// φ: the pane's inclination from the horizontal, degrees, 0..=90.
    /// 90° is a vertical window, 35° a windshield, 0° a table top.
    pub angle_deg: f32,
    /// Distance between neighbouring lattice points, cm (Fig. 1's mesh).
    /// Eq. 3 leaves residual water per lattice point, so the pitch sets how
    /// many centimetres a droplet of a given mass runs; see `DEFAULT_PITCH_CM`.
    pub pitch_cm: f32,
    /// `m_c^s(90°)`, g: static critical mass (eq. 1). A resting droplet runs
    /// only when its mass exceeds `m_c^s(φ)`.
    pub static_critical_mass: f32,
    /// `m_c^d(90°)`, g: dynamic critical mass (eq. 7). A running droplet with
    /// no water ahead decelerates once its mass is below `m_c^d(φ)`.
    pub dynamic_critical_mass: f32,
    /// `w1(90°, k)` for k = −1, 0, +1 (eq. 2): the weight of moving down-left,
    /// straight down and down-right. `0 < w1 <= 1`.
    pub w1: [f32; 3],
    /// `m_min`, g: the least water a lattice point holds (eq. 3).
    pub m_min: f32,
    /// `m_max`, g: the most residual water a lattice point holds (eq. 3).
    pub m_max: f32,
    /// `w2`: the share of water left behind (eq. 3), `0 < w2 <= 1`.
    pub w2: f32,
    /// `a_d(90°)`, cm/s²: acceleration of a droplet running onto dry glass (eq. 5).
    pub accel_dry: f32,
    /// `a'_d`, cm/s²: deceleration of a droplet below `m_c^d` with no water
    /// ahead (eq. 7). Does not depend on φ.
    pub decel_dry: f32,
    /// `a_w(90°)`, cm/s²: acceleration of a droplet running onto wet glass (eq. 5).
    pub accel_wet: f32,
    /// θ, degrees: contact angle of a resting droplet (eq. 8, 10, 11).
    pub contact_angle_deg: f32,
    /// θ_A, degrees: advancing contact angle, for a running droplet with no
    /// water ahead (§2.3).
    pub advancing_angle_deg: f32,
    /// θ_R, degrees: receding contact angle, for the droplets that follow a
    /// running one, i.e. a stream (§2.3). `0 < θ_R < θ_A`.
    pub receding_angle_deg: f32,
    /// Beyond the paper: how the contact line holds a droplet, the paper's
    /// constant or Furmidge's law from the angles (`sim::retention`).
    pub retention: Retention,

    /// Mean of the affinity `f_ij` (Fig. 1), 0..=1. The paper gives no
    /// distribution for `f`; see the `affinity` field's docs in `sim` for the
    /// one chosen and why.
    pub affinity_mean: f32,
    /// How far the affinity departs from its mean, point to point:
    /// `f = mean + contrast·s·(2u − 1)` with `u ∈ [0, 1]` independent per
    /// lattice point and `s ∈ [½, 1]` the patch strength; clamped to [0, 1].
    /// 0 = uniform glass. It drives the meandering of eq. 2, while the mean
    /// of `f` along a path (what eq. 3 feels) stays `affinity_mean`.
    pub affinity_contrast: f32,
    /// Size of the largest patches of rougher or cleaner glass, cm: where the
    /// point-to-point contrast is strong (streams meander) or weak (they run
    /// straighter). Finer octaves go down to two lattice pitches.
    pub affinity_scale_cm: f32,

    /// Rain: drops landing per second per square metre of pane. 0 = no rain.
    pub rain_rate: f32,
    /// Smallest raindrop mass, g (masses are log-uniform between min and max).
    pub rain_mass_min: f32,
    /// Largest raindrop mass, g.
    pub rain_mass_max: f32,

    /// Beyond the paper: a raindrop landing on the footprint of a droplet
    /// joins it instead of sitting beside it.
    pub join_on_landing: bool,
    /// Beyond the paper: a fed droplet whose footprint touches resting
    /// droplets coalesces with them into the largest, so droplets grow until
    /// they run.
    pub coalesce: bool,
    /// Beyond the paper: evaporation of resting water, g/s per cm of contact
    /// radius (diffusion-limited: loss ∝ footprint radius, so small residual
    /// water goes first). 0 = none.
    pub evaporation_rate: f32,

    /// Beyond the paper (Kaneda, Ikeda and Yamashita 1999 took the model to
    /// windshields with wipers): how the wipers run. Off in Table 1 and by
    /// default. See `sim::wiper`.
    pub wiper: WiperMode,
    /// Blades: 1 (pivot below the pane's middle) or 2 (pivots below its
    /// quarters, sweeping in tandem as a car's do).
    pub wiper_blades: u8,
    /// Pivot to blade tip, cm.
    pub wiper_length_cm: f32,
    /// The rubber blade, cm, from the tip inwards (the arm carries it).
    pub wiper_blade_cm: f32,
    /// Sweep from the parked position (along the bottom edge, pointing
    /// right) up towards the left, degrees, 0 < sweep <= 180.
    pub wiper_sweep_deg: f32,
    /// How far below the pane's bottom edge the pivots are, cm.
    pub wiper_pivot_cm: f32,
    /// The film a blade leaves: the most water a wiped point keeps, g. A worn
    /// blade leaves more.
    pub wiper_film_g: f32,

    /// Beyond the paper: how far the room's dew point lies above the
    /// glass's temperature, 0..=1. Above 0 fog condenses on the inside
    /// surface S1 (fully fogged in about `film::FOG_GROWTH_S` at 1); at 0
    /// it dries. See `sim::film`.
    pub humidity: f32,
    /// Beyond the paper: the rain's fine spray, 0..=1 (0 = none): droplets
    /// too small for a lattice point, landing between the others as mist.
    pub mist: f32,

    /// Beyond the paper: the pane turned in its own plane, degrees: the
    /// direction of gravity's share on the pane, measured from the
    /// lattice's `+j` (down) towards `+i` (right). 0 = the paper's pane,
    /// 90 = gravity along `+i`, 180 = up the lattice. See `sim::force`.
    pub roll_deg: f32,
    /// Beyond the paper: the air flowing over the outside of the glass
    /// (S2), km/h, 0..=500; a car's speed on a windshield. 0 = still air.
    pub wind_kmh: f32,
    /// The wind's direction on the pane, degrees, in `roll_deg`'s
    /// convention: 180 = up the pane, as over a windshield.
    pub wind_dir_deg: f32,

    /// Beyond the paper: the glass's shape (`sim::curve`). Flat in Table 1
    /// and by default.
    pub curve: Curve,
    /// A cylinder's radius, or a windshield's across the glass (its wrap),
    /// cm.
    pub curve_radius_cm: f32,
    /// Which way a cylinder's axis runs on the pane.
    pub curve_axis: CurveAxis,
    /// A windshield's radius down the glass (its crown), cm.
    pub crown_radius_cm: f32,
}

/// The fastest air over the glass `wind_kmh` takes, km/h.
pub const MAX_WIND_KMH: f32 = 500.0;
/// `roll_deg` and `wind_dir_deg` lie within ± this, degrees (ten turns).
pub const MAX_TURN_DEG: f32 = 3600.0;

/// Default lattice pitch: 0.2 cm.
///
/// Why: a droplet's residual water (eq. 3, about `w2·f·m ≈ 0.01 g` for a
/// critical droplet) forms a cap about 0.4 cm wide at θ_R, so at 0.2 cm the
/// caps left behind overlap into a continuous stream instead of a string of
/// beads, and a 1 cm droplet spans five lattice points, so the grid does not
/// show. A critical droplet then runs about 20 rows (4 cm) on dry glass and
/// feeds the droplets behind it, which run along its stream and extend it:
/// streams grow across a 40 cm pane in tens of seconds, as in Figs. 9 and 11.
pub const DEFAULT_PITCH_CM: f32 = 0.2;

impl Default for Params {
    fn default() -> Self {
        Params::paper_table1()
    }
}

impl Params {
    /// Table 1 exactly (the parameters of Fig. 11), in the strict paper mode:
    /// no rain, and the beyond-the-paper behaviours (joining, coalescence,
    /// evaporation) off.
    pub fn paper_table1() -> Self {
        Params {
            angle_deg: 90.0,
            pitch_cm: DEFAULT_PITCH_CM,
            static_critical_mass: 0.15,
            dynamic_critical_mass: 0.08,
            w1: [0.8, 1.0, 0.8],
            m_min: 0.001,
            m_max: 0.1,
            w2: 0.1,
            accel_dry: 4.0,
            decel_dry: 4.0,
            accel_wet: 5.0,
            contact_angle_deg: 60.0,
            advancing_angle_deg: 70.0,
            receding_angle_deg: 50.0,
            retention: Retention::Paper,
            // Not in Table 1. Chosen so that Fig. 8's heavier droplets run
            // further in every column (rank correlation ≥ 0.9 at every seed
            // tested) while eq. 2 still turns about two rows in five (Fig. 9–11).
            affinity_mean: 0.65,
            affinity_contrast: 0.35,
            affinity_scale_cm: 4.0,
            rain_rate: 0.0,
            rain_mass_min: 0.002,
            rain_mass_max: 0.04,
            join_on_landing: false,
            coalesce: false,
            evaporation_rate: 0.0,
            wiper: WiperMode::Off,
            wiper_blades: 2,
            wiper_length_cm: 30.0,
            wiper_blade_cm: 22.0,
            wiper_sweep_deg: 100.0,
            wiper_pivot_cm: 3.0,
            wiper_film_g: 1.0e-4,
            humidity: 0.0,
            mist: 0.0,
            roll_deg: 0.0,
            wind_kmh: 0.0,
            wind_dir_deg: 180.0,
            curve: Curve::Flat,
            curve_radius_cm: 150.0,
            curve_axis: CurveAxis::Down,
            crown_radius_cm: 800.0,
        }
    }

    /// Table 1 on a vertical window in the rain: the paper's values plus rain
    /// and the beyond-the-paper behaviours.
    pub fn windowpane_rain() -> Self {
        Params {
            rain_rate: 400.0,
            ..Params::paper_table1()
        }
        .with_weather()
    }

    /// The windshield of Fig. 12: inclined at 35°, rain fed every frame.
    pub fn windshield() -> Self {
        Params {
            angle_deg: 35.0,
            rain_rate: 600.0,
            ..Params::paper_table1()
        }
        .with_weather()
    }

    /// Switches on what a person watching rain expects beyond the paper.
    pub fn with_weather(self) -> Self {
        Params {
            join_on_landing: true,
            coalesce: true,
            evaporation_rate: 5.0e-4,
            ..self
        }
    }

    /// Whether the only force on a droplet is the paper's: gravity down the
    /// lattice, no wind. Then the simulation runs the paper's arithmetic
    /// exactly (`sim::force` covers the rest).
    pub fn paper_force(&self) -> bool {
        self.roll_deg == 0.0 && self.wind_kmh == 0.0 && self.curve == Curve::Flat
    }

    pub(crate) fn sin_phi(&self) -> f32 {
        self.angle_deg.to_radians().sin().max(0.0)
    }

    /// `m_c^s(φ) = m_c^s(90°) / sin φ`; infinite at φ = 0.
    pub fn static_critical_mass_at(&self) -> f32 {
        scale_inverse(self.static_critical_mass, self.sin_phi())
    }

    /// `m_c^d(φ) = m_c^d(90°) / sin φ`; infinite at φ = 0.
    pub fn dynamic_critical_mass_at(&self) -> f32 {
        scale_inverse(self.dynamic_critical_mass, self.sin_phi())
    }

    /// `a_d(φ) = a_d(90°) · sin φ`.
    pub fn accel_dry_at(&self) -> f32 {
        self.accel_dry * self.sin_phi()
    }

    /// `a_w(φ) = a_w(90°) · sin φ`.
    pub fn accel_wet_at(&self) -> f32 {
        self.accel_wet * self.sin_phi()
    }

    /// `a'_d(φ)`: constant in φ.
    pub fn decel_dry_at(&self) -> f32 {
        self.decel_dry
    }

    /// `w1(φ, k)` for k in {−1, 0, 1}: the sideways weights rise towards 1
    /// as the pane flattens.
    pub fn w1_at(&self, k: i32) -> f32 {
        let w90 = self.w1[(k + 1) as usize];
        if k == 0 {
            w90
        } else {
            1.0 - (1.0 - w90) * self.sin_phi()
        }
    }

    /// Refuses NaN, infinite, negative and out-of-range values with the name
    /// of the first offending field, then parameters that contradict each
    /// other.
    pub fn validate(&self) -> Result<(), SimError> {
        for (name, value, check) in self.bounds() {
            let fine = value.is_finite()
                && match check {
                    Bound::In(lo, hi, _) => value >= lo && value <= hi,
                    Bound::Positive(hi) => value > 0.0 && value <= hi,
                };
            if !fine {
                let expected = match check {
                    Bound::In(.., expected) => expected,
                    Bound::Positive(_) => "a finite value > 0",
                };
                return Err(SimError::InvalidParam {
                    name,
                    value: value as f64,
                    expected,
                });
            }
        }
        self.consistent()
    }

    /// Each number's bounds, in the order they are checked.
    fn bounds(&self) -> [(&'static str, f32, Bound); 36] {
        use Bound::{In, Positive};
        const ANGLE: Bound = In(1.0, 179.0, "degrees in 1..=179");
        const UNIT: Bound = In(0.0, 1.0, "a value in 0..=1");
        const ACCEL: Bound = In(0.0, 1.0e4, "cm/s² in 0..=10000");
        const TURN: Bound = In(-3600.0, 3600.0, "finite degrees in -3600..=3600");
        const RADIUS: Bound = In(1.0, 1.0e6, "cm in 1..=1000000");
        [
            ("angle_deg", self.angle_deg, In(0.0, 90.0, "degrees in 0..=90")),
            ("pitch_cm", self.pitch_cm, In(0.01, 10.0, "cm in 0.01..=10")),
            ("static_critical_mass", self.static_critical_mass, Positive(1.0e3)),
            ("dynamic_critical_mass", self.dynamic_critical_mass, Positive(1.0e3)),
            ("w1[k=-1]", self.w1[0], Positive(1.0)),
            ("w1[k=0]", self.w1[1], Positive(1.0)),
            ("w1[k=+1]", self.w1[2], Positive(1.0)),
            ("m_min", self.m_min, Positive(1.0e3)),
            ("m_max", self.m_max, Positive(1.0e3)),
            ("w2", self.w2, Positive(1.0)),
            ("accel_dry", self.accel_dry, ACCEL),
            ("decel_dry", self.decel_dry, ACCEL),
            ("accel_wet", self.accel_wet, ACCEL),
            ("contact_angle_deg", self.contact_angle_deg, ANGLE),
            ("advancing_angle_deg", self.advancing_angle_deg, ANGLE),
            ("receding_angle_deg", self.receding_angle_deg, ANGLE),
            ("affinity_mean", self.affinity_mean, UNIT),
            ("affinity_contrast", self.affinity_contrast, UNIT),
            (
                "affinity_scale_cm",
                self.affinity_scale_cm,
                In(0.01, 1.0e4, "cm in 0.01..=10000"),
            ),
            ("rain_rate", self.rain_rate, In(0.0, 1.0e6, "drops/s/m² in 0..=1e6")),
            ("rain_mass_min", self.rain_mass_min, Positive(1.0e3)),
            ("rain_mass_max", self.rain_mass_max, Positive(1.0e3)),
            (
                "evaporation_rate",
                self.evaporation_rate,
                In(0.0, 1.0, "g/s/cm in 0..=1"),
            ),
            // A whole number of blades: 1 and 2 are the only ones in 1..=2.
            (
                "wiper_blades",
                f32::from(self.wiper_blades),
                In(1.0, 2.0, "1 or 2 blades"),
            ),
            (
                "wiper_length_cm",
                self.wiper_length_cm,
                In(1.0, 1.0e3, "cm in 1..=1000"),
            ),
            (
                "wiper_blade_cm",
                self.wiper_blade_cm,
                In(
                    0.5,
                    self.wiper_length_cm.max(0.5),
                    "cm from 0.5 up to the wiper's length",
                ),
            ),
            (
                "wiper_sweep_deg",
                self.wiper_sweep_deg,
                In(1.0, 180.0, "degrees in 1..=180"),
            ),
            ("wiper_pivot_cm", self.wiper_pivot_cm, In(0.0, 1.0e3, "cm in 0..=1000")),
            ("wiper_film_g", self.wiper_film_g, In(0.0, 0.1, "grams in 0..=0.1")),
            ("humidity", self.humidity, UNIT),
            ("mist", self.mist, UNIT),
            ("roll_deg", self.roll_deg, TURN),
            ("wind_kmh", self.wind_kmh, In(0.0, 500.0, "km/h in 0..=500")),
            ("wind_dir_deg", self.wind_dir_deg, TURN),
            ("curve_radius_cm", self.curve_radius_cm, RADIUS),
            ("crown_radius_cm", self.crown_radius_cm, RADIUS),
        ]
    }

    /// Parameters that each pass but contradict each other.
    fn consistent(&self) -> Result<(), SimError> {
        if self.dynamic_critical_mass > self.static_critical_mass {
            return Err(SimError::Inconsistent(
                "m_c^d must not exceed m_c^s (a droplet that may start must be able to keep running)",
            ));
        }
        if self.m_min >= self.m_max {
            return Err(SimError::Inconsistent("m_min must be less than m_max"));
        }
        if self.receding_angle_deg >= self.advancing_angle_deg {
            return Err(SimError::Inconsistent(
                "θ_R must be less than θ_A (contact angle hysteresis)",
            ));
        }
        if self.rain_mass_min > self.rain_mass_max {
            return Err(SimError::Inconsistent("rain_mass_min must not exceed rain_mass_max"));
        }
        Ok(())
    }
}

/// What a parameter's value must be: within `lo..=hi` (and what to call
/// that in an error), or above zero up to `hi`.
#[derive(Clone, Copy)]
enum Bound {
    In(f32, f32, &'static str),
    Positive(f32),
}

fn scale_inverse(m90: f32, s: f32) -> f32 {
    if s <= 1e-6 {
        f32::INFINITY
    } else {
        m90 / s
    }
}
