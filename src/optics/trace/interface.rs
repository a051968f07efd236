//! One interface of a traced ray as the ray inspector shows it (Fig. 6):
//! the surface, the media, the angles and the Fresnel shares.

use crate::optics::fresnel::reflectance;
use glam::Vec3;

/// The surface a ray crossed or turned at (Fig. 6).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Surface {
    /// The glass's inner surface, the room's side.
    S1,
    /// The glass's outer surface, where the droplets sit.
    S2,
    /// A droplet's spherical surface (eq. 9–10), at P3.
    Cap,
}

impl Surface {
    pub fn name(self) -> &'static str {
        match self {
            Surface::S1 => "S1",
            Surface::S2 => "S2",
            Surface::Cap => "cap",
        }
    }
}

/// One interface of a traced ray, as the ray inspector shows it: where,
/// between which media, the angles, the Fresnel shares, and which branch the
/// paper's rule followed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interface {
    pub surface: Surface,
    /// World point (cm).
    pub point: Vec3,
    /// Unit normal facing the incoming ray.
    pub normal: Vec3,
    pub incoming: Vec3,
    /// The direction followed on.
    pub outgoing: Vec3,
    /// Refractive indices before and beyond.
    pub n1: f32,
    pub n2: f32,
    /// Angle of incidence, degrees.
    pub incidence_deg: f32,
    /// Angle of refraction, degrees; None where the light is totally
    /// internally reflected.
    pub refraction_deg: Option<f32>,
    /// Fresnel reflectance R (unpolarised); T = 1 − R.
    pub reflectance: f32,
    /// Whether the followed branch is the reflection (R > ½ or total).
    pub reflected: bool,
}

impl Interface {
    /// At `point`, from index `n1` into `n2`, the ray followed on along
    /// `outgoing` (`reflected` or not).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        surface: Surface,
        point: Vec3,
        normal: Vec3,
        incoming: Vec3,
        n1: f32,
        n2: f32,
        outgoing: Vec3,
        reflected: bool,
    ) -> Interface {
        let cos_i = (-incoming.dot(normal)).clamp(-1.0, 1.0);
        let sin_t = n1 / n2 * (1.0 - cos_i * cos_i).max(0.0).sqrt();
        let r = reflectance(cos_i, n1, n2);
        Interface {
            surface,
            point,
            normal,
            incoming,
            outgoing,
            n1,
            n2,
            incidence_deg: cos_i.acos().to_degrees(),
            refraction_deg: (sin_t < 1.0).then(|| sin_t.asin().to_degrees()),
            reflectance: r,
            reflected,
        }
    }

    /// Total internal reflection.
    pub fn tir(&self) -> bool {
        self.refraction_deg.is_none()
    }
}
