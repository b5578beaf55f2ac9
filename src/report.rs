//! What a lesson shows next to its 3D views: matrices, composition chains, the tracked
//! vertex and plain-language notices. The UI draws it, the `matrices` command prints it as
//! JSON, and the lesson draws its scene from the same numbers.

use glam::{Mat4, Vec3, Vec4};

use crate::math::{divide_by_w, is_displayable, rows_of};

/// A matrix value, or the plain-language reason it has none.
pub type MatrixValue = Result<Mat4, String>;

/// One displayed matrix.
#[derive(Clone, Debug)]
pub struct MatrixEntry {
    /// Stable id, used by chains and the JSON output (e.g. `M`).
    pub id: String,
    /// Human name in the current language.
    pub name: String,
    /// Short symbolic form, e.g. `T(x_l, y_l, z_l)`.
    pub symbolic: String,
    /// Symbolic entries, row by row, when the lesson spells them out (the top-left
    /// `size`×`size` of them are shown).
    pub symbolic_cells: Option<[[String; 4]; 4]>,
    /// The value; a matrix smaller than 4×4 is its top-left `size`×`size` block.
    pub value: MatrixValue,
    /// Rows and columns shown: 4, or fewer for a smaller matrix (the particles' 2×2 step).
    pub size: usize,
}

/// The reason given to a matrix with an infinite or NaN entry; [`reason_text`] puts it in
/// words.
pub const NON_FINITE: &str = "non-finite";

/// A matrix's reason for being undefined, as shown on screen.
pub fn reason_text(lang: crate::i18n::Language, reason: &str) -> String {
    if reason == NON_FINITE {
        crate::i18n::tr(lang, "undefined_non_finite").to_owned()
    } else {
        reason.to_owned()
    }
}

impl MatrixEntry {
    pub fn new(
        id: impl Into<String>,
        name: impl Into<String>,
        symbolic: impl Into<String>,
        value: MatrixValue,
    ) -> Self {
        let value = value.and_then(|m| {
            if is_displayable(&m) {
                Ok(m)
            } else {
                Err(NON_FINITE.to_owned())
            }
        });
        Self {
            id: id.into(),
            name: name.into(),
            symbolic: symbolic.into(),
            symbolic_cells: None,
            value,
            size: 4,
        }
    }

    /// A `size`×`size` matrix (2, 3 or 4), kept in the top-left block of a 4×4.
    pub fn with_size(mut self, size: usize) -> Self {
        self.size = size.clamp(1, 4);
        self
    }

    /// The shown rows: the top-left `size`×`size` block, in mathematical order.
    pub fn rows(&self) -> Option<Vec<Vec<f32>>> {
        let m = self.value.as_ref().ok()?;
        Some(
            rows_of(m)
                .iter()
                .take(self.size)
                .map(|row| row[..self.size].to_vec())
                .collect(),
        )
    }

    pub fn with_cells(mut self, rows: [[&str; 4]; 4]) -> Self {
        self.symbolic_cells = Some(rows.map(|row| row.map(str::to_owned)));
        self
    }
}

/// A composition `A · B · C` applied to a vertex, stepped one factor at a time (right first).
#[derive(Clone, Debug)]
pub struct ChainEntry {
    pub id: String,
    pub name: String,
    /// Ids of the factor matrices, left to right as written.
    pub factors: Vec<String>,
    /// Whether the perspective division `÷ w` is the final step.
    pub divide: bool,
    /// Steps applied so far: 0 = nothing, `factors.len()` = all factors, +1 = divided.
    pub step: usize,
    /// Name of the vertex the chain is applied to (e.g. `p`).
    pub vertex_name: String,
    /// What each step means, one caption per step (0..=step_count), in plain language.
    pub captions: Vec<String>,
}

impl ChainEntry {
    /// Number of steps: one per factor, plus one for the division.
    pub fn step_count(&self) -> usize {
        self.factors.len() + usize::from(self.divide)
    }

    /// How many factors (from the right) are applied at `step`.
    pub fn factors_applied(&self, step: usize) -> usize {
        step.min(self.factors.len())
    }
}

/// The product of the last `applied` factors (the rightmost ones), as the 3D view applies
/// them. This one function is used both for drawing and for the numbers shown.
pub fn partial_product(factors: &[MatrixValue], applied: usize) -> MatrixValue {
    let applied = applied.min(factors.len());
    let mut product = Mat4::IDENTITY;
    for factor in &factors[factors.len() - applied..] {
        match factor {
            Ok(m) => product *= *m,
            Err(reason) => return Err(reason.clone()),
        }
    }
    Ok(product)
}

