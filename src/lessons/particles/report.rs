//! What the panel shows: the step's matrix `A` for a linear field (symbolic and numeric),
//! its eigenvalues, spectral radius and the largest stable dt; the run's step count, time
//! and energy; and notices for every input that needs words.

use glam::Mat4;

use super::field::Linearity;
use super::integrator::Integrator;
use super::linear::{
    eigenvalues, is_stable, spectral_radius, stability_limit, step_matrix, symbolic,
};
use super::run::{Stop, COMPARE_COUNT, ENERGY_SAMPLE};
use super::Particles;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::numfmt::{num, vec3};
use crate::report::{Fact, MatrixEntry, Notice, Report};

/// Where the integrators' names are in the catalog.
pub(super) fn integrator_key(integrator: Integrator) -> &'static str {
    match integrator {
        Integrator::ExplicitEuler => "integrator_euler",
        Integrator::SemiImplicitEuler => "integrator_symplectic",
        Integrator::VelocityVerlet => "integrator_verlet",
        Integrator::Rk4 => "integrator_rk4",
    }
}

/// Above this many particles the CPU path may no longer hold 60 frames per second in a
/// browser (see the lesson's text and the benchmark).
const SMOOTH_COUNT: usize = 200_000;

impl Explain for Particles {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let mut facts = self.run_facts(t);
        facts.extend(self.matrix_facts(t));
        Report {
            matrices: vec![self.step_entry(t)],
            chains: Vec::new(),
            vertex: Vec::new(),
            facts,
            notices: self.notices(t),
        }
    }
}

impl Particles {
    /// The spring constant and drag of the field when it is linear (k = 0 without a spring,
    /// c = 0 without drag), or the reason `A` is not defined.
    pub(super) fn linear_coefficients(&self, t: Text) -> Result<(f64, f64), String> {
        let field = self.config.field();
        match field.linearity() {
            Linearity::Linear | Linearity::Affine => Ok((
                field.spring.map_or(0.0, |s| f64::from(s.stiffness)),
                f64::from(field.drag.unwrap_or(0.0)),
            )),
            Linearity::NotLinear => Err(t.get("undefined_not_linear").to_owned()),
        }
    }

    /// `A`: one step of the integrator on (x, v), the same for each axis.
    pub(super) fn step_matrix(&self, t: Text) -> Result<[[f64; 2]; 2], String> {
        let (k, c) = self.linear_coefficients(t)?;
        Ok(step_matrix(
            self.config.integrator,
            k,
            c,
            f64::from(self.config.dt),
        ))
    }

    fn step_entry(&self, t: Text) -> MatrixEntry {
        let value = self.step_matrix(t).map(|a| {
            let mut m = Mat4::ZERO;
            for (r, row) in a.iter().enumerate() {
                for (c, v) in row.iter().enumerate() {
                    m.col_mut(c)[r] = *v as f32;
                }
            }
            m
        });
        let cells = symbolic(self.config.integrator);
        let pad = |r: usize, c: usize| {
            if r < 2 && c < 2 {
                cells[r][c]
            } else {
                ""
            }
        };
        let name = t.fill(
            "matrix_step",
            &[(
                "integrator",
                t.get(integrator_key(self.config.integrator)).to_owned(),
            )],
        );
        MatrixEntry::new("A", name, "A(k, c, h)", value)
            .with_cells([0, 1, 2, 3].map(|r| [0, 1, 2, 3].map(|c| pad(r, c))))
            .with_size(2)
    }

    /// λ₁, λ₂, ρ(A) and the largest stable dt, when `A` is defined.
    fn matrix_facts(&self, t: Text) -> Vec<Fact> {
        let Ok(a) = self.step_matrix(t) else {
            return Vec::new();
        };
        let Ok((k, c)) = self.linear_coefficients(t) else {
            return Vec::new();
        };
        let [l1, l2] = eigenvalues(&a);
        let complex = |re: f64, im: f64| {
            if im.abs() < 1e-12 {
                num(re as f32, 4)
            } else {
                let sign = if im < 0.0 { "−" } else { "+" };
                format!("{} {sign} {}i", num(re as f32, 4), num(im.abs() as f32, 4))
            }
        };
        let rho = spectral_radius(&a);
        let verdict = if rho > 1.0 + 1e-9 {
            t.get("rho_grows")
        } else if rho < 1.0 - 1e-9 {
            t.get("rho_shrinks")
        } else if is_stable(&a) {
            t.get("rho_bounded")
        } else {
            t.get("rho_defective")
        };
        let mut facts = vec![
            Fact::new(
                t.get("fact_eigenvalues"),
                format!("{}, {}", complex(l1.re, l1.im), complex(l2.re, l2.im)),
            ),
            Fact::new(
                t.get("fact_spectral_radius"),
                format!("{} — {verdict}", num(rho as f32, 6)),
            ),
        ];
        facts.push(Fact::new(
            t.get("fact_stability_limit"),
            match stability_limit(self.config.integrator, k, c) {
                Some(h) if h.is_finite() => format!("dt < {}", num(h as f32, 4)),
                Some(_) => t.get("stable_always").to_owned(),
                None => t.get("stable_never").to_owned(),
            },
        ));
        facts
    }

