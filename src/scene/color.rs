//! Colours as the student sees them (sRGB components), converted to linear for lighting.

use glam::Vec3;

/// A colour with sRGB-encoded components in `0..=1` and straight alpha.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rgba {
    pub r: f32,
    pub g: f32,
    pub b: f32,
    pub a: f32,
}

impl Rgba {
    pub const fn rgb(r: f32, g: f32, b: f32) -> Self {
        Self { r, g, b, a: 1.0 }
    }

    pub const fn with_alpha(self, a: f32) -> Self {
        Self { a, ..self }
    }

    pub const WHITE: Rgba = Rgba::rgb(1.0, 1.0, 1.0);
    pub const BLACK: Rgba = Rgba::rgb(0.0, 0.0, 0.0);
    pub const AXIS_X: Rgba = Rgba::rgb(0.86, 0.2, 0.2);
    pub const AXIS_Y: Rgba = Rgba::rgb(0.2, 0.68, 0.24);
    pub const AXIS_Z: Rgba = Rgba::rgb(0.2, 0.4, 0.9);

    /// Linear RGB (for lighting and blending maths).
    pub fn linear_rgb(self) -> Vec3 {
        Vec3::new(
            linear_from_srgb(self.r),
            linear_from_srgb(self.g),
            linear_from_srgb(self.b),
        )
    }

    /// The sRGB components and alpha, each clamped to `0..=1`, as unlit lines and points
    /// are uploaded to the GPU (written to the picture as they are).
    pub fn srgb_rgba(self) -> [f32; 4] {
        [self.r, self.g, self.b, self.a].map(|c| c.clamp(0.0, 1.0))
    }

    /// 8-bit sRGB, as it appears in a screenshot (alpha ignored).
    pub fn to_srgb_u8(self) -> [u8; 3] {
        [self.r, self.g, self.b].map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8)
    }
}

/// The sRGB transfer function, decoding.
pub fn linear_from_srgb(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB transfer function, encoding (what the shaders do before writing a pixel).
pub fn srgb_from_linear(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transfer_functions_invert_each_other() {
        for i in 0..=255 {
            let c = i as f32 / 255.0;
            assert!((srgb_from_linear(linear_from_srgb(c)) - c).abs() < 1e-5);
        }
        assert_eq!(Rgba::rgb(1.0, 0.5, 0.0).to_srgb_u8(), [255, 128, 0]);
    }
}
