//! The code of the current state: each instance of the table is its symbol drawn under
//! glPushMatrix with M = T · R · S (called in that order, so S acts first); the car is the
//! lecture's `carro()` made real — a function per symbol, the wheels under glPushMatrix /
//! glPopMatrix, the car moved by r · θ and each wheel turned by θ.

use glam::Vec3;

use super::math::Instance;
use super::state::{Model, Part, ANGLE, OFFSET, RADIUS, START};
use super::Instances;
use crate::code::listing::{call, code, num, param, separated, Piece};
use crate::code::{declare_scalar, gl, lesson_listing, Flavor, Listing, Writer};
use crate::i18n::{Language, Text};
use crate::lesson::{Code, Lesson};

/// A row's three numbers from entry `first` of its link value (`i1=cube,sx,sy,sz,…`).
fn row_numbers(v: Vec3, key: &str, first: usize) -> Vec<Piece> {
    let components = v.to_array().into_iter().enumerate();
    separated(components.map(|(i, c)| param(c, 2, key, Some(first + i))))
}

fn instance(w: &mut Writer, t: Text, index: usize, row: &Instance) {
    let key = format!("i{}", index + 1);
    let symbol = row.symbol.name();
    w.comment(
        t.get("code_instance")
            .replace("{i}", &(index + 1).to_string())
            .replace("{symbol}", symbol),
    );
    w.code("glPushMatrix();");
    w.applying("T", |w| {
        w.line(call("glTranslatef", row_numbers(row.translation, &key, 7)));
    });
    w.applying("R", |w| {
        for (axis, c) in [
            (2, "0.0, 0.0, 1.0"),
            (1, "0.0, 1.0, 0.0"),
            (0, "1.0, 0.0, 0.0"),
        ] {
            w.line(vec![
                code("glRotatef("),
                param(row.rotation_deg[axis], 1, &key, Some(4 + axis)),
                code(format!(", {c});")),
            ]);
        }
    });
    w.applying("S", |w| {
        w.line(call("glScalef", row_numbers(row.scale, &key, 1)));
    });
    let mut name = symbol.to_owned();
    if let Some(first) = name.get_mut(0..1) {
        first.make_ascii_uppercase();
    }
    w.code(format!("draw{name}();"));
    w.code("glPopMatrix();");
}

impl Instances {
    fn car_code(&self, w: &mut Writer, t: Text) {
        let r = self.wheel_radius;
        w.comment(t.get("code_symbols"));
        w.code("void chassis(void) {");
        w.indented(|w| {
            w.code("glPushMatrix();");
            w.code("glScalef(3.0, 0.7, 1.6);");
            w.code("drawCube();");
            w.code("glPopMatrix();");
        });
        w.code("}");
        w.code("void wheel(void) {");
        w.indented(|w| {
            w.code("glPushMatrix();");
            w.code("glRotatef(90.0, 1.0, 0.0, 0.0);");
            w.line(call(
                "glScalef",
                vec![num(2.0 * r, 2), num(0.3, 1), num(2.0 * r, 2)],
            ));
            w.code("drawCylinder();");
            w.code("glPopMatrix();");
        });
        w.code("}");
        w.blank();
        w.comment(t.get("code_car"));
        w.code("void car(void) {");
        w.indented(|w| {
            w.code("glPushMatrix();");
            w.commented(
                vec![
                    code("glTranslatef("),
                    param(self.start_x, 2, START.key, None),
                    code(" + "),
                    param(r, 2, RADIUS.key, None),
                    code(" * "),
                    num(self.wheel_angle_deg.to_radians(), 4),
                    code(", 0.0, 0.0);"),
                ],
                t.get("code_rolled"),
            );
            w.code("glPushMatrix();");
            w.line(vec![
                code("glTranslatef(0.0, "),
                num(r + 0.45, 2),
                code(", 0.0);"),
            ]);
            if self.model == Model::Flat {
                w.line(vec![
                    code("glTranslatef("),
                    param(self.chassis_offset, 2, OFFSET.key, None),
                    code(", 0.0, 0.0);"),
                ]);
            }
            w.code("chassis();");
            w.code("glPopMatrix();");
            for (x, z) in [(1.05, 0.95), (1.05, -0.95), (-1.05, 0.95), (-1.05, -0.95)] {
                w.code("glPushMatrix();");
                w.line(vec![
                    code("glTranslatef("),
                    num(x, 2),
                    code(", "),
                    num(r, 2),
                    code(", "),
                    num(z, 2),
                    code(");"),
                ]);
                w.commented(
                    vec![
                        code("glRotatef(-"),
                        param(self.wheel_angle_deg, 1, ANGLE.0.key, None),
                        code(", 0.0, 0.0, 1.0);"),
                    ],
                    t.get("code_wheel_turn"),
                );
                w.code("wheel();");
                w.code("glPopMatrix();");
            }
            w.code("glPopMatrix();");
        });
        w.code("}");
    }
}

impl Code for Instances {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let header = |w: &mut Writer, flavor: Flavor| {
            if self.part == Part::Car {
                declare_scalar(w, flavor, t, ("r", self.wheel_radius, 2), RADIUS.key);
                declare_scalar(
                    w,
                    flavor,
                    t,
                    ("theta", self.wheel_angle_deg, 1),
                    ANGLE.0.key,
                );
            }
        };
        let body = |w: &mut Writer, view: &crate::scene::View| {
            gl::world_camera(w, lang, view, aspect);
            w.blank();
            match self.part {
                Part::Table => {
                    for (i, row) in self.rows.iter().enumerate() {
                        instance(w, t, i, row);
                    }
                }
                Part::Car => {
                    self.car_code(w, t);
                    w.blank();
                    w.code("car();");
                }
            }
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}
