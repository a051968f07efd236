//! The public parameters by the names the page uses (`setParams`,
//! `params()`), each checked against its entry in `param_table`: a value of
//! the wrong type, not finite, out of its range or an unknown name is
//! refused with an error that names it (and the type or range expected, or
//! the nearest known name), before anything changes. The page turns
//! JavaScript values into `Value`s and back; the checks live here so native
//! tests cover them.

use super::param_table::{spec, Kind, Scope, Spec, TABLE};
use super::ViewMode;
use crate::optics::RayRule;
use crate::sim::{Params, Preset, WiperMode};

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

words_error!(ParamError);

fn refuse<T>(why: String) -> Result<T, ParamError> {
    Err(ParamError(why))
}

/// What a pane's parameters set besides the simulation's.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PaneSettings {
    pub preset: Option<Preset>,
    pub rule: Option<RayRule>,
    pub mode: Option<ViewMode>,
    pub scene: Option<String>,
    pub transparent: Option<bool>,
    /// The lens (`optics::lens`): aperture and focus, cm.
    pub aperture: Option<f32>,
    pub focus: Option<f32>,
}

/// A value the table's check let through.
enum Checked<'v> {
    Number(f32),
    Whole(u64),
    Bool(bool),
    Name(&'v str),
    Triple([f32; 3]),
}

/// What a value of `kind` should be, for the errors: "degrees in 0..=90".
pub fn expected(kind: &Kind) -> String {
    let range = |unit: &str, min: f64, max: f64, above: bool| {
        let unit = match unit {
            "°" => "degrees ".to_string(),
            "" => "a value ".to_string(),
            u => format!("{u} "),
        };
        if above {
            format!("{unit}above {min}, up to {max}")
        } else {
            format!("{unit}in {min}..={max}")
        }
    };
    match *kind {
        Kind::Number {
            unit,
            min,
            max,
            above_min,
        } => range(unit, min, max, above_min),
        Kind::Integer { min, max } => format!("a whole number in {min}..={max}"),
        Kind::Triple { min, max, above_min } => format!("three numbers, each {}", range("", min, max, above_min)),
        Kind::Boolean => "true or false".into(),
        Kind::Mode(names) => {
            let names: Vec<_> = names.iter().map(|(n, _)| format!("{n:?}")).collect();
            format!("one of {}", names.join(", "))
        }
        Kind::Text => "a string".into(),
    }
}

/// The type a value of `kind` is, for the errors.
fn type_of(kind: &Kind) -> &'static str {
    match kind {
        Kind::Number { .. } | Kind::Integer { .. } => "a number",
        Kind::Triple { .. } => "an array of three numbers",
        Kind::Boolean => "true or false",
        Kind::Mode(_) | Kind::Text => "a string",
    }
}

/// The known name nearest `key` (fewest edits, case aside), if any is near.
pub fn nearest(key: &str) -> Option<&'static str> {
    let lower = key.to_ascii_lowercase();
    TABLE
        .iter()
        .filter(|s| s.scope == Scope::Params)
        .map(|s| (edits(&lower, &s.name.to_ascii_lowercase()), s.name))
        .filter(|&(d, name)| d <= 2.max(name.len() / 3))
        .min_by_key(|&(d, _)| d)
        .map(|(_, name)| name)
}

