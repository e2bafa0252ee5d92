//! [`Trs`], the seed's `Pose`: translation, rotation and scale kept apart, so that setting the
//! rotation can never change the scale.
//!
//! A 4x4 matrix mixes rotation and scale into the same nine numbers; reading the scale back out
//! costs a rounding error each time, and the errors add up (see [`crate::drift`]). A `Trs` keeps
//! the scale as it was given and composes the matrix only when one is needed: `M = T * R * S`,
//! column-major, acting on column vectors.
//!
//! The seed's objection, "world-to-local costs more", does not hold: [`Trs::inverse_matrix`] is
//! a closed form (`S^-1 R^T`) that is cheaper than a general 4x4 inverse (`examples/inverse_bench.rs`).
//!
//! Honesty about shear: the product of two TRS, or the inverse of one, is in general **not** a
//! TRS. With a non-uniform scale and a rotation after it, `S1 R2` stretches along axes that are
//! not the new axes, which is shear, and no translation, rotation and scale can express it.
//! So there is no `Mul` operator: [`Trs::mul_matrix`] always gives the exact product as a matrix,
//! and [`Trs::try_mul`] / [`Trs::inverse`] give a `Trs` only when the result is one, and an
//! [`Error::ShearedMatrix`] otherwise. Nothing drops shear silently.

use core::cmp::Ordering;

use glam::{DMat3, DVec3, Mat3, Mat4, Quat, Vec3, Vec4, Vec4Swizzles};

use crate::error::{Error, Result};

/// The largest shear [`Trs::from_mat4`] accepts as rounding noise: the largest |cos| of the
/// angle between two axes. Matrices composed in `f32` stay below about 1e-6.
pub const SHEAR_TOLERANCE: f32 = 1e-5;

/// A 3x3 whose determinant is below this times the product of its column lengths is singular.
const SINGULAR_RATIO: f64 = 1e-6;

/// The bottom row may differ from `0 0 0 1` by this much and still count as affine.
const PROJECTIVE_TOLERANCE: f32 = 1e-6;

/// Translation, rotation and scale, kept apart: the matrix is `T * R * S`.
///
/// The rotation is a unit quaternion (functions here assume it and do not normalize). Scale
/// components may be negative (a reflection) but should not be zero for [`Trs::inverse`].
///
/// ```
/// use nodrift::glam::{Quat, Vec3};
/// use nodrift::trs::Trs;
/// let mut t = Trs::new(Vec3::new(1.0, 2.0, 3.0), Quat::IDENTITY, Vec3::new(1.3, 0.7, 2.1));
/// for i in 0..100_000 {
///     t.set_rotation(Quat::from_rotation_y(i as f32 * 1e-3));
/// }
/// assert_eq!(t.scale, Vec3::new(1.3, 0.7, 2.1)); // bit for bit
/// let back = Trs::from_mat4(&t.to_mat4())?;
/// assert!((back.scale - t.scale).abs().max_element() < 1e-6);
/// # Ok::<(), nodrift::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trs {
    /// Where the origin goes.
    pub translation: Vec3,
    /// The rotation, a unit quaternion.
    pub rotation: Quat,
    /// The scale along each local axis, applied first.
    pub scale: Vec3,
}

impl Default for Trs {
    #[inline]
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// The nearest rotation and scale to a matrix, from [`decompose_polar`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polar {
    /// The matrix's translation column.
    pub translation: Vec3,
    /// The orthogonal polar factor of the 3x3, as a unit quaternion (a reflection is moved
    /// into the scale's x, as in [`Trs::from_mat4`]).
    pub rotation: Quat,
    /// The best scale for that rotation: the diagonal of `R^T A`.
    pub scale: Vec3,
    /// How much of the 3x3 the TRS does not explain: the Frobenius norm of `A - R S`.
    /// Rounding-sized for a TRS; compare it with the size of the matrix.
    pub residual: f32,
}

