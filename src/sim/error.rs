use std::fmt;

/// Why a call into the simulation was refused. A refused call changes nothing.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// A parameter is NaN, infinite or outside its range.
    InvalidParam {
        name: &'static str,
        value: f64,
        expected: &'static str,
    },
    /// Two parameters contradict each other (e.g. `m_min >= m_max`).
    Inconsistent(&'static str),
    /// A lattice point outside `0..width` × `0..height`.
    OutOfBounds {
        i: usize,
        j: usize,
        width: usize,
        height: usize,
    },
    /// A lattice of zero width or height, or one too large to allocate.
    BadLatticeSize {
        width: usize,
        height: usize,
        reason: &'static str,
    },
    /// A snapshot that is not one, is damaged, or comes from a format this
    /// build does not read (`Simulation::restore`).
    BadSnapshot(String),
    /// A mass, affinity or time step that is not finite or out of range.
    InvalidValue {
        what: &'static str,
        value: f64,
        expected: &'static str,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::InvalidParam { name, value, expected } => {
                write!(f, "parameter `{name}` = {value} is invalid: expected {expected}")
            }
            SimError::Inconsistent(why) => write!(f, "inconsistent parameters: {why}"),
            SimError::OutOfBounds { i, j, width, height } => {
                write!(f, "lattice point ({i}, {j}) is outside the {width}×{height} lattice")
            }
            SimError::BadLatticeSize { width, height, reason } => {
                write!(f, "cannot make a {width}×{height} lattice: {reason}")
            }
            SimError::BadSnapshot(why) => write!(f, "not a usable rainpane snapshot: {why}"),
            SimError::InvalidValue { what, value, expected } => {
                write!(f, "{what} = {value} is invalid: expected {expected}")
            }
        }
    }
}

impl std::error::Error for SimError {}
