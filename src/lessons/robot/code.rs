//! The code of the current state: the classic robot.c display function — each part drawn
//! after the calls that place it, so M_upper = R_b · T_lu · R_lu · T_uu · R_uu is the order
//! of the calls — beside the slide's listing where it differs (its arms turn about y).

use super::math::{BASE_HEIGHT, LOWER_LENGTH};
use super::state::{PHI, PSI, THETA};
use super::Robot;
use crate::code::listing::{code, num, param, Line};
use crate::code::{declare, gl, lesson_listing, Flavor, Listing, Writer};
use crate::i18n::Language;
use crate::lesson::{Code, Lesson};

impl Code for Robot {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let a = self.angles;
        let header = |w: &mut Writer, flavor: Flavor| {
            w.comment(t.get("code_title"));
            declare(
                w,
                flavor,
                "theta",
                vec![param(a.theta_deg, 1, THETA.key, None)],
                t.get("code_theta"),
            );
            declare(
                w,
                flavor,
                "phi",
                vec![param(a.phi_deg, 1, PHI.key, None)],
                t.get("code_phi"),
            );
            declare(
                w,
                flavor,
                "psi",
                vec![param(a.psi_deg, 1, PSI.key, None)],
                t.get("code_psi"),
            );
        };
        let body = |w: &mut Writer, view: &crate::scene::View| {
            gl::world_camera(w, lang, view, aspect);
            w.blank();
            w.code("void display(void) {");
            w.indented(|w| {
                w.applying("R_b", |w| {
                    w.line(vec![
                        code("glRotatef("),
                        param(a.theta_deg, 1, THETA.key, None),
                        code(", 0.0, 1.0, 0.0);"),
                    ]);
                });
                w.code("base();");
                w.applying("T_lu", |w| {
                    w.line(vec![
                        code("glTranslatef(0.0, "),
                        num(BASE_HEIGHT, 1),
                        code(", 0.0);"),
                    ]);
                });
                w.applying("R_lu", |w| self.arm_turn(w, t, a.phi_deg, PHI.key));
                w.code("lowerArm();");
                w.applying("T_uu", |w| {
                    w.line(vec![
                        code("glTranslatef(0.0, "),
                        num(LOWER_LENGTH, 1),
                        code(", 0.0);"),
                    ]);
                });
                w.applying("R_uu", |w| self.arm_turn(w, t, a.psi_deg, PSI.key));
                w.code("upperArm();");
            });
            w.code("}");
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}

impl Robot {
    /// `glRotatef(angle, 0, 0, 1)` for an arm (about y with the slide's axes), with the
    /// slide's version beside it where it differs.
    fn arm_turn(&self, w: &mut Writer, t: crate::i18n::Text, angle: f32, key: &str) {
        let axis = |slide: bool| {
            if slide {
                "0.0, 1.0, 0.0"
            } else {
                "0.0, 0.0, 1.0"
            }
        };
        let pieces = |slide: bool| {
            vec![
                code("glRotatef("),
                param(angle, 1, key, None),
                code(format!(", {});", axis(slide))),
            ]
        };
        let slide_text = Line {
            pieces: pieces(true),
            ..Line::default()
        }
        .code_text();
        let line = if self.slide_axes {
            w.commented(pieces(true), t.get("code_slide_axes"))
        } else {
            w.line(pieces(false))
        };
        if !self.slide_axes {
            line.slide = Some((slide_text, t.get("code_slide_label").to_owned()));
        }
    }
}
