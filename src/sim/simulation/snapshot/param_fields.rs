//! Every parameter in the snapshot, as one list: its name (for the errors),
//! the format version that added it, and where it lives. Writing and reading
//! walk the same list, so the two cannot disagree.

use super::codec::{bad, Reader, Writer};
use crate::sim::{Curve, CurveAxis, Params, Retention, SimError, WiperMode};

/// Where one parameter lives, by its type in the bytes.
enum Field<'a> {
    F32(&'a mut f32),
    Bool(&'a mut bool),
    U8(&'a mut u8),
    Wiper(&'a mut WiperMode),
    Retention(&'a mut Retention),
    Curve(&'a mut Curve),
    Axis(&'a mut CurveAxis),
}

/// The parameters in the snapshot's order, each with the version that
/// added it.
fn fields(p: &mut Params) -> Vec<(&'static str, u32, Field<'_>)> {
    // Every field by name: a new field fails to compile here until the
    // format (and SNAPSHOT_VERSION) takes it.
    let Params {
        angle_deg,
        pitch_cm,
        static_critical_mass,
        dynamic_critical_mass,
        w1,
        m_min,
        m_max,
        w2,
        accel_dry,
        decel_dry,
        accel_wet,
        contact_angle_deg,
        advancing_angle_deg,
        receding_angle_deg,
        retention,
        affinity_mean,
        affinity_contrast,
        affinity_scale_cm,
        rain_rate,
        rain_mass_min,
        rain_mass_max,
        join_on_landing,
        coalesce,
        evaporation_rate,
        wiper,
        wiper_blades,
        wiper_length_cm,
        wiper_blade_cm,
        wiper_sweep_deg,
        wiper_pivot_cm,
        wiper_film_g,
        humidity,
        mist,
        roll_deg,
        wind_kmh,
        wind_dir_deg,
        curve,
        curve_radius_cm,
        curve_axis,
        crown_radius_cm,
    } = p;
    let [w1_left, w1_ahead, w1_right] = w1;
    use Field::{Bool, Wiper, F32, U8};
    let grip = Field::Retention(retention);
    vec![
        ("angle", 1, F32(angle_deg)),
        ("pitch", 1, F32(pitch_cm)),
        ("m_c^s", 1, F32(static_critical_mass)),
        ("m_c^d", 1, F32(dynamic_critical_mass)),
        ("w1", 1, F32(w1_left)),
        ("w1", 1, F32(w1_ahead)),
        ("w1", 1, F32(w1_right)),
        ("m_min", 1, F32(m_min)),
        ("m_max", 1, F32(m_max)),
        ("w2", 1, F32(w2)),
        ("a_d", 1, F32(accel_dry)),
        ("a'_d", 1, F32(decel_dry)),
        ("a_w", 1, F32(accel_wet)),
        ("θ", 1, F32(contact_angle_deg)),
        ("θ_A", 1, F32(advancing_angle_deg)),
        ("θ_R", 1, F32(receding_angle_deg)),
        ("affinity mean", 1, F32(affinity_mean)),
        ("affinity contrast", 1, F32(affinity_contrast)),
        ("affinity scale", 1, F32(affinity_scale_cm)),
        ("rain rate", 1, F32(rain_rate)),
        ("rain mass min", 1, F32(rain_mass_min)),
        ("rain mass max", 1, F32(rain_mass_max)),
        ("evaporation", 1, F32(evaporation_rate)),
        ("join_on_landing", 1, Bool(join_on_landing)),
        ("coalesce", 1, Bool(coalesce)),
        ("wiper mode", 1, Wiper(wiper)),
        ("wiper blades", 1, U8(wiper_blades)),
        ("wiper length", 1, F32(wiper_length_cm)),
        ("wiper blade", 1, F32(wiper_blade_cm)),
        ("wiper sweep", 1, F32(wiper_sweep_deg)),
        ("wiper pivot", 1, F32(wiper_pivot_cm)),
        ("wiper film", 1, F32(wiper_film_g)),
        ("humidity", 2, F32(humidity)),
        ("mist", 2, F32(mist)),
        ("roll", 3, F32(roll_deg)),
        ("wind speed", 3, F32(wind_kmh)),
        ("wind direction", 3, F32(wind_dir_deg)),
        ("retention", 4, grip),
        ("curve", 5, Field::Curve(curve)),
        ("curve radius", 5, F32(curve_radius_cm)),
        ("curve axis", 5, Field::Axis(curve_axis)),
        ("crown radius", 5, F32(crown_radius_cm)),
    ]
}

pub(super) fn write_params(w: &mut Writer, p: &Params) {
    let mut p = p.clone();
    for (_, _, field) in fields(&mut p) {
        match field {
            Field::F32(v) => w.f32(*v),
            Field::Bool(v) => w.u8(*v as u8),
            Field::U8(v) => w.u8(*v),
            Field::Wiper(v) => w.u8(v.code()),
            Field::Retention(v) => w.u8(v.code()),
            Field::Curve(v) => w.u8(v.code()),
            Field::Axis(v) => w.u8(v.code()),
        }
    }
}

/// The parameters of a snapshot of `version`; those it predates keep
/// Table 1's values.
pub(super) fn read_params(r: &mut Reader, version: u32) -> Result<Params, SimError> {
    let mut p = Params::paper_table1();
    for (what, since, field) in fields(&mut p) {
        if since > version {
            continue;
        }
        match field {
            Field::F32(v) => *v = r.f32(what)?,
            Field::Bool(v) => *v = r.bool(what)?,
            Field::U8(v) => *v = r.u8(what)?,
            Field::Wiper(v) => {
                let mode = r.u8(what)?;
                *v = WiperMode::from_code(mode).ok_or_else(|| bad(format!("wiper mode {mode}")))?;
            }
            Field::Retention(v) => {
                let code = r.u8(what)?;
                *v = Retention::from_code(code).ok_or_else(|| bad(format!("retention {code}")))?;
            }
            Field::Curve(v) => {
                let code = r.u8(what)?;
                *v = Curve::from_code(code).ok_or_else(|| bad(format!("curve {code}")))?;
            }
            Field::Axis(v) => {
                let code = r.u8(what)?;
                *v = CurveAxis::from_code(code).ok_or_else(|| bad(format!("curve axis {code}")))?;
            }
        }
    }
    Ok(p)
}
