//! Quaternion basics: the seed's Table 1, vector rotation, axis-angle (Eq. 4) and matrices
//! (Eq. 6 and Listing 1), on [`glam::Quat`].
//!
//! glam's `Quat` stores `[x, y, z, w]` and its arithmetic (`+`, `*`, `conjugate`, `dot`) is
//! already right; what this module adds is what glam leaves to the caller: validation, inputs
//! that need not be unit length, and accuracy where f32 formulas lose it (the angle between two
//! nearly equal rotations, matrices of rotations near 180 degrees, scaled matrices).
//!
//! | seed, Table 1 | here |
//! | --- | --- |
//! | addition `q + q'` | [`add`] (glam's `+`) |
//! | multiplication `q q'` | [`mul`] (renormalized, for rotations) and [`hamilton`] (the raw product) |
//! | conjugate `q*` | [`conjugate`] |
//! | norm `N(q) = w² + x² + y² + z²` | [`norm`]; [`length`] and [`dot`] in f64 |
//! | inverse `q* / N(q)` | [`inverse`] |
//! | unit quaternion | [`normalize`], [`is_unit`] |
//! | identity `[1, (0, 0, 0)]` | [`IDENTITY`] |
//!
//! The seed prints the vector part of the product as `v × v' + ww' + w'v`; the correct form,
//! implemented here, is `v × v' + w v' + w' v`.
//!
//! Inside, conversions compute in `f64` from the `f32` inputs and round once at the end: it costs
//! a few nanoseconds and removes the error that f32 intermediates add.

use crate::fmath::{atan2, sin_cos};
use glam::{DMat3, DQuat, DVec3, Mat3, Mat4, Quat, Vec3, Vec4};

use crate::error::{Error, Result};

/// The identity rotation `[x, y, z, w] = [0, 0, 0, 1]`.
pub const IDENTITY: Quat = Quat::IDENTITY;

/// How far `|q|` may be from 1 for [`is_unit`]: a few f32 rounding steps.
pub const UNIT_TOLERANCE: f32 = 1e-5;

/// `q + r`, component-wise (Table 1). Not a rotation in general.
#[inline]
#[must_use]
pub fn add(q: Quat, r: Quat) -> Quat {
    q + r
}

/// The Hamilton product `q r` (Table 1): first `r`, then `q`, when both are rotations.
///
/// The exact algebraic product of any two quaternions (glam's `q * r`), not renormalized: the
/// product of two unit quaternions comes out unit only to within a few f32 rounding steps, and
/// chained frame after frame `|q|` random-walks away from 1. To chain rotations, use [`mul`].
#[inline]
#[must_use]
pub fn hamilton(q: Quat, r: Quat) -> Quat {
    q * r
}

/// The product of two rotations, drift-free: the unit quaternion of `q r` (first `r`, then
/// `q`). 10^6 chained calls keep `||q| - 1| <= 1e-6`.
///
/// The product of two unit quaternions is unit in exact arithmetic, but each f32 product adds
/// rounding error and `|q|` random-walks away from 1 (about 3e-3 after 10^6 products in
/// gl-matrix and glam). Renormalizing each product keeps it within 1e-7. For the raw algebraic
/// product, use [`hamilton`].
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] when an input is not a valid rotation.
///
/// ```
/// use nodrift::{glam::Quat, quat};
/// let step = Quat::from_rotation_y(0.001);
/// let mut q = Quat::IDENTITY;
/// for _ in 0..100_000 {
///     q = quat::mul(q, step)?;
/// }
/// assert!((q.length() - 1.0).abs() < 1e-6);
/// # Ok::<(), nodrift::Error>(())
/// ```
#[inline]
pub fn mul(q: Quat, r: Quat) -> Result<Quat> {
    check_finite(q, "q")?;
    check_finite(r, "r")?;
    // In f64, where the product of any two finite f32 quaternions neither overflows nor
    // underflows (|q r| = |q| |r| lies within 1e-90 .. 1e77), so one normalization at the end
    // gives the same rotation as normalizing the inputs first, for a third of the work.
    // Written out (Table 1) rather than through `DQuat`: this is the hot path of the JS `mul`.
    let [x0, y0, z0, w0] = q.to_array().map(f64::from);
    let [x1, y1, z1, w1] = r.to_array().map(f64::from);
    let x = w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1;
    let y = w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1;
    let z = w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1;
    let w = w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1;
    let n = x * x + y * y + z * z + w * w;
    // 1 / sqrt(n). For the product of two unit f32 quaternions n is within ~1e-7 of 1, where
    // one Newton step from 1 is off by (3/8) (n - 1)^2 < 4e-9 relative, far below f32
    // rounding, and saves a square root and a division (most of the time of this function).
    let k = if (n - 1.0).abs() < 1e-4 {
        1.5 - 0.5 * n
    } else if n > 0.0 {
        1.0 / n.sqrt()
    } else {
        let arg = if q.as_dquat().length() == 0.0 {
            "q"
        } else {
            "r"
        };
        return Err(Error::ZeroLength { arg });
    };
    #[allow(clippy::cast_possible_truncation)]
    Ok(Quat::from_xyzw(
        (x * k) as f32,
        (y * k) as f32,
        (z * k) as f32,
        (w * k) as f32,
    ))
}

