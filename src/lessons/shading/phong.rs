//! The CPU reference of the shader's lighting (`render/shaders/lighting.wgsl`, `phong()`), term
//! by term. Same formula, same constants, same conventions: the tests compare rendered pixels
//! with it.
//!
//! colour = k_a · I_a + Σ_lights f · I · (k_d (l·n) + k_s (r·v)^α), where f is the distance
//! attenuation 1/(a + b·d + c·d²) times the spot factor (cos of the angle to the spot axis)^e,
//! zero outside the cone; the specular term is zero where l·n ≤ 0.

use glam::{Vec3, Vec4};

use crate::scene::color::srgb_from_linear;
use crate::scene::{Light, Material};

// The guards shared with the shader (which gets them from the same definitions).
pub use crate::scene::lighting::{MIN_ATTENUATION, MIN_COSINE, MIN_DISTANCE, MIN_SHININESS};

/// One light's share at a surface point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightShare {
    /// Unit vector from the point to the light.
    pub l: Vec3,
    /// The mirror direction of l about n.
    pub r: Vec3,
    /// l·n, not clamped (shown as it is); the diffuse term uses max(l·n, 0), and the
    /// specular one is 0 where l·n ≤ 0.
    pub l_dot_n: f32,
    /// r·v (not clamped; the shader clamps it to at least 1e-6 before the power).
    pub r_dot_v: f32,
    /// (r·v)^α as the shader computes it (0 where l·n ≤ 0).
    pub cos_alpha: f32,
    /// Attenuation times spot factor.
    pub factor: f32,
    pub diffuse: Vec3,
    pub specular: Vec3,
}

/// The three terms at a point, and each light's share.
#[derive(Clone, Debug, PartialEq)]
pub struct Terms {
    pub ambient: Vec3,
    pub diffuse: Vec3,
    pub specular: Vec3,
    pub lights: Vec<LightShare>,
    /// Unit vector from the point to the eye.
    pub v: Vec3,
}

impl Terms {
    /// ambient + diffuse + specular (linear RGB, not clamped).
    pub fn sum(&self) -> Vec3 {
        self.ambient + self.diffuse + self.specular
    }
}

/// The direction to the eye: `eye` is a position (w = 1) or a direction (w = 0).
pub fn to_eye(eye: Vec4, position: Vec3) -> Vec3 {
    if eye.w > 0.5 {
        (eye.truncate() - position).normalize_or(Vec3::Z)
    } else {
        eye.truncate().normalize_or(Vec3::Z)
    }
}

/// The Phong model at `position` with unit `normal`, seen from `eye`.
pub fn phong(
    position: Vec3,
    normal: Vec3,
    eye: Vec4,
    material: &Material,
    lights: &[Light],
    ambient: Vec3,
) -> Terms {
    let v = to_eye(eye, position);
    let mut terms = Terms {
        ambient: material.ambient * ambient,
        diffuse: Vec3::ZERO,
        specular: Vec3::ZERO,
        lights: Vec::new(),
        v,
    };
    for light in lights.iter().take(crate::scene::MAX_LIGHTS) {
        let mut l = light.position.truncate().normalize_or(Vec3::Y);
        let mut factor = 1.0;
        if light.position.w > 0.5 {
            let to_light = light.position.truncate() - position;
            let distance = to_light.length();
            l = to_light / distance.max(MIN_DISTANCE);
            let a = light.attenuation;
            factor = 1.0 / (a.x + a.y * distance + a.z * distance * distance).max(MIN_ATTENUATION);
        }
        if let Some(spot) = light.spot {
            let cos_angle = (-l).dot(spot.direction.normalize_or(Vec3::NEG_Y));
            if cos_angle < spot.cos_cutoff {
                factor = 0.0;
            } else {
                factor *= cos_angle.max(MIN_COSINE).powf(spot.exponent);
            }
        }
        let l_dot_n = l.dot(normal);
        let lambert = l_dot_n.max(0.0);
        let r = reflect(-l, normal);
        let r_dot_v = r.dot(v);
        let cos_alpha = if lambert > 0.0 {
            r_dot_v
                .max(MIN_COSINE)
                .powf(material.shininess.max(MIN_SHININESS))
        } else {
            0.0
        };
        let diffuse = factor * light.color * material.diffuse * lambert;
        let specular = factor * light.color * material.specular * cos_alpha;
        terms.diffuse += diffuse;
        terms.specular += specular;
        terms.lights.push(LightShare {
            l,
            r,
            l_dot_n,
            r_dot_v,
            cos_alpha,
            factor,
            diffuse,
            specular,
        });
    }
    terms
}

/// GLSL/WGSL `reflect(i, n) = i − 2 (n·i) n`.
pub fn reflect(i: Vec3, n: Vec3) -> Vec3 {
    i - 2.0 * n.dot(i) * n
}

