//! What the panel shows: the four matrices T(−L), M, T(L) and S, the chain T(L)·M·T(−L) on
//! the followed corner, the chain beside the closed form, and a notice for every degenerate
//! input. On another plane, or with a directional light, the same with M_π (or P_l and the
//! plane's point p₀) and the closed form (π·L)·I − L·π^T beside the chain's S.

use glam::Vec3;

use super::general::Setup;
use super::look::{light_coordinates, SHADOW_OPACITY};
use super::math::{closed_form, Degenerate, VertexShadow};
use super::state::CHAIN;
use super::Shadow;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::numfmt::num;
use crate::report::{
    vertex_stages, ChainEntry, Fact, MatrixEntry, MatrixValue, Notice, Report, VertexStage,
};

/// Why there is no matrix, in a few words (the matrix cards' value).
fn undefined_text(t: Text, lecture: bool, why: Degenerate) -> String {
    t.get(match why {
        Degenerate::LightOnPlane if lecture => "undefined_light_on_plane",
        Degenerate::LightOnPlane => "undefined_light_in_plane",
        Degenerate::LightParallel => "undefined_light_parallel",
        Degenerate::NoPlane => "undefined_no_plane",
        Degenerate::NoDirection => "undefined_no_direction",
    })
    .to_owned()
}

impl Explain for Shadow {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let setup = self.setup();
        let lecture = setup.is_lecture_case();
        // The translations always exist; only the projection can be undefined.
        let m = setup
            .projection()
            .map_err(|why| undefined_text(t, lecture, why));
        let (vertex_name, vertex) = self.tracked_vertex();
        let mut chain = CHAIN.entry(t, self.step, &setup.factor_names(), vertex_name);
        if !lecture {
            // Steps 1 to 3 say what happens to π (the floor's captions name y = −y_l).
            let case = if setup.is_point() { "plane" } else { "sun" };
            for (k, caption) in chain.captions.iter_mut().enumerate().skip(1) {
                t.get(&format!("step_{case}_{k}")).clone_into(caption);
            }
        }
        let vertex_through_chain = self.vertex_through_chain(t, &chain, m.clone(), vertex);
        let (facts, mut notices) = self.facts_and_notices(t, &chain.vertex_name, vertex);
        if self.is_soft() {
            let key = if setup.is_point() {
                "notice_soft"
            } else {
                "notice_soft_sun"
            };
            notices.push(Notice::info(t.fill(
                key,
                &[
                    ("n", self.samples.to_string()),
                    ("alpha", num(SHADOW_OPACITY / self.samples as f32, 3)),
                ],
            )));
        }
        Report {
            matrices: matrix_entries(t, &setup, m),
            chains: vec![chain],
            vertex: vertex_through_chain,
            facts,
            notices,
        }
    }
}

impl Shadow {
    /// The followed corner through each factor of the chain. A vertex at or beyond the
    /// light (or a light behind the plane) has no shadow: after the projection the tracker
    /// shows the homogeneous result (w says why) but no point.
    fn vertex_through_chain(
        &self,
        t: Text,
        chain: &ChainEntry,
        m: MatrixValue,
        vertex: Vec3,
    ) -> Vec<VertexStage> {
        let setup = self.setup();
        let pivot = setup.pivot();
        let chain_factors = [
            Ok(glam::Mat4::from_translation(pivot)),
            m,
            Ok(glam::Mat4::from_translation(-pivot)),
        ];
        let mut stages = vertex_stages(
            chain,
            &chain_factors,
            vertex.extend(1.0),
            t.get("no_shadow_short"),
        );
        let no_real_shadow = !setup.lights_front()
            || matches!(setup.shadow_of(vertex), Ok(VertexShadow::NoneAboveLight));
        if no_real_shadow {
            for stage in stages.iter_mut().skip(2) {
                if stage.divided.take().is_some() {
                    stage.note = Some(t.get("not_a_shadow_short").to_owned());
                }
            }
        }
        stages
    }

