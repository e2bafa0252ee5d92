//! The little the app needs from its host: the URL hash, a clock, and (on the web) the
//! read-only test hook `window.__nodrift`.

/// What the test hook publishes.
// Natively there is no page to publish to: nothing reads the fields there.
#[cfg_attr(not(target_arch = "wasm32"), allow(dead_code))]
pub(crate) struct Hook<'a> {
    /// Current tab key.
    pub(crate) tab: &'static str,
    /// Frames the app has drawn.
    pub(crate) frames: u64,
    /// Frames the drift simulator has run.
    pub(crate) frames_simulated: u64,
    /// Smoothed interval between frames, ms.
    pub(crate) frame_ms: f32,
    /// Worst interval of the last 120 frames, ms.
    pub(crate) worst_frame_ms: f32,
    /// Smoothed CPU time per frame, ms.
    pub(crate) cpu_ms: f32,
    /// The wgpu backend.
    pub(crate) backend: &'a str,
    /// Whether 3D is drawn.
    pub(crate) has_3d: bool,
    /// Named widget rectangles (points = CSS pixels relative to the canvas).
    pub(crate) widgets: &'a [(String, egui::Rect)],
    /// The last text an export button copied.
    pub(crate) copied: Option<&'a str>,
    /// The URL hash, when it is the canonical link of what is shown; `None` while the app
    /// has not written that yet (a change waits up to 0.3 s), so a test waits for exactly this
    /// instead of for the address to stop changing.
    pub(crate) hash: Option<&'a str>,
    /// A few numbers describing the current view's state.
    pub(crate) state: &'a [(&'static str, f64)],
}

#[cfg(target_arch = "wasm32")]
mod imp {
    use super::Hook;
    use wasm_bindgen::{JsCast as _, JsValue};

    /// The page's address without its hash, for "copy link".
    pub(crate) fn page_url() -> String {
        web_sys::window()
            .and_then(|w| w.location().href().ok())
            .map(|h| h.split('#').next().unwrap_or_default().to_owned())
            .unwrap_or_default()
    }

    /// Downloads `text` as the file `name`, through a `data:` link clicked once (no Blob or
    /// URL objects to create and revoke, and no web-sys features beyond the page's own).
    fn download(name: &str, text: &str) {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let Ok(a) = document.create_element("a") else {
            return;
        };
        let data = String::from(js_sys::encode_uri_component(text));
        let _ = a.set_attribute("href", &format!("data:text/csv;charset=utf-8,{data}"));
        let _ = a.set_attribute("download", name);
        if let Ok(a) = a.dyn_into::<web_sys::HtmlElement>() {
            a.click();
        }
    }

    /// How the views download files here.
    pub(crate) const DOWNLOAD: Option<fn(&str, &str)> = Some(download);

    /// The URL hash (`#...`), or `None` where there is no URL.
    pub(crate) fn read_hash() -> Option<String> {
        web_sys::window()?.location().hash().ok()
    }

    /// Replaces the URL hash without adding a history entry.
    pub(crate) fn write_hash(hash: &str) {
        if let Some(window) = web_sys::window()
            && let Ok(history) = window.history()
        {
            let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(hash));
        }
    }

    /// Milliseconds from an arbitrary start, with sub-millisecond resolution where available.
    pub(crate) fn now_ms() -> f64 {
        web_sys::window()
            .and_then(|w| w.performance())
            .map_or_else(js_sys::Date::now, |p| p.now())
    }

    fn set(obj: &js_sys::Object, key: &str, value: impl Into<JsValue>) {
        let _ = js_sys::Reflect::set(obj, &JsValue::from_str(key), &value.into());
    }

    /// Publishes the test hook (`window.__nodrift`, a frozen object).
    pub(crate) fn publish_hook(hook: &Hook<'_>) {
        let Some(window) = web_sys::window() else {
            return;
        };
        let obj = js_sys::Object::new();
        set(&obj, "tab", hook.tab);
        set(&obj, "frames", hook.frames as f64);
        set(&obj, "framesSimulated", hook.frames_simulated as f64);
        set(&obj, "frameMs", f64::from(hook.frame_ms));
        set(&obj, "worstFrameMs", f64::from(hook.worst_frame_ms));
        set(&obj, "cpuMs", f64::from(hook.cpu_ms));
        set(&obj, "backend", hook.backend);
        set(&obj, "has3d", hook.has_3d);
        let widgets = js_sys::Object::new();
        for (name, r) in hook.widgets {
            let arr = js_sys::Array::new();
            for v in [r.min.x, r.min.y, r.width(), r.height()] {
                arr.push(&JsValue::from_f64(f64::from(v)));
            }
            set(&widgets, name, arr);
        }
        set(&obj, "widgets", widgets);
        if let Some(copied) = hook.copied {
            set(&obj, "lastCopy", copied);
        }
        if let Some(hash) = hook.hash {
            set(&obj, "hash", hash);
        }
        let state = js_sys::Object::new();
        for (k, v) in hook.state {
            set(&state, k, *v);
        }
        set(&obj, "state", state);
        let _ = js_sys::Object::freeze(&obj);
        set(&window, "__nodrift", obj);
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    use super::Hook;
    use std::sync::OnceLock;
    use std::time::Instant;

    /// The URL hash (`#...`), or `None` where there is no URL.
    pub(crate) fn read_hash() -> Option<String> {
        None
    }

    /// The page's address without its hash: none natively.
    pub(crate) fn page_url() -> String {
        String::new()
    }

    /// Natively there is nowhere to download to: the views show no download buttons.
    pub(crate) const DOWNLOAD: Option<fn(&str, &str)> = None;

    /// Replaces the URL hash without adding a history entry.
    pub(crate) fn write_hash(_hash: &str) {}

    /// Milliseconds from an arbitrary start, with sub-millisecond resolution where available.
    pub(crate) fn now_ms() -> f64 {
        static START: OnceLock<Instant> = OnceLock::new();
        START.get_or_init(Instant::now).elapsed().as_secs_f64() * 1000.0
    }

    /// Publishes the test hook (`window.__nodrift`, a frozen object).
    pub(crate) fn publish_hook(_hook: &Hook<'_>) {}
}

pub(crate) use imp::{DOWNLOAD, now_ms, page_url, publish_hook, read_hash, write_hash};