/// The dot product `a · b = ax bx + ay by + az bz + aw bw`, computed in f64.
///
/// In f64 so that it neither overflows nor underflows for any finite f32 inputs: quaternions
/// with components near `f32::MAX` give a finite (if huge) result, where glam's f32 `dot` gives
/// infinity. For unit quaternions it is `cos(θ/2)` of the angle `θ` between them, up to sign.
///
/// ```
/// use nodrift::{glam::Quat, quat};
/// let huge = Quat::from_xyzw(3e38, 0.0, 0.0, 3e38);
/// assert!(quat::dot(huge, huge).is_finite());
/// assert_eq!(quat::dot(Quat::IDENTITY, Quat::IDENTITY), 1.0);
/// ```
#[inline]
#[must_use]
pub fn dot(a: Quat, b: Quat) -> f64 {
    a.as_dquat().dot(b.as_dquat())
}

/// The length `|q| = sqrt(N(q))`, computed in f64.
///
/// In f64 so that huge quaternions (components near `f32::MAX`, whose squares overflow f32)
/// and tiny ones (denormal components, whose squares underflow to zero in f32) get their true
/// length.
///
/// ```
/// use nodrift::{glam::Quat, quat};
/// let huge = Quat::from_xyzw(3e38, 0.0, 0.0, 3e38);
/// assert!((quat::length(huge) / (f64::from(huge.x) * 2f64.sqrt()) - 1.0).abs() < 1e-15);
/// assert!(quat::length(Quat::from_xyzw(0.0, 1e-45, 0.0, 0.0)) > 0.0);
/// ```
#[inline]
#[must_use]
pub fn length(q: Quat) -> f64 {
    q.as_dquat().length()
}

/// The conjugate `q* = [-x, -y, -z, w]` (Table 1); the inverse of a unit quaternion.
#[inline]
#[must_use]
pub fn conjugate(q: Quat) -> Quat {
    q.conjugate()
}

/// The norm `N(q) = x² + y² + z² + w²` as the seed defines it (the squared length).
#[inline]
#[must_use]
pub fn norm(q: Quat) -> f32 {
    q.length_squared()
}

/// Whether `|q|` is within [`UNIT_TOLERANCE`] of 1.
#[inline]
#[must_use]
pub fn is_unit(q: Quat) -> bool {
    q.is_finite() && (q.length() - 1.0).abs() <= UNIT_TOLERANCE
}

