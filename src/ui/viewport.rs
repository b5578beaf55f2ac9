//! A 3D view inside egui: the picture (drawn offscreen by the renderer), its labels,
//! dragging handles (light, vertex, joint), and turning / zooming orbit cameras with mouse,
//! wheel, pinch or one finger.

use std::sync::Arc;

use egui::{Pos2, Rect, Sense, Vec2};
use glam::{Vec2 as GVec2, Vec3};

use crate::i18n::{tr, Language};
use crate::render::callback::ViewCallback;
use crate::render::ViewFrame;
use crate::scene::camera::{intersect_plane, ndc_from_world, pointer_ray};
use crate::scene::{Camera, OrbitCamera, Scene, View};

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
    ExportPng,
}

#[derive(Clone, Copy)]
struct ActiveDrag {
    handle: u32,
    plane_point: Vec3,
    plane_normal: Vec3,
}

/// Screen position of a world point in `rect`, when in front of the camera.
pub fn screen_of(clip_from_world: glam::Mat4, rect: Rect, point: Vec3) -> Option<Pos2> {
    let ndc = ndc_from_world(clip_from_world, point)?;
    Some(Pos2::new(
        rect.center().x + ndc.x * rect.width() * 0.5,
        rect.center().y - ndc.y * rect.height() * 0.5,
    ))
}

fn ndc_of(rect: Rect, pos: Pos2) -> GVec2 {
    GVec2::new(
        (pos.x - rect.center().x) / (rect.width() * 0.5),
        -(pos.y - rect.center().y) / (rect.height() * 0.5),
    )
}

