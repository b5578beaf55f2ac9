//! WebGL2 + GLSL ES 3.00 pieces: the world view's P and V and each object's M as separate
//! uniforms, the shaders that multiply them, and the draw calls of a scene.
//!
//! A listing of this flavour is plain JavaScript: the shaders are the template strings
//! `VERTEX_SHADER` and `FRAGMENT_SHADER`, and `drawScene(gl, program, meshes)` uploads the
//! uniforms and draws each object with `drawMesh` (which the standalone page defines, see
//! [`super::page`]), so the page runs exactly the text the panel shows.

use glam::{Mat4, Vec3, Vec4};

use super::listing::{code, matrix_literal, num, separated, Piece, Writer};
use crate::i18n::{tr, Language};
use crate::scene::{Material, MeshKind, Scene, ShadingMode, ShadowPaint, View, MAX_LIGHTS};

/// Digits after the point for computed matrix entries.
const DECIMALS: usize = 5;

/// A mesh's name in the page's `meshes` (`cube`, `sphere3s`, `custom7`).
pub fn mesh_name(kind: MeshKind) -> String {
    match kind {
        MeshKind::Cube => "cube".to_owned(),
        MeshKind::Plane => "plane".to_owned(),
        MeshKind::Grid { divisions } => format!("grid{divisions}"),
        MeshKind::Cylinder { segments } => format!("cylinder{segments}"),
        MeshKind::Cone => "cone".to_owned(),
        MeshKind::Sphere { level, smooth } => {
            format!("sphere{level}{}", if smooth { "s" } else { "f" })
        }
        MeshKind::Custom(key) => format!("custom{key}"),
    }
}

/// `gl.uniformMatrix4fv(u("name"), false, new Float32Array([…]));` — `m` in column-major
/// order, as `transpose = false` reads it.
pub fn upload(w: &mut Writer, uniform: &str, m: &Mat4) {
    w.code(format!(
        "gl.uniformMatrix4fv(u(\"{uniform}\"), false, new Float32Array(["
    ));
    w.indented(|w| {
        for column in matrix_literal(m, DECIMALS) {
            w.line(column);
        }
    });
    w.code("]));");
}

/// `gl.uniform3f(u("name"), x, y, z);`
pub fn upload_vec3(w: &mut Writer, uniform: &str, v: Vec3, decimals: usize) {
    let mut pieces = vec![code(format!("gl.uniform3f(u(\"{uniform}\"), "))];
    pieces.extend(separated(v.to_array().map(|c| num(c, decimals))));
    pieces.push(code(");"));
    w.line(pieces);
}

/// The Phong model both shaders carry (GLSL has no include): ambient + Σ attenuation ·
/// spot · I · (kd (l·n) + ks (r·v)^α) in world coordinates, as the app's renderer computes
/// it, for at most [`MAX_LIGHTS`] lights.
const PHONG: &str = include_str!("glsl/phong.glsl");
/// `gl_Position = P · V · M · p`, the normal through the normal matrix, and Gouraud's
/// colour (the lighting at the vertex) when the object is lit that way.
const VERTEX: &str = include_str!("glsl/vertex.glsl");
/// The colour as it is (unlit), Gouraud's interpolated colour, or the Phong model per
/// fragment with the flat normal (flat) or the interpolated one (Phong).
const FRAGMENT: &str = include_str!("glsl/fragment.glsl");

/// A shader's text with the Phong model put in and its comments in `lang`.
fn shader(w: &mut Writer, lang: Language, text: &str) {
    let text = text
        .replace("{PHONG}", PHONG.trim_end())
        .replace("{MAX_LIGHTS}", &MAX_LIGHTS.to_string());
    w.source(&text, |key| crate::i18n::shell().get(lang, key).to_owned());
}

/// `const VERTEX_SHADER = \`…\`;`
pub fn vertex_shader(w: &mut Writer, lang: Language) {
    shader(w, lang, VERTEX);
}

/// `const FRAGMENT_SHADER = \`…\`;`
pub fn fragment_shader(w: &mut Writer, lang: Language) {
    shader(w, lang, FRAGMENT);
}

/// `function drawScene(gl, program, meshes) { … }`: the world view's P and V, then every
/// mesh and planar shadow it shows (`aspect`: its width over its height).
pub fn draw_scene(w: &mut Writer, lang: Language, scene: &Scene, view: &View, aspect: f32) {
    w.code("function drawScene(gl, program, meshes) {");
    w.indented(|w| {
        w.code("const u = (name) => gl.getUniformLocation(program, name);");
        w.code("gl.useProgram(program);");
        w.comment(tr(lang, "code_upload_p"));
        upload(w, "uP", &view.camera.clip_from_eye(aspect));
        w.comment(tr(lang, "code_upload_v"));
        upload(w, "uV", &view.camera.eye_from_world());
        lights(w, lang, scene, view);
        let shown = |layers: u32| layers & view.layers != 0;
        for (i, mesh) in scene.meshes.iter().filter(|m| shown(m.layers)).enumerate() {
            w.comment(
                tr(lang, "code_object")
                    .replace("{i}", &(i + 1).to_string())
                    .replace("{mesh}", &mesh_name(mesh.mesh)),
            );
            upload(w, "uM", &mesh.world_from_object);
            material(w, &mesh.material);
            w.code(format!("drawMesh(gl, meshes.{});", mesh_name(mesh.mesh)));
        }
        shadows(w, lang, scene, view);
    });
    w.code("}");
}

