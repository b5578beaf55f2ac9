//! The code of the current state: M(d) has no OpenGL call, so it goes in with glMultMatrixf
//! on the model-view stack, and the GPU's division by w = z/d puts the cube's image on the
//! plane z = d.

use super::math::simple_perspective;
use super::state::{D, O, P};
use super::Perspective;
use crate::code::listing::{call, code, param};
use crate::code::{declare, gl, lesson_listing, say, vector_param, Flavor, Listing, Writer};
use crate::i18n::Language;
use crate::lesson::{Code, Lesson};

impl Code for Perspective {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let header = |w: &mut Writer, flavor: Flavor| {
            w.comment(t.get("code_title"));
            declare(
                w,
                flavor,
                "d",
                vec![param(self.d, 2, D.key, None)],
                t.get("code_d"),
            );
            declare(
                w,
                flavor,
                "p",
                vector_param(self.p, 2, P.key),
                t.get("code_p"),
            );
            if self.show_cube {
                declare(
                    w,
                    flavor,
                    "o",
                    vector_param(self.cube_center, 2, O.key),
                    t.get("code_o"),
                );
            }
        };
        let body = |w: &mut Writer, view: &crate::scene::View| {
            gl::world_camera(w, lang, view, aspect);
            w.blank();
            let Ok(m) = simple_perspective(self.d) else {
                w.comment(say(lang, "code_undefined"));
                return;
            };
            if self.show_cube {
                w.comment(t.get("code_cube"));
                w.code("glPushMatrix();");
                w.line(call(
                    "glTranslatef",
                    vector_param(self.cube_center, 2, O.key),
                ));
                w.code("glRotatef(30.0, 0.0, 1.0, 0.0);");
                w.code("drawCube();");
                w.code("glPopMatrix();");
                w.blank();
            }
            w.comment(t.get("code_image"));
            w.code("glPushMatrix();");
            w.applying("M", |w| gl::mult_matrix(w, lang, "M", &m));
            if self.show_cube {
                w.code("glPushMatrix();");
                w.line(call(
                    "glTranslatef",
                    vector_param(self.cube_center, 2, O.key),
                ));
                w.code("glRotatef(30.0, 0.0, 1.0, 0.0);");
                w.code("drawCube();");
                w.code("glPopMatrix();");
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
