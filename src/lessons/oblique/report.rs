//! What the panel shows: H_x(θ) and H(θ, φ), M_orth, S and T of the view volume, the two
//! routes to the oblique image (along the projectors, and M_orth·H), the general
//! P = M_orth·S·T·H, the chain on the followed corner, the projector direction, and a notice
//! for each flat angle.

use super::math::{
    project_along, projector_direction, projector_plane_angle_deg, shear, shear_x, Degenerate,
};
use super::state::{CHAIN, VIEW_VOLUME};
use super::Oblique;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::lessons::ortho::math::{m_orth, to_centre, to_cube};
use crate::lessons::ortho::report::{m_orth_entry, scale_entry, translation_entry};
use crate::numfmt::{num, vec3};
use crate::report::{
    partial_product, vertex_stages, Fact, MatrixEntry, MatrixValue, Notice, Report,
};

/// The chain's factors, left to right as written.
const FACTOR_IDS: [&str; 4] = ["M_orth", "S", "T", "H"];

impl Explain for Oblique {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let h = shear(self.theta(), self.phi()).map_err(|d| undefined(t, d));
        let s = to_cube(&VIEW_VOLUME).map_err(|_| String::new());
        let factors = [Ok(m_orth()), s, Ok(to_centre(&VIEW_VOLUME)), h];
        let matrices = self.matrices(t, &factors);
        let (name, vertex) = self.tracked_vertex();
        let chain = CHAIN.entry(t, self.step, &FACTOR_IDS, name);
        let stages = vertex_stages(&chain, &factors, vertex.extend(1.0), "");
        let mut facts = Vec::new();
        let mut notices = Vec::new();
        match projector_direction(self.theta(), self.phi()) {
            Ok(d) => {
                facts.push(Fact::new(t.get("fact_direction"), vec3(d, 3)));
                facts.push(Fact::new(
                    t.get("fact_receding"),
                    num(d.truncate().length(), 3),
                ));
                facts.push(Fact::new(
                    "cot θ, cot φ",
                    format!("{}, {}", num(d.x, 3), num(d.y, 3)),
                ));
                facts.push(Fact::new(
                    t.get("fact_beta"),
                    format!("{}°", num(projector_plane_angle_deg(d), 2)),
                ));
            }
            Err(d) => {
                let angle = if d == Degenerate::ThetaFlat {
                    "θ"
                } else {
                    "φ"
                };
                notices.push(Notice::warning(
                    t.fill("notice_flat", &[("angle", angle.to_owned())]),
                ));
            }
        }
        if (self.theta_deg - 90.0).abs() < 0.01 && (self.phi_deg - 90.0).abs() < 0.01 {
            notices.push(Notice::info(t.get("notice_orthographic")));
        }
        Report {
            matrices,
            chains: vec![chain],
            vertex: stages,
            facts,
            notices,
        }
    }
}

impl Oblique {
    /// H_x, H, the chain's factors M_orth, S, T, route B (M_orth·H), route A (along the
    /// projectors) and the general P; `factors` are the chain's values, H last.
    fn matrices(&self, t: Text, factors: &[MatrixValue; 4]) -> Vec<MatrixEntry> {
        let [m_orth_value, s, translation, h] = factors.clone();
        let along = projector_direction(self.theta(), self.phi())
            .map_err(|d| undefined(t, d))
            .and_then(|d| project_along(d).ok_or_else(String::new));
        vec![
            MatrixEntry::new(
                "H_x",
                t.get("matrix_shear_x"),
                "H_x(θ)",
                shear_x(self.theta()).map_err(|d| undefined(t, d)),
            )
            .with_cells([
                ["1", "cot θ", "0", "0"],
                ["0", "1", "0", "0"],
                ["0", "0", "1", "0"],
                ["0", "0", "0", "1"],
            ]),
            MatrixEntry::new("H", t.get("matrix_shear"), "H(θ, φ)", h.clone()).with_cells([
                ["1", "0", "−cot θ", "0"],
                ["0", "1", "−cot φ", "0"],
                ["0", "0", "1", "0"],
                ["0", "0", "0", "1"],
            ]),
            m_orth_entry(t, m_orth_value),
            scale_entry(t, s),
            translation_entry(t, translation),
            MatrixEntry::new(
                "M_orth·H",
                t.get("matrix_route_b"),
                "M_orth · H(θ, φ)",
                h.map(|h| m_orth() * h),
            ),
            MatrixEntry::new("Q_d", t.get("matrix_route_a"), "p − (p_z/d_z)·d", along),
            MatrixEntry::new(
                "P",
                t.get("matrix_general"),
                "M_orth·S·T·H(θ, φ)",
                partial_product(factors, 4),
            ),
        ]
    }
}

/// Why a matrix with cot θ or cot φ is undefined.
fn undefined(t: Text, d: Degenerate) -> String {
    match d {
        Degenerate::ThetaFlat => t.get("undefined_theta").to_owned(),
        Degenerate::PhiFlat => t.get("undefined_phi").to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::super::state::{PHI, THETA};
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn flat_angles_explain_and_keep_the_last_picture() {
        for state in ["theta=0", "phi=180", "theta=180&phi=0"] {
            let mut lesson = Oblique::default();
            lesson.load_state(state);
            let report = lesson.report(Language::En);
            assert!(report.warns(), "{state}");
            assert!(report.matrix("H").is_some_and(|m| m.value.is_err()));
            assert_eq!(
                lesson.picture_angles(),
                (
                    crate::math::typed(THETA.default),
                    crate::math::typed(PHI.default)
                )
            );
            assert!(lesson
                .scene(Language::En)
                .meshes
                .iter()
                .all(|m| m.world_from_object.is_finite()));
        }
    }

    #[test]
    fn route_a_and_route_b_are_the_same_matrix_in_the_panel() {
        let lesson = Oblique::default();
        let report = lesson.report(Language::Pt);
        let a = report.defined_matrix("Q_d").expect("defined");
        let b = report.defined_matrix("M_orth·H").expect("defined");
        assert!(a.abs_diff_eq(b, 1e-5));
    }

    #[test]
    fn a_typed_angle_is_the_angle_used_near_a_steep_cotangent() {
        // phi = 179.9 in a link: −cot 179.9° = 572.9572. Kept in f32 the angle is 179.899994
        // and H would show 572.922 — a difference the lesson prints.
        let mut lesson = Oblique::default();
        assert!(lesson.load_state("theta=0.5&phi=179.9").is_empty());
        let report = lesson.report(Language::En);
        let h = report
            .matrices
            .iter()
            .find(|m| m.id == "H")
            .and_then(|m| m.value.as_ref().ok().copied())
            .expect("H is defined");
        let want = -(90.0_f64 - 179.9).to_radians().tan();
        let got = f64::from(h.z_axis.y);
        assert!(
            (got - want).abs() < 1e-3,
            "H[1][2] = {got}, −cot 179.9° = {want}"
        );
    }
}
