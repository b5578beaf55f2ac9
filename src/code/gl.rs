//! OpenGL 1.x pieces every lesson's listing uses: the world view's camera as the calls that
//! make it, and a matrix the API has no call for, passed with glMultMatrixf.

use glam::{Mat4, Vec3};

use super::listing::{call, code, matrix_literal, num, Writer};
use crate::export::identifier;
use crate::i18n::{tr, Language};
use crate::scene::{Camera, OrbitCamera, View};

/// Digits after the point for computed matrix entries.
pub const MATRIX_DECIMALS: usize = 4;

/// `glMatrixMode(GL_PROJECTION); glLoadIdentity();` and the world view's projection, then
/// `glMatrixMode(GL_MODELVIEW); glLoadIdentity();` and its view — the camera the world view
/// draws with (`aspect`: the view's width over its height).
pub fn world_camera(w: &mut Writer, lang: Language, view: &View, aspect: f32) {
    w.comment(tr(lang, "code_gl_camera"));
    w.code("glMatrixMode(GL_PROJECTION);");
    w.code("glLoadIdentity();");
    match &view.camera {
        Camera::Orbit(orbit) => perspective(w, orbit, aspect),
        other => {
            let p = other.clip_from_eye(aspect);
            mult_matrix(w, lang, "P", &p);
        }
    }
    w.code("glMatrixMode(GL_MODELVIEW);");
    w.code("glLoadIdentity();");
    match &view.camera {
        Camera::Orbit(orbit) => look_at(w, orbit),
        other => mult_matrix(w, lang, "V", &other.eye_from_world()),
    }
}

/// `gluPerspective` with the orbit camera's field of view and planes.
fn perspective(w: &mut Writer, orbit: &OrbitCamera, aspect: f32) {
    let (near, far) = orbit.clip_planes();
    w.line(call(
        "gluPerspective",
        vec![
            num(orbit.fov_y_deg, 2),
            num(aspect, 4),
            num(near, 4),
            num(far, 3),
        ],
    ));
}

/// `gluLookAt` from the orbit camera's eye to its target, y up.
fn look_at(w: &mut Writer, orbit: &OrbitCamera) {
    let eye = orbit.eye_position();
    let mut args = vec3_args(eye, 4);
    args.extend(vec3_args(orbit.target, 4));
    args.extend(vec3_args(Vec3::Y, 1));
    w.line(call("gluLookAt", args));
}

/// A vector's three numbers.
fn vec3_args(v: Vec3, decimals: usize) -> Vec<super::Piece> {
    v.to_array().into_iter().map(|c| num(c, decimals)).collect()
}

/// `const GLfloat name[16] = { … };` in column-major order, and `glMultMatrixf(name);`,
/// with the comment on the order.
pub fn mult_matrix(w: &mut Writer, lang: Language, name: &str, m: &Mat4) {
    matrix_array(w, lang, name, m);
    w.line(vec![code(format!("glMultMatrixf({});", identifier(name)))]);
}

/// `const GLfloat name[16] = { … };` in column-major order, with the comment on the order
/// (the array is called by the matrix's identifier: `T(−L)` is `T_negL`).
fn matrix_array(w: &mut Writer, lang: Language, name: &str, m: &Mat4) {
    w.comment(tr(lang, "code_column_major").replace("{m}", name));
    w.code(format!("const GLfloat {}[16] = {{", identifier(name)));
    w.indented(|w| {
        for column in matrix_literal(m, MATRIX_DECIMALS) {
            w.line(column);
        }
    });
    w.code("};");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_matrix_goes_to_gl_as_its_columns() {
        let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
        let mut w = Writer::default();
        mult_matrix(&mut w, Language::En, "T", &m);
        let text = w.finish().text();
        // The translation is the fourth column: the last four numbers.
        assert!(
            text.contains("1.0, 2.0, 3.0, 1.0\n};\nglMultMatrixf(T);"),
            "{text}"
        );
    }
}