/// One line of the vertex tracker.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexStage {
    /// E.g. `p`, `M·p`, `(M·p)/w`.
    pub label: String,
    /// Homogeneous coordinates, or `None` when undefined at this stage.
    pub homogeneous: Option<Vec4>,
    /// After the division by w, or `None` at infinity / undefined.
    pub divided: Option<Vec3>,
    /// Why a value is missing, in plain language.
    pub note: Option<String>,
}

/// The tracked vertex through every step of a chain.
pub fn vertex_stages(
    chain: &ChainEntry,
    factors: &[MatrixValue],
    vertex: Vec4,
    infinity_note: &str,
) -> Vec<VertexStage> {
    let mut stages = vec![VertexStage {
        label: chain.vertex_name.clone(),
        homogeneous: Some(vertex),
        divided: divide_by_w(vertex),
        note: None,
    }];
    let n = chain.factors.len();
    for applied in 1..=n {
        let names = chain.factors[n - applied..].join("·");
        let label = format!("{names}·{}", chain.vertex_name);
        stages.push(match partial_product(factors, applied) {
            Ok(m) => {
                let h = m * vertex;
                let divided = divide_by_w(h);
                VertexStage {
                    label,
                    homogeneous: Some(h),
                    divided,
                    note: divided.is_none().then(|| infinity_note.to_owned()),
                }
            }
            Err(reason) => VertexStage {
                label,
                homogeneous: None,
                divided: None,
                note: Some(reason),
            },
        });
    }
    stages
}

/// How serious a notice is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// Worth knowing (e.g. "the point is behind the centre of projection").
    Info,
    /// Something is undefined or was not drawn.
    Warning,
}

/// A plain-language remark about the current state.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    pub severity: Severity,
    pub text: String,
}

impl Notice {
    /// Worth knowing.
    pub fn info(text: impl Into<String>) -> Self {
        Self {
            severity: Severity::Info,
            text: text.into(),
        }
    }

    /// Something is undefined or was not drawn.
    pub fn warning(text: impl Into<String>) -> Self {
        Self {
            severity: Severity::Warning,
            text: text.into(),
        }
    }
}

/// A named value worth showing beside the matrices (e.g. a closed-form check).
#[derive(Clone, Debug, PartialEq)]
pub struct Fact {
    pub label: String,
    pub value: String,
}

impl Fact {
    pub fn new(label: impl Into<String>, value: impl Into<String>) -> Self {
        Self {
            label: label.into(),
            value: value.into(),
        }
    }
}

/// Everything a lesson shows beside its views for one state.
#[derive(Clone, Debug, Default)]
pub struct Report {
    pub matrices: Vec<MatrixEntry>,
    pub chains: Vec<ChainEntry>,
    /// The tracked vertex through the first chain.
    pub vertex: Vec<VertexStage>,
    pub facts: Vec<Fact>,
    pub notices: Vec<Notice>,
}

impl Report {
    pub fn matrix(&self, id: &str) -> Option<&MatrixEntry> {
        self.matrices.iter().find(|m| m.id == id)
    }

    /// The value of matrix `id`, when the report has it and it is defined.
    pub fn defined_matrix(&self, id: &str) -> Option<Mat4> {
        self.matrix(id).and_then(|m| m.value.as_ref().ok()).copied()
    }

    /// Whether a notice warns of something (a degenerate input, an undefined matrix).
    pub fn warns(&self) -> bool {
        self.notices.iter().any(|n| n.severity == Severity::Warning)
    }

    /// The factor values of a chain, in order.
    pub fn chain_factors(&self, chain: &ChainEntry) -> Vec<MatrixValue> {
        chain
            .factors
            .iter()
            .map(|id| match self.matrix(id) {
                Some(entry) => entry.value.clone(),
                None => Err(format!("unknown matrix {id}")),
            })
            .collect()
    }

