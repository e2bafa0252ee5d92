//! The seed's "set rotation" strategies on a plain 4x4 matrix, side by side.
//!
//! Engines usually keep a pose as one column-major [`Mat4`]. Setting its rotation then means
//! rewriting the upper 3x3 without disturbing the scale, and the seed lists the ways to do it,
//! with a verdict on each:
//!
//! | function | seed's verdict |
//! | --- | --- |
//! | [`set_rotation_naive`] | extracts the scale from the matrix: **drifts**, frame after frame |
//! | [`set_rotation_and_scale`] | correct; the caller has to keep the scale somewhere |
//! | [`set_rotation_quantized`] | correct while the grid is coarser than one frame's rounding |
//! | [`orthonormalize_gram_schmidt`] | fixes orthogonality, **not** scale; "hard for interpolation" |
//!
//! The drift-free answer is to not store the pose as a matrix at all: see [`crate::trs::Trs`].
//! [`crate::drift`] runs all of these for millions of frames and measures the damage.
//!
//! Only the upper 3x3 is written; the translation column and the bottom row are left as they
//! are. Rotations are unit quaternions: these functions do not normalize them, as the seed's
//! listings do not (a non-unit quaternion scales the matrix by its squared length).

use glam::{DMat3, DVec3, Mat3, Mat4, Quat, Vec3, Vec4};

use crate::error::{Error, Result};

/// The scale of a 4x4 transform as the seed's `scale(pose)` reads it: the lengths of the three
/// columns of the upper 3x3, computed in `f64` and rounded once to `f32`.
///
/// In `f64` so that the squares of large entries do not overflow: a column `(3e38, 0, 0)` has
/// length 3e38, where an `f32` length gives infinity (and tiny columns do not underflow to 0).
/// A length above `f32::MAX` (only possible when the entries are near it) is still infinite.
/// Lengths are never negative, so a reflection in the matrix is not visible here.
///
/// ```
/// use nodrift::glam::{Mat4, Quat, Vec3, Vec4};
/// let m = Mat4::from_scale_rotation_translation(Vec3::new(2.0, 3.0, 4.0), Quat::IDENTITY, Vec3::ONE);
/// assert_eq!(nodrift::matrix::scale_of(&m), Vec3::new(2.0, 3.0, 4.0));
/// let huge = Mat4::from_cols(Vec4::new(3e38, 0.0, 0.0, 0.0), Vec4::Y, Vec4::Z, Vec4::W);
/// assert_eq!(nodrift::matrix::scale_of(&huge).x, 3e38);
/// ```
#[inline]
#[must_use]
pub fn scale_of(m: &Mat4) -> Vec3 {
    let len = |c: Vec4| length_f64(c.truncate());
    Vec3::new(len(m.x_axis), len(m.y_axis), len(m.z_axis))
}

/// The length of `v` computed in f64 and rounded once: within half an ulp of the exact
/// length, and finite for every finite `v` whose length fits in f32.
#[inline]
fn length_f64(v: Vec3) -> f32 {
    v.as_dvec3().length() as f32
}

/// How far the upper 3x3 of `m` is from rotation times scale: the largest |cos| of the angle
/// between two of its columns, computed in `f64` so that it measures the stored `f32` matrix
/// and not the rounding of this function.
///
/// 0 for orthogonal columns, 1 for parallel ones. A zero column counts as fully degenerate (1);
/// NaN in the input gives NaN. Never panics.
///
/// ```
/// use nodrift::glam::{Mat4, Vec4};
/// let sheared = Mat4::from_cols(Vec4::X, Vec4::new(1.0, 1.0, 0.0, 0.0), Vec4::Z, Vec4::W);
/// assert!((nodrift::matrix::orthogonality_error(&sheared) - core::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6);
/// assert_eq!(nodrift::matrix::orthogonality_error(&nodrift::glam::Mat4::IDENTITY), 0.0);
/// ```
#[inline]
#[must_use]
pub fn orthogonality_error(m: &Mat4) -> f32 {
    orthogonality_error_f64(&Mat3::from_mat4(*m)) as f32
}

