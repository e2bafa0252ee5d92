//! # nodrift playground
//!
//! An eframe app (egui on wgpu) that shows, live, what `nodrift` is for: matrix drift (the
//! seed's experiment), gimbal lock, Euler-angle versus quaternion interpolation, the
//! conversions between quaternions, axis-angle, Euler angles and matrices, and a
//! `TransformTree` far from the origin (f32 world matrices against anchored ones).
//!
//! Every number and every orientation on screen comes from the `nodrift` core crate; the
//! playground only builds meshes, cameras and widgets around it.
//!
//! Runs in the browser (the exported `WebHandle`: `new WebHandle()`, `await
//! handle.start(canvasId)`; wgpu on WebGL2, the only web backend compiled in, for size) and
//! natively (`cargo run -p nodrift-playground`).
//!
//! Where things are:
//!
//! - `views/`: the five views, each a `views::View` (state, URL parameters, widgets), and
//!   the per-frame `ViewContext` the shell hands them; `views/common.rs` for shared helpers;
//! - `scene/`: what the 3D viewports draw (`mod.rs`), the meshes (`mesh.rs`), and the wgpu
//!   renderer (`gpu.rs` and `scene.wgsl`);
//! - `view3d.rs`: the orbit camera and viewport plumbing; `route.rs`: the URL hash;
//!   `input.rs`: the one set of input checks (limits, parsing, lossless number text) that the
//!   URL, the widgets and the paste box share;
//!   `fonts.rs`: the one font;
//! - with the `app` feature (the default): `app.rs` (the shell: tabs, hash sync, test hook),
//!   `platform.rs` (URL, clock and test hook on the web and natively), `web.rs` (the browser
//!   entry).
//!
//! Without the `app` feature the crate builds on plain egui, with no eframe, wgpu or winit:
//! that is what the unit tests use (`cargo test -p nodrift-playground --lib
//! --no-default-features`).

// Without the shell nothing reads what only it and the GPU code read (scene buffers, tab
// titles, ...): the test build does not need to hear about it.
#![cfg_attr(not(feature = "app"), allow(dead_code))]

mod fonts;
mod input;
mod route;
mod scene;
mod style;
mod view3d;
mod views;

#[cfg(feature = "app")]
mod app;
#[cfg(feature = "app")]
mod platform;
#[cfg(all(feature = "app", target_arch = "wasm32"))]
mod web;

#[cfg(feature = "app")]
pub use app::PlaygroundApp;
#[cfg(feature = "app")]
pub use scene::gpu::DEPTH_BITS;
