//! The seed's "set rotation" strategies on column-major `Float32Array(16)` matrices.

use nodrift::matrix;
use wasm_bindgen::prelude::*;

use crate::quat::Quat;
use crate::util::{err, f32s, finite, mat4, mat4_in_place, vec3};

/// The seed's first listing, in place on the column-major matrix `m` (`Float32Array(16)`):
/// read the scale from the column lengths, build the 3x3 from `rotation`, rescale it, write it
/// back. Translation and bottom row are kept.
///
/// **This drifts**: the scale read back carries a rounding error that the next call reads
/// again, so repeated calls slowly grow or shrink the object (the seed's table: 1e-5 after
/// about 200 frames), and a reflection is lost. Kept, clearly named, for comparison; use
/// `Trs.setRotation` or `setRotationAndScale`.
///
/// @throws {Error} unless `m` is a `Float32Array` of 16 finite values.
#[wasm_bindgen(js_name = setRotationNaive)]
pub fn set_rotation_naive(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] m: &JsValue,
    rotation: &Quat,
) -> Result<(), JsError> {
    mat4_in_place("setRotationNaive", m, |mat| {
        matrix::set_rotation_naive(mat, rotation.0);
        Ok(())
    })
}

/// The seed's second listing, in place on `m`: set the upper 3x3 to `rotation` times the
/// given scale `(sx, sy, sz)`, which the caller keeps. Drift-free: nothing is read back.
///
/// @throws {Error} unless `m` has 16 finite values; for a non-finite scale.
#[wasm_bindgen(js_name = setRotationAndScale)]
pub fn set_rotation_and_scale(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] m: &JsValue,
    rotation: &Quat,
    sx: f32,
    sy: f32,
    sz: f32,
) -> Result<(), JsError> {
    const F: &str = "setRotationAndScale";
    let s = crate::util::xyz(F, "scale", sx, sy, sz)?;
    mat4_in_place(F, m, |mat| {
        matrix::set_rotation_and_scale(mat, rotation.0, s);
        Ok(())
    })
}

/// The seed's quantized-scale fix, in place on `m`: like `setRotationNaive`, but the scale
/// read back is snapped to a multiple of `grid` (say `1 / 1024`) first, so one frame's
/// rounding cannot move it and it never drifts. Scales can then only take grid values.
///
/// @throws {Error} unless `m` has 16 finite values; unless `grid` is finite and > 0.
#[wasm_bindgen(js_name = setRotationQuantized)]
pub fn set_rotation_quantized(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] m: &JsValue,
    rotation: &Quat,
    grid: f32,
) -> Result<(), JsError> {
    mat4_in_place("setRotationQuantized", m, |mat| {
        matrix::set_rotation_quantized(mat, rotation.0, grid)
    })
}

/// Gram-Schmidt re-orthonormalization of the rotation in the upper 3x3 of `m`, in place,
/// keeping each column's length (so it fixes orthogonality, **not** scale drift). Computed in
/// f64; x is kept, then the xy plane.
///
/// @throws {Error} unless `m` has 16 finite values; for dependent (singular) columns.
#[wasm_bindgen(js_name = orthonormalizeGramSchmidt)]
pub fn orthonormalize_gram_schmidt(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] m: &JsValue,
) -> Result<(), JsError> {
    mat4_in_place(
        "orthonormalizeGramSchmidt",
        m,
        matrix::orthonormalize_gram_schmidt,
    )
}

/// The scale as the naive strategy reads it: the lengths of the three columns of the upper 3x3
/// of `m`, as a new `Float32Array(3)` (never negative).
///
/// @throws {Error} unless `m` has 16 finite values.
#[wasm_bindgen(js_name = scaleOf)]
pub fn scale_of(m: &[f32]) -> Result<js_sys::Float32Array, JsError> {
    Ok(f32s(
        &matrix::scale_of(&mat4("scaleOf", "m", m)?).to_array(),
    ))
}

/// How far the upper 3x3 of `m` is from rotation times scale: the largest |cos| of the angle
/// between two columns (0 orthogonal, 1 parallel).
///
/// @throws {Error} unless `m` has 16 finite values.
#[wasm_bindgen(js_name = orthogonalityError)]
pub fn orthogonality_error(m: &[f32]) -> Result<f32, JsError> {
    Ok(matrix::orthogonality_error(&mat4(
        "orthogonalityError",
        "m",
        m,
    )?))
}

/// `scale` (an array of 3) with each component snapped to the nearest non-zero multiple of
/// `grid`, as `setRotationQuantized` does; a new `Float32Array(3)`.
///
/// @throws {Error} unless `scale` has 3 finite values; unless `grid` is finite and > 0.
#[wasm_bindgen(js_name = quantizeScale)]
pub fn quantize_scale(scale: &[f32], grid: f32) -> Result<js_sys::Float32Array, JsError> {
    const F: &str = "quantizeScale";
    let s = vec3(F, "scale", scale)?;
    let g = finite(F, "grid", grid)?;
    matrix::quantize_scale(s, g)
        .map(|s| f32s(&s.to_array()))
        .map_err(err(F))
}
