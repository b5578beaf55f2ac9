//! The browser entry: what `web/boot.js` calls. It starts the app on a canvas, exposes the
//! panic state and a frame counter to the page, and keeps the URL hash in sync.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::prelude::*;

use crate::app::LousaApp;
use crate::platform::Platform;

/// Makes WebGL hand the GPU what has been recorded so far (the app's shader warm-up, see
/// `render::warm_up`) now, without waiting for it: a browser may otherwise keep it until
/// the first frame is shown, which then waits for all of it. Nothing happens on WebGPU.
fn submit_now(canvas: &web_sys::HtmlCanvasElement) {
    use web_sys::WebGl2RenderingContext as Gl;
    // The context wgpu made: `getContext` returns it (or nothing on a WebGPU canvas).
    let Some(gl) = canvas
        .get_context("webgl2")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<Gl>().ok())
    else {
        return;
    };
    if let Some(sync) = gl.fence_sync(Gl::SYNC_GPU_COMMANDS_COMPLETE, 0) {
        // A zero timeout: the flush bit submits, nothing waits.
        let _ = gl.client_wait_sync_with_u32(&sync, Gl::SYNC_FLUSH_COMMANDS_BIT, 0);
        gl.delete_sync(Some(&sync));
    }
}

/// The handle the page holds.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the panic hook and the console logger.
    #[wasm_bindgen(constructor)]
    #[expect(clippy::new_without_default)]
    pub fn new() -> Self {
        let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
        Self {
            runner: eframe::WebRunner::new(),
        }
    }

    /// Starts the app on `canvas`, at the link in the address bar.
    pub async fn start(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
        let hash = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        let options = eframe::WebOptions {
            wgpu_options: egui_wgpu::WgpuConfiguration {
                wgpu_setup: crate::render::gpu::wgpu_setup(),
                ..Default::default()
            },
            ..Default::default()
        };
        self.runner
            .start(
                canvas.clone(),
                options,
                Box::new(move |cc| {
                    crate::a11y_web::Mirror::install(&cc.egui_ctx);
                    let coarse = web_sys::window()
                        .and_then(|w| w.match_media("(pointer: coarse)").ok().flatten())
                        .is_some_and(|m| m.matches());
                    crate::ui::viewport::set_coarse_pointer(&cc.egui_ctx, coarse);
                    let platform = WebPlatform::install(cc.egui_ctx.clone());
                    Ok(Box::new(
                        LousaApp::new(cc, Some(&hash), Box::new(platform))
                            .with_progress_store(Box::new(crate::exercise::progress::LocalStore)),
                    ))
                }),
            )
            .await?;
        submit_now(&canvas);
        Ok(())
    }

    /// Whether the app panicked (the page then shows the message instead of a frozen canvas).
    #[wasm_bindgen(js_name = hasPanicked)]
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    #[wasm_bindgen(js_name = panicMessage)]
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }

    #[wasm_bindgen(js_name = panicCallstack)]
    pub fn panic_callstack(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.callstack())
    }

    /// How many 3D view pictures have been drawn (the page's "first frame" signal).
    #[wasm_bindgen(js_name = picturesDrawn)]
    pub fn pictures_drawn(&self) -> f64 {
        crate::render::callback::pictures_drawn() as f64
    }

    /// Times the particles' CPU step in the browser for the link state `state` (the JSON of
    /// `lousa bench particles --json`), for `cargo xtask bench`.
    #[wasm_bindgen(js_name = benchParticles)]
    pub fn bench_particles(&self, state: &str, steps: u32) -> String {
        use crate::lesson::State;
        let mut lesson = crate::lessons::particles::Particles::default();
        let _ = lesson.load_state(state);
        let timing = crate::lessons::particles::bench::time_steps(lesson.config(), steps);
        serde_json::to_string(&timing).unwrap_or_default()
    }

    /// The student's progress as the app keeps it in localStorage (for the browser tests).
    #[wasm_bindgen(js_name = progress)]
    pub fn progress(&self) -> Option<String> {
        use crate::exercise::progress::ProgressStore;
        crate::exercise::progress::LocalStore.load()
    }

    /// Answers the open exercise with JSON (as `lousa exercise --answer` takes it); returns
    /// the verdict as JSON, or the reason it could not be checked.
    #[wasm_bindgen(js_name = answerExercise)]
    pub fn answer_exercise(&self, answer: &str) -> String {
        let Some(mut app) = self.runner.app_mut::<LousaApp>() else {
            return serde_json::json!({ "error": "the app is not running" }).to_string();
        };
        match app.answer_json(answer) {
            Ok(v) => serde_json::json!({ "correct": v.correct, "mistake": v.mistake, "feedback": v.feedback }),
            Err(e) => serde_json::json!({ "error": e }),
        }
        .to_string()
    }

    /// The progress the running app holds (what it read from the device, plus this visit).
    #[wasm_bindgen(js_name = appProgress)]
    pub fn app_progress(&self) -> Option<String> {
        self.runner
            .app_mut::<LousaApp>()
            .map(|app| app.progress().to_json())
    }

    /// What the "Copy link" button copies now (the whole address).
    #[wasm_bindgen(js_name = linkToCopy)]
    pub fn link_to_copy(&self) -> Option<String> {
        self.runner
            .app_mut::<LousaApp>()
            .map(|mut app| app.link_to_copy())
    }

    /// Stops the app.
    pub fn destroy(&self) {
        self.runner.destroy();
    }

    /// Panics on purpose, so the browser tests can check the page's panic message.
    #[wasm_bindgen(js_name = panicForTest)]
    pub fn panic_for_test(&self) {
        panic!("deliberate panic requested by a test");
    }
}

