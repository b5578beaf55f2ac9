//! The code of the current state: M(d) has no OpenGL call, so it goes in with glMultMatrixf
//! on the model-view stack, and the GPU's division by w = z/d puts the cube's image on the
//! plane z = d.

use super::math::simple_perspective;
use super::state::{D, O, P};
use super::Perspective;
use crate::code::listing::{call, code};
use crate::code::{
    declare_param, declare_scalar, gl, lesson_listing, vector_param, Flavor, Listing, Writer,
};
use crate::i18n::{tr, Language};
use crate::lesson::{Code, Lesson};

impl Code for Perspective {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let header = |w: &mut Writer, flavor: Flavor| {
            declare_scalar(w, flavor, t, ("d", self.d, 2), D.key);
            declare_param(w, flavor, t, "p", vector_param(self.p, 2, P.key));
            if self.show_cube {
                declare_param(w, flavor, t, "o", vector_param(self.cube_center, 2, O.key));
            }
        };
        let body = |w: &mut Writer, view: &crate::scene::View| {
            gl::world_camera(w, lang, view, aspect);
            w.blank();
            let Ok(m) = simple_perspective(self.d) else {
                w.comment(tr(lang, "code_undefined"));
                return;
            };
            // The cube at o, turned 30° about y (what `world_from_cube` is).
            let cube = |w: &mut Writer| {
                w.code("glPushMatrix();");
                let at = vector_param(self.cube_center, 2, O.key);
                w.line(call("glTranslatef", at));
                w.code("glRotatef(30.0, 0.0, 1.0, 0.0);");
                w.code("drawCube();");
                w.code("glPopMatrix();");
            };
            if self.show_cube {
                w.comment(t.get("code_cube"));
                cube(w);
                w.blank();
            }
            w.comment(t.get("code_image"));
            w.code("glPushMatrix();");
            w.applying("M", |w| gl::mult_matrix(w, lang, "M", &m));
            if self.show_cube {
                cube(w);
            }
            w.code("glBegin(GL_POINTS);");
            w.line(
                [
                    vec![code("glVertex3f(")],
                    vector_param(self.p, 2, P.key),
                    vec![code(");")],
                ]
                .concat(),
            );
            w.code("glEnd();");
            w.code("glPopMatrix();");
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}