/// The inverse `q^-1 = q* / N(q)` (Table 1), for any non-zero quaternion.
///
/// # Errors
///
/// [`Error::NonFinite`] for NaN or infinite components, [`Error::ZeroLength`] for a zero
/// quaternion (which has no inverse).
pub fn inverse(q: Quat) -> Result<Quat> {
    check_finite(q, "q")?;
    let d = q.as_dquat();
    let n = d.length_squared();
    if n == 0.0 || !n.is_finite() {
        // Squares of huge f32 values still fit in f64, so only zero lands here in practice.
        return Err(Error::ZeroLength { arg: "q" });
    }
    let inv = d.conjugate() * (1.0 / n);
    let out = inv.as_quat();
    if !out.is_finite() {
        return Err(Error::OutOfRange {
            arg: "q",
            expected: "a length whose inverse fits in f32 (above about 3e-39)",
        });
    }
    Ok(out)
}

/// `q / |q|`, computed in f64 so that tiny (denormal) and huge quaternions normalize too.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`].
pub fn normalize(q: Quat) -> Result<Quat> {
    unit(q, "q")
}

/// Rotates `v` by `q`: `v' = q v q^-1` with `v = [0, v]` (the seed's formula).
///
/// `q` need not be unit: `q v q^-1` does not depend on `|q|`, so it is normalized first.
///
/// # Errors
///
/// [`Error::NonFinite`] when `q` or `v` is not finite, [`Error::ZeroLength`] for a zero `q`.
pub fn rotate_vec3(q: Quat, v: Vec3) -> Result<Vec3> {
    if !v.is_finite() {
        return Err(Error::NonFinite { arg: "v" });
    }
    // In f64: the f32 formula overflows in its intermediate products for vectors near
    // f32::MAX whose rotated result still fits.
    let r = (unit_f64(q, "q")? * v.as_dvec3()).as_vec3();
    if r.is_finite() {
        Ok(r)
    } else {
        Err(Error::OutOfRange {
            arg: "v",
            expected: "a vector whose rotation fits in f32 (length below about 3.4e38)",
        })
    }
}

/// The rotation of `angle` radians about `axis` (Eq. 4): `q = [axis sin(angle/2), cos(angle/2)]`.
///
/// `axis` need not be unit length; it is normalized.
///
/// # Errors
///
/// [`Error::NonFinite`] for a non-finite axis or angle, [`Error::ZeroLength`] for a zero axis.
///
/// ```
/// use nodrift::{glam::Vec3, quat};
/// let q = quat::from_axis_angle(Vec3::new(0.0, 0.0, 2.0), std::f32::consts::FRAC_PI_2)?;
/// let v = quat::rotate_vec3(q, Vec3::X)?;
/// assert!((v - Vec3::Y).length() < 1e-6);
/// # Ok::<(), nodrift::Error>(())
/// ```
pub fn from_axis_angle(axis: Vec3, angle: f32) -> Result<Quat> {
    if !axis.is_finite() {
        return Err(Error::NonFinite { arg: "axis" });
    }
    if !angle.is_finite() {
        return Err(Error::NonFinite { arg: "angle" });
    }
    Ok(axis_angle_f64(unit_dvec3(axis, "axis")?, f64::from(angle)).as_quat())
}

/// The axis (unit) and angle (radians, in `[0, pi]`) of the rotation `q`, the inverse of Eq. 4.
///
/// `q` and `-q` give the same result (at exactly 180 degrees, the axis whose first non-zero
/// component is positive). The identity gives the axis `+X` and angle 0. The angle is
/// `2 atan2(|v|, |w|)`, accurate for tiny angles (where `2 acos(w)` loses half the digits).
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid `q`.
pub fn to_axis_angle(q: Quat) -> Result<(Vec3, f32)> {
    let d = canonical_f64(q, "q")?;
    let v = DVec3::new(d.x, d.y, d.z);
    let s = v.length();
    if s == 0.0 {
        return Ok((Vec3::X, 0.0));
    }
    let angle = 2.0 * atan2(s, d.w);
    Ok(((v / s).as_vec3(), angle as f32))
}

/// The rotation matrix of `q` (Eq. 6, corrected), for column vectors: `M v == q v q^-1`.
///
/// The seed prints Eq. 6 for row vectors with two typos: entry (0,1) must be `2xy + 2wz` and
/// entry (1,2) must be `2yz + 2wx`. This is its transpose, the column-vector form, computed
/// from the normalized `q`.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid `q`.
pub fn to_mat3(q: Quat) -> Result<Mat3> {
    Ok(DMat3::from_quat(unit_f64(q, "q")?).as_mat3())
}

