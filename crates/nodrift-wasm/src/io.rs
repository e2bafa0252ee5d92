//! How numbers and errors cross the boundary.
//!
//! Values never live in wasm memory: JS passes the numbers as arguments (or, for matrices,
//! writes them into `IN`), the function writes its results into `OUT`, and JS reads them
//! back from a `Float64Array` over it. Fallible functions return a status, 0 for success; on
//! failure the error is kept for [`error_message`] and [`error_code`], which JS calls only then.
//! So an operation is one call, allocates nothing, and holds no borrow while JS code runs.

use core::cell::{Cell, RefCell};

use nodrift::glam::{Mat3, Mat4, Quat, Vec3};
use wasm_bindgen::prelude::*;

/// Floats in [`IN`] and [`OUT`]: room for the largest operand (a 4x4 matrix) and the largest
/// result (a drift result: 56 numbers).
pub(crate) const IO_LEN: usize = 64;

thread_local! {
    /// Results, read by JS as a `Float64Array` (f32 results are exact in f64). Cells, not a
    /// `RefCell`: a write is a plain store, with no borrow flag to check on the hot path.
    static OUT: [Cell<f64>; IO_LEN] = const { [const { Cell::new(0.0) }; IO_LEN] };
    /// Matrix operands, written by JS through a `Float32Array`.
    static IN: [Cell<f32>; IO_LEN] = const { [const { Cell::new(0.0) }; IO_LEN] };
    static LAST_ERROR: RefCell<Option<nodrift::Error>> = const { RefCell::new(None) };
}

/// The address of the result area (`Float64Array`, `IO_LEN` numbers).
#[wasm_bindgen]
#[must_use]
pub fn io_out_ptr() -> usize {
    OUT.with(|c| c.as_ptr() as usize)
}

/// The address of the operand area (`Float32Array`, `IO_LEN` numbers).
#[wasm_bindgen]
#[must_use]
pub fn io_in_ptr() -> usize {
    IN.with(|c| c.as_ptr() as usize)
}

/// The numbers of the result and operand areas.
#[wasm_bindgen]
#[must_use]
pub fn io_len() -> usize {
    IO_LEN
}

/// The message of the last error (numbers formatted by JS, the words from the core).
#[wasm_bindgen]
#[must_use]
pub fn error_message() -> String {
    LAST_ERROR.with_borrow(|e| e.as_ref().map(message).unwrap_or_default())
}

/// The machine-readable code of the last error (`"SHEAR"`, `"ZERO_LENGTH"`, ...).
#[wasm_bindgen]
#[must_use]
pub fn error_code() -> String {
    LAST_ERROR.with_borrow(|e| e.as_ref().map_or("", nodrift::Error::code).to_owned())
}

/// Writes the bytes of an ASCII name into the result area (one per number, up to [`IO_LEN`])
/// and returns how many: names cross as numbers, so that reading them at `init` allocates
/// nothing (no allocation means no memory growth, which would detach every `ArrayBuffer` view
/// in the page and make V8 check typed-array accesses everywhere from then on).
pub(crate) fn put_name(name: &str) -> u32 {
    let bytes = name.as_bytes();
    let n = bytes.len().min(IO_LEN);
    OUT.with(|o| {
        for (o, b) in o.iter().zip(&bytes[..n]) {
            o.set(f64::from(*b));
        }
    });
    #[allow(clippy::cast_possible_truncation)]
    let n = n as u32;
    n
}

/// Keeps `e` for JS and returns the failure status.
#[cold]
#[inline(never)]
pub(crate) fn fail(e: nodrift::Error) -> u32 {
    LAST_ERROR.with_borrow_mut(|last| *last = Some(e));
    1
}

/// 0 for `Ok`, or the failure status with the error kept.
#[inline]
pub(crate) fn status(r: nodrift::Result<()>) -> u32 {
    match r {
        Ok(()) => 0,
        Err(e) => fail(e),
    }
}

/// Writes `values` to the start of the result area.
#[inline]
pub(crate) fn put(values: &[f32]) {
    OUT.with(|o| {
        for (o, v) in o.iter().zip(values) {
            o.set(f64::from(*v));
        }
    });
}

/// Writes `values` to the result area from `at`.
#[inline]
pub(crate) fn put64(at: usize, values: &[f64]) {
    OUT.with(|o| {
        if let Some(o) = o.get(at..) {
            for (o, v) in o.iter().zip(values) {
                o.set(*v);
            }
        }
    });
}