impl Polar {
    /// The TRS part, dropping the residual.
    #[inline]
    #[must_use]
    pub fn trs(&self) -> Trs {
        Trs::new(self.translation, self.rotation, self.scale)
    }
}

impl Trs {
    /// No translation, no rotation, unit scale.
    pub const IDENTITY: Self = Self::new(Vec3::ZERO, Quat::IDENTITY, Vec3::ONE);

    /// A transform from its parts.
    #[inline]
    #[must_use]
    pub const fn new(translation: Vec3, rotation: Quat, scale: Vec3) -> Self {
        Self {
            translation,
            rotation,
            scale,
        }
    }

    /// A transform from its parts, in the argument order of glam's
    /// `Mat4::from_scale_rotation_translation`.
    #[inline]
    #[must_use]
    pub const fn from_scale_rotation_translation(
        scale: Vec3,
        rotation: Quat,
        translation: Vec3,
    ) -> Self {
        Self::new(translation, rotation, scale)
    }

    /// `true` if every component is finite.
    #[inline]
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.translation.is_finite() && self.rotation.is_finite() && self.scale.is_finite()
    }

    /// The column-major matrix `T * R * S`.
    #[inline]
    #[must_use]
    pub fn to_mat4(&self) -> Mat4 {
        Mat4::from_scale_rotation_translation(self.scale, self.rotation, self.translation)
    }

    /// Sets the rotation. The scale is not read or written, so it stays exactly as it was:
    /// this is the drift-free `set_rotation` the seed asks for.
    #[inline]
    pub fn set_rotation(&mut self, rotation: Quat) {
        self.rotation = rotation;
    }

    /// `R (S p) + T`: the point `p` in local space, moved to parent space.
    #[inline]
    #[must_use]
    pub fn transform_point(&self, p: Vec3) -> Vec3 {
        // In f64 and rounded once: no intermediate overflow for values near f32::MAX.
        let v = self.rotation.as_dquat() * (self.scale.as_dvec3() * p.as_dvec3());
        (v + self.translation.as_dvec3()).as_vec3()
    }

    /// `R (S v)`: a direction or offset, which translation does not move.
    #[inline]
    #[must_use]
    pub fn transform_vector(&self, v: Vec3) -> Vec3 {
        (self.rotation.as_dquat() * (self.scale.as_dvec3() * v.as_dvec3())).as_vec3()
    }

    /// Interpolates: translation and scale linearly, rotation by [`crate::interp::slerp`]
    /// (shortest arc, constant speed). `t = 0` gives `self`, `t = 1` gives `other`.
    ///
    /// # Errors
    ///
    /// - [`Error::NonFinite`] if `self`, `other` or `t` holds NaN or infinity.
    /// - [`Error::ZeroLength`] if a rotation is the zero quaternion.
    ///
    /// ```
    /// use nodrift::glam::{Quat, Vec3};
    /// use nodrift::trs::Trs;
    /// let a = Trs::new(Vec3::ZERO, Quat::IDENTITY, Vec3::ONE);
    /// let b = Trs::new(Vec3::X, Quat::from_rotation_z(1.0), Vec3::splat(3.0));
    /// let mid = a.lerp(&b, 0.5)?;
    /// assert_eq!(mid.scale, Vec3::splat(2.0));
    /// assert!(mid.rotation.angle_between(Quat::from_rotation_z(0.5)) < 1e-3);
    /// # Ok::<(), nodrift::Error>(())
    /// ```
    #[inline]
    pub fn lerp(&self, other: &Self, t: f32) -> Result<Self> {
        if !self.is_finite() {
            return Err(Error::NonFinite { arg: "self" });
        }
        if !other.is_finite() {
            return Err(Error::NonFinite { arg: "other" });
        }
        fits(
            Self::new(
                self.translation.lerp(other.translation, t),
                crate::interp::slerp(self.rotation, other.rotation, t)?,
                self.scale.lerp(other.scale, t),
            ),
            "a parameter t whose interpolated transform fits in f32",
        )
    }

    /// The inverse as a matrix, in closed form: `S^-1 R^T T^-1`. Exact for every TRS (this is
    /// the world-to-local matrix), and cheaper than a general inverse: one quaternion to matrix,
    /// three reciprocals, and no determinant.
    ///
    /// A zero scale component has no inverse; the result then holds infinities or NaN (use
    /// [`Trs::try_inverse_matrix`] if that can happen). Never panics.
    ///
    /// ```
    /// use nodrift::glam::{Quat, Vec3};
    /// let t = nodrift::trs::Trs::new(Vec3::new(1.0, -2.0, 0.5), Quat::from_rotation_x(0.7), Vec3::new(2.0, 0.5, -3.0));
    /// let p = Vec3::new(0.3, 0.2, 0.1);
    /// let back = t.inverse_matrix().transform_point3(t.transform_point(p));
    /// assert!((back - p).abs().max_element() < 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn inverse_matrix(&self) -> Mat4 {
        // The rows of R are the columns of R^T; dividing them by the scale gives S^-1 R^T.
        // Each row of the quaternion's matrix is a unit axis plus two products of a doubled
        // component with a signed swizzle of q, which maps onto 4-wide SIMD without any
        // scalar shuffling; one division serves all three axes.
        let q = Vec4::from(self.rotation);
        let q2 = q + q;
        let (x2, y2, z2) = (Vec4::splat(q2.x), Vec4::splat(q2.y), Vec4::splat(q2.z));
        let (a, b, c) = (q.yxww(), q.zwxx(), q.wzyy());
        let row0 = Vec4::X
            + a * (y2 * Vec4::new(-1.0, 1.0, 1.0, 0.0))
            + b * (z2 * Vec4::new(-1.0, -1.0, 1.0, 0.0));
        let row1 = Vec4::Y
            + a * (x2 * Vec4::new(1.0, -1.0, -1.0, 0.0))
            + c * (z2 * Vec4::new(1.0, -1.0, 1.0, 0.0));
        let row2 = Vec4::Z
            + b * (x2 * Vec4::new(1.0, 1.0, -1.0, 0.0))
            + c * (y2 * Vec4::new(-1.0, 1.0, -1.0, 0.0));
        let inv_s = Vec4::ONE / self.scale.extend(1.0);
        let (c0, c1, c2) = (row0 * inv_s, row1 * inv_s, row2 * inv_s);
        let t = self.translation;
        let w_axis = Vec4::W - (c0 * t.x + c1 * t.y + c2 * t.z);
        Mat4::from_cols(c0, c1, c2, w_axis)
    }

    /// [`Trs::inverse_matrix`], checked: the same closed form, bit for bit, or an error when
    /// there is no inverse or it does not fit in `f32`.
    ///
    /// # Errors
    ///
    /// - [`Error::SingularMatrix`] if a scale component is zero (the determinant carried is
    ///   `sx * sy * sz`).
    /// - [`Error::OutOfRange`] (`trs`) if the inverse is not finite: a NaN or infinite
    ///   component in `self`, a scale so small that its reciprocal overflows (such as 1e-39), or
    ///   a translation so large against the scale that the inverse's translation overflows.
    ///
    /// ```
    /// use nodrift::glam::{Quat, Vec3};
    /// use nodrift::{trs::Trs, Error};
    /// let t = Trs::new(Vec3::X, Quat::from_rotation_z(0.3), Vec3::new(2.0, 0.5, 1.0));
    /// assert_eq!(t.try_inverse_matrix()?, t.inverse_matrix());
    /// let flat = Trs::new(Vec3::X, Quat::IDENTITY, Vec3::new(2.0, 0.0, 1.0));
    /// assert!(matches!(flat.try_inverse_matrix(), Err(Error::SingularMatrix { .. })));
    /// # Ok::<(), nodrift::Error>(())
    /// ```
    pub fn try_inverse_matrix(&self) -> Result<Mat4> {
        let s = self.scale;
        if s.cmpeq(Vec3::ZERO).any() {
            return Err(Error::SingularMatrix {
                determinant: s.x * s.y * s.z,
            });
        }
        let m = self.inverse_matrix();
        // Checking the result, not the inputs, catches every overflow the closed form can hit
        // (reciprocal, translation) with one test, and NaN inputs along with them.
        if m.is_finite() {
            Ok(m)
        } else {
            Err(Error::OutOfRange {
                arg: "trs",
                expected: "a transform whose inverse fits in f32",
            })
        }
    }

    /// The inverse as a `Trs`, when it is one.
    ///
    /// `(T R S)^-1 = S^-1 R^-1 T^-1` is a TRS exactly when `S^-1` commutes past `R^-1`: for a
    /// uniform scale (the inverse is then exact in closed form), for the identity rotation, and
    /// when the rotation only swaps or mixes axes of equal scale (found by decomposing
    /// [`Trs::inverse_matrix`], exact up to rounding). Otherwise the inverse has shear.
    ///
    /// # Errors
    ///
    /// - [`Error::NonFinite`] if `self` holds NaN or infinity.
    /// - [`Error::SingularMatrix`] if a scale component is zero.
    /// - [`Error::ShearedMatrix`] if the inverse is no TRS; use [`Trs::inverse_matrix`].
    ///
    /// ```
    /// use nodrift::glam::{Quat, Vec3};
    /// use nodrift::{trs::Trs, Error};
    /// let uniform = Trs::new(Vec3::X, Quat::from_rotation_z(0.3), Vec3::splat(2.0));
    /// let inv = uniform.inverse()?;
    /// assert!((inv.transform_point(uniform.transform_point(Vec3::Y)) - Vec3::Y).length() < 1e-6);
    /// let stretched = Trs::new(Vec3::X, Quat::from_rotation_z(0.3), Vec3::new(2.0, 1.0, 1.0));
    /// assert!(matches!(stretched.inverse(), Err(Error::ShearedMatrix { .. })));
    /// # Ok::<(), nodrift::Error>(())
    /// ```
    pub fn inverse(&self) -> Result<Self> {
        fits(
            self.inverse_unchecked()?,
            "a transform whose inverse fits in f32",
        )
    }

    fn inverse_unchecked(&self) -> Result<Self> {
        if !self.is_finite() {
            return Err(Error::NonFinite { arg: "self" });
        }
        let s = self.scale;
        if s.cmpeq(Vec3::ZERO).any() {
            return Err(Error::SingularMatrix {
                determinant: s.x * s.y * s.z,
            });
        }
        if s.x == s.y && s.y == s.z {
            let r = self.rotation.conjugate();
            let inv_s = 1.0 / s.x;
            // R^T t in f64: for a translation near f32::MAX the f32 product overflows where
            // the result (as `inverse_matrix` gives it) fits.
            let t = -(r.as_dquat() * self.translation.as_dvec3()) * (1.0 / f64::from(s.x));
            return Ok(Self::new(t.as_vec3(), r, Vec3::splat(inv_s)));
        }
        if is_identity(self.rotation) {
            let inv_s = s.recip();
            return Ok(Self::new(-self.translation * inv_s, Quat::IDENTITY, inv_s));
        }
        Self::from_mat4(&self.inverse_matrix())
    }

    /// The exact product `self * other` as a matrix (`other` applied first). Always defined,
    /// shear included.
    #[inline]
    #[must_use]
    pub fn mul_matrix(&self, other: &Self) -> Mat4 {
        self.to_mat4() * other.to_mat4()
    }

    /// The product `self * other` (`other` applied first) as a `Trs`, when it is one.
    ///
    /// `T1 R1 S1 T2 R2 S2` is a TRS when `S1` commutes past `R2`: if `self`'s scale is uniform
    /// or `other`'s rotation is the identity (both exact, in closed form), or when `R2` only
    /// swaps or mixes axes that `S1` scales equally (found by decomposing [`Trs::mul_matrix`],
    /// exact up to rounding). Otherwise the product has shear: a parent with a non-uniform scale
    /// and a rotated child is the classic case, and no TRS can hold it.
    ///
    /// # Errors
    ///
    /// - [`Error::NonFinite`] if either holds NaN or infinity.
    /// - [`Error::ShearedMatrix`] with the measured shear if the product is no TRS; use
    ///   [`Trs::mul_matrix`].
    /// - [`Error::SingularMatrix`] if the product has to be decomposed and is singular.
    ///
    /// ```
    /// use nodrift::glam::{Quat, Vec3};
    /// use nodrift::{trs::Trs, Error};
    /// let parent = Trs::new(Vec3::ZERO, Quat::IDENTITY, Vec3::new(2.0, 1.0, 1.0));
    /// let child = Trs::new(Vec3::X, Quat::from_rotation_z(0.5), Vec3::ONE);
    /// assert!(matches!(parent.try_mul(&child), Err(Error::ShearedMatrix { .. })));
    /// let exact = parent.mul_matrix(&child); // the true world matrix, shear and all
    /// assert_eq!(exact.w_axis.truncate(), Vec3::new(2.0, 0.0, 0.0));
    /// # Ok::<(), nodrift::Error>(())
    /// ```
    pub fn try_mul(&self, other: &Self) -> Result<Self> {
        fits(
            self.try_mul_unchecked(other)?,
            "transforms whose product fits in f32",
        )
    }

    fn try_mul_unchecked(&self, other: &Self) -> Result<Self> {
        if !self.is_finite() {
            return Err(Error::NonFinite { arg: "self" });
        }
        if !other.is_finite() {
            return Err(Error::NonFinite { arg: "other" });
        }
        let s = self.scale;
        if (s.x == s.y && s.y == s.z) || is_identity(other.rotation) {
            return Ok(Self::new(
                self.transform_point(other.translation),
                self.rotation * other.rotation,
                s * other.scale,
            ));
        }
        Self::from_mat4(&self.mul_matrix(other))
    }

    /// Decomposes an affine matrix into translation, rotation and scale, with
    /// [`SHEAR_TOLERANCE`]. See [`Trs::from_mat4_with_tolerance`].
    ///
    /// # Errors
    ///
    /// As [`Trs::from_mat4_with_tolerance`].
    #[inline]
    pub fn from_mat4(m: &Mat4) -> Result<Self> {
        Self::from_mat4_with_tolerance(m, SHEAR_TOLERANCE)
    }

    /// Decomposes an affine matrix `T * R * S` into its parts, in `f64` inside.
    ///
    /// The scale is the column lengths. A reflection (determinant < 0) is put on the **x axis**:
    /// the scale's x is negative and y, z positive, so the result recomposes to the same matrix
    /// (a matrix built with scale `(1, -1, 1)` comes back as `(-1, 1, 1)` and a rotation turned
    /// by 180 degrees about z, which is the same matrix). The rotation is the nearest rotation
    /// to the normalized columns (polar decomposition), so rounding noise in the input does not
    /// leak into it.
    ///
    /// # Errors
    ///
    /// - [`Error::NonFinite`] if `m` holds NaN or infinity.
    /// - [`Error::ProjectiveMatrix`] if the bottom row is not `0 0 0 1` (within 1e-6).
    /// - [`Error::SingularMatrix`] if a column is zero or the 3x3 is flat (its determinant is
    ///   below 1e-6 of the product of the column lengths).
    /// - [`Error::ShearedMatrix`] if the columns are not orthogonal: the largest |cos| between
    ///   two of them exceeds `shear_tolerance`. It carries that |cos|; [`decompose_polar`] gives
    ///   the nearest TRS instead.
    /// - [`Error::OutOfRange`] if a column is longer than `f32::MAX`, so the scale would be infinite.
    ///
    /// ```
    /// use nodrift::glam::{Mat4, Quat, Vec3};
    /// use nodrift::trs::Trs;
    /// let m = Mat4::from_scale_rotation_translation(Vec3::new(-1.0, 1.0, 1.0), Quat::from_rotation_y(1.0), Vec3::Z);
    /// let t = Trs::from_mat4(&m)?;
    /// assert!(t.scale.x < 0.0);
    /// assert!(t.to_mat4().abs_diff_eq(m, 1e-6));
    /// # Ok::<(), nodrift::Error>(())
    /// ```
    pub fn from_mat4_with_tolerance(m: &Mat4, shear_tolerance: f32) -> Result<Self> {
        let a = affine_3x3(m)?;
        let (len, det) = check_regular(&a)?;
        let shear = crate::matrix::shear_f64(&a);
        // Written so that a NaN tolerance accepts nothing.
        if !matches!(
            shear.partial_cmp(&f64::from(shear_tolerance)),
            Some(Ordering::Less | Ordering::Equal)
        ) {
            return Err(Error::ShearedMatrix {
                shear: shear as f32,
            });
        }
        let sign = if det < 0.0 { -1.0 } else { 1.0 };
        let n = DMat3::from_cols(
            a.x_axis * (sign / len.x),
            a.y_axis / len.y,
            a.z_axis / len.z,
        );
        let r = nearest_orthogonal(n).ok_or(Error::SingularMatrix {
            determinant: det as f32,
        })?;
        Ok(Self::new(
            m.w_axis.truncate(),
            crate::quat::shepperd(&r).as_quat(),
            to_f32_scale(DVec3::new(sign * len.x, len.y, len.z))?,
        ))
    }
}

