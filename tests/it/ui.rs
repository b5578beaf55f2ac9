//! UI tests through egui_kittest: every registered lesson opens and draws, and the
//! interactions a student uses (stepping the chain, changing d, switching language,
//! opening bad links) work, found by their accessible role and label.

use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use lousa::app::LousaApp;
use lousa::i18n::Language;
use lousa::lessons::registry;
use lousa::platform::Desktop;
use lousa::render::callback::pictures_drawn;

fn harness(link: &str) -> Harness<'static, LousaApp> {
    let link = link.to_owned();
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 860.0))
        .wgpu_setup(lousa::render::gpu::software_wgpu_setup())
        .build_eframe(move |cc| LousaApp::new(cc, Some(&link), Box::new(Desktop)));
    harness.run();
    harness
}

fn query(app: &mut LousaApp) -> String {
    app.lesson_mut().state_query()
}

#[test]
fn every_registered_lesson_opens_and_draws_its_views() {
    for lesson in registry() {
        let before = pictures_drawn();
        let mut harness = harness(&format!("#{}", lesson.id()));
        assert_eq!(harness.state().lesson().id(), lesson.id());
        for lang in Language::ALL {
            assert!(!lesson.title(lang).is_empty());
        }
        let title = lesson.title(Language::Pt);
        assert!(
            harness.query_all_by_label(&title).count() >= 1,
            "title {title} not shown"
        );
        // Rendering runs the paint callbacks: every view in sight draws a picture (one
        // scrolled below the fold is drawn when it shows).
        harness.render().expect("the app renders");
        let drawn = pictures_drawn() - before;
        let seen = lousa::ui::labels::audit(&harness.ctx).views.len() as u64;
        let views = lesson.views(Language::Pt).len() as u64;
        assert!(
            seen >= 1 && drawn >= seen && seen <= views,
            "{}: {drawn} pictures for {seen} views in sight (of {views})",
            lesson.id()
        );
        assert!(harness.state().link_warnings().is_empty());
    }
}

#[test]
fn stepping_the_chain_with_buttons_and_keys() {
    let mut harness = harness("#perspective?step=2");
    harness.get_by_label("◀ Voltar").click();
    harness.run();
    assert!(
        query(harness.state_mut()).contains("step=1"),
        "{}",
        query(harness.state_mut())
    );
    harness.get_by_label("⇤ Início").click();
    harness.run();
    assert!(query(harness.state_mut()).contains("step=0"));
    harness.get_by_label("Avançar ▶").click();
    harness.run();
    assert!(query(harness.state_mut()).contains("step=1"));
    harness.key_press(egui::Key::ArrowRight);
    harness.run();
    assert!(query(harness.state_mut()).contains("step=2"));
    harness.key_press(egui::Key::ArrowLeft);
    harness.key_press(egui::Key::ArrowLeft);
    harness.run();
    assert!(query(harness.state_mut()).contains("step=0"));
    // The caption follows the step.
    assert!(harness
        .query_by_label_contains("o ponto original")
        .is_some());
}

#[test]
fn changing_d_updates_the_matrix_and_the_link() {
    let mut harness = harness("#perspective?d=-2");
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "d (plano z = d)")
        .set_value_accesskit(-4.0);
    harness.run();
    let link = harness.state_mut().current_link();
    assert!(link.contains("d=-4&"), "{link}");
    // M's last row now holds 1/d = -0.25.
    assert!(harness.query_all_by_label_contains("-0.25").count() >= 1);
}

#[test]
fn switching_language_changes_every_text() {
    let mut harness = harness("#perspective");
    assert!(harness.query_by_label_contains("Parâmetros").is_some());
    harness.get_by_label("English").click();
    harness.run();
    assert_eq!(harness.state().language(), Language::En);
    assert!(harness.query_by_label_contains("Parameters").is_some());
    assert!(
        harness
            .query_all_by_label("Simple perspective projection")
            .count()
            >= 1
    );
    assert!(harness.query_by_label_contains("Parâmetros").is_none());
    harness.get_by_label("Português").click();
    harness.run();
    assert!(harness.query_by_label_contains("Parâmetros").is_some());
}

