//! A 3D view inside egui: the picture (drawn offscreen by the renderer), its labels,
//! dragging handles (light, vertex, joint), and turning / zooming orbit cameras with mouse,
//! wheel, pinch or one finger.

use std::sync::Arc;

use egui::{Pos2, Rect, Sense, Vec2};
use glam::{Vec2 as GVec2, Vec3};

use crate::i18n::{tr, Language};
use crate::render::callback::{Pictures, ViewCallback};
use crate::render::ViewFrame;
use crate::scene::camera::{intersect_plane, pointer_ray};
use crate::scene::{Camera, OrbitCamera, Scene, View};
use crate::ui::labels::{screen_of, LABEL_SIZE};

/// Pick radius around a handle, in points.
const PICK_RADIUS: f32 = 16.0;

/// What happened in a view this frame.
#[derive(Debug, PartialEq)]
pub enum ViewEvent {
    Orbit(OrbitCamera),
    DragHandle {
        handle: u32,
        point_in_world: Vec3,
    },
    PickHandle(u32),
    /// A click away from the handles: the ray under the pointer.
    Click {
        origin: Vec3,
        direction: Vec3,
    },
    /// Export the view as a PNG at this multiple of its size on screen, labels included.
    ExportPng(u32),
}

#[derive(Clone, Copy)]
struct ActiveDrag {
    handle: u32,
    plane_point: Vec3,
    plane_normal: Vec3,
}

fn ndc_of(rect: Rect, pos: Pos2) -> GVec2 {
    GVec2::new(
        (pos.x - rect.center().x) / (rect.width() * 0.5),
        -(pos.y - rect.center().y) / (rect.height() * 0.5),
    )
}

/// Draws a view of `size` points and handles its input. `key` identifies the view's GPU
/// picture (stable across frames); without `pictures` (no GPU) the picture is left out.
pub fn view_widget(
    ui: &mut egui::Ui,
    lang: Language,
    key: egui::Id,
    view: &View,
    scene: &Arc<Scene>,
    size: Vec2,
    pictures: Option<&Pictures>,
) -> Vec<ViewEvent> {
    let mut events = Vec::new();
    // On a touch screen one finger scrolls the page over a view until a tap takes the view
    // ("grabs" it); two fingers always turn and zoom it.
    let touch = ui.input(egui::InputState::has_touch_screen) || coarse_pointer(ui.ctx());
    let grabbed = touch && grabbed_view(ui.ctx()) == Some(key);
    let sense = if touch && !grabbed {
        Sense::click()
    } else {
        Sense::click_and_drag()
    };
    let (rect, response) = ui.allocate_exact_size(size, sense);
    let response = if touch {
        response
    } else {
        response.on_hover_text_at_pointer(if view.camera.is_orbit() {
            tr(lang, "view_hint_orbit")
        } else {
            tr(lang, "view_hint_fixed")
        })
    };
    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        (rect.width() * ppp).round().max(1.0) as u32,
        (rect.height() * ppp).round().max(1.0) as u32,
    ];
    let aspect = rect.width() / rect.height().max(1.0);
    let on_screen = OnScreen {
        rect,
        clip_from_world: view.camera.clip_from_world(aspect),
    };
    // A view scrolled out of sight (below the fold) is not rendered: its picture is made
    // when it shows. egui hands every paint callback to the renderer, seen or not.
    let visible = rect.intersects(ui.clip_rect());
    let painter = ui.painter().with_clip_rect(rect.intersect(ui.clip_rect()));
    if let Some(texture) = pictures
        .filter(|_| visible)
        .and_then(|p| p.texture(key, size_px))
    {
        // The callback draws the picture before egui's pass; egui shows it like any image,
        // on whole pixels so that each screen pixel is one texel.
        painter.add(egui_wgpu::Callback::new_paint_callback(
            rect,
            ViewCallback {
                key,
                scene: Arc::clone(scene),
                frame: ViewFrame::new(view, size_px),
            },
        ));
        let min = (rect.min.to_vec2() * ppp).round() / ppp;
        let size = egui::vec2(size_px[0] as f32, size_px[1] as f32) / ppp;
        painter.image(
            texture,
            Rect::from_min_size(min.to_pos2(), size),
            Rect::from_min_max(Pos2::ZERO, egui::pos2(1.0, 1.0)),
            egui::Color32::WHITE,
        );
    }
    let title = draw_title(ui, &painter, view, rect);
    let (button_rect, export) = export_button(ui, &painter, lang, key, rect);
    if let Some(scale) = export {
        events.push(ViewEvent::ExportPng(scale));
    }
    if visible {
        let drawn = draw_labels(ui, &painter, view, scene, on_screen, &[title, button_rect]);
        crate::ui::labels::record(ui.ctx(), view.id, rect, drawn);
    }
    let description = describe(lang, view, scene);
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_role(egui::accesskit::Role::Image);
        node.set_label(description);
    });
    let handles = Handles {
        on_screen,
        handles: scene
            .handles
            .iter()
            .filter(|h| h.layers & view.layers != 0)
            .collect(),
    };
    if touch {
        let release = touch_chip(ui, &painter, lang, key, rect, grabbed);
        if !grabbed && response.clicked() {
            set_grabbed_view(ui.ctx(), Some(key));
        } else {
            if grabbed {
                pointer_events(ui, &response, view, &handles, key, &mut events);
            }
            let tapped_elsewhere = ui.input(|i| i.pointer.any_click()) && !response.hovered();
            if grabbed && (release || tapped_elsewhere) {
                set_grabbed_view(ui.ctx(), None);
            }
        }
        events.extend(two_finger_orbit(ui, rect, view));
    } else {
        pointer_events(ui, &response, view, &handles, key, &mut events);
    }
    events.extend(zoom(ui, &response, view));
    events
}

