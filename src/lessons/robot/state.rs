//! The lesson's parameters, its link (keys in README.md), what `settle` guarantees, the
//! relationship tree, and dragging the joints (the tip by inverse kinematics).

use glam::Vec3;

use super::math::{
    end_effector, factors, inverse_kinematics, wrap_degrees, Angles, Elbow, Reach, BASE_HEIGHT,
};
use super::Robot;
use crate::lesson::fields::{Fields, State};
use crate::lesson::params::{Chain, Choice, Flag, Int, OrbitParams, Scalar};
use crate::lesson::Controls;
use crate::report::MatrixValue;
use crate::scene::hierarchy::{traversal, Node};

pub(super) const THETA: Scalar = Scalar::degrees("theta", -180.0, 180.0, 30.0, 0.1);
pub(super) const PHI: Scalar = Scalar::degrees("phi", -150.0, 150.0, 35.0, 0.1);
pub(super) const PSI: Scalar = Scalar::degrees("psi", -170.0, 170.0, -80.0, 0.1);
/// The factors of `M_upper`, left to right as written.
pub(super) const FACTOR_IDS: [&str; 5] = ["R_b", "T_lu", "R_lu", "T_uu", "R_uu"];
/// `M_upper · tip`: how many factors are applied, from the right (all by default).
pub(super) const CHAIN: Chain = Chain::new("M_upper", FACTOR_IDS.len(), FACTOR_IDS.len());
/// Steps of the stack traversal shown; `settle` stops it at the traversal's length.
const TRAV: Int = Int {
    key: "trav",
    min: 0,
    max: 99,
    default: 99,
};
/// The main view's camera and its link keys `yaw`, `pitch`, `dist`.
pub(super) const CAMERA: OrbitParams =
    OrbitParams::world(Vec3::new(0.0, 5.0, 0.0), 40.0, 18.0, 21.0);

/// The tree's nodes, as the traversal and the report name them.
pub(super) const PARTS: [&str; 3] = ["base", "lower", "upper"];
pub(super) const HANDLE_ELBOW: u32 = 1;
pub(super) const HANDLE_TIP: u32 = 2;
/// How far from a dragged target the tip may stop and still count as on it.
const TIP_TOLERANCE: f32 = 0.01;

/// What the parts are made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    Box,
    Cylinder,
}

/// The parts' shape (the tree does not change).
pub(super) const SHAPE: Choice<Shape> = Choice {
    key: "shape",
    options: &[("box", Shape::Box), ("cyl", Shape::Cylinder)],
    default: Shape::Box,
};
/// Each part's local frame drawn.
pub(super) const AXES: Flag = Flag::new("axes", true);
/// The highlighted node.
pub(super) const SELECTED: Choice<Option<usize>> = Choice {
    key: "sel",
    options: &[
        ("none", None),
        ("base", Some(0)),
        ("lower", Some(1)),
        ("upper", Some(2)),
    ],
    default: Some(2),
};
/// The slide's (wrong) axes: every part turns about y.
pub(super) const SLIDE: Flag = Flag::new("slide", false);
/// Which inverse-kinematics pose dragging the tip picks.
pub(super) const ELBOW: Choice<Elbow> = Choice {
    key: "elbow",
    options: &[("up", Elbow::Up), ("down", Elbow::Down)],
    default: Elbow::Up,
};

impl State for Robot {
    fn fields(&mut self, f: &mut dyn Fields) {
        THETA.visit(f, &mut self.angles.theta_deg);
        PHI.visit(f, &mut self.angles.phi_deg);
        PSI.visit(f, &mut self.angles.psi_deg);
        SHAPE.visit(f, &mut self.shape);
        AXES.visit(f, &mut self.axes);
        SELECTED.visit(f, &mut self.selected);
        CHAIN.visit(f, &mut self.step);
        TRAV.visit(f, &mut self.trav);
        SLIDE.visit(f, &mut self.slide_axes);
        ELBOW.visit(f, &mut self.elbow);
        CAMERA.visit(f, &mut self.camera);
    }

