//! Why the pane refused a call, in words for the page.

use super::param_values::ParamError;
use crate::sim::SimError;

/// Why the pane refused a call, in words for the page.
#[derive(Clone, Debug, PartialEq)]
pub struct PaneError(pub String);

words_error!(PaneError);

/// The simulation's refusal, a parameter named as the page names it
/// (`curveRadius`, not `curve_radius_cm`).
impl From<SimError> for PaneError {
    fn from(e: SimError) -> Self {
        match e {
            SimError::InvalidParam { name, value, expected } => PaneError(
                SimError::InvalidParam {
                    name: super::param_table::page_name(name).unwrap_or(name),
                    value,
                    expected,
                }
                .to_string(),
            ),
            e => PaneError(e.to_string()),
        }
    }
}

impl From<ParamError> for PaneError {
    fn from(e: ParamError) -> Self {
        PaneError(e.0)
    }
}

pub(super) fn refuse<T>(why: impl Into<String>) -> Result<T, PaneError> {
    Err(PaneError(why.into()))
}
