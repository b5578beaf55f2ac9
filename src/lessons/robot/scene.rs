//! What the two views draw: the floor, the three parts by the tree's matrices (faint until
//! the traversal has drawn them, each with its local frame), the upper arm under the factors
//! applied so far, the joints with their angles, and the draggable elbow and tip.

use glam::{Mat4, Vec3};

use super::math::{
    end_effector, part_matrices, BASE_HEIGHT, BASE_RADIUS, LOWER_LENGTH, LOWER_WIDTH, UPPER_LENGTH,
    UPPER_WIDTH,
};
use super::state::{Shape, CHAIN, HANDLE_ELBOW, HANDLE_TIP, PARTS};
use super::Robot;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Lesson, Picture};
use crate::numfmt::vec3;
use crate::report::partial_product;
use crate::scene::hierarchy::{traversal, StackOp};
use crate::scene::palette::{BACKGROUND, FLOOR, FOLLOWED};
use crate::scene::{Camera, Layers, Material, MeshKind, Rgba, Scene, View, LAYER_WORLD};

/// The text labels, world view only.
const LAYER_TEXT: Layers = 2;

const PART_COLORS: [Rgba; 3] = [
    Rgba::rgb(0.55, 0.55, 0.6),
    Rgba::rgb(0.9, 0.55, 0.2),
    Rgba::rgb(0.3, 0.6, 0.9),
];
/// The upper arm under the factors of the chain applied so far.
const GHOST_COLOR: Rgba = Rgba::rgb(1.0, 0.85, 0.3);

/// `T(0, h/2, 0) · S(w, h, w)`: a unit shape standing on its frame's origin.
fn standing(width: f32, height: f32) -> Mat4 {
    Mat4::from_translation(Vec3::new(0.0, height * 0.5, 0.0))
        * Mat4::from_scale(Vec3::new(width, height, width))
}

impl Picture for Robot {
    fn scene(&self, lang: Language) -> Scene {
        let t = self.text(lang);
        let mut scene = Scene::lit_from(Vec3::new(0.5, 1.0, 0.7));
        scene.floor(10.0, FLOOR, LAYER_WORLD);
        self.add_parts(&mut scene);
        self.add_chain_in_progress(&mut scene);
        self.add_joints_and_tip(&mut scene, t);
        scene
    }

    /// The world view to turn, and a front view fitted to the arm at full stretch.
    fn views(&self, lang: Language) -> Vec<View> {
        let t = self.text(lang);
        vec![
            View::world(t.get("view_world"), self.camera, LAYER_WORLD | LAYER_TEXT),
            View {
                id: "front",
                title: t.get("view_front").to_owned(),
                camera: Camera::ortho_looking_at(
                    Vec3::new(0.0, 6.0, 40.0),
                    Vec3::new(0.0, 6.0, 0.0),
                    Vec3::Y,
                    8.0,
                    80.0,
                ),
                layers: LAYER_WORLD,
                background: BACKGROUND,
            },
        ]
    }
}

impl Robot {
    /// Each part's shape in its own frame.
    pub(super) fn part_shape(&self, part: usize) -> (MeshKind, Mat4) {
        let (width, height) = match part {
            0 => (2.0 * BASE_RADIUS, BASE_HEIGHT),
            1 => (LOWER_WIDTH, LOWER_LENGTH),
            _ => (UPPER_WIDTH, UPPER_LENGTH),
        };
        let mesh = match self.shape {
            Shape::Box => MeshKind::Cube,
            // The unit cylinder has radius 0.5, like the unit cube's half side.
            Shape::Cylinder => MeshKind::Cylinder { segments: 32 },
        };
        (mesh, standing(width, height))
    }

    /// The parts, drawn with the matrices of the tree: the selected one brighter, the ones
    /// the traversal has not drawn yet faint, and each part's frame where asked for.
    fn add_parts(&self, scene: &mut Scene) {
        let drawn: Vec<String> = traversal(&self.tree())
            .into_iter()
            .take(self.trav)
            .filter_map(|s| match s.op {
                StackOp::Draw { node } => Some(node),
                _ => None,
            })
            .collect();
        let worlds = part_matrices(self.angles, self.slide_axes);
        for (i, world_from_part) in worlds.iter().enumerate() {
            let (mesh, part_from_shape) = self.part_shape(i);
            let selected = self.selected == Some(i);
            let mut color = PART_COLORS[i];
            if selected {
                color = Rgba::rgb(
                    (color.r * 1.25).min(1.0),
                    (color.g * 1.25).min(1.0),
                    (color.b * 1.25).min(1.0),
                );
            }
            let mut material = Material::lit(color);
            if selected {
                material.ambient = color.linear_rgb() * 0.9;
            }
            if !drawn.iter().any(|d| d == PARTS[i]) {
                material = material.with_opacity(0.2);
            }
            scene.mesh(
                mesh,
                *world_from_part * part_from_shape,
                material,
                LAYER_WORLD,
            );
            if self.axes || selected {
                add_frame(scene, *world_from_part);
            }
        }
    }

