//! Lesson 6 — the articulated robot arm (docs/lessons.md §6), id `robot`.
//!
//! A base, a lower and an upper arm form a tree; each part's world matrix is the product of
//! the local matrices down the tree, `M_upper = R_b·T_lu·R_lu·T_uu·R_uu`, walked with a matrix
//! stack as `glPushMatrix`/`glPopMatrix` code does. The files: `state.rs` (parameters, link
//! keys — listed in README.md —, settle, the tree, dragging the joints), `report.rs` (the
//! factors, the parts' matrices, the chain on the tip, facts and notices), `scene.rs` (the
//! parts, the chain in progress, joints and handles; the views), `ui.rs` (joint controls,
//! the tree and the stack traversal), `math.rs` (pure formulas, inverse kinematics).

mod code;
mod exercises;
pub mod math;
mod report;
mod scene;
mod state;
mod ui;

use self::math::{Angles, Elbow, Reach};
pub use self::state::Shape;
use self::state::{CAMERA, CHAIN, PHI, PSI, THETA};
use crate::lesson::State;
use crate::lesson::{About, Lesson};
use crate::scene::OrbitCamera;

/// The lesson and its state.
pub struct Robot {
    angles: Angles,
    shape: Shape,
    axes: bool,
    selected: Option<usize>,
    step: usize,
    /// How many traversal steps are shown (all by default).
    trav: usize,
    slide_axes: bool,
    /// Which of the two solutions dragging the tip picks (and switching re-solves).
    elbow: Elbow,
    camera: OrbitCamera,
    /// Whether the last dragged target was out of reach (not part of the link).
    last_reach: Reach,
}

impl Default for Robot {
    fn default() -> Self {
        let mut robot = Self {
            angles: Angles {
                theta_deg: THETA.default,
                phi_deg: PHI.default,
                psi_deg: PSI.default,
            },
            shape: Shape::Box,
            axes: true,
            selected: Some(2),
            step: CHAIN.default,
            trav: usize::MAX,
            slide_axes: false,
            elbow: Elbow::Up,
            camera: CAMERA.default_camera(),
            last_reach: Reach::Exact,
        };
        // Every traversal step shown: as many as the tree has.
        robot.settle();
        robot
    }
}

impl Lesson for Robot {
    fn about(&self) -> &'static About {
        &ABOUT
    }
}

/// The lesson's id, texts, exercises and the states its tests open.
const ABOUT: About = About {
    id: "robot",
    catalog: || crate::bundled_catalog!("robot.toml"),
    exercises: exercises::SPECS,
    notable_states: include_str!("notable_states.txt"),
};