/// The nearest translation, rotation and scale to any non-singular affine matrix, sheared or
/// not, and how far off they are.
///
/// The rotation is the orthogonal factor `Q` of the polar decomposition `A = Q P` of the 3x3
/// (the rotation closest to `A` in the Frobenius norm), computed by Higham's scaled Newton
/// iteration in `f64`; a reflection is moved to the x axis as in [`Trs::from_mat4`]. The scale
/// is the best diagonal for that rotation, `diag(R^T A)`, and `residual` is `|A - R S|_F`. For a
/// matrix that is a TRS this agrees with [`Trs::from_mat4`] and the residual is rounding-sized.
///
/// # Errors
///
/// [`Error::NonFinite`], [`Error::ProjectiveMatrix`], [`Error::SingularMatrix`] and
/// [`Error::OutOfRange`] as for [`Trs::from_mat4`]; shear is not an error here.
///
/// ```
/// use nodrift::glam::{Mat4, Vec4};
/// let sheared = Mat4::from_cols(Vec4::X, Vec4::new(0.1, 1.0, 0.0, 0.0), Vec4::Z, Vec4::W);
/// let p = nodrift::trs::decompose_polar(&sheared)?;
/// assert!(p.residual > 0.05 && p.residual < 0.1);
/// assert!(nodrift::trs::Trs::from_mat4(&sheared).is_err());
/// # Ok::<(), nodrift::Error>(())
/// ```
pub fn decompose_polar(m: &Mat4) -> Result<Polar> {
    let a = affine_3x3(m)?;
    let (_, det) = check_regular(&a)?;
    let mut q = nearest_orthogonal(a).ok_or(Error::SingularMatrix {
        determinant: det as f32,
    })?;
    if det < 0.0 {
        q.x_axis = -q.x_axis;
    }
    let s = DVec3::new(
        q.x_axis.dot(a.x_axis),
        q.y_axis.dot(a.y_axis),
        q.z_axis.dot(a.z_axis),
    );
    let residual = frobenius(&(a - q * DMat3::from_diagonal(s)));
    Ok(Polar {
        translation: m.w_axis.truncate(),
        rotation: crate::quat::shepperd(&q).as_quat(),
        scale: to_f32_scale(s)?,
        residual: residual as f32,
    })
}