    /// The chain in progress: the upper arm under the factors applied so far, and its tip.
    fn add_chain_in_progress(&self, scene: &mut Scene) {
        if self.step >= CHAIN.steps {
            return;
        }
        if let Ok(so_far) = partial_product(&self.factor_values(), self.step) {
            let (mesh, part_from_shape) = self.part_shape(2);
            scene.mesh(
                mesh,
                so_far * part_from_shape,
                Material::lit(GHOST_COLOR).with_opacity(0.55),
                LAYER_WORLD,
            );
            let tip = so_far.transform_point3(Vec3::new(0.0, UPPER_LENGTH, 0.0));
            scene.point(tip, GHOST_COLOR, 12.0, LAYER_WORLD).on_top = true;
        }
    }

    /// Joints, the end effector, the handles to drag them, and the joint angles' names.
    fn add_joints_and_tip(&self, scene: &mut Scene, t: Text) {
        let worlds = part_matrices(self.angles, self.slide_axes);
        let elbow_at = worlds[1].transform_point3(Vec3::new(0.0, LOWER_LENGTH, 0.0));
        let tip = end_effector(self.angles, self.slide_axes);
        scene.point(elbow_at, Rgba::WHITE, 12.0, LAYER_WORLD).on_top = true;
        scene.point(tip, FOLLOWED, 16.0, LAYER_WORLD).on_top = true;
        scene.handle(HANDLE_ELBOW, elbow_at, None, LAYER_WORLD);
        // The tip is dragged in the arm's own vertical plane: the pointer moves it up, down,
        // in and out, and θ (the base's turn) stays put unless the slider turns it. In the
        // camera's plane a small move near the base's axis spun the base round.
        let theta = self.angles.theta_deg.to_radians();
        let across_arm = Vec3::new(theta.sin(), 0.0, theta.cos());
        scene.handle(HANDLE_TIP, tip, Some(across_arm), LAYER_WORLD);
        scene.label(
            tip + Vec3::new(0.3, 0.3, 0.0),
            format!("{} = {}", t.get("tip_name"), vec3(tip, 2)),
            FOLLOWED,
            LAYER_TEXT,
        );
        let angles = [
            (Vec3::new(BASE_RADIUS + 0.2, BASE_HEIGHT * 0.5, 0.0), "θ"),
            (worlds[1].transform_point3(Vec3::new(0.4, 0.2, 0.0)), "φ"),
            (worlds[2].transform_point3(Vec3::new(0.4, 0.2, 0.0)), "ψ"),
        ];
        for ((at, name), color) in angles.into_iter().zip(PART_COLORS) {
            scene.label(at, name, color, LAYER_TEXT);
        }
    }
}

/// A part's local frame: its x, y, z axes as arrows from its origin.
fn add_frame(scene: &mut Scene, world_from_part: Mat4) {
    let origin = world_from_part.transform_point3(Vec3::ZERO);
    for (axis, color, name) in [
        (Vec3::X, Rgba::AXIS_X, "x"),
        (Vec3::Y, Rgba::AXIS_Y, "y"),
        (Vec3::Z, Rgba::AXIS_Z, "z"),
    ] {
        let tip = world_from_part.transform_point3(axis * 1.5);
        scene.arrow(origin, tip, color, 2.0, 0.25, LAYER_WORLD);
        // Named as well as coloured (colour is never the only cue).
        scene.label(tip, name, color, LAYER_TEXT);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_change_without_changing_the_tree() {
        let mut robot = Robot::default();
        let before: Vec<Mat4> = robot.tree().flatten().iter().map(|(_, _, m)| *m).collect();
        robot.shape = Shape::Cylinder;
        let after: Vec<Mat4> = robot.tree().flatten().iter().map(|(_, _, m)| *m).collect();
        assert_eq!(before, after);
        assert!(matches!(robot.part_shape(1).0, MeshKind::Cylinder { .. }));
    }
}
