//! Snell's law and the Fresnel equations for unpolarised light (§3.2, Fig. 5).

use glam::Vec3;

/// Reflectance of unpolarised light at an interface from index `n1` into
/// `n2`, for an incidence cosine `cos_i` (0..=1): the mean of the s and p
/// reflectances. Returns 1 beyond the critical angle (total internal
/// reflection).
pub fn reflectance(cos_i: f32, n1: f32, n2: f32) -> f32 {
    let cos_i = cos_i.clamp(0.0, 1.0);
    let sin_t2 = (n1 / n2).powi(2) * (1.0 - cos_i * cos_i);
    if sin_t2 >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin_t2).sqrt();
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
    0.5 * (rs * rs + rp * rp)
}

/// Transmission coefficient `1 − R` (the curve of the paper's Fig. 5 for
/// water into air).
pub fn transmittance(cos_i: f32, n1: f32, n2: f32) -> f32 {
    1.0 - reflectance(cos_i, n1, n2)
}

/// Mirror reflection of direction `d` about the unit normal `n`.
pub fn reflect(d: Vec3, n: Vec3) -> Vec3 {
    d - 2.0 * d.dot(n) * n
}

/// Snell's law: the refracted direction of unit `d` entering from index `n1`
/// into `n2` through a surface with unit normal `n` facing the incoming ray
/// (`d·n < 0`). `None` beyond the critical angle.
pub fn refract(d: Vec3, n: Vec3, n1: f32, n2: f32) -> Option<Vec3> {
    let eta = n1 / n2;
    let cos_i = -d.dot(n);
    let sin_t2 = eta * eta * (1.0 - cos_i * cos_i);
    if sin_t2 >= 1.0 {
        return None;
    }
    let cos_t = (1.0 - sin_t2).sqrt();
    Some((eta * d + (eta * cos_i - cos_t) * n).normalize())
}

/// The critical angle (radians) from `n1` into a lower `n2`, if any.
pub fn critical_angle(n1: f32, n2: f32) -> Option<f32> {
    (n2 < n1).then(|| (n2 / n1).asin())
}
