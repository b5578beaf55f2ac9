//! The native shell: opens the app in a window.

use crate::app::LousaApp;

/// Opens the app (at a link, if given).
pub fn run_app(link: Option<String>) -> Result<(), eframe::Error> {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("Lousa")
            .with_inner_size([1280.0, 820.0])
            .with_min_inner_size([360.0, 480.0]),
        renderer: eframe::Renderer::Wgpu,
        wgpu_options: egui_wgpu::WgpuConfiguration {
            wgpu_setup: crate::render::gpu::wgpu_setup(),
            ..Default::default()
        },
        ..Default::default()
    };
    eframe::run_native(
        "Lousa",
        options,
        Box::new(move |cc| {
            Ok(Box::new(
                LousaApp::new(cc, link.as_deref(), Box::new(crate::platform::Desktop))
                    .with_progress_store(
                        Box::new(crate::exercise::progress::FileStore::for_user()),
                    ),
            ))
        }),
    )
}
