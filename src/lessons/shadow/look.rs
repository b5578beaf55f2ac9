//! What the shadow lesson's views and panel share: their layers and colours, the floor's
//! size, the hard shadow's opacity, how far the sun is drawn and how the light is written.

use super::general::Setup;
use crate::numfmt::{num, vec3};
use crate::scene::palette::FOLLOWED;
use crate::scene::{Layers, Rgba};

/// The light's coordinates as the lesson writes them: `(x, y, z)` for a point,
/// `(x, y, z, 0)` for a direction.
pub(super) fn light_coordinates(setup: &Setup) -> String {
    let light = setup.light_xyz();
    if setup.is_point() {
        vec3(light, 2)
    } else {
        let [x, y, z] = light.to_array().map(|v| num(v, 2));
        format!("({x}, {y}, {z}, 0)")
    }
}

/// Shadows with N light samples (the world view at the last step, and the top view).
pub(super) const LAYER_SOFT: Layers = 4;
/// Hard shadows (one sample), for the comparison view.
pub(super) const LAYER_HARD: Layers = 8;
/// What the intermediate steps show (world view only).
pub(super) const LAYER_STEPS: Layers = 16;
/// The ray from L through the followed vertex to its shadow.
pub(super) const LAYER_RAY: Layers = 32;
/// Long labels, world view only.
pub(super) const LAYER_TEXT: Layers = 64;
/// Short labels for the top view.
pub(super) const LAYER_TOP_TEXT: Layers = 128;
/// The solid floor (replaced by a see-through one while the chain is half applied).
pub(super) const LAYER_FLOOR: Layers = 256;

/// Darkness of a hard shadow (the opacity of its black).
pub const SHADOW_OPACITY: f32 = 0.55;
/// The shadow point q of the followed vertex (tests look for this colour).
pub const SHADOW_POINT_COLOR: Rgba = FOLLOWED;
pub(super) const FLOOR_HALF: f32 = 7.0;
/// How far from the plane's centre a directional light's marker (the "sun") is drawn; its
/// soft shadow's disc of radius r is this far away too.
pub(super) const SUN_DISTANCE: f32 = 6.0;
/// This lesson's light floor (lighter than `palette::FLOOR`, so the shadows read).
pub(super) const FLOOR_COLOR: Rgba = Rgba::rgb(0.78, 0.78, 0.74);
pub(super) const LIGHT_COLOR: Rgba = Rgba::rgb(1.0, 0.9, 0.35);
/// The objects, floor and light moved by the factors applied so far.
pub(super) const GHOST_COLOR: Rgba = Rgba::rgb(1.0, 0.6, 0.15);
pub(super) const VERTEX_COLOR: Rgba = Rgba::WHITE;
