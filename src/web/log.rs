//! A run's log to and from the page's plain object (`pane::log_doc` gives
//! its shape and checks it).

use wasm_bindgen::prelude::*;

use super::js_values::{js_of, value_of};
use crate::pane::log_doc;
use crate::pane::run_log::RunLog;

/// The log as the page's object.
pub fn to_js(log: &RunLog) -> JsValue {
    js_of(&log_doc::to_value(log))
}

/// The log the page gave, its shape checked.
pub fn from_js(o: &JsValue) -> Result<RunLog, JsError> {
    log_doc::from_value(&value_of(o)).map_err(|e| JsError::new(&e.0))
}