const GRABBED_ID: &str = "lousa.grabbed_view";
const COARSE_POINTER_ID: &str = "lousa.coarse_pointer";

/// Says that the device's main pointer is a finger (a phone, a tablet), before the first
/// touch arrives: the first swipe over a view then already scrolls the page.
pub fn set_coarse_pointer(ctx: &egui::Context, coarse: bool) {
    ctx.data_mut(|d| d.insert_temp(egui::Id::unique(COARSE_POINTER_ID), coarse));
}

/// Whether the device's main pointer is a finger (see [`set_coarse_pointer`]).
pub fn coarse_pointer(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp::<bool>(egui::Id::unique(COARSE_POINTER_ID)))
        .unwrap_or(false)
}

/// The view a tap took on a touch screen (one finger then turns it or moves its handles).
fn grabbed_view(ctx: &egui::Context) -> Option<egui::Id> {
    ctx.data(|d| d.get_temp::<egui::Id>(egui::Id::unique(GRABBED_ID)))
}

fn set_grabbed_view(ctx: &egui::Context, view: Option<egui::Id>) {
    ctx.data_mut(|d| match view {
        Some(id) => {
            d.insert_temp(egui::Id::unique(GRABBED_ID), id);
        }
        None => d.remove::<egui::Id>(egui::Id::unique(GRABBED_ID)),
    });
}

/// The touch hint at the foot of a view: how to take it, or a button to let it go. Returns
/// whether that button was tapped.
fn touch_chip(
    ui: &egui::Ui,
    painter: &egui::Painter,
    lang: Language,
    key: egui::Id,
    rect: Rect,
    grabbed: bool,
) -> bool {
    let palette = crate::ui::palette::of(ui);
    let text = if grabbed {
        tr(lang, "touch_grabbed")
    } else {
        tr(lang, "touch_free")
    };
    let font = egui::TextStyle::Small.resolve(ui.style());
    let mut job =
        egui::text::LayoutJob::simple_singleline(text.to_owned(), font, palette.chip_text);
    job.wrap = egui::text::TextWrapping::truncate_at_width((rect.width() - 24.0).max(20.0));
    let galley = painter.layout_job(job);
    let at = rect.left_bottom() + Vec2::new(8.0, -galley.size().y - 8.0);
    let chip = Rect::from_min_size(at, galley.size()).expand2(Vec2::new(6.0, 4.0));
    let fill = if grabbed {
        palette.selection
    } else {
        palette.chip.gamma_multiply(0.82)
    };
    let color = if grabbed {
        palette.text
    } else {
        palette.chip_text
    };
    painter.rect_filled(chip, 6.0, fill);
    painter.galley(at, galley, color);
    if !grabbed {
        return false;
    }
    let button = ui.interact(chip, key.with("release"), Sense::click());
    button.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, text));
    button.clicked()
}

