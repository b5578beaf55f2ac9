//! The standalone page: one HTML file, no network, that runs a lesson's WebGL2 listing — the
//! same text the Code panel shows — on the meshes of its world view.
//!
//! The page holds the meshes' vertices (`MESHES`), a few lines that compile the listing's
//! shaders and give each mesh its buffers (`drawMesh`), and the listing itself, which
//! uploads P, V and each object's M and draws. A student can open it, read it and change it.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use super::webgl2::mesh_name;
use super::Listing;
use crate::i18n::{tr, Language};
use crate::scene::mesh::MeshData;
use crate::scene::{MeshKind, Scene, View};

/// The page's canvas: this many pixels wide, its height from the world view's aspect.
pub const CANVAS_WIDTH: u32 = 960;

/// The page of a lesson's current state: its WebGL2 listing on its world view's meshes.
pub fn lesson_page(
    lesson: &(impl crate::lesson::Lesson + ?Sized),
    lang: Language,
    aspect: f32,
) -> String {
    let listing = lesson.code(super::Flavor::WebGl2, lang, aspect);
    let scene = lesson.scene(lang);
    let title = format!("Lousa — {}", lesson.title(lang));
    match super::world_view(lesson.views(lang)) {
        Some(view) => page(&title, lang, &listing, &scene, &view, aspect),
        None => String::new(),
    }
}

/// The page for `listing` (the lesson's WebGL2 code), drawing `scene`'s meshes as seen by
/// `view` at `aspect` (width over height).
pub fn page(
    title: &str,
    lang: Language,
    listing: &Listing,
    scene: &Scene,
    view: &View,
    aspect: f32,
) -> String {
    let aspect = if aspect.is_finite() && aspect > 0.05 {
        aspect
    } else {
        4.0 / 3.0
    };
    let height = (CANVAS_WIDTH as f32 / aspect).round().max(1.0) as u32;
    let code = listing.text().replace("</script", "<\\/script");
    let background = view.background.linear_rgb();
    let mut html = String::new();
    let _ = write!(
        html,
        r#"<!doctype html>
<html lang="{lang}">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
body {{ margin: 0; font-family: sans-serif; background: #f4f4f4; }}
main {{ max-width: {CANVAS_WIDTH}px; margin: 0 auto; padding: 8px; }}
canvas {{ width: 100%; height: auto; aspect-ratio: {CANVAS_WIDTH} / {height}; display: block; background: #000; }}
#error {{ color: #a00; white-space: pre-wrap; }}
</style>
</head>
<body>
<main>
<h1>{title}</h1>
<canvas id="view" width="{CANVAS_WIDTH}" height="{height}"></canvas>
<p id="error" role="alert"></p>
<details>
<summary>{code_summary}</summary>
<pre>{code_shown}</pre>
</details>
</main>
<script>
// {meshes_comment}
const MESHES = {meshes};
{data}</script>
<script>
{code}
</script>
<script>
{runner}
</script>
</body>
</html>
"#,
        lang = lang.code(),
        title = escape(title),
        meshes_comment = tr(lang, "code_page_meshes"),
        meshes = meshes_json(scene, view),
        data = data_constants(listing),
        runner = runner(background),
        code_summary = tr(lang, "code_page_summary"),
        code_shown = escape(&listing.text()),
    );
    html
}

/// The JavaScript that compiles the shaders, makes each mesh's buffers and calls
/// `drawScene` once; any failure is written on the page and logged.
fn runner(background: glam::Vec3) -> String {
    let clear = background
        .to_array()
        .map(|c| crate::code::listing::literal(f64::from(c.powf(1.0 / 2.2)), 3));
    format!(
        r#"(function () {{
  const canvas = document.getElementById("view");
  const say = (text) => {{ document.getElementById("error").textContent = text; console.error(text); }};
  const gl = canvas.getContext("webgl2", {{ stencil: true }});
  if (!gl) {{ say("WebGL2 is not available in this browser."); return; }}
  function shader(type, source) {{
    const s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
    return s;
  }}
  try {{
    const program = gl.createProgram();
    gl.attachShader(program, shader(gl.VERTEX_SHADER, VERTEX_SHADER));
    gl.attachShader(program, shader(gl.FRAGMENT_SHADER, FRAGMENT_SHADER));
    gl.bindAttribLocation(program, 0, "aPosition");
    gl.bindAttribLocation(program, 1, "aNormal");
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
    const meshes = {{}};
    for (const [name, mesh] of Object.entries(MESHES)) {{
      const vao = gl.createVertexArray();
      gl.bindVertexArray(vao);
      for (const [location, data] of [[0, mesh.positions], [1, mesh.normals]]) {{
        gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
        gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(data), gl.STATIC_DRAW);
        gl.enableVertexAttribArray(location);
        gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
      }}
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(mesh.indices), gl.STATIC_DRAW);
      gl.bindVertexArray(null);
      meshes[name] = {{ vao, count: mesh.indices.length }};
    }}
    window.drawMesh = (gl, mesh) => {{
      gl.bindVertexArray(mesh.vao);
      gl.drawElements(gl.TRIANGLES, mesh.count, gl.UNSIGNED_INT, 0);
      gl.bindVertexArray(null);
    }};
    const draw = () => {{
      gl.viewport(0, 0, canvas.width, canvas.height);
      gl.clearColor({r}, {g}, {b}, 1.0);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
      gl.enable(gl.DEPTH_TEST);
      drawScene(gl, program, meshes);
    }};
    draw();
    if (typeof PARTICLES !== "undefined" && typeof frame === "function") {{
      // The listing's frame(elapsed) steps the particles; here they are drawn as points.
      window.particles = [];
      for (let i = 0; i + 5 < PARTICLES.length; i += 6) {{
        window.particles.push({{ x: PARTICLES.slice(i, i + 3), v: PARTICLES.slice(i + 3, i + 6) }});
      }}
      const vao = gl.createVertexArray();
      const buffer = gl.createBuffer();
      const positions = new Float32Array(3 * particles.length);
      const u = (name) => gl.getUniformLocation(program, name);
      let last = performance.now();
      const tick = (now) => {{
        frame(Math.min((now - last) / 1000, 0.1));
        last = now;
        particles.forEach((p, i) => positions.set(p.x, 3 * i));
        draw();
        gl.bindVertexArray(vao);
        gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
        gl.bufferData(gl.ARRAY_BUFFER, positions, gl.DYNAMIC_DRAW);
        gl.enableVertexAttribArray(0);
        gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
        gl.disableVertexAttribArray(1);
        gl.vertexAttrib3f(1, 0.0, 1.0, 0.0);
        gl.uniformMatrix4fv(u("uM"), false, new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]));
        gl.uniform1i(u("uMode"), 0);
        gl.uniform3f(u("uKd"), 0.1, 0.75, 0.9);
        gl.uniform1f(u("uOpacity"), 1.0);
        gl.drawArrays(gl.POINTS, 0, particles.length);
        gl.bindVertexArray(null);
        requestAnimationFrame(tick);
      }};
      requestAnimationFrame(tick);
    }}
    const error = gl.getError();
    if (error !== gl.NO_ERROR) say("WebGL error " + error);
  }} catch (e) {{
    say(String(e.message || e));
  }}
}})();"#,
        r = clear[0],
        g = clear[1],
        b = clear[2],
    )
}

