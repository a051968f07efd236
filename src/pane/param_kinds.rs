//! What the parameter table's rows say of a parameter (`param_table`):
//! its type, where it is set, which panel shows it, and where its value
//! lives.

use crate::sim::Params;

/// A parameter's type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A number in `min..=max` (`min` itself excluded where `above_min`).
    Number {
        unit: &'static str,
        min: f64,
        max: f64,
        above_min: bool,
    },
    /// A whole number in `min..=max`.
    Integer {
        min: f64,
        max: f64,
    },
    /// Three numbers, each as `Number` (eq. 2's w1 for k = −1, 0, +1).
    Triple {
        min: f64,
        max: f64,
        above_min: bool,
    },
    Boolean,
    /// One of these names (value, what it shows).
    Mode(&'static [(&'static str, &'static str)]),
    /// Free text (a URL or a CSS selector).
    Text,
}

/// Where a parameter is set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    /// `setParams`, `params()`, and wherever else the spec says.
    Params,
    /// The element only (an attribute, a URL key): how it starts.
    Element,
}

/// Which panel shows a control for it (`controls="basic"` or `"full"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Panel {
    Basic,
    Full,
    /// The full panel's "Advanced: Table 1 parameters".
    Advanced,
}

/// The panel's control: its label (HTML), and for numbers the range and
/// step the control offers (within the parameter's own range).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Control {
    pub panel: Panel,
    pub label: &'static str,
    pub min: f64,
    pub max: f64,
    pub step: f64,
}

/// Where a `setParams` parameter's value lives: a number or flag of the
/// simulation's `Params` (reached through the function), one of its other
/// fields, or one of the pane's own settings. `apply` writes through it and
/// `values` reads through it, so the row is the only list of them.
#[derive(Clone, Copy, Debug)]
pub enum Place {
    Number(fn(&mut Params) -> &mut f32),
    Flag(fn(&mut Params) -> &mut bool),
    W1,
    Wiper,
    Coating,
    Retention,
    Curve,
    CurveAxis,
    WiperBlades,
    Preset,
    Rule,
    View,
    Scene,
    Transparent,
    Antialias,
    Aperture,
    Focus,
    /// The element's own (its attribute, not `setParams`), with its default.
    Element(Given),
}

/// An element attribute's default.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Given {
    Number(f64),
    Bool(bool),
    Text(&'static str),
    /// No value: the attribute is absent.
    None,
}
