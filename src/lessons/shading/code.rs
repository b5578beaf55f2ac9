//! The code of the current state: glShadeModel (GL_FLAT or GL_SMOOTH — fixed-function
//! OpenGL lights at the vertices only, so the app's per-fragment Phong has no call, which
//! the listing says), the calls that define each light (glLightfv with w = 1 for a point, a
//! spot's direction, cutoff and exponent, w = 0 for a directional light) and the material
//! (glMaterialfv). The WebGL2 flavour's shaders carry the same Phong model the app draws.

use glam::Vec3;

use super::lights::{LightKind, LightSetting};
use super::Shading;
use crate::code::listing::{call, code, param, Piece};
use crate::code::{declare_param, gl, lesson_listing, vector_param, Flavor, Listing, Writer};
use crate::i18n::{Language, Text};
use crate::lesson::{Code, Lesson};
use crate::scene::ShadingMode;

/// `{ r, g, b, 1.0 }` of a vector parameter.
fn rgba(v: Vec3, key: &str) -> Vec<Piece> {
    let mut pieces = vector_param(v, 2, key);
    pieces.push(code(", 1.0"));
    pieces
}

fn array(w: &mut Writer, name: &str, values: Vec<Piece>) {
    let mut pieces = vec![code(format!("const GLfloat {name}[] = {{ "))];
    pieces.extend(values);
    pieces.push(code(" };"));
    w.line(pieces);
}

fn light(w: &mut Writer, t: Text, index: usize, light: &LightSetting) {
    let key = format!("l{}", index + 1);
    let gl_light = format!("GL_LIGHT{index}");
    let name = format!("light{index}");
    w.comment(
        t.get("code_light_of_kind")
            .replace("{i}", &(index + 1).to_string())
            .replace("{kind}", t.get(light.kind.text_key())),
    );
    if !light.on {
        w.line(vec![code(format!("glDisable({gl_light});"))]);
        return;
    }
    w.line(vec![code(format!("glEnable({gl_light});"))]);
    let position = if light.kind == LightKind::Directional {
        let mut p = vector_param(light.direction, 2, &format!("{key}d"));
        p.push(code(", 0.0"));
        p
    } else {
        let mut p = vector_param(light.position, 2, &format!("{key}p"));
        p.push(code(", 1.0"));
        p
    };
    array(w, &format!("{name}_position"), position);
    w.commented(
        vec![code(format!(
            "glLightfv({gl_light}, GL_POSITION, {name}_position);"
        ))],
        t.get(if light.kind == LightKind::Directional {
            "code_w_zero"
        } else {
            "code_w_one"
        }),
    );
    array(
        w,
        &format!("{name}_color"),
        rgba(light.color, &format!("{key}c")),
    );
    w.code(format!("glLightfv({gl_light}, GL_DIFFUSE, {name}_color);"));
    w.code(format!("glLightfv({gl_light}, GL_SPECULAR, {name}_color);"));
    if light.kind.is_positioned() {
        let k = format!("{key}k");
        for (i, which) in [
            "GL_CONSTANT_ATTENUATION",
            "GL_LINEAR_ATTENUATION",
            "GL_QUADRATIC_ATTENUATION",
        ]
        .into_iter()
        .enumerate()
        {
            w.line(vec![
                code(format!("glLightf({gl_light}, {which}, ")),
                param(light.attenuation[i], 3, &k, Some(i)),
                code(");"),
            ]);
        }
    }
    if light.kind == LightKind::Spot {
        array(
            w,
            &format!("{name}_axis"),
            vector_param(light.direction, 2, &format!("{key}d")),
        );
        w.code(format!(
            "glLightfv({gl_light}, GL_SPOT_DIRECTION, {name}_axis);"
        ));
        w.line(vec![
            code(format!("glLightf({gl_light}, GL_SPOT_CUTOFF, ")),
            param(light.cutoff_deg, 1, &format!("{key}cut"), None),
            code(");"),
        ]);
        w.line(vec![
            code(format!("glLightf({gl_light}, GL_SPOT_EXPONENT, ")),
            param(light.exponent, 1, &format!("{key}exp"), None),
            code(");"),
        ]);
    }
}

impl Code for Shading {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let header = |w: &mut Writer, flavor: Flavor| {
            declare_param(w, flavor, t, "ka", vector_param(self.ka, 2, "ka"));
            declare_param(w, flavor, t, "kd", vector_param(self.kd, 2, "kd"));
            declare_param(w, flavor, t, "ks", vector_param(self.ks, 2, "ks"));
            declare_param(
                w,
                flavor,
                t,
                "alpha",
                vec![param(self.alpha, 1, "alpha", None)],
            );
        };
        let body = |w: &mut Writer, view: &crate::scene::View| {
            gl::world_camera(w, lang, view, aspect);
            w.blank();
            let (model, comment) = match self.mode {
                ShadingMode::Flat => ("GL_FLAT", "code_flat_model"),
                ShadingMode::Gouraud => ("GL_SMOOTH", "code_smooth_model"),
                ShadingMode::Phong => ("GL_SMOOTH", "code_no_phong"),
                ShadingMode::Unlit => ("GL_FLAT", "code_unlit_model"),
            };
            w.commented(
                vec![code(format!("glShadeModel({model});"))],
                t.get(comment),
            );
            if self.mode == ShadingMode::Unlit {
                w.code("glDisable(GL_LIGHTING);");
            } else {
                w.code("glEnable(GL_LIGHTING);");
            }
            array(w, "ambient", rgba(self.ambient, "amb"));
            w.code("glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);");
            w.blank();
            for (i, setting) in self.lights.iter().enumerate() {
                light(w, t, i, setting);
                w.blank();
            }
            w.comment(t.get("code_material"));
            array(w, "ka4", rgba(self.ka, "ka"));
            array(w, "kd4", rgba(self.kd, "kd"));
            array(w, "ks4", rgba(self.ks, "ks"));
            w.code("glMaterialfv(GL_FRONT, GL_AMBIENT, ka4);");
            w.code("glMaterialfv(GL_FRONT, GL_DIFFUSE, kd4);");
            w.code("glMaterialfv(GL_FRONT, GL_SPECULAR, ks4);");
            let shininess = call(
                "glMaterialf",
                vec![
                    code("GL_FRONT, GL_SHININESS"),
                    param(self.alpha, 1, "alpha", None),
                ],
            );
            if self.alpha > 128.0 {
                w.commented(shininess, t.get("code_shininess_limit"));
            } else {
                w.line(shininess);
            }
            w.code("drawSphere();");
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}
