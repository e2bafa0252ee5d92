//! # nodrift playground
//!
//! An eframe app (egui on wgpu) that shows, live, what `nodrift` is for: matrix drift (the
//! seed's experiment), gimbal lock, Euler-angle versus quaternion interpolation, and the
//! conversions between quaternions, axis-angle, Euler angles and matrices.
//!
//! Every number and every orientation on screen comes from the `nodrift` core crate; the
//! playground only builds meshes, cameras and widgets around it.
//!
//! Runs in the browser (`start(canvas_id)`, exported to JS; wgpu on WebGL2, the only web
//! backend compiled in, for size) and natively (`cargo run -p nodrift-playground`).

pub mod app;
pub mod fonts;
pub mod mesh;
pub mod platform;
pub mod render;
pub mod route;
pub mod view3d;
pub mod views;

pub use app::PlaygroundApp;

/// The depth buffer format the app asks eframe for (24 bits).
pub const DEPTH_FORMAT: eframe::wgpu::TextureFormat = eframe::wgpu::TextureFormat::Depth24Plus;

/// Depth bits to request from eframe, matching [`DEPTH_FORMAT`].
pub const DEPTH_BITS: u8 = 24;

#[cfg(target_arch = "wasm32")]
mod web {
    use wasm_bindgen::JsCast as _;
    use wasm_bindgen::prelude::*;

    /// Starts the playground on the `<canvas id=canvas_id>`. Resolves when it runs; rejects
    /// with a message when graphics cannot be initialized (no WebGL2).
    ///
    /// # Errors
    ///
    /// A JS error when the canvas is missing or WebGL2 cannot be initialized.
    #[wasm_bindgen]
    pub async fn start(canvas_id: String) -> Result<(), JsValue> {
        let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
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
            depth_buffer: super::DEPTH_BITS,
            dithering: false,
            ..Default::default()
        };
        let runner = eframe::WebRunner::new();
        runner
            .start(
                canvas,
                options,
                Box::new(move |cc| Ok(Box::new(super::PlaygroundApp::new(cc, &hash)))),
            )
            .await?;
        // Keep the runner alive for the page's lifetime; expose whether it has panicked.
        let check = runner.clone();
        let closure = Closure::<dyn Fn() -> JsValue>::new(move || {
            check
                .panic_summary()
                .map_or(JsValue::NULL, |s| JsValue::from_str(&s.message()))
        });
        if let Some(window) = web_sys::window() {
            let _ = js_sys::Reflect::set(
                &window,
                &JsValue::from_str("__nodriftPanic"),
                closure.as_ref(),
            );
        }
        closure.forget();
        Ok(())
    }
}
