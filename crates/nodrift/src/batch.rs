//! Batch kernels: one call for many rotations and transforms, on flat `f32` slices.
//!
//! These are the functions behind the JS package's batch API, and they are just as useful from
//! Rust when the data already sits in flat buffers (GPU instance buffers, ECS columns).
//!
//! # Layout
//!
//! Every argument is a contiguous array of structures of one kind, packed with no padding,
//! in the conventions of the rest of the crate (and of WebGL, three.js and gl-matrix):
//!
//! | data | floats per element | order |
//! | --- | --- | --- |
//! | quaternion | 4 | `x, y, z, w` |
//! | translation, scale, point | 3 | `x, y, z` |
//! | Euler angles | 3 | positional: first angle about the first axis of the order |
//! | matrix | 16 | column-major, `p' = M p` |
//!
//! So a slice of `n` matrices is exactly what `InstancedMesh.instanceMatrix.array` in three.js
//! holds, and a slice of quaternions is what `Quaternion.multiplyQuaternionsFlat` reads.
//! Quaternions and matrices are 16 bytes per element, or a multiple of it, so when the slice
//! starts 16-byte aligned (as `Vec<f32>` storage and `Float32Array` views of wasm memory
//! allocated by nodrift do) every element is too, which suits the SIMD128, SSE2 and NEON
//! backends of glam. Alignment is not required: any `&[f32]` works.
//!
//! # Errors
//!
//! The element count is read from one argument (named in each function's docs); every other
//! slice must have exactly the matching length. A length that does not fit is an
//! [`Error::OutOfRange`] or [`Error::WrongLength`] naming the argument, returned before any
//! output is written. The kernels do not check the values themselves (that would cost as
//! much as the math): NaN in, NaN out, and rotations are assumed to be unit quaternions as
//! everywhere in nodrift.

use glam::{Mat4, Quat, Vec3};

use crate::euler::{self, EulerOrder};
use crate::{Error, Result};
use crate::{interp, quat};

/// The number of elements of `stride` floats in `slice`, or an error naming `arg` when the
/// length is not a multiple of `stride`.
fn count(arg: &'static str, slice: &[f32], stride: usize, what: &'static str) -> Result<usize> {
    if slice.len() % stride == 0 {
        Ok(slice.len() / stride)
    } else {
        Err(Error::OutOfRange {
            arg,
            expected: what,
        })
    }
}

/// Checks that `slice` holds exactly `n` elements of `stride` floats.
fn expect(arg: &'static str, slice: &[f32], n: usize, stride: usize) -> Result<()> {
    let expected = n.saturating_mul(stride);
    if slice.len() == expected {
        Ok(())
    } else {
        Err(Error::WrongLength {
            arg,
            expected,
            given: slice.len(),
        })
    }
}

const QUATS: &str = "a length that is a multiple of 4 (x, y, z, w per quaternion)";
const VEC3S: &str = "a length that is a multiple of 3 (x, y, z per element)";
const MAT4S: &str = "a length that is a multiple of 16 (one column-major 4x4 matrix per element)";

#[inline]
fn quat(c: &[f32; 4]) -> Quat {
    Quat::from_xyzw(c[0], c[1], c[2], c[3])
}

#[inline]
fn vec3(c: &[f32; 3]) -> Vec3 {
    Vec3::new(c[0], c[1], c[2])
}

/// Composes `n` transforms from translation, rotation and scale into column-major 4x4
/// matrices: `out[i] = T(translations[i]) * R(rotations[i]) * S(scales[i])`, the same matrix
/// as [`Mat4::from_scale_rotation_translation`] (and `Trs::to_mat4`).
///
/// `n` is `rotations.len() / 4`; `translations` and `scales` must hold `3 n` floats and `out`
/// `16 n`. Rotations are used as given (unit quaternions expected).
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice whose length does not fit;
/// `out` is untouched then.
pub fn compose_trs(
    translations: &[f32],
    rotations: &[f32],
    scales: &[f32],
    out: &mut [f32],
) -> Result<()> {
    let n = count("rotations", rotations, 4, QUATS)?;
    expect("translations", translations, n, 3)?;
    expect("scales", scales, n, 3)?;
    expect("out", out, n, 16)?;
    let (t, _) = translations.as_chunks::<3>();
    let (r, _) = rotations.as_chunks::<4>();
    let (s, _) = scales.as_chunks::<3>();
    let (m, _) = out.as_chunks_mut::<16>();
    for (((m, t), r), s) in m.iter_mut().zip(t).zip(r).zip(s) {
        *m = Mat4::from_scale_rotation_translation(vec3(s), quat(r), vec3(t)).to_cols_array();
    }
    Ok(())
}

