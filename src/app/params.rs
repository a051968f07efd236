//! The public parameters by the names the page uses (`setParams`,
//! `params()`), each checked on its own: a value of the wrong type, not
//! finite, out of its range or an unknown name is refused with an error
//! that names it, before anything changes. The page turns JavaScript values
//! into `Value`s and back; the checks live here so native tests cover them.

use crate::optics::{lens, RayRule};
use crate::sim::{Params, WiperMode, MAX_TURN_DEG, MAX_WIND_KMH};
use std::fmt;

use super::ViewMode;

/// A value as the page gives it.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Number(f64),
    Bool(bool),
    Text(String),
    List(Vec<Value>),
    /// Anything else, by its JavaScript `typeof`.
    Other(String),
}

impl Value {
    /// Its JavaScript `typeof`, for the errors.
    fn type_name(&self) -> &str {
        match self {
            Value::Number(_) => "number",
            Value::Bool(_) => "boolean",
            Value::Text(_) => "string",
            Value::List(_) => "object",
            Value::Other(t) => t,
        }
    }
}

/// Why a parameter was refused, naming it.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError(pub String);

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ParamError {}

fn refuse<T>(why: String) -> Result<T, ParamError> {
    Err(ParamError(why))
}

/// What a pane's parameters set besides the simulation's.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PaneSettings {
    pub rule: Option<RayRule>,
    pub mode: Option<ViewMode>,
    pub scene: Option<String>,
    pub transparent: Option<bool>,
    /// The lens (`optics::lens`): aperture and focus, cm.
    pub aperture: Option<f32>,
    pub focus: Option<f32>,
}

fn number(key: &str, v: &Value) -> Result<f32, ParamError> {
    let Value::Number(x) = v else {
        return refuse(format!("{key} must be a number, not {}", v.type_name()));
    };
    if !x.is_finite() {
        return refuse(format!("{key} = {x} is invalid: expected a finite number"));
    }
    Ok(*x as f32)
}

/// A number within `lo..=hi`.
fn ranged(key: &str, v: &Value, lo: f32, hi: f32, expected: &str) -> Result<f32, ParamError> {
    let x = number(key, v)?;
    if (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        refuse(format!("{key} = {x} is invalid: expected {expected}"))
    }
}

fn boolean(key: &str, v: &Value) -> Result<bool, ParamError> {
    match v {
        Value::Bool(b) => Ok(*b),
        _ => refuse(format!("{key} must be true or false, not {}", v.type_name())),
    }
}

fn text<'v>(key: &str, v: &'v Value) -> Result<&'v str, ParamError> {
    match v {
        Value::Text(s) => Ok(s),
        _ => refuse(format!("{key} must be a string, not {}", v.type_name())),
    }
}

