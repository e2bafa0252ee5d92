//! Validation and error conversion shared by the bindings.

use nodrift::euler::EulerOrder;
use nodrift::glam::{Mat3, Mat4, Quat, Vec3};
use wasm_bindgen::prelude::*;

/// Converts a core error into a JS `Error` whose message starts with the JS function name.
pub(crate) fn err(func: &'static str) -> impl Fn(nodrift::Error) -> JsError {
    move |e| to_js(func, e)
}

/// Out of line and cold: the error paths of the ~100 exports share this code instead of
/// each inlining its own formatting (it halves the size of the module).
#[cold]
#[inline(never)]
fn to_js(func: &str, e: nodrift::Error) -> JsError {
    fail(func, &message(&e))
}

/// The `Display` text of a core error, with its numbers formatted by JS (see
/// [`nodrift::Error::write_message`]: Rust's float formatting would add about 10 KiB gzip).
pub(crate) fn message(e: &nodrift::Error) -> String {
    let mut out = String::new();
    // Writing into a String cannot fail.
    let _ = e.write_message(&mut out, &sci);
    out
}

/// A JS `Error` with `func: message`.
#[cold]
#[inline(never)]
pub(crate) fn fail(func: &str, message: &str) -> JsError {
    let mut m = String::with_capacity(func.len() + 2 + message.len());
    m.push_str(func);
    m.push_str(": ");
    m.push_str(message);
    JsError::new(&m)
}

/// `x` as JS prints it (`String(x)`): the shortest decimal that reads back as the same `f64`.
pub(crate) fn num_f64(x: f64) -> String {
    js_sys::Number::from(x)
        .to_string_with_radix(10)
        .map_or_else(|_| String::new(), String::from)
}

/// `x` in the shortest decimal that reads back as the same `f32` (`"0.1"`, `"1e-7"`), by JS.
pub(crate) fn num(x: f32) -> String {
    shortest(x, |n, d| n.to_precision(d + 1))
}

/// `x` in scientific notation with the fewest digits that read back as the same `f32`
/// (`"1.5e-7"`, `"0e0"`), the format of Rust's `{:e}`, by JS.
pub(crate) fn sci(x: f32) -> String {
    // JS writes "1.5e+7" where Rust writes "1.5e7".
    let mut s = shortest(x, |n, d| n.to_exponential(d));
    if let Some(i) = s.find("e+") {
        s.remove(i + 1);
    }
    s
}

fn shortest(
    x: f32,
    f: impl Fn(&js_sys::Number, u8) -> Result<js_sys::JsString, JsValue>,
) -> String {
    let n = js_sys::Number::from(f64::from(x));
    if x.is_finite() {
        for digits in 0..9 {
            if let Ok(s) = f(&n, digits) {
                let s = String::from(s);
                #[allow(clippy::cast_possible_truncation)]
                if js_sys::Number::parse_float(&s) as f32 == x {
                    return s;
                }
            }
        }
    }
    num_f64(f64::from(x))
}

/// `v`, or an error naming `arg` when it is NaN or infinite.
#[inline]
pub(crate) fn finite(func: &'static str, arg: &'static str, v: f32) -> Result<f32, JsError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(err(func)(nodrift::Error::NonFinite { arg }))
    }
}

/// Checks that `slice` has `n` floats, all finite.
fn floats<'a>(
    func: &'static str,
    arg: &'static str,
    slice: &'a [f32],
    n: usize,
) -> Result<&'a [f32], JsError> {
    if slice.len() != n {
        return Err(err(func)(nodrift::Error::WrongLength {
            arg,
            expected: n,
            given: slice.len(),
        }));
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
pub(crate) fn xyz(
    func: &'static str,
    arg: &'static str,
    x: f32,
    y: f32,
    z: f32,
) -> Result<Vec3, JsError> {
    let v = Vec3::new(x, y, z);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(err(func)(nodrift::Error::NonFinite { arg }))
    }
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
        Err(fail(
            func,
            &format!(
                "`{arg}` must be an integer from 0 to {}, got {}",
                num_f64(max),
                num_f64(v)
            ),
        ))
    }
}

/// Runs a batch kernel into the JS `Float32Array` `out`: the kernel writes a wasm-side buffer
/// of `out.length` floats, which is copied into `out` when it succeeds (so `out` is unchanged
/// on error, and is never copied in: it is output only). The buffer is kept between calls
/// (no allocation or zeroing per call), up to 16 MiB.
pub(crate) fn with_out(
    func: &'static str,
    out: &JsValue,
    kernel: impl FnOnce(&mut [f32]) -> nodrift::Result<()>,
) -> Result<(), JsError> {
    let Some(out) = out.dyn_ref::<js_sys::Float32Array>() else {
        return Err(fail(func, "`out` must be a Float32Array"));
    };
    let len = out.length() as usize;
    SCRATCH.with_borrow_mut(|buf| {
        if buf.len() < len {
            buf.resize(len, 0.0);
        }
        let r = kernel(&mut buf[..len])
            .map_err(err(func))
            .map(|()| out.copy_from(&buf[..len]));
        if buf.len() > KEEP_SCRATCH {
            *buf = Vec::new();
        }
        r
    })
}

/// The largest scratch buffer [`with_out`] keeps between calls, in floats (16 MiB).
const KEEP_SCRATCH: usize = 1 << 22;

thread_local! {
    static SCRATCH: core::cell::RefCell<Vec<f32>> = const { core::cell::RefCell::new(Vec::new()) };
}

/// Reads the `Float32Array(16)` matrix `m`, lets `f` change it, and writes it back.
pub(crate) fn mat4_in_place(
    func: &'static str,
    m: &JsValue,
    f: impl FnOnce(&mut Mat4) -> nodrift::Result<()>,
) -> Result<(), JsError> {
    let Some(arr) = m.dyn_ref::<js_sys::Float32Array>() else {
        return Err(fail(
            func,
            "`m` must be a Float32Array(16) (it is changed in place)",
        ));
    };
    let mut mat = mat4(func, "m", &arr.to_vec())?;
    f(&mut mat).map_err(err(func))?;
    arr.copy_from(&mat.to_cols_array());
    Ok(())
}

/// Sets `key` on a JS object (an own data property of a fresh plain object cannot fail).
pub(crate) fn set(obj: &js_sys::Object, key: &str, value: impl Into<JsValue>) {
    let _ = js_sys::Reflect::set(obj, &JsValue::from_str(key), &value.into());
}

/// A `Float32Array` copy of `v`.
pub(crate) fn f32s(v: &[f32]) -> js_sys::Float32Array {
    js_sys::Float32Array::from(v)
}
