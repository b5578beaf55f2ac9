//! The articulated robot arm (docs/lessons.md §6): a base turning about y (θ), a lower arm on
//! the base turning about z (φ), an upper arm on the lower arm turning about z (ψ).
//!
//! `M_base = R_b`, `M_lower = R_b · T_lu · R_lu`, `M_upper = R_b · T_lu · R_lu · T_uu · R_uu`.
//! The lecture's code rotates all three parts about (0, 1, 0); that is a slip — about y the
//! arms only twist around themselves. The arms of the classic robot.c bend about z.

use glam::{Mat4, Vec3};

pub const BASE_HEIGHT: f32 = 2.0;
pub const BASE_RADIUS: f32 = 1.0;
pub const LOWER_LENGTH: f32 = 5.0;
pub const LOWER_WIDTH: f32 = 0.5;
pub const UPPER_LENGTH: f32 = 5.0;
pub const UPPER_WIDTH: f32 = 0.3;

/// Joint angles in degrees (as in links and sliders).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angles {
    pub theta_deg: f32,
    pub phi_deg: f32,
    pub psi_deg: f32,
}

/// The five factors of `M_upper`, left to right: R_b, T_lu, R_lu, T_uu, R_uu. With
/// `slide_axes` the arms turn about y as on the slide.
pub fn factors(angles: Angles, slide_axes: bool) -> [Mat4; 5] {
    let arm = |deg: f32| {
        if slide_axes {
            Mat4::from_rotation_y(deg.to_radians())
        } else {
            Mat4::from_rotation_z(deg.to_radians())
        }
    };
    [
        Mat4::from_rotation_y(angles.theta_deg.to_radians()),
        Mat4::from_translation(Vec3::new(0.0, BASE_HEIGHT, 0.0)),
        arm(angles.phi_deg),
        Mat4::from_translation(Vec3::new(0.0, LOWER_LENGTH, 0.0)),
        arm(angles.psi_deg),
    ]
}

/// `[M_base, M_lower, M_upper]`.
pub fn part_matrices(angles: Angles, slide_axes: bool) -> [Mat4; 3] {
    let [r_b, t_lu, r_lu, t_uu, r_uu] = factors(angles, slide_axes);
    let base = r_b;
    let lower = base * t_lu * r_lu;
    let upper = lower * t_uu * r_uu;
    [base, lower, upper]
}

/// The end effector: the upper arm's tip, `M_upper · (0, L_upper, 0, 1)`.
pub fn end_effector(angles: Angles, slide_axes: bool) -> Vec3 {
    part_matrices(angles, slide_axes)[2].transform_point3(Vec3::new(0.0, UPPER_LENGTH, 0.0))
}

/// The elbow (the lower arm's tip).
pub fn elbow(angles: Angles) -> Vec3 {
    part_matrices(angles, false)[1].transform_point3(Vec3::new(0.0, LOWER_LENGTH, 0.0))
}

/// The same end effector by plane trigonometry, without matrices: the arm moves in a
/// vertical plane turned by θ about y.
pub fn end_effector_by_formula(angles: Angles) -> Vec3 {
    let (t, p, s) = (
        angles.theta_deg.to_radians(),
        angles.phi_deg.to_radians(),
        angles.psi_deg.to_radians(),
    );
    // In the arm's plane (before θ): a rotation about z by φ sends +y to (−sin φ, cos φ).
    let reach = -LOWER_LENGTH * p.sin() - UPPER_LENGTH * (p + s).sin();
    let height = BASE_HEIGHT + LOWER_LENGTH * p.cos() + UPPER_LENGTH * (p + s).cos();
    // Then θ about y: (x, y, z) → (x cos θ + z sin θ, y, −x sin θ + z cos θ), with z = 0.
    Vec3::new(reach * t.cos(), height, -reach * t.sin())
}

/// Why a target cannot be reached exactly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reach {
    Exact,
    /// Farther than both arms stretched: the arm points at the target.
    TooFar,
    /// Closer to the shoulder than the arms can fold: the closest pose is used.
    TooClose,
    /// Solvable, but the pose needs a joint beyond its limits (the lesson's sliders):
    /// the angles are clamped and the tip stops short.
    BeyondJointLimits,
    /// With the slide's axes (all three about y) the arm cannot bend, so no angles move
    /// the tip: nothing is solved.
    SlideAxes,
}

/// Which of the two poses that reach a target: the two arms and the line shoulder → target
/// form a triangle, and the elbow can sit on either side of that line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Elbow {
    /// ψ ≤ 0 in the convention above (the elbow above the line for a target ahead).
    Up,
    /// ψ ≥ 0: the mirror pose.
    Down,
}

/// Two-link inverse kinematics: angles that put the end effector at `target`, or the closest
/// reachable pose, with the elbow on the chosen side.
/// An angle in degrees brought into [−180°, 180°).
pub fn wrap_degrees(deg: f32) -> f32 {
    (deg + 180.0).rem_euclid(360.0) - 180.0
}

