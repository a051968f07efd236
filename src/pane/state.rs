//! A pane's saved state as bytes, for this build or the other one (the
//! WebGPU and the WebGL2 wasm), or another page: a magic, the preset's
//! name, then the simulation's snapshot (`sim::Simulation::snapshot`).

use crate::sim::{Preset, Simulation};
use std::fmt;

/// The start of a saved state.
pub const STATE_MAGIC: &[u8] = b"RAINPANE.STATE1";

/// Why bytes are not a state to load.
#[derive(Clone, Debug, PartialEq)]
pub enum StateError {
    NotAState,
    CutShort,
    UnknownPreset,
    /// The snapshot itself was refused, and why.
    Snapshot(String),
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StateError::NotAState => f.write_str("these bytes are not a saved rainpane state"),
            StateError::CutShort => f.write_str("the saved state is cut short"),
            StateError::UnknownPreset => f.write_str("the saved state names no known preset"),
            StateError::Snapshot(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for StateError {}

pub fn save(preset: Preset, sim: &Simulation) -> Vec<u8> {
    let mut out = STATE_MAGIC.to_vec();
    let name = preset.name().as_bytes();
    out.push(name.len() as u8);
    out.extend_from_slice(name);
    out.extend(sim.snapshot());
    out
}

/// What `save` wrote, or why these bytes are not that.
pub fn load(bytes: &[u8]) -> Result<(Preset, Simulation), StateError> {
    let rest = bytes.strip_prefix(STATE_MAGIC).ok_or(StateError::NotAState)?;
    let (&n, rest) = rest.split_first().ok_or(StateError::CutShort)?;
    let name = rest.get(..n as usize).ok_or(StateError::CutShort)?;
    let preset = std::str::from_utf8(name)
        .ok()
        .and_then(Preset::from_name)
        .ok_or(StateError::UnknownPreset)?;
    let sim = Simulation::restore(&rest[n as usize..]).map_err(|e| StateError::Snapshot(e.to_string()))?;
    Ok((preset, sim))
}