/// `Ok(q)` written as `x y z w`, or the error kept.
#[inline]
pub(crate) fn ret_quat(r: nodrift::Result<Quat>) -> u32 {
    match r {
        Ok(q) => {
            put(&q.to_array());
            0
        }
        Err(e) => fail(e),
    }
}

/// `Ok(v)` written as `x y z`, or the error kept.
#[inline]
pub(crate) fn ret_vec3(r: nodrift::Result<Vec3>) -> u32 {
    match r {
        Ok(v) => {
            put(&v.to_array());
            0
        }
        Err(e) => fail(e),
    }
}

/// `Ok(m)` written column-major, or the error kept.
#[inline]
pub(crate) fn ret_mat4(r: nodrift::Result<Mat4>) -> u32 {
    match r {
        Ok(m) => {
            put(&m.to_cols_array());
            0
        }
        Err(e) => fail(e),
    }
}

/// `Ok(x)` written as one number, or the error kept.
#[inline]
pub(crate) fn ret_f32(r: nodrift::Result<f32>) -> u32 {
    match r {
        Ok(x) => {
            put(&[x]);
            0
        }
        Err(e) => fail(e),
    }
}

/// The column-major 3x3 matrix JS wrote to the operand area.
#[inline]
pub(crate) fn in_mat3() -> Mat3 {
    Mat3::from_cols_array(&in_array::<9>(0))
}

/// The column-major 4x4 matrix JS wrote to the operand area.
#[inline]
pub(crate) fn in_mat4() -> Mat4 {
    Mat4::from_cols_array(&in_array::<16>(0))
}

/// The numbers `from..from + N` of the operand area.
#[inline]
pub(crate) fn in_array<const N: usize>(from: usize) -> [f32; N] {
    IN.with(|a| {
        let mut out = [0.0; N];
        if let Some(s) = a.get(from..from + N) {
            for (o, c) in out.iter_mut().zip(s) {
                *o = c.get();
            }
        }
        out
    })
}

/// A finite quaternion, or [`nodrift::Error::NonFinite`] naming `arg`.
#[inline]
pub(crate) fn finite_quat(arg: &'static str, q: Quat) -> nodrift::Result<Quat> {
    if q.is_finite() {
        Ok(q)
    } else {
        Err(nodrift::Error::NonFinite { arg })
    }
}

/// A finite vector, or [`nodrift::Error::NonFinite`] naming `arg`.
#[inline]
pub(crate) fn v3(arg: &'static str, x: f32, y: f32, z: f32) -> nodrift::Result<Vec3> {
    let v = Vec3::new(x, y, z);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(nodrift::Error::NonFinite { arg })
    }
}

/// `m` when every entry is finite, or an error naming `arg` (an f32 overflow: the inputs
/// were finite, so a non-finite result means the true one does not fit).
#[inline]
pub(crate) fn fits(arg: &'static str, m: Mat4) -> nodrift::Result<Mat4> {
    if m.is_finite() {
        Ok(m)
    } else {
        Err(nodrift::Error::OutOfRange {
            arg,
            expected: "values whose result fits in f32 (below about 3.4e38)",
        })
    }
}

/// The `Display` text of a core error, with its numbers formatted by JS (see
/// [`nodrift::Error::write_message`]: Rust's float formatting would add about 10 KiB gzip).
fn message(e: &nodrift::Error) -> String {
    let mut out = String::new();
    // Writing into a String cannot fail.
    let _ = e.write_message(&mut out, &sci);
    out
}

/// `x` in scientific notation with the fewest digits that read back as the same `f32`
/// (`"1.5e-7"`, `"0e0"`), the format of Rust's `{:e}`, by JS.
fn sci(x: f32) -> String {
    let n = js_sys::Number::from(f64::from(x));
    if x.is_finite() {
        for digits in 0..9 {
            if let Ok(s) = n.to_exponential(digits) {
                let mut s = String::from(s);
                #[allow(clippy::cast_possible_truncation)]
                if js_sys::Number::parse_float(&s) as f32 == x {
                    // JS writes "1.5e+7" where Rust writes "1.5e7".
                    if let Some(i) = s.find("e+") {
                        s.remove(i + 1);
                    }
                    return s;
                }
            }
        }
    }
    n.to_string_with_radix(10)
        .map_or_else(|_| String::new(), String::from)
}
