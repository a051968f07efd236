//! The values of the parameter table's modes (`param_table::Kind::Mode`):
//! each a page name and what it shows, in the order the panel lists them.

use crate::sim::coating::{CUSTOM, PAPER_GLASS, SUPERHYDROPHOBIC, TREATED};
use crate::sim::{Curve, CurveAxis, Retention};

pub const PRESETS: &[(&str, &str)] = &[
    ("rain", "Rainy window (Table 1 with rain)"),
    ("fig8", "Fig. 8 — droplets of increasing mass"),
    ("fig9", "Fig. 9 — ten sources fed every second"),
    ("fig10", "Fig. 10 — random water in advance"),
    ("fig11", "Fig. 11 — windowpane, 90°, Table 1"),
    ("fig12", "Fig. 12 — windshield, 35°, rain"),
    ("car", "Car — a curved windshield at 50 km/h, wipers on"),
    ("bus", "Bus — a side window curved across"),
];
pub const WIPERS: &[(&str, &str)] = &[
    ("off", "off"),
    ("intermittent", "intermittent"),
    ("low", "low (45 a minute)"),
    ("high", "high (65 a minute)"),
];
/// `sim::coating`'s rows, and what reads back where the values are no
/// coating's (setting it changes nothing).
pub const COATINGS: &[(&str, &str)] = &[
    (PAPER_GLASS.name, PAPER_GLASS.doc),
    (TREATED.name, TREATED.doc),
    (SUPERHYDROPHOBIC.name, SUPERHYDROPHOBIC.doc),
    (CUSTOM, "angles or residual water of your own"),
];
pub const RETENTIONS: &[(&str, &str)] = &[
    (
        Retention::Paper.name(),
        "the paper's: one grip for every droplet (eq. 1, 7)",
    ),
    (
        Retention::Furmidge.name(),
        "Furmidge's law: the grip grows with the contact width",
    ),
];
pub const CURVES: &[(&str, &str)] = &[
    (Curve::Flat.name(), "flat: the paper's plate"),
    (Curve::Cylinder.name(), "a cylinder: a bus's or a train's window"),
    (Curve::Windshield.name(), "curved both ways: a car's windshield"),
];
pub const CURVE_AXES: &[(&str, &str)] = &[
    (CurveAxis::Down.name(), "down the pane: the glass curves across it"),
    (CurveAxis::Across.name(), "across the pane: a crest along it"),
];
pub const VIEWS: &[(&str, &str)] = &[
    ("rendered", "rendered (§3)"),
    ("mass", "mass mᵢⱼ (Figs. 8–10)"),
    ("affinity", "affinity fᵢⱼ"),
];
pub const RULES: &[(&str, &str)] = &[("paper", "paper: one direction"), ("blend", "Fresnel blend")];
/// The backgrounds: the first three by name; the others once the visitor's
/// own is loaded (`photos`, `video` are read back, not set).
pub const SCENES: &[(&str, &str)] = &[
    ("day", "street, day"),
    ("night", "street, night"),
    ("test", "test pattern (faces)"),
    ("photos", "your photos"),
    ("panorama", "your panorama"),
    ("photo", "your photo"),
    ("video", "a video or live source"),
];
pub const BACKENDS: &[(&str, &str)] = &[
    ("auto", "WebGPU where it works, else WebGL2"),
    ("webgpu", "WebGPU only"),
    ("webgl2", "WebGL2 only"),
];
pub const PANELS: &[(&str, &str)] = &[("none", "none"), ("basic", "angle and rain"), ("full", "everything")];
pub const TILTS: &[(&str, &str)] = &[("off", "off"), ("device", "from how the phone is held")];
pub const MOTIONS: &[(&str, &str)] = &[("auto", "as the visitor's system asks"), ("always", "always running")];
pub const SCALES: &[(&str, &str)] = &[("auto", "within the frame budget"), ("full", "the device's pixels")];
pub const SOUNDS: &[(&str, &str)] = &[("off", "silent"), ("on", "the rain's own sound")];