#[test]
fn bad_links_show_notices_and_use_defaults() {
    let mut harness = harness("#perspective?d=banana&p=1,2&step=9&zz=1");
    assert_eq!(
        harness.state().link_warnings().len(),
        4,
        "{:?}",
        harness.state().link_warnings()
    );
    assert!(harness.query_by_label_contains("banana").is_some());
    assert!(harness.query_by_label_contains("zz").is_some());
    assert!(query(harness.state_mut()).starts_with("d=-2&p=1,0.5,-4&step=2"));
    harness.get_by_label("× fechar").click();
    harness.run();
    assert!(harness.state().link_warnings().is_empty());

    let unknown = harness_for_unknown();
    assert_eq!(unknown.state().lesson().id(), "perspective");
    assert!(unknown.query_by_label_contains("no-such").is_some());
}

fn harness_for_unknown() -> Harness<'static, LousaApp> {
    harness("#no-such-lesson?d=1")
}

#[test]
fn degenerate_inputs_explain_themselves_and_never_show_nan() {
    for link in [
        "#perspective?d=0",
        "#perspective?p=1,1,0",
        "#perspective?p=1,1,2",
        "#perspective?d=0.001&p=10,10,-0.001",
    ] {
        let harness = harness(link);
        let report = harness.state().lesson().report(Language::Pt);
        if link.contains("d=0&") || link.ends_with("d=0") {
            assert!(
                harness.query_all_by_label_contains("indefinida").count() >= 1,
                "{link}"
            );
        }
        assert!(
            !report.notices.is_empty() || link.contains("0.001"),
            "{link}: no notice"
        );
        for node in harness.query_all(egui_kittest::kittest::by().recursive(true)) {
            let label = node.accesskit_node().label().unwrap_or_default();
            let words: Vec<&str> = label.split(|c: char| !c.is_alphanumeric()).collect();
            assert!(
                !words.contains(&"NaN") && !words.contains(&"inf"),
                "{link}: {label}"
            );
        }
    }
}

#[test]
fn matrices_copy_in_every_format() {
    let mut harness = harness("#perspective?d=-2");
    for (format, needle) in [
        ("GLSL (mat4)", "mat4 M"),
        ("LaTeX", "\\begin{bmatrix}"),
        ("OpenGL (glMultMatrixf)", "glMultMatrixf"),
        ("JSON", "\"rows\""),
    ] {
        // The matrix card's menu (the first "copy as" menu belongs to the chain's product).
        harness
            .get_all_by_label("Copiar como ▾")
            .last()
            .expect("a copy menu")
            .click();
        harness.run();
        harness.get_by_label(format).click();
        harness.step();
        let copied: Vec<String> = harness
            .output()
            .platform_output
            .commands
            .iter()
            .filter_map(|c| match c {
                egui::OutputCommand::CopyText(text) => Some(text.clone()),
                _ => None,
            })
            .collect();
        assert!(
            copied.iter().any(|t| t.contains(needle)),
            "{format}: {copied:?}"
        );
        assert!(
            copied.iter().any(|t| t.contains("-0.5")),
            "{format}: 1/d missing in {copied:?}"
        );
        harness.run();
    }
}