/// Multiplies `n` pairs of quaternions: `out[i] = a[i] * b[i]` (apply `b[i]` first, then
/// `a[i]`, as `Quat * Quat` in glam and `multiplyQuaternions(a, b)` in three.js).
///
/// `n` is `a.len() / 4`; `b` and `out` must hold `4 n` floats. The products are not
/// renormalized (one product of unit quaternions is unit to within a few ulp).
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit.
pub fn mul_quats(a: &[f32], b: &[f32], out: &mut [f32]) -> Result<()> {
    let n = count("a", a, 4, QUATS)?;
    expect("b", b, n, 4)?;
    expect("out", out, n, 4)?;
    let (a, _) = a.as_chunks::<4>();
    let (b, _) = b.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<4>();
    for ((o, a), b) in o.iter_mut().zip(a).zip(b) {
        *o = (quat(a) * quat(b)).to_array();
    }
    Ok(())
}

/// Multiplies `n` pairs of column-major 4x4 matrices: `out[i] = a[i] * b[i]` (as
/// `mat4.multiply(out, a, b)` in gl-matrix: `b[i]` applies first). Typical use: world
/// matrices from parent world matrices `a` and local matrices `b`.
///
/// `n` is `a.len() / 16`; `b` and `out` must hold `16 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit.
pub fn mul_mat4s(a: &[f32], b: &[f32], out: &mut [f32]) -> Result<()> {
    let n = count("a", a, 16, MAT4S)?;
    expect("b", b, n, 16)?;
    expect("out", out, n, 16)?;
    let (a, _) = a.as_chunks::<16>();
    let (b, _) = b.as_chunks::<16>();
    let (o, _) = out.as_chunks_mut::<16>();
    for ((o, a), b) in o.iter_mut().zip(a).zip(b) {
        *o = (Mat4::from_cols_array(a) * Mat4::from_cols_array(b)).to_cols_array();
    }
    Ok(())
}

