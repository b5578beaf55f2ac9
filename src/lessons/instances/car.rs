//! The car: as a tree (car → chassis, four wheels) or as a flat list of draw calls, its
//! parts' world matrices, rolling without slipping (distance = r · θ), and dragging it.

use glam::{Mat4, Vec3};

use super::math::{rolled_distance, scale, translation};
use super::state::Model;
use super::Instances;
use crate::scene::hierarchy::Node;
use crate::scene::{MeshKind, Rgba};

const CHASSIS_SIZE: Vec3 = Vec3::new(3.0, 0.7, 1.6);
const WHEEL_WIDTH: f32 = 0.3;
/// The wheels' nodes and their hubs' (x, z) on the car.
const WHEELS: [(&str, f32, f32); 4] = [
    ("wheel_fl", 1.05, 0.95),
    ("wheel_fr", 1.05, -0.95),
    ("wheel_rl", -1.05, 0.95),
    ("wheel_rr", -1.05, -0.95),
];
/// How far the car may roll before it wraps round (the floor is 20 units wide).
pub(super) const ROAD_HALF: f32 = 9.0;

const CHASSIS_COLOR: Rgba = Rgba::rgb(0.85, 0.3, 0.25);
const WHEEL_COLOR: Rgba = Rgba::rgb(0.2, 0.2, 0.22);
const SPOKE_COLOR: Rgba = Rgba::rgb(0.85, 0.85, 0.85);

/// The car's parts and where each is drawn.
pub struct CarPart {
    pub name: &'static str,
    pub mesh: MeshKind,
    pub world_from_shape: Mat4,
    pub color: Rgba,
}

/// The catalog key of a car node's name.
pub(super) fn node_key(name: &str) -> &'static str {
    match name {
        "car" => "node_car",
        "chassis" => "node_chassis",
        "wheel_fl" => "node_wheel_fl",
        "wheel_fr" => "node_wheel_fr",
        "wheel_rl" => "node_wheel_rl",
        _ => "node_wheel_rr",
    }
}

impl Instances {
    /// How far the car has rolled: r · angle.
    pub fn distance(&self) -> f32 {
        rolled_distance(self.wheel_radius, self.wheel_angle_deg)
    }

    /// Where the car (its root node) is along x.
    pub fn car_x(&self) -> f32 {
        self.start_x + self.distance()
    }

    /// The car as a tree: car → chassis, four wheels.
    pub fn car_tree(&self) -> Node {
        let r = self.wheel_radius;
        let spin = Mat4::from_rotation_z(-self.wheel_angle_deg.to_radians());
        let mut car = Node::new(
            "car",
            "T(x_car)",
            translation(Vec3::new(self.car_x(), 0.0, 0.0)),
        );
        car.draws = false;
        car = car.with_child(Node::new(
            "chassis",
            "T_c",
            translation(Vec3::new(0.0, r + 0.45, 0.0)),
        ));
        for (i, (name, x, z)) in WHEELS.into_iter().enumerate() {
            car = car.with_child(Node::new(
                name,
                format!("T_w{}·R(θ)", i + 1),
                translation(Vec3::new(x, r, z)) * spin,
            ));
        }
        car
    }

