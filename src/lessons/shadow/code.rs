//! The code of the current state: the lecture's planar shadow — the objects drawn a second
//! time through S with glMultMatrixf (column-major: S's fourth row goes into entries 3, 7,
//! 11 and 15), over a stencil that keeps the shadow on the plane and darkens each pixel
//! once, lifted off the plane by glPolygonOffset; a soft shadow adds one pass per light
//! sample in the accumulation buffer.

use glam::Vec4;

use super::state::{LIGHT, PLANE, SAMPLES};
use super::Shadow;
use crate::code::listing::{call, code, num, param, separated, Piece};
use crate::code::{declare, declare_param, gl, lesson_listing, Flavor, Listing, Writer};
use crate::i18n::{tr, Language};
use crate::lesson::{Code, Lesson};

/// A four-vector parameter's components, bound to `key` (the light's w, a kind rather than a
/// number to drag, as it is: the controls switch it).
fn vector4_param(v: Vec4, key: &str, bind_w: bool) -> Vec<Piece> {
    separated(v.to_array().into_iter().enumerate().map(|(i, c)| {
        if i < 3 || bind_w {
            param(c, 2, key, Some(i))
        } else {
            num(c, 1)
        }
    }))
}

impl Code for Shadow {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let setup = self.setup();
        let header = |w: &mut Writer, flavor: Flavor| {
            declare(
                w,
                flavor,
                "L",
                vector4_param(self.light, LIGHT.key, false),
                t.get("code_light"),
            );
            declare_param(
                w,
                flavor,
                t,
                "plane",
                vector4_param(self.plane, PLANE.key, true),
            );
        };
        let body = |w: &mut Writer, view: &crate::scene::View| {
            gl::world_camera(w, lang, view, aspect);
            w.blank();
            w.code("glLightfv(GL_LIGHT0, GL_POSITION, L);");
            w.commented(vec![code("drawPlane(plane);")], t.get("code_draw_plane"));
            w.code("drawObjects();");
            w.blank();
            let (Ok(factors), Ok(s)) = (setup.factors(), setup.matrix()) else {
                w.comment(tr(lang, "code_undefined"));
                return;
            };
            w.comment(t.get("code_stencil"));
            w.code("glEnable(GL_STENCIL_TEST);");
            w.code("glStencilFunc(GL_EQUAL, 1, 0xFF);");
            w.code("glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);");
            w.comment(t.get("code_polygon_offset"));
            w.code("glEnable(GL_POLYGON_OFFSET_FILL);");
            w.code("glPolygonOffset(-1.0, -1.0);");
            w.code("glDisable(GL_LIGHTING);");
            w.code("glEnable(GL_BLEND);");
            w.code("glColor4f(0.0, 0.0, 0.0, 0.45);");
            w.code("glPushMatrix();");
            let names = setup.factor_names();
            let pivot = setup.pivot();
            w.code("#ifdef FACTOR_BY_FACTOR");
            w.applying(names[0], |w| {
                w.line(call(
                    "glTranslatef",
                    pivot.to_array().map(|c| num(c, 4)).to_vec(),
                ));
            });
            w.applying(names[1], |w| {
                gl::mult_matrix(w, lang, names[1], &factors[1]);
            });
            w.applying(names[2], |w| {
                w.line(call(
                    "glTranslatef",
                    (-pivot).to_array().map(|c| num(c, 4)).to_vec(),
                ));
            });
            w.code("#else");
            w.comment(t.get("code_column_major_trap"));
            gl::mult_matrix(w, lang, "S", &s);
            w.code("#endif");
            w.code("drawObjects();");
            w.code("glPopMatrix();");
            w.code("glDisable(GL_BLEND);");
            w.code("glEnable(GL_LIGHTING);");
            w.code("glDisable(GL_POLYGON_OFFSET_FILL);");
            w.code("glDisable(GL_STENCIL_TEST);");
            if self.is_soft() {
                w.blank();
                w.comment(t.get("code_accum"));
                w.line(vec![
                    code("for (int i = 0; i < "),
                    param(self.samples as f32, 0, SAMPLES.key, None),
                    code("; i++) {"),
                ]);
                w.indented(|w| {
                    w.code("drawShadowFrom(lightSample(L, i));");
                    w.line(vec![
                        code("glAccum(GL_ACCUM, 1.0 / "),
                        num(self.samples as f32, 0),
                        code(");"),
                    ]);
                });
                w.code("}");
                w.code("glAccum(GL_RETURN, 1.0);");
            }
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}
