//! One particle followed through the stages of one step, for the lesson to draw.
//!
//! The stages recompute `integrator::advance` with the same operations in the same order, so
//! the last stage is bit for bit what `Cloud::step` gives that particle.

use glam::Vec3;

use super::field::Field;
use super::integrator::Integrator;

/// One intermediate state of a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    /// Catalog key of the stage's name, e.g. "stage_euler_x".
    pub label: &'static str,
    /// What was computed, as a formula.
    pub formula: &'static str,
    /// Position at this stage.
    pub position: Vec3,
    /// Velocity at this stage.
    pub velocity: Vec3,
    /// The acceleration the method samples at this state, if it samples one here.
    pub acceleration: Option<Vec3>,
}

fn stage(label: &'static str, formula: &'static str, position: Vec3, velocity: Vec3) -> Stage {
    Stage {
        label,
        formula,
        position,
        velocity,
        acceleration: None,
    }
}

fn sampled(mut stage: Stage, acceleration: Vec3) -> Stage {
    stage.acceleration = Some(acceleration);
    stage
}

/// The stages of one step of `integrator` from (x, v): the start, each intermediate state, the
/// result, and "stage_ground" if the floor changed it.
///
/// RK4's stages k1..k3 are the states where the next slope is sampled (x + ½h·k1, x + ½h·k2,
/// x + h·k3); stage k4 is where slope k4 alone would lead in a full step; the combination is the
/// weighted mean (k1 + 2k2 + 2k3 + k4)/6.
pub fn trace_step(field: &Field, integrator: Integrator, dt: f32, x: Vec3, v: Vec3) -> Vec<Stage> {
    let a = |x, v| field.acceleration(x, v);
    let h = dt;
    let start = stage("stage_start", "(x, v)", x, v);
    let mut stages = match integrator {
        Integrator::ExplicitEuler => {
            let a0 = a(x, v);
            let x1 = x + v * h;
            vec![
                sampled(start, a0),
                stage("stage_euler_x", "x ← x + h·v", x1, v),
                stage("stage_euler_v", "v ← v + h·a(x, v)", x1, v + a0 * h),
            ]
        }
        Integrator::SemiImplicitEuler => {
            let a0 = a(x, v);
            let v1 = v + a0 * h;
            vec![
                sampled(start, a0),
                stage("stage_symplectic_v", "v ← v + h·a(x, v)", x, v1),
                stage("stage_symplectic_x", "x ← x + h·v", x + v1 * h, v1),
            ]
        }
        Integrator::VelocityVerlet => {
            let a0 = a(x, v);
            let x1 = x + v * h + a0 * (0.5 * h * h);
            let predicted = v + a0 * h;
            let a1 = a(x1, predicted);
            vec![
                sampled(start, a0),
                stage("stage_verlet_x", "x ← x + h·v + ½h²·a0", x1, v),
                sampled(
                    stage("stage_verlet_predict", "v* = v + h·a0", x1, predicted),
                    a1,
                ),
                stage(
                    "stage_verlet_v",
                    "v ← v + ½h·(a0 + a(x, v*))",
                    x1,
                    v + (a0 + a1) * (0.5 * h),
                ),
            ]
        }
        Integrator::Rk4 => rk4_stages(&a, start, h),
    };
    if let (Some(ground), Some(&last)) = (field.ground, stages.last()) {
        let (y, vy) = ground.apply(last.position.y, last.velocity.y);
        if (y, vy) != (last.position.y, last.velocity.y) {
            let position = Vec3::new(last.position.x, y, last.position.z);
            let velocity = Vec3::new(last.velocity.x, vy, last.velocity.z);
            stages.push(stage(
                "stage_ground",
                "y ← h_ground; vy ← −e·vy",
                position,
                velocity,
            ));
        }
    }
    stages
}

