//! The public parameters by the names the page uses (`setParams`,
//! `params()`), each checked against its entry in `param_table`: a value of
//! the wrong type, not finite, out of its range or an unknown name is
//! refused with an error that names it (and the type or range expected, or
//! the nearest known name), before anything changes. The page turns
//! JavaScript values into `Value`s and back; the checks live here so native
//! tests cover them.

use super::param_table::{spec, Kind, Place, Scope, Spec, TABLE};
use super::ViewMode;
use crate::optics::RayRule;
use crate::sim::coating::{Coating, CUSTOM};
use crate::sim::{Curve, CurveAxis, Params, Preset, Retention, WiperMode};

/// A value as the page gives it.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Number(f64),
    Bool(bool),
    Text(String),
    List(Vec<Value>),
    /// A plain object's keys and values, in its order.
    Map(Vec<(String, Value)>),
    Null,
    /// Anything else, by its JavaScript `typeof`.
    Other(String),
}

impl Value {
    /// The value at `key`, where this is a map that has it.
    pub fn get(&self, key: &str) -> Option<&Value> {
        match self {
            Value::Map(pairs) => pairs.iter().find(|(k, _)| k == key).map(|(_, v)| v),
            _ => None,
        }
    }

    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Number(x) => Some(*x),
            _ => None,
        }
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::Text(t) => Some(t),
            _ => None,
        }
    }
}

impl Value {
    /// Its JavaScript `typeof`, for the errors.
    fn type_name(&self) -> &str {
        match self {
            Value::Number(_) => "number",
            Value::Bool(_) => "boolean",
            Value::Text(_) => "string",
            Value::List(_) | Value::Map(_) | Value::Null => "object",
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
    pub antialias: Option<bool>,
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
    match spec.place {
        Place::Number(at) => *at(p) = num,
        Place::Flag(at) => *at(p) = flag,
        Place::W1 => p.w1 = triple,
        Place::Wiper => p.wiper = WiperMode::from_name(name).expect("a wiper mode of the table"),
        Place::Coating => {
            if let Some(c) = Coating::from_name(name) {
                c.apply(p);
            }
        }
        Place::Retention => p.retention = Retention::from_name(name).expect("a retention of the table"),
        Place::Curve => p.curve = Curve::from_name(name).expect("a curve of the table"),
        Place::CurveAxis => p.curve_axis = CurveAxis::from_name(name).expect("a curve axis of the table"),
        Place::WiperBlades => p.wiper_blades = whole as u8,
        Place::Preset => settings.preset = Preset::from_name(name),
        Place::Rule => settings.rule = RayRule::from_name(name),
        Place::View => settings.mode = ViewMode::from_name(name),
        Place::Scene => settings.scene = Some(name.to_string()),
        Place::Transparent => settings.transparent = Some(flag),
        Place::Antialias => settings.antialias = Some(flag),
        Place::Aperture => settings.aperture = Some(num),
        Place::Focus => settings.focus = Some(num),
        // The scope was checked above: the element's own are not set here.
        Place::Element(_) => return refuse(format!("unknown parameter {key:?}")),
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
    pub antialias: bool,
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
    // The places reach into a `Params` they may write; these only read.
    let mut q = p.clone();
    TABLE
        .iter()
        .filter(|s| s.scope == Scope::Params)
        .map(|s| {
            let v = match s.place {
                Place::Number(at) => n(*at(&mut q)),
                Place::Flag(at) => Value::Bool(*at(&mut q)),
                Place::W1 => Value::List(p.w1.iter().map(|&w| n(w)).collect()),
                Place::Wiper => t(p.wiper.name()),
                Place::Coating => t(Coating::of(p).map_or(CUSTOM, |c| c.name)),
                Place::Retention => t(p.retention.name()),
                Place::Curve => t(p.curve.name()),
                Place::CurveAxis => t(p.curve_axis.name()),
                Place::WiperBlades => Value::Number(p.wiper_blades as f64),
                Place::Preset => t(pane.preset.name()),
                Place::Rule => t(pane.rule.name()),
                Place::View => t(pane.mode.name()),
                Place::Scene => t(pane.scene),
                Place::Transparent => Value::Bool(pane.transparent),
                Place::Antialias => Value::Bool(pane.antialias),
                Place::Aperture => n(pane.aperture),
                Place::Focus => n(pane.focus),
                Place::Element(_) => Value::Other("the element's own".into()),
            };
            (s.name, v)
        })
        .collect()
}
