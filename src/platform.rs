//! The few things that differ between the browser and the desktop: the link in the address
//! bar, what the device remembers, full screen, the page that embeds the app, and saving a
//! file.

/// What the app asks of the platform it runs on. Every method has a default that does
/// nothing, which is what the desktop ([`Desktop`]) does; the browser's is in `web.rs`.
pub trait Platform {
    /// Writes the current link (e.g. `history.replaceState`).
    fn write(&mut self, _hash: &str) {}

    /// A link the user typed or navigated to since the last call (`hashchange`).
    fn take_external(&mut self) -> Option<String> {
        None
    }

    /// The link to copy for `hash`: the whole address (origin, path and hash) where there is
    /// one, so that it opens the app when pasted; the hash alone otherwise.
    fn full_link(&self, hash: &str) -> String {
        hash.to_owned()
    }

    /// The language the student chose last time, where the platform remembers it.
    fn remembered_language(&self) -> Option<crate::i18n::Language> {
        None
    }

    /// The interface language changed: remember it, and let the page follow (title, `lang`).
    fn language_changed(&mut self, _lang: crate::i18n::Language) {}

    /// A preference kept on the device (theme, text scale), where the platform keeps any.
    fn recall(&self, _key: &str) -> Option<String> {
        None
    }

    /// Keeps a preference on the device.
    fn remember(&mut self, _key: &str, _value: &str) {}

    /// The origin of the page the app is embedded in, allowed to drive it (`None`: the app's
    /// own origin).
    fn set_host(&mut self, _origin: Option<&str>) {}

    /// An exercise was checked: an embedding page is told (for its own records).
    fn exercise_checked(&mut self, _lesson: &str, _exercise: &str, _seed: u32, _correct: bool) {}

    /// Enters or leaves full screen; `false` where the platform cannot (the shell then asks
    /// the window).
    fn set_fullscreen(&mut self, _on: bool) -> bool {
        false
    }
}

/// The desktop (and tests): no address bar, no page, nothing remembered between runs.
pub struct Desktop;

impl Platform for Desktop {}

/// A named moment of the start-up for the browser's performance timeline (`performance.
/// mark`; nothing natively): where the first frame's time goes.
pub fn mark(name: &str) {
    #[cfg(target_arch = "wasm32")]
    if let Some(performance) = web_sys::window().and_then(|w| w.performance()) {
        let _ = performance.mark(name);
    }
    #[cfg(not(target_arch = "wasm32"))]
    let _ = name;
}

/// The page's title in a language.
pub fn page_title(lang: crate::i18n::Language) -> &'static str {
    crate::i18n::tr(lang, "page_title")
}

/// Saves an exported PNG; returns where it went.
#[cfg(not(target_arch = "wasm32"))]
pub fn save_file(file_name: &str, bytes: &[u8]) -> Result<String, String> {
    let dir = std::env::var_os("LOUSA_EXPORT_DIR")
        .map_or_else(|| std::path::PathBuf::from("."), std::path::PathBuf::from);
    let path = dir.join(file_name);
    std::fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path.display().to_string())
}

/// Offers an exported PNG as a download; returns the file name.
#[cfg(target_arch = "wasm32")]
pub fn save_file(file_name: &str, bytes: &[u8]) -> Result<String, String> {
    use wasm_bindgen::JsCast;
    let fail = |e: wasm_bindgen::JsValue| format!("{e:?}");
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("image/png");
    let blob =
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(fail)?
        .dyn_into()
        .map_err(|_| "not an anchor".to_owned())?;
    anchor.set_href(&url);
    anchor.set_download(file_name);
    anchor.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(file_name.to_owned())
}