/// Two fingers on a view turn its orbit camera (the pinch zooms it, see [`zoom`]).
fn two_finger_orbit(ui: &egui::Ui, rect: Rect, view: &View) -> Option<ViewEvent> {
    let Camera::Orbit(orbit) = view.camera else {
        return None;
    };
    let touch = ui.input(egui::InputState::multi_touch)?;
    if touch.num_touches < 2 || !rect.contains(touch.start_pos) {
        return None;
    }
    let delta = touch.translation_delta;
    (delta != Vec2::ZERO).then(|| ViewEvent::Orbit(orbit.dragged(GVec2::new(delta.x, delta.y))))
}

/// Where a view is on screen and how world points get there.
#[derive(Clone, Copy)]
struct OnScreen {
    rect: Rect,
    clip_from_world: glam::Mat4,
}

impl OnScreen {
    fn screen_of(self, point: Vec3) -> Option<Pos2> {
        screen_of(self.clip_from_world, self.rect, point)
    }

    /// The world-space ray under a screen position.
    fn ray_at(self, pos: Pos2) -> Option<(Vec3, Vec3)> {
        pointer_ray(self.clip_from_world, ndc_of(self.rect, pos))
    }
}

/// The view's labels, placed so that they stay inside the view and do not overlap (a leader
/// line joins a label moved away from its point), each on a chip of the look's colour.
/// Returns what was placed: (rectangle, text).
fn draw_labels(
    ui: &egui::Ui,
    painter: &egui::Painter,
    view: &View,
    scene: &Scene,
    on_screen: OnScreen,
    avoid: &[Rect],
) -> Vec<(Rect, String)> {
    let palette = crate::ui::palette::of(ui);
    let factor = crate::ui::theme::current(ui.ctx()).text_factor().max(1.0);
    let font = egui::FontId::proportional(LABEL_SIZE * factor);
    let labels: Vec<_> = scene
        .labels
        .iter()
        .filter(|l| l.layers & view.layers != 0)
        .filter_map(|l| Some((on_screen.screen_of(l.position)?, l)))
        .collect();
    let galleys: Vec<_> = labels
        .iter()
        .map(|(_, label)| {
            let color = crate::ui::labels::readable_label_color(label, palette.chip);
            painter.layout_no_wrap(label.text.clone(), font.clone(), color)
        })
        .collect();
    let wanted: Vec<crate::ui::labels::Wanted> = labels
        .iter()
        .zip(&galleys)
        .map(|((at, _), galley)| crate::ui::labels::Wanted {
            anchor: *at,
            size: galley.size() + Vec2::splat(4.0),
        })
        .collect();
    // The points' markers are in the way too (their size is in the picture's pixels).
    let ppp = ui.ctx().pixels_per_point().max(0.1);
    let mut avoid = avoid.to_vec();
    avoid.extend(crate::ui::labels::point_marks(
        scene,
        view.layers,
        |p| on_screen.screen_of(p),
        1.0 / ppp,
    ));
    let placed = crate::ui::labels::place(on_screen.rect.shrink(2.0), &wanted, &avoid);
    let chip = palette.chip.gamma_multiply(0.82);
    let mut drawn = Vec::with_capacity(placed.len());
    for spot in placed {
        let galley = &galleys[spot.index];
        if spot.leader {
            let end = spot.rect.clamp(spot.anchor);
            painter.line_segment(
                [spot.anchor, end],
                egui::Stroke::new(1.0, crate::ui::labels::galley_color(galley)),
            );
            painter.circle_filled(spot.anchor, 2.0, crate::ui::labels::galley_color(galley));
        }
        painter.rect_filled(spot.rect, 3.0, chip);
        painter.galley(
            spot.rect.min + Vec2::splat(2.0),
            galley.clone(),
            egui::Color32::WHITE,
        );
        drawn.push((spot.rect, labels[spot.index].1.text.clone()));
    }
    drawn
}

/// What a view shows, in words, for a screen reader: its title and each labelled thing with
/// where it is in the world.
pub fn describe(lang: Language, view: &View, scene: &Scene) -> String {
    let items: Vec<String> = scene
        .labels
        .iter()
        .filter(|l| l.layers & view.layers != 0)
        .map(|l| {
            let p = l.position;
            format!(
                "{} {} ({}, {}, {})",
                l.text,
                tr(lang, "view_described_at"),
                crate::numfmt::num(p.x, 2),
                crate::numfmt::num(p.y, 2),
                crate::numfmt::num(p.z, 2)
            )
        })
        .collect();
    if items.is_empty() {
        view.title.clone()
    } else {
        format!("{}: {}", view.title, items.join("; "))
    }
}