#[test]
fn a_view_exports_as_png_at_twice_its_size_with_its_labels() {
    let dir = std::env::temp_dir().join(format!("lousa-png-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::env::set_var("LOUSA_EXPORT_DIR", &dir);
    let mut harness = harness("#perspective");
    harness
        .get_all_by_label("PNG")
        .next()
        .expect("a PNG button")
        .click();
    harness.run();
    harness.get_by_label("2×").click();
    let file = dir.join("lousa-perspective-world-2x.png");
    // The readback is asynchronous: give a slow software GPU up to a minute (it usually
    // takes a few frames).
    for _ in 0..6000 {
        harness.step();
        if file.exists() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let bytes = std::fs::read(&file).expect("the PNG was written");
    let picture = lousa::render::readback::Picture::decode_png(&bytes).expect("a PNG");
    // Twice the view's size on screen.
    let audit = lousa::ui::labels::audit(&harness.ctx);
    let (_, rect, _) = audit
        .views
        .iter()
        .find(|(id, _, _)| id == "world")
        .expect("the world view was drawn");
    assert_eq!(picture.width, (rect.width() * 2.0).round() as u32);
    assert_eq!(picture.height, (rect.height() * 2.0).round() as u32);
    let magenta = picture
        .rgba
        .chunks(4)
        .filter(|p| p[0] > 220 && p[1] < 100 && p[2] > 200)
        .count();
    assert!(
        magenta > 100,
        "p' not in the exported picture ({magenta} pixels)"
    );
    // The labels are burnt in: the same view rendered without them differs only there.
    let app = harness.state();
    let view = app
        .lesson()
        .views(Language::Pt)
        .into_iter()
        .find(|v| v.id == "world")
        .expect("world view");
    let mut gpu = lousa::render::headless::HeadlessGpu::new().expect("a software GPU");
    let plain = gpu
        .render(&app.scene(), &view, [picture.width, picture.height])
        .expect("renders");
    let differing = picture
        .rgba
        .chunks(4)
        .zip(plain.rgba.chunks(4))
        .filter(|(a, b)| (0..3).any(|i| a[i].abs_diff(b[i]) > 40))
        .count();
    assert!(
        differing > 400,
        "no labels in the PNG ({differing} pixels differ)"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn matrix_cells_sit_in_columns_that_never_touch() {
    // The robot's M_upper has entries like -0.354 and -2.484 side by side.
    let mut harness = harness("#robot");
    harness.run();
    // The numbers of a matrix are the labels of a table node.
    let table_of = |node: &egui_kittest::Node<'_>| {
        let mut at = node.parent();
        while let Some(parent) = at {
            if parent.accesskit_node().role() == egui::accesskit::Role::Table {
                return Some(parent.accesskit_node().id());
            }
            at = parent.parent();
        }
        None
    };
    let cells: Vec<_> = harness
        .query_all_by_role(egui::accesskit::Role::Label)
        .filter_map(|n| Some((Some(table_of(&n)?), n.rect())))
        .collect();
    assert!(cells.len() >= 32, "{} cells", cells.len());
    assert_columns_aligned(&cells);
    for (i, (table_a, a)) in cells.iter().enumerate() {
        for (table_b, b) in &cells[i + 1..] {
            assert!(!a.intersects(b.shrink(0.5)), "cells overlap: {a:?} {b:?}");
            let same_row = table_a == table_b && (a.center().y - b.center().y).abs() < 2.0;
            if same_row {
                let gap = if a.min.x < b.min.x {
                    b.min.x - a.max.x
                } else {
                    a.min.x - b.max.x
                };
                assert!(gap >= 6.0, "cells {gap} points apart: {a:?} {b:?}");
            }
        }
    }
}

/// Right-aligned columns: in each table the numbers end at no more than 4 places.
fn assert_columns_aligned<T: Eq + std::hash::Hash + Copy>(cells: &[(Option<T>, egui::Rect)]) {
    let mut tables: std::collections::HashMap<_, Vec<i64>> = std::collections::HashMap::new();
    for (table, rect) in cells {
        let edges = tables.entry(*table).or_default();
        let edge = (rect.max.x * 2.0).round() as i64;
        if !edges.contains(&edge) {
            edges.push(edge);
        }
    }
    for edges in tables.values() {
        assert!(
            edges.len() <= 4,
            "a matrix's numbers end at {} places",
            edges.len()
        );
    }
}

#[test]
fn labels_stay_inside_their_view_and_do_not_overlap() {
    let mut total = 0;
    for link in [
        "#ortho",
        "#instances",
        "#perspective?step=1",
        "#oblique",
        "#robot",
        "#shadow?step=1",
    ] {
        let harness = harness(link);
        let audit = lousa::ui::labels::audit(&harness.ctx);
        assert!(!audit.views.is_empty(), "{link}: no view recorded");
        for (view, rect, labels) in &audit.views {
            for (i, (a, text)) in labels.iter().enumerate() {
                assert!(
                    rect.contains_rect(*a),
                    "{link} {view}: '{text}' {a:?} outside {rect:?}"
                );
                for (b, other) in &labels[i + 1..] {
                    assert!(
                        !a.intersects(b.shrink(0.5)),
                        "{link} {view}: '{text}' and '{other}' overlap"
                    );
                }
            }
            total += labels.len();
        }
    }
    assert!(total > 20, "only {total} labels placed");
}

#[test]
fn the_vertex_tracker_fits_a_narrow_window() {
    // A browser in half of a 1920-pixel screen: the lesson's panel is narrow, and the
    // divided coordinates (the column the tracker is for) must not run off its edge.
    for width in [960.0, 1000.0, 1280.0] {
        let mut harness = Harness::builder()
            .with_size(egui::vec2(width, 600.0))
            .wgpu_setup(lousa::render::gpu::software_wgpu_setup())
            .build_eframe(|cc| LousaApp::new(cc, Some("#perspective"), Box::new(Desktop)));
        harness.run();
        for text in ["(1.00, 0.50, -4.00, 1.00)", "(0.50, 0.25, -2.00)"] {
            let node = harness.get_by_label(text);
            assert!(
                node.rect().max.x <= width,
                "at {width} px '{text}' ends at {}",
                node.rect().max.x
            );
        }
    }
}

#[test]
fn presenter_mode_keys_theme_and_text_scale() {
    let mut harness = harness("#perspective?present=1");
    assert!(harness.state().presenter().is_some());
    assert!(harness.state_mut().current_link().contains("present=1"));
    // The digits pick the presets: 3 is "p at the eye's plane" (z = 0).
    harness.key_press(egui::Key::Num3);
    harness.run();
    assert!(
        query(harness.state_mut()).contains("p=1.5,1,0"),
        "{}",
        query(harness.state_mut())
    );
    // ← / → step the chain shown.
    harness.key_press(egui::Key::ArrowLeft);
    harness.run();
    assert!(
        query(harness.state_mut()).contains("step=1"),
        "{}",
        query(harness.state_mut())
    );
    // Text twice the size.
    let body = harness.ctx.style_of(harness.ctx.theme()).text_styles[&egui::TextStyle::Body].size;
    assert!(body >= 25.0, "presenter text {body}");
    harness.key_press(egui::Key::Escape);
    harness.run();
    assert!(harness.state().presenter().is_none());
    assert!(!harness.state_mut().current_link().contains("present"));
    harness.key_press(egui::Key::P);
    harness.run();
    assert!(harness.state().presenter().is_some());
    harness.key_press(egui::Key::P);
    harness.run();
    // The light theme, and Ctrl + for larger text.
    harness.get_by_label("Tema claro").click();
    harness.run();
    assert_eq!(
        harness.state().look().theme,
        lousa::ui::theme::ThemeChoice::Light
    );
    assert_eq!(harness.ctx.theme(), egui::Theme::Light);
    assert!(!harness.ctx.style_of(egui::Theme::Light).visuals.dark_mode);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Plus);
    harness.run();
    assert!((harness.state().look().text_scale - 1.1).abs() < 1e-4);
    let body = harness.ctx.style_of(harness.ctx.theme()).text_styles[&egui::TextStyle::Body].size;
    assert!((body - 12.5 * 1.1).abs() < 0.01, "{body}");
}

#[test]
fn shadow_lesson_presets_samples_and_the_light_on_the_floor() {
    let mut harness = harness("#shadow");
    assert_eq!(harness.state().lesson().id(), "shadow");
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "amostras N (1 = dura)")
        .set_value_accesskit(1.0);
    harness.run();
    assert!(
        query(harness.state_mut()).contains("n=1&"),
        "{}",
        query(harness.state_mut())
    );
    harness.get_by_label("◀ Voltar").click();
    harness.run();
    assert!(query(harness.state_mut()).contains("step=2"));
    // The light on the floor: M is undefined, and the notice says why.
    harness.get_by_label("no chão (y_l = 0)").click();
    harness.run();
    assert!(query(harness.state_mut()).starts_with("light=2,0,1&"));
    assert!(
        harness.query_all_by_label_contains("indefinida").count() >= 2,
        "M and S undefined"
    );
    assert!(harness
        .query_by_label_contains("último estado válido")
        .is_some());
    harness
        .render()
        .expect("still draws the last valid picture");
}

#[test]
fn shading_lesson_adds_a_directional_light_in_two_clicks() {
    let mut harness = harness("#shading");
    assert!(!query(harness.state_mut()).contains("l2="));
    harness.get_by_label("Adicionar luz ▾").click();
    harness.run();
    harness.get_by_label("direcional").click();
    harness.run();
    let link = query(harness.state_mut());
    assert!(
        link.contains("l2=dir&") && link.contains("l2on=1"),
        "{link}"
    );
    harness.get_by_label("Gouraud").click();
    harness.run();
    assert!(query(harness.state_mut()).contains("mode=gouraud"));
    // Switch every light off: the notice explains that only ambient light is left.
    for index in 0..2 {
        harness
            .get_all_by_label("ligada")
            .nth(index)
            .expect("a light switch")
            .click();
        harness.run();
    }
    let report = harness.state().lesson().report(Language::Pt);
    assert!(
        report.notices.iter().any(|n| n.text.contains("ambiente")),
        "{:?}",
        report.notices
    );
    harness.render().expect("draws with ambient light only");
}

#[test]
fn instance_table_rows_are_added_removed_and_selected() {
    let mut harness = harness("#instances");
    let rows = |h: &mut Harness<'static, LousaApp>| {
        query(h.state_mut())
            .split('&')
            .filter(|kv| kv.starts_with('i'))
            .count()
    };
    let before = rows(&mut harness);
    // The panel is taller than the window: act through AccessKit, not by pointer position.
    harness.get_by_label("Acrescentar linha").click_accesskit();
    harness.run();
    assert_eq!(
        rows(&mut harness),
        before + 1,
        "{}",
        query(harness.state_mut())
    );
    assert!(query(harness.state_mut()).contains(&format!("sel={}", before + 1)));
    harness
        .get_all_by_label("×")
        .last()
        .expect("a remove button")
        .click_accesskit();
    harness.run();
    assert_eq!(rows(&mut harness), before);
    harness.get_by_label("#3").click_accesskit();
    harness.run();
    assert!(
        query(harness.state_mut()).contains("sel=3"),
        "{}",
        query(harness.state_mut())
    );
    // The selected row's M = T·R·S is in the panel.
    assert!(harness.query_by_label_contains("Instância #3").is_some());
    // Change a value: row 1's translation d_x (the first of the "T" drag values). Editing
    // a row selects it, and the link carries the new value.
    harness
        .get_all_by_label("T")
        .next()
        .expect("a translation drag value")
        .set_value_accesskit(2.5);
    harness.run();
    let link = query(harness.state_mut());
    let row1: Vec<&str> = link
        .split('&')
        .find_map(|kv| kv.strip_prefix("i1="))
        .expect("row 1 in the link")
        .split(',')
        .collect();
    assert_eq!(row1.get(7), Some(&"2.5"), "{link}");
    assert!(link.contains("sel=1&"), "{link}");
}

#[test]
fn robot_tree_nodes_select_parts_and_the_traversal_steps() {
    let mut harness = harness("#robot");
    harness.get_by_label("braço inferior").click();
    harness.run();
    assert!(
        query(harness.state_mut()).contains("sel=lower"),
        "{}",
        query(harness.state_mut())
    );
    assert!(
        harness
            .query_all_by_label_contains("M_lower = R_b·T_lu·R_lu")
            .count()
            >= 1
    );
    harness
        .get_all_by_label("◀ Voltar")
        .next()
        .expect("traversal back")
        .click();
    harness.run();
    assert!(
        query(harness.state_mut()).contains("trav=9"),
        "{}",
        query(harness.state_mut())
    );
    harness.get_by_label("cilindro").click();
    harness.run();
    assert!(query(harness.state_mut()).contains("shape=cyl"));
    harness.render().expect("draws with cylinders");
}

#[test]
fn ortho_lesson_shows_the_slide_errata_beside_the_correct_matrix() {
    let mut harness = harness("#ortho");
    assert!(
        harness
            .query_all_by_label_contains("P como no slide (errado)")
            .count()
            >= 1
    );
    assert!(
        harness
            .query_all_by_label_contains("glOrtho (glam)")
            .count()
            >= 1
    );
    assert!(
        harness
            .query_all_by_label_contains("Errata do slide")
            .count()
            >= 1
    );
    // A flat volume: S is undefined and the notice says why.
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "right")
        .set_value_accesskit(-2.0);
    harness.run();
    assert!(
        query(harness.state_mut()).contains("r=-2&"),
        "{}",
        query(harness.state_mut())
    );
    assert!(harness.query_by_label_contains("left = right").is_some());
    harness.render().expect("draws the last valid volume");
}