/// The rotation of a 3x3 matrix as a unit quaternion (the seed's Listing 1, made robust).
///
/// Accepts any rotation, including those near 180 degrees, and matrices whose columns are
/// scaled (the scale is divided out) or slightly non-orthogonal (drifted: the nearest rotation
/// in the sense of Shepperd's method is returned). Computed in f64 with the branch on the
/// largest of `trace, m00, m11, m22` so that no square root of a small, cancelled number is taken,
/// then renormalized. The sign is chosen so that `w >= 0`.
///
/// # Errors
///
/// - [`Error::NonFinite`] for NaN or infinite entries,
/// - [`Error::SingularMatrix`] when a column is zero or the columns are (nearly) dependent,
/// - [`Error::Reflection`] when the determinant is negative: no rotation equals a mirror.
///   [`crate::trs::Trs::from_mat4`] moves a reflection into the scale instead.
pub fn from_mat3(m: &Mat3) -> Result<Quat> {
    if !m.is_finite() {
        return Err(Error::NonFinite { arg: "m" });
    }
    let m = m.as_dmat3();
    let cols = [m.x_axis, m.y_axis, m.z_axis];
    let mut unit_cols = [DVec3::ZERO; 3];
    for (u, c) in unit_cols.iter_mut().zip(cols) {
        let len = c.length();
        if len == 0.0 {
            return Err(Error::SingularMatrix { determinant: 0.0 });
        }
        *u = c / len;
    }
    let r = DMat3::from_cols(unit_cols[0], unit_cols[1], unit_cols[2]);
    let det = r.determinant();
    // Unit columns: det is the volume they span, 1 for a rotation, 0 for dependent columns.
    if det.abs() < 1e-6 {
        return Err(Error::SingularMatrix {
            determinant: m.determinant() as f32,
        });
    }
    if det < 0.0 {
        return Err(Error::Reflection {
            determinant: m.determinant() as f32,
        });
    }
    Ok(shepperd(&r).as_quat())
}

/// The rotation of the upper-left 3x3 of a 4x4 matrix; see [`from_mat3`].
///
/// # Errors
///
/// As [`from_mat3`], and [`Error::ProjectiveMatrix`] when the bottom row is not `0 0 0 1`.
pub fn from_mat4(m: &Mat4) -> Result<Quat> {
    if !m.is_finite() {
        return Err(Error::NonFinite { arg: "m" });
    }
    if m.row(3) != Vec4::W {
        return Err(Error::ProjectiveMatrix);
    }
    from_mat3(&Mat3::from_mat4(*m))
}

/// The angle in radians, in `[0, pi]`, of the rotation that takes `a` to `b`.
///
/// Computed as `2 atan2(|v|, |w|)` of `a^-1 b` in f64: exact to f32 rounding for every angle,
/// down to the smallest. (`acos(2 d² - 1)` and `2 acos(|d|)` read angles below about 1e-4 rad
/// as 0, and can return NaN for a quaternion against itself.) `q` and `-q` are the same
/// rotation and give 0.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid input.
///
/// ```
/// use nodrift::{glam::Quat, quat};
/// let a = Quat::from_rotation_z(0.3);
/// let b = Quat::from_rotation_z(0.3 + 1e-6);
/// let angle = quat::angle_between(a, b)?;
/// assert!((angle - 1e-6).abs() < 1e-7);
/// # Ok::<(), nodrift::Error>(())
/// ```
pub fn angle_between(a: Quat, b: Quat) -> Result<f32> {
    let a = unit_f64(a, "a")?;
    let b = unit_f64(b, "b")?;
    Ok(angle_between_f64(a, b) as f32)
}

