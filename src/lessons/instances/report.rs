//! What the panel shows. The table: the selected row's T, R, S and M = T·R·S, M read back as
//! scale, angles and translation, and every other row's M. The car: each node's world
//! matrix, the angle, the distance r·θ and where the car is, and the flat list's notices.

use super::car::node_key;
use super::math::{
    angle_to_surface_deg, decompose, normal_matrix, normal_probe, rotation, scale, translation,
    Instance,
};
use super::state::{Model, Part};
use super::Instances;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::numfmt::{num, vec3};
use crate::report::{Fact, MatrixEntry, Notice, Report};

impl Explain for Instances {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        match self.part {
            Part::Table => self.table_report(t),
            Part::Car => self.car_report(t),
        }
    }
}

impl Instances {
    /// The selected row's matrices and their decomposition, then every other row's M, in
    /// table order.
    fn table_report(&self, t: Text) -> Report {
        let mut report = Report::default();
        if let Some(row) = self.rows.get(self.selected) {
            report.matrices = selected_row_entries(t, row, self.selected + 1);
            report.facts = decomposed_facts(t, row);
            if self.normals {
                report.matrices.push(normal_matrix_entry(t, row));
                report.facts.extend(normal_facts(t, row));
            }
        }
        for (i, row) in self.rows.iter().enumerate() {
            if i != self.selected {
                let n = i + 1;
                report.matrices.push(MatrixEntry::new(
                    format!("M{n}"),
                    t.fill("matrix_m", &[("n", n.to_string())]),
                    "M = T·R·S",
                    Ok(row.matrix()),
                ));
            }
        }
        if self.rows.is_empty() {
            report.notices.push(Notice::info(t.get("notice_empty")));
        }
        report
    }

    /// Each node's world matrix (by its local matrix's name), the wheel angle and the
    /// distance rolled, and what the flat list means.
    fn car_report(&self, t: Text) -> Report {
        let mut report = Report::default();
        for (_, node, world) in self.car_tree().flatten() {
            report.matrices.push(MatrixEntry::new(
                node.name.clone(),
                t.fill(
                    "matrix_node",
                    &[("node", t.get(node_key(&node.name)).to_owned())],
                ),
                node.local_name.clone(),
                Ok(world),
            ));
        }
        let angle_rad = self.wheel_angle_deg.to_radians();
        report.facts = vec![
            Fact::new(
                t.get("fact_angle"),
                format!(
                    "{}° = {} rad",
                    num(self.wheel_angle_deg, 1),
                    num(angle_rad, 3)
                ),
            ),
            Fact::new(
                t.get("fact_distance"),
                format!(
                    "r·θ = {} × {} = {}",
                    num(self.wheel_radius, 2),
                    num(angle_rad, 3),
                    num(self.distance(), 3)
                ),
            ),
            Fact::new(t.get("fact_car_x"), num(self.car_x(), 3)),
        ];
        if self.model == Model::Flat {
            report.notices.push(Notice::info(t.get("notice_flat")));
            if self.chassis_offset.abs() > 0.01 {
                report
                    .notices
                    .push(Notice::warning(t.get("notice_flat_broken")));
            }
        }
        report
    }
}

/// Row `n`'s T, R, S and M = T·R·S (as "M").
/// The selected row's normal matrix (M⁻¹)^T, what turns its normals.
fn normal_matrix_entry(t: Text, row: &Instance) -> MatrixEntry {
    MatrixEntry::new(
        "N",
        t.get("matrix_normal"),
        "(M⁻¹)^T",
        normal_matrix(row.matrix()).ok_or_else(|| t.get("normal_matrix_singular").to_owned()),
    )
}

/// How far from perpendicular to the transformed surface each way of turning the probe's
/// normal lands: M·n (wrong unless the scale is uniform) and (M⁻¹)^T·n (always 90°).
fn normal_facts(t: Text, row: &Instance) -> Vec<Fact> {
    let Some(probe) = normal_probe(row.matrix()) else {
        return Vec::new();
    };
    let angle = |d| format!("{}°", num(angle_to_surface_deg(d, probe.tangents), 1));
    vec![
        Fact::new(t.get("fact_normal_by_m"), angle(probe.by_m)),
        Fact::new(
            t.get("fact_normal_by_normal_matrix"),
            angle(probe.by_normal_matrix),
        ),
    ]
}

fn selected_row_entries(t: Text, row: &Instance, n: usize) -> Vec<MatrixEntry> {
    vec![
        MatrixEntry::new(
            "T",
            t.get("matrix_t"),
            "T(d_x, d_y, d_z)",
            Ok(translation(row.translation)),
        ),
        MatrixEntry::new(
            "R",
            t.get("matrix_r"),
            "R_z(θ_z)·R_y(θ_y)·R_x(θ_x)",
            Ok(rotation(row.rotation_deg)),
        ),
        MatrixEntry::new(
            "S",
            t.get("matrix_s"),
            "S(s_x, s_y, s_z)",
            Ok(scale(row.scale)),
        ),
        MatrixEntry::new(
            "M",
            t.fill("matrix_m", &[("n", n.to_string())]),
            "M = T·R·S",
            Ok(row.matrix()),
        ),
    ]
}

/// M read back as scale, angles and translation.
fn decomposed_facts(t: Text, row: &Instance) -> Vec<Fact> {
    let (s, r, d) = decompose(row.matrix());
    vec![
        Fact::new(t.get("fact_decomposed_s"), vec3(s, 3)),
        Fact::new(t.get("fact_decomposed_r"), vec3(r, 2)),
        Fact::new(t.get("fact_decomposed_t"), vec3(d, 3)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn every_rows_instance_matrix_is_in_the_panel() {
        let mut lesson = Instances::default();
        assert!(lesson
            .load_state("i1=cube,3,0.2,2,0,15,0,0,1.6,0&i2=cone,0.35,0.8,0.35,10,0,-20,0.6,1.7,0.2&i3=sphere,1,1,1,0,0,0,-2,0.5,1&sel=2")
            .is_empty());
        let report = lesson.report(Language::En);
        let m = |id: &str| {
            report
                .matrices
                .iter()
                .find(|e| e.id == id)
                .and_then(|e| e.value.clone().ok())
        };
        // The selected row's as "M" (with its T, R, S), the others as M1, M3.
        assert_eq!(m("M"), Some(lesson.rows[1].matrix()));
        assert_eq!(m("M1"), Some(lesson.rows[0].matrix()));
        assert_eq!(m("M3"), Some(lesson.rows[2].matrix()));
        assert_eq!(m("M2"), None);
        assert_eq!(report.matrices.len(), 4 + 2);
    }
}