    /// The report as the JSON the `matrices` command prints (rows in mathematical order).
    pub fn to_json(&self, lesson: &str, state: &str, warnings: &[String]) -> serde_json::Value {
        use serde_json::json;
        let matrix_json = |m: &MatrixEntry| {
            json!({
                "id": m.id,
                "name": m.name,
                "symbolic": m.symbolic,
                "symbolic_cells": m.symbolic_cells.as_ref().map(|cells| {
                    cells
                        .iter()
                        .take(m.size)
                        .map(|row| row[..m.size].to_vec())
                        .collect::<Vec<_>>()
                }),
                "size": m.size,
                "rows": m.rows(),
                "undefined_reason": m.value.as_ref().err(),
            })
        };
        let chains: Vec<_> = self
            .chains
            .iter()
            .map(|c| {
                let factors = self.chain_factors(c);
                let product = partial_product(&factors, c.factors.len());
                let at_step = partial_product(&factors, c.factors_applied(c.step));
                json!({
                    "id": c.id,
                    "name": c.name,
                    "factors": c.factors,
                    "divide": c.divide,
                    "step": c.step,
                    "steps": c.step_count(),
                    "vertex": c.vertex_name,
                    "product_rows": product.as_ref().ok().map(rows_of),
                    "applied_rows": at_step.as_ref().ok().map(rows_of),
                    "undefined_reason": product.err(),
                })
            })
            .collect();
        let vertex: Vec<_> = self
            .vertex
            .iter()
            .map(|s| {
                json!({
                    "stage": s.label,
                    "homogeneous": s.homogeneous.map(|h| h.to_array()),
                    "divided": s.divided.map(|d| d.to_array()),
                    "note": s.note,
                })
            })
            .collect();
        let mut all_warnings: Vec<String> = warnings.to_vec();
        all_warnings.extend(self.notices.iter().map(|n| n.text.clone()));
        json!({
            "lesson": lesson,
            "state": state,
            "warnings": all_warnings,
            "matrices": self.matrices.iter().map(matrix_json).collect::<Vec<_>>(),
            "chains": chains,
            "vertex": vertex,
            "facts": self.facts.iter().map(|f| json!({"label": f.label, "value": f.value})).collect::<Vec<_>>(),
        })
    }
}

/// The three matrices of a view's camera, as uploaded: `Z · clip_from_eye · eye_from_world`.
pub fn camera_entries(
    view: &crate::scene::View,
    aspect: f32,
    lang: crate::i18n::Language,
) -> Vec<MatrixEntry> {
    use crate::i18n::tr;
    let prefix = view.id;
    vec![
        MatrixEntry::new(
            format!("{prefix}.Z"),
            tr(lang, "matrix_depth_remap"),
            "Z",
            Ok(crate::math::wgpu_from_gl_clip()),
        )
        .with_cells([
            ["1", "0", "0", "0"],
            ["0", "1", "0", "0"],
            ["0", "0", "½", "½"],
            ["0", "0", "0", "1"],
        ]),
        MatrixEntry::new(
            format!("{prefix}.P"),
            tr(lang, "matrix_clip_from_eye"),
            match view.camera {
                crate::scene::Camera::Orbit(_) => "P = perspective(fov, aspect, n, f)",
                crate::scene::Camera::Ortho { .. } => "P = ortho(l, r, b, t, n, f)",
                crate::scene::Camera::Projection { .. } => tr(lang, "symbolic_lesson_projection"),
            },
            Ok(view.camera.clip_from_eye(aspect)),
        ),
        MatrixEntry::new(
            format!("{prefix}.V"),
            tr(lang, "matrix_eye_from_world"),
            "V = lookAt(eye, target, up)",
            Ok(view.camera.eye_from_world()),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chain(n: usize, divide: bool) -> ChainEntry {
        ChainEntry {
            id: "c".into(),
            name: "c".into(),
            factors: (0..n).map(|i| format!("F{i}")).collect(),
            divide,
            step: 0,
            vertex_name: "p".into(),
            captions: Vec::new(),
        }
    }

    #[test]
    fn partial_products_apply_rightmost_factors_first() {
        let a = Mat4::from_translation(Vec3::X);
        let b = Mat4::from_scale(Vec3::splat(2.0));
        let factors = vec![Ok(a), Ok(b)];
        assert_eq!(partial_product(&factors, 0), Ok(Mat4::IDENTITY));
        assert_eq!(partial_product(&factors, 1), Ok(b));
        assert_eq!(partial_product(&factors, 2), Ok(a * b));
        assert_eq!(partial_product(&factors, 9), Ok(a * b));
        let broken = vec![Ok(a), Err("why".to_owned())];
        assert_eq!(partial_product(&broken, 2), Err("why".to_owned()));
    }

    #[test]
    fn stages_follow_the_chain_and_the_division() {
        let c = chain(2, true);
        let a = Mat4::from_translation(Vec3::X);
        let b = Mat4::from_scale(Vec3::splat(2.0));
        let stages = vertex_stages(&c, &[Ok(a), Ok(b)], Vec4::new(1.0, 1.0, 1.0, 1.0), "∞");
        assert_eq!(stages.len(), 3);
        assert_eq!(stages[1].label, "F1·p");
        assert_eq!(stages[2].label, "F0·F1·p");
        assert_eq!(stages[2].divided, Some(Vec3::new(3.0, 2.0, 2.0)));
        assert_eq!(c.step_count(), 3);
    }

    #[test]
    fn entries_with_non_finite_values_become_undefined() {
        let m = MatrixEntry::new(
            "m",
            "m",
            "m",
            Ok(Mat4::from_scale(Vec3::splat(f32::INFINITY))),
        );
        assert!(m.value.is_err());
    }
}