/// The 8-bit sRGB value the shader writes for a linear colour.
pub fn encode(c: Vec3) -> [u8; 3] {
    [c.x, c.y, c.z].map(|v| (srgb_from_linear(v) * 255.0).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Light, Material, Rgba, ShadingMode, Spot};

    fn material() -> Material {
        Material {
            ambient: Vec3::new(0.1, 0.1, 0.1),
            diffuse: Vec3::new(0.6, 0.4, 0.2),
            specular: Vec3::splat(0.5),
            shininess: 30.0,
            opacity: 1.0,
            shading: ShadingMode::Phong,
            grid_spacing: 0.0,
        }
    }

    #[test]
    fn lambert_at_normal_incidence_is_the_full_diffuse_colour() {
        let light = Light::directional(Vec3::Y, Vec3::ONE);
        let t = phong(
            Vec3::ZERO,
            Vec3::Y,
            Vec4::new(1.0, 0.0, 0.0, 0.0),
            &material(),
            &[light],
            Vec3::ZERO,
        );
        assert_eq!(t.lights[0].l_dot_n, 1.0);
        assert!((t.diffuse - material().diffuse).length() < 1e-6);
        // At grazing incidence: nothing.
        let side = Light::directional(Vec3::X, Vec3::ONE);
        let t = phong(
            Vec3::ZERO,
            Vec3::Y,
            Vec4::new(0.0, 1.0, 0.0, 0.0),
            &material(),
            &[side],
            Vec3::ZERO,
        );
        assert!(t.diffuse.length() < 1e-6 && t.specular.length() < 1e-6);
    }

    #[test]
    fn the_specular_peak_is_at_the_mirror_direction() {
        let light = Light::directional(Vec3::new(1.0, 1.0, 0.0), Vec3::ONE);
        let n = Vec3::Y;
        let mirror = Vec3::new(-1.0, 1.0, 0.0).normalize().extend(0.0);
        let peak = phong(Vec3::ZERO, n, mirror, &material(), &[light], Vec3::ZERO);
        assert!((peak.lights[0].cos_alpha - 1.0).abs() < 1e-5);
        assert!((peak.specular - material().specular).length() < 1e-5);
        for angle in [0.05f32, 0.2, 0.5] {
            let eye = Vec3::new(-angle.cos(), angle.sin() + 1.0, 0.0)
                .normalize()
                .extend(0.0);
            let off = phong(Vec3::ZERO, n, eye, &material(), &[light], Vec3::ZERO);
            assert!(off.specular.x < peak.specular.x, "{angle}");
        }
    }

    #[test]
    fn attenuation_follows_a_plus_bd_plus_cd_squared() {
        let mut light = Light::point(Vec3::new(0.0, 2.0, 0.0), Vec3::ONE);
        light.attenuation = Vec3::new(1.0, 0.5, 0.25);
        let t = phong(
            Vec3::ZERO,
            Vec3::Y,
            Vec4::new(0.0, 1.0, 0.0, 0.0),
            &material(),
            &[light],
            Vec3::ZERO,
        );
        assert!((t.lights[0].factor - 1.0 / (1.0 + 1.0 + 1.0)).abs() < 1e-6);
    }

    #[test]
    fn the_spot_cone_has_a_sharp_edge() {
        let cutoff = 30f32.to_radians();
        let light = Light {
            spot: Some(Spot {
                direction: Vec3::NEG_Y,
                cos_cutoff: cutoff.cos(),
                exponent: 0.0,
            }),
            ..Light::point(Vec3::new(0.0, 1.0, 0.0), Vec3::ONE)
        };
        let at = |x: f32| {
            phong(
                Vec3::new(x, 0.0, 0.0),
                Vec3::Y,
                Vec4::new(0.0, 1.0, 0.0, 0.0),
                &material(),
                &[light],
                Vec3::ZERO,
            )
        };
        let edge = cutoff.tan();
        assert!(at(edge * 0.98).diffuse.x > 0.0);
        assert_eq!(at(edge * 1.02).diffuse, Vec3::ZERO);
    }

    #[test]
    fn ambient_is_ka_times_ia_and_encoding_clamps() {
        let t = phong(
            Vec3::ZERO,
            Vec3::Y,
            Vec4::new(0.0, 1.0, 0.0, 0.0),
            &material(),
            &[],
            Vec3::splat(0.5),
        );
        assert_eq!(t.ambient, Vec3::splat(0.05));
        assert_eq!(t.sum(), Vec3::splat(0.05));
        assert_eq!(encode(Vec3::new(2.0, -1.0, 1.0)), [255, 0, 255]);
        assert_eq!(
            encode(Rgba::rgb(0.5, 0.5, 0.5).linear_rgb()),
            [128, 128, 128]
        );
    }
}