#[inline]
fn is_identity(q: Quat) -> bool {
    q.x == 0.0 && q.y == 0.0 && q.z == 0.0 && q.w.abs() == 1.0
}

/// The upper 3x3 in `f64`, after checking that `m` is finite and affine.
fn affine_3x3(m: &Mat4) -> Result<DMat3> {
    if !m.is_finite() {
        return Err(Error::NonFinite { arg: "m" });
    }
    if (m.row(3) - Vec4::W).abs().max_element() > PROJECTIVE_TOLERANCE {
        return Err(Error::ProjectiveMatrix);
    }
    Ok(Mat3::from_mat4(*m).as_dmat3())
}

/// The column lengths and the determinant, or an error if the 3x3 is singular.
fn check_regular(a: &DMat3) -> Result<(DVec3, f64)> {
    let len = DVec3::new(a.x_axis.length(), a.y_axis.length(), a.z_axis.length());
    let det = a.determinant();
    if det.abs() <= SINGULAR_RATIO * len.x * len.y * len.z {
        return Err(Error::SingularMatrix {
            determinant: det as f32,
        });
    }
    Ok((len, det))
}

/// The scale in `f32`, or an error if it does not fit (columns of length above `f32::MAX`).
fn to_f32_scale(s: DVec3) -> Result<Vec3> {
    let v = s.as_vec3();
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::OutOfRange {
            arg: "m",
            expected: "columns no longer than f32::MAX",
        })
    }
}

