//! The code of the current state: glOrtho's six arguments are the lesson's planes, and the
//! same matrix made factor by factor shows S and T as the calls that make them (M_orth has
//! no call: OpenGL keeps z for the depth test, and the window drops it).

use super::math::{to_centre, to_cube, Volume};
use super::state::{BOTTOM, FAR, LEFT, NEAR, RIGHT, TOP};
use super::Ortho;
use crate::code::listing::{call, code, num, param, separated, Piece};
use crate::code::{declare_param, lesson_listing, Flavor, Listing, Writer};
use crate::i18n::{tr, Language, Text};
use crate::lesson::{Code, Lesson};

/// Digits of the planes as the link writes them.
const PLANE_DECIMALS: usize = 2;

impl Code for Ortho {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let v = self.volume;
        let header = |w: &mut Writer, flavor: Flavor| {
            declare_param(w, flavor, t, "planes", plane_params(&v, true));
        };
        let body = |w: &mut Writer, _: &crate::scene::View| {
            let by_factor = |w: &mut Writer| {
                m_orth(w, t);
                box_factors(w, t, &v);
            };
            let by_call = |w: &mut Writer| {
                w.commented(
                    call("glOrtho", plane_params(&v, true)),
                    t.get("code_gl_ortho"),
                );
            };
            projection(w, lang, &by_factor, &by_call, &|_| {}, "drawCubes();");
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}

/// The projection stack of a normalization: made factor by factor (`#ifdef
/// FACTOR_BY_FACTOR`) or with OpenGL's one call, then `after` (what follows the call: the
/// oblique shear), and the scene drawn with the eye at the origin.
pub(crate) fn projection(
    w: &mut Writer,
    lang: Language,
    by_factor: &dyn Fn(&mut Writer),
    by_call: &dyn Fn(&mut Writer),
    after: &dyn Fn(&mut Writer),
    draw: &str,
) {
    w.code("glMatrixMode(GL_PROJECTION);");
    w.code("glLoadIdentity();");
    w.code("#ifdef FACTOR_BY_FACTOR");
    by_factor(w);
    w.code("#else");
    by_call(w);
    w.code("#endif");
    after(w);
    w.code("glMatrixMode(GL_MODELVIEW);");
    w.commented(
        vec![code("glLoadIdentity();")],
        tr(lang, "code_eye_at_origin"),
    );
    w.code(draw);
}

/// M_orth as the call that makes it: `glScalef(1, 1, 0)` flattens z.
pub(crate) fn m_orth(w: &mut Writer, t: Text) {
    w.applying("M_orth", |w| {
        let flatten = [1.0, 1.0, 0.0].map(|c| num(c, 1)).to_vec();
        w.commented(call("glScalef", flatten), t.get("code_m_orth"));
    });
}

/// The six planes as numbers bound to their keys (`l` … `f`, the lesson's parameters when
/// `bound`), glOrtho's order.
pub(crate) fn plane_params(v: &Volume, bound: bool) -> Vec<Piece> {
    let keys = [LEFT, RIGHT, BOTTOM, TOP, NEAR, FAR].map(|p| p.key);
    separated(v.to_array().into_iter().zip(keys).map(|(value, key)| {
        if bound {
            param(value, PLANE_DECIMALS, key, None)
        } else {
            num(value, PLANE_DECIMALS)
        }
    }))
}

/// `glScalef` for S and `glTranslatef` for T of the box `v` (in the chain's order: S is
/// called first, so it is applied last), or a comment while the box is flat.
pub(crate) fn box_factors(w: &mut Writer, t: Text, v: &Volume) {
    let Ok(s) = to_cube(v) else {
        w.comment(tr(t.lang, "code_undefined"));
        return;
    };
    let tr = to_centre(v);
    w.applying("S", |w| {
        let d = [s.x_axis.x, s.y_axis.y, s.z_axis.z];
        w.commented(
            call("glScalef", d.map(|c| num(c, 4)).to_vec()),
            t.get("code_s"),
        );
    });
    w.applying("T", |w| {
        let d = tr.w_axis;
        w.commented(
            call("glTranslatef", vec![num(d.x, 4), num(d.y, 4), num(d.z, 4)]),
            t.get("code_t"),
        );
    });
}