/// The title, on one line, cut with "…" so that it never runs under the export button.
/// Returns where it went.
fn draw_title(ui: &egui::Ui, painter: &egui::Painter, view: &View, rect: Rect) -> Rect {
    let palette = crate::ui::palette::of(ui);
    let factor = crate::ui::theme::current(ui.ctx()).text_factor().max(1.0);
    let title_pos = rect.left_top() + Vec2::new(8.0, 6.0);
    let mut job = egui::text::LayoutJob::simple_singleline(
        view.title.clone(),
        egui::FontId::proportional(14.0 * factor),
        palette.chip_text,
    );
    job.wrap = egui::text::TextWrapping::truncate_at_width((rect.width() - 76.0).max(20.0));
    let galley = painter.layout_job(job);
    let title_rect = Rect::from_min_size(title_pos, galley.size()).expand(4.0);
    painter.rect_filled(title_rect, 4.0, palette.chip.gamma_multiply(0.82));
    painter.galley(title_pos, galley, palette.chip_text);
    title_rect
}

/// The scales a view can be exported at: 1× its size on screen, 2× and 4× for slides.
pub const EXPORT_SCALES: [u32; 3] = [1, 2, 4];

/// The PNG export button in the top right corner, opening a menu of scales; returns where it
/// is and the scale chosen. It is painted by hand: `ui.put` would move the layout cursor.
fn export_button(
    ui: &egui::Ui,
    painter: &egui::Painter,
    lang: Language,
    key: egui::Id,
    rect: Rect,
) -> (Rect, Option<u32>) {
    let palette = crate::ui::palette::of(ui);
    let factor = crate::ui::theme::current(ui.ctx()).text_factor().max(1.0);
    let size = Vec2::new(44.0, 20.0) * factor;
    let button_rect = Rect::from_min_size(rect.right_top() + Vec2::new(-size.x - 6.0, 5.0), size);
    let button = ui.interact(button_rect, key.with("png"), Sense::click());
    button.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, "PNG"));
    let fill = if button.hovered() {
        palette.button_hover
    } else {
        palette.chip.gamma_multiply(0.82)
    };
    let text = if button.hovered() {
        palette.text
    } else {
        palette.chip_text
    };
    painter.rect_filled(button_rect, 4.0, fill);
    painter.text(
        button_rect.center(),
        egui::Align2::CENTER_CENTER,
        "PNG",
        egui::FontId::proportional(12.0 * factor),
        text,
    );
    let button = button.on_hover_text(tr(lang, "export_png"));
    let mut chosen = None;
    egui::Popup::menu(&button).show(|ui| {
        ui.label(tr(lang, "export_png"));
        for scale in EXPORT_SCALES {
            if ui.button(format!("{scale}×")).clicked() {
                chosen = Some(scale);
            }
        }
    });
    (button_rect, chosen)
}

/// The view's handles and where they are on screen.
struct Handles<'a> {
    on_screen: OnScreen,
    handles: Vec<&'a crate::scene::Handle>,
}

impl Handles<'_> {
    /// The handle nearest to `pos`, within the pick radius.
    fn nearest(&self, pos: Pos2) -> Option<&crate::scene::Handle> {
        self.handles
            .iter()
            .filter_map(|h| {
                self.on_screen
                    .screen_of(h.position)
                    .map(|s| (s.distance(pos), *h))
            })
            .filter(|(d, _)| *d <= PICK_RADIUS)
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, h)| h)
    }
}