/// The orthogonal polar factor of `a` (Higham's Newton iteration with Frobenius-norm scaling),
/// or `None` if `a` is singular. Quadratic convergence: a nearly orthogonal input takes 2-3 steps.
fn nearest_orthogonal(a: DMat3) -> Option<DMat3> {
    let mut x = a;
    for _ in 0..64 {
        let inv_t = inverse_transpose(&x)?;
        let diff_so_far = frobenius(&(x - inv_t));
        // Scaling speeds up the first steps; near convergence it only adds rounding.
        let g = if diff_so_far > 1e-3 {
            (frobenius(&inv_t) / frobenius(&x)).sqrt()
        } else {
            1.0
        };
        let next = (x * g + inv_t / g) * 0.5;
        let step = frobenius(&(next - x));
        x = next;
        if step <= 1e-14 {
            return Some(x);
        }
    }
    // 64 steps are far more than any non-singular input needs; take the result if it is orthogonal.
    let xtx_err = (x.transpose() * x - DMat3::IDENTITY)
        .to_cols_array()
        .into_iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    (xtx_err < 1e-9).then_some(x)
}

/// `(A^-1)^T`, whose columns are the cross products of `A`'s columns over the determinant.
fn inverse_transpose(a: &DMat3) -> Option<DMat3> {
    let det = a.determinant();
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = 1.0 / det;
    Some(DMat3::from_cols(
        a.y_axis.cross(a.z_axis) * inv,
        a.z_axis.cross(a.x_axis) * inv,
        a.x_axis.cross(a.y_axis) * inv,
    ))
}

/// The Frobenius norm.
fn frobenius(a: &DMat3) -> f64 {
    a.to_cols_array().iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// `t` when all its parts are finite: the inputs were, so infinity means an f32 overflow.
fn fits(t: Trs, expected: &'static str) -> Result<Trs> {
    if t.is_finite() {
        Ok(t)
    } else {
        Err(Error::OutOfRange {
            arg: "trs",
            expected,
        })
    }
}