pub fn inverse_kinematics(target: Vec3, current: Angles, elbow: Elbow) -> (Angles, Reach) {
    let r = Vec3::new(target.x, 0.0, target.z).length();
    // θ turns the arm's plane towards the target: x = r cos θ, z = −r sin θ (see the formula).
    let theta = if r > 1e-4 {
        (-target.z).atan2(target.x).to_degrees()
    } else {
        current.theta_deg
    };
    // In that plane, with angles measured from +y towards the reach: a1 = −φ, a2 = −ψ.
    let h = target.y - BASE_HEIGHT;
    let (l1, l2) = (LOWER_LENGTH, UPPER_LENGTH);
    let d = (r * r + h * h).sqrt();
    let (d_used, reach) = if d > l1 + l2 {
        (l1 + l2, Reach::TooFar)
    } else if d < (l1 - l2).abs() {
        ((l1 - l2).abs(), Reach::TooClose)
    } else {
        (d, Reach::Exact)
    };
    let bend = ((d_used * d_used - l1 * l1 - l2 * l2) / (2.0 * l1 * l2))
        .clamp(-1.0, 1.0)
        .acos();
    let a2 = match elbow {
        Elbow::Up => bend,
        Elbow::Down => -bend,
    };
    let a1 = r.atan2(h) - (l2 * a2.sin()).atan2(l1 + l2 * a2.cos());
    (
        Angles {
            theta_deg: wrap_degrees(theta),
            phi_deg: wrap_degrees(-a1.to_degrees()),
            psi_deg: wrap_degrees(-a2.to_degrees()),
        },
        reach,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn straight_up_reaches_the_sum_of_the_heights() {
        let up = Angles {
            theta_deg: 0.0,
            phi_deg: 0.0,
            psi_deg: 0.0,
        };
        assert!((end_effector(up, false) - Vec3::new(0.0, 12.0, 0.0)).length() < 1e-5);
    }

    #[test]
    fn the_slides_axes_only_twist_the_arms() {
        let bent = Angles {
            theta_deg: 0.0,
            phi_deg: 40.0,
            psi_deg: -70.0,
        };
        // About y the tip never leaves the vertical axis: nothing bends.
        assert!((end_effector(bent, true) - Vec3::new(0.0, 12.0, 0.0)).length() < 1e-4);
        assert!((end_effector(bent, false) - Vec3::new(0.0, 12.0, 0.0)).length() > 1.0);
    }

    proptest! {
        #[test]
        fn matrices_and_formula_agree(t in -180.0f32..180.0, p in -170.0f32..170.0, s in -170.0f32..170.0) {
            let angles = Angles { theta_deg: t, phi_deg: p, psi_deg: s };
            let by_matrices = end_effector(angles, false);
            let by_formula = end_effector_by_formula(angles);
            prop_assert!((by_matrices - by_formula).length() < 1e-3, "{by_matrices} vs {by_formula}");
            // The product is the factors multiplied one by one.
            let [a, b, c, d, e] = factors(angles, false);
            let upper = part_matrices(angles, false)[2];
            prop_assert!(upper.abs_diff_eq(a * (b * (c * (d * e))), 1e-4));
        }

        #[test]
        fn inverse_kinematics_reaches_reachable_targets(t in -170.0f32..170.0, p in -80.0f32..80.0, s in -150.0f32..-10.0, far in 3.0f32..9.5) {
            let pose = Angles { theta_deg: t, phi_deg: p, psi_deg: s };
            // A target off the vertical axis (θ is then determined).
            let mut target = end_effector(pose, false);
            if Vec3::new(target.x, 0.0, target.z).length() < 0.5 {
                target = Vec3::new(far, BASE_HEIGHT + 1.0, 0.0);
            }
            for elbow in [Elbow::Up, Elbow::Down] {
                let (solved, reach) = inverse_kinematics(target, pose, elbow);
                prop_assert_eq!(reach, Reach::Exact);
                prop_assert!((end_effector(solved, false) - target).length() < 2e-3, "{:?} -> {}", solved, end_effector(solved, false));
                // The elbow is on the chosen side: ψ ≤ 0 up, ψ ≥ 0 down.
                match elbow {
                    Elbow::Up => prop_assert!(solved.psi_deg <= 1e-3, "{:?}", solved),
                    Elbow::Down => prop_assert!(solved.psi_deg >= -1e-3, "{:?}", solved),
                }
            }
            // The two poses are mirror images about the line shoulder → target.
            let (up, _) = inverse_kinematics(target, pose, Elbow::Up);
            let (down, _) = inverse_kinematics(target, pose, Elbow::Down);
            prop_assert!((up.psi_deg + down.psi_deg).abs() < 1e-2, "{:?} {:?}", up, down);
        }
    }

    #[test]
    fn unreachable_targets_are_reported() {
        let start = Angles {
            theta_deg: 0.0,
            phi_deg: 0.0,
            psi_deg: 0.0,
        };
        let (pose, reach) = inverse_kinematics(Vec3::new(20.0, 2.0, 0.0), start, Elbow::Up);
        assert_eq!(reach, Reach::TooFar);
        let tip = end_effector(pose, false);
        // Stretched towards the target.
        assert!((tip - Vec3::new(0.0, BASE_HEIGHT, 0.0)).length() > 9.99);
        assert!(tip.x > 9.9);
        // Equal arms fold all the way back: the shoulder itself is reachable.
        let shoulder = Vec3::new(0.0, BASE_HEIGHT, 0.0);
        let (pose, reach) = inverse_kinematics(shoulder, start, Elbow::Up);
        assert_eq!(reach, Reach::Exact);
        assert!((end_effector(pose, false) - shoulder).length() < 1e-3);
    }
}
