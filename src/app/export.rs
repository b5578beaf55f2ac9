//! Exporting a view as a PNG (1×, 2×, 4× its size on screen): drawn offscreen, read back
//! over the next frames, the labels burnt in.

use super::LousaApp;
use crate::i18n::tr;
use crate::render::callback::RenderResources;
use crate::render::readback::Readback;
use std::sync::Arc;

pub(super) struct PendingPng {
    file_name: String,
    readback: Readback,
    /// What was drawn, for the labels burnt into the picture.
    scene: Arc<crate::scene::Scene>,
    view: crate::scene::View,
    /// Pixels per point of label text.
    label_scale: f32,
}

impl LousaApp {
    /// Renders `view` offscreen at `scale` times its size on screen (within what the device
    /// allows) and starts reading it back; its labels are burnt in when it arrives.
    pub(super) fn start_png(
        &mut self,
        ctx: &egui::Context,
        frame: &eframe::Frame,
        scene: &Arc<crate::scene::Scene>,
        view: &crate::scene::View,
        scale: u32,
    ) {
        let Some(render_state) = frame.wgpu_render_state() else {
            self.status = Some(tr(self.lang, "no_gpu").to_owned());
            return;
        };
        let points = self
            .view_sizes
            .get(view.id)
            .copied()
            .unwrap_or(egui::vec2(800.0, 600.0))
            .max(egui::vec2(16.0, 16.0));
        let device = &render_state.device;
        let limit = device.limits().max_texture_dimension_2d.min(8192) as f32;
        let wanted = points * ctx.pixels_per_point() * scale.max(1) as f32;
        // Kept within the device's largest texture, the aspect unchanged.
        let fit = (limit / wanted.x.max(wanted.y)).min(1.0);
        let pixels = wanted * fit;
        let size = [
            pixels.x.round().max(1.0) as u32,
            pixels.y.round().max(1.0) as u32,
        ];
        let label_scale = ctx.pixels_per_point() * scale.max(1) as f32 * fit;
        let mut renderer = render_state.renderer.write();
        let Some(resources) = renderer.callback_resources.get_mut::<RenderResources>() else {
            return;
        };
        let readback =
            resources
                .renderer
                .render_offscreen(device, &render_state.queue, scene, view, size);
        self.pending_png = Some(PendingPng {
            file_name: format!("lousa-{}-{}-{scale}x.png", self.lesson().id(), view.id),
            readback,
            scene: Arc::clone(scene),
            view: view.clone(),
            label_scale,
        });
    }

    pub(super) fn poll_png(&mut self, ctx: &egui::Context, frame: &eframe::Frame) {
        let Some(pending) = &self.pending_png else {
            return;
        };
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(render_state) = frame.wgpu_render_state() {
            let _ = render_state.device.poll(egui_wgpu::wgpu::PollType::Poll);
        }
        #[cfg(target_arch = "wasm32")]
        let _ = frame;
        match pending.readback.try_take() {
            None => ctx.request_repaint_after(std::time::Duration::from_millis(30)),
            Some(result) => {
                let chip = self.look.palette().chip;
                let saved = result
                    .map_err(|e| e.to_string())
                    .map(|mut picture| {
                        crate::ui::labels::burn(
                            ctx,
                            &mut picture,
                            &pending.view,
                            &pending.scene,
                            pending.label_scale,
                            chip,
                        );
                        picture
                    })
                    .and_then(|picture| picture.encode_png().map_err(|e| e.to_string()))
                    .and_then(|bytes| crate::platform::save_file(&pending.file_name, &bytes));
                self.status = Some(match saved {
                    Ok(place) => format!("{} {place}", tr(self.lang, "png_saved")),
                    Err(e) => format!("{} {e}", tr(self.lang, "png_failed")),
                });
                self.pending_png = None;
            }
        }
    }
}
