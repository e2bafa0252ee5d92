//! Validation and error conversion shared by the bindings.

use nodrift::euler::EulerOrder;
use nodrift::glam::{Mat3, Mat4, Quat, Vec3};
use wasm_bindgen::prelude::*;

/// Converts a core error into a JS `Error` whose message starts with the JS function name.
pub(crate) fn err(func: &'static str) -> impl Fn(nodrift::Error) -> JsError {
    move |e| JsError::new(&format!("{func}: {e}"))
}

/// A JS `Error` with `func: message`.
pub(crate) fn fail(func: &str, message: &str) -> JsError {
    JsError::new(&format!("{func}: {message}"))
}

/// `v`, or an error naming `arg` when it is NaN or infinite.
pub(crate) fn finite(func: &'static str, arg: &'static str, v: f32) -> Result<f32, JsError> {
    if v.is_finite() { Ok(v) } else { Err(err(func)(nodrift::Error::NonFinite { arg })) }
}

/// Checks that `slice` has `n` floats, all finite.
fn floats<'a>(
    func: &'static str,
    arg: &'static str,
    slice: &'a [f32],
    n: usize,
) -> Result<&'a [f32], JsError> {
    if slice.len() != n {
        return Err(err(func)(nodrift::Error::WrongLength { arg, expected: n, given: slice.len() }));
    }
    if slice.iter().any(|v| !v.is_finite()) {
        return Err(err(func)(nodrift::Error::NonFinite { arg }));
    }
    Ok(slice)
}

/// A finite 3-vector from an array of 3.
pub(crate) fn vec3(func: &'static str, arg: &'static str, s: &[f32]) -> Result<Vec3, JsError> {
    let s = floats(func, arg, s, 3)?;
    Ok(Vec3::new(s[0], s[1], s[2]))
}

/// A finite vector from three numbers.
pub(crate) fn xyz(func: &'static str, arg: &'static str, x: f32, y: f32, z: f32) -> Result<Vec3, JsError> {
    let v = Vec3::new(x, y, z);
    if v.is_finite() { Ok(v) } else { Err(err(func)(nodrift::Error::NonFinite { arg })) }
}

/// A finite quaternion from an array of 4.
pub(crate) fn quat4(func: &'static str, arg: &'static str, s: &[f32]) -> Result<Quat, JsError> {
    let s = floats(func, arg, s, 4)?;
    Ok(Quat::from_xyzw(s[0], s[1], s[2], s[3]))
}

/// A finite column-major 3x3 matrix from an array of 9.
pub(crate) fn mat3(func: &'static str, arg: &'static str, s: &[f32]) -> Result<Mat3, JsError> {
    let s = floats(func, arg, s, 9)?;
    let mut a = [0.0; 9];
    a.copy_from_slice(s);
    Ok(Mat3::from_cols_array(&a))
}

/// A finite column-major 4x4 matrix from an array of 16.
pub(crate) fn mat4(func: &'static str, arg: &'static str, s: &[f32]) -> Result<Mat4, JsError> {
    let s = floats(func, arg, s, 16)?;
    let mut a = [0.0; 16];
    a.copy_from_slice(s);
    Ok(Mat4::from_cols_array(&a))
}

/// Parses an Euler order string.
pub(crate) fn parse_order(func: &'static str, order: &str) -> Result<EulerOrder, JsError> {
    order.parse().map_err(err(func))
}

/// A non-negative integer count from a JS number (counts arrive as `f64` so that `-1`, `1.5`
/// or `NaN` are errors instead of being wrapped to a `u32`).
pub(crate) fn count(func: &'static str, arg: &str, v: f64, max: f64) -> Result<u64, JsError> {
    if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v <= max {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        Ok(v as u64)
    } else {
        Err(fail(func, &format!("`{arg}` must be an integer from 0 to {max}, got {v}")))
    }
}

/// Sets `key` on a JS object (an own data property of a fresh plain object cannot fail).
pub(crate) fn set(obj: &js_sys::Object, key: &str, value: impl Into<JsValue>) {
    let _ = js_sys::Reflect::set(obj, &JsValue::from_str(key), &value.into());
}

/// A `Float32Array` copy of `v`.
pub(crate) fn f32s(v: &[f32]) -> js_sys::Float32Array {
    js_sys::Float32Array::from(v)
}