    /// Every parameter within its limits and on its step; the traversal shows at most all
    /// its steps; the advice about dragging with the slide's axes goes with those axes.
    fn settle(&mut self) {
        crate::lesson::fields::settle_fields(self);
        self.trav = self.trav.min(traversal(&self.tree()).len());
        if !self.slide_axes && self.last_reach == Reach::SlideAxes {
            self.last_reach = Reach::Exact;
        }
    }
}

impl Robot {
    /// The relationship tree: base → lower arm → upper arm, local matrices from the factors.
    pub fn tree(&self) -> Node {
        let [r_b, t_lu, r_lu, t_uu, r_uu] = factors(self.angles, self.slide_axes);
        Node::new("base", "R_b", r_b).with_child(
            Node::new("lower", "T_lu·R_lu", t_lu * r_lu).with_child(Node::new(
                "upper",
                "T_uu·R_uu",
                t_uu * r_uu,
            )),
        )
    }

    /// The factors of `M_upper` as the report's values.
    pub(super) fn factor_values(&self) -> Vec<MatrixValue> {
        factors(self.angles, self.slide_axes)
            .iter()
            .map(|m| Ok(*m))
            .collect()
    }

    /// Inverse kinematics on the chosen elbow side; a target the joint limits keep the tip
    /// from reaching is said to be so.
    pub(super) fn drag_tip(&mut self, target: Vec3) {
        let (angles, reach) = inverse_kinematics(target, self.angles, self.elbow);
        self.angles = self.nearest_equivalent(angles, target);
        self.settle();
        let missed = (end_effector(self.angles, false) - target).length();
        self.last_reach = if reach == Reach::Exact && missed > TIP_TOLERANCE {
            Reach::BeyondJointLimits
        } else {
            reach
        };
    }

    /// The same pose turned half a turn (θ + 180°, −φ, −ψ) when that is nearer the current θ
    /// and reaches the target as well: the tip passing over the base's axis then does not
    /// spin the base round (a drag stays smooth).
    fn nearest_equivalent(&self, angles: Angles, target: Vec3) -> Angles {
        let mirrored = Angles {
            theta_deg: wrap_degrees(angles.theta_deg + 180.0),
            phi_deg: -angles.phi_deg,
            psi_deg: -angles.psi_deg,
        };
        let settled = |a: Angles| Angles {
            theta_deg: THETA.settle(a.theta_deg),
            phi_deg: PHI.settle(a.phi_deg),
            psi_deg: PSI.settle(a.psi_deg),
        };
        let turn = |a: Angles| wrap_degrees(a.theta_deg - self.angles.theta_deg).abs();
        let miss = |a: Angles| (end_effector(settled(a), false) - target).length();
        if turn(mirrored) < turn(angles) && miss(mirrored) <= miss(angles) + TIP_TOLERANCE {
            mirrored
        } else {
            angles
        }
    }

    /// The elbow moves on a sphere around the shoulder: set θ and φ, keep ψ.
    pub(super) fn drag_elbow(&mut self, elbow: Vec3) {
        let shoulder = Vec3::new(0.0, BASE_HEIGHT, 0.0);
        let d = elbow - shoulder;
        let horizontal = Vec3::new(d.x, 0.0, d.z).length();
        if horizontal > 1e-3 {
            self.angles.theta_deg = (-d.z).atan2(d.x).to_degrees();
        }
        self.angles.phi_deg = -(horizontal.atan2(d.y)).to_degrees();
        self.last_reach = Reach::Exact;
    }

