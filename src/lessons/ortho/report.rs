//! What the panel shows: M_orth, S, T and P = S·T beside glam's glOrtho and the slide's
//! erroneous S and P, the viewport W, the chain M_orth·S·T on the followed corner, its
//! pipeline object → world → eye → clip → NDC → window, and a notice for every flat volume.

use glam::{Mat4, Vec3};

use super::math::{
    morph_flat_at, normalization, slide_normalization, slide_scale, viewport, Degenerate, Volume,
};
use super::state::{factor_values, CHAIN};
use super::Ortho;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::numfmt::{num, vec3, vec4};
use crate::report::{
    partial_product, vertex_stages, Fact, MatrixEntry, MatrixValue, Notice, Report,
};

/// The chain's factors, left to right as written.
const FACTOR_IDS: [&str; 3] = ["M_orth", "S", "T"];
/// The window size used for the window coordinates of the followed vertex.
const WINDOW: (f32, f32) = (640.0, 480.0);

impl Explain for Ortho {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let undefined = t.get("undefined_flat");
        let v = &self.volume;
        let factors = factor_values(v, undefined);
        let mut matrices = factor_matrices(t, &factors);
        matrices.extend(normalization_matrices(t, v, undefined));
        let (name, vertex) = self.tracked_vertex();
        let chain = CHAIN.entry(t, self.step, &FACTOR_IDS, name.clone());
        let stages = vertex_stages(&chain, &factors, vertex.extend(1.0), "");
        let mut facts = Vec::new();
        let mut notices = vec![Notice::info(t.get("notice_errata"))];
        if let Err(d) = v.check() {
            notices.push(Notice::warning(t.get(degenerate_key(d))));
        } else {
            if let Ok(p) = normalization(v) {
                let (pipeline, inside) = self.pipeline(t, p, vertex);
                facts = pipeline;
                let key = if inside {
                    "notice_inside"
                } else {
                    "notice_outside"
                };
                notices.push(Notice::info(t.fill(key, &[("v", name)])));
            }
            if v.near < 0.0 {
                notices.push(Notice::info(t.get("notice_near_negative")));
            }
            notices.extend(self.morph_flip_notice(t, v));
            if v.far < v.near {
                notices.push(Notice::info(t.get("notice_far_before_near")));
            }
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

impl Ortho {
    /// While the morph is between its ends, past or near the t at which it squashes the
    /// scene flat in z (the canonical volume is left-handed): say so.
    fn morph_flip_notice(&self, t: Text, v: &Volume) -> Option<Notice> {
        let values = factor_values(v, "");
        let applied = partial_product(&values, self.step).ok()?;
        let flat_at = morph_flat_at(applied)?;
        (self.morph < 1.0 && self.morph > flat_at - 0.05)
            .then(|| Notice::info(t.fill("notice_morph_flip", &[("t", num(flat_at, 2))])))
    }

    /// The followed vertex at every stage of the pipeline object → world → eye → clip → NDC
    /// → window (the scene is given in eye coordinates), and whether it is inside the
    /// canonical cube.
    fn pipeline(&self, t: Text, p: Mat4, vertex: Vec3) -> (Vec<Fact>, bool) {
        let object =
            crate::scene::mesh::cube_corners(Mat4::IDENTITY)[usize::from(self.tracked) % 8];
        let clip = p * vertex.extend(1.0);
        let ndc = clip.truncate() / clip.w;
        let window = viewport(WINDOW.0, WINDOW.1).transform_point3(ndc);
        let facts = vec![
            Fact::new(t.get("stage_object"), vec3(object, 3)),
            Fact::new(t.get("stage_world"), vec3(vertex, 3)),
            Fact::new(t.get("stage_eye"), vec3(vertex, 3)),
            Fact::new(t.get("stage_clip"), vec4(clip, 3)),
            Fact::new(t.get("stage_ndc"), vec3(ndc, 3)),
            Fact::new(t.get("stage_window"), vec3(window, 1)),
        ];
        (facts, ndc.abs().max_element() <= 1.0)
    }
}

fn degenerate_key(d: Degenerate) -> &'static str {
    match d {
        Degenerate::LeftEqualsRight => "notice_left_right",
        Degenerate::BottomEqualsTop => "notice_bottom_top",
        Degenerate::NearEqualsFar => "notice_near_far",
    }
}

/// M_orth, the projection onto z = 0 (the orthographic normalization's last factor, and the
/// oblique one's).
pub(crate) fn m_orth_entry(t: Text, value: MatrixValue) -> MatrixEntry {
    MatrixEntry::new("M_orth", t.get("matrix_m_orth"), "M_orth", value)
}

/// S, which scales the centred volume onto the cube (here, in the oblique normalization and
/// in glFrustum's S·T·N).
pub(crate) fn scale_entry(t: Text, value: MatrixValue) -> MatrixEntry {
    MatrixEntry::new(
        "S",
        t.get("matrix_s"),
        "S(2/(r−l), 2/(t−b), 2/(n−f))",
        value,
    )
}

/// T, which moves the volume's centre to the origin.
pub(crate) fn translation_entry(t: Text, value: MatrixValue) -> MatrixEntry {
    MatrixEntry::new(
        "T",
        t.get("matrix_t"),
        "T(−(l+r)/2, −(b+t)/2, (n+f)/2)",
        value,
    )
}

/// The chain's factors M_orth, S and T with their symbolic cells.
fn factor_matrices(t: Text, factors: &[MatrixValue; 3]) -> Vec<MatrixEntry> {
    let [m_orth, scale, translation] = factors.clone();
    vec![
        m_orth_entry(t, m_orth).with_cells([
            ["1", "0", "0", "0"],
            ["0", "1", "0", "0"],
            ["0", "0", "0", "0"],
            ["0", "0", "0", "1"],
        ]),
        scale_entry(t, scale).with_cells([
            ["2/(r−l)", "0", "0", "0"],
            ["0", "2/(t−b)", "0", "0"],
            ["0", "0", "2/(n−f)", "0"],
            ["0", "0", "0", "1"],
        ]),
        translation_entry(t, translation).with_cells([
            ["1", "0", "0", "−(l+r)/2"],
            ["0", "1", "0", "−(b+t)/2"],
            ["0", "0", "1", "(n+f)/2"],
            ["0", "0", "0", "1"],
        ]),
    ]
}

/// P = S·T, glam's glOrtho beside it, the slide's S and P (with its errata) and the viewport W.
fn normalization_matrices(t: Text, v: &Volume, undefined: &str) -> Vec<MatrixEntry> {
    let defined = |value: Result<Mat4, Degenerate>| value.map_err(|_| undefined.to_owned());
    vec![
        MatrixEntry::new("P", t.get("matrix_p"), "P = S·T", defined(normalization(v))).with_cells(
            [
                ["2/(r−l)", "0", "0", "−(r+l)/(r−l)"],
                ["0", "2/(t−b)", "0", "−(t+b)/(t−b)"],
                ["0", "0", "2/(n−f)", "(n+f)/(n−f)"],
                ["0", "0", "0", "1"],
            ],
        ),
        MatrixEntry::new(
            "glOrtho",
            t.get("matrix_glam"),
            "glam::Mat4::orthographic_rh_gl(l, r, b, t, n, f)",
            defined(v.check().map(|()| {
                Mat4::orthographic_rh_gl(v.left, v.right, v.bottom, v.top, v.near, v.far)
            })),
        ),
        MatrixEntry::new(
            "S_slide",
            t.get("matrix_slide_s"),
            "S(2/(l−r), 2/(t−b), 2/(n−f))",
            defined(slide_scale(v)),
        ),
        MatrixEntry::new(
            "P_slide",
            t.get("matrix_slide_p"),
            "… +(f+n)/(f−n) …",
            defined(slide_normalization(v)),
        )
        .with_cells([
            ["2/(r−l)", "0", "0", "−(r+l)/(r−l)"],
            ["0", "2/(t−b)", "0", "−(t+b)/(t−b)"],
            ["0", "0", "2/(n−f)", "+(f+n)/(f−n)"],
            ["0", "0", "0", "1"],
        ]),
        MatrixEntry::new(
            "W",
            t.get("matrix_viewport"),
            "viewport(640, 480)",
            Ok(viewport(WINDOW.0, WINDOW.1)),
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn flat_volumes_explain_and_keep_the_last_picture() {
        for state in ["l=1&r=1", "b=0.5&t=0.5", "n=3&f=3"] {
            let mut lesson = Ortho::default();
            lesson.load_state(state);
            let report = lesson.report(Language::En);
            assert!(report.warns(), "{state}");
            assert!(report.matrix("S").is_some_and(|m| m.value.is_err()));
            assert_eq!(lesson.picture_volume(), Ortho::default().volume);
            assert!(lesson
                .scene(Language::En)
                .meshes
                .iter()
                .all(|m| m.world_from_object.is_finite()));
        }
    }
}
