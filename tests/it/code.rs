//! The Code panel's listings against the lessons' own numbers: every number a parameter,
//! every matrix passed to OpenGL the report's matrix in column-major order, glFrustum's
//! arguments the planes, the robot's joints about z, the WebGL2 uploads the world view's
//! P and V and each drawn object's M, and a dragged number going back into the link.
#![expect(
    clippy::expect_used,
    reason = "helpers of tests stop at the line that failed, as the tests do"
)]

use lousa::code::listing::column_major;
use lousa::code::{Flavor, Listing};
use lousa::export::identifier;
use lousa::i18n::Language;
use lousa::lesson::prelude::*;
use lousa::lessons::registry;
use lousa::url_state::pairs;

const ASPECT: f32 = 4.0 / 3.0;

/// The lesson `id` in the state `query`.
fn lesson_at(id: &str, query: &str) -> Box<dyn Lesson> {
    let mut lesson = registry()
        .into_iter()
        .find(|l| l.id() == id)
        .expect("a lesson of that id");
    let warnings = lesson.load_state(query);
    assert!(warnings.is_empty(), "{id}?{query}: {warnings:?}");
    lesson
}

/// Every lesson in every notable state (and its default one).
fn every_state() -> Vec<(Box<dyn Lesson>, String)> {
    let mut states = Vec::new();
    for lesson in registry() {
        let mut queries: Vec<String> = vec![String::new()];
        queries.extend(lesson.notable_states().into_iter().map(str::to_owned));
        for query in queries {
            let mut lesson = registry()
                .into_iter()
                .find(|l| l.id() == lesson.id())
                .expect("the lesson");
            lesson.load_state(&query);
            states.push((lesson, query));
        }
    }
    states
}

/// The value of `key`'s `component` in a state's link.
fn link_value(query: &str, key: &str, component: Option<usize>) -> Option<f64> {
    let pair = pairs(query).into_iter().find(|p| p.key == key)?;
    let text = match component {
        None => pair.value,
        Some(c) => pair.value.split(',').nth(c)?.to_owned(),
    };
    text.trim().parse().ok()
}

/// The matrices a listing writes out over several lines, in order: each one's name (what
/// `opening` reads from its first line) and the numbers up to the line `closing`.
fn written_matrices(
    listing: &Listing,
    opening: impl Fn(&str) -> Option<String>,
    closing: &str,
) -> Vec<(String, Vec<f64>)> {
    let mut matrices = Vec::new();
    let mut open: Option<(String, Vec<f64>)> = None;
    for line in &listing.lines {
        let text = line.code_text();
        let text = text.trim();
        if let Some(name) = opening(text) {
            open = Some((name, Vec::new()));
            continue;
        }
        if let Some((_, numbers)) = open.as_mut() {
            if text == closing {
                matrices.extend(open.take());
            } else {
                numbers.extend(line.numbers().map(|n| n.value));
            }
        }
    }
    matrices
}

/// The `const GLfloat NAME[16] = { … };` arrays of a listing: name and numbers.
fn gl_arrays(listing: &Listing) -> Vec<(String, Vec<f64>)> {
    let opening = |text: &str| {
        let rest = text.strip_prefix("const GLfloat ")?;
        rest.strip_suffix("[16] = {").map(str::to_owned)
    };
    written_matrices(listing, opening, "};")
}

/// The `gl.uniformMatrix4fv(u("NAME"), false, new Float32Array([ … ]));` uploads of a
/// WebGL2 listing, in order: uniform and numbers.
fn matrix_uploads(listing: &Listing) -> Vec<(String, Vec<f64>)> {
    let opening = |text: &str| {
        let rest = text.strip_prefix("gl.uniformMatrix4fv(u(\"")?;
        rest.split('"').next().map(str::to_owned)
    };
    written_matrices(listing, opening, "]));")
}