/// Levenshtein distance.
fn edits(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + (ca != cb) as usize).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// `v` checked against the table's entry `spec`.
fn check<'v>(spec: &Spec, v: &'v Value) -> Result<Checked<'v>, ParamError> {
    let key = spec.name;
    let wrong = || {
        let (ty, exp) = (type_of(&spec.kind), expected(&spec.kind));
        match ty == exp || matches!(spec.kind, Kind::Text) {
            true => refuse(format!("{key} must be {ty}, not {}", v.type_name())),
            false => refuse(format!("{key} must be {ty} ({exp}), not {}", v.type_name())),
        }
    };
    let in_range = |x: f64, min: f64, max: f64, above: bool| x <= max && (x > min || (!above && x == min));
    let invalid = |x: f64| refuse(format!("{key} = {x} is invalid: expected {}", expected(&spec.kind)));
    match spec.kind {
        Kind::Number {
            min, max, above_min, ..
        } => {
            let Value::Number(x) = *v else { return wrong() };
            if !x.is_finite() {
                return refuse(format!("{key} = {x} is invalid: expected a finite number"));
            }
            if !in_range(x, min, max, above_min) {
                return invalid(x);
            }
            Ok(Checked::Number(x as f32))
        }
        Kind::Integer { min, max } => {
            let Value::Number(x) = *v else { return wrong() };
            if !(x.is_finite() && x.fract() == 0.0 && (min..=max).contains(&x)) {
                return invalid(x);
            }
            Ok(Checked::Whole(x as u64))
        }
        Kind::Triple { min, max, above_min } => {
            let Value::List(items) = v else { return wrong() };
            if items.len() != 3 {
                return refuse(format!(
                    "{key} must be an array of three numbers [k=-1, k=0, k=+1], not {}",
                    items.len()
                ));
            }
            let mut out = [0.0; 3];
            for (o, item) in out.iter_mut().zip(items) {
                let Value::Number(x) = *item else {
                    return refuse(format!("{key}[] must be a number, not {}", item.type_name()));
                };
                if !(x.is_finite() && in_range(x, min, max, above_min)) {
                    return refuse(format!("{key}[] = {x} is invalid: expected {}", expected(&spec.kind)));
                }
                *o = x as f32;
            }
            Ok(Checked::Triple(out))
        }
        Kind::Boolean => match v {
            Value::Bool(b) => Ok(Checked::Bool(*b)),
            _ => wrong(),
        },
        Kind::Mode(names) => {
            let Value::Text(name) = v else { return wrong() };
            if !names.iter().any(|(n, _)| n == name) {
                return refuse(format!("{key} {name:?}: expected {}", expected(&spec.kind)));
            }
            Ok(Checked::Name(name))
        }
        Kind::Text => match v {
            Value::Text(t) => Ok(Checked::Name(t)),
            _ => wrong(),
        },
    }
}

/// Applies `key = v` to copies the caller validates and commits: the
/// table's check (type, range, names), then the field.
pub fn apply(key: &str, v: &Value, p: &mut Params, settings: &mut PaneSettings) -> Result<(), ParamError> {
    let spec = spec(key).filter(|s| s.scope == Scope::Params).ok_or_else(|| {
        ParamError(match nearest(key) {
            Some(near) => format!("unknown parameter {key:?} (did you mean {near:?}?)"),
            None => format!("unknown parameter {key:?}"),
        })
    })?;
    let (num, flag, name, triple, whole) = match check(spec, v)? {
        Checked::Number(x) => (x, false, "", [0.0; 3], 0),
        Checked::Bool(b) => (0.0, b, "", [0.0; 3], 0),
        Checked::Name(n) => (0.0, false, n, [0.0; 3], 0),
        Checked::Triple(t) => (0.0, false, "", t, 0),
        Checked::Whole(n) => (0.0, false, "", [0.0; 3], n),
    };
    match key {
        "preset" => settings.preset = Preset::from_name(name),
        "angle" => p.angle_deg = num,
        "rainRate" => p.rain_rate = num,
        "pitch" => p.pitch_cm = num,
        "mcs" => p.static_critical_mass = num,
        "mcd" => p.dynamic_critical_mass = num,
        "w1" => p.w1 = triple,
        "mMin" => p.m_min = num,
        "mMax" => p.m_max = num,
        "w2" => p.w2 = num,
        "ad" => p.accel_dry = num,
        "adPrime" => p.decel_dry = num,
        "aw" => p.accel_wet = num,
        "theta" => p.contact_angle_deg = num,
        "thetaA" => p.advancing_angle_deg = num,
        "thetaR" => p.receding_angle_deg = num,
        "affinityMean" => p.affinity_mean = num,
        "affinityContrast" => p.affinity_contrast = num,
        "affinityScale" => p.affinity_scale_cm = num,
        "rainMassMin" => p.rain_mass_min = num,
        "rainMassMax" => p.rain_mass_max = num,
        "join" => p.join_on_landing = flag,
        "coalesce" => p.coalesce = flag,
        "evaporation" => p.evaporation_rate = num,
        "wiper" => p.wiper = WiperMode::from_name(name).expect("a wiper mode of the table"),
        "wiperBlades" => p.wiper_blades = whole as u8,
        "wiperLength" => p.wiper_length_cm = num,
        "wiperBlade" => p.wiper_blade_cm = num,
        "wiperSweep" => p.wiper_sweep_deg = num,
        "wiperPivot" => p.wiper_pivot_cm = num,
        "wiperFilm" => p.wiper_film_g = num,
        "humidity" => p.humidity = num,
        "mist" => p.mist = num,
        "roll" => p.roll_deg = num,
        "windSpeed" => p.wind_kmh = num,
        "windDirection" => p.wind_dir_deg = num,
        "rule" => settings.rule = RayRule::from_name(name),
        "view" => settings.mode = ViewMode::from_name(name),
        "scene" => settings.scene = Some(name.to_string()),
        "transparent" => settings.transparent = Some(flag),
        "aperture" => settings.aperture = Some(num),
        "focus" => settings.focus = Some(num),
        other => unreachable!("{other} is in the table but not set here"),
    }
    Ok(())
}

