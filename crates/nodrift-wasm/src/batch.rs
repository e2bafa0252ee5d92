//! Batch functions: one call for many rotations and transforms, on `Float32Array`s.
//!
//! The layout is that of `nodrift::batch` (packed arrays of one kind each: quaternions
//! `x y z w`, vectors `x y z`, column-major 4x4 matrices), which is also what three.js
//! `InstancedMesh.instanceMatrix.array` and WebGL instance buffers hold. The output array
//! comes first, as in gl-matrix; it must be a `Float32Array` and may be the same array as
//! an input. On error `out` is left unchanged.

use nodrift::batch;
use wasm_bindgen::prelude::*;

use crate::util::{finite, parse_order, with_out};

/// Composes `n` transforms into column-major 4x4 matrices:
/// `out[16i..16i+16] = T(translations[i]) * R(rotations[i]) * S(scales[i])`, the matrix of
/// `Trs.toMat4` (and of gl-matrix `mat4.fromRotationTranslationScale`, three.js
/// `Matrix4.compose`). `n = rotations.length / 4`; `translations` and `scales` hold `3n`
/// floats and `out` `16n`. Rotations are used as given (unit expected); values are not
/// checked (NaN in, NaN out).
///
/// @throws {Error} naming the array whose length does not fit.
#[wasm_bindgen(js_name = composeTrs)]
pub fn compose_trs(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    translations: &[f32],
    rotations: &[f32],
    scales: &[f32],
) -> Result<(), JsError> {
    with_out("composeTrs", out, |out| {
        batch::compose_trs(translations, rotations, scales, out)
    })
}

/// Multiplies `n` pairs of quaternions: `out[i] = a[i] * b[i]` (first `b[i]`, then `a[i]`),
/// the exact product, not renormalized (see `normalizeQuats`). `n = a.length / 4`.
///
/// @throws {Error} naming the array whose length does not fit.
#[wasm_bindgen(js_name = mulQuats)]
pub fn mul_quats(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    a: &[f32],
    b: &[f32],
) -> Result<(), JsError> {
    with_out("mulQuats", out, |out| batch::mul_quats(a, b, out))
}

/// Multiplies `n` pairs of column-major 4x4 matrices: `out[i] = a[i] * b[i]` (as gl-matrix
/// `mat4.multiply`; e.g. world = parent world * local). `n = a.length / 16`.
///
/// @throws {Error} naming the array whose length does not fit.
#[wasm_bindgen(js_name = mulMat4s)]
pub fn mul_mat4s(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    a: &[f32],
    b: &[f32],
) -> Result<(), JsError> {
    with_out("mulMat4s", out, |out| batch::mul_mat4s(a, b, out))
}

/// Slerps `n` pairs at one parameter: `out[i] = slerp(a[i], b[i], t)` along the shorter arc,
/// within 1e-6 rad of the exact slerp (worst measured 2.3e-7), also for nearly identical and
/// nearly opposite pairs; inputs need not be unit, results are. For `t` in `[0, 1]` the
/// weights are polynomials (Eberly's series, no trigonometry); other `t` use the f64 slerp.
/// `n = a.length / 4`.
///
/// @throws {Error} naming the array whose length does not fit, for a non-finite `t`, or for
/// a zero or non-finite quaternion.
#[wasm_bindgen(js_name = slerpQuats)]
pub fn slerp_quats(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    a: &[f32],
    b: &[f32],
    t: f32,
) -> Result<(), JsError> {
    const F: &str = "slerpQuats";
    let t = finite(F, "t", t)?;
    with_out(F, out, |out| batch::slerp_quats(a, b, t, out))
}

/// Slerps `n` pairs, each at its own parameter: `out[i] = slerp(a[i], b[i], t[i])`.
/// `n = a.length / 4`; `t` holds `n` floats.
///
/// @throws {Error} as `slerpQuats`.
#[wasm_bindgen(js_name = slerpQuatsEach)]
pub fn slerp_quats_each(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    a: &[f32],
    b: &[f32],
    t: &[f32],
) -> Result<(), JsError> {
    with_out("slerpQuatsEach", out, |out| {
        batch::slerp_quats_each(a, b, t, out)
    })
}

/// Transforms `n` points by one column-major 4x4 `matrix` (`w = 1`): `out[i] = M p[i]`,
/// divided by `w` when the matrix is projective (as gl-matrix `vec3.transformMat4` and
/// three.js `Vector3.applyMatrix4`). `n = points.length / 3`.
///
/// @throws {Error} naming the array whose length does not fit.
#[wasm_bindgen(js_name = transformPoints)]
pub fn transform_points(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    matrix: &[f32],
    points: &[f32],
) -> Result<(), JsError> {
    with_out("transformPoints", out, |out| {
        batch::transform_points(matrix, points, out)
    })
}

/// Rotates `n` vectors, each by its own quaternion: `out[i] = q[i] v[i] q[i]^-1`.
/// `n = rotations.length / 4`; `vectors` and `out` hold `3n` floats.
///
/// @throws {Error} naming the array whose length does not fit.
#[wasm_bindgen(js_name = rotateVec3s)]
pub fn rotate_vec3s(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    rotations: &[f32],
    vectors: &[f32],
) -> Result<(), JsError> {
    with_out("rotateVec3s", out, |out| {
        batch::rotate_vec3s(rotations, vectors, out)
    })
}

/// Converts `n` triples of Euler angles (radians, positional: see `Quat.fromEuler`) in
/// `order` into quaternions. `n = angles.length / 3`; `out` holds `4n` floats.
///
/// @throws {Error} for an unknown order, or naming the array whose length does not fit.
#[wasm_bindgen(js_name = eulerToQuats)]
pub fn euler_to_quats(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    angles: &[f32],
    #[wasm_bindgen(unchecked_param_type = "EulerOrder")] order: &str,
) -> Result<(), JsError> {
    const F: &str = "eulerToQuats";
    let o = parse_order(F, order)?;
    with_out(F, out, |out| batch::from_euler(o, angles, out))
}

/// Converts `n` quaternions into Euler angles of `order` (radians, positional; the ranges
/// and gimbal-lock handling of `Quat.toEuler`). `n = quats.length / 4`; `out` holds `3n`.
///
/// @throws {Error} for an unknown order, naming the array whose length does not fit, or for
/// a zero or non-finite quaternion.
#[wasm_bindgen(js_name = quatsToEuler)]
pub fn quats_to_euler(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    quats: &[f32],
    #[wasm_bindgen(unchecked_param_type = "EulerOrder")] order: &str,
) -> Result<(), JsError> {
    const F: &str = "quatsToEuler";
    let o = parse_order(F, order)?;
    with_out(F, out, |out| batch::to_euler(o, quats, out))
}

/// Normalizes `n` quaternions: `out[i] = q[i] / |q[i]|` (in f64). `n = quats.length / 4`.
///
/// @throws {Error} naming the array whose length does not fit, or for a zero or non-finite
/// quaternion.
#[wasm_bindgen(js_name = normalizeQuats)]
pub fn normalize_quats(
    #[wasm_bindgen(unchecked_param_type = "Float32Array")] out: &JsValue,
    quats: &[f32],
) -> Result<(), JsError> {
    with_out("normalizeQuats", out, |out| {
        batch::normalize_quats(quats, out)
    })
}