#[test]
fn particles_step_play_compare_and_presets_through_the_ui() {
    let mut harness = harness("#particles?n=300&steps=0");
    // One step: the link now says one step was taken, and the energy plot has two samples.
    harness.get_by_label("Um passo").click();
    harness.run();
    assert!(
        query(harness.state_mut()).contains("steps=1&"),
        "{}",
        query(harness.state_mut())
    );
    // The step's matrix A is shown for the spring (a linear field), with its eigenvalues.
    assert!(harness
        .query_by_label_contains("Um passo do Euler semi-implícito")
        .is_some());
    assert!(harness.query_by_label_contains("Raio espectral").is_some());
    // Switching to explicit Euler keeps the particles going and warns that the energy
    // grows; the link, which can no longer reproduce them, starts from the emission.
    harness.get_by_label("Euler explícito").click();
    harness.run();
    let state = query(harness.state_mut());
    assert!(
        state.contains("int=euler") && state.contains("steps=0&"),
        "{state}"
    );
    assert!(harness
        .query_by_label_contains("a energia cresce sem parar")
        .is_some());
    assert!(harness
        .query_by_label_contains("não são mais as que o link reproduz")
        .is_some());
    // Reset, play and pause: the link holds the step the run paused at.
    harness.get_by_label("Reiniciar").click();
    harness.run();
    harness.get_by_label("▶ Rodar").click();
    for _ in 0..5 {
        harness.step();
    }
    harness.get_by_label("Pausar").click();
    harness.run();
    assert!(!query(harness.state_mut()).contains("steps=0&"));
    // The comparison shows one view per integrator.
    harness
        .get_by_label("comparar os quatro integradores")
        .click();
    harness.run();
    assert_eq!(
        harness.state().lesson().views(Language::Pt).len(),
        5,
        "the world view and the four integrators"
    );
    // A preset replaces the field: the orbit has an attractor and no spring.
    harness.get_by_label("órbita").click();
    harness.run();
    let state = query(harness.state_mut());
    assert!(
        state.contains("att=1") && state.contains("spring=0"),
        "{state}"
    );
    assert!(harness
        .query_by_label_contains("o campo não é linear")
        .is_some());
}

