//! §2.2: the shape of a droplet, a spherical cap (eq. 9–10) whose radius
//! follows from its mass (eq. 11), with water density 1 g/cm³.

use std::f32::consts::PI;

/// Eq. 11: radius `r` (cm) of the sphere whose cap, cut at contact angle
/// `θ` (radians), holds `mass` grams of water:
/// `r = (3m / (π (2 + cos³θ − 3 cos θ)))^(1/3)`.
///
/// The denominator is the spherical-cap volume `π r³ (2 − 3cos θ + cos³θ) / 3`
/// solved for `r`. Returns 0 for a mass ≤ 0 and for angles outside (0, π).
pub fn droplet_radius(mass: f32, contact_angle: f32) -> f32 {
    if !(mass > 0.0) || !(contact_angle > 0.0 && contact_angle < PI) {
        return 0.0;
    }
    let c = contact_angle.cos();
    let shape = 2.0 + c * c * c - 3.0 * c;
    if shape <= 0.0 {
        return 0.0;
    }
    (3.0 * mass / (PI * shape)).cbrt()
}

/// Radius of the circle where the cap meets the glass (the droplet's
/// footprint): `r sin θ`.
pub fn contact_radius(mass: f32, contact_angle: f32) -> f32 {
    droplet_radius(mass, contact_angle) * contact_angle.sin()
}

/// Height of the cap above the glass: `r (1 − cos θ)` (eq. 10's cut).
pub fn cap_height(mass: f32, contact_angle: f32) -> f32 {
    droplet_radius(mass, contact_angle) * (1.0 - contact_angle.cos())
}

/// Volume (cm³, = grams) of the cap of a sphere of radius `r` cut at
/// contact angle `θ`: the inverse of eq. 11.
pub fn cap_volume(radius: f32, contact_angle: f32) -> f32 {
    let c = contact_angle.cos();
    PI * radius.powi(3) * (2.0 + c * c * c - 3.0 * c) / 3.0
}
