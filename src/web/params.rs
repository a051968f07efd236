//! Parameters from JavaScript objects, checked one by one: a value of the
//! wrong type, not finite, or an unknown name is refused with an Error that
//! names it, before anything changes.

use wasm_bindgen::prelude::*;

use crate::optics::{lens, RayRule};
use crate::render::ViewMode;
use crate::sim::{Params, WiperMode, MAX_TURN_DEG, MAX_WIND_KMH};

/// What `setParams` carries besides the simulation's parameters.
#[derive(Default)]
pub(crate) struct Extra {
    pub rule: Option<RayRule>,
    pub mode: Option<ViewMode>,
    pub scene: Option<String>,
    pub transparent: Option<bool>,
    /// The lens (`optics::lens`): aperture and focus, cm.
    pub aperture: Option<f32>,
    pub focus: Option<f32>,
}

fn number(key: &str, v: &JsValue) -> Result<f32, JsError> {
    let x = v
        .as_f64()
        .ok_or_else(|| JsError::new(&format!("{key} must be a number, not {}", describe(v))))?;
    if !x.is_finite() {
        return Err(JsError::new(&format!(
            "{key} = {x} is invalid: expected a finite number"
        )));
    }
    Ok(x as f32)
}

/// A number within `lo..=hi`, refused under its JavaScript name.
fn ranged(key: &str, v: &JsValue, lo: f32, hi: f32, expected: &str) -> Result<f32, JsError> {
    let x = number(key, v)?;
    if (lo..=hi).contains(&x) {
        Ok(x)
    } else {
        Err(JsError::new(&format!("{key} = {x} is invalid: expected {expected}")))
    }
}

fn boolean(key: &str, v: &JsValue) -> Result<bool, JsError> {
    v.as_bool()
        .ok_or_else(|| JsError::new(&format!("{key} must be true or false, not {}", describe(v))))
}

fn string(key: &str, v: &JsValue) -> Result<String, JsError> {
    v.as_string()
        .ok_or_else(|| JsError::new(&format!("{key} must be a string, not {}", describe(v))))
}

fn describe(v: &JsValue) -> String {
    v.js_typeof().as_string().unwrap_or_else(|| "?".into())
}

