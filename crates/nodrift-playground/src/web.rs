//! The browser entry, in the shape of egui's web demo: the page makes a [`WebHandle`], starts
//! it on a canvas and keeps it; it asks the handle whether the app has panicked. Nothing is put
//! on `window` from here except the app's own test hook (`platform.rs`).

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// The running playground, for the page: `new WebHandle()`, `await handle.start(canvasId)`,
/// `handle.stop()`, `handle.hasPanicked()`, `handle.panicMessage()`.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

impl Default for WebHandle {
    fn default() -> Self {
        Self::new()
    }
}

#[wasm_bindgen]
impl WebHandle {
    /// A handle that is not running yet. Installs the console logger (warnings and errors).
    #[wasm_bindgen(constructor)]
    #[must_use]
    pub fn new() -> Self {
        let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
        Self {
            runner: eframe::WebRunner::new(),
        }
    }

    /// Starts the playground on the `<canvas id=canvas_id>`, with the view and parameters of
    /// the page's URL hash. Resolves when it runs.
    ///
    /// # Errors
    ///
    /// A JS error when the canvas is missing or WebGL2 cannot be initialized.
    pub async fn start(&self, canvas_id: String) -> Result<(), JsValue> {
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or_else(|| JsValue::from_str("no document"))?;
        let canvas = document
            .get_element_by_id(&canvas_id)
            .ok_or_else(|| JsValue::from_str(&format!("no element with id {canvas_id:?}")))?
            .dyn_into::<web_sys::HtmlCanvasElement>()
            .map_err(|_| JsValue::from_str(&format!("#{canvas_id} is not a <canvas>")))?;
        let hash = web_sys::window()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        // No dithering: it costs fill rate (software WebGL is fill-bound) and the UI has no
        // gradients to band.
        let options = eframe::WebOptions {
            depth_buffer: crate::DEPTH_BITS,
            dithering: false,
            ..Default::default()
        };
        self.runner
            .start(
                canvas,
                options,
                Box::new(move |cc| Ok(Box::new(crate::PlaygroundApp::new(cc, &hash)))),
            )
            .await
    }

    /// Stops the app and releases its canvas and event handlers.
    pub fn stop(&self) {
        self.runner.destroy();
    }

    /// Whether the app has panicked (it then draws no more frames).
    #[wasm_bindgen(js_name = hasPanicked)]
    #[must_use]
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic's message, if the app has panicked.
    #[wasm_bindgen(js_name = panicMessage)]
    #[must_use]
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }
}