/// The address bar: `history.replaceState` on every change, `hashchange` for edits; and,
/// inside an iframe, the host page's messages (see [`host_message`]).
struct WebPlatform {
    external: Rc<RefCell<Option<String>>>,
    /// The origin allowed to drive the app (`host=`), the app's own when `None`.
    host: Rc<RefCell<Option<String>>>,
    /// The link last written, for `lousa:get`.
    last_link: Rc<RefCell<String>>,
    // Kept alive for as long as the app runs.
    _listener: Option<Closure<dyn FnMut()>>,
    _messages: Option<Closure<dyn FnMut(web_sys::MessageEvent)>>,
}

/// The longest link a host page may send.
const LONGEST_HOST_LINK: usize = 10_000;

impl WebPlatform {
    fn install(ctx: egui::Context) -> Self {
        let external = Rc::new(RefCell::new(None));
        let sink = Rc::clone(&external);
        let repaint = ctx.clone();
        let listener = Closure::<dyn FnMut()>::new(move || {
            let hash = web_sys::window()
                .and_then(|w| w.location().hash().ok())
                .unwrap_or_default();
            *sink.borrow_mut() = Some(hash);
            repaint.request_repaint();
        });
        let installed = web_sys::window().is_some_and(|w| {
            w.add_event_listener_with_callback("hashchange", listener.as_ref().unchecked_ref())
                .is_ok()
        });
        let host = Rc::new(RefCell::new(None));
        let last_link = Rc::new(RefCell::new(String::new()));
        let messages = {
            let (sink, host, last_link) = (
                Rc::clone(&external),
                Rc::clone(&host),
                Rc::clone(&last_link),
            );
            Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |event: web_sys::MessageEvent| {
                if host_message(&event, host.borrow().as_ref(), &last_link.borrow(), &sink) {
                    ctx.request_repaint();
                }
            })
        };
        let listening = web_sys::window().is_some_and(|w| {
            w.add_event_listener_with_callback("message", messages.as_ref().unchecked_ref())
                .is_ok()
        });
        Self {
            external,
            host,
            last_link,
            _listener: installed.then_some(listener),
            _messages: listening.then_some(messages),
        }
    }

    /// The origin a message must come from, and messages to the host go to.
    fn allowed_origin(&self) -> Option<String> {
        allowed_origin(self.host.borrow().as_ref())
    }

    /// Posts `message` to the page that embeds the app, if any, at the allowed origin only.
    fn tell_host(&self, message: &JsValue) {
        let Some(window) = web_sys::window() else {
            return;
        };
        let Ok(Some(parent)) = window.parent() else {
            return;
        };
        if js_sys::Object::is(&parent, &window) {
            return;
        }
        if let Some(origin) = self.allowed_origin() {
            let _ = parent.post_message(message, &origin);
        }
    }
}

fn allowed_origin(host: Option<&String>) -> Option<String> {
    host.cloned()
        .or_else(|| web_sys::window().and_then(|w| w.location().origin().ok()))
}

/// A plain object from string and value pairs.
fn message(fields: &[(&str, JsValue)]) -> JsValue {
    let object = js_sys::Object::new();
    for (key, value) in fields {
        let _ = js_sys::Reflect::set(&object, &JsValue::from_str(key), value);
    }
    object.into()
}

