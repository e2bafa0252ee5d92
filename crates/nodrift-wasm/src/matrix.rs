//! The seed's "set rotation" strategies on a 4x4 matrix.
//!
//! JS writes the matrix (16 numbers, column-major) to the operand area; the changed matrix
//! comes back in the output area, and JS writes it to the user's array only on success.

use nodrift::glam::{Mat4, Quat, Vec3};
use nodrift::{Error, matrix};
use wasm_bindgen::prelude::*;

use crate::io::{fail, finite_quat, fits, in_mat4, put, ret_mat4, ret_vec3, v3};

/// The matrix in the operand area, when all 16 entries are finite.
pub(crate) fn finite_mat4() -> nodrift::Result<Mat4> {
    let m = in_mat4();
    if m.is_finite() {
        Ok(m)
    } else {
        Err(Error::NonFinite { arg: "m" })
    }
}

/// The operand matrix and a finite rotation.
fn with_rotation(x: f32, y: f32, z: f32, w: f32) -> nodrift::Result<(Mat4, Quat)> {
    Ok((
        finite_mat4()?,
        finite_quat("rotation", Quat::from_xyzw(x, y, z, w))?,
    ))
}

/// The seed's naive set-rotation (reads the scale back: drifts).
#[wasm_bindgen]
#[must_use]
pub fn matrix_set_rotation_naive(x: f32, y: f32, z: f32, w: f32) -> u32 {
    ret_mat4(with_rotation(x, y, z, w).and_then(|(mut m, q)| {
        matrix::set_rotation_naive(&mut m, q);
        fits("m", m)
    }))
}

/// The seed's set-rotation-and-scale.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn matrix_set_rotation_and_scale(
    x: f32,
    y: f32,
    z: f32,
    w: f32,
    sx: f32,
    sy: f32,
    sz: f32,
) -> u32 {
    ret_mat4(with_rotation(x, y, z, w).and_then(|(mut m, q)| {
        matrix::set_rotation_and_scale(&mut m, q, v3("scale", sx, sy, sz)?);
        fits("scale", m)
    }))
}

/// The quantized-scale set-rotation.
#[wasm_bindgen]
#[must_use]
pub fn matrix_set_rotation_quantized(x: f32, y: f32, z: f32, w: f32, grid: f32) -> u32 {
    ret_mat4(with_rotation(x, y, z, w).and_then(|(mut m, q)| {
        matrix::set_rotation_quantized(&mut m, q, grid)?;
        fits("m", m)
    }))
}

/// Gram-Schmidt re-orthonormalization.
#[wasm_bindgen]
#[must_use]
pub fn matrix_orthonormalize() -> u32 {
    ret_mat4(finite_mat4().and_then(|mut m| {
        matrix::orthonormalize_gram_schmidt(&mut m)?;
        Ok(m)
    }))
}

/// The column lengths of the upper 3x3.
#[wasm_bindgen]
#[must_use]
pub fn matrix_scale_of() -> u32 {
    ret_vec3(finite_mat4().and_then(|m| {
        let s = matrix::scale_of(&m);
        if s.is_finite() {
            Ok(s)
        } else {
            Err(Error::OutOfRange {
                arg: "m",
                expected: "columns whose lengths fit in f32 (below about 3.4e38)",
            })
        }
    }))
}

/// The largest |cos| between two columns.
#[wasm_bindgen]
#[must_use]
pub fn matrix_orthogonality_error() -> u32 {
    match finite_mat4() {
        Ok(m) => {
            put(&[matrix::orthogonality_error(&m)]);
            0
        }
        Err(e) => fail(e),
    }
}

/// A scale snapped to the grid.
#[wasm_bindgen]
#[must_use]
pub fn matrix_quantize_scale(sx: f32, sy: f32, sz: f32, grid: f32) -> u32 {
    ret_vec3(v3("scale", sx, sy, sz).and_then(|s: Vec3| matrix::quantize_scale(s, grid)))
}
