//! The code of the current state: OpenGL has no call for an oblique projection, so H(θ, φ)
//! goes in with glMultMatrixf after glOrtho — called after, it is applied first, as in
//! P = M_orth · S · T · H.

use super::math::shear;
use super::state::{PHI, THETA, VIEW_VOLUME};
use super::Oblique;
use crate::code::listing::call;
use crate::code::{declare_scalar, gl, lesson_listing, Flavor, Listing, Writer};
use crate::i18n::{tr, Language};
use crate::lesson::{Code, Lesson};
use crate::lessons::ortho::code::{box_factors, m_orth, plane_params, projection};

impl Code for Oblique {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let header = |w: &mut Writer, flavor: Flavor| {
            declare_scalar(w, flavor, t, ("theta", self.theta_deg, 2), THETA.key);
            declare_scalar(w, flavor, t, ("phi", self.phi_deg, 2), PHI.key);
        };
        let body = |w: &mut Writer, _: &crate::scene::View| {
            let by_factor = |w: &mut Writer| {
                m_orth(w, t);
                box_factors(w, t, &VIEW_VOLUME);
            };
            let by_call = |w: &mut Writer| {
                let call = call("glOrtho", plane_params(&VIEW_VOLUME, false));
                w.commented(call, t.get("code_gl_ortho"));
            };
            let shear = |w: &mut Writer| match shear(self.theta(), self.phi()) {
                Ok(h) => w.applying("H", |w| {
                    w.comment(t.get("code_h"));
                    gl::mult_matrix(w, lang, "H", &h);
                }),
                Err(_) => w.comment(tr(lang, "code_undefined")),
            };
            projection(w, lang, &by_factor, &by_call, &shear, "drawCube();");
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}