/// Applies `key = v` to copies the caller validates and commits.
pub fn apply(key: &str, v: &Value, p: &mut Params, settings: &mut PaneSettings) -> Result<(), ParamError> {
    let k = key;
    match k {
        "angle" => p.angle_deg = number(k, v)?,
        "rainRate" => p.rain_rate = number(k, v)?,
        "pitch" => p.pitch_cm = number(k, v)?,
        "mcs" => p.static_critical_mass = number(k, v)?,
        "mcd" => p.dynamic_critical_mass = number(k, v)?,
        "w1" => {
            let Value::List(items) = v else {
                return refuse("w1 must be an array of three numbers".into());
            };
            if items.len() != 3 {
                return refuse("w1 must be an array of three numbers [k=-1, k=0, k=+1]".into());
            }
            for (w, item) in p.w1.iter_mut().zip(items) {
                *w = number("w1[]", item)?;
            }
        }
        "mMin" => p.m_min = number(k, v)?,
        "mMax" => p.m_max = number(k, v)?,
        "w2" => p.w2 = number(k, v)?,
        "ad" => p.accel_dry = number(k, v)?,
        "adPrime" => p.decel_dry = number(k, v)?,
        "aw" => p.accel_wet = number(k, v)?,
        "theta" => p.contact_angle_deg = number(k, v)?,
        "thetaA" => p.advancing_angle_deg = number(k, v)?,
        "thetaR" => p.receding_angle_deg = number(k, v)?,
        "affinityMean" => p.affinity_mean = number(k, v)?,
        "affinityContrast" => p.affinity_contrast = number(k, v)?,
        "affinityScale" => p.affinity_scale_cm = number(k, v)?,
        "rainMassMin" => p.rain_mass_min = number(k, v)?,
        "rainMassMax" => p.rain_mass_max = number(k, v)?,
        "join" => p.join_on_landing = boolean(k, v)?,
        "coalesce" => p.coalesce = boolean(k, v)?,
        "evaporation" => p.evaporation_rate = number(k, v)?,
        "wiper" => {
            let name = text(k, v)?;
            p.wiper = WiperMode::from_name(name).ok_or_else(|| {
                ParamError(format!(
                    "wiper {name:?}: expected \"off\", \"intermittent\", \"low\" or \"high\""
                ))
            })?
        }
        "wiperBlades" => {
            let n = number(k, v)?;
            if n != 1.0 && n != 2.0 {
                return refuse(format!("wiperBlades = {n} is invalid: expected 1 or 2"));
            }
            p.wiper_blades = n as u8;
        }
        "wiperLength" => p.wiper_length_cm = number(k, v)?,
        "wiperBlade" => p.wiper_blade_cm = number(k, v)?,
        "wiperSweep" => p.wiper_sweep_deg = number(k, v)?,
        "wiperPivot" => p.wiper_pivot_cm = number(k, v)?,
        "wiperFilm" => p.wiper_film_g = number(k, v)?,
        "rule" => {
            let name = text(k, v)?;
            settings.rule = Some(
                RayRule::from_name(name)
                    .ok_or_else(|| ParamError(format!("rule {name:?}: expected \"paper\" or \"blend\"")))?,
            )
        }
        "view" => {
            let name = text(k, v)?;
            settings.mode = Some(
                ViewMode::from_name(name)
                    .ok_or_else(|| ParamError(format!("view {name:?}: expected rendered, mass or affinity")))?,
            )
        }
        "scene" => settings.scene = Some(text(k, v)?.to_string()),
        "transparent" => settings.transparent = Some(boolean(k, v)?),
        "roll" => {
            p.roll_deg = ranged(
                k,
                v,
                -MAX_TURN_DEG,
                MAX_TURN_DEG,
                "degrees in -3600..=3600 (0 = gravity down the pane)",
            )?
        }
        "windSpeed" => p.wind_kmh = ranged(k, v, 0.0, MAX_WIND_KMH, "km/h in 0..=500")?,
        "windDirection" => {
            p.wind_dir_deg = ranged(
                k,
                v,
                -MAX_TURN_DEG,
                MAX_TURN_DEG,
                "degrees in -3600..=3600 (180 = up the pane)",
            )?
        }
        "humidity" => p.humidity = number(k, v)?,
        "mist" => p.mist = number(k, v)?,
        "aperture" => {
            let expected = format!("cm in 0..={} (0 = the paper's pinhole)", lens::MAX_APERTURE_CM);
            settings.aperture = Some(ranged(k, v, 0.0, lens::MAX_APERTURE_CM, &expected)?);
        }
        "focus" => {
            let expected = format!("cm from the eye in {}..={}", lens::MIN_FOCUS_CM, lens::MAX_FOCUS_CM);
            settings.focus = Some(ranged(k, v, lens::MIN_FOCUS_CM, lens::MAX_FOCUS_CM, &expected)?);
        }
        other => return refuse(format!("unknown parameter {other:?}")),
    }
    Ok(())
}

/// The simulation's parameters under the page's names.
pub fn values(p: &Params) -> Vec<(&'static str, Value)> {
    let n = |k, v: f32| (k, Value::Number(v as f64));
    vec![
        n("angle", p.angle_deg),
        n("rainRate", p.rain_rate),
        n("pitch", p.pitch_cm),
        n("mcs", p.static_critical_mass),
        n("mcd", p.dynamic_critical_mass),
        n("mMin", p.m_min),
        n("mMax", p.m_max),
        n("w2", p.w2),
        n("ad", p.accel_dry),
        n("adPrime", p.decel_dry),
        n("aw", p.accel_wet),
        n("theta", p.contact_angle_deg),
        n("thetaA", p.advancing_angle_deg),
        n("thetaR", p.receding_angle_deg),
        n("affinityMean", p.affinity_mean),
        n("affinityContrast", p.affinity_contrast),
        n("affinityScale", p.affinity_scale_cm),
        n("rainMassMin", p.rain_mass_min),
        n("rainMassMax", p.rain_mass_max),
        n("evaporation", p.evaporation_rate),
        ("wiper", Value::Text(p.wiper.name().into())),
        n("wiperBlades", p.wiper_blades as f32),
        n("wiperLength", p.wiper_length_cm),
        n("wiperBlade", p.wiper_blade_cm),
        n("wiperSweep", p.wiper_sweep_deg),
        n("wiperPivot", p.wiper_pivot_cm),
        n("wiperFilm", p.wiper_film_g),
        n("humidity", p.humidity),
        n("mist", p.mist),
        n("roll", p.roll_deg),
        n("windSpeed", p.wind_kmh),
        n("windDirection", p.wind_dir_deg),
        (
            "w1",
            Value::List(p.w1.iter().map(|&w| Value::Number(w as f64)).collect()),
        ),
        ("join", Value::Bool(p.join_on_landing)),
        ("coalesce", Value::Bool(p.coalesce)),
    ]
}
