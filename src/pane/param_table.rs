//! Every public parameter of a pane, once: its page name, type (a number
//! with its unit, range and step; a boolean; one of named modes), one-line
//! doc, attribute, URL key and panel control. `setParams`' checks, the
//! element's attributes, the URL state, the controls panel, the types
//! (`rain-pane.d.ts`), the custom-elements manifest, `paramSpec` and the
//! docs/api.md's table are all made from it (`pane::spec`).

use crate::optics::lens::{MAX_APERTURE_CM, MAX_FOCUS_CM, MIN_FOCUS_CM};
use crate::sim::{MAX_TURN_DEG, MAX_WIND_KMH};

pub use super::param_kinds::*;
pub use super::param_modes::*;

#[derive(Clone, Copy, Debug)]
pub struct Spec {
    pub name: &'static str,
    pub kind: Kind,
    pub scope: Scope,
    pub doc: &'static str,
    pub attribute: Option<&'static str>,
    pub url: Option<&'static str>,
    pub control: Option<Control>,
    /// Where its value lives (`Place::Element` for the element's own).
    pub place: Place,
    /// The simulation's own name for it, where it is a field of `Params`:
    /// what the simulation's refusals name, given back to the page under
    /// `name` (`page_name`).
    pub field: Option<&'static str>,
}

/// A number field of `Params`, by its name and through its place.
macro_rules! number_field {
    ($f:ident) => {
        (stringify!($f), Place::Number(|p| &mut p.$f))
    };
}

/// A flag of `Params`, by its name and through its place.
macro_rules! flag_field {
    ($f:ident) => {
        (stringify!($f), Place::Flag(|p| &mut p.$f))
    };
}

const fn number(unit: &'static str, min: f64, max: f64) -> Kind {
    Kind::Number {
        unit,
        min,
        max,
        above_min: false,
    }
}

/// Above 0 (excluded), up to `max`.
const fn positive(unit: &'static str, max: f64) -> Kind {
    Kind::Number {
        unit,
        min: 0.0,
        max,
        above_min: true,
    }
}