/// Drags (of a handle, or turning an orbit camera) and clicks (on a handle, or elsewhere).
fn pointer_events(
    ui: &egui::Ui,
    response: &egui::Response,
    view: &View,
    handles: &Handles,
    key: egui::Id,
    events: &mut Vec<ViewEvent>,
) {
    let drag_id = key.with("drag");
    if let Some(pos) = response.hover_pos() {
        if handles.nearest(pos).is_some() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
        }
    }
    if response.drag_started() {
        // Pick where the press began: the drag only starts after a few pixels of movement.
        let pressed_at = ui
            .input(|i| i.pointer.press_origin())
            .or(response.interact_pointer_pos());
        let active = pressed_at
            .and_then(|pos| handles.nearest(pos))
            .map(|h| ActiveDrag {
                handle: h.id,
                plane_point: h.position,
                plane_normal: h.plane_normal.unwrap_or_else(|| view_forward(view)),
            });
        ui.data_mut(|d| d.insert_temp(drag_id, active));
    }
    if response.dragged() {
        let active: Option<ActiveDrag> = ui.data(|d| d.get_temp(drag_id)).flatten();
        events.extend(drag_event(ui, response, view, handles.on_screen, active));
    }
    if response.clicked() {
        if let Some(pos) = response.interact_pointer_pos() {
            match handles.nearest(pos) {
                Some(handle) => events.push(ViewEvent::PickHandle(handle.id)),
                None => {
                    if let Some((origin, direction)) = handles.on_screen.ray_at(pos) {
                        events.push(ViewEvent::Click { origin, direction });
                    }
                }
            }
        }
    }
    if response.drag_stopped() {
        ui.data_mut(|d| d.remove::<Option<ActiveDrag>>(drag_id));
    }
}

/// The direction the view looks in, in world space.
fn view_forward(view: &View) -> Vec3 {
    view.camera
        .eye_from_world()
        .inverse()
        .transform_vector3(Vec3::NEG_Z)
        .normalize_or(Vec3::NEG_Z)
}

/// One frame of a drag: the handle moved to where the pointer's ray meets its plane, or the
/// orbit camera turned.
fn drag_event(
    ui: &egui::Ui,
    response: &egui::Response,
    view: &View,
    on_screen: OnScreen,
    active: Option<ActiveDrag>,
) -> Option<ViewEvent> {
    match (active, response.interact_pointer_pos()) {
        (Some(drag), Some(pos)) => {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
            let (origin, direction) = on_screen.ray_at(pos)?;
            let hit = intersect_plane(origin, direction, drag.plane_point, drag.plane_normal)?;
            Some(ViewEvent::DragHandle {
                handle: drag.handle,
                point_in_world: hit,
            })
        }
        (None, _) => {
            let Camera::Orbit(orbit) = view.camera else {
                return None;
            };
            let delta = response.drag_delta();
            (delta != Vec2::ZERO)
                .then(|| ViewEvent::Orbit(orbit.dragged(GVec2::new(delta.x, delta.y))))
        }
        (Some(_), None) => None,
    }
}

/// Zoom: the wheel (taken from the page scroll while over the view) or a pinch.
fn zoom(ui: &egui::Ui, response: &egui::Response, view: &View) -> Option<ViewEvent> {
    let (Camera::Orbit(orbit), true) = (view.camera, response.hovered()) else {
        return None;
    };
    let (scroll, pinch) = ui.input_mut(|i| {
        let scroll = i.smooth_scroll_delta.y;
        i.smooth_scroll_delta = egui::Vec2::ZERO;
        (scroll, i.zoom_delta())
    });
    let factor = pinch * wheel_zoom_factor(scroll);
    ((factor - 1.0).abs() > 1e-4).then(|| ViewEvent::Orbit(orbit.zoomed(factor)))
}

/// A browser's wheel step, in points of scroll.
pub const WHEEL_STEP_POINTS: f32 = 100.0;
/// The largest zoom one wheel step may make (15 %: fine enough to aim at a distance).
pub const WHEEL_STEP_ZOOM: f32 = 1.15;

/// The camera distance factor for `scroll` points of wheel: exponential, so steps in and
/// out cancel, and one [`WHEEL_STEP_POINTS`] step is exactly [`WHEEL_STEP_ZOOM`].
pub fn wheel_zoom_factor(scroll: f32) -> f32 {
    (scroll / WHEEL_STEP_POINTS * WHEEL_STEP_ZOOM.ln()).exp()
}

#[cfg(test)]
mod zoom_tests {
    use super::*;

    #[test]
    fn one_wheel_step_zooms_fifteen_percent_and_steps_cancel() {
        let step = wheel_zoom_factor(WHEEL_STEP_POINTS);
        assert!((step - 1.15).abs() < 1e-5, "{step}");
        assert!((wheel_zoom_factor(-WHEEL_STEP_POINTS) * step - 1.0).abs() < 1e-5);
        // A smooth scroll split over frames adds up to the same zoom.
        let split: f32 = (0..10)
            .map(|_| wheel_zoom_factor(WHEEL_STEP_POINTS / 10.0))
            .product();
        assert!((split - step).abs() < 1e-4);
        assert_eq!(wheel_zoom_factor(0.0), 1.0);
    }
}
