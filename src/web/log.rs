//! A run's log (`pane::run_log`) to and from a plain JavaScript object:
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

use wasm_bindgen::prelude::*;

use super::js_values::{js_pairs, pairs_to_js, value_of};
use crate::pane::param_values::Value;
use crate::pane::run_log::{Action, RunLog, LOG_VERSION, MAX_ACTIONS, MODEL_VERSION};
use crate::sim::Preset;

pub const FORMAT: &str = "rainpane-log";

fn refuse<T>(why: String) -> Result<T, JsError> {
    Err(JsError::new(&format!("replay: {why}")))
}

fn num(x: f64) -> JsValue {
    x.into()
}

/// The log as the page's object.
pub fn to_js(log: &RunLog) -> js_sys::Object {
    let o = js_sys::Object::new();
    let put = |k: &str, v: JsValue| super::set(&o, k, &v);
    put("format", FORMAT.into());
    put("version", LOG_VERSION.into());
    put("model", MODEL_VERSION.into());
    put("preset", log.preset.name().into());
    put("seed", (log.seed as f64).into());
    put(
        "params",
        pairs_to_js(log.params.iter().map(|(k, v)| (k.as_str(), v))).into(),
    );
    let actions: js_sys::Array = log
        .actions
        .iter()
        .map(|a| {
            let mut row: Vec<JsValue> = vec![a.name().into()];
            match a {
                Action::Steps { dt, n } => row.extend([num(*dt), num(f64::from(*n))]),
                Action::Params(pairs) => row.push(pairs_to_js(pairs.iter().map(|(k, v)| (k.as_str(), v))).into()),
                Action::Droplet { i, j, mass } => row.extend([num(f64::from(*i)), num(f64::from(*j)), num(*mass)]),
                Action::Wipe { from, to, radius_cm } => {
                    row.extend([from[0], from[1], to[0], to[1], *radius_cm].map(num))
                }
                Action::Scatter { count, min, max } => row.extend([num(f64::from(*count)), num(*min), num(*max)]),
                Action::Weathered | Action::NoWeathering | Action::Pause | Action::Play => {}
            }
            row.into_iter().collect::<js_sys::Array>()
        })
        .collect();
    put("actions", actions.into());
    o
}

fn get(o: &JsValue, k: &str) -> JsValue {
    js_sys::Reflect::get(o, &k.into()).unwrap_or(JsValue::UNDEFINED)
}

/// A whole number in `0..=max`.
fn whole(v: f64, max: f64) -> Option<u32> {
    (v.is_finite() && v.fract() == 0.0 && (0.0..=max).contains(&v)).then_some(v as u32)
}

/// The log the page gave, its shape checked.
pub fn from_js(o: &JsValue) -> Result<RunLog, JsError> {
    if !o.is_object() || js_sys::Array::is_array(o) {
        return refuse("expected the object pane.actions() returned".into());
    }
    let format = get(o, "format").as_string();
    if format.as_deref() != Some(FORMAT) {
        return refuse(format!(
            "not a rainpane log (format {:?}, expected {FORMAT:?})",
            format.unwrap_or_default()
        ));
    }
    let version = get(o, "version").as_f64();
    if version != Some(f64::from(LOG_VERSION)) {
        return refuse(format!(
            "a log of version {}: this build reads version {LOG_VERSION}",
            version.map_or("?".into(), |v| v.to_string())
        ));
    }
    let model = get(o, "model").as_f64();
    if model != Some(f64::from(MODEL_VERSION)) {
        return refuse(format!(
            "a log of model {}: this build's simulation is model {MODEL_VERSION}, and would not make the same water",
            model.map_or("?".into(), |v| v.to_string())
        ));
    }
    let name = get(o, "preset").as_string().unwrap_or_default();
    let preset = Preset::from_name(&name).ok_or_else(|| JsError::new(&format!("replay: unknown preset {name:?}")))?;
    let seed_v = get(o, "seed").as_f64().unwrap_or(f64::NAN);
    let seed = super::seed_of(seed_v)
        .map_err(|_| JsError::new(&format!("replay: seed = {seed_v}: expected a whole number >= 0")))?;
    let params = js_pairs(&get(o, "params"), "replay: params")
        .map_err(|_| JsError::new("replay: params: expected an object"))?;
    let list = get(o, "actions");
    if !js_sys::Array::is_array(&list) {
        return refuse("actions: expected an array".into());
    }
    let list = js_sys::Array::from(&list);
    if list.length() as usize > MAX_ACTIONS {
        return refuse(format!(
            "the log is too long: {} actions (at most {MAX_ACTIONS})",
            list.length()
        ));
    }
    let mut actions = Vec::with_capacity(list.length() as usize);
    for (k, row) in list.iter().enumerate() {
        actions.push(action(k, &row)?);
    }
    Ok(RunLog {
        preset,
        seed,
        params,
        actions,
        overflowed: false,
    })
}

fn action(k: usize, row: &JsValue) -> Result<Action, JsError> {
    let shape = |what: &str| JsError::new(&format!("replay: actions[{k}]: expected {what}"));
    if !js_sys::Array::is_array(row) {
        return Err(shape("an array such as [\"steps\", 0.0167, 1]"));
    }
    let row = js_sys::Array::from(row);
    let name = row.get(0).as_string().unwrap_or_default();
    let n = (row.length() as usize).saturating_sub(1);
    let nums = |want: usize, form: &str| -> Result<Vec<f64>, JsError> {
        let xs: Vec<f64> = (1..=want).filter_map(|i| row.get(i as u32).as_f64()).collect();
        if n != want || xs.len() != want {
            return Err(shape(form));
        }
        Ok(xs)
    };
    Ok(match name.as_str() {
        "steps" => {
            let x = nums(2, "[\"steps\", dt, n]")?;
            let n = whole(x[1], f64::from(u32::MAX)).ok_or_else(|| shape("a whole number of steps"))?;
            Action::Steps { dt: x[0], n }
        }
        "params" => {
            if n != 1 {
                return Err(shape("[\"params\", { …keys }]"));
            }
            let pairs = js_pairs(&row.get(1), "params").map_err(|_| shape("[\"params\", { …keys }]"))?;
            Action::Params(pairs)
        }
        "droplet" => {
            let x = nums(3, "[\"droplet\", i, j, grams]")?;
            let at = |v| whole(v, f64::from(u32::MAX)).ok_or_else(|| shape("whole lattice indices i and j"));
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
            let v = value_of(&row.get(0));
            let shown = match v {
                Value::Text(t) => format!("{t:?}"),
                _ => "no name".into(),
            };
            return Err(JsError::new(&format!(
                "replay: actions[{k}]: unknown action {shown} (expected steps, params, droplet, wipe, scatter, weathered, no-weathering, pause or play)"
            )));
        }
    })
}