/// Draws a view of `size` points and handles its input. `key` identifies the view's GPU
/// picture (stable across frames).
pub fn view_widget(
    ui: &mut egui::Ui,
    lang: Language,
    key: egui::Id,
    view: &View,
    scene: &Arc<Scene>,
    size: Vec2,
) -> Vec<ViewEvent> {
    let mut events = Vec::new();
    let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
    let response = response.on_hover_text_at_pointer(if view.camera.is_orbit() {
        tr(lang, "view_hint_orbit")
    } else {
        tr(lang, "view_hint_fixed")
    });
    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        (rect.width() * ppp).round().max(1.0) as u32,
        (rect.height() * ppp).round().max(1.0) as u32,
    ];
    let frame = ViewFrame::new(view, size_px);
    let aspect = rect.width() / rect.height().max(1.0);
    let clip_from_world = view.camera.clip_from_world(aspect);

    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect,
        ViewCallback {
            key,
            scene: Arc::clone(scene),
            frame,
            rect,
        },
    ));

    // Labels.
    let painter = ui.painter().with_clip_rect(rect.intersect(ui.clip_rect()));
    let font = egui::FontId::proportional(13.0);
    for label in scene.labels.iter().filter(|l| l.layers & view.layers != 0) {
        if let Some(pos) = screen_of(clip_from_world, rect, label.position) {
            let [r, g, b] = label.color.to_srgb_u8();
            painter.text(
                pos,
                egui::Align2::LEFT_BOTTOM,
                &label.text,
                font.clone(),
                egui::Color32::from_rgb(r, g, b),
            );
        }
    }
    // Title and export button.
    let title_pos = rect.left_top() + Vec2::new(8.0, 6.0);
    // One line, cut with "…" so that it never runs under the export button.
    let mut job = egui::text::LayoutJob::simple_singleline(
        view.title.clone(),
        egui::FontId::proportional(14.0),
        egui::Color32::WHITE,
    );
    job.wrap = egui::text::TextWrapping::truncate_at_width((rect.width() - 76.0).max(20.0));
    let galley = painter.layout_job(job);
    let title_rect = Rect::from_min_size(title_pos, galley.size()).expand(4.0);
    painter.rect_filled(title_rect, 4.0, egui::Color32::from_black_alpha(150));
    painter.galley(title_pos, galley, egui::Color32::WHITE);
    // The export button is painted by hand: `ui.put` would move the layout cursor.
    let button_rect = Rect::from_min_size(
        rect.right_top() + Vec2::new(-50.0, 5.0),
        Vec2::new(44.0, 20.0),
    );
    let button = ui.interact(button_rect, key.with("png"), Sense::click());
    button.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, "PNG"));
    let fill = if button.hovered() {
        egui::Color32::from_gray(90)
    } else {
        egui::Color32::from_black_alpha(150)
    };
    painter.rect_filled(button_rect, 4.0, fill);
    painter.text(
        button_rect.center(),
        egui::Align2::CENTER_CENTER,
        "PNG",
        egui::FontId::proportional(12.0),
        egui::Color32::WHITE,
    );
    if button.on_hover_text(tr(lang, "export_png")).clicked() {
        events.push(ViewEvent::ExportPng);
    }

    // Handles: nearest within the pick radius.
    let handles: Vec<_> = scene
        .handles
        .iter()
        .filter(|h| h.layers & view.layers != 0)
        .collect();
    let nearest = |pos: Pos2| {
        handles
            .iter()
            .filter_map(|h| {
                screen_of(clip_from_world, rect, h.position).map(|s| (s.distance(pos), *h))
            })
            .filter(|(d, _)| *d <= PICK_RADIUS)
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, h)| *h)
    };
    let drag_id = key.with("drag");
    if let Some(pos) = response.hover_pos() {
        if nearest(pos).is_some() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
        }
    }
    if response.drag_started() {
        // Pick where the press began: the drag only starts after a few pixels of movement.
        let pressed_at = ui
            .input(|i| i.pointer.press_origin())
            .or(response.interact_pointer_pos());
        let active = pressed_at.and_then(nearest).map(|h| {
            let forward = (view
                .camera
                .eye_from_world()
                .inverse()
                .transform_vector3(Vec3::NEG_Z))
            .normalize_or(Vec3::NEG_Z);
            ActiveDrag {
                handle: h.id,
                plane_point: h.position,
                plane_normal: h.plane_normal.unwrap_or(forward),
            }
        });
        ui.data_mut(|d| d.insert_temp(drag_id, active));
    }
    if response.dragged() {
        let active: Option<ActiveDrag> = ui.data(|d| d.get_temp(drag_id)).flatten();
        match (active, response.interact_pointer_pos()) {
            (Some(drag), Some(pos)) => {
                ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
                if let Some((origin, direction)) = pointer_ray(clip_from_world, ndc_of(rect, pos)) {
                    if let Some(hit) =
                        intersect_plane(origin, direction, drag.plane_point, drag.plane_normal)
                    {
                        events.push(ViewEvent::DragHandle {
                            handle: drag.handle,
                            point_in_world: hit,
                        });
                    }
                }
            }
            (None, _) => {
                if let Camera::Orbit(orbit) = view.camera {
                    let delta = response.drag_delta();
                    if delta != Vec2::ZERO {
                        events.push(ViewEvent::Orbit(
                            orbit.dragged(GVec2::new(delta.x, delta.y)),
                        ));
                    }
                }
            }
            _ => {}
        }
    }
    if response.clicked() {
        if let Some(pos) = response.interact_pointer_pos() {
            match nearest(pos) {
                Some(handle) => events.push(ViewEvent::PickHandle(handle.id)),
                None => {
                    if let Some((origin, direction)) =
                        pointer_ray(clip_from_world, ndc_of(rect, pos))
                    {
                        events.push(ViewEvent::Click { origin, direction });
                    }
                }
            }
        }
    }
    if response.drag_stopped() {
        ui.data_mut(|d| d.remove::<Option<ActiveDrag>>(drag_id));
    }
    // Zoom: wheel (taken from the page scroll while over the view) or pinch.
    if let (Camera::Orbit(orbit), true) = (view.camera, response.hovered()) {
        let (scroll, pinch) = ui.input_mut(|i| {
            let scroll = i.smooth_scroll_delta.y;
            i.smooth_scroll_delta = egui::Vec2::ZERO;
            (scroll, i.zoom_delta())
        });
        let factor = pinch * (scroll * 0.003).exp();
        if (factor - 1.0).abs() > 1e-4 {
            events.push(ViewEvent::Orbit(orbit.zoomed(factor)));
        }
    }
    events
}