/// Types, orders or chooses the reference answer of `problem` in the open exercise's panel
/// (a choice is first answered wrongly, which must be refused with its explanation).
fn answer_through_the_ui(
    harness: &mut Harness<'static, LousaApp>,
    problem: &lousa::exercise::Problem,
) {
    use lousa::exercise::Expected;
    match &problem.expected {
        Expected::Matrix { rows, .. } => {
            for (r, row) in rows.iter().enumerate() {
                for (c, value) in row.iter().enumerate() {
                    let label = format!("linha {}, coluna {}", r + 1, c + 1);
                    harness.get_by_label(&label).focus();
                    harness.run();
                    harness.get_by_label(&label).type_text(&format!("{value}"));
                    harness.run();
                }
            }
        }
        Expected::Point { value, names, .. } => {
            for (v, name) in value.iter().zip(names) {
                let label = format!("{name} =");
                let input = egui::accesskit::Role::TextInput;
                harness.get_by_role_and_label(input, &label).focus();
                harness.run();
                harness
                    .get_by_role_and_label(input, &label)
                    .type_text(&format!("{v}"));
                harness.run();
            }
        }
        Expected::Order { factors, .. } => {
            // Bubble each factor to its place with the ◀ buttons.
            for (target, factor) in factors.iter().enumerate() {
                loop {
                    let order = harness
                        .state()
                        .exercise()
                        .map(|e| e.order.clone())
                        .unwrap_or_default();
                    let Some(at) = order.iter().position(|f| f == factor) else {
                        panic!("{factor} is not offered");
                    };
                    if at <= target {
                        break;
                    }
                    harness
                        .get_by_label(&format!("Mover {factor} para a esquerda"))
                        .click();
                    harness.run();
                }
            }
        }
        Expected::Choose {
            options, correct, ..
        } => {
            let wrong = (correct + 1) % options.len();
            let label = |i: usize| format!("({}) {}", char::from(b'a' + i as u8), options[i]);
            harness.get_by_label(&label(wrong)).click();
            harness.run();
            harness.get_by_label("Conferir").click();
            harness.run();
            let refused = harness.state().exercise().and_then(|e| e.verdict.clone());
            assert!(
                refused.is_some_and(|v| !v.correct && !v.feedback.is_empty()),
                "a wrong option is not refused with its explanation"
            );
            harness.get_by_label(&label(*correct)).click();
            harness.run();
        }
        Expected::Place { .. } => unreachable!(),
    }
}