/// The angle in radians, in `[0, pi]`, between two vectors: `atan2(|a x b|, a . b)` in f64.
///
/// Accurate for every angle. (`acos` of the normalized dot product, glam's `Vec3::angle_between`,
/// loses half the digits near 0 and pi: in f32 it reads angles below about 3e-4 rad as 0.)
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] naming `a` or `b`.
///
/// ```
/// use nodrift::{glam::Vec3, quat};
/// let a = Vec3::X;
/// let b = Vec3::new(1.0, 1e-5, 0.0);
/// assert!((quat::vector_angle(a, b)? - 1e-5).abs() < 1e-11);
/// assert_eq!(a.angle_between(b), 0.0); // glam's acos form
/// # Ok::<(), nodrift::Error>(())
/// ```
pub fn vector_angle(a: Vec3, b: Vec3) -> Result<f32> {
    let (a, b) = (unit_dvec3(a, "a")?, unit_dvec3(b, "b")?);
    Ok(atan2(a.cross(b).length(), a.dot(b)) as f32)
}

/// `angle_between` for already normalized f64 quaternions.
pub(crate) fn angle_between_f64(a: DQuat, b: DQuat) -> f64 {
    let d = a.conjugate() * b;
    let v = DVec3::new(d.x, d.y, d.z).length();
    2.0 * atan2(v, d.w.abs())
}

