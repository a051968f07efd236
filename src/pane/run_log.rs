//! A run as the actions that made it: the seed, the preset and every
//! parameter at the reset, then each change in order — the steps with their
//! `dt` (the live loop steps by the animation frame's time, so the clock
//! alone would not do), parameters, droplets put by hand, a finger's wipe,
//! scattered water, the preset's weathering swapped in, pause and play.
//! The simulation is deterministic, so running the log again
//! (`pane::replay`) reaches the same state: the same ledger, lattice and
//! pixels at the same simulated time. A log holds actions, never a state.

use super::param_values::{values, PaneState, Value};
use crate::sim::{Params, Preset};

/// The log's own format; a log of another is refused by name.
pub const LOG_VERSION: u32 = 1;
/// The model's results: bumped by any change that gives a step another
/// result, so an old log is refused rather than replayed into other water.
pub const MODEL_VERSION: u32 = 1;
/// The most actions a log holds (about an hour of a live pane's frames);
/// past it the live log stops and says so, and a longer one is refused.
pub const MAX_ACTIONS: usize = 250_000;
/// The most steps a replay runs (about 4.6 hours at 60 per second).
pub const MAX_STEPS: u64 = 1_000_000;
/// The live loop's `dt` is kept to 0.1 ms, so that a log reads short and
/// steady frames make runs of one entry.
pub const DT_QUANTUM_S: f64 = 1.0e-4;
/// No live step is longer: a long gap (a hidden tab) is not simulated at once.
pub const MAX_DT_S: f64 = 0.1;
/// The longest step a log may hold (a clip's frame at 1 fps).
pub const MAX_LOGGED_DT_S: f64 = 1.0;

/// One change to a run.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// `n` steps of `dt` seconds (the simulation takes it as `f32`).
    Steps {
        dt: f64,
        n: u32,
    },
    /// `setParams` with these keys, as given (after they were accepted).
    Params(Vec<(String, Value)>),
    /// `mass` grams put at lattice point `(i, j)`.
    Droplet {
        i: u32,
        j: u32,
        mass: f64,
    },
    /// A finger's wipe of the fog inside, in the pane's cm.
    Wipe {
        from: [f64; 2],
        to: [f64; 2],
        radius_cm: f64,
    },
    /// Fig. 10's random water: `count` droplets of `min`..`max` grams.
    Scatter {
        count: u32,
        min: f64,
        max: f64,
    },
    /// The preset's weathering (`sim::Weathering` from the log's seed) put
    /// in place of the water here, keeping the parameters set so far.
    Weathered,
    /// The visitor's own water kept: the weathering will not come.
    NoWeathering,
    Pause,
    Play,
}

impl Action {
    /// The name the page's log uses.
    pub fn name(&self) -> &'static str {
        match self {
            Action::Steps { .. } => "steps",
            Action::Params(_) => "params",
            Action::Droplet { .. } => "droplet",
            Action::Wipe { .. } => "wipe",
            Action::Scatter { .. } => "scatter",
            Action::Weathered => "weathered",
            Action::NoWeathering => "no-weathering",
            Action::Pause => "pause",
            Action::Play => "play",
        }
    }
}

/// A log refused, or a replay that could not go on: says why, by name.
#[derive(Clone, Debug, PartialEq)]
pub struct LogError(pub String);

words_error!(LogError);

/// The run since the last reset.
#[derive(Clone, Debug, PartialEq)]
pub struct RunLog {
    pub preset: Preset,
    pub seed: u64,
    /// Every parameter at the reset, under `setParams`'s names.
    pub params: Vec<(String, Value)>,
    pub actions: Vec<Action>,
    /// Set once the live log passed `MAX_ACTIONS` (it then stops growing).
    pub overflowed: bool,
}

/// `dt` as the live loop steps by it: to 0.1 ms, at most `MAX_DT_S`.
pub fn live_dt(dt: f64) -> f64 {
    ((dt / DT_QUANTUM_S).round() * DT_QUANTUM_S).clamp(0.0, MAX_DT_S)
}

impl RunLog {
    /// A log opening at a reset: `preset` from `seed` with `params` and the
    /// pane's own settings.
    pub fn new(preset: Preset, seed: u64, params: &Params, pane: &PaneState) -> RunLog {
        RunLog {
            preset,
            seed,
            params: values(params, pane)
                .into_iter()
                .map(|(k, v)| (k.to_string(), v))
                .collect(),
            actions: Vec::new(),
            overflowed: false,
        }
    }

    fn push(&mut self, a: Action) {
        if self.actions.len() >= MAX_ACTIONS {
            self.overflowed = true;
        } else {
            self.actions.push(a);
        }
    }

    /// One step of `dt`: joins the last entry where it has the same `dt`.
    pub fn step(&mut self, dt: f64) {
        self.steps(dt, 1);
    }

    pub fn steps(&mut self, dt: f64, n: u32) {
        if n == 0 {
            return;
        }
        if let Some(Action::Steps { dt: last, n: count }) = self.actions.last_mut() {
            if last.to_bits() == dt.to_bits() && count.checked_add(n).is_some() {
                *count += n;
                return;
            }
        }
        self.push(Action::Steps { dt, n });
    }

    pub fn params(&mut self, pairs: Vec<(String, Value)>) {
        if !pairs.is_empty() {
            self.push(Action::Params(pairs));
        }
    }

    pub fn droplet(&mut self, i: usize, j: usize, mass: f64) {
        self.push(Action::Droplet {
            i: i as u32,
            j: j as u32,
            mass,
        });
    }

    pub fn wipe(&mut self, from: (f32, f32), to: (f32, f32), radius_cm: f32) {
        self.push(Action::Wipe {
            from: [from.0 as f64, from.1 as f64],
            to: [to.0 as f64, to.1 as f64],
            radius_cm: radius_cm as f64,
        });
    }

    pub fn scatter(&mut self, count: usize, min: f64, max: f64) {
        self.push(Action::Scatter {
            count: count as u32,
            min,
            max,
        });
    }

    pub fn weathered(&mut self) {
        self.push(Action::Weathered);
    }

    pub fn no_weathering(&mut self) {
        self.push(Action::NoWeathering);
    }

    /// Pause and play, where they change the pane's state.
    pub fn pause(&mut self, paused: bool) {
        self.push(if paused { Action::Pause } else { Action::Play });
    }

    /// How many steps it runs in all.
    pub fn step_count(&self) -> u64 {
        self.actions
            .iter()
            .map(|a| match a {
                Action::Steps { n, .. } => u64::from(*n),
                _ => 0,
            })
            .sum()
    }

    /// Simulated seconds its steps add up to (from the reset).
    pub fn seconds(&self) -> f64 {
        self.actions
            .iter()
            .map(|a| match a {
                Action::Steps { dt, n } => f64::from(*dt as f32) * f64::from(*n),
                _ => 0.0,
            })
            .sum()
    }
}