/// What a pane holds besides the simulation's parameters, as `values` reads it.
#[derive(Clone, Debug, PartialEq)]
pub struct PaneState<'a> {
    pub preset: Preset,
    pub rule: RayRule,
    pub mode: ViewMode,
    pub scene: &'a str,
    pub transparent: bool,
    pub aperture: f32,
    pub focus: f32,
}

/// Applies `pairs` in their order to `p` (a copy the caller validates and
/// commits): the pane's own settings they hold, or the first refusal.
pub fn apply_all(pairs: &[(String, Value)], p: &mut Params) -> Result<PaneSettings, ParamError> {
    let mut settings = PaneSettings::default();
    for (key, v) in pairs {
        apply(key, v, p, &mut settings)?;
    }
    Ok(settings)
}

/// Every parameter `apply` takes, under the page's names, in the table's
/// order: what `params()` returns, and `setParams` takes back unchanged.
pub fn values(p: &Params, pane: &PaneState) -> Vec<(&'static str, Value)> {
    let n = |v: f32| Value::Number(v as f64);
    let t = |s: &str| Value::Text(s.to_string());
    TABLE
        .iter()
        .filter(|s| s.scope == Scope::Params)
        .map(|s| {
            let v = match s.name {
                "preset" => t(pane.preset.name()),
                "angle" => n(p.angle_deg),
                "rainRate" => n(p.rain_rate),
                "pitch" => n(p.pitch_cm),
                "mcs" => n(p.static_critical_mass),
                "mcd" => n(p.dynamic_critical_mass),
                "w1" => Value::List(p.w1.iter().map(|&w| n(w)).collect()),
                "mMin" => n(p.m_min),
                "mMax" => n(p.m_max),
                "w2" => n(p.w2),
                "ad" => n(p.accel_dry),
                "adPrime" => n(p.decel_dry),
                "aw" => n(p.accel_wet),
                "theta" => n(p.contact_angle_deg),
                "thetaA" => n(p.advancing_angle_deg),
                "thetaR" => n(p.receding_angle_deg),
                "affinityMean" => n(p.affinity_mean),
                "affinityContrast" => n(p.affinity_contrast),
                "affinityScale" => n(p.affinity_scale_cm),
                "rainMassMin" => n(p.rain_mass_min),
                "rainMassMax" => n(p.rain_mass_max),
                "join" => Value::Bool(p.join_on_landing),
                "coalesce" => Value::Bool(p.coalesce),
                "evaporation" => n(p.evaporation_rate),
                "wiper" => t(p.wiper.name()),
                "wiperBlades" => Value::Number(p.wiper_blades as f64),
                "wiperLength" => n(p.wiper_length_cm),
                "wiperBlade" => n(p.wiper_blade_cm),
                "wiperSweep" => n(p.wiper_sweep_deg),
                "wiperPivot" => n(p.wiper_pivot_cm),
                "wiperFilm" => n(p.wiper_film_g),
                "humidity" => n(p.humidity),
                "mist" => n(p.mist),
                "roll" => n(p.roll_deg),
                "windSpeed" => n(p.wind_kmh),
                "windDirection" => n(p.wind_dir_deg),
                "rule" => t(pane.rule.name()),
                "view" => t(pane.mode.name()),
                "scene" => t(pane.scene),
                "transparent" => Value::Bool(pane.transparent),
                "aperture" => n(pane.aperture),
                "focus" => n(pane.focus),
                other => unreachable!("{other} is in the table but not read here"),
            };
            (s.name, v)
        })
        .collect()
}