    /// The followed corner's shadow by the chain and by the closed form, side by side, and
    /// why there is none (light on, under or behind the plane, along it, vertex beyond the
    /// light); whether parts of the objects were cut at the light or at the plane.
    fn facts_and_notices(
        &self,
        t: Text,
        vertex_name: &str,
        vertex: Vec3,
    ) -> (Vec<Fact>, Vec<Notice>) {
        let setup = self.setup();
        let lecture = setup.is_lecture_case();
        let pick = |lecture_key: &'static str, plane_key: &'static str| {
            if lecture {
                lecture_key
            } else {
                plane_key
            }
        };
        let mut notices = Vec::new();
        let mut facts = Vec::new();
        let v = || [("v", vertex_name.to_owned())];
        let no_shadow = || t.get("no_shadow_short").to_owned();
        let point = |q: Vec3| format!("({}, {}, {})", num(q.x, 3), num(q.y, 3), num(q.z, 3));
        let last = self.last_valid;
        let last_state = || {
            [
                ("light", light_coordinates(&last)),
                ("plane", plane_text(last.plane)),
            ]
        };
        if !lecture {
            facts.push(Fact::new(
                t.get(if setup.is_point() {
                    "fact_pi_dot_l"
                } else {
                    "fact_n_dot_l"
                }),
                num(setup.pi_dot_l(), 3),
            ));
        }
        match setup.shadow_of(vertex) {
            Err(why) => {
                let key = match why {
                    Degenerate::LightOnPlane => {
                        pick("notice_light_on_plane", "notice_light_in_plane")
                    }
                    Degenerate::LightParallel => "notice_light_parallel",
                    Degenerate::NoPlane => "notice_no_plane",
                    Degenerate::NoDirection => "notice_no_direction",
                };
                notices.push(Notice::warning(t.fill(key, &last_state())));
            }
            Ok(_) if !setup.lights_front() => notices.push(Notice::warning(
                t.get(pick("notice_light_below", "notice_light_behind")),
            )),
            Ok(shadow) => {
                let by_chain = match shadow {
                    VertexShadow::OnFloor(q) => point(q),
                    VertexShadow::NoneAboveLight => no_shadow(),
                };
                let by_formula = if lecture {
                    closed_form(setup.light_xyz(), vertex)
                } else {
                    setup.ray_meets_plane(vertex)
                };
                facts.push(Fact::new(t.fill("fact_chain", &v()), by_chain));
                facts.push(Fact::new(
                    t.fill(pick("fact_closed_form", "fact_ray_plane"), &v()),
                    by_formula.map_or_else(no_shadow, point),
                ));
                if shadow == VertexShadow::NoneAboveLight {
                    notices.push(Notice::warning(
                        t.fill(pick("notice_vertex_above", "notice_vertex_beyond"), &v()),
                    ));
                }
                let (reach_light, behind_plane) = self.objects_reach_light_or_plane(&setup);
                if reach_light {
                    notices.push(Notice::info(
                        t.get(pick("notice_clipped", "notice_clipped_plane")),
                    ));
                }
                if behind_plane {
                    notices.push(Notice::info(
                        t.get(pick("notice_below_floor", "notice_behind_plane")),
                    ));
                }
            }
        }
        (facts, notices)
    }
}

/// `(a, b, c, d)`.
fn plane_text(plane: glam::Vec4) -> String {
    let [a, b, c, d] = plane.to_array().map(|v| num(v, 2));
    format!("({a}, {b}, {c}, {d})")
}

/// The matrices of the case: T(−L), M, T(L) and their product S, each with its symbolic
/// cells (on another plane or from a direction also (π·L)·I − L·π^T).
fn matrix_entries(t: Text, setup: &Setup, m: MatrixValue) -> Vec<MatrixEntry> {
    if setup.is_lecture_case() {
        lecture_matrices(t, setup, m)
    } else {
        general_matrices(t, setup, m)
    }
}

/// A translation's card: by `sign` times the pivot (the light or the plane's point).
fn translation_entry(
    setup: &Setup,
    (name, description, formula): (&str, &str, &str),
    sign: f32,
    cells: [[String; 4]; 4],
) -> MatrixEntry {
    with_cells(
        MatrixEntry::new(
            name,
            description,
            formula,
            Ok(glam::Mat4::from_translation(setup.pivot() * sign)),
        ),
        cells,
    )
}

