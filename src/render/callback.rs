//! The egui paint callback: draw a view offscreen in `prepare`, copy it into egui's pass in
//! `paint` (egui's pass has no depth buffer, and its viewport is clamped when panels scroll).

use std::collections::HashMap;
use std::sync::Arc;

use bytemuck::{Pod, Zeroable};
use egui_wgpu::wgpu;
use wgpu::util::DeviceExt;

use super::sources::Stage;
use super::{SceneRenderer, ViewFrame, ViewResources};
use crate::scene::Scene;

thread_local! {
    static PICTURES_DRAWN: std::cell::Cell<u64> = const { std::cell::Cell::new(0) };
}

/// How many 3D view pictures this thread has drawn, so the web page (and tests) can tell
/// the first frame arrived. Per thread, so that tests running side by side count their own.
pub fn pictures_drawn() -> u64 {
    PICTURES_DRAWN.with(std::cell::Cell::get)
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct CompositeUniform {
    uv_rect: [f32; 4],
}

struct ViewSlot {
    resources: ViewResources,
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    /// The picture size the bind group was made for.
    bound_size: [u32; 2],
}

/// GPU state kept in egui's callback resources.
pub struct RenderResources {
    pub renderer: SceneRenderer,
    views: HashMap<egui::Id, ViewSlot>,
    composite_pipeline: wgpu::RenderPipeline,
    composite_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
}

impl RenderResources {
    /// Installs the renderer into egui-wgpu's callback resources.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let resources = Self::new(&render_state.device, render_state.target_format);
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(resources);
    }

    fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        // One module per stage: see `sources` for why.
        let [vertex_shader, fragment_shader] = [Stage::Vertex, Stage::Fragment].map(|stage| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("lousa composite shader"),
                source: wgpu::ShaderSource::Wgsl(super::sources::composite(stage).into()),
            })
        });
        let composite_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("lousa composite layout"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("lousa composite pipeline layout"),
            bind_group_layouts: &[Some(&composite_layout)],
            immediate_size: 0,
        });
        let composite_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("lousa composite"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &vertex_shader,
                entry_point: Some("vs_composite"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &fragment_shader,
                entry_point: Some("fs_composite"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("lousa composite sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Self {
            renderer: SceneRenderer::new(device),
            views: HashMap::new(),
            composite_pipeline,
            composite_layout,
            sampler,
        }
    }

    /// Starts the compilation of every pipeline the first frame of `views` draws with: a
    /// tiny picture of `scene` through each, one of them composited as on screen, and egui's
    /// own pipeline (see [`super::warm_up`]).
    pub fn warm_up(
        render_state: &egui_wgpu::RenderState,
        scene: &Scene,
        views: &[crate::scene::View],
    ) {
        {
            let mut renderer = render_state.renderer.write();
            if let Some(resources) = renderer.callback_resources.get_mut::<Self>() {
                resources.warm_up_views(
                    &render_state.device,
                    &render_state.queue,
                    render_state.target_format,
                    scene,
                    views,
                );
            }
        }
        super::warm_up::egui_pipeline(render_state);
    }

    /// Draws the views' warm-up pictures, composites the first into a throwaway target of
    /// the screen's format, and submits both.
    fn warm_up_views(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target_format: wgpu::TextureFormat,
        scene: &Scene,
        views: &[crate::scene::View],
    ) {
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("lousa warm-up"),
        });
        let pictures = super::warm_up::record(
            device,
            queue,
            &mut encoder,
            &mut self.renderer,
            scene,
            views,
        );
        let Some(picture) = pictures.first() else {
            return;
        };
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("lousa warm-up composite uniform"),
            contents: bytemuck::bytes_of(&CompositeUniform {
                uv_rect: [0.0, 0.0, 1.0, 1.0],
            }),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let bind_group = composite_bind_group(
            device,
            &self.composite_layout,
            &uniform,
            picture,
            &self.sampler,
        );
        {
            let mut pass = super::warm_up::throwaway_pass(
                device,
                &mut encoder,
                target_format,
                "lousa warm-up composite",
            );
            pass.set_pipeline(&self.composite_pipeline);
            pass.set_bind_group(0, &bind_group, &[]);
            pass.draw(0..3, 0..1);
        }
        queue.submit([encoder.finish()]);
    }

    /// The picture last drawn for a view, with its size (for PNG export).
    pub fn picture(&self, view: egui::Id) -> Option<(&wgpu::Texture, [u32; 2])> {
        self.views
            .get(&view)
            .map(|slot| (&slot.resources.target.resolved, slot.resources.target.size))
    }
}

