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
use glam::Vec3;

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

/// `const vec3 name = { x, y, z };` (C) or `const name = [ x, y, z ];` (JavaScript).
fn declare_vector(
    w: &mut Writer,
    flavor: Flavor,
    name: &str,
    value: Vec3,
    key: &str,
    comment: &str,
) {
    let (open, close) = match flavor {
        Flavor::Gl => (format!("const vec3 {name} = {{ "), " };"),
        Flavor::WebGl2 => (format!("const {name} = [ "), " ];"),
    };
    let mut pieces = vec![code(open)];
    pieces.extend(vector_param(value, 2, key));
    pieces.push(code(close));
    w.commented(pieces, comment);
}

/// The vector helpers the step uses (and the attractor's and the vortex's terms when on).
const C_HELPERS: &str = "typedef struct { float x, y, z; } vec3;
typedef struct { vec3 x, v; } Particle;
static vec3 vec(float x, float y, float z) { vec3 r = { x, y, z }; return r; }
static vec3 add(vec3 a, vec3 b) { return vec(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec3 sub(vec3 a, vec3 b) { return vec(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec3 scale(float s, vec3 a) { return vec(s * a.x, s * a.y, s * a.z); }
static float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec3 cross(vec3 a, vec3 b) { return vec(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static vec3 attract(vec3 x, vec3 p, float s, float eps) {  // @code_attractor
    vec3 d = sub(p, x);
    float r2 = dot(d, d) + eps * eps;
    return scale(s / (r2 * sqrtf(r2)), d);
}
static vec3 swirl(vec3 x, vec3 c, vec3 axis, float s) {  // @code_vortex
    vec3 n = scale(1.0f / sqrtf(dot(axis, axis)), axis);
    vec3 r = sub(x, c);
    vec3 across = sub(r, scale(dot(r, n), n));
    return scale(s / (1.0f + dot(across, across)), cross(n, r));
}
";
const JS_HELPERS: &str = "const vec = (x, y, z) => [x, y, z];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (s, a) => [s * a[0], s * a[1], s * a[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
function attract(x, p, s, eps) {  // @code_attractor
    const d = sub(p, x);
    const r2 = dot(d, d) + eps * eps;
    return scale(s / (r2 * Math.sqrt(r2)), d);
}
function swirl(x, c, axis, s) {  // @code_vortex
    const n = scale(1.0 / Math.sqrt(dot(axis, axis)), axis);
    const r = sub(x, c);
    const across = sub(r, scale(dot(r, n), n));
    return scale(s / (1.0 + dot(across, across)), cross(n, r));
}
";

/// `const GLfloat name = value;` (or `const name = value;`), bound to `key`.
fn number(
    w: &mut Writer,
    flavor: Flavor,
    (name, value, decimals): (&str, f32, usize),
    key: &str,
    comment: &str,
) {
    declare(
        w,
        flavor,
        name,
        vec![param(value, decimals, key, None)],
        comment,
    );
}

/// The terms' constants, each bound to its parameter.
fn constants(w: &mut Writer, t: Text, flavor: Flavor, c: &Config) {
    declare_scalar(w, flavor, t, ("dt", c.dt, 3), DT.key);
    if let Some(g) = c.gravity {
        declare_vector(w, flavor, "g", g, GRAVITY.key, t.get("code_gravity"));
    }
    for i in 0..c.attractors.min(2) {
        let n = i + 1;
        declare_vector(
            w,
            flavor,
            &format!("p{n}"),
            c.attractor_positions[i],
            ATTRACTOR_POSITIONS[i].key,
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
        declare_vector(w, flavor, "vc", center, VORTEX_CENTER.key, "");
        declare_vector(w, flavor, "va", axis, VORTEX_AXIS.key, "");
        declare(
            w,
            flavor,
            "vs",
            vec![param(strength, 1, VORTEX_STRENGTH.key, None)],
            "",
        );
    }
    if let Some(drag) = c.drag {
        number(w, flavor, ("drag", drag, 2), DRAG.key, t.get("code_drag"));
    }
    if let Some((k, anchor)) = c.spring {
        number(w, flavor, ("k", k, 2), STIFFNESS.key, t.get("code_spring"));
        declare_vector(w, flavor, "anchor", anchor, ANCHOR.key, "");
    }
    if let Some(e) = c.ground {
        number(
            w,
            flavor,
            ("e", e, 2),
            RESTITUTION.key,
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
    let (target, y) = match flavor {
        Flavor::Gl => ("&particles[i]", ".y"),
        Flavor::WebGl2 => ("p", "[1]"),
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
                            "if ({p}x{y} < 0.0) {{ {p}x{y} = 0.0; if ({p}v{y} < 0.0) {p}v{y} = -e * {p}v{y}; }}"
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
            let helpers = match flavor {
                Flavor::Gl => C_HELPERS,
                Flavor::WebGl2 => JS_HELPERS,
            };
            w.source(helpers, |key| t.get(key).to_owned());
            w.blank();
            match flavor {
                Flavor::Gl => {
                    let count = c.count.max(1);
                    w.code(format!("#define COUNT {count}"));
                    w.commented(
                        vec![code("static Particle particles[COUNT];")],
                        t.get("code_particles"),
                    );
                    w.code("static const int count = COUNT;");
                }
                Flavor::WebGl2 => w.comment(t.get("code_particles_js")),
            }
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
        let mut listing = lesson_listing(self, flavor, lang, aspect, &header, &body);
        if flavor == Flavor::WebGl2 {
            listing
                .data
                .push(("PARTICLES".to_owned(), self.starting_states()));
        }
        listing
    }
}

/// At most this many particles go into the standalone page.
const PAGE_PARTICLES: usize = 20_000;

impl Particles {
    /// The particles as they are now (at most [`PAGE_PARTICLES`]), `[x, y, z, vx, vy, vz, …]`
    /// as a JavaScript array: where the page's own steps start.
    fn starting_states(&self) -> String {
        let cloud = &self.run.cloud;
        let mut numbers = Vec::new();
        for i in 0..cloud.len().min(PAGE_PARTICLES) {
            if let (Some(x), Some(v)) = (cloud.position(i), cloud.velocity(i)) {
                for c in x.to_array().into_iter().chain(v.to_array()) {
                    numbers.push(crate::code::listing::literal(f64::from(c), 4));
                }
            }
        }
        format!("[{}]", numbers.join(","))
    }
}
