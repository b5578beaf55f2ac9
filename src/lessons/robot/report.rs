//! What the panel shows: the five factors of M_upper spelled out, the parts' world matrices,
//! the chain M_upper · tip, the tip by the matrices and by the closed formula, and notices
//! for the slide's axes and for targets the arm cannot reach.

use glam::Vec4;

use super::math::{end_effector, end_effector_by_formula, part_matrices, Reach, UPPER_LENGTH};
use super::state::{CHAIN, FACTOR_IDS};
use super::Robot;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::numfmt::vec3;
use crate::report::{vertex_stages, Fact, MatrixEntry, Notice, Report};

impl Explain for Robot {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let mut matrices = self.factor_entries(t);
        matrices.extend(self.part_entries(t));
        let chain = CHAIN.entry(t, self.step, &FACTOR_IDS, t.get("tip_name"));
        let tip = Vec4::new(0.0, UPPER_LENGTH, 0.0, 1.0);
        let vertex = vertex_stages(&chain, &self.factor_values(), tip, "");
        Report {
            matrices,
            chains: vec![chain],
            vertex,
            facts: self.tip_facts(t),
            notices: self.notices(t),
        }
    }
}

impl Robot {
    /// `R_b`, `T_lu`, `R_lu`, `T_uu`, `R_uu` with their symbolic cells (the arms about y
    /// with the slide's axes, about z otherwise).
    fn factor_entries(&self, t: Text) -> Vec<MatrixEntry> {
        let arm_axis = if self.slide_axes { 'y' } else { 'z' };
        let cells = [
            rotation_cells('y', "θ"),
            translation_y_cells("h_base"),
            rotation_cells(arm_axis, "φ"),
            translation_y_cells("h_lower"),
            rotation_cells(arm_axis, "ψ"),
        ];
        let names = [
            "factor_base",
            "factor_to_shoulder",
            "factor_lower",
            "factor_to_elbow",
            "factor_upper",
        ];
        let (r_phi, r_psi) = if self.slide_axes {
            ("R_y(φ)", "R_y(ψ)")
        } else {
            ("R_z(φ)", "R_z(ψ)")
        };
        let symbolic = [
            "R_y(θ)",
            "T(0, h_base, 0)",
            r_phi,
            "T(0, h_lower, 0)",
            r_psi,
        ];
        FACTOR_IDS
            .iter()
            .zip(names)
            .zip(symbolic)
            .zip(cells)
            .zip(self.factor_values())
            .map(|((((id, name), symbolic), cells), value)| MatrixEntry {
                symbolic_cells: Some(cells),
                ..MatrixEntry::new(*id, t.get(name), symbolic, value)
            })
            .collect()
    }

    /// `M_base`, `M_lower`, `M_upper`: each part's world matrix.
    fn part_entries(&self, t: Text) -> [MatrixEntry; 3] {
        let [m_base, m_lower, m_upper] = part_matrices(self.angles, self.slide_axes);
        [
            MatrixEntry::new("M_base", t.get("matrix_base"), "R_b", Ok(m_base)),
            MatrixEntry::new(
                "M_lower",
                t.get("matrix_lower"),
                "R_b·T_lu·R_lu",
                Ok(m_lower),
            ),
            MatrixEntry::new(
                "M_upper",
                t.get("matrix_upper"),
                "R_b·T_lu·R_lu·T_uu·R_uu",
                Ok(m_upper),
            ),
        ]
    }

    /// The tip by the matrices and (with the correct axes) by the closed formula.
    fn tip_facts(&self, t: Text) -> Vec<Fact> {
        let by_matrices = end_effector(self.angles, self.slide_axes);
        let mut facts = vec![Fact::new(t.get("fact_tip_matrices"), vec3(by_matrices, 3))];
        if !self.slide_axes {
            facts.push(Fact::new(
                t.get("fact_tip_formula"),
                vec3(end_effector_by_formula(self.angles), 3),
            ));
        }
        facts
    }

    /// The slide's erratum, its axes when used, and why a dragged target was not reached.
    fn notices(&self, t: Text) -> Vec<Notice> {
        let mut notices = vec![Notice::info(t.get("notice_erratum"))];
        if self.slide_axes {
            notices.push(Notice::warning(t.get("notice_slide_axes")));
        }
        let reach = match self.last_reach {
            Reach::Exact => None,
            Reach::TooFar => Some("notice_too_far"),
            Reach::TooClose => Some("notice_too_close"),
            Reach::BeyondJointLimits => Some("notice_joint_limits"),
            Reach::SlideAxes => Some("notice_slide_drag"),
        };
        if let Some(key) = reach {
            notices.push(Notice::warning(t.get(key)));
        }
        notices
    }
}

/// The symbolic cells of a rotation by `angle` about y or (any other axis) z.
fn rotation_cells(axis: char, angle: &str) -> [[String; 4]; 4] {
    let (c, s, ms) = (
        format!("cos {angle}"),
        format!("sin {angle}"),
        format!("−sin {angle}"),
    );
    let z = || "0".to_owned();
    let o = || "1".to_owned();
    match axis {
        'y' => [
            [c.clone(), z(), s, z()],
            [z(), o(), z(), z()],
            [ms, z(), c, z()],
            [z(), z(), z(), o()],
        ],
        _ => [
            [c.clone(), ms, z(), z()],
            [s, c, z(), z()],
            [z(), z(), o(), z()],
            [z(), z(), z(), o()],
        ],
    }
}

/// The symbolic cells of a translation by `name` along y.
fn translation_y_cells(name: &str) -> [[String; 4]; 4] {
    let cell = |r: usize, c: usize| {
        if r == c {
            "1".to_owned()
        } else if r == 1 && c == 3 {
            name.to_owned()
        } else {
            "0".to_owned()
        }
    };
    std::array::from_fn(|r| std::array::from_fn(|c| cell(r, c)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;

    use crate::report::partial_product;

    #[test]
    fn the_tree_and_the_formulas_give_the_same_matrices() {
        let robot = Robot::default();
        let tree = robot.tree();
        let [base, lower, upper] = part_matrices(robot.angles, false);
        for (name, m) in [("base", base), ("lower", lower), ("upper", upper)] {
            assert!(
                tree.world_of(name).is_some_and(|w| w.abs_diff_eq(m, 1e-5)),
                "{name}"
            );
        }
        let report = robot.report(Language::Pt);
        let factors = report.chain_factors(&report.chains[0]);
        assert!(partial_product(&factors, 5).is_ok_and(|p| p.abs_diff_eq(upper, 1e-5)));
        // The tracked tip after all factors is the end effector.
        let tip = report
            .vertex
            .last()
            .and_then(|s| s.divided)
            .expect("defined");
        assert!((tip - end_effector(robot.angles, false)).length() < 1e-4);
    }
}
