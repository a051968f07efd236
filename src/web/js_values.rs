//! JavaScript values to and from the pane's (`pane::param_values::Value`):
//! numbers, booleans, strings, arrays, plain objects and null, each checked
//! by the pane where it is used.

use wasm_bindgen::prelude::*;

use crate::pane::param_values::Value;

pub(crate) fn value_of(v: &JsValue) -> Value {
    if let Some(x) = v.as_f64() {
        Value::Number(x)
    } else if let Some(b) = v.as_bool() {
        Value::Bool(b)
    } else if let Some(s) = v.as_string() {
        Value::Text(s)
    } else if v.is_null() {
        Value::Null
    } else if js_sys::Array::is_array(v) {
        Value::List(js_sys::Array::from(v).iter().map(|x| value_of(&x)).collect())
    } else if v.is_object() && !v.is_function() {
        Value::Map(entries(v))
    } else {
        Value::Other(v.js_typeof().as_string().unwrap_or_else(|| "?".into()))
    }
}

/// A plain object's keys and values, in its order.
fn entries(obj: &JsValue) -> Vec<(String, Value)> {
    let keys = js_sys::Object::keys(obj.unchecked_ref::<js_sys::Object>());
    keys.iter()
        .map(|key| {
            let key = key.as_string().unwrap_or_default();
            let v = js_sys::Reflect::get(obj, &key.as_str().into()).unwrap_or(JsValue::UNDEFINED);
            (key, value_of(&v))
        })
        .collect()
}

pub(crate) fn js_of(v: &Value) -> JsValue {
    match v {
        Value::Number(x) => (*x).into(),
        Value::Bool(b) => (*b).into(),
        Value::Text(s) => s.into(),
        Value::List(items) => items.iter().map(js_of).collect::<js_sys::Array>().into(),
        Value::Map(pairs) => pairs_to_js(pairs.iter().map(|(k, v)| (k.as_str(), v))).into(),
        Value::Null => JsValue::NULL,
        Value::Other(_) => JsValue::UNDEFINED,
    }
}

/// The keys of `obj` and their values, in its order (`what` names the
/// object in the error when it is not one).
pub(crate) fn js_pairs(obj: &JsValue, what: &str) -> Result<Vec<(String, Value)>, JsError> {
    if !obj.is_object() || js_sys::Array::is_array(obj) {
        return Err(JsError::new(&format!(
            "{what} expects an object such as {{ angle: 35 }}"
        )));
    }
    Ok(entries(obj))
}

/// `pairs` as a plain object.
pub(crate) fn pairs_to_js<'a>(pairs: impl IntoIterator<Item = (&'a str, &'a Value)>) -> js_sys::Object {
    let o = js_sys::Object::new();
    for (k, v) in pairs {
        super::set(&o, k, &js_of(v));
    }
    o
}

/// Every parameter under `setParams`'s names (what it takes back unchanged).
pub(crate) fn params_to_js(values: &[(&'static str, Value)]) -> js_sys::Object {
    pairs_to_js(values.iter().map(|(k, v)| (*k, v)))
}