/// Applies the keys of `obj` to a copy the caller validates and commits.
pub(crate) fn apply_js_params(obj: &JsValue, p: &mut Params) -> Result<Extra, JsError> {
    if !obj.is_object() {
        return Err(JsError::new("setParams expects an object such as { angle: 35 }"));
    }
    let mut extra = Extra::default();
    let keys = js_sys::Object::keys(obj.unchecked_ref::<js_sys::Object>());
    for key in keys.iter() {
        let key = key.as_string().unwrap_or_default();
        let v = js_sys::Reflect::get(obj, &key.as_str().into()).unwrap_or(JsValue::UNDEFINED);
        let k = key.as_str();
        match k {
            "angle" => p.angle_deg = number(k, &v)?,
            "rainRate" => p.rain_rate = number(k, &v)?,
            "pitch" => p.pitch_cm = number(k, &v)?,
            "mcs" => p.static_critical_mass = number(k, &v)?,
            "mcd" => p.dynamic_critical_mass = number(k, &v)?,
            "w1" => {
                let arr: js_sys::Array = v
                    .dyn_into()
                    .map_err(|_| JsError::new("w1 must be an array of three numbers"))?;
                if arr.length() != 3 {
                    return Err(JsError::new("w1 must be an array of three numbers [k=-1, k=0, k=+1]"));
                }
                for n in 0..3 {
                    p.w1[n] = number("w1[]", &arr.get(n as u32))?;
                }
            }
            "mMin" => p.m_min = number(k, &v)?,
            "mMax" => p.m_max = number(k, &v)?,
            "w2" => p.w2 = number(k, &v)?,
            "ad" => p.accel_dry = number(k, &v)?,
            "adPrime" => p.decel_dry = number(k, &v)?,
            "aw" => p.accel_wet = number(k, &v)?,
            "theta" => p.contact_angle_deg = number(k, &v)?,
            "thetaA" => p.advancing_angle_deg = number(k, &v)?,
            "thetaR" => p.receding_angle_deg = number(k, &v)?,
            "affinityMean" => p.affinity_mean = number(k, &v)?,
            "affinityContrast" => p.affinity_contrast = number(k, &v)?,
            "affinityScale" => p.affinity_scale_cm = number(k, &v)?,
            "rainMassMin" => p.rain_mass_min = number(k, &v)?,
            "rainMassMax" => p.rain_mass_max = number(k, &v)?,
            "join" => p.join_on_landing = boolean(k, &v)?,
            "coalesce" => p.coalesce = boolean(k, &v)?,
            "evaporation" => p.evaporation_rate = number(k, &v)?,
            "wiper" => {
                let name = string(k, &v)?;
                p.wiper = WiperMode::from_name(&name).ok_or_else(|| {
                    JsError::new(&format!(
                        "wiper {name:?}: expected \"off\", \"intermittent\", \"low\" or \"high\""
                    ))
                })?
            }
            "wiperBlades" => {
                let n = number(k, &v)?;
                if n != 1.0 && n != 2.0 {
                    return Err(JsError::new(&format!("wiperBlades = {n} is invalid: expected 1 or 2")));
                }
                p.wiper_blades = n as u8;
            }
            "wiperLength" => p.wiper_length_cm = number(k, &v)?,
            "wiperBlade" => p.wiper_blade_cm = number(k, &v)?,
            "wiperSweep" => p.wiper_sweep_deg = number(k, &v)?,
            "wiperPivot" => p.wiper_pivot_cm = number(k, &v)?,
            "wiperFilm" => p.wiper_film_g = number(k, &v)?,
            "rule" => {
                extra.rule = Some(match string(k, &v)?.as_str() {
                    "paper" => RayRule::OneDirection,
                    "blend" => RayRule::FresnelBlend,
                    other => {
                        return Err(JsError::new(&format!(
                            "rule {other:?}: expected \"paper\" or \"blend\""
                        )))
                    }
                })
            }
            "view" => {
                extra.mode = Some(match string(k, &v)?.as_str() {
                    "rendered" => ViewMode::Rendered,
                    "mass" => ViewMode::Mass,
                    "affinity" => ViewMode::Affinity,
                    other => {
                        return Err(JsError::new(&format!(
                            "view {other:?}: expected rendered, mass or affinity"
                        )))
                    }
                })
            }
            "scene" => extra.scene = Some(string(k, &v)?),
            "transparent" => extra.transparent = Some(boolean(k, &v)?),
            "roll" => {
                p.roll_deg = ranged(
                    k,
                    &v,
                    -MAX_TURN_DEG,
                    MAX_TURN_DEG,
                    "degrees in -3600..=3600 (0 = gravity down the pane)",
                )?
            }
            "windSpeed" => p.wind_kmh = ranged(k, &v, 0.0, MAX_WIND_KMH, "km/h in 0..=500")?,
            "windDirection" => {
                p.wind_dir_deg = ranged(
                    k,
                    &v,
                    -MAX_TURN_DEG,
                    MAX_TURN_DEG,
                    "degrees in -3600..=3600 (180 = up the pane)",
                )?
            }
            "humidity" => p.humidity = number(k, &v)?,
            "mist" => p.mist = number(k, &v)?,
            "aperture" => {
                let a = number(k, &v)?;
                if !(0.0..=lens::MAX_APERTURE_CM).contains(&a) {
                    return Err(JsError::new(&format!(
                        "aperture = {a} is invalid: expected cm in 0..={} (0 = the paper's pinhole)",
                        lens::MAX_APERTURE_CM
                    )));
                }
                extra.aperture = Some(a);
            }
            "focus" => {
                let f = number(k, &v)?;
                if !(lens::MIN_FOCUS_CM..=lens::MAX_FOCUS_CM).contains(&f) {
                    return Err(JsError::new(&format!(
                        "focus = {f} is invalid: expected cm from the eye in {}..={}",
                        lens::MIN_FOCUS_CM,
                        lens::MAX_FOCUS_CM
                    )));
                }
                extra.focus = Some(f);
            }
            other => return Err(JsError::new(&format!("unknown parameter {other:?}"))),
        }
    }
    Ok(extra)
}

/// The parameters under `setParams`'s names.
pub(crate) fn params_to_js(p: &Params) -> js_sys::Object {
    let o = js_sys::Object::new();
    let n = |k: &str, v: f32| super::set(&o, k, &(v as f64).into());
    n("angle", p.angle_deg);
    n("rainRate", p.rain_rate);
    n("pitch", p.pitch_cm);
    n("mcs", p.static_critical_mass);
    n("mcd", p.dynamic_critical_mass);
    n("mMin", p.m_min);
    n("mMax", p.m_max);
    n("w2", p.w2);
    n("ad", p.accel_dry);
    n("adPrime", p.decel_dry);
    n("aw", p.accel_wet);
    n("theta", p.contact_angle_deg);
    n("thetaA", p.advancing_angle_deg);
    n("thetaR", p.receding_angle_deg);
    n("affinityMean", p.affinity_mean);
    n("affinityContrast", p.affinity_contrast);
    n("affinityScale", p.affinity_scale_cm);
    n("rainMassMin", p.rain_mass_min);
    n("rainMassMax", p.rain_mass_max);
    n("evaporation", p.evaporation_rate);
    super::set(&o, "wiper", &p.wiper.name().into());
    n("wiperBlades", p.wiper_blades as f32);
    n("wiperLength", p.wiper_length_cm);
    n("wiperBlade", p.wiper_blade_cm);
    n("wiperSweep", p.wiper_sweep_deg);
    n("wiperPivot", p.wiper_pivot_cm);
    n("wiperFilm", p.wiper_film_g);
    n("humidity", p.humidity);
    n("mist", p.mist);
    n("roll", p.roll_deg);
    n("windSpeed", p.wind_kmh);
    n("windDirection", p.wind_dir_deg);
    let w1 = js_sys::Array::of3(
        &(p.w1[0] as f64).into(),
        &(p.w1[1] as f64).into(),
        &(p.w1[2] as f64).into(),
    );
    super::set(&o, "w1", &w1.into());
    super::set(&o, "join", &p.join_on_landing.into());
    super::set(&o, "coalesce", &p.coalesce.into());
    o
}