/// A host page's message: `{type: "lousa:set", link}` opens a link, `{type: "lousa:get"}`
/// is answered with `{type: "lousa:state", link}`. Anything else, and anything from an origin
/// other than the allowed one, is ignored. Returns whether the app has something to do.
fn host_message(
    event: &web_sys::MessageEvent,
    host: Option<&String>,
    last_link: &str,
    sink: &RefCell<Option<String>>,
) -> bool {
    if allowed_origin(host).as_deref() != Some(event.origin().as_str()) {
        return false;
    }
    let data = event.data();
    if !data.is_object() {
        return false;
    }
    let field = |name: &str| js_sys::Reflect::get(&data, &JsValue::from_str(name)).ok();
    match field("type").and_then(|t| t.as_string()).as_deref() {
        Some("lousa:set") => {
            let Some(link) = field("link").and_then(|l| l.as_string()) else {
                return false;
            };
            if link.len() > LONGEST_HOST_LINK {
                return false;
            }
            *sink.borrow_mut() = Some(link);
            true
        }
        Some("lousa:get") => {
            let reply = message(&[
                ("type", JsValue::from_str("lousa:state")),
                ("link", JsValue::from_str(last_link)),
            ]);
            // A cross-origin window fails `instanceof Window` here: no checked cast.
            if let Some(source) = event.source() {
                let source: web_sys::Window = source.unchecked_into();
                let _ = source.post_message(&reply, &event.origin());
            }
            false
        }
        _ => false,
    }
}

impl Platform for WebPlatform {
    fn write(&mut self, hash: &str) {
        let Some(window) = web_sys::window() else {
            return;
        };
        if let Ok(history) = window.history() {
            let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(hash));
        }
        hash.clone_into(&mut self.last_link.borrow_mut());
        self.tell_host(&message(&[
            ("type", JsValue::from_str("lousa:state")),
            ("link", JsValue::from_str(hash)),
        ]));
    }

    fn set_host(&mut self, origin: Option<&str>) {
        *self.host.borrow_mut() = origin.map(str::to_owned);
    }

    fn exercise_checked(&mut self, lesson: &str, exercise: &str, seed: u32, correct: bool) {
        self.tell_host(&message(&[
            ("type", JsValue::from_str("lousa:exercise")),
            ("lesson", JsValue::from_str(lesson)),
            ("id", JsValue::from_str(exercise)),
            ("seed", JsValue::from_f64(f64::from(seed))),
            ("correct", JsValue::from_bool(correct)),
        ]));
    }

    fn take_external(&mut self) -> Option<String> {
        self.external.borrow_mut().take()
    }

    fn full_link(&self, hash: &str) -> String {
        let location = web_sys::window().map(|w| w.location());
        let part = |f: fn(&web_sys::Location) -> Result<String, JsValue>| {
            location
                .as_ref()
                .and_then(|l| f(l).ok())
                .unwrap_or_default()
        };
        format!(
            "{}{}{}{hash}",
            part(web_sys::Location::origin),
            part(web_sys::Location::pathname),
            part(web_sys::Location::search)
        )
    }

    fn remembered_language(&self) -> Option<crate::i18n::Language> {
        crate::i18n::Language::from_code(&self.recall(LANGUAGE_STORAGE_KEY)?)
    }

    fn recall(&self, key: &str) -> Option<String> {
        let storage = web_sys::window()?.local_storage().ok()??;
        storage.get_item(key).ok()?
    }

    fn remember(&mut self, key: &str, value: &str) {
        if let Some(storage) = web_sys::window().and_then(|w| w.local_storage().ok().flatten()) {
            let _ = storage.set_item(key, value);
        }
    }

    fn set_fullscreen(&mut self, on: bool) -> bool {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return false;
        };
        // Pressed again while full screen: leave it (the page knows, the app may not).
        if document.fullscreen_element().is_some() {
            document.exit_fullscreen();
        } else if on {
            if let Some(root) = document.document_element() {
                let _ = root.request_fullscreen();
            }
        }
        true
    }

    fn language_changed(&mut self, lang: crate::i18n::Language) {
        let Some(window) = web_sys::window() else {
            return;
        };
        if let Some(storage) = window.local_storage().ok().flatten() {
            let _ = storage.set_item(LANGUAGE_STORAGE_KEY, lang.code());
        }
        if let Some(document) = window.document() {
            document.set_title(crate::platform::page_title(lang));
            if let Some(html) = document.document_element() {
                let _ = html.set_attribute("lang", lang.html_code());
            }
        }
    }
}

/// Where the browser keeps the student's language.
const LANGUAGE_STORAGE_KEY: &str = "lousa.lang";