/// The first lesson (in course order) with an exercise of `kind`, and that exercise.
fn first_exercise_of(
    kind: lousa::exercise::Kind,
) -> Option<(Box<dyn lousa::lesson::Lesson>, lousa::exercise::Spec)> {
    registry().into_iter().find_map(|lesson| {
        let spec = lesson
            .exercises()
            .iter()
            .find(|s| s.kind == kind)
            .copied()?;
        Some((lesson, spec))
    })
}

#[test]
fn one_exercise_of_each_kind_is_solved_through_the_ui_and_the_progress_shows_it() {
    use lousa::exercise::Kind;
    let seed = 3;
    for kind in [Kind::Matrix, Kind::Point, Kind::Order, Kind::Choose] {
        let Some((lesson, spec)) = first_exercise_of(kind) else {
            panic!("no lesson has an exercise of kind {kind:?}");
        };
        let mut harness = harness(&format!("#{}?ex={}&seed={seed}", lesson.id(), spec.id));
        assert_eq!(
            harness.state().exercise().map(|e| (e.spec.id, e.seed)),
            Some((spec.id, seed)),
            "the deep link opens the exercise"
        );
        let problem = spec.problem(seed, lesson.text(Language::Pt));
        answer_through_the_ui(&mut harness, &problem);
        harness.get_by_label("Conferir").click();
        harness.run();
        let verdict = harness.state().exercise().and_then(|e| e.verdict.clone());
        assert!(
            verdict.as_ref().is_some_and(|v| v.correct),
            "{}/{}: {verdict:?} {:?}",
            lesson.id(),
            spec.id,
            harness
                .state()
                .exercise()
                .map(|e| (e.cells.clone(), e.unreadable.clone()))
        );
        assert!(
            harness.query_all_by_label_contains("√").count() > 0,
            "the verdict is shown"
        );
        assert!(harness.state().progress().get(lesson.id(), spec.id).solved);
        // The overview counts it.
        harness.get_by_label("Progresso").click();
        harness.run();
        assert!(
            harness.query_all_by_label_contains("1 de ").count() > 0,
            "the progress overview does not show the solved exercise"
        );
    }
}