/// Spherical linear interpolation of `n` pairs at one parameter `t`:
/// `out[i] = slerp(a[i], b[i], t)` with the accuracy of [`interp::slerp`] (shortest path,
/// inputs need not be unit, computed in f64, within 1e-6 rad also for nearly identical and
/// nearly opposite pairs).
///
/// `n` is `a.len() / 4`; `b` and `out` must hold `4 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit; the
/// error of [`interp::slerp`] for the first pair it rejects (non-finite `t` or element, zero
/// quaternion), with `out` holding the results before it.
pub fn slerp_quats(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> Result<()> {
    let n = count("a", a, 4, QUATS)?;
    expect("b", b, n, 4)?;
    expect("out", out, n, 4)?;
    let (a, _) = a.as_chunks::<4>();
    let (b, _) = b.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<4>();
    for ((o, a), b) in o.iter_mut().zip(a).zip(b) {
        *o = interp::slerp(quat(a), quat(b), t)?.to_array();
    }
    Ok(())
}

/// Like [`slerp_quats`] with one parameter per pair: `out[i] = slerp(a[i], b[i], t[i])`.
///
/// `n` is `a.len() / 4`; `b` and `out` must hold `4 n` floats and `t` `n`.
///
/// # Errors
///
/// As [`slerp_quats`].
pub fn slerp_quats_each(a: &[f32], b: &[f32], t: &[f32], out: &mut [f32]) -> Result<()> {
    let n = count("a", a, 4, QUATS)?;
    expect("b", b, n, 4)?;
    expect("t", t, n, 1)?;
    expect("out", out, n, 4)?;
    let (a, _) = a.as_chunks::<4>();
    let (b, _) = b.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<4>();
    for (((o, a), b), t) in o.iter_mut().zip(a).zip(b).zip(t) {
        *o = interp::slerp(quat(a), quat(b), *t)?.to_array();
    }
    Ok(())
}

/// Transforms `n` points by one column-major 4x4 matrix: `out[i] = M points[i]` with
/// `w = 1`. When the bottom row of `M` is `0 0 0 1` (an affine transform) this is exactly
/// [`Mat4::transform_point3`]; otherwise the result is divided by `w`, as
/// [`Mat4::project_point3`], `vec3.transformMat4` in gl-matrix and `Vector3.applyMatrix4`
/// in three.js do.
///
/// `matrix` must hold 16 floats; `n` is `points.len() / 3` and `out` must hold `3 n`.
///
/// # Errors
///
/// [`Error::WrongLength`] for `matrix`, [`Error::OutOfRange`] or [`Error::WrongLength`] naming
/// the slice that does not fit.
pub fn transform_points(matrix: &[f32], points: &[f32], out: &mut [f32]) -> Result<()> {
    let Ok(m) = <&[f32; 16]>::try_from(matrix) else {
        return Err(Error::WrongLength {
            arg: "matrix",
            expected: 16,
            given: matrix.len(),
        });
    };
    let n = count("points", points, 3, VEC3S)?;
    expect("out", out, n, 3)?;
    let m = Mat4::from_cols_array(m);
    let affine = m.row(3) == glam::Vec4::W;
    let (p, _) = points.as_chunks::<3>();
    let (o, _) = out.as_chunks_mut::<3>();
    if affine {
        for (o, p) in o.iter_mut().zip(p) {
            *o = m.transform_point3(vec3(p)).to_array();
        }
    } else {
        for (o, p) in o.iter_mut().zip(p) {
            *o = m.project_point3(vec3(p)).to_array();
        }
    }
    Ok(())
}

/// Rotates `n` vectors, each by its own quaternion: `out[i] = q[i] v[i] q[i]^-1`.
///
/// `n` is `rotations.len() / 4`; `vectors` and `out` must hold `3 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit.
pub fn rotate_vec3s(rotations: &[f32], vectors: &[f32], out: &mut [f32]) -> Result<()> {
    let n = count("rotations", rotations, 4, QUATS)?;
    expect("vectors", vectors, n, 3)?;
    expect("out", out, n, 3)?;
    let (r, _) = rotations.as_chunks::<4>();
    let (v, _) = vectors.as_chunks::<3>();
    let (o, _) = out.as_chunks_mut::<3>();
    for ((o, r), v) in o.iter_mut().zip(r).zip(v) {
        *o = (quat(r) * vec3(v)).to_array();
    }
    Ok(())
}

/// Converts `n` triples of Euler angles (radians, positional: the first angle turns about the
/// first axis of `order`) into quaternions, as [`euler::from_euler`] does one at a time.
///
/// `n` is `angles.len() / 3`; `out` must hold `4 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit.
pub fn from_euler(order: EulerOrder, angles: &[f32], out: &mut [f32]) -> Result<()> {
    let n = count("angles", angles, 3, VEC3S)?;
    expect("out", out, n, 4)?;
    let (a, _) = angles.as_chunks::<3>();
    let (o, _) = out.as_chunks_mut::<4>();
    for (o, a) in o.iter_mut().zip(a) {
        *o = euler::from_euler(order, a[0], a[1], a[2]).to_array();
    }
    Ok(())
}

/// Converts `n` quaternions into Euler angles of `order` (radians, positional), as
/// [`euler::to_euler`] does one at a time, including its handling of gimbal lock.
///
/// `n` is `quats.len() / 4`; `out` must hold `3 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit, or the
/// error of [`euler::to_euler`] for the first quaternion it rejects (say, one of zero
/// length); `out` then holds the angles of the elements before it.
pub fn to_euler(order: EulerOrder, quats: &[f32], out: &mut [f32]) -> Result<()> {
    let n = count("quats", quats, 4, QUATS)?;
    expect("out", out, n, 3)?;
    let (q, _) = quats.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<3>();
    for (o, q) in o.iter_mut().zip(q) {
        *o = euler::to_euler(order, quat(q))?;
    }
    Ok(())
}

/// Normalizes `n` quaternions: `out[i] = q[i] / |q[i]|`, as [`quat::normalize`] (in f64, so
/// tiny and huge quaternions normalize too). Use it to renormalize a batch after long chains
/// of products.
///
/// `n` is `quats.len() / 4`; `out` must hold `4 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit, or
/// [`Error::ZeroLength`] (`quats`) / [`Error::NonFinite`] (`quats`) for the first element
/// of zero or non-finite length; `out` then holds the elements before it.
pub fn normalize_quats(quats: &[f32], out: &mut [f32]) -> Result<()> {
    let n = count("quats", quats, 4, QUATS)?;
    expect("out", out, n, 4)?;
    let (q, _) = quats.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<4>();
    for (o, q) in o.iter_mut().zip(q) {
        *o = quat::normalize(quat(q))
            .map_err(|e| match e {
                Error::ZeroLength { .. } => Error::ZeroLength { arg: "quats" },
                _ => Error::NonFinite { arg: "quats" },
            })?
            .to_array();
    }
    Ok(())
}
