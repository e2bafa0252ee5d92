//! # nodrift-wasm
//!
//! The `wasm-bindgen` layer of the npm package `nodrift`: a thin, JS-shaped face of the
//! [`nodrift`] core. It has no math of its own; it validates what JS hands it, calls the core,
//! and turns every [`nodrift::Error`] into a thrown JS `Error` whose message names the function
//! and the argument (`"Quat.fromAxisAngle: `axis` has zero length, no direction"`).
//!
//! What it exports (camelCase in JS):
//!
//! - [`Quat`]: a unit-quaternion value class: construction from axis-angle, 24 Euler orders and
//!   matrices; products, interpolation (slerp, nlerp, squad, log / exp / pow), swing-twist.
//! - [`Trs`]: translation, rotation and scale kept apart (the seed's `Pose`), composed to a
//!   matrix on demand; `setRotation` leaves the scale bit-exact.
//! - the seed's "set rotation" strategies on `Float32Array(16)` matrices, clearly named, and
//!   `decompose`: `setRotationNaive` (drifts), `setRotationAndScale`, `setRotationQuantized`,
//!   `orthonormalizeGramSchmidt`.
//! - [`DriftSimulator`]: the seed's drift experiment, stepped in chunks.
//! - batch functions over `Float32Array`s (`composeTrs`, `mulQuats`, `slerpQuats`,
//!   `transformPoints`, `eulerToQuats`, ...) and [`TransformPool`], whose storage lives in
//!   wasm memory, for real work.
//!
//! Conventions: `f32`; column-major matrices (`p' = M p`), the layout of WebGL, three.js
//! `Matrix4.elements` and gl-matrix; quaternions `[x, y, z, w]`; radians; positional Euler
//! angles (the first angle turns about the first axis of the order).
//!
//! Nothing here panics on any input: lengths are checked before indexing, and errors are
//! returned as `JsError` (the release profile aborts on panic, which JS would see as
//! `RuntimeError: unreachable`).

mod batch;
mod drift;
mod matrix;
mod pool;
mod quat;
mod trs;
mod util;

pub use batch::*;
pub use drift::DriftSimulator;
pub use matrix::*;
pub use pool::TransformPool;
pub use quat::Quat;
pub use trs::{Trs, decompose, decompose_polar};

/// The message the bindings give a core error (for the tests: it must equal its `Display`).
#[doc(hidden)]
#[must_use]
pub fn error_message_for_tests(e: &nodrift::Error) -> String {
    util::message(e)
}
