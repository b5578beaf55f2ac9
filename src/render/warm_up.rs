//! Shader warm-up: one tiny picture drawn with every pipeline the first frame uses, while
//! the app starts.
//!
//! A browser without a GPU (or a driver that compiles lazily) turns a pipeline into machine
//! code the first time something is drawn with it, in the GPU process, and the first frame
//! waits for all of that. Drawing an 8 × 8 picture with each pipeline as soon as they exist
//! hands that work to the GPU process early, where it runs beside the app's first layout of
//! the page instead of after it. The picture itself is thrown away.

use egui_wgpu::wgpu;

use super::{SceneRenderer, ViewFrame, ViewResources};
use crate::scene::{Scene, View};

/// The warm-up pictures' side in pixels: big enough that every draw covers a pixel.
const SIDE: u32 = 8;

/// Records a tiny picture of `scene` through the first of `views` and through each other one
/// that draws with a pipeline the ones before did not, into `encoder` (the caller submits
/// it): the renderer makes, and the GPU compiles, exactly the pipelines these views draw
/// with. Returns the pictures (to keep them alive until the work is submitted).
pub fn record(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    encoder: &mut wgpu::CommandEncoder,
    renderer: &mut SceneRenderer,
    scene: &Scene,
    views: &[View],
) -> Vec<ViewResources> {
    let size = [SIDE, SIDE];
    let mut pictures = Vec::new();
    for view in views {
        let frame = ViewFrame::new(view, size);
        if !pictures.is_empty() && !renderer.would_make_pipelines(scene, &frame) {
            continue;
        }
        let mut resources = ViewResources::new(device, renderer, size);
        renderer.render(device, queue, encoder, &mut resources, scene, &frame);
        pictures.push(resources);
    }
    pictures
}

/// A render pass clearing a throwaway `SIDE × SIDE` texture of `format` (the screen's),
/// to draw into as if it were the screen.
fn throwaway_pass<'e>(
    device: &wgpu::Device,
    encoder: &'e mut wgpu::CommandEncoder,
    format: wgpu::TextureFormat,
    label: &str,
) -> wgpu::RenderPass<'e> {
    let view = device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some("lousa warm-up target"),
            size: wgpu::Extent3d {
                width: SIDE,
                height: SIDE,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        })
        .create_view(&wgpu::TextureViewDescriptor::default());
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: &view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// Draws a white square with egui's own pipeline into a throwaway target of the screen's
/// format, so that its compilation starts early too.
pub fn egui_pipeline(render_state: &egui_wgpu::RenderState) {
    let device = &render_state.device;
    let queue = &render_state.queue;
    let texture = egui::TextureId::User(u64::MAX);
    let square = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::Vec2::splat(SIDE as f32));
    let mut mesh = egui::Mesh::with_texture(texture);
    mesh.add_rect_with_uv(
        square,
        egui::Rect::from_min_max(egui::Pos2::ZERO, egui::pos2(1.0, 1.0)),
        egui::Color32::WHITE,
    );
    let primitives = [egui::ClippedPrimitive {
        clip_rect: square,
        primitive: egui::epaint::Primitive::Mesh(mesh),
    }];
    let screen = egui_wgpu::ScreenDescriptor {
        size_in_pixels: [SIDE, SIDE],
        pixels_per_point: 1.0,
    };
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
        label: Some("lousa egui warm-up"),
    });
    let mut renderer = render_state.renderer.write();
    renderer.update_texture(
        device,
        queue,
        texture,
        &egui::epaint::ImageDelta::full(
            egui::ColorImage::new([1, 1], vec![egui::Color32::WHITE]),
            egui::TextureOptions::LINEAR,
        ),
    );
    let mut commands = renderer.update_buffers(device, queue, &mut encoder, &primitives, &screen);
    {
        let mut pass = throwaway_pass(
            device,
            &mut encoder,
            render_state.target_format,
            "lousa egui warm-up",
        )
        .forget_lifetime();
        renderer.render(&mut pass, &primitives, &screen);
    }
    commands.push(encoder.finish());
    queue.submit(commands);
    // After the submission: freeing destroys the texture at once.
    renderer.free_texture(&texture);
}
