//! Translation-rotation-scale transforms (the seed's `Pose`) and matrix decomposition.
//!
//! A transform arrives as ten `f32` arguments, `tx ty tz  rx ry rz rw  sx sy sz`, and is
//! written to the output area in the same order.

use nodrift::Error;
use nodrift::glam::{Quat, Vec3};
use nodrift::trs::{self, Trs};
use wasm_bindgen::prelude::*;

use crate::io::{fail, fits, put, ret_mat4, ret_vec3, v3};

/// A transform whose parts are all finite, or `NonFinite` naming `arg`.
#[allow(clippy::too_many_arguments)]
#[inline]
fn trs(
    arg: &'static str,
    tx: f32,
    ty: f32,
    tz: f32,
    rx: f32,
    ry: f32,
    rz: f32,
    rw: f32,
    sx: f32,
    sy: f32,
    sz: f32,
) -> nodrift::Result<Trs> {
    let t = Trs::new(
        Vec3::new(tx, ty, tz),
        Quat::from_xyzw(rx, ry, rz, rw),
        Vec3::new(sx, sy, sz),
    );
    if t.is_finite() {
        Ok(t)
    } else {
        Err(Error::NonFinite { arg })
    }
}

/// Writes a transform as ten numbers.
fn ret_trs(r: nodrift::Result<Trs>) -> u32 {
    match r {
        Ok(t) => {
            let (p, q, s) = (t.translation, t.rotation, t.scale);
            put(&[p.x, p.y, p.z, q.x, q.y, q.z, q.w, s.x, s.y, s.z]);
            0
        }
        Err(e) => fail(e),
    }
}

/// A vector result that overflowed f32 is an error, not infinity.
fn fits3(arg: &'static str, v: Vec3) -> nodrift::Result<Vec3> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::OutOfRange {
            arg,
            expected: "values whose result fits in f32 (below about 3.4e38)",
        })
    }
}

/// What [`trs_single`] computes from one transform.
const TO_MAT4: u32 = 0;
const INVERSE_MATRIX: u32 = 1;
const INVERSE: u32 = 2;

/// The matrix `T * R * S` (`op` 0), the inverse matrix `S^-1 R^T T^-1` (1), or the inverse as
/// a transform when it is one (2), into the output area.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn trs_single(
    op: u32,
    tx: f32,
    ty: f32,
    tz: f32,
    rx: f32,
    ry: f32,
    rz: f32,
    rw: f32,
    sx: f32,
    sy: f32,
    sz: f32,
) -> u32 {
    let t = trs("this", tx, ty, tz, rx, ry, rz, rw, sx, sy, sz);
    match op {
        TO_MAT4 => ret_mat4(t.and_then(|t| fits("this", t.to_mat4()))),
        INVERSE_MATRIX => ret_mat4(t.and_then(|t| t.try_inverse_matrix())),
        INVERSE => ret_trs(t.and_then(|t| t.inverse())),
        _ => fail(Error::OutOfRange {
            arg: "op",
            expected: "0, 1 or 2",
        }),
    }
}

/// Which product [`trs_pair`] computes.
const MUL: u32 = 0;
const MUL_MATRIX: u32 = 1;
const LERP: u32 = 2;

/// `a * b` as a transform (`op` 0), `a * b` as a matrix (1), or the interpolation from `a`
/// to `b` at `t` (2).
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn trs_pair(
    op: u32,
    atx: f32,
    aty: f32,
    atz: f32,
    arx: f32,
    ary: f32,
    arz: f32,
    arw: f32,
    asx: f32,
    asy: f32,
    asz: f32,
    btx: f32,
    bty: f32,
    btz: f32,
    brx: f32,
    bry: f32,
    brz: f32,
    brw: f32,
    bsx: f32,
    bsy: f32,
    bsz: f32,
    t: f32,
) -> u32 {
    let pair = trs("this", atx, aty, atz, arx, ary, arz, arw, asx, asy, asz).and_then(|a| {
        Ok((
            a,
            trs("other", btx, bty, btz, brx, bry, brz, brw, bsx, bsy, bsz)?,
        ))
    });
    match op {
        MUL => ret_trs(pair.and_then(|(a, b)| a.try_mul(&b))),
        MUL_MATRIX => ret_mat4(pair.and_then(|(a, b)| fits("other", a.mul_matrix(&b)))),
        LERP => ret_trs(pair.and_then(|(a, b)| a.lerp(&b, t))),
        _ => fail(Error::OutOfRange {
            arg: "op",
            expected: "0, 1 or 2",
        }),
    }
}

/// `R (S p) + T` (`point` 1) or `R (S v)` (`point` 0).
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn trs_transform(
    point: u32,
    tx: f32,
    ty: f32,
    tz: f32,
    rx: f32,
    ry: f32,
    rz: f32,
    rw: f32,
    sx: f32,
    sy: f32,
    sz: f32,
    px: f32,
    py: f32,
    pz: f32,
) -> u32 {
    let arg = if point == 1 { "point" } else { "vector" };
    ret_vec3(
        trs("this", tx, ty, tz, rx, ry, rz, rw, sx, sy, sz).and_then(|t| {
            let p = v3(arg, px, py, pz)?;
            fits3(
                arg,
                if point == 1 {
                    t.transform_point(p)
                } else {
                    t.transform_vector(p)
                },
            )
        }),
    )
}

/// Decomposes the 4x4 matrix in the operand area into a transform.
#[wasm_bindgen]
#[must_use]
pub fn trs_from_mat4() -> u32 {
    ret_trs(crate::matrix::finite_mat4().and_then(|m| Trs::from_mat4(&m)))
}

/// The nearest transform to the 4x4 matrix in the operand area (ten numbers) and the
/// residual (the eleventh).
#[wasm_bindgen]
#[must_use]
pub fn trs_decompose_polar() -> u32 {
    match crate::matrix::finite_mat4().and_then(|m| trs::decompose_polar(&m)) {
        Ok(p) => {
            let st = ret_trs(Ok(p.trs()));
            crate::io::put64(10, &[f64::from(p.residual)]);
            st
        }
        Err(e) => fail(e),
    }
}
