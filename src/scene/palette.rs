//! Colours that mean the same thing in every lesson, so a student learns them once.

use super::color::Rgba;

/// Behind every 3D view.
pub const BACKGROUND: Rgba = Rgba::rgb(0.12, 0.14, 0.17);
/// The shading lesson's darker stage (so dim lighting terms still read).
pub const BACKGROUND_DARK: Rgba = Rgba::rgb(0.1, 0.11, 0.13);
/// The point a lesson follows through its chain, or its image: p′, the shadow q, the
/// tracked corner, the robot's tip.
pub const FOLLOWED: Rgba = Rgba::rgb(0.95, 0.3, 0.85);
/// Labels and captions drawn in a view.
pub const TEXT: Rgba = Rgba::rgb(0.92, 0.93, 0.95);
/// A view volume (glOrtho's box, the oblique volume) and what is selected.
pub const VOLUME: Rgba = Rgba::rgb(1.0, 0.85, 0.3);
/// A projection plane.
pub const PLANE: Rgba = Rgba::rgb(0.45, 0.7, 1.0);
/// A floor that receives shadows.
pub const FLOOR: Rgba = Rgba::rgb(0.35, 0.37, 0.4);
/// The canonical view volume [−1, 1]³, where normalization takes a view volume.
pub const CANONICAL_CUBE: Rgba = Rgba::rgb(0.6, 0.62, 0.66);
/// Helper lines (similar triangles, projectors' guides).
pub const HELPER: Rgba = Rgba::rgb(0.7, 0.72, 0.75);
/// The goal of a placing exercise (a spot, a target), marked in the views.
pub const GOAL: Rgba = Rgba::rgb(0.35, 0.95, 0.45);

/// Relative luminance of an sRGB colour (WCAG), 0…1.
fn luminance(c: Rgba) -> f32 {
    let l = c.linear_rgb();
    0.2126 * l.x + 0.7152 * l.y + 0.0722 * l.z
}

/// A colour made for the dark views, darkened (hue kept) until it reads on a light one: at
/// most a quarter of white's luminance.
pub fn for_light_background_color(c: Rgba) -> Rgba {
    const MOST: f32 = 0.25;
    let l = luminance(c);
    if l <= MOST {
        return c;
    }
    let linear = c.linear_rgb() * (MOST / l);
    let srgb = |v: f32| super::color::srgb_from_linear(v.clamp(0.0, 1.0));
    Rgba {
        r: srgb(linear.x),
        g: srgb(linear.y),
        b: srgb(linear.z),
        a: c.a,
    }
}

/// The lines, points and labels of a scene made for the usual dark background, darkened for
/// a light one (presenter mode); meshes are lit and keep their colours.
pub fn for_light_background(scene: &mut super::Scene) {
    for line in &mut scene.lines {
        line.color = for_light_background_color(line.color);
    }
    for point in &mut scene.points {
        point.color = for_light_background_color(point.color);
    }
    for label in &mut scene.labels {
        label.color = for_light_background_color(label.color);
    }
}

#[cfg(test)]
mod light_tests {
    use super::*;

    #[test]
    fn light_colours_are_darkened_for_a_light_view_and_dark_ones_kept() {
        for c in [TEXT, VOLUME, HELPER, GOAL] {
            let d = for_light_background_color(c);
            assert!(luminance(d) <= 0.2501, "{c:?} -> {d:?}");
            // The hue is kept: the channels keep their order.
            assert_eq!(c.r >= c.g, d.r >= d.g, "{c:?} -> {d:?}");
        }
        assert_eq!(for_light_background_color(FLOOR), FLOOR);
    }
}
