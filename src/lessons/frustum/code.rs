//! The code of the current state: glFrustum's six arguments are the lesson's planes
//! (gluPerspective's four give them in field-of-view mode), and the same matrix made factor
//! by factor: S and T as calls, N through glMultMatrixf (it has no call).

use super::math::{factors, Planes};
use super::state::{Mode, ASPECT, FAR, FOVY, NEAR};
use super::Frustum;
use crate::code::listing::{call, param, separated};
use crate::code::{declare_param, gl, lesson_listing, Flavor, Listing, Writer};
use crate::i18n::{tr, Language};
use crate::lesson::{Code, Lesson};
use crate::lessons::ortho::code::{box_factors, plane_params, projection};
use crate::lessons::ortho::math::Volume;

impl Code for Frustum {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let frustum = self.frustum();
        let planes = frustum.unwrap_or(self.planes);
        let as_volume =
            |p: &Planes| Volume::from_array([p.left, p.right, p.bottom, p.top, p.near, p.far]);
        let perspective_args = || {
            separated([
                param(self.fovy_deg, 1, FOVY.key, None),
                param(self.aspect, 2, ASPECT.key, None),
                param(self.planes.near, 2, NEAR.key, None),
                param(self.planes.far, 2, FAR.key, None),
            ])
        };
        let header = |w: &mut Writer, flavor: Flavor| match self.mode {
            Mode::Planes => {
                declare_param(
                    w,
                    flavor,
                    t,
                    "planes",
                    plane_params(&as_volume(&planes), true),
                );
            }
            Mode::FieldOfView => {
                declare_param(w, flavor, t, "perspective", perspective_args());
            }
        };
        let body = |w: &mut Writer, _: &crate::scene::View| {
            let Ok(f) = frustum else {
                w.code("glMatrixMode(GL_PROJECTION);");
                w.code("glLoadIdentity();");
                w.comment(tr(lang, "code_undefined"));
                return;
            };
            let by_factor = |w: &mut Writer| {
                box_factors(w, t, &f.box_after_division());
                if let Ok([_, _, n]) = factors(&f) {
                    w.applying("N", |w| gl::mult_matrix(w, lang, "N", &n));
                }
            };
            let bound = self.mode == Mode::Planes;
            let by_call = |w: &mut Writer| {
                let gl_frustum = call("glFrustum", plane_params(&as_volume(&f), bound));
                if bound {
                    w.commented(gl_frustum, t.get("code_gl_frustum"));
                    return;
                }
                let perspective = call("gluPerspective", perspective_args());
                w.commented(perspective, t.get("code_glu_perspective"));
                let same = crate::code::Line {
                    pieces: gl_frustum,
                    ..Default::default()
                }
                .code_text();
                w.comment(t.get("code_same_as").replace("{call}", &same));
            };
            projection(w, lang, &by_factor, &by_call, &|_| {}, "drawCubes();");
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}
