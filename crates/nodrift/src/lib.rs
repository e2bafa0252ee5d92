//! # nodrift
//!
//! Drift-free rotation and transform math on [`glam`]: quaternions done right, all 24 Euler
//! orders with extraction that survives gimbal lock, interpolation (slerp, nlerp, squad,
//! log/exp/pow, swing-twist), transforms that keep translation, rotation and scale apart
//! ([`trs::Trs`]), the classic 4x4 "set rotation" strategies side by side ([`matrix`]), and a
//! deterministic simulator of the matrix drift they suffer ([`drift`]), and scene hierarchies
//! updated in one call, in `f64`, with dirty tracking ([`tree::TransformTree`]).
//!
//! Conventions, shared with WebGL, three.js and gl-matrix:
//! - `f32` everywhere in the API; some functions compute in `f64` inside where accuracy needs it.
//! - Matrices are column-major and act on column vectors (`p' = M p`).
//! - Quaternions are `[x, y, z, w]`; rotations are unit quaternions, `v' = q v q^-1`.
//! - Angles are radians.
//!
//! ```
//! use nodrift::glam::Vec3;
//! use nodrift::{euler::EulerOrder, quat};
//!
//! let order: EulerOrder = "ZYX".parse()?;
//! let q = nodrift::euler::from_euler(order, 0.3, 1.2, -0.4);
//! let [yaw, pitch, roll] = nodrift::euler::to_euler(order, q)?;
//! assert!((yaw - 0.3).abs() < 1e-6 && (pitch - 1.2).abs() < 1e-6 && (roll + 0.4).abs() < 1e-6);
//! let v = quat::rotate_vec3(q, Vec3::X)?;
//! assert!((v.length() - 1.0).abs() < 1e-6);
//! # Ok::<(), nodrift::Error>(())
//! ```

pub use glam;

pub mod batch;
pub mod drift;
pub mod error;
pub mod euler;
mod fmath;
pub mod interp;
pub mod matrix;
pub mod quat;
pub mod tree;
pub mod trs;

pub use error::{Error, Result};

#[cfg(all(test, target_family = "wasm"))]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// The README's Rust example, compiled and run by `cargo test` so that it stays true.
#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