#[test]
fn a_place_exercise_is_checked_live_and_showing_the_solution_reaches_the_goal() {
    let Some((lesson, spec)) = first_exercise_of(lousa::exercise::Kind::Place) else {
        panic!("no lesson has a place exercise");
    };
    let mut harness = harness(&format!("#{}?ex={}&seed=5", lesson.id(), spec.id));
    let verdict = harness.state().exercise().and_then(|e| e.verdict.clone());
    assert!(
        verdict.is_some_and(|v| !v.correct),
        "the start already satisfies the goal"
    );
    harness.get_by_label("Dica").click();
    harness.run();
    assert!(harness.query_by_label_contains("Dica 1").is_some());
    harness.get_by_label("Mostrar a solução").click();
    harness.run();
    harness.run();
    let verdict = harness.state().exercise().and_then(|e| e.verdict.clone());
    assert!(
        verdict.is_some_and(|v| v.correct),
        "the solution does not reach the goal"
    );
    // Shown, not solved.
    assert!(!harness.state().progress().get(lesson.id(), spec.id).solved);
}

/// A student moves things in a placing exercise and reloads: the link the app wrote holds
/// the moved state, which must come back (not the exercise's starting scene).
#[test]
fn a_placing_exercise_s_moved_state_survives_a_reload() {
    let mut student = harness("#perspective?ex=place_image&seed=2");
    let start = student.state_mut().current_link();
    student
        .state_mut()
        .lesson_mut()
        .drag_handle(0, glam::Vec3::new(1.23, 0.45, -6.78));
    let moved = student.state_mut().current_link();
    assert!(moved.contains("p=1.23,0.45,-6.78&"), "{moved}");
    assert_ne!(moved, start);
    let mut reloaded = harness(&moved);
    assert_eq!(reloaded.state_mut().current_link(), moved);
    assert_eq!(
        reloaded.state().exercise().map(|e| (e.spec.id, e.seed)),
        Some(("place_image", 2)),
        "the exercise is open again"
    );
    // A link without lesson keys opens the exercise's own scene.
    let mut fresh = harness("#perspective?ex=place_image&seed=2");
    assert_eq!(fresh.state_mut().current_link(), start);
}

#[test]
fn an_open_exercise_hides_the_lesson_s_notices_and_numbers_until_solved_or_shown() {
    // Seeds of "what happens to p?" whose scene has notices (d = 0, p behind the centre, …).
    let mut checked = 0;
    for seed in 1..=12 {
        let mut harness = harness(&format!("#perspective?ex=which_case&seed={seed}"));
        let notices = harness.state().lesson().report(Language::Pt).notices;
        if notices.is_empty() {
            continue;
        }
        checked += 1;
        for notice in &notices {
            assert!(
                harness.query_by_label(&notice.text).is_none(),
                "seed {seed}: the notice gives the answer away: {}",
                notice.text
            );
        }
        assert!(harness.query_by_label_contains("Matrizes").is_none());
        harness.get_by_label("Mostrar a solução").click();
        harness.run();
        let shown = harness.state().lesson().report(Language::Pt).notices;
        if let Some(notice) = shown.first() {
            assert!(
                harness.query_all_by_label(&notice.text).count() > 0,
                "seed {seed}: the solution does not show the lesson's notices again"
            );
        }
    }
    assert!(checked > 0, "no seed had a scene with notices");
}