/// The lecture's floor: T(−L), M(y_l), T(L), S with the cells the slides write.
fn lecture_matrices(t: Text, setup: &Setup, m: MatrixValue) -> Vec<MatrixEntry> {
    let undefined = |why: Degenerate| undefined_text(t, true, why);
    let [back, projection, to_origin] = setup.factor_names();
    let m = MatrixEntry::new(projection, t.get("matrix_projection"), "M(y_l)", m).with_cells([
        ["1", "0", "0", "0"],
        ["0", "1", "0", "0"],
        ["0", "0", "1", "0"],
        ["0", "−1/y_l", "0", "0"],
    ]);
    let s = MatrixEntry::new(
        "S",
        t.get("matrix_shadow"),
        "S = T(L)·M·T(−L)",
        setup.matrix().map_err(undefined),
    )
    .with_cells([
        ["1", "−x_l/y_l", "0", "0"],
        ["0", "0", "0", "0"],
        ["0", "−z_l/y_l", "1", "0"],
        ["0", "−1/y_l", "0", "1"],
    ]);
    vec![
        translation_entry(
            setup,
            (to_origin, t.get("matrix_to_origin"), "T(−x_l, −y_l, −z_l)"),
            -1.0,
            translation_cells("−", LIGHT_NAMES),
        ),
        m,
        translation_entry(
            setup,
            (back, t.get("matrix_back"), "T(x_l, y_l, z_l)"),
            1.0,
            translation_cells("", LIGHT_NAMES),
        ),
        s,
    ]
}

/// Any plane, a point or a directional light: the chain's three factors, S, and the
/// closed form S_π beside it.
fn general_matrices(t: Text, setup: &Setup, m: MatrixValue) -> Vec<MatrixEntry> {
    let undefined = |why: Degenerate| undefined_text(t, false, why);
    let [back_name, m_name, to_origin_name] = setup.factor_names();
    let point = setup.is_point();
    let (l_names, divisor) = if point {
        (["x_l", "y_l", "z_l", "1"], "d′")
    } else {
        (["l_x", "l_y", "l_z", "0"], "(n·l)")
    };
    let (to_origin, back, projection) = if point {
        (
            (
                to_origin_name,
                t.get("matrix_to_origin"),
                "T(−x_l, −y_l, −z_l)",
            ),
            (back_name, t.get("matrix_back"), "T(x_l, y_l, z_l)"),
            (
                t.get("matrix_projection_plane"),
                "M_π = [[I, 0], [−n^T/d′, 0]], d′ = π·L",
            ),
        )
    } else {
        (
            (
                to_origin_name,
                t.get("matrix_plane_to_origin"),
                "T(−p₀), p₀ = −d·n/|n|²",
            ),
            (back_name, t.get("matrix_plane_back"), "T(p₀)"),
            (t.get("matrix_parallel"), "P_l = I − l·n^T/(n·l)"),
        )
    };
    let names = if point {
        LIGHT_NAMES
    } else {
        PLANE_POINT_NAMES
    };
    // T(−L) adds −L; T(−p₀) adds −p₀ = d·n/|n|², which the names already carry.
    let (to_origin_sign, back_sign) = if point { ("−", "") } else { ("", "−") };
    let s = MatrixEntry::new(
        "S",
        t.get("matrix_shadow"),
        format!("S = {back_name}·{m_name}·{to_origin_name}"),
        setup.matrix().map_err(undefined),
    );
    let closed = MatrixEntry::new(
        "S_π",
        t.get("matrix_shadow_closed"),
        "S_π = (π·L)·I − L·π^T",
        setup.closed_form_matrix().map_err(undefined),
    );
    vec![
        translation_entry(
            setup,
            to_origin,
            -1.0,
            translation_cells(to_origin_sign, names),
        ),
        with_cells(
            MatrixEntry::new(m_name, projection.0, projection.1, m),
            projection_cells(l_names, divisor, point),
        ),
        translation_entry(setup, back, 1.0, translation_cells(back_sign, names)),
        with_cells(s, outer_cells(l_names, "1", Some(divisor))),
        with_cells(closed, outer_cells(l_names, "π·L", None)),
    ]
}

const LIGHT_NAMES: [&str; 3] = ["x_l", "y_l", "z_l"];
/// −p₀'s components, d·n/|n|² (T(−p₀) moves the plane through the origin).
const PLANE_POINT_NAMES: [&str; 3] = ["d·a/|n|²", "d·b/|n|²", "d·c/|n|²"];
const PLANE_NAMES: [&str; 4] = ["a", "b", "c", "d"];

