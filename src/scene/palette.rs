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