#[test]
fn a_placing_exercise_marks_its_goal_in_the_views_where_the_solution_puts_it() {
    use lousa::exercise::{goal_marks, Expected};
    for seed in [1, 7, 23] {
        let harness = harness(&format!("#shadow?ex=place_light&seed={seed}"));
        let lesson = harness.state().lesson();
        let Some(spec) = lousa::exercise::find(lesson.exercises(), "place_light") else {
            panic!("shadow has place_light");
        };
        let problem = spec.problem(seed, lesson.text(Language::Pt));
        let marks = goal_marks(&problem);
        assert_eq!(marks.len(), 1);
        let spot = marks[0];
        // The app draws it, in every view.
        let scene = harness.state().scene();
        assert!(
            scene.points.iter().any(|p| p.position == spot
                && p.color == lousa::scene::palette::GOAL
                && p.layers == lousa::scene::LAYER_ALL),
            "seed {seed}: the goal is not marked"
        );
        assert!(scene.labels.iter().any(|l| l.text == "alvo"));
        // It is where the goal is: in the solution's state v8's shadow (the exercise's own
        // measure, the lesson's math) falls on the mark.
        let Expected::Place { measure, .. } = &problem.expected else {
            panic!("a placing exercise");
        };
        let Some(shadow) = measure(&problem.solution_state) else {
            panic!("the solution's shadow is defined");
        };
        assert!(
            (shadow[0] - f64::from(spot.x)).abs() < 0.1
                && (shadow[1] - f64::from(spot.z)).abs() < 0.1,
            "seed {seed}: shadow {shadow:?}, mark {spot}"
        );
    }
}

#[test]
fn the_space_key_in_a_lesson_with_nothing_to_play_starts_nothing() {
    // The shading lesson has no chain and no animation: pressing space must not start a
    // "play" that asks for frames forever.
    let mut shading = harness("#shading?present=1");
    assert!(
        !shading.ctx.has_requested_repaint(),
        "repaints before any key"
    );
    shading.key_press(egui::Key::Space);
    shading.run();
    shading.step();
    assert!(
        !shading.ctx.has_requested_repaint(),
        "space kept the shading lesson asking for frames"
    );
}

/// The Code panel: `code=gl` opens it, a number typed (or dragged) in the code changes the
/// lesson and the link, the code follows a handle dragged in a view, the flavour switch
/// changes the code and the link, and the panel closes from its header.
#[test]
fn the_code_panel_s_numbers_drive_the_lesson_and_follow_the_views() {
    let mut harness = harness("#perspective?d=-2&code=gl");
    harness.run();
    assert!(harness
        .query_by_label_contains("glMultMatrixf(M);")
        .is_some());
    harness.get_by_label("d · Código").set_value_accesskit(-3.5);
    harness.run();
    let link = harness.state_mut().current_link();
    assert!(
        link.contains("d=-3.5&") && link.contains("code=gl"),
        "{link}"
    );
    // M's fourth row is (0, 0, 1/d, 0): the code's array shows 1/d = −0.2857.
    assert!(harness.query_by_label_contains("-0.2857").is_some());
    // p dragged in the world view: the code's p follows.
    harness
        .state_mut()
        .lesson_mut()
        .drag_handle(0, glam::Vec3::new(1.25, 0.5, -4.0));
    harness.run();
    let p_x: Vec<_> = harness
        .query_all_by_label("p[0] · Código")
        .map(|n| n.accesskit_node().numeric_value())
        .collect();
    assert!(
        p_x.len() >= 2 && p_x.iter().all(|v| *v == Some(1.25)),
        "{p_x:?}"
    );
    // The panel starts below the views: scrolled to, as a student scrolls to it.
    harness.get_by_label("WebGL2 + GLSL").scroll_to_me();
    harness.run();
    harness.get_by_label("WebGL2 + GLSL").click();
    harness.run();
    assert!(harness
        .query_by_label_contains("const VERTEX_SHADER = `#version 300 es")
        .is_some());
    assert!(harness.state_mut().current_link().contains("code=webgl2"));
    harness.get_by_label("Código").scroll_to_me();
    harness.run();
    harness.get_by_label("Código").click();
    harness.run();
    assert!(!harness.state_mut().current_link().contains("code="));
}