/// The planar shadows of the first pass: each object's M is S · M, drawn in the shadow's
/// colour just above the floor (`polygonOffset`).
fn shadows(w: &mut Writer, lang: Language, scene: &Scene, view: &View) {
    let shown: Vec<_> = scene
        .shadows
        .iter()
        .filter(|s| s.layers & view.layers != 0)
        .collect();
    let Some(first_pass) = shown.iter().map(|s| s.pass).min() else {
        return;
    };
    let passes = pass_count(&shown);
    w.comment(tr(lang, "code_shadow_pass"));
    w.comment(tr(lang, "code_shadow_stencil"));
    w.code("gl.enable(gl.STENCIL_TEST);");
    w.code("gl.stencilFunc(gl.EQUAL, 0, 0xff);");
    w.code("gl.stencilOp(gl.KEEP, gl.KEEP, gl.INCR);");
    w.code("gl.enable(gl.POLYGON_OFFSET_FILL);");
    w.code("gl.polygonOffset(-1.0, -1.0);");
    w.code("gl.enable(gl.BLEND);");
    w.code("gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);");
    w.code("gl.uniform1i(u(\"uMode\"), 0);");
    for shadow in shown.iter().filter(|s| s.pass == first_pass) {
        w.comment(tr(lang, "code_shadow_object").replace("{mesh}", &mesh_name(shadow.mesh)));
        upload(
            w,
            "uM",
            &(shadow.shadow_from_world * shadow.world_from_object),
        );
        let (color, alpha) = match shadow.paint {
            ShadowPaint::Tint(c) => (c.linear_rgb(), c.a),
            ShadowPaint::Darken(f) => (Vec3::ZERO, f * passes as f32),
        };
        upload_vec3(w, "uKd", color, 3);
        w.line(vec![
            code("gl.uniform1f(u(\"uOpacity\"), "),
            num(alpha.clamp(0.0, 1.0), 3),
            code(");"),
        ]);
        w.code(format!("drawMesh(gl, meshes.{});", mesh_name(shadow.mesh)));
    }
    let more = passes.saturating_sub(1);
    if more > 0 {
        w.comment(tr(lang, "code_shadow_more").replace("{n}", &more.to_string()));
    }
    w.code("gl.disable(gl.BLEND);");
    w.code("gl.disable(gl.POLYGON_OFFSET_FILL);");
    w.code("gl.disable(gl.STENCIL_TEST);");
}

/// How many passes the shadows take (one per light sample).
fn pass_count(shadows: &[&crate::scene::ShadowDraw]) -> usize {
    let mut passes: Vec<u8> = shadows.iter().map(|s| s.pass).collect();
    passes.sort_unstable();
    passes.dedup();
    passes.len()
}

/// An object's material: its coefficients, shininess, opacity and how it is lit.
fn material(w: &mut Writer, m: &Material) {
    upload_vec3(w, "uKa", m.ambient, 3);
    upload_vec3(w, "uKd", m.diffuse, 3);
    upload_vec3(w, "uKs", m.specular, 3);
    w.line(vec![
        code("gl.uniform1f(u(\"uShininess\"), "),
        num(m.shininess, 1),
        code(");"),
    ]);
    w.line(vec![
        code("gl.uniform1f(u(\"uOpacity\"), "),
        num(m.opacity, 3),
        code(");"),
    ]);
    let mode = match m.shading {
        ShadingMode::Unlit => 0,
        ShadingMode::Flat => 1,
        ShadingMode::Gouraud => 2,
        ShadingMode::Phong => 3,
    };
    w.code(format!("gl.uniform1i(u(\"uMode\"), {mode});"));
}

/// The eye, the ambient light and each light of the scene (at most [`MAX_LIGHTS`]).
fn lights(w: &mut Writer, lang: Language, scene: &Scene, view: &View) {
    w.comment(tr(lang, "code_upload_lights"));
    let eye = view.camera.eye_in_world();
    w.line(vec4_call("uEye", eye));
    upload_vec3(w, "uAmbient", scene.ambient, 3);
    let lights = &scene.lights[..scene.lights.len().min(MAX_LIGHTS)];
    w.code(format!(
        "gl.uniform1i(u(\"uLightCount\"), {});",
        lights.len()
    ));
    for (i, light) in lights.iter().enumerate() {
        w.line(vec4_call(&format!("uLightPosition[{i}]"), light.position));
        upload_vec3(w, &format!("uLightColor[{i}]"), light.color, 3);
        upload_vec3(w, &format!("uLightAttenuation[{i}]"), light.attenuation, 4);
        let (spot, exponent) = light
            .spot
            .map_or((Vec4::new(0.0, 0.0, -1.0, -2.0), 0.0), |s| {
                (s.direction.extend(s.cos_cutoff), s.exponent)
            });
        w.line(vec4_call(&format!("uSpot[{i}]"), spot));
        w.line(vec![
            code(format!("gl.uniform1f(u(\"uSpotExponent[{i}]\"), ")),
            num(exponent, 2),
            code(");"),
        ]);
    }
}

/// `gl.uniform4f(u("name"), x, y, z, w);`
fn vec4_call(uniform: &str, v: Vec4) -> Vec<Piece> {
    let mut pieces = vec![code(format!("gl.uniform4f(u(\"{uniform}\"), "))];
    pieces.extend(separated(v.to_array().map(|c| num(c, 4))));
    pieces.push(code(");"));
    pieces
}

/// The whole WebGL2 listing of a lesson whose shaders are the shared ones: `header` (the
/// lesson's own lines: its parameters and what its matrices are), the shaders and
/// `drawScene` for the world view.
pub fn listing(
    lang: Language,
    header: impl FnOnce(&mut Writer),
    scene: &Scene,
    view: &View,
    aspect: f32,
) -> super::Listing {
    let mut w = Writer::default();
    header(&mut w);
    w.blank();
    vertex_shader(&mut w, lang);
    w.blank();
    fragment_shader(&mut w, lang);
    w.blank();
    draw_scene(&mut w, lang, scene, view, aspect);
    w.finish()
}
