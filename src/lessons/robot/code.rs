//! The code of the current state: the classic robot.c display function — each part drawn
//! after the calls that place it, so M_upper = R_b · T_lu · R_lu · T_uu · R_uu is the order
//! of the calls — beside the slide's listing where it differs (its arms turn about y).

use super::math::{BASE_HEIGHT, LOWER_LENGTH};
use super::state::{PHI, PSI, THETA};
use super::Robot;
use crate::code::listing::{code, num, param, Line};
use crate::code::{declare_scalar, gl, lesson_listing, Flavor, Listing, Writer};
use crate::i18n::Language;
use crate::lesson::{Code, Lesson};

impl Code for Robot {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let a = self.angles;
        let header = |w: &mut Writer, flavor: Flavor| {
            declare_scalar(w, flavor, t, ("theta", a.theta_deg, 1), THETA.key);
            declare_scalar(w, flavor, t, ("phi", a.phi_deg, 1), PHI.key);
            declare_scalar(w, flavor, t, ("psi", a.psi_deg, 1), PSI.key);
        };
        let body = |w: &mut Writer, view: &crate::scene::View| {
            gl::world_camera(w, lang, view, aspect);
            w.blank();
            w.code("void display(void) {");
            w.indented(|w| {
                w.applying("R_b", |w| {
                    let theta = param(a.theta_deg, 1, THETA.key, None);
                    w.line(vec![code("glRotatef("), theta, code(", 0.0, 1.0, 0.0);")]);
                });
                w.code("base();");
                let arms = [
                    (
                        "T_lu",
                        BASE_HEIGHT,
                        "R_lu",
                        (a.phi_deg, PHI.key),
                        "lowerArm();",
                    ),
                    (
                        "T_uu",
                        LOWER_LENGTH,
                        "R_uu",
                        (a.psi_deg, PSI.key),
                        "upperArm();",
                    ),
                ];
                for (lift, height, turn, (angle, key), part) in arms {
                    w.applying(lift, |w| {
                        let up = num(height, 1);
                        w.line(vec![code("glTranslatef(0.0, "), up, code(", 0.0);")]);
                    });
                    w.applying(turn, |w| self.arm_turn(w, t, angle, key));
                    w.code(part);
                }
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