/// [`orthogonality_error`] of a 3x3, in full `f64` (the drift simulator records this).
#[must_use]
pub(crate) fn orthogonality_error_f64(m: &Mat3) -> f64 {
    shear_f64(&m.as_dmat3())
}

/// The largest |cos| of the angle between two columns of `a`: 0 for orthogonal columns, 1
/// when a column is zero, NaN for NaN input. The one shear metric of the crate
/// ([`orthogonality_error`], the drift simulator, [`crate::trs::Trs::from_mat4`]).
#[must_use]
pub(crate) fn shear_f64(a: &DMat3) -> f64 {
    let c = [a.x_axis, a.y_axis, a.z_axis];
    let len = c.map(DVec3::length);
    if len.iter().any(|l| l.is_nan()) {
        return f64::NAN;
    }
    if len.contains(&0.0) {
        return 1.0;
    }
    let cos = |i: usize, j: usize| (c[i].dot(c[j]) / (len[i] * len[j])).abs();
    cos(0, 1).max(cos(0, 2)).max(cos(1, 2))
}

/// The seed's first listing: read the scale from the matrix, build the 3x3 from `rotation`,
/// rescale it, copy it back.
///
/// ```text
/// Vector3 s = scale(pose); Matrix3x3 rotn = Matrix3x3(rot); scale(rotn, s); set_3x3(pose, rotn);
/// ```
///
/// **This drifts.** The scale read back from the columns is off by a rounding error, that error
/// is written into the matrix, and the next call reads it back as the scale: every frame adds
/// its error to the last, and the object slowly grows or shrinks (see [`crate::drift`]). It also
/// drops a reflection, since column lengths are positive. Kept, clearly named, for comparison;
/// use [`crate::trs::Trs::set_rotation`] instead.
///
/// Never panics; non-finite input gives non-finite output. Finite input gives finite output
/// as long as the column lengths fit in `f32` (see [`scale_of`]), for a unit `rotation`.
///
/// ```
/// use nodrift::glam::{Mat4, Quat, Vec3};
/// let mut m = Mat4::from_scale_rotation_translation(Vec3::splat(1.7), Quat::IDENTITY, Vec3::ZERO);
/// nodrift::matrix::set_rotation_naive(&mut m, Quat::from_rotation_z(0.5));
/// assert!((nodrift::matrix::scale_of(&m) - Vec3::splat(1.7)).abs().max_element() < 1e-6);
/// ```
#[inline]
pub fn set_rotation_naive(m: &mut Mat4, rotation: Quat) {
    let s = scale_of(m);
    set_3x3(m, Mat3::from_quat(rotation), s);
}

/// The seed's second listing: set rotation and scale together, from values the caller keeps.
///
/// Drift-free, because nothing is read back from the matrix: the scale is exactly `scale`
/// every time. The seed's verdict: correct, but the user is responsible for storing the scale,
/// which is what [`crate::trs::Trs`] does for you.
///
/// Never panics; non-finite input gives non-finite output.
///
/// ```
/// use nodrift::glam::{Mat4, Quat, Vec3};
/// let mut m = Mat4::IDENTITY;
/// nodrift::matrix::set_rotation_and_scale(&mut m, Quat::from_rotation_y(1.0), Vec3::new(1.0, 2.0, 3.0));
/// assert!((m.y_axis.truncate().length() - 2.0).abs() < 1e-6);
/// ```
#[inline]
pub fn set_rotation_and_scale(m: &mut Mat4, rotation: Quat, scale: Vec3) {
    set_3x3(m, Mat3::from_quat(rotation), scale);
}