#[test]
fn every_number_bound_to_a_parameter_is_the_parameter_s_value_in_the_link() {
    let mut checked = 0;
    for (mut lesson, query) in every_state() {
        let link = lesson.state_query();
        for flavor in Flavor::ALL {
            for lang in Language::ALL {
                let listing = lesson.code(flavor, lang, ASPECT);
                let text = listing.text();
                assert!(
                    listing.lines.len() > 5,
                    "{} {query} {flavor:?}: an empty listing",
                    lesson.id()
                );
                assert!(
                    listing
                        .lines
                        .iter()
                        .flat_map(lousa::code::Line::numbers)
                        .all(|n| n.value.is_finite())
                        && !text.contains("NaN"),
                    "{} {query}: {text}",
                    lesson.id()
                );
                for number in listing.lines.iter().flat_map(lousa::code::Line::numbers) {
                    let Some(bound) = &number.bound else { continue };
                    let Some(in_link) = link_value(&link, &bound.key, bound.component) else {
                        // A value the link leaves out (a preset's coefficients): still a
                        // parameter the code's drag can set.
                        assert!(
                            lousa::lesson::fields::limits(
                                lesson.as_mut(),
                                &bound.key,
                                bound.component
                            )
                            .is_some(),
                            "{} {query}: the code binds {} {:?}, which is no parameter",
                            lesson.id(),
                            bound.key,
                            bound.component
                        );
                        continue;
                    };
                    let tolerance = 0.5 * 10f64.powi(-(number.decimals as i32));
                    assert!(
                        (in_link - number.value).abs() <= tolerance + 1e-6,
                        "{} {query}: {}{:?} is {in_link} in the link and {} in the code",
                        lesson.id(),
                        bound.key,
                        bound.component,
                        number.value
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 1000, "only {checked} bound numbers");
}

#[test]
fn every_matrix_passed_to_opengl_is_the_report_s_matrix_in_column_major_order() {
    let mut checked = std::collections::BTreeSet::new();
    for (lesson, query) in every_state() {
        let report = lesson.report(Language::En);
        let listing = lesson.code(Flavor::Gl, Language::En, ASPECT);
        for (name, numbers) in gl_arrays(&listing) {
            assert_eq!(numbers.len(), 16, "{} {query}: {name}", lesson.id());
            let Some(entry) = report.matrices.iter().find(|m| identifier(&m.id) == name) else {
                assert!(
                    ["P", "V"].contains(&name.as_str()),
                    "{} {query}: {name} is passed to OpenGL but the report has no such matrix",
                    lesson.id()
                );
                continue;
            };
            let matrix = entry.value.as_ref().unwrap_or_else(|e| {
                panic!(
                    "{} {query}: {name} is undefined ({e}) yet in the code",
                    lesson.id()
                )
            });
            let expected = column_major(matrix);
            for (i, (got, want)) in numbers.iter().zip(expected).enumerate() {
                assert!(
                    (got - f64::from(want)).abs() <= 1e-4 * f64::from(want).abs().max(1.0),
                    "{} {query}: {name}[{i}] is {got}, the report's column-major entry is {want}",
                    lesson.id()
                );
            }
            checked.insert(format!("{}:{name}", lesson.id()));
        }
    }
    for needed in [
        "perspective:M",
        "frustum:N",
        "oblique:H",
        "shadow:S",
        "shadow:M",
    ] {
        assert!(
            checked.contains(needed),
            "{needed} never checked: {checked:?}"
        );
    }
}

/// The numbers of the first call to `name` on a line of its own.
fn call_args(listing: &Listing, name: &str) -> Option<Vec<f64>> {
    listing
        .lines
        .iter()
        .find(|l| l.code_text().trim().starts_with(&format!("{name}(")))
        .map(|l| l.numbers().map(literal_value).collect())
}

/// A number as the code writes it.
fn literal_value(number: &lousa::code::Number) -> f64 {
    number.literal().parse().expect("a number")
}

#[test]
fn gl_frustum_and_gl_ortho_take_the_lesson_s_planes() {
    let mut frustum = lesson_at(
        "frustum",
        "mode=frustum&l=-1.25&r=0.5&b=-0.6&t=0.7&n=0.8&f=9",
    );
    let listing = frustum.code(Flavor::Gl, Language::Pt, ASPECT);
    assert_eq!(
        call_args(&listing, "glFrustum"),
        Some(vec![-1.25, 0.5, -0.6, 0.7, 0.8, 9.0])
    );
    // gluPerspective(60°, 1.5, 1, 10): top = tan 30°, right = 1.5 · top.
    frustum.load_state("mode=perspective&fovy=60&aspect=1.5&n=1&f=10");
    let listing = frustum.code(Flavor::Gl, Language::Pt, ASPECT);
    assert_eq!(
        call_args(&listing, "gluPerspective"),
        Some(vec![60.0, 1.5, 1.0, 10.0])
    );
    let text = listing.text();
    let top = (30f64).to_radians().tan();
    assert!(
        text.contains(&format!(
            "glFrustum({:.2}, {:.2}, {:.2}, {:.2}, 1.0, 10.0)",
            -1.5 * top,
            1.5 * top,
            -top,
            top
        )),
        "{text}"
    );
    let ortho = lesson_at("ortho", "l=-3&r=1&b=-1.5&t=2&n=0.5&f=12");
    let listing = ortho.code(Flavor::Gl, Language::En, ASPECT);
    assert_eq!(
        call_args(&listing, "glOrtho"),
        Some(vec![-3.0, 1.0, -1.5, 2.0, 0.5, 12.0])
    );
    // S = scale(2/(r−l), 2/(t−b), 2/(n−f)) and T = translate(−(l+r)/2, −(b+t)/2, (n+f)/2).
    assert_eq!(call_args(&listing, "glScalef").map(|a| a.len()), Some(3));
    let scales: Vec<Vec<f64>> = listing
        .lines
        .iter()
        .filter(|l| l.code_text().trim().starts_with("glScalef("))
        .map(|l| l.numbers().map(literal_value).collect())
        .collect();
    assert_eq!(scales[0], vec![1.0, 1.0, 0.0], "M_orth");
    assert!(
        (scales[1][2] - 2.0 / (0.5 - 12.0)).abs() < 1e-4,
        "{scales:?}"
    );
    assert_eq!(
        call_args(&listing, "glTranslatef"),
        Some(vec![1.0, -0.25, 6.25])
    );
}

#[test]
fn the_robot_s_joints_turn_about_z_and_the_slide_s_listing_is_beside_them() {
    let robot = lesson_at("robot", "theta=30&phi=35&psi=-80");
    let listing = robot.code(Flavor::Gl, Language::En, ASPECT);
    let turns: Vec<_> = listing
        .lines
        .iter()
        .filter(|l| l.code_text().trim().starts_with("glRotatef("))
        .collect();
    assert_eq!(turns.len(), 3, "{}", listing.text());
    assert_eq!(
        turns[0].code_text().trim(),
        "glRotatef(30.0, 0.0, 1.0, 0.0);"
    );
    assert_eq!(
        turns[1].code_text().trim(),
        "glRotatef(35.0, 0.0, 0.0, 1.0);"
    );
    assert_eq!(
        turns[2].code_text().trim(),
        "glRotatef(-80.0, 0.0, 0.0, 1.0);"
    );
    assert!(
        turns[0].slide.is_none(),
        "the base turns about y on the slide too"
    );
    for (turn, angle) in [(turns[1], "35.0"), (turns[2], "-80.0")] {
        let (slide, erratum) = turn.slide.as_ref().expect("the slide's version");
        assert_eq!(slide, &format!("glRotatef({angle}, 0.0, 1.0, 0.0);"));
        assert!(erratum.contains("erratum"), "{erratum}");
    }
    let factors: Vec<_> = turns.iter().map(|l| l.factor.clone()).collect();
    assert_eq!(
        factors,
        vec![Some("R_b".into()), Some("R_lu".into()), Some("R_uu".into())]
    );
}

#[test]
fn webgl2_uploads_the_world_view_s_p_and_v_and_each_drawn_object_s_m() {
    for (lesson, query) in every_state() {
        let listing = lesson.code(Flavor::WebGl2, Language::En, ASPECT);
        let uploads = matrix_uploads(&listing);
        let views = lesson.views(Language::En);
        let view = lousa::code::world_view(views).expect("a world view");
        let scene = lesson.scene(Language::En);
        let close = |got: &[f64], want: glam::Mat4, what: &str| {
            assert_eq!(got.len(), 16, "{} {query}: {what}", lesson.id());
            for (g, w) in got.iter().zip(column_major(&want)) {
                assert!(
                    (g - f64::from(w)).abs() <= 1e-4 * f64::from(w).abs().max(1.0),
                    "{} {query}: {what} uploads {g}, not {w}",
                    lesson.id()
                );
            }
        };
        assert_eq!(uploads[0].0, "uP");
        close(&uploads[0].1, view.camera.clip_from_eye(ASPECT), "P");
        assert_eq!(uploads[1].0, "uV");
        close(&uploads[1].1, view.camera.eye_from_world(), "V");
        let models: Vec<_> = scene
            .meshes
            .iter()
            .filter(|m| m.layers & view.layers != 0)
            .map(|m| m.world_from_object)
            .collect();
        assert!(uploads.len() >= 2 + models.len(), "{} {query}", lesson.id());
        for (i, model) in models.iter().enumerate() {
            assert_eq!(uploads[2 + i].0, "uM");
            close(&uploads[2 + i].1, *model, "M");
        }
        assert!(listing
            .text()
            .contains("gl_Position = uP * uV * uM * vec4(aPosition, 1.0);"));
    }
}

#[test]
fn a_number_set_in_the_code_changes_the_state_and_the_code_follows() {
    let mut perspective = lesson_at("perspective", "");
    let warnings = lousa::lesson::fields::set_number(perspective.as_mut(), "d", None, -3.5);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert!(perspective.state_query().starts_with("d=-3.5&"));
    let listing = perspective.code(Flavor::Gl, Language::Pt, ASPECT);
    assert_eq!(listing.bound("d").next().map(|n| n.value), Some(-3.5));
    // M(d)'s fourth row is (0, 0, 1/d, 0): entry 11 in column-major order.
    let m = gl_arrays(&listing)
        .into_iter()
        .find(|(name, _)| name == "M")
        .expect("M");
    assert!((m.1[11] - 1.0 / -3.5).abs() < 1e-4, "{:?}", m.1);
    // A component of a vector, and a value past the limit (clamped, not refused).
    lousa::lesson::fields::set_number(perspective.as_mut(), "p", Some(1), 99.0);
    assert!(
        perspective.state_query().contains("&p=1,10,-4&"),
        "{}",
        perspective.state_query()
    );
    // A table row's entry (the instances' `i1=cube,sx,…`).
    let mut instances = lesson_at("instances", "");
    let before = instances.state_query();
    let row = pairs(&before)
        .into_iter()
        .find(|p| p.key == "i1")
        .expect("row 1");
    lousa::lesson::fields::set_number(instances.as_mut(), "i1", Some(7), 2.5);
    let after = instances.state_query();
    let row_after = pairs(&after)
        .into_iter()
        .find(|p| p.key == "i1")
        .expect("row 1");
    assert_ne!(row.value, row_after.value);
    assert_eq!(row_after.value.split(',').nth(7), Some("2.5"), "{after}");
    // A key the lesson does not have changes nothing and says so.
    let warnings = lousa::lesson::fields::set_number(perspective.as_mut(), "zz", None, 1.0);
    assert_eq!(warnings.len(), 1);
}

/// The text of the template string `const NAME = \`…\`;` in a listing.
fn shader(text: &str, name: &str) -> String {
    let start = text
        .find(&format!("const {name} = `"))
        .unwrap_or_else(|| panic!("no {name} in\n{text}"));
    let rest = &text[start..];
    let open = rest.find('`').expect("the opening backtick") + 1;
    let close = rest[open..].find('`').expect("the closing backtick");
    rest[open..open + close].to_owned()
}

#[test]
fn the_webgl2_shaders_compile_as_glsl_es_3_00() {
    let dir = std::env::temp_dir().join(format!("lousa-glsl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    for lesson in registry() {
        for lang in Language::ALL {
            let text = lesson.code(Flavor::WebGl2, lang, ASPECT).text();
            for (name, stage) in [("VERTEX_SHADER", "vert"), ("FRAGMENT_SHADER", "frag")] {
                let source = shader(&text, name);
                assert!(source.starts_with("#version 300 es\n"), "{source}");
                let file = dir.join(format!("{}-{}.{stage}", lesson.id(), lang.code()));
                std::fs::write(&file, &source).expect("the shader written");
                let output = std::process::Command::new("glslangValidator")
                    .arg(&file)
                    .output()
                    .expect(
                        "glslangValidator runs (Debian's glslang-tools; `cargo xtask test` installs it)",
                    );
                assert!(
                    output.status.success(),
                    "{} {name} does not compile:\n{}\n{source}",
                    lesson.id(),
                    String::from_utf8_lossy(&output.stdout)
                );
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
