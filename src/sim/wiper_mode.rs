//! How the wipers run (`wiper` holds the blades and their geometry): a
//! parameter of the pane, so `params` names it without the blades.

/// How the wipers run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum WiperMode {
    /// Parked (a blade caught mid-sweep finishes its stroke first).
    #[default]
    Off,
    /// One sweep (up and back), then a pause of `INTERMITTENT_PAUSE_S`.
    Intermittent,
    /// About 45 sweeps a minute.
    Low,
    /// About 65 sweeps a minute.
    High,
}

/// Seconds parked between sweeps in `WiperMode::Intermittent`.
pub const INTERMITTENT_PAUSE_S: f64 = 4.0;
/// Seconds of one sweep, up and back, at the low speed (45 a minute).
pub const LOW_CYCLE_S: f64 = 60.0 / 45.0;
/// Seconds of one sweep at the high speed (65 a minute).
pub const HIGH_CYCLE_S: f64 = 60.0 / 65.0;

impl WiperMode {
    pub const ALL: [WiperMode; 4] = [WiperMode::Off, WiperMode::Intermittent, WiperMode::Low, WiperMode::High];

    /// `off`, `intermittent`, `low`, `high`.
    pub fn name(self) -> &'static str {
        match self {
            WiperMode::Off => "off",
            WiperMode::Intermittent => "intermittent",
            WiperMode::Low => "low",
            WiperMode::High => "high",
        }
    }

    pub fn from_name(name: &str) -> Option<WiperMode> {
        WiperMode::ALL.into_iter().find(|m| m.name().eq_ignore_ascii_case(name))
    }

    /// Seconds of one sweep (up and back) and of the pause after it; None
    /// when off.
    pub fn timing(self) -> Option<(f64, f64)> {
        match self {
            WiperMode::Off => None,
            WiperMode::Intermittent => Some((LOW_CYCLE_S, INTERMITTENT_PAUSE_S)),
            WiperMode::Low => Some((LOW_CYCLE_S, 0.0)),
            WiperMode::High => Some((HIGH_CYCLE_S, 0.0)),
        }
    }

    pub(crate) fn code(self) -> u8 {
        self as u8
    }

    pub(crate) fn from_code(c: u8) -> Option<WiperMode> {
        WiperMode::ALL.get(c as usize).copied()
    }
}