fn rk4_stages(a: &impl Fn(Vec3, Vec3) -> Vec3, start: Stage, h: f32) -> Vec<Stage> {
    let (x, v) = (start.position, start.velocity);
    let half = 0.5 * h;
    let k1 = a(x, v);
    let (x2, v2) = (x + v * half, v + k1 * half);
    let k2 = a(x2, v2);
    let (x3, v3) = (x + v2 * half, v + k2 * half);
    let k3 = a(x3, v3);
    let (x4, v4) = (x + v3 * h, v + k3 * h);
    let k4 = a(x4, v4);
    let weight = h * (1.0 / 6.0);
    vec![
        sampled(start, k1),
        sampled(stage("stage_rk4_k1", "x + ½h·k1", x2, v2), k2),
        sampled(stage("stage_rk4_k2", "x + ½h·k2", x3, v3), k3),
        sampled(stage("stage_rk4_k3", "x + h·k3", x4, v4), k4),
        stage("stage_rk4_k4", "x + h·k4", x + v4 * h, v + k4 * h),
        stage(
            "stage_rk4_combine",
            "x + h·(k1 + 2k2 + 2k3 + k4)/6",
            x + (v + v2 * 2.0 + v3 * 2.0 + v4) * weight,
            v + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * weight,
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::super::cloud::Cloud;
    use super::super::field::{Attractor, Ground, Spring, Vortex};
    use super::*;

    fn field() -> Field {
        Field {
            gravity: Some(Vec3::new(0.0, -9.8, 0.0)),
            attractors: vec![Attractor {
                position: Vec3::X,
                strength: 2.0,
                softening: 0.1,
            }],
            vortex: Some(Vortex {
                center: Vec3::ZERO,
                axis: Vec3::Y,
                strength: 1.0,
            }),
            drag: Some(0.4),
            spring: Some(Spring {
                anchor: Vec3::ZERO,
                stiffness: 2.0,
            }),
            ground: Some(Ground {
                height: 0.0,
                restitution: 0.5,
            }),
        }
    }

    #[test]
    fn last_stage_is_what_the_cloud_step_gives() {
        let field = field();
        // One particle high up, one that lands on the floor during the step.
        for (x, v) in [
            (Vec3::new(0.3, 2.0, -0.4), Vec3::new(0.5, 1.0, 0.0)),
            (Vec3::new(0.2, 0.01, 0.1), Vec3::new(0.0, -3.0, 0.2)),
        ] {
            for integrator in Integrator::ALL {
                let stages = trace_step(&field, integrator, 0.02, x, v);
                let mut cloud = Cloud::from_states(&[(x, v)]);
                cloud.step(&field, integrator, 0.02, 1);
                let Some(last) = stages.last() else {
                    panic!("no stages")
                };
                assert_eq!(Some(last.position), cloud.position(0), "{integrator:?}");
                assert_eq!(Some(last.velocity), cloud.velocity(0), "{integrator:?}");
                assert_eq!(stages.first().map(|s| s.label), Some("stage_start"));
            }
        }
    }

    #[test]
    fn stage_lists_name_each_method_and_the_ground_only_when_it_acts() {
        let field = field();
        let labels = |integrator, x| -> Vec<&str> {
            trace_step(&field, integrator, 0.02, x, Vec3::new(0.0, -3.0, 0.0))
                .iter()
                .map(|s| s.label)
                .collect()
        };
        let high = Vec3::Y * 3.0;
        assert_eq!(
            labels(Integrator::ExplicitEuler, high),
            ["stage_start", "stage_euler_x", "stage_euler_v"]
        );
        assert_eq!(
            labels(Integrator::SemiImplicitEuler, high),
            ["stage_start", "stage_symplectic_v", "stage_symplectic_x"]
        );
        assert_eq!(
            labels(Integrator::VelocityVerlet, high),
            [
                "stage_start",
                "stage_verlet_x",
                "stage_verlet_predict",
                "stage_verlet_v"
            ]
        );
        assert_eq!(
            labels(Integrator::Rk4, high),
            [
                "stage_start",
                "stage_rk4_k1",
                "stage_rk4_k2",
                "stage_rk4_k3",
                "stage_rk4_k4",
                "stage_rk4_combine"
            ]
        );
        assert_eq!(
            labels(Integrator::ExplicitEuler, Vec3::Y * 0.01).last(),
            Some(&"stage_ground")
        );
    }

    #[test]
    fn explicit_euler_moves_with_the_old_velocity_and_symplectic_with_the_new() {
        let field = Field {
            gravity: Some(Vec3::NEG_Y),
            ..Field::default()
        };
        let euler = trace_step(&field, Integrator::ExplicitEuler, 0.5, Vec3::ZERO, Vec3::X);
        let symplectic = trace_step(
            &field,
            Integrator::SemiImplicitEuler,
            0.5,
            Vec3::ZERO,
            Vec3::X,
        );
        assert_eq!(
            euler.get(2).map(|s| s.position),
            Some(Vec3::new(0.5, 0.0, 0.0))
        );
        assert_eq!(
            symplectic.get(2).map(|s| s.position),
            Some(Vec3::new(0.5, -0.25, 0.0))
        );
    }
}