/// One view to draw this frame.
pub struct ViewCallback {
    pub key: egui::Id,
    pub scene: Arc<Scene>,
    pub frame: ViewFrame,
    /// The view's rectangle in points (unclamped), to map the visible part of the picture.
    pub rect: egui::Rect,
}

impl egui_wgpu::CallbackTrait for ViewCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(resources) = callback_resources.get_mut::<RenderResources>() else {
            return Vec::new();
        };
        let RenderResources {
            renderer,
            views,
            composite_layout,
            sampler,
            ..
        } = resources;
        let slot = views.entry(self.key).or_insert_with(|| {
            let view_resources = ViewResources::new(device, renderer, self.frame.size);
            let uniform = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("lousa composite uniform"),
                size: std::mem::size_of::<CompositeUniform>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let bind_group =
                composite_bind_group(device, composite_layout, &uniform, &view_resources, sampler);
            ViewSlot {
                bound_size: view_resources.target.size,
                resources: view_resources,
                uniform,
                bind_group,
            }
        });
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("lousa view encoder"),
        });
        renderer.render(
            device,
            queue,
            &mut encoder,
            &mut slot.resources,
            &self.scene,
            &self.frame,
        );
        if slot.bound_size != slot.resources.target.size {
            slot.bind_group = composite_bind_group(
                device,
                composite_layout,
                &slot.uniform,
                &slot.resources,
                sampler,
            );
            slot.bound_size = slot.resources.target.size;
        }
        let uniform = CompositeUniform {
            uv_rect: visible_uv_rect(self.rect, screen.pixels_per_point, screen.size_in_pixels),
        };
        queue.write_buffer(&slot.uniform, 0, bytemuck::bytes_of(&uniform));
        PICTURES_DRAWN.with(|n| {
            if n.get() == 0 {
                crate::platform::mark("lousa-first-picture-prepared");
            }
            n.set(n.get() + 1);
        });
        vec![encoder.finish()]
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(resources) = callback_resources.get::<RenderResources>() else {
            return;
        };
        let Some(slot) = resources.views.get(&self.key) else {
            return;
        };
        render_pass.set_pipeline(&resources.composite_pipeline);
        render_pass.set_bind_group(0, &slot.bind_group, &[]);
        render_pass.draw(0..3, 0..1);
    }
}

fn composite_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    uniform: &wgpu::Buffer,
    resources: &ViewResources,
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("lousa composite bind group"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(&resources.target.resolved_view),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: wgpu::BindingResource::Sampler(sampler),
            },
        ],
    })
}

/// The part of the picture that egui's (screen-clamped) viewport shows, as a uv rectangle.
pub fn visible_uv_rect(rect: egui::Rect, pixels_per_point: f32, screen_px: [u32; 2]) -> [f32; 4] {
    let full = egui::Rect::from_min_max(
        (rect.min.to_vec2() * pixels_per_point).round().to_pos2(),
        (rect.max.to_vec2() * pixels_per_point).round().to_pos2(),
    );
    let screen = egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(screen_px[0] as f32, screen_px[1] as f32),
    );
    let shown = full.intersect(screen);
    if full.width() <= 0.0 || full.height() <= 0.0 || shown.width() <= 0.0 || shown.height() <= 0.0
    {
        return [0.0, 0.0, 1.0, 1.0];
    }
    let u = |x: f32| (x - full.min.x) / full.width();
    let v = |y: f32| (y - full.min.y) / full.height();
    [
        u(shown.min.x),
        v(shown.min.y),
        u(shown.max.x),
        v(shown.max.y),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uv_rect_follows_the_clamped_viewport() {
        let rect = egui::Rect::from_min_size(egui::pos2(-50.0, 0.0), egui::vec2(100.0, 100.0));
        assert_eq!(visible_uv_rect(rect, 1.0, [800, 600]), [0.5, 0.0, 1.0, 1.0]);
        let inside = egui::Rect::from_min_size(egui::pos2(10.0, 10.0), egui::vec2(100.0, 50.0));
        assert_eq!(
            visible_uv_rect(inside, 2.0, [800, 600]),
            [0.0, 0.0, 1.0, 1.0]
        );
    }
}
