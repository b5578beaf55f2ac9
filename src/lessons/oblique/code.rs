//! The code of the current state: OpenGL has no call for an oblique projection, so H(θ, φ)
//! goes in with glMultMatrixf after glOrtho — called after, it is applied first, as in
//! P = M_orth · S · T · H.

use super::math::shear;
use super::state::{PHI, THETA, VIEW_VOLUME};
use super::Oblique;
use crate::code::listing::{call, code, num, param};
use crate::code::{declare, gl, lesson_listing, say, Flavor, Listing, Writer};
use crate::i18n::Language;
use crate::lesson::{Code, Lesson};
use crate::lessons::ortho::code::{box_factors, plane_params};

impl Code for Oblique {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let header = |w: &mut Writer, flavor: Flavor| {
            w.comment(t.get("code_title"));
            declare(
                w,
                flavor,
                "theta",
                vec![param(self.theta_deg, 2, THETA.key, None)],
                t.get("code_theta"),
            );
            declare(
                w,
                flavor,
                "phi",
                vec![param(self.phi_deg, 2, PHI.key, None)],
                t.get("code_phi"),
            );
        };
        let body = |w: &mut Writer, _: &crate::scene::View| {
            w.code("glMatrixMode(GL_PROJECTION);");
            w.code("glLoadIdentity();");
            w.code("#ifdef FACTOR_BY_FACTOR");
            w.applying("M_orth", |w| {
                w.commented(
                    call("glScalef", vec![num(1.0, 1), num(1.0, 1), num(0.0, 1)]),
                    t.get("code_m_orth"),
                );
            });
            box_factors(w, t, &VIEW_VOLUME);
            w.code("#else");
            w.commented(
                call("glOrtho", plane_params(&VIEW_VOLUME, false)),
                t.get("code_gl_ortho"),
            );
            w.code("#endif");
            match shear(self.theta(), self.phi()) {
                Ok(h) => w.applying("H", |w| {
                    w.comment(t.get("code_h"));
                    gl::mult_matrix(w, lang, "H", &h);
                }),
                Err(_) => w.comment(say(lang, "code_undefined")),
            }
            w.code("glMatrixMode(GL_MODELVIEW);");
            w.commented(
                vec![code("glLoadIdentity();")],
                say(lang, "code_eye_at_origin"),
            );
            w.code("drawCube();");
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}
