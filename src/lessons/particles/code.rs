//! The code of the current state: EP #1's update loop — the forces this state switches on
//! as a(x, v), one step of the chosen integrator, and a fixed time step dt spent out of the
//! frame's real time (so the motion does not depend on the frame rate) — in C beside the
//! OpenGL 1.x points, and in JavaScript for WebGL2.

use super::integrator::Integrator;
use super::state::{
    Config, ANCHOR, ATTRACTOR_POSITIONS, ATTRACTOR_SOFTENINGS, ATTRACTOR_STRENGTHS, DRAG, DT,
    GRAVITY, RESTITUTION, STIFFNESS, VORTEX_AXIS, VORTEX_CENTER, VORTEX_STRENGTH,
};
use super::Particles;
use crate::code::listing::{code, param};
use crate::code::{
    declare, declare_scalar, gl, lesson_listing, vector_param, Flavor, Listing, Writer,
};
use crate::i18n::{Language, Text};
use crate::lesson::{Code, Lesson};

/// The words that differ between C and JavaScript.
struct Syntax {
    vector: &'static str,
    function: &'static str,
}

fn syntax(flavor: Flavor) -> Syntax {
    match flavor {
        Flavor::Gl => Syntax {
            vector: "vec3",
            function: "vec3",
        },
        Flavor::WebGl2 => Syntax {
            vector: "const",
            function: "function",
        },
    }
}

/// `a(x, v)`: the sum of the terms that are on.
fn acceleration(w: &mut Writer, t: Text, flavor: Flavor, c: &Config) {
    let s = syntax(flavor);
    let args = match flavor {
        Flavor::Gl => "vec3 x, vec3 v",
        Flavor::WebGl2 => "x, v",
    };
    w.comment(t.get("code_acceleration"));
    w.code(format!("{} accel({args}) {{", s.function));
    w.indented(|w| {
        w.code(format!(
            "{} a = vec(0.0, 0.0, 0.0);",
            match flavor {
                Flavor::Gl => "vec3",
                Flavor::WebGl2 => "let",
            }
        ));
        if c.gravity.is_some() {
            w.commented(vec![code("a = add(a, g);")], t.get("code_gravity"));
        }
        for i in 0..c.attractors.min(2) {
            w.commented(
                vec![code(format!(
                    "a = add(a, attract(x, p{}, s{}, eps{}));",
                    i + 1,
                    i + 1,
                    i + 1
                ))],
                t.get("code_attractor"),
            );
        }
        if c.vortex.is_some() {
            w.commented(
                vec![code("a = add(a, swirl(x, vc, va, vs));")],
                t.get("code_vortex"),
            );
        }
        if c.drag.is_some() {
            w.commented(
                vec![code("a = add(a, scale(-drag, v));")],
                t.get("code_drag"),
            );
        }
        if c.spring.is_some() {
            w.commented(
                vec![code("a = add(a, scale(-k, sub(x, anchor)));")],
                t.get("code_spring"),
            );
        }
        w.code("return a;");
    });
    w.code("}");
}

/// One step of `integrator` on particle `p` with step `h`.
fn step(w: &mut Writer, t: Text, flavor: Flavor, integrator: Integrator) {
    let s = syntax(flavor);
    let (signature, v) = match flavor {
        Flavor::Gl => ("void step(Particle *p, float h)", "p->"),
        Flavor::WebGl2 => ("function step(p, h)", "p."),
    };
    w.comment(t.get(match integrator {
        Integrator::ExplicitEuler => "code_euler",
        Integrator::SemiImplicitEuler => "code_symplectic",
        Integrator::VelocityVerlet => "code_verlet",
        Integrator::Rk4 => "code_rk4",
    }));
    w.code(format!("{signature} {{"));
    w.indented(|w| {
        let x = format!("{v}x");
        let vel = format!("{v}v");
        match integrator {
            Integrator::ExplicitEuler => {
                w.code(format!("{} a = accel({x}, {vel});", s.vector));
                w.code(format!("{x} = add({x}, scale(h, {vel}));"));
                w.code(format!("{vel} = add({vel}, scale(h, a));"));
            }
            Integrator::SemiImplicitEuler => {
                w.code(format!("{vel} = add({vel}, scale(h, accel({x}, {vel})));"));
                w.code(format!("{x} = add({x}, scale(h, {vel}));"));
            }
            Integrator::VelocityVerlet => {
                w.code(format!("{} a0 = accel({x}, {vel});", s.vector));
                w.code(format!("{x} = add({x}, add(scale(h, {vel}), scale(0.5 * h * h, a0)));"));
                w.comment(t.get("code_verlet_predictor"));
                w.code(format!("{} predicted = add({vel}, scale(h, a0));", s.vector));
                w.code(format!("{} a1 = accel({x}, predicted);", s.vector));
                w.code(format!("{vel} = add({vel}, scale(0.5 * h, add(a0, a1)));"));
            }
            Integrator::Rk4 => {
                w.code(format!("{} k1x = {vel}, k1v = accel({x}, {vel});", s.vector));
                w.code(format!("{} k2x = add({vel}, scale(h / 2.0, k1v)), k2v = accel(add({x}, scale(h / 2.0, k1x)), k2x);", s.vector));
                w.code(format!("{} k3x = add({vel}, scale(h / 2.0, k2v)), k3v = accel(add({x}, scale(h / 2.0, k2x)), k3x);", s.vector));
                w.code(format!("{} k4x = add({vel}, scale(h, k3v)), k4v = accel(add({x}, scale(h, k3x)), k4x);", s.vector));
                w.code(format!("{x} = add({x}, scale(h / 6.0, add(add(k1x, scale(2.0, k2x)), add(scale(2.0, k3x), k4x))));"));
                w.code(format!("{vel} = add({vel}, scale(h / 6.0, add(add(k1v, scale(2.0, k2v)), add(scale(2.0, k3v), k4v))));"));
            }
        }
    });
    w.code("}");
}