/// A row's doc as a build keeps it: the native builds, which write the
/// page's generated files from it; the wasm builds read no doc, and leave
/// the text out of their download.
pub(crate) const fn shipped(doc: &'static str) -> &'static str {
    if cfg!(target_arch = "wasm32") {
        ""
    } else {
        doc
    }
}

const fn p(name: &'static str, kind: Kind, doc: &'static str) -> Spec {
    Spec {
        name,
        kind,
        scope: Scope::Params,
        doc: shipped(doc),
        attribute: None,
        url: None,
        control: None,
        place: Place::Element(Given::None),
        field: None,
    }
}

impl Spec {
    const fn attr(self, attribute: &'static str, url: &'static str) -> Spec {
        Spec {
            attribute: Some(attribute),
            url: Some(url),
            ..self
        }
    }
    /// The element's own, with its default.
    const fn element(self, default: Given) -> Spec {
        Spec {
            scope: Scope::Element,
            place: Place::Element(default),
            ..self
        }
    }
    const fn control(self, panel: Panel, label: &'static str, min: f64, max: f64, step: f64) -> Spec {
        Spec {
            control: Some(Control {
                panel,
                label,
                min,
                max,
                step,
            }),
            ..self
        }
    }
    const fn select(self, panel: Panel, label: &'static str) -> Spec {
        self.control(panel, label, 0.0, 0.0, 0.0)
    }
    const fn at(self, place: Place) -> Spec {
        Spec { place, ..self }
    }
    /// A field of `Params` (`number_field!`, `flag_field!`).
    const fn at_field(self, (field, place): (&'static str, Place)) -> Spec {
        Spec {
            place,
            field: Some(field),
            ..self
        }
    }
}

/// The largest seed a page can give exactly (2^53 − 1).
pub const MAX_SEED: f64 = 9_007_199_254_740_991.0;

const DEG: &str = "°";
const TURN: f64 = MAX_TURN_DEG as f64;

/// The table, in the order docs/api.md lists it.
pub const TABLE: &[Spec] = &[
    // The run.
    p(
        "preset",
        Kind::Mode(PRESETS),
        "One of the paper's figures, or the rainy window; a new one starts its own water",
    )
    .attr("preset", "preset")
    .select(Panel::Full, "Preset (the paper's figures)")
    .at(Place::Preset),
    p(
        "seed",
        Kind::Integer {
            min: 0.0,
            max: MAX_SEED,
        },
        "The random seed the water starts from (reset(seed) later)",
    )
    .attr("seed", "seed")
    .element(Given::Number(1.0)),
    p("backend", Kind::Mode(BACKENDS), "Which GPU path draws it")
        .attr("backend", "backend")
        .element(Given::Text("auto")),
    p("controls", Kind::Mode(PANELS), "The controls panel")
        .attr("controls", "controls")
        .element(Given::Text("none")),
    p(
        "background",
        Kind::Text,
        "A photo, panorama or video URL, or a CSS selector of a page element, behind the pane",
    )
    .attr("background", "background")
    .element(Given::None),
    p(
        "tilt",
        Kind::Mode(TILTS),
        "The pane's angle and roll from how the phone is held",
    )
    .attr("tilt", "tilt")
    .element(Given::Text("off")),
    p("inspect", Kind::Boolean, "A click shows the ray of Fig. 6 through that pixel and follows the droplet there")
        .attr("inspect", "inspect")
        .element(Given::Bool(false)),
    p("motion", Kind::Mode(MOTIONS), "Under prefers-reduced-motion the pane waits after its first frame with a play button; always: it runs anyway")
        .attr("motion", "motion")
        .element(Given::Text("auto")),
    p("renderScale", Kind::Mode(SCALES), "auto: canvas pixels lowered (down to half a CSS pixel) to keep each frame in its budget, raised back when there is room; full: the device's pixels (up to 2 a CSS pixel)")
        .attr("render-scale", "render-scale")
        .element(Given::Text("auto")),
    p("frameBudget", number("ms", 4.0, 1000.0), "The frame time render-scale=\"auto\" keeps to")
        .attr("frame-budget", "frame-budget")
        .element(Given::Number(16.7)),
    p("sound", Kind::Mode(SOUNDS), "The rain's own sound, made from the simulation's impacts, streams, wipers and wind; on: it starts at the visitor's first click or key on the page")
        .attr("sound", "sound")
        .element(Given::Text("off")),
    p("volume", number("", 0.0, 1.0), "How loud the sound is, 0..1")
        .attr("volume", "volume")
        .element(Given::Number(0.5)),
    // §2: the pane and the rain.
    p(
        "angle",
        number(DEG, 0.0, 90.0),
        "The pane's inclination φ from the horizontal",
    )
    .attr("angle", "angle")
    .control(Panel::Basic, "Pane angle φ", 0.0, 90.0, 1.0)
    .at_field(number_field!(angle_deg)),
    p(
        "rainRate",
        number("drops/s/m²", 0.0, 1.0e6),
        "Raindrops landing a second per square metre",
    )
    .attr("rain-rate", "rain")
    .control(Panel::Basic, "Rain", 0.0, 5000.0, 50.0)
    .at_field(number_field!(rain_rate)),
    p("pitch", number("cm", 0.01, 10.0), "The lattice's pitch")
    .at_field(number_field!(pitch_cm)),
    p(
        "coating",
        Kind::Mode(COATINGS),
        "What the glass is coated with: its retention, contact angles and residual water (later keys may change them)",
    )
    .attr("coating", "coating")
    .select(Panel::Full, "Glass")
    .at(Place::Coating),
    p(
        "retention",
        Kind::Mode(RETENTIONS),
        "How the contact line holds a droplet: the paper's constant, or Furmidge's law from θ_A and θ_R",
    )
    .at(Place::Retention),
    // Curved glass (`sim::curve`).
    p(
        "curve",
        Kind::Mode(CURVES),
        "The glass's shape: the paper's flat plate, a cylinder, or a windshield curved both ways",
    )
    .attr("curve", "curve")
    .select(Panel::Full, "Glass shape")
    .at(Place::Curve),
    p(
        "curveRadius",
        number("cm", 1.0, 1.0e6),
        "A cylinder's radius, or a windshield's across the glass (at least the pane's half-width ÷ 90°)",
    )
    .attr("curve-radius", "curve-r")
    .control(Panel::Full, "Curve radius (cm)", 20.0, 1000.0, 5.0)
    .at_field(number_field!(curve_radius_cm)),
    p(
        "curveAxis",
        Kind::Mode(CURVE_AXES),
        "Which way a cylinder's axis runs on the pane",
    )
    .attr("curve-axis", "curve-axis")
    .at(Place::CurveAxis),
    p(
        "crownRadius",
        number("cm", 1.0, 1.0e6),
        "A windshield's radius down the glass",
    )
    .attr("crown-radius", "crown-r")
    .at_field(number_field!(crown_radius_cm)),
    p(
        "mcs",
        positive("g", 1.0e3),
        "Eq. 1: the static critical mass m_c^s(90°)",
    )
    .control(Panel::Advanced, "m<sub>c</sub><sup>s</sup>(90°) g", 0.01, 2.0, 0.01)
    .at_field(number_field!(static_critical_mass)),
    p(
        "mcd",
        positive("g", 1.0e3),
        "Eq. 7: the dynamic critical mass m_c^d(90°)",
    )
    .control(Panel::Advanced, "m<sub>c</sub><sup>d</sup>(90°) g", 0.01, 2.0, 0.01)
    .at_field(number_field!(dynamic_critical_mass)),
    p(
        "w1",
        Kind::Triple {
            min: 0.0,
            max: 1.0,
            above_min: true,
        },
        "Eq. 2: w1(90°, k) for the three points below, k = −1, 0, +1",
    )
    .control(Panel::Advanced, "w<sub>1</sub>(90°, k)", 0.01, 1.0, 0.05)
    .at(Place::W1),
    p("mMin", positive("g", 1.0e3), "Eq. 3: the mass left behind, m_min").control(
        Panel::Advanced,
        "m<sub>min</sub> g",
        0.0001,
        0.05,
        0.0001,
    )
    .at_field(number_field!(m_min)),
    p("mMax", positive("g", 1.0e3), "Eq. 3: m_max").control(Panel::Advanced, "m<sub>max</sub> g", 0.01, 1.0, 0.01)
    .at_field(number_field!(m_max)),
    p("w2", positive("", 1.0), "Eq. 2: the weight of water already on the way").control(
        Panel::Advanced,
        "w<sub>2</sub>",
        0.01,
        1.0,
        0.01,
    )
    .at_field(number_field!(w2)),
    p(
        "ad",
        number("cm/s²", 0.0, 1.0e4),
        "Eq. 5: the acceleration on dry glass, a_d(90°)",
    )
    .control(Panel::Advanced, "a<sub>d</sub>(90°) cm/s²", 0.0, 50.0, 0.5)
    .at_field(number_field!(accel_dry)),
    p(
        "adPrime",
        number("cm/s²", 0.0, 1.0e4),
        "Eq. 7: the deceleration below m_c^d, a'_d",
    )
    .control(Panel::Advanced, "a'<sub>d</sub> cm/s²", 0.0, 50.0, 0.5)
    .at_field(number_field!(decel_dry)),
    p(
        "aw",
        number("cm/s²", 0.0, 1.0e4),
        "Eq. 6: the acceleration on wet glass, a_w(90°)",
    )
    .control(Panel::Advanced, "a<sub>w</sub>(90°) cm/s²", 0.0, 50.0, 0.5)
    .at_field(number_field!(accel_wet)),
    p("theta", number(DEG, 1.0, 179.0), "The contact angle θ (eq. 9–11)").control(
        Panel::Advanced,
        "θ °",
        5.0,
        120.0,
        1.0,
    )
    .at_field(number_field!(contact_angle_deg)),
    p("thetaA", number(DEG, 1.0, 179.0), "The advancing contact angle θ_A").control(
        Panel::Advanced,
        "θ<sub>A</sub> °",
        5.0,
        120.0,
        1.0,
    )
    .at_field(number_field!(advancing_angle_deg)),
    p("thetaR", number(DEG, 1.0, 179.0), "The receding contact angle θ_R").control(
        Panel::Advanced,
        "θ<sub>R</sub> °",
        5.0,
        120.0,
        1.0,
    )
    .at_field(number_field!(receding_angle_deg)),
    p(
        "affinityMean",
        number("", 0.0, 1.0),
        "The glass's mean affinity for water",
    )
    .at_field(number_field!(affinity_mean)),
    p(
        "affinityContrast",
        number("", 0.0, 1.0),
        "How much the affinity varies over the glass",
    )
    .control(Panel::Advanced, "affinity contrast", 0.0, 1.0, 0.05)
    .at_field(number_field!(affinity_contrast)),
    p(
        "affinityScale",
        number("cm", 0.01, 1.0e4),
        "The size of the affinity's patches",
    )
    .at_field(number_field!(affinity_scale_cm)),
    p("rainMassMin", positive("g", 1.0e3), "The lightest raindrop")
    .at_field(number_field!(rain_mass_min)),
    p("rainMassMax", positive("g", 1.0e3), "The heaviest raindrop")
    .at_field(number_field!(rain_mass_max)),
    p("join", Kind::Boolean, "A raindrop landing on water joins it")
    .at_field(flag_field!(join_on_landing)),
    p("coalesce", Kind::Boolean, "Droplets that touch merge (§2.3)")
    .at_field(flag_field!(coalesce)),
    p(
        "evaporation",
        number("g/s/cm", 0.0, 1.0),
        "Water lost to the air along a wet path",
    )
    .at_field(number_field!(evaporation_rate)),
    // Wipers (Fig. 12).
    p("wiper", Kind::Mode(WIPERS), "The windshield's wipers")
        .attr("wiper", "wiper")
        .select(Panel::Full, "Wipers")
    .at(Place::Wiper),
    p("wiperBlades", Kind::Integer { min: 1.0, max: 2.0 }, "Blades: 1 or 2")
    .at(Place::WiperBlades),
    p(
        "wiperLength",
        number("cm", 1.0, 1.0e3),
        "A wiper from its pivot to its tip",
    )
    .at_field(number_field!(wiper_length_cm)),
    p(
        "wiperBlade",
        number("cm", 0.5, 1.0e3),
        "The rubber's length, up to the wiper's",
    )
    .at_field(number_field!(wiper_blade_cm)),
    p("wiperSweep", number(DEG, 1.0, 180.0), "The angle a wiper sweeps")
    .at_field(number_field!(wiper_sweep_deg)),
    p(
        "wiperPivot",
        number("cm", 0.0, 1.0e3),
        "The pivots below the pane's lower edge",
    )
    .at_field(number_field!(wiper_pivot_cm)),
    p(
        "wiperFilm",
        number("g", 0.0, 0.1),
        "Water a blade leaves behind a centimetre",
    )
    .at_field(number_field!(wiper_film_g)),
    // The fog inside and the mist outside.
    p(
        "humidity",
        number("", 0.0, 1.0),
        "Fog inside the pane, 0..1 (a finger wipes it)",
    )
    .attr("humidity", "humidity")
    .control(Panel::Full, "Humidity inside (drag to wipe)", 0.0, 1.0, 0.05)
    .at_field(number_field!(humidity)),
    p(
        "mist",
        number("", 0.0, 1.0),
        "The rain's fine spray on the outside, 0..1",
    )
    .attr("mist", "mist")
    .control(Panel::Full, "Mist", 0.0, 1.0, 0.05)
    .at_field(number_field!(mist)),
    // The force in the pane's plane.
    p(
        "roll",
        number(DEG, -TURN, TURN),
        "The pane turned in its plane: gravity's way down it (0 = straight down)",
    )
    .attr("roll", "roll")
    .control(Panel::Full, "Pane turned in its plane", -180.0, 180.0, 5.0)
    .at_field(number_field!(roll_deg)),
    p(
        "windSpeed",
        number("km/h", 0.0, MAX_WIND_KMH as f64),
        "Air over the glass (a car's head wind)",
    )
    .attr("wind-speed", "wind")
    .control(Panel::Basic, "Speed (air up the glass)", 0.0, 130.0, 5.0)
    .at_field(number_field!(wind_kmh)),
    p(
        "windDirection",
        number(DEG, -TURN, TURN),
        "The wind's way on the pane (180 = up it)",
    )
    .attr("wind-direction", "wind-dir")
    .at_field(number_field!(wind_dir_deg)),
    // §3: how it is drawn.
    p("scene", Kind::Mode(SCENES), "What lies behind the pane")
        .attr("scene", "scene")
        .select(Panel::Full, "Background")
    .at(Place::Scene),
    p(
        "view",
        Kind::Mode(VIEWS),
        "The view through the pane, or the lattice's mass or affinity",
    )
    .attr("view", "view")
    .select(Panel::Full, "View")
    .at(Place::View),
    p(
        "rule",
        Kind::Mode(RULES),
        "The paper's one-direction rule at each interface, or the Fresnel blend",
    )
    .attr("rule", "rule")
    .select(Panel::Full, "Rays")
    .at(Place::Rule),
    p(
        "transparent",
        Kind::Boolean,
        "Clear where the glass is dry: drops over the page",
    )
    .attr("transparent", "transparent")
    .at(Place::Transparent),
    p(
        "antialias",
        Kind::Boolean,
        "Each pixel anti-aliased: the droplets' share of it from their footprints, its look-ups over its rays' spread (else one ray through its centre, the paper's); the frame costs more",
    )
    .attr("antialias", "antialias")
    .at(Place::Antialias),
    p(
        "aperture",
        number("cm", 0.0, MAX_APERTURE_CM as f64),
        "The lens's diameter (0 = the paper's pinhole)",
    )
    .attr("aperture", "aperture")
    .control(Panel::Full, "Aperture", 0.0, 3.0, 0.05)
    .at(Place::Aperture),
    p(
        "focus",
        number("cm", MIN_FOCUS_CM as f64, MAX_FOCUS_CM as f64),
        "Where the lens is focused, from the eye",
    )
    .attr("focus", "focus")
    .at(Place::Focus),
];

/// The entry for `name`.
pub fn spec(name: &str) -> Option<&'static Spec> {
    TABLE.iter().find(|s| s.name == name)
}

/// The page's name for the simulation's parameter `field` (`Params`' field
/// name, as `SimError::InvalidParam` names it), where the table has one.
pub fn page_name(field: &str) -> Option<&'static str> {
    TABLE.iter().find(|s| s.field == Some(field)).map(|s| s.name)
}
