//! What the panel shows: N, T, S and P = S·T·N beside the manual page's glFrustum, the
//! chain S·T·N·p ÷ w on the followed corner, the clipping tests in homogeneous coordinates,
//! its depth in the cube, and a notice for every degenerate frustum.

use super::math::{clip_tests, depth_ndc, frustum_matrix, gl_frustum, Degenerate, Planes};
use super::state::{factor_values, Mode, CHAIN};
use super::Frustum;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::lessons::ortho::report::{scale_entry, translation_entry};
use crate::numfmt::{num, vec4};
use crate::report::{vertex_stages, Fact, MatrixEntry, Notice, Report};

/// The chain's factors, left to right as written.
const FACTOR_IDS: [&str; 3] = ["S", "T", "N"];

/// Below this near/far ratio the depth buffer's precision is mostly spent right at the near
/// plane: the lesson says so.
const DEPTH_PRECISION_RATIO: f32 = 0.01;

impl Explain for Frustum {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let undefined = t.get("undefined_frustum");
        let frustum = self.frustum();
        let factors = match frustum {
            Ok(f) => factor_values(&f, undefined),
            Err(_) => std::array::from_fn(|_| Err(undefined.to_owned())),
        };
        let (name, vertex) = self.tracked_vertex();
        let chain = CHAIN.entry(t, self.step, &FACTOR_IDS, name.clone());
        let stages = vertex_stages(
            &chain,
            &factors,
            vertex.extend(1.0),
            t.get("at_infinity_short"),
        );
        let mut matrices = factor_matrices(t, &factors);
        let mut facts = Vec::new();
        let mut notices = Vec::new();
        match frustum {
            Ok(f) => {
                matrices.extend(product_matrices(t, &f, self.mode));
                facts = clipping_facts(t, &f, vertex);
                let clip = frustum_matrix(&f).map(|p| p * vertex.extend(1.0));
                let inside =
                    clip.is_ok_and(|c| clip_tests(c).iter().all(|(low, high)| *low && *high));
                let key = if inside {
                    "notice_inside"
                } else {
                    "notice_outside"
                };
                notices.push(Notice::info(t.fill(key, &[("v", name)])));
                if f.near / f.far < DEPTH_PRECISION_RATIO {
                    notices.push(Notice::info(t.fill(
                        "notice_depth_precision",
                        &[("ratio", num(f.far / f.near, 0))],
                    )));
                }
            }
            Err(d) => notices.push(Notice::warning(t.get(degenerate_key(d)))),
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

/// N, T and S with their symbolic cells.
fn factor_matrices(t: Text, factors: &[crate::report::MatrixValue; 3]) -> Vec<MatrixEntry> {
    let [s, tr, n] = factors.clone();
    vec![
        MatrixEntry::new("N", t.get("matrix_n"), "N(n, f)", n).with_cells([
            ["n", "0", "0", "0"],
            ["0", "n", "0", "0"],
            ["0", "0", "n+f", "nf"],
            ["0", "0", "−1", "0"],
        ]),
        translation_entry(t, tr),
        scale_entry(t, s),
    ]
}

/// P = S·T·N, and the manual page's glFrustum (the same matrix, computed by its formula).
fn product_matrices(t: Text, f: &Planes, mode: Mode) -> Vec<MatrixEntry> {
    let p = frustum_matrix(f).map_err(|_| t.get("undefined_frustum").to_owned());
    let manual = gl_frustum(f).map_err(|_| t.get("undefined_frustum").to_owned());
    let manual_name = match mode {
        Mode::Planes => t.get("matrix_gl_frustum"),
        Mode::FieldOfView => t.get("matrix_glu_perspective"),
    };
    vec![
        MatrixEntry::new("P", t.get("matrix_p"), "P = S·T·N", p),
        MatrixEntry::new(
            "glFrustum",
            manual_name,
            "glFrustum(l, r, b, t, n, f)",
            manual,
        )
        .with_cells([
            ["2n/(r−l)", "0", "(r+l)/(r−l)", "0"],
            ["0", "2n/(t−b)", "(t+b)/(t−b)", "0"],
            ["0", "0", "−(f+n)/(f−n)", "−2fn/(f−n)"],
            ["0", "0", "−1", "0"],
        ]),
    ]
}

/// The followed vertex in clip coordinates, each of the six clipping tests, and its depth
/// in the cube.
fn clipping_facts(t: Text, f: &Planes, vertex: glam::Vec3) -> Vec<Fact> {
    let Ok(p) = frustum_matrix(f) else {
        return Vec::new();
    };
    let clip = p * vertex.extend(1.0);
    let mut facts = vec![Fact::new(t.get("fact_clip"), vec4(clip, 3))];
    let yes_no = |ok: bool| t.get(if ok { "yes" } else { "no" }).to_owned();
    for (axis, (low, high)) in ["x", "y", "z"].into_iter().zip(clip_tests(clip)) {
        facts.push(Fact::new(format!("−w ≤ {axis}"), yes_no(low)));
        facts.push(Fact::new(format!("{axis} ≤ w"), yes_no(high)));
    }
    if vertex.z < 0.0 {
        facts.push(Fact::new(
            t.get("fact_depth"),
            num(depth_ndc(vertex.z, f.near, f.far), 4),
        ));
    }
    facts
}

fn degenerate_key(d: Degenerate) -> &'static str {
    match d {
        Degenerate::NearNotPositive => "notice_near_not_positive",
        Degenerate::FarNotPositive => "notice_far_not_positive",
        Degenerate::NearEqualsFar => "notice_near_far",
        Degenerate::LeftEqualsRight => "notice_left_right",
        Degenerate::BottomEqualsTop => "notice_bottom_top",
        Degenerate::FovyOutOfRange => "notice_fovy",
        Degenerate::AspectNotPositive => "notice_aspect",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn the_product_shown_is_glfrustum_and_every_degenerate_frustum_explains_itself() {
        let lesson = Frustum::default();
        let report = lesson.report(Language::En);
        let p = report.defined_matrix("P");
        let manual = report.defined_matrix("glFrustum");
        assert!(p.zip(manual).is_some_and(|(p, m)| p.abs_diff_eq(m, 1e-5)));
        for (state, key) in [
            ("l=1&r=1", "notice_left_right"),
            ("b=0.5&t=0.5", "notice_bottom_top"),
            ("n=3&f=3", "notice_near_far"),
            ("n=0", "notice_near_not_positive"),
            ("f=-2", "notice_far_not_positive"),
            ("mode=perspective&fovy=180", "notice_fovy"),
            ("mode=perspective&aspect=0", "notice_aspect"),
        ] {
            let mut lesson = Frustum::default();
            assert!(lesson.load_state(state).is_empty(), "{state}");
            let report = lesson.report(Language::En);
            let text = lesson.text(Language::En).get(key);
            assert!(
                report.notices.iter().any(|n| n.text == text),
                "{state}: no {key}"
            );
            assert!(
                report.matrix("N").is_some_and(|m| m.value.is_err()),
                "{state}"
            );
        }
    }
}