/// The terms' constants, each bound to its parameter.
fn constants(w: &mut Writer, t: Text, flavor: Flavor, c: &Config) {
    declare_scalar(w, flavor, t, ("dt", c.dt, 3), DT.key);
    if let Some(g) = c.gravity {
        declare(
            w,
            flavor,
            "g",
            vector_param(g, 2, GRAVITY.key),
            t.get("code_gravity"),
        );
    }
    for i in 0..c.attractors.min(2) {
        let n = i + 1;
        declare(
            w,
            flavor,
            &format!("p{n}"),
            vector_param(c.attractor_positions[i], 2, ATTRACTOR_POSITIONS[i].key),
            "",
        );
        declare(
            w,
            flavor,
            &format!("s{n}"),
            vec![param(
                c.attractor_strengths[i],
                2,
                ATTRACTOR_STRENGTHS[i].key,
                None,
            )],
            "",
        );
        declare(
            w,
            flavor,
            &format!("eps{n}"),
            vec![param(
                c.attractor_softenings[i],
                2,
                ATTRACTOR_SOFTENINGS[i].key,
                None,
            )],
            "",
        );
    }
    if let Some((center, axis, strength)) = c.vortex {
        declare(
            w,
            flavor,
            "vc",
            vector_param(center, 2, VORTEX_CENTER.key),
            "",
        );
        declare(w, flavor, "va", vector_param(axis, 2, VORTEX_AXIS.key), "");
        declare(
            w,
            flavor,
            "vs",
            vec![param(strength, 1, VORTEX_STRENGTH.key, None)],
            "",
        );
    }
    if let Some(drag) = c.drag {
        declare(
            w,
            flavor,
            "drag",
            vec![param(drag, 2, DRAG.key, None)],
            t.get("code_drag"),
        );
    }
    if let Some((k, anchor)) = c.spring {
        declare(
            w,
            flavor,
            "k",
            vec![param(k, 2, STIFFNESS.key, None)],
            t.get("code_spring"),
        );
        declare(w, flavor, "anchor", vector_param(anchor, 2, ANCHOR.key), "");
    }
    if let Some(e) = c.ground {
        declare(
            w,
            flavor,
            "e",
            vec![param(e, 2, RESTITUTION.key, None)],
            t.get("code_ground"),
        );
    }
}

/// The frame: real time spent in fixed steps, the ground, then the points.
fn frame(w: &mut Writer, t: Text, flavor: Flavor, c: &Config) {
    let (signature, each, p) = match flavor {
        Flavor::Gl => (
            "void frame(float elapsed)",
            "for (int i = 0; i < count; i++)",
            "particles[i].",
        ),
        Flavor::WebGl2 => (
            "function frame(elapsed)",
            "for (const p of particles)",
            "p.",
        ),
    };
    let target = match flavor {
        Flavor::Gl => "&particles[i]",
        Flavor::WebGl2 => "p",
    };
    w.comment(t.get("code_fixed_step"));
    w.code(format!(
        "{} unspent = 0.0;",
        match flavor {
            Flavor::Gl => "static float",
            Flavor::WebGl2 => "let",
        }
    ));
    w.code(format!("{signature} {{"));
    w.indented(|w| {
        w.code("unspent += elapsed;");
        w.code("while (unspent >= dt) {");
        w.indented(|w| {
            w.code(format!("{each} {{"));
            w.indented(|w| {
                w.code(format!("step({target}, dt);"));
                if c.ground.is_some() {
                    w.commented(
                        vec![code(format!(
                            "if ({p}x.y < 0.0) {{ {p}x.y = 0.0; if ({p}v.y < 0.0) {p}v.y = -e * {p}v.y; }}"
                        ))],
                        t.get("code_ground"),
                    );
                }
            });
            w.code("}");
            w.code("unspent -= dt;");
        });
        w.code("}");
        match flavor {
            Flavor::Gl => {
                w.code("glBegin(GL_POINTS);");
                w.code("for (int i = 0; i < count; i++) glVertex3f(particles[i].x.x, particles[i].x.y, particles[i].x.z);");
                w.code("glEnd();");
            }
            Flavor::WebGl2 => {
                w.comment(t.get("code_upload_points"));
            }
        }
    });
    w.code("}");
}

impl Code for Particles {
    fn code(&self, flavor: Flavor, lang: Language, aspect: f32) -> Listing {
        let t = self.text(lang);
        let c = &self.config;
        let header = |w: &mut Writer, flavor: Flavor| {
            w.comment(t.get("code_title"));
            constants(w, t, flavor, c);
            w.blank();
            acceleration(w, t, flavor, c);
            w.blank();
            step(w, t, flavor, c.integrator);
            w.blank();
            frame(w, t, flavor, c);
        };
        let body = |w: &mut Writer, view: &crate::scene::View| {
            gl::world_camera(w, lang, view, aspect);
            w.code("glPointSize(2.0);");
            w.code("frame(secondsSinceLastFrame());");
        };
        lesson_listing(self, flavor, lang, aspect, &header, &body)
    }
}
