//! What the panel shows: M(d), the chain (M · p) ÷ w on the followed vertex, the closed form
//! beside the matrix route, and a notice for every degenerate input.

use super::math::{closed_form, project, simple_perspective, Degenerate, Side};
use super::state::CHAIN;
use super::Perspective;
use crate::i18n::Language;
use crate::i18n::Text;
use crate::lesson::{Explain, Lesson};
use crate::numfmt::num;
use crate::report::{vertex_stages, Fact, MatrixEntry, Notice, Report};

impl Explain for Perspective {
    fn report(&self, lang: Language) -> Report {
        let t = self.text(lang);
        let m = simple_perspective(self.d)
            .map_err(|Degenerate::PlaneThroughCentre| t.get("undefined_d_zero").to_owned());
        let matrix = MatrixEntry::new("M", t.get("matrix_m"), "M(d)", m.clone()).with_cells([
            ["1", "0", "0", "0"],
            ["0", "1", "0", "0"],
            ["0", "0", "1", "0"],
            ["0", "0", "1/d", "0"],
        ]);
        let (vertex_name, vertex_position) = self.tracked_vertex();
        let chain = CHAIN.entry(t, self.step, &["M"], vertex_name);
        let vertex = vertex_stages(
            &chain,
            std::slice::from_ref(&m),
            vertex_position.extend(1.0),
            t.get("at_infinity_short"),
        );
        let mut notices = Vec::new();
        let mut facts = Vec::new();
        match project(self.p, self.d) {
            Err(Degenerate::PlaneThroughCentre) => notices.push(Notice::warning(
                t.fill("notice_d_zero", &[("d", num(self.last_valid_d, 2))]),
            )),
            Ok(projection) => {
                match projection.side {
                    Side::AtInfinity => notices.push(Notice::warning(t.get("notice_at_infinity"))),
                    Side::Behind => notices.push(Notice::warning(t.get("notice_behind"))),
                    Side::InFront => {}
                }
                facts = self.closed_form_beside_the_matrix(t, vertex_position);
            }
        }
        if self.d > 0.0 {
            notices.push(Notice::info(t.get("notice_d_positive")));
        }
        if self.show_cube && !self.cube_projects(self.picture_d()) {
            notices.push(Notice::info(t.get("notice_cube_not_projected")));
        }
        Report {
            matrices: vec![matrix],
            chains: vec![chain],
            vertex,
            facts,
            notices,
        }
    }
}

impl Perspective {
    /// The followed vertex (p or a cube corner) projected by the closed form
    /// (x/(z/d), y/(z/d)) and by the matrix route, side by side, and its w.
    fn closed_form_beside_the_matrix(&self, t: Text, vertex: glam::Vec3) -> Vec<Fact> {
        let at_infinity = || t.get("at_infinity_short").to_owned();
        let closed = closed_form(vertex, self.d);
        let tracked = project(vertex, self.d).ok();
        vec![
            Fact::new(
                t.get("fact_closed_form"),
                closed.map_or_else(at_infinity, |xy| {
                    format!("({}, {})", num(xy.x, 3), num(xy.y, 3))
                }),
            ),
            Fact::new(
                t.get("fact_matrix_route"),
                tracked
                    .and_then(|t| t.projected)
                    .map_or_else(at_infinity, |p| {
                        format!("({}, {})", num(p.x, 3), num(p.y, 3))
                    }),
            ),
            Fact::new("w = z/d", num(tracked.map_or(0.0, |t| t.q.w), 3)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::Language;
    use crate::lesson::prelude::*;

    #[test]
    fn d_zero_keeps_the_last_valid_picture_and_explains() {
        let mut lesson = Perspective::default();
        lesson.load_state("d=-3");
        lesson.d = 0.0;
        lesson.settle();
        assert_eq!(lesson.picture_d(), -3.0);
        for lang in Language::ALL {
            let report = lesson.report(lang);
            assert!(report.matrices[0].value.is_err());
            assert!(report.warns());
            assert!(report
                .vertex
                .iter()
                .all(|s| s.homogeneous.is_none_or(glam::Vec4::is_finite)));
        }
    }

    #[test]
    fn a_picked_corner_is_followed_through_the_chain() {
        let mut lesson = Perspective::default();
        lesson.pick_handle(super::super::state::CORNER_HANDLES.handle(2));
        let corner = lesson.cube_corners()[2];
        let report = lesson.report(Language::En);
        assert_eq!(report.chains[0].vertex_name, "v3");
        assert_eq!(report.vertex[0].homogeneous, Some(corner.extend(1.0)));
        let expected = project(corner, lesson.d).ok().and_then(|p| p.projected);
        assert_eq!(report.vertex[1].divided, expected);
    }
}