    /// The parts with their world matrices, from the tree or from the flat list.
    pub fn car_parts(&self) -> Vec<CarPart> {
        let r = self.wheel_radius;
        let chassis_shape = scale(CHASSIS_SIZE);
        // A wheel: the unit cylinder turned to roll along x, and a spoke to see it turn.
        let wheel_shape = Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2)
            * scale(Vec3::new(2.0 * r, WHEEL_WIDTH, 2.0 * r));
        let spoke_shape = scale(Vec3::new(2.0 * r * 0.92, 0.08, WHEEL_WIDTH + 0.04));
        let tree = self.car_tree();
        let world = |name: &str| tree.world_of(name).unwrap_or(Mat4::IDENTITY);
        let mut parts = vec![CarPart {
            name: "chassis",
            mesh: MeshKind::Cube,
            world_from_shape: self.world_from_chassis(&tree) * chassis_shape,
            color: CHASSIS_COLOR,
        }];
        for (name, _, _) in WHEELS {
            let w = world(name);
            parts.push(CarPart {
                name,
                mesh: MeshKind::Cylinder { segments: 32 },
                world_from_shape: w * wheel_shape,
                color: WHEEL_COLOR,
            });
            parts.push(CarPart {
                name,
                mesh: MeshKind::Cube,
                world_from_shape: w * spoke_shape,
                color: SPOKE_COLOR,
            });
        }
        parts
    }

    /// The chassis' world matrix: the tree's, moved by its own offset in the flat list.
    fn world_from_chassis(&self, tree: &Node) -> Mat4 {
        let chassis = tree.world_of("chassis").unwrap_or(Mat4::IDENTITY);
        match self.model {
            Model::Tree => chassis,
            // The flat list: the chassis has its own world matrix, and dragging it moves only it.
            Model::Flat => translation(Vec3::new(self.chassis_offset, 0.0, 0.0)) * chassis,
        }
    }

    /// Where the chassis' handle sits: above its centre, with the flat list's offset.
    pub(super) fn chassis_handle_at(&self) -> Vec3 {
        let chassis = self
            .car_tree()
            .world_of("chassis")
            .unwrap_or(Mat4::IDENTITY);
        let offset = match self.model {
            Model::Tree => 0.0,
            Model::Flat => self.chassis_offset,
        };
        chassis.transform_point3(Vec3::ZERO) + Vec3::new(offset, 0.45, 0.0)
    }

    /// The chassis was dragged to `x`.
    pub(super) fn drag_chassis(&mut self, x: f32) {
        match self.model {
            // The tree: the car node moves, and everything on it.
            Model::Tree => self.start_x = x - self.distance(),
            // The flat list: only the chassis' own entry changes.
            Model::Flat => self.chassis_offset = x - self.car_x(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::state::HANDLE_CHASSIS;
    use super::*;
    use crate::lesson::prelude::*;

    #[test]
    fn the_car_rolls_without_slipping_and_the_tree_carries_the_wheels() {
        let mut car = Instances::default();
        car.load_state("part=car&angle=360&r=0.5&x0=0");
        assert!((car.car_x() - std::f32::consts::PI).abs() < 1e-4);
        let tree = car.car_tree();
        let chassis = tree.world_of("chassis").expect("chassis");
        let wheel = tree.world_of("wheel_fl").expect("wheel");
        // The wheel's hub keeps its place relative to the chassis whatever the angle.
        let offset = wheel.transform_point3(Vec3::ZERO) - chassis.transform_point3(Vec3::ZERO);
        car.wheel_angle_deg = 1234.0;
        let tree = car.car_tree();
        let offset_later = tree
            .world_of("wheel_fl")
            .expect("wheel")
            .transform_point3(Vec3::ZERO)
            - tree
                .world_of("chassis")
                .expect("chassis")
                .transform_point3(Vec3::ZERO);
        assert!((offset - offset_later).length() < 1e-4);
    }

    #[test]
    fn dragging_the_car_moves_everything_in_the_tree_and_only_the_chassis_in_the_flat_list() {
        for (model, wheels_follow) in [("tree", true), ("flat", false)] {
            let mut car = Instances::default();
            car.load_state(&format!("part=car&model={model}"));
            let wheel_before = car.car_parts()[1]
                .world_from_shape
                .transform_point3(Vec3::ZERO);
            let chassis_before = car.car_parts()[0]
                .world_from_shape
                .transform_point3(Vec3::ZERO);
            car.drag_handle(HANDLE_CHASSIS, Vec3::new(chassis_before.x + 2.0, 1.0, 0.0));
            let wheel_after = car.car_parts()[1]
                .world_from_shape
                .transform_point3(Vec3::ZERO);
            let chassis_after = car.car_parts()[0]
                .world_from_shape
                .transform_point3(Vec3::ZERO);
            assert!(
                (chassis_after.x - chassis_before.x - 2.0).abs() < 1e-3,
                "{model}"
            );
            assert_eq!(
                (wheel_after - wheel_before).length() > 1.0,
                wheels_follow,
                "{model}"
            );
        }
    }

    #[test]
    fn playing_advances_the_car_by_r_times_the_angle() {
        let mut car = Instances::default();
        car.load_state("part=car&play=1&speed=90&angle=0&x0=0&r=0.5");
        assert!(car.tick(1.0 / 60.0));
        let angle = car.wheel_angle_deg;
        assert!(angle > 0.0);
        assert!((car.car_x() - 0.5 * angle.to_radians()).abs() < 1e-4);
        car.load_state("part=table&play=1");
        assert!(!car.tick(0.1));
        // Slowly (1°/s, far below the slider's 0.1° step per frame) it still rolls, and
        // as much as it should.
        car.load_state("part=car&play=1&speed=1&angle=0&x0=0&r=0.5");
        for _ in 0..120 {
            assert!(car.tick(1.0 / 60.0));
            car.settle();
        }
        assert!(
            (car.wheel_angle_deg - 2.0).abs() < 1e-3,
            "{}",
            car.wheel_angle_deg
        );
        assert!(
            car.state_query().contains("angle=2&"),
            "{}",
            car.state_query()
        );
    }
}
