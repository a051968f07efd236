//! A run's log (`pane::run_log`) as a plain document, the shape the page
//! keeps as JSON:
//!
//! ```text
//! { format: "rainpane-log", version, model, preset, seed, params: {…},
//!   actions: [["steps", dt, n], ["params", {…}], ["droplet", i, j, grams],
//!             ["wipe", x0, y0, x1, y1, radiusCm], ["scatter", n, min, max],
//!             ["weathered"], ["no-weathering"], ["pause"], ["play"]] }
//! ```
//!
//! What comes back is checked for its shape here (each refusal names the
//! field) and for its values by `pane::replay`.

use super::checks::whole_seed;
use super::param_values::Value;
use super::run_log::{Action, LogError, RunLog, LOG_VERSION, MAX_ACTIONS, MODEL_VERSION};
use crate::sim::Preset;

pub const FORMAT: &str = "rainpane-log";

fn refuse<T>(why: impl std::fmt::Display) -> Result<T, LogError> {
    Err(LogError(format!("replay: {why}")))
}

fn map(pairs: &[(String, Value)]) -> Value {
    Value::Map(pairs.to_vec())
}

/// The log as the page's document.
pub fn to_value(log: &RunLog) -> Value {
    let n = Value::Number;
    let actions = log
        .actions
        .iter()
        .map(|a| {
            let mut row = vec![Value::Text(a.name().into())];
            match a {
                Action::Steps { dt, n: count } => row.extend([n(*dt), n(f64::from(*count))]),
                Action::Params(pairs) => row.push(map(pairs)),
                Action::Droplet { i, j, mass } => row.extend([n(f64::from(*i)), n(f64::from(*j)), n(*mass)]),
                Action::Wipe { from, to, radius_cm } => row.extend([from[0], from[1], to[0], to[1], *radius_cm].map(n)),
                Action::Scatter { count, min, max } => row.extend([n(f64::from(*count)), n(*min), n(*max)]),
                Action::Weathered | Action::NoWeathering | Action::Pause | Action::Play => {}
            }
            Value::List(row)
        })
        .collect();
    let field = |k: &str, v: Value| (k.to_string(), v);
    Value::Map(vec![
        field("format", Value::Text(FORMAT.into())),
        field("version", n(f64::from(LOG_VERSION))),
        field("model", n(f64::from(MODEL_VERSION))),
        field("preset", Value::Text(log.preset.name().into())),
        field("seed", n(log.seed as f64)),
        field("params", map(&log.params)),
        field("actions", Value::List(actions)),
    ])
}

/// A whole number in `0..=max`.
fn whole(v: f64, max: f64) -> Option<u32> {
    (v.is_finite() && v.fract() == 0.0 && (0.0..=max).contains(&v)).then_some(v as u32)
}

/// The log the page gave, its shape checked.
pub fn from_value(o: &Value) -> Result<RunLog, LogError> {
    if !matches!(o, Value::Map(_)) {
        return refuse("expected the object pane.actions() returned");
    }
    let get = |k: &str| o.get(k).unwrap_or(&Value::Null);
    let format = get("format").as_str();
    if format != Some(FORMAT) {
        return refuse(format!(
            "not a rainpane log (format {:?}, expected {FORMAT:?})",
            format.unwrap_or_default()
        ));
    }
    let shown = |v: Option<f64>| v.map_or("?".into(), |v| v.to_string());
    let version = get("version").as_f64();
    if version != Some(f64::from(LOG_VERSION)) {
        return refuse(format!(
            "a log of version {}: this build reads version {LOG_VERSION}",
            shown(version)
        ));
    }
    let model = get("model").as_f64();
    if model != Some(f64::from(MODEL_VERSION)) {
        return refuse(format!(
            "a log of model {}: this build's simulation is model {MODEL_VERSION}, and would not make the same water",
            shown(model)
        ));
    }
    let name = get("preset").as_str().unwrap_or_default();
    let Some(preset) = Preset::from_name(name) else {
        return refuse(format!("unknown preset {name:?}"));
    };
    let seed = get("seed").as_f64().unwrap_or(f64::NAN);
    if whole_seed(seed).is_none() {
        return refuse(format!("seed = {seed}: expected a whole number >= 0"));
    }
    let Value::Map(params) = get("params") else {
        return refuse("params: expected an object");
    };
    let Value::List(list) = get("actions") else {
        return refuse("actions: expected an array");
    };
    if list.len() > MAX_ACTIONS {
        return refuse(format!(
            "the log is too long: {} actions (at most {MAX_ACTIONS})",
            list.len()
        ));
    }
    let actions = list
        .iter()
        .enumerate()
        .map(|(k, row)| action(k, row))
        .collect::<Result<_, _>>()?;
    Ok(RunLog {
        preset,
        seed: seed as u64,
        params: params.clone(),
        actions,
        overflowed: false,
    })
}

fn action(k: usize, row: &Value) -> Result<Action, LogError> {
    let shape = |what: &str| LogError(format!("replay: actions[{k}]: expected {what}"));
    let Value::List(row) = row else {
        return Err(shape("an array such as [\"steps\", 0.0167, 1]"));
    };
    let name = row.first().and_then(Value::as_str).unwrap_or_default();
    let n = row.len().saturating_sub(1);
    let nums = |want: usize, form: &str| -> Result<Vec<f64>, LogError> {
        let xs: Vec<f64> = row.iter().skip(1).take(want).filter_map(Value::as_f64).collect();
        if n != want || xs.len() != want {
            return Err(shape(form));
        }
        Ok(xs)
    };
    let index = |v| whole(v, f64::from(u32::MAX));
    Ok(match name {
        "steps" => {
            let x = nums(2, "[\"steps\", dt, n]")?;
            let n = index(x[1]).ok_or_else(|| shape("a whole number of steps"))?;
            Action::Steps { dt: x[0], n }
        }
        "params" => match row.get(1) {
            Some(Value::Map(pairs)) if n == 1 => Action::Params(pairs.clone()),
            _ => return Err(shape("[\"params\", { …keys }]")),
        },
        "droplet" => {
            let x = nums(3, "[\"droplet\", i, j, grams]")?;
            let at = |v| index(v).ok_or_else(|| shape("whole lattice indices i and j"));
            Action::Droplet {
                i: at(x[0])?,
                j: at(x[1])?,
                mass: x[2],
            }
        }
        "wipe" => {
            let x = nums(5, "[\"wipe\", x0, y0, x1, y1, radiusCm]")?;
            Action::Wipe {
                from: [x[0], x[1]],
                to: [x[2], x[3]],
                radius_cm: x[4],
            }
        }
        "scatter" => {
            let x = nums(3, "[\"scatter\", count, min, max]")?;
            let count = whole(x[0], 1.0e6).ok_or_else(|| shape("a whole count of droplets, at most 1e6"))?;
            Action::Scatter {
                count,
                min: x[1],
                max: x[2],
            }
        }
        "weathered" | "no-weathering" | "pause" | "play" if n != 0 => return Err(shape(&format!("[{name:?}]"))),
        "weathered" => Action::Weathered,
        "no-weathering" => Action::NoWeathering,
        "pause" => Action::Pause,
        "play" => Action::Play,
        _ => {
            let shown = match row.first() {
                Some(Value::Text(t)) => format!("{t:?}"),
                _ => "no name".into(),
            };
            return refuse(format!(
                "actions[{k}]: unknown action {shown} (expected steps, params, droplet, wipe, scatter, weathered, no-weathering, pause or play)"
            ));
        }
    })
}