/// The listing's data as JavaScript constants, one a line.
fn data_constants(listing: &Listing) -> String {
    let mut text = String::new();
    for (name, value) in &listing.data {
        let _ = writeln!(text, "const {name} = {value};");
    }
    text
}

/// Every mesh the view shows (and the shadows' meshes), once each, as a JSON object by name.
fn meshes_json(scene: &Scene, view: &View) -> String {
    let mut kinds: BTreeMap<String, MeshKind> = BTreeMap::new();
    for mesh in scene.meshes.iter().filter(|m| m.layers & view.layers != 0) {
        kinds.insert(mesh_name(mesh.mesh), mesh.mesh);
    }
    for shadow in scene.shadows.iter().filter(|s| s.layers & view.layers != 0) {
        kinds.insert(mesh_name(shadow.mesh), shadow.mesh);
    }
    let mut json = String::from("{");
    for (i, (name, kind)) in kinds.iter().enumerate() {
        let data = match kind {
            MeshKind::Custom(key) => scene
                .custom_meshes
                .get(key)
                .map(|d| (**d).clone())
                .unwrap_or_default(),
            other => other.build(),
        };
        if i > 0 {
            json.push(',');
        }
        let _ = write!(json, "\n\"{name}\": {}", mesh_json(&data));
    }
    json.push_str("\n}");
    json
}

fn mesh_json(data: &MeshData) -> String {
    let floats = |v: &[[f32; 3]]| {
        v.iter()
            .flatten()
            .map(|c| crate::code::listing::literal(f64::from(*c), 5))
            .collect::<Vec<_>>()
            .join(",")
    };
    let indices: Vec<String> = data.indices.iter().map(u32::to_string).collect();
    format!(
        "{{\"positions\": [{}], \"normals\": [{}], \"indices\": [{}]}}",
        floats(&data.positions),
        floats(&data.normals),
        indices.join(",")
    )
}

/// Text for HTML: `&`, `<`, `>` and `"` escaped.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