/// Shepperd's method on an orthonormal f64 matrix; returns a unit quaternion with `w >= 0`.
/// The one matrix -> quaternion of the crate ([`from_mat3`], [`crate::trs::Trs::from_mat4`]).
pub(crate) fn shepperd(r: &DMat3) -> DQuat {
    let (m00, m11, m22) = (r.x_axis.x, r.y_axis.y, r.z_axis.z);
    // Column-major: r.col(j)[i] is entry (i, j).
    let m01 = r.y_axis.x;
    let m02 = r.z_axis.x;
    let m10 = r.x_axis.y;
    let m12 = r.z_axis.y;
    let m20 = r.x_axis.z;
    let m21 = r.y_axis.z;
    let trace = m00 + m11 + m22;
    let q = if trace >= m00 && trace >= m11 && trace >= m22 {
        let s = 2.0 * (1.0 + trace).sqrt();
        DQuat::from_xyzw((m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s)
    } else if m00 >= m11 && m00 >= m22 {
        let s = 2.0 * (1.0 + m00 - m11 - m22).sqrt();
        DQuat::from_xyzw(0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s)
    } else if m11 >= m22 {
        let s = 2.0 * (1.0 + m11 - m00 - m22).sqrt();
        DQuat::from_xyzw((m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s)
    } else {
        let s = 2.0 * (1.0 + m22 - m00 - m11).sqrt();
        DQuat::from_xyzw((m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s)
    };
    let q = q.normalize();
    if q.w < 0.0 { -q } else { q }
}

/// Fails with [`Error::NonFinite`] naming `arg` when `q` has NaN or infinite components.
#[inline]
pub(crate) fn check_finite(q: Quat, arg: &'static str) -> Result<()> {
    if q.is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite { arg })
    }
}

/// `q` normalized in f64, or the error naming `arg`.
pub(crate) fn unit_f64(q: Quat, arg: &'static str) -> Result<DQuat> {
    check_finite(q, arg)?;
    let d = q.as_dquat();
    let len = d.length();
    if len == 0.0 {
        return Err(Error::ZeroLength { arg });
    }
    Ok(d / len)
}

/// `q` normalized in f64 and moved to the hemisphere `w >= 0`; at exactly 180 degrees
/// (`w = 0`), where axis and -axis are the same rotation, the one whose first non-zero component
/// is positive. So `q` and `-q` give the same axis and angle.
pub(crate) fn canonical_f64(q: Quat, arg: &'static str) -> Result<DQuat> {
    let d = unit_f64(q, arg)?;
    let leading = [d.x, d.y, d.z]
        .into_iter()
        .find(|c| *c != 0.0)
        .unwrap_or(0.0);
    Ok(if d.w < 0.0 || (d.w == 0.0 && leading < 0.0) {
        -d
    } else {
        d
    })
}

/// `v` normalized in f64: the one "unit direction, or the error naming `arg`" of the crate
/// (axes, directions of `look_rotation` and `from_to`, the drift simulator's axis).
pub(crate) fn unit_dvec3(v: Vec3, arg: &'static str) -> Result<DVec3> {
    if !v.is_finite() {
        return Err(Error::NonFinite { arg });
    }
    let d = v.as_dvec3();
    let len = d.length();
    if len == 0.0 {
        return Err(Error::ZeroLength { arg });
    }
    Ok(d / len)
}

/// The rotation by `angle` about the unit `axis`, `[axis sin(angle/2), cos(angle/2)]`, in f64
/// (Eq. 4): the one axis-angle formula of the crate.
#[inline]
pub(crate) fn axis_angle_f64(axis: DVec3, angle: f64) -> DQuat {
    let (s, c) = sin_cos(angle * 0.5);
    DQuat::from_xyzw(axis.x * s, axis.y * s, axis.z * s, c)
}

/// `q` normalized (through f64), or the error naming `arg`.
#[inline]
pub(crate) fn unit(q: Quat, arg: &'static str) -> Result<Quat> {
    Ok(unit_f64(q, arg)?.as_quat())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn dot_and_length_are_f64_and_finite_for_huge_and_tiny_inputs() {
        let (a, b) = (
            Quat::from_xyzw(0.1, 0.2, 0.3, 0.9),
            Quat::from_xyzw(-0.4, 0.5, 0.1, 0.7),
        );
        let exact = [(0.1f32, -0.4f32), (0.2, 0.5), (0.3, 0.1), (0.9, 0.7)]
            .map(|(x, y)| f64::from(x) * f64::from(y))
            .iter()
            .sum::<f64>();
        assert!((dot(a, b) - exact).abs() < 1e-15);
        assert!((length(a) - dot(a, a).sqrt()).abs() < 1e-15);
        assert_eq!(length(Quat::IDENTITY), 1.0);
        assert_eq!(length(Quat::from_xyzw(0.0, 3.0, 0.0, 4.0)), 5.0);
        assert_eq!(length(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)), 0.0);

        // Squares of 3e38 overflow f32 (glam gives infinity) but not f64.
        let huge = Quat::from_xyzw(3e38, -3e38, 3e38, 3e38);
        assert!(huge.length().is_infinite() && huge.dot(huge).is_infinite());
        let h = f64::from(huge.x);
        assert!(dot(huge, huge).is_finite());
        assert!((dot(huge, huge) / (4.0 * h * h) - 1.0).abs() < 1e-15);
        assert!((length(huge) / (2.0 * h) - 1.0).abs() < 1e-15);
        assert!(dot(huge, -huge) < 0.0);

        // Denormal components square to zero in f32, not in f64.
        let tiny = Quat::from_xyzw(0.0, 1e-45, 0.0, 0.0);
        assert_eq!(tiny.length(), 0.0);
        assert!((length(tiny) - f64::from(tiny.y)).abs() <= f64::from(tiny.y) * 1e-15);
        assert!(dot(tiny, tiny) > 0.0);

        // NaN in, NaN out: these are measurements, not validated operations.
        assert!(length(Quat::NAN).is_nan() && dot(Quat::NAN, a).is_nan());
    }

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn hamilton_is_raw_and_mul_is_renormalized() {
        let (a, b) = (
            Quat::from_xyzw(0.2, 0.4, 0.4, 0.8),
            Quat::from_xyzw(0.0, 0.6, 0.0, 0.8),
        );
        assert_eq!(hamilton(a, b), a * b);
        // Scaled inputs scale the raw product, not the rotation.
        assert_eq!(hamilton(a * 2.0, b), a * b * 2.0);
        let m = mul(a * 2.0, b * 3.0);
        assert!(
            m.as_ref()
                .is_ok_and(|q| q.abs_diff_eq((a * b).normalize(), 1e-7)),
            "{m:?}"
        );
        assert_eq!(
            mul(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), b),
            Err(Error::ZeroLength { arg: "q" })
        );
        assert_eq!(mul(a, Quat::NAN), Err(Error::NonFinite { arg: "r" }));
    }
}