    /// Chooses the other inverse-kinematics solution: the tip stays where it is and the
    /// elbow moves to the other side (nothing to solve with the slide's axes).
    pub(super) fn switch_elbow(&mut self, elbow: Elbow) {
        if self.elbow == elbow {
            return;
        }
        self.elbow = elbow;
        if !self.slide_axes {
            let tip = end_effector(self.angles, false);
            self.drag_handle(HANDLE_TIP, tip);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn dragging_the_tip_in_its_plane_over_the_base_axis_does_not_spin_the_base() {
        // The case: the tip near the base's axis, dragged across it in small steps.
        let mut robot = Robot::default();
        let start = end_effector(robot.angles, false);
        let theta = robot.angles.theta_deg.to_radians();
        let along_arm = Vec3::new(theta.cos(), 0.0, -theta.sin());
        let mut previous = robot.angles.theta_deg;
        for i in 0..=40 {
            // From in front of the axis to behind it, in the arm's plane.
            let reach = 1.5 - 3.0 * i as f32 / 40.0;
            let target = Vec3::new(0.0, start.y - 1.0, 0.0) + along_arm * reach;
            robot.drag_handle(HANDLE_TIP, target);
            let turn = wrap_degrees(robot.angles.theta_deg - previous).abs();
            assert!(
                turn < 20.0,
                "step {i}: θ jumped {turn}° to {}",
                robot.angles.theta_deg
            );
            previous = robot.angles.theta_deg;
        }
    }

    #[test]
    fn a_full_link_reads_back_as_written() {
        let link = "theta=-20&phi=45&psi=-90&shape=cyl&axes=0&sel=lower&step=3&trav=4&slide=0&elbow=down&yaw=10&pitch=20&dist=30";
        let mut robot = Robot::default();
        assert!(robot.load_state(link).is_empty());
        assert_eq!(robot.state_query(), link);
    }

    #[test]
    fn dragging_the_tip_solves_the_angles_and_reports_unreachable_targets() {
        let mut robot = Robot::default();
        let target = Vec3::new(4.0, 6.0, -3.0);
        robot.drag_handle(HANDLE_TIP, target);
        assert!((end_effector(robot.angles, false) - target).length() < 0.05);
        robot.drag_handle(HANDLE_TIP, Vec3::new(30.0, 2.0, 0.0));
        assert!(robot.report(Language::En).warns());
    }

    #[test]
    fn a_target_beyond_the_joint_limits_or_with_the_slides_axes_is_reported() {
        let warned = |robot: &Robot, key: &str| {
            let text = robot.text(Language::En).get(key).to_owned();
            robot
                .report(Language::En)
                .notices
                .iter()
                .any(|n| n.text == text)
        };
        // Next to the shoulder the elbow would fold to ψ ≈ −179°; ψ stops at −170°.
        let mut robot = Robot::default();
        let shoulder = Vec3::new(0.0, BASE_HEIGHT, 0.0);
        robot.drag_handle(HANDLE_TIP, shoulder + Vec3::new(0.1, 0.0, 0.0));
        assert_eq!(robot.last_reach, Reach::BeyondJointLimits);
        assert!(robot.angles.psi_deg >= -170.0);
        assert!(warned(&robot, "notice_joint_limits"));
        // A reachable one clears it.
        robot.drag_handle(HANDLE_TIP, Vec3::new(4.0, 6.0, -3.0));
        assert_eq!(robot.last_reach, Reach::Exact);
        assert!(!warned(&robot, "notice_joint_limits"));
        // The slide's axes: nothing is solved, and the lesson says why.
        robot.slide_axes = true;
        let before = robot.angles;
        robot.drag_handle(HANDLE_TIP, Vec3::new(2.0, 3.0, 1.0));
        assert_eq!(robot.angles, before);
        assert!(warned(&robot, "notice_slide_drag"));
        // Back to the correct axes, the advice to do so goes away.
        robot.slide_axes = false;
        robot.settle();
        assert!(!warned(&robot, "notice_slide_drag"));
    }

    #[test]
    fn switching_the_elbow_keeps_the_tip_and_mirrors_the_arm() {
        let mut robot = Robot::default();
        robot.drag_handle(HANDLE_TIP, Vec3::new(5.0, 5.0, 2.0));
        let tip = end_effector(robot.angles, false);
        let up = robot.angles;
        assert!(up.psi_deg < 0.0);
        robot.switch_elbow(Elbow::Down);
        assert!(robot.state_query().contains("elbow=down"));
        assert!(robot.angles.psi_deg > 0.0, "{:?}", robot.angles);
        assert!((robot.angles.psi_deg + up.psi_deg).abs() < 0.05);
        assert!((end_effector(robot.angles, false) - tip).length() < 0.05);
        // Dragging now solves on the chosen side.
        robot.drag_handle(HANDLE_TIP, Vec3::new(4.0, 6.0, -3.0));
        assert!(robot.angles.psi_deg > 0.0);
        assert!((end_effector(robot.angles, false) - Vec3::new(4.0, 6.0, -3.0)).length() < 0.05);
    }
}