    /// The integrator, steps and time, particles, energy and its drift, the tracked one.
    fn run_facts(&self, t: Text) -> Vec<Fact> {
        let run = &self.run;
        let mut facts = vec![
            Fact::new(
                t.get("fact_integrator"),
                t.get(integrator_key(self.config.integrator)),
            ),
            Fact::new(
                t.get("fact_steps"),
                format!(
                    "{} · t = {} s",
                    run.steps,
                    num(run.steps as f32 * self.config.dt, 3)
                ),
            ),
            Fact::new(t.get("fact_count"), self.config.count.to_string()),
            Fact::new(
                t.get("fact_stepped_on"),
                if run.gpu_start.is_some() {
                    t.fill(
                        "stepped_on_gpu",
                        &[("followed", run.cloud.len().to_string())],
                    )
                } else {
                    t.get("stepped_on_cpu").to_owned()
                },
            ),
        ];
        if let Some(last) = run.energy.points.last() {
            facts.push(Fact::new(t.get("fact_energy"), num(last[1] as f32, 4)));
        }
        if let Some(drift) = run.energy_drift() {
            facts.push(Fact::new(
                t.get("fact_energy_drift"),
                format!("{} %", num((drift * 100.0) as f32, 3)),
            ));
        }
        if let Some((x, v)) = run.particle(self.track) {
            facts.push(Fact::new(
                t.fill("fact_tracked", &[("index", self.track.to_string())]),
                format!("x = {}, v = {}", vec3(x, 3), vec3(v, 3)),
            ));
        }
        facts
    }

    fn notices(&self, t: Text) -> Vec<Notice> {
        let mut notices = Vec::new();
        let config = &self.config;
        let run = &self.run;
        if let Some(stop) = run.stop {
            let (key, step) = match stop {
                Stop::NonFinite { step } => ("notice_non_finite", step),
                Stop::Runaway { step } => ("notice_runaway", step),
            };
            notices.push(Notice::warning(t.fill(
                key,
                &[("step", step.to_string()), ("good", run.steps.to_string())],
            )));
        }
        if run.pending() > 0 {
            notices.push(Notice::info(t.fill(
                "notice_catching_up",
                &[
                    ("done", run.steps.to_string()),
                    ("total", run.target_steps().to_string()),
                ],
            )));
        }
        if config.dt <= 0.0 {
            notices.push(Notice::info(t.get("notice_dt_zero")));
        }
        if config.count == 0 {
            notices.push(Notice::info(t.get("notice_no_particles")));
        } else if config.count > SMOOTH_COUNT && run.gpu_start.is_none() {
            notices.push(Notice::info(t.fill(
                "notice_many_particles",
                &[("count", SMOOTH_COUNT.to_string())],
            )));
        }
        if config.field().softening_guard_active() {
            notices.push(Notice::info(t.get("notice_softening_guard")));
        }
        if let Ok(a) = self.step_matrix(t) {
            if spectral_radius(&a) > 1.0 + 1e-9 && config.dt > 0.0 {
                notices.push(Notice::warning(t.get("notice_energy_grows")));
            }
        }
        if config
            .vortex
            .is_some_and(|(_, axis, _)| axis.length_squared() < 1e-12)
        {
            notices.push(Notice::info(t.get("notice_vortex_axis_zero")));
        }
        if config.emitter_direction.length_squared() < 1e-12 && config.emitter_speed > 0.0 {
            notices.push(Notice::info(t.get("notice_emitter_direction_zero")));
        }
        if config.compare {
            notices.push(Notice::info(t.fill(
                "notice_compare",
                &[
                    ("count", config.count.min(COMPARE_COUNT).to_string()),
                    ("sample", ENERGY_SAMPLE.to_string()),
                ],
            )));
        }
        if !run.exact {
            notices.push(Notice::info(t.get("notice_not_exact")));
        }
        notices
    }
}