/// Snaps each component of `scale` to the nearest multiple of `grid`, never to zero: a
/// component smaller than half a grid step keeps one step (with its sign), so a tiny scale
/// does not collapse the matrix.
///
/// The snapped value is `k * grid` for an integer `k`, so the same `k` always gives the same
/// bits: that is what makes [`set_rotation_quantized`] drift-free. A power-of-two `grid`
/// (such as `1.0 / 1024.0`) makes the multiples exact.
///
/// # Errors
///
/// [`Error::OutOfRange`] if `grid` is not finite and positive.
///
/// ```
/// use nodrift::glam::Vec3;
/// let s = nodrift::matrix::quantize_scale(Vec3::new(1.7001, 0.0001, -2.0), 0.25)?;
/// assert_eq!(s, Vec3::new(1.75, 0.25, -2.0));
/// # Ok::<(), nodrift::Error>(())
/// ```
#[inline]
pub fn quantize_scale(scale: Vec3, grid: f32) -> Result<Vec3> {
    check_grid(grid)?;
    Ok(quantize_unchecked(scale, grid))
}

#[inline]
pub(crate) fn check_grid(grid: f32) -> Result<()> {
    if grid.is_finite() && grid > 0.0 {
        Ok(())
    } else {
        Err(Error::OutOfRange {
            arg: "grid",
            expected: "a finite number > 0",
        })
    }
}

#[inline]
pub(crate) fn quantize_unchecked(scale: Vec3, grid: f32) -> Vec3 {
    // In f64: `|x| / grid` overflows f32 for large scales on a fine grid, where the snapped
    // value itself fits.
    #[allow(clippy::cast_possible_truncation)]
    let snap = |x: f32| {
        let g = f64::from(grid);
        let k = (f64::from(x.abs()) / g).round().max(1.0);
        ((k * g) as f32).copysign(x)
    };
    Vec3::new(snap(scale.x), snap(scale.y), snap(scale.z))
}

/// The seed's third fix: like [`set_rotation_naive`], but the scale read back from the matrix
/// is snapped to a grid (see [`quantize_scale`]) before it is used.
///
/// One frame's rounding error (around 1e-7 relative) cannot move the scale to another grid
/// point, so it snaps back to the same value every frame and never drifts, while the rotation
/// can still be interpolated smoothly. The catch: scales can only take grid values, and if the
/// matrix comes in off the grid the first call moves it to the nearest grid point. It only
/// works while a frame's error is well under half a grid step.
///
/// # Errors
///
/// [`Error::OutOfRange`] if `grid` is not finite and positive; `m` is then unchanged.
///
/// ```
/// use nodrift::glam::{Mat4, Quat, Vec3};
/// let mut m = Mat4::from_scale_rotation_translation(Vec3::splat(1.75), Quat::IDENTITY, Vec3::ZERO);
/// for i in 0..1000 {
///     nodrift::matrix::set_rotation_quantized(&mut m, Quat::from_rotation_z(i as f32 * 0.01), 1.0 / 1024.0)?;
/// }
/// let expected = Mat4::from_scale_rotation_translation(Vec3::splat(1.75), Quat::from_rotation_z(999.0 * 0.01), Vec3::ZERO);
/// assert_eq!(m, expected);
/// # Ok::<(), nodrift::Error>(())
/// ```
#[inline]
pub fn set_rotation_quantized(m: &mut Mat4, rotation: Quat, grid: f32) -> Result<()> {
    check_grid(grid)?;
    set_rotation_quantized_unchecked(m, rotation, grid);
    Ok(())
}

#[inline]
pub(crate) fn set_rotation_quantized_unchecked(m: &mut Mat4, rotation: Quat, grid: f32) {
    let s = quantize_unchecked(scale_of(m), grid);
    set_3x3(m, Mat3::from_quat(rotation), s);
}

