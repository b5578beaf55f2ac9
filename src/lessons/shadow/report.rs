//! What the panel shows: the four matrices T(−L), M, T(L) and S, the chain T(L)·M·T(−L) on
//! the followed corner, the chain beside the closed form, and a notice for every degenerate
//! input.

use glam::Vec3;

use super::math::{
    closed_form, projection_from_light, shadow_matrix, shadow_of, translation, Degenerate,
    VertexShadow,
};
use super::scene::SHADOW_OPACITY;
use super::state::CHAIN;
use super::Shadow;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::numfmt::{num, vec3};
use crate::report::{
    vertex_stages, ChainEntry, Fact, MatrixEntry, MatrixValue, Notice, Report, VertexStage,
};

impl Explain for Shadow {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let undefined = |_: Degenerate| t.get("undefined_light_on_plane").to_owned();
        // The translations always exist; only M can be undefined (y_l = 0).
        let m = projection_from_light(self.light.y).map_err(undefined);
        let (vertex_name, vertex) = self.tracked_vertex();
        let chain = CHAIN.entry(t, self.step, &["T(L)", "M", "T(−L)"], vertex_name);
        let vertex_through_chain = self.vertex_through_chain(t, &chain, m.clone(), vertex);
        let (facts, mut notices) = self.facts_and_notices(t, &chain.vertex_name, vertex);
        if self.is_soft() {
            notices.push(Notice::info(t.fill(
                "notice_soft",
                &[
                    ("n", self.samples.to_string()),
                    ("alpha", num(SHADOW_OPACITY / self.samples as f32, 3)),
                ],
            )));
        }
        Report {
            matrices: matrix_entries(t, self.light, m),
            chains: vec![chain],
            vertex: vertex_through_chain,
            facts,
            notices,
        }
    }
}

impl Shadow {
    /// The followed corner through each factor of the chain. A vertex at or above the light
    /// (or a light under the floor) has no shadow: after the projection the tracker shows
    /// the homogeneous result (w says why) but no point.
    fn vertex_through_chain(
        &self,
        t: Text,
        chain: &ChainEntry,
        m: MatrixValue,
        vertex: Vec3,
    ) -> Vec<VertexStage> {
        let light = self.light;
        let chain_factors = [Ok(translation(light)), m, Ok(translation(-light))];
        let mut stages = vertex_stages(
            chain,
            &chain_factors,
            vertex.extend(1.0),
            t.get("no_shadow_short"),
        );
        let no_real_shadow =
            light.y < 0.0 || matches!(shadow_of(light, vertex), Ok(VertexShadow::NoneAboveLight));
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
    /// why there is none (light on or under the floor, vertex above the light); whether parts
    /// of the objects were cut at the light or at the floor.
    fn facts_and_notices(
        &self,
        t: Text,
        vertex_name: &str,
        vertex: Vec3,
    ) -> (Vec<Fact>, Vec<Notice>) {
        let light = self.light;
        let mut notices = Vec::new();
        let mut facts = Vec::new();
        let v = || [("v", vertex_name.to_owned())];
        let no_shadow = || t.get("no_shadow_short").to_owned();
        let point = |q: Vec3| format!("({}, {}, {})", num(q.x, 3), num(q.y, 3), num(q.z, 3));
        match shadow_of(light, vertex) {
            Err(Degenerate::LightOnPlane) => notices.push(Notice::warning(t.fill(
                "notice_light_on_plane",
                &[("light", vec3(self.last_valid_light, 2))],
            ))),
            Ok(_) if light.y < 0.0 => notices.push(Notice::warning(t.get("notice_light_below"))),
            Ok(shadow) => {
                let by_chain = match shadow {
                    VertexShadow::OnFloor(q) => point(q),
                    VertexShadow::NoneAboveLight => no_shadow(),
                };
                let by_formula = closed_form(light, vertex).map_or_else(no_shadow, point);
                facts.push(Fact::new(t.fill("fact_chain", &v()), by_chain));
                facts.push(Fact::new(t.fill("fact_closed_form", &v()), by_formula));
                if shadow == VertexShadow::NoneAboveLight {
                    notices.push(Notice::warning(t.fill("notice_vertex_above", &v())));
                }
                let (reach_light, below_floor) = self.objects_reach_light_or_floor(light);
                if reach_light {
                    notices.push(Notice::info(t.get("notice_clipped")));
                }
                if below_floor {
                    notices.push(Notice::info(t.get("notice_below_floor")));
                }
            }
        }
        (facts, notices)
    }
}

/// T(−L), M, T(L) and their product S, each with its symbolic cells.
fn matrix_entries(t: Text, light: Vec3, m: MatrixValue) -> Vec<MatrixEntry> {
    let undefined = |_: Degenerate| t.get("undefined_light_on_plane").to_owned();
    let t_minus_l = MatrixEntry {
        symbolic_cells: Some(translation_cells("−")),
        ..MatrixEntry::new(
            "T(−L)",
            t.get("matrix_to_origin"),
            "T(−x_l, −y_l, −z_l)",
            Ok(translation(-light)),
        )
    };
    let m = MatrixEntry::new("M", t.get("matrix_projection"), "M(y_l)", m).with_cells([
        ["1", "0", "0", "0"],
        ["0", "1", "0", "0"],
        ["0", "0", "1", "0"],
        ["0", "−1/y_l", "0", "0"],
    ]);
    let t_l = MatrixEntry {
        symbolic_cells: Some(translation_cells("")),
        ..MatrixEntry::new(
            "T(L)",
            t.get("matrix_back"),
            "T(x_l, y_l, z_l)",
            Ok(translation(light)),
        )
    };
    let s = MatrixEntry::new(
        "S",
        t.get("matrix_shadow"),
        "S = T(L)·M·T(−L)",
        shadow_matrix(light).map_err(undefined),
    )
    .with_cells([
        ["1", "−x_l/y_l", "0", "0"],
        ["0", "0", "0", "0"],
        ["0", "−z_l/y_l", "1", "0"],
        ["0", "−1/y_l", "0", "1"],
    ]);
    vec![t_minus_l, m, t_l, s]
}

/// The symbolic cells of T(±L): `sign` is `−` or empty.
fn translation_cells(sign: &str) -> [[String; 4]; 4] {
    let t = |axis: &str| format!("{sign}{axis}_l");
    [
        ["1".into(), "0".into(), "0".into(), t("x")],
        ["0".into(), "1".into(), "0".into(), t("y")],
        ["0".into(), "0".into(), "1".into(), t("z")],
        ["0".into(), "0".into(), "0".into(), "1".into()],
    ]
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