fn with_cells(entry: MatrixEntry, cells: [[String; 4]; 4]) -> MatrixEntry {
    MatrixEntry {
        symbolic_cells: Some(cells),
        ..entry
    }
}

/// The symbolic cells of a translation by `sign` times `names`.
fn translation_cells(sign: &str, names: [&str; 3]) -> [[String; 4]; 4] {
    let t = |i: usize| format!("{sign}{}", names[i]);
    [
        ["1".into(), "0".into(), "0".into(), t(0)],
        ["0".into(), "1".into(), "0".into(), t(1)],
        ["0".into(), "0".into(), "1".into(), t(2)],
        ["0".into(), "0".into(), "0".into(), "1".into()],
    ]
}

/// One cell of `diagonal·I − L·π^T / divisor`: `L_i·π_j` with a light component `l`
/// (`1` and `0` simplify) and a plane component `p`.
fn outer_cell(l: &str, p: &str, diagonal: Option<&str>, divisor: Option<&str>) -> String {
    let product = match l {
        "0" => None,
        "1" => Some(p.to_owned()),
        l => Some(format!("{l}·{p}")),
    };
    let product = product.map(|x| divisor.map_or(x.clone(), |d| format!("{x}/{d}")));
    match (diagonal, product) {
        (Some(d), Some(x)) => format!("{d} − {x}"),
        (Some(d), None) => d.to_owned(),
        (None, Some(x)) => format!("−{x}"),
        (None, None) => "0".to_owned(),
    }
}

/// `diagonal·I − L·π^T (/ divisor)`, cell by cell.
fn outer_cells(l_names: [&str; 4], diagonal: &str, divisor: Option<&str>) -> [[String; 4]; 4] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            outer_cell(
                l_names[i],
                PLANE_NAMES[j],
                (i == j).then_some(diagonal),
                divisor,
            )
        })
    })
}

/// M_π (`[[I, 0], [−n^T/d′, 0]]`) or P_l (`I − l·n^T/(n·l)`), cell by cell.
fn projection_cells(l_names: [&str; 4], divisor: &str, point: bool) -> [[String; 4]; 4] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| match (point, i, j) {
            (_, _, 3) if i < 3 => "0".to_owned(),
            (true, 3, 3) => "0".to_owned(),
            (false, 3, 3) => "1".to_owned(),
            (true, 3, _) => outer_cell("1", PLANE_NAMES[j], None, Some(divisor)),
            (false, 3, _) => "0".to_owned(),
            (true, _, _) => if i == j { "1" } else { "0" }.to_owned(),
            (false, _, _) => outer_cell(
                l_names[i],
                PLANE_NAMES[j],
                (i == j).then_some("1"),
                Some(divisor),
            ),
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn degenerate_lights_explain() {
        for state in ["light=1,0,1", "light=1,-2,1", "light=2,1,0"] {
            let mut lesson = Shadow::default();
            lesson.load_state(state);
            for lang in Language::ALL {
                assert!(
                    !lesson.report(lang).notices.is_empty(),
                    "{state}: no notice"
                );
            }
        }
        let mut on_plane = Shadow::default();
        on_plane.load_state("light=1,0,1");
        assert!(on_plane
            .report(Language::Pt)
            .matrix("M")
            .is_some_and(|m| m.value.is_err()));
    }

    #[test]
    fn the_tracker_shows_no_point_for_a_vertex_without_a_shadow() {
        for link in ["light=2,1,0&cube=0,0.6,0&track=c8", "light=2,-1,0"] {
            let mut lesson = Shadow::default();
            assert!(lesson.load_state(link).is_empty(), "{link}");
            let report = lesson.report(Language::En);
            let note = lesson.text(Language::En).get("not_a_shadow_short");
            for stage in &report.vertex[2..] {
                assert_eq!(stage.divided, None, "{link}: {}", stage.label);
                assert_eq!(stage.note.as_deref(), Some(note), "{link}");
            }
            assert!(report.vertex[1].divided.is_some());
        }
        // Below the light the last stage is the shadow point.
        let lesson = Shadow::default();
        let report = lesson.report(Language::En);
        assert!(report.vertex.last().is_some_and(|s| s.divided.is_some()));
    }
}
