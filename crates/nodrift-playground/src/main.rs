//! Native entry point: `cargo run -p nodrift-playground [-- '#gimbal?order=ZYX']`.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    let hash = std::env::args().nth(1).unwrap_or_default();
    let options = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("nodrift playground")
            .with_inner_size([1400.0, 900.0]),
        depth_buffer: nodrift_playground::DEPTH_BITS,
        ..Default::default()
    };
    eframe::run_native(
        "nodrift playground",
        options,
        Box::new(move |cc| Ok(Box::new(nodrift_playground::PlaygroundApp::new(cc, &hash)))),
    )
}

// On the web the library's exported `start(canvas_id)` is the entry point.
#[cfg(target_arch = "wasm32")]
fn main() {}