/// The seed's fourth fix: Gram-Schmidt re-orthonormalization of the rotation in the upper 3x3.
///
/// Precisely: the columns are split into directions and lengths; the directions are made
/// orthonormal by (modified) Gram-Schmidt, keeping the x direction, then the plane of x and y,
/// then z, in that order; and each column gets its old length back. The computation is in
/// `f64` and rounded once. Handedness is kept (a reflection stays a reflection).
///
/// What it does to the scale: **nothing**. The column lengths, and any drift already in them,
/// stay as they are; Gram-Schmidt restores orthogonality, not scale. Combine it with a stored
/// or quantized scale ([`set_rotation_and_scale`], [`set_rotation_quantized`]) to fix both.
/// It is also order-dependent (x is trusted most) and not the nearest rotation; for that see
/// [`crate::trs::decompose_polar`]. The seed: "hard for interpolation", since the rotation
/// stays a matrix.
///
/// # Errors
///
/// - [`Error::NonFinite`] if the 3x3 holds NaN or an infinity.
/// - [`Error::SingularMatrix`] if the columns are zero or linearly dependent.
/// - [`Error::OutOfRange`] if a column is longer than `f32::MAX` (its length cannot be kept).
///
/// `m` is unchanged on error.
///
/// ```
/// use nodrift::glam::{Mat4, Vec4};
/// let mut m = Mat4::from_cols(Vec4::new(2.0, 0.0, 0.0, 0.0), Vec4::new(0.1, 3.0, 0.0, 0.0), Vec4::Z, Vec4::W);
/// nodrift::matrix::orthonormalize_gram_schmidt(&mut m)?;
/// assert!(nodrift::matrix::orthogonality_error(&m) < 1e-7);
/// assert_eq!(m.x_axis, Vec4::new(2.0, 0.0, 0.0, 0.0));
/// assert!((m.y_axis.length() - 0.1f32.hypot(3.0)).abs() < 1e-6);
/// # Ok::<(), nodrift::Error>(())
/// ```
pub fn orthonormalize_gram_schmidt(m: &mut Mat4) -> Result<()> {
    let m3 = Mat3::from_mat4(*m);
    if !m3.is_finite() {
        return Err(Error::NonFinite { arg: "m" });
    }
    let c = [m3.x_axis, m3.y_axis, m3.z_axis].map(Vec3::as_dvec3);
    let len = c.map(DVec3::length);
    let singular = || Error::SingularMatrix {
        determinant: m3.determinant(),
    };
    // A projection residual this small relative to the column is rounding noise, not a direction.
    const DEPENDENT: f64 = 1e-6;
    let mut u = [DVec3::ZERO; 3];
    for i in 0..3 {
        let mut v = c[i];
        for done in u.iter().take(i) {
            v -= *done * done.dot(v);
        }
        let l = v.length();
        if l <= DEPENDENT * len[i] {
            return Err(singular());
        }
        u[i] = v / l;
    }
    let col = |i: usize| (u[i] * len[i]).as_vec3();
    let cols = [col(0), col(1), col(2)];
    // A column whose length exceeds f32::MAX cannot be written back with that length.
    if !cols.iter().all(|c| c.is_finite()) {
        return Err(Error::OutOfRange {
            arg: "m",
            expected: "columns no longer than f32::MAX",
        });
    }
    m.x_axis = cols[0].extend(m.x_axis.w);
    m.y_axis = cols[1].extend(m.y_axis.w);
    m.z_axis = cols[2].extend(m.z_axis.w);
    Ok(())
}

/// Writes `rotation * diag(scale)` into the upper 3x3, keeping the w components.
#[inline]
fn set_3x3(m: &mut Mat4, rotation: Mat3, scale: Vec3) {
    m.x_axis = Vec4::from((rotation.x_axis * scale.x, m.x_axis.w));
    m.y_axis = Vec4::from((rotation.y_axis * scale.y, m.y_axis.w));
    m.z_axis = Vec4::from((rotation.z_axis * scale.z, m.z_axis.w));
}
