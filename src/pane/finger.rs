//! A hand on the glass: where a finger dragged over the canvas wipes the
//! fog inside the pane (`sim::film`), in the pane's centimetres.

use crate::optics::{pane_point, View};
use crate::sim::Simulation;

/// Half a finger's width, cm: a finger wipes a trail about 1.5 cm wide.
pub const FINGER_RADIUS_CM: f32 = 0.75;
/// The widest and narrowest trail half-widths a pixel radius gives, cm.
const MAX_RADIUS_CM: f32 = 50.0;
const MIN_RADIUS_CM: f32 = 0.05;

/// A stroke on the pane: from (a0, b0) to (a, b), `radius_cm` each side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke {
    pub from: (f32, f32),
    pub to: (f32, f32),
    pub radius_cm: f32,
}

/// The stroke of a finger at canvas pixel `at` of a `size` canvas, from
/// pixel `from` (a drag's last point, if any), `radius_px` wide each side
/// (a finger's width when None); None when `at` does not see the pane.
pub fn stroke(
    sim: &Simulation,
    view: &View,
    size: (u32, u32),
    at: (f32, f32),
    radius_px: Option<f32>,
    from: Option<(f32, f32)>,
) -> Option<Stroke> {
    let point = |x: f32, y: f32| pane_point(sim, view, x, y, size.0, size.1);
    let to = point(at.0, at.1)?;
    let radius_cm = match radius_px {
        // The pane's centimetres a pixel's width spans there (either side).
        Some(r) => {
            let (a2, b2) = point(at.0 + r, at.1).or_else(|| point(at.0 - r, at.1)).unwrap_or(to);
            (a2 - to.0).hypot(b2 - to.1).max(MIN_RADIUS_CM)
        }
        None => FINGER_RADIUS_CM,
    };
    let from = from.and_then(|(x, y)| point(x, y)).unwrap_or(to);
    Some(Stroke {
        from,
        to,
        radius_cm: radius_cm.min(MAX_RADIUS_CM),
    })
}
