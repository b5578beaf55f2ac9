//! The views' pictures inside egui: each view's paint callback draws its picture offscreen in
//! `prepare` (egui's pass has no depth buffer and no multisampling), into a texture that egui
//! shows as an ordinary image, with its own pipeline.

use std::collections::HashMap;
use std::sync::Arc;

use egui_wgpu::wgpu;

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

struct ViewSlot {
    resources: ViewResources,
    /// The egui texture showing the picture, and the picture size it was made for.
    texture: Option<(egui::TextureId, [u32; 2])>,
}

/// GPU state kept in egui's callback resources.
pub struct RenderResources {
    pub renderer: SceneRenderer,
    views: HashMap<egui::Id, ViewSlot>,
}

impl RenderResources {
    /// Installs the renderer into egui-wgpu's callback resources.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let resources = Self {
            renderer: SceneRenderer::new(&render_state.device),
            views: HashMap::new(),
        };
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(resources);
    }

    /// Starts the compilation of every pipeline the first frame of `views` draws with: a
    /// tiny picture of `scene` through them, and egui's own pipeline, which shows the pictures
    /// (see [`super::warm_up`]).
    pub fn warm_up(
        render_state: &egui_wgpu::RenderState,
        scene: &Scene,
        views: &[crate::scene::View],
    ) {
        {
            let mut renderer = render_state.renderer.write();
            if let Some(resources) = renderer.callback_resources.get_mut::<Self>() {
                resources.warm_up_views(&render_state.device, &render_state.queue, scene, views);
            }
        }
        super::warm_up::egui_pipeline(render_state);
    }

    /// Draws the views' warm-up pictures and submits them.
    fn warm_up_views(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        views: &[crate::scene::View],
    ) {
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("lousa warm-up"),
        });
        let _pictures = super::warm_up::record(
            device,
            queue,
            &mut encoder,
            &mut self.renderer,
            scene,
            views,
        );
        queue.submit([encoder.finish()]);
    }

    /// The picture last drawn for a view, with its size (for PNG export).
    pub fn picture(&self, view: egui::Id) -> Option<(&wgpu::Texture, [u32; 2])> {
        self.views
            .get(&view)
            .map(|slot| (&slot.resources.target.resolved, slot.resources.target.size))
    }

    /// The view's slot, made at `size` if new.
    fn slot(&mut self, device: &wgpu::Device, key: egui::Id, size: [u32; 2]) -> &mut ViewSlot {
        let renderer = &self.renderer;
        self.views.entry(key).or_insert_with(|| ViewSlot {
            resources: ViewResources::new(device, renderer, size),
            texture: None,
        })
    }
}

/// The views' pictures as egui textures: a view shows its picture with egui's own image
/// drawing (no pipeline of ours), and its paint callback draws the picture before egui's pass.
#[derive(Clone)]
pub struct Pictures {
    render_state: egui_wgpu::RenderState,
}

impl Pictures {
    pub fn new(render_state: &egui_wgpu::RenderState) -> Self {
        Self {
            render_state: render_state.clone(),
        }
    }

    /// The egui texture of view `key`'s picture at `size` pixels: made now (or remade, when
    /// the size changed), drawn by the view's [`ViewCallback`] later in this frame. `None`
    /// before [`RenderResources::install`].
    pub fn texture(&self, key: egui::Id, size: [u32; 2]) -> Option<egui::TextureId> {
        let device = &self.render_state.device;
        let mut egui_renderer = self.render_state.renderer.write();
        let (view, known) = {
            let resources = egui_renderer
                .callback_resources
                .get_mut::<RenderResources>()?;
            let slot = resources.slot(device, key, size);
            slot.resources.ensure_size(device, size);
            let size = slot.resources.target.size;
            match slot.texture {
                Some((id, made_for)) if made_for == size => return Some(id),
                known => (
                    slot.resources.target.resolved_view.clone(),
                    known.map(|(id, _)| id),
                ),
            }
        };
        // Linear: the picture has the view's size in pixels, so each pixel samples one texel.
        let filter = wgpu::FilterMode::Linear;
        let id = match known {
            Some(id) => {
                egui_renderer.update_egui_texture_from_wgpu_texture(device, &view, filter, id);
                id
            }
            None => egui_renderer.register_native_texture(device, &view, filter),
        };
        let slot = egui_renderer
            .callback_resources
            .get_mut::<RenderResources>()?
            .views
            .get_mut(&key)?;
        slot.texture = Some((id, slot.resources.target.size));
        Some(id)
    }
}

/// One view to draw this frame: its picture, into the texture that [`Pictures::texture`]
/// gave the view's image.
pub struct ViewCallback {
    pub key: egui::Id,
    pub scene: Arc<Scene>,
    pub frame: ViewFrame,
}

impl egui_wgpu::CallbackTrait for ViewCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(resources) = callback_resources.get_mut::<RenderResources>() else {
            return Vec::new();
        };
        resources.slot(device, self.key, self.frame.size);
        let RenderResources { renderer, views } = resources;
        let Some(slot) = views.get_mut(&self.key) else {
            return Vec::new();
        };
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
        PICTURES_DRAWN.with(|n| {
            if n.get() == 0 {
                crate::platform::mark("lousa-first-picture-prepared");
            }
            n.set(n.get() + 1);
        });
        vec![encoder.finish()]
    }

    /// Nothing: egui draws the picture as an image.
    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        _render_pass: &mut wgpu::RenderPass<'static>,
        _callback_resources: &egui_wgpu::CallbackResources,
    ) {
    }
}
