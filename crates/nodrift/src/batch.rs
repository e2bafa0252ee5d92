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
//! starts 16-byte aligned (as the storage of the JS package's `TransformPool` does) every
//! element is too, which suits SIMD loads. Alignment is not required: any `&[f32]` works.
//!
//! # Speed
//!
//! The hot kernels (products, compose, slerp) are written out as plain `f32`
//! arithmetic on arrays, in the operation order of glam's scalar backend, rather than through
//! glam's types: the npm package is built for size (`opt-level = "z"`), where the optimizer
//! does not inline glam's operators, and a call per operation would cost more than the math.
//! Written out, they compile to straight-line code at any optimization level.
//!
//! # Errors
//!
//! The element count is read from one argument (named in each function's docs); every other
//! slice must have exactly the matching length. A length that does not fit is an
//! [`Error::OutOfRange`] or [`Error::WrongLength`] naming the argument, returned before any
//! output is written ([`Kernel::count`] gives the same answer from the lengths alone, before
//! any data exists). The kernels do not check the values themselves (that would cost as
//! much as the math): NaN in, NaN out, and rotations are assumed to be unit quaternions as
//! everywhere in nodrift.

use glam::{Mat4, Quat, Vec3};

use crate::euler::{self, EulerOrder};
use crate::{Error, Result};
use crate::{interp, quat};

/// The batch kernels, for checking argument lengths before any data moves.
///
/// Each kernel function starts with [`Kernel::count`] on the lengths of its slices, so a caller
/// that knows the lengths before it has the data (the JS bindings, before copying arrays into
/// wasm memory; a job system, before splitting a batch) gets exactly the error the kernel would
/// return, from the one place that holds the rules.
///
/// ```
/// use nodrift::batch::{self, Kernel};
/// use nodrift::Error;
/// // compose_trs(translations, rotations, scales, out) for 2 transforms:
/// assert_eq!(Kernel::ComposeTrs.strides(), &[3, 4, 3, 16]);
/// assert_eq!(Kernel::ComposeTrs.count(&[6, 8, 6, 32]), Ok(2));
/// let e = Kernel::ComposeTrs.count(&[6, 8, 6, 31]);
/// assert_eq!(e, Err(Error::WrongLength { arg: "out", expected: 32, given: 31 }));
/// let mut out = [0.0; 31];
/// assert_eq!(batch::compose_trs(&[0.0; 6], &[0.0; 8], &[1.0; 6], &mut out), e.map(|_| ()));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// [`compose_trs`]`(translations, rotations, scales, out)`.
    ComposeTrs,
    /// [`mul_quats`]`(a, b, out)`.
    MulQuats,
    /// [`hamilton_quats`]`(a, b, out)`.
    HamiltonQuats,
    /// [`mul_mat4s`]`(a, b, out)`.
    MulMat4s,
    /// [`slerp_quats`]`(a, b, t, out)`; its `t` is a number, not a slice.
    SlerpQuats,
    /// [`slerp_quats_each`]`(a, b, t, out)`.
    SlerpQuatsEach,
    /// [`transform_points`]`(matrix, points, out)`.
    TransformPoints,
    /// [`rotate_vec3s`]`(rotations, vectors, out)`.
    RotateVec3s,
    /// [`from_euler`]`(order, angles, out)`.
    FromEuler,
    /// [`to_euler`]`(order, quats, out)`.
    ToEuler,
    /// [`normalize_quats`]`(quats, out)`.
    NormalizeQuats,
}

/// The length of a fixed-size argument (stride 0): one 4x4 matrix.
const FIXED: usize = 16;

const QUATS: &str = "a length that is a multiple of 4 (x, y, z, w per quaternion)";
const VEC3S: &str = "a length that is a multiple of 3 (x, y, z per element)";
const MAT4S: &str = "a length that is a multiple of 16 (one column-major 4x4 matrix per element)";

impl Kernel {
    /// Whether the kernel rejects values (zero or non-finite quaternions, non-finite `t`) and
    /// can so stop part-way, with `out` partly written: slerp, Euler extraction, normalize.
    #[inline]
    #[must_use]
    pub const fn checks_values(self) -> bool {
        matches!(
            self,
            Self::SlerpQuats | Self::SlerpQuatsEach | Self::ToEuler | Self::NormalizeQuats
        )
    }

    /// The error the kernel returns for these input values (inputs in the order of its slice
    /// parameters; `t` the parameter of [`Kernel::SlerpQuats`]), found without computing the
    /// results, so a caller can check a whole batch before writing anything. `Ok` for the
    /// kernels that do not check values. Lengths are assumed valid (see [`Kernel::count`]).
    ///
    /// # Errors
    ///
    /// Exactly the error the kernel itself would return for the first element it rejects.
    pub fn check_values(self, inputs: [&[f32]; 3], t: f32) -> Result<()> {
        // A quaternion is rejected when it is not finite or all zero (its f64 length is 0).
        let bad = |q: &[f32; 4], arg: &'static str| -> Result<()> {
            if !q.iter().all(|v| v.is_finite()) {
                Err(Error::NonFinite { arg })
            } else if q.iter().all(|v| *v == 0.0) {
                Err(Error::ZeroLength { arg })
            } else {
                Ok(())
            }
        };
        let [a, b, c] = inputs;
        let (a, _) = a.as_chunks::<4>();
        let (b, _) = b.as_chunks::<4>();
        match self {
            Self::SlerpQuats => {
                if !t.is_finite() {
                    return Err(Error::NonFinite { arg: "t" });
                }
                a.iter().zip(b).try_for_each(|(a, b)| {
                    bad(a, "a")?;
                    bad(b, "b")
                })
            }
            Self::SlerpQuatsEach => a.iter().zip(b).zip(c).try_for_each(|((a, b), t)| {
                if !t.is_finite() {
                    return Err(Error::NonFinite { arg: "t" });
                }
                bad(a, "a")?;
                bad(b, "b")
            }),
            Self::ToEuler => a.iter().try_for_each(|q| bad(q, "q")),
            Self::NormalizeQuats => a.iter().try_for_each(|q| bad(q, "quats")),
            _ => Ok(()),
        }
    }

    /// Every kernel, in declaration order.
    pub const ALL: [Self; 11] = [
        Self::ComposeTrs,
        Self::MulQuats,
        Self::HamiltonQuats,
        Self::MulMat4s,
        Self::SlerpQuats,
        Self::SlerpQuatsEach,
        Self::TransformPoints,
        Self::RotateVec3s,
        Self::FromEuler,
        Self::ToEuler,
        Self::NormalizeQuats,
    ];

    /// Floats per element of each slice argument, in the order of the kernel function's slice
    /// parameters, `out` last; 0 marks a fixed-size argument ([`transform_points`]' `matrix`,
    /// always 16 floats).
    #[inline]
    #[must_use]
    pub const fn strides(self) -> &'static [usize] {
        match self {
            Self::ComposeTrs => &[3, 4, 3, 16],
            Self::MulQuats | Self::HamiltonQuats | Self::SlerpQuats => &[4, 4, 4],
            Self::MulMat4s => &[16, 16, 16],
            Self::SlerpQuatsEach => &[4, 4, 1, 4],
            Self::TransformPoints => &[0, 3, 3],
            Self::RotateVec3s => &[4, 3, 3],
            Self::FromEuler => &[3, 4],
            Self::ToEuler => &[4, 3],
            Self::NormalizeQuats => &[4, 4],
        }
    }

    /// The names of the slice arguments, in the order of [`Kernel::strides`]: the `arg` of
    /// the errors.
    const fn args(self) -> &'static [&'static str] {
        match self {
            Self::ComposeTrs => &["translations", "rotations", "scales", "out"],
            Self::MulQuats | Self::HamiltonQuats | Self::MulMat4s | Self::SlerpQuats => {
                &["a", "b", "out"]
            }
            Self::SlerpQuatsEach => &["a", "b", "t", "out"],
            Self::TransformPoints => &["matrix", "points", "out"],
            Self::RotateVec3s => &["rotations", "vectors", "out"],
            Self::FromEuler => &["angles", "out"],
            Self::ToEuler | Self::NormalizeQuats => &["quats", "out"],
        }
    }

    /// The argument the element count is read from (its index in [`Kernel::strides`]) and what
    /// its length must be, in words: each kernel's documented "`n` is `x.len() / k`".
    const fn counted(self) -> (usize, &'static str) {
        match self {
            Self::ComposeTrs => (1, QUATS),
            Self::TransformPoints => (1, VEC3S),
            Self::MulMat4s => (0, MAT4S),
            Self::FromEuler => (0, VEC3S),
            Self::MulQuats
            | Self::HamiltonQuats
            | Self::SlerpQuats
            | Self::SlerpQuatsEach
            | Self::RotateVec3s
            | Self::ToEuler
            | Self::NormalizeQuats => (0, QUATS),
        }
    }

    /// The element count for slices of these lengths (same order as [`Kernel::strides`]), or
    /// the error the kernel itself returns for them (same variant, same arg name, same
    /// message).
    ///
    /// Checked in a fixed order: a fixed-size argument first, then the argument the count is
    /// read from (its length must be a multiple of its stride), then the others in parameter
    /// order (each must hold exactly `n` elements). Never panics, whatever the lengths.
    ///
    /// # Errors
    ///
    /// - [`Error::WrongLength`] for a fixed-size argument that is not 16 floats, or a slice
    ///   that does not hold exactly `n` elements.
    /// - [`Error::OutOfRange`] naming the argument the count is read from, when its length is
    ///   not a multiple of its stride.
    /// - [`Error::OutOfRange`] (`lens`) when `lens` does not have one entry per slice
    ///   argument.
    ///
    /// ```
    /// use nodrift::batch::Kernel;
    /// use nodrift::Error;
    /// assert_eq!(Kernel::TransformPoints.count(&[16, 30, 30]), Ok(10));
    /// assert!(matches!(Kernel::MulQuats.count(&[6, 6, 6]), Err(Error::OutOfRange { arg: "a", .. })));
    /// assert!(matches!(Kernel::MulQuats.count(&[4, 4]), Err(Error::OutOfRange { arg: "lens", .. })));
    /// ```
    pub fn count(self, lens: &[usize]) -> Result<usize> {
        let strides = self.strides();
        let args = self.args();
        if lens.len() != strides.len() {
            return Err(Error::OutOfRange {
                arg: "lens",
                expected: "one length per slice argument",
            });
        }
        // Fixed-size arguments first: their check does not depend on the count.
        for ((&len, &stride), &arg) in lens.iter().zip(strides).zip(args) {
            if stride == 0 && len != FIXED {
                return Err(Error::WrongLength {
                    arg,
                    expected: FIXED,
                    given: len,
                });
            }
        }
        let (lead, what) = self.counted();
        let (len, stride) = (lens[lead], strides[lead]);
        if !len.is_multiple_of(stride) {
            return Err(Error::OutOfRange {
                arg: args[lead],
                expected: what,
            });
        }
        let n = len / stride;
        for (i, ((&len, &stride), &arg)) in lens.iter().zip(strides).zip(args).enumerate() {
            if i == lead || stride == 0 {
                continue;
            }
            // Saturating: `n` elements of a wider stride than the counted one need not fit in
            // usize, and then no slice has that length, so the error stays right.
            let expected = n.saturating_mul(stride);
            if len != expected {
                return Err(Error::WrongLength {
                    arg,
                    expected,
                    given: len,
                });
            }
        }
        Ok(n)
    }
}

#[inline]
fn quat(c: &[f32; 4]) -> Quat {
    Quat::from_xyzw(c[0], c[1], c[2], c[3])
}

/// `T * R * S` as a column-major array, as glam's `Mat4::from_scale_rotation_translation`.
#[inline(always)]
fn compose(t: &[f32; 3], r: &[f32; 4], s: &[f32; 3]) -> [f32; 16] {
    let [x, y, z, w] = *r;
    let (x2, y2, z2) = (x + x, y + y, z + z);
    let (xx, xy, xz) = (x * x2, x * y2, x * z2);
    let (yy, yz, zz) = (y * y2, y * z2, z * z2);
    let (wx, wy, wz) = (w * x2, w * y2, w * z2);
    let [sx, sy, sz] = *s;
    [
        (1.0 - (yy + zz)) * sx,
        (xy + wz) * sx,
        (xz - wy) * sx,
        0.0,
        (xy - wz) * sy,
        (1.0 - (xx + zz)) * sy,
        (yz + wx) * sy,
        0.0,
        (xz + wy) * sz,
        (yz - wx) * sz,
        (1.0 - (xx + yy)) * sz,
        0.0,
        t[0],
        t[1],
        t[2],
        1.0,
    ]
}

/// The Hamilton product `a * b` of `[x, y, z, w]` arrays.
#[inline(always)]
fn qmul(a: &[f32; 4], b: &[f32; 4]) -> [f32; 4] {
    let [x0, y0, z0, w0] = *a;
    let [x1, y1, z1, w1] = *b;
    [
        w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1,
        w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1,
        w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1,
        w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1,
    ]
}

/// `q / |q|` in f32, or `q` itself when `|q|²` is zero or not finite: `1 / sqrt(0)` is
/// infinite and `0 * inf` NaN, so a zero product stays zero rather than turning into NaN.
#[inline(always)]
fn renormalize(q: [f32; 4]) -> [f32; 4] {
    let n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if n2 > 0.0 && n2.is_finite() {
        let inv = 1.0 / n2.sqrt();
        [q[0] * inv, q[1] * inv, q[2] * inv, q[3] * inv]
    } else {
        q
    }
}

/// `q v q^-1` for a unit `q`: `v (w² - |b|²) + 2 (v · b) b + 2 w (b × v)`.
#[inline(always)]
fn qrotate(q: &[f32; 4], v: &[f32; 3]) -> [f32; 3] {
    let [bx, by, bz, w] = *q;
    let [vx, vy, vz] = *v;
    let k = w * w - (bx * bx + by * by + bz * bz);
    let d = 2.0 * (vx * bx + vy * by + vz * bz);
    let w2 = w * 2.0;
    [
        vx * k + bx * d + (by * vz - bz * vy) * w2,
        vy * k + by * d + (bz * vx - bx * vz) * w2,
        vz * k + bz * d + (bx * vy - by * vx) * w2,
    ]
}

/// `a * b` of column-major 4x4 arrays.
#[inline(always)]
fn mat4_mul(a: &[f32; 16], b: &[f32; 16]) -> [f32; 16] {
    let mut o = [0.0; 16];
    for c in 0..4 {
        let [b0, b1, b2, b3] = [b[4 * c], b[4 * c + 1], b[4 * c + 2], b[4 * c + 3]];
        for r in 0..4 {
            o[4 * c + r] = a[r] * b0 + a[4 + r] * b1 + a[8 + r] * b2 + a[12 + r] * b3;
        }
    }
    o
}

/// Composes `n` transforms from translation, rotation and scale into column-major 4x4
/// matrices: `out[i] = T(translations[i]) * R(rotations[i]) * S(scales[i])`, the same matrix
/// as [`Mat4::from_scale_rotation_translation`] and `Trs::to_mat4` compute it (the same
/// formula; equal to the last bit with glam's scalar backend, within an ulp of its SIMD ones).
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
    Kernel::ComposeTrs.count(&[translations.len(), rotations.len(), scales.len(), out.len()])?;
    let (t, _) = translations.as_chunks::<3>();
    let (r, _) = rotations.as_chunks::<4>();
    let (s, _) = scales.as_chunks::<3>();
    let (m, _) = out.as_chunks_mut::<16>();
    for (((m, t), r), s) in m.iter_mut().zip(t).zip(r).zip(s) {
        *m = compose(t, r, s);
    }
    Ok(())
}

/// Multiplies `n` pairs of rotations, drift-free: `out[i] = a[i] * b[i]` (apply `b[i]` first,
/// then `a[i]`, as `Quat * Quat` in glam and `multiplyQuaternions(a, b)` in three.js),
/// renormalized.
///
/// The f32 Hamilton product of [`hamilton_quats`], then multiplied by `1 / sqrt(|p|²)` in f32,
/// as [`quat::mul`] does one at a time (in f64 there): chained frame after frame, `|q|` stays
/// within 1e-6 of 1 (10^6 products), where the raw product random-walks away from it. A
/// product of zero or non-finite length is left as it is (zero stays zero: no NaN from finite
/// input).
///
/// `n` is `a.len() / 4`; `b` and `out` must hold `4 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit.
pub fn mul_quats(a: &[f32], b: &[f32], out: &mut [f32]) -> Result<()> {
    Kernel::MulQuats.count(&[a.len(), b.len(), out.len()])?;
    let (a, _) = a.as_chunks::<4>();
    let (b, _) = b.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<4>();
    for ((o, a), b) in o.iter_mut().zip(a).zip(b) {
        *o = renormalize(qmul(a, b));
    }
    Ok(())
}

/// Hamilton products of `n` pairs of quaternions: `out[i] = a[i] * b[i]`, exactly the f32
/// product, not renormalized (as [`quat::hamilton`] one at a time). One product of unit
/// quaternions is unit to within a few ulp; to chain rotations, use [`mul_quats`].
///
/// `n` is `a.len() / 4`; `b` and `out` must hold `4 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit.
pub fn hamilton_quats(a: &[f32], b: &[f32], out: &mut [f32]) -> Result<()> {
    Kernel::HamiltonQuats.count(&[a.len(), b.len(), out.len()])?;
    let (a, _) = a.as_chunks::<4>();
    let (b, _) = b.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<4>();
    for ((o, a), b) in o.iter_mut().zip(a).zip(b) {
        *o = qmul(a, b);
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
    Kernel::MulMat4s.count(&[a.len(), b.len(), out.len()])?;
    let (a, _) = a.as_chunks::<16>();
    let (b, _) = b.as_chunks::<16>();
    let (o, _) = out.as_chunks_mut::<16>();
    for ((o, a), b) in o.iter_mut().zip(a).zip(b) {
        *o = mat4_mul(a, b);
    }
    Ok(())
}

/// Spherical linear interpolation of `n` pairs at one parameter `t`:
/// `out[i] = slerp(a[i], b[i], t)` along the shorter arc, within 1e-6 rad of
/// [`interp::slerp`] (measured worst: about 3e-7), also for nearly identical and nearly
/// opposite pairs. Inputs need not be unit; the results are.
///
/// For speed it does not use `sin` and `acos`: for `t` in `[0, 1]` the slerp weights
/// `sin((1 - t) θ) / sin θ` and `sin(t θ) / sin θ` are evaluated in `f32` as polynomials in
/// `cos θ - 1` (Eberly, "A Fast and Accurate Algorithm for Computing SLERP", 2011), which is
/// accurate over the whole half-sphere after the shorter-arc sign flip and vectorizes.
/// For `t` outside `[0, 1]` and for inputs that are zero or not finite it falls back to
/// [`interp::slerp`] per element (which also reports the error).
///
/// `n` is `a.len() / 4`; `b` and `out` must hold `4 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit; the
/// error of [`interp::slerp`] for the first pair it rejects (non-finite `t` or element, zero
/// quaternion), with `out` holding the results before it.
pub fn slerp_quats(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> Result<()> {
    Kernel::SlerpQuats.count(&[a.len(), b.len(), out.len()])?;
    if !t.is_finite() {
        return Err(Error::NonFinite { arg: "t" });
    }
    let w = Weights::new(t);
    // Four pairs at a time: four independent chains of the series, which the processor
    // overlaps.
    let (a4, a1) = a.as_chunks::<16>();
    let (b4, b1) = b.as_chunks::<16>();
    let (o4, o1) = out.as_chunks_mut::<16>();
    for ((o, a), b) in o4.iter_mut().zip(a4).zip(b4) {
        let (a, _) = a.as_chunks::<4>();
        let (b, _) = b.as_chunks::<4>();
        let pairs = [
            prepare(&a[0], &b[0]),
            prepare(&a[1], &b[1]),
            prepare(&a[2], &b[2]),
            prepare(&a[3], &b[3]),
        ];
        let xm1 = |k: usize| pairs[k].map_or(0.0, |p| p.2);
        let (wa, wb) = w.eval4([xm1(0), xm1(1), xm1(2), xm1(3)]);
        let (o, _) = o.as_chunks_mut::<4>();
        for k in 0..4 {
            o[k] = match finish(pairs[k], wa[k], wb[k]) {
                Some(q) => q,
                None => interp::slerp_exact(quat(&a[k]), quat(&b[k]), t)?.to_array(),
            };
        }
    }
    let (a1, _) = a1.as_chunks::<4>();
    let (b1, _) = b1.as_chunks::<4>();
    let (o1, _) = o1.as_chunks_mut::<4>();
    for ((o, a), b) in o1.iter_mut().zip(a1).zip(b1) {
        let p = prepare(a, b);
        let (wa, wb) = w.eval(p.map_or(0.0, |p| p.2));
        *o = match finish(p, wa, wb) {
            Some(q) => q,
            None => interp::slerp_exact(quat(a), quat(b), t)?.to_array(),
        };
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
    Kernel::SlerpQuatsEach.count(&[a.len(), b.len(), t.len(), out.len()])?;
    let (a, _) = a.as_chunks::<4>();
    let (b, _) = b.as_chunks::<4>();
    let (o, _) = out.as_chunks_mut::<4>();
    for (((o, a), b), t) in o.iter_mut().zip(a).zip(b).zip(t) {
        if !t.is_finite() {
            return Err(Error::NonFinite { arg: "t" });
        }
        let p = prepare(a, b);
        let (wa, wb) = Weights::new(*t).eval(p.map_or(0.0, |p| p.2));
        *o = match finish(p, wa, wb) {
            Some(q) => q,
            None => interp::slerp_exact(quat(a), quat(b), *t)?.to_array(),
        };
    }
    Ok(())
}

/// Terms of Eberly's series: 16 in f32 keep its truncation error at 3e-8 for all `cos θ` in
/// `[0, 1]` and `s` in `[0, 1]` (8 terms, as in the paper's listing, leave 2e-5).
const EBERLY_N: usize = 16;
/// The last term is scaled by `1 + mu` to stand in for the tail; this `1 + mu` minimizes the
/// maximum error for 16 terms (found numerically).
const EBERLY_ONE_PLUS_MU: f32 = 1.916_672_1;

/// `[u, v]` with `u[i] = 1 / (k (2k + 1))` and `v[i] = k / (2k + 1)` for `k = i + 1`, the last
/// pair times `1 + mu`.
const EBERLY: [[f32; EBERLY_N]; 2] = {
    let mut c = [[0.0; EBERLY_N]; 2];
    let mut i = 0;
    while i < EBERLY_N {
        let k = (i + 1) as f32;
        let scale = if i + 1 == EBERLY_N {
            EBERLY_ONE_PLUS_MU
        } else {
            1.0
        };
        c[0][i] = scale / (k * (2.0 * k + 1.0));
        c[1][i] = scale * k / (2.0 * k + 1.0);
        i += 1;
    }
    c
};

/// The two slerp weights `sin((1 - t) θ) / sin θ` and `sin(t θ) / sin θ` as functions of
/// `x - 1 = cos θ - 1`, by Eberly's series `s (1 + c0 (x - 1) (1 + c1 (x - 1) (1 + ...)))` with
/// `c_i = u_i s² - v_i`, for `s = 1 - t` and `s = t`. `None` for `t` outside `[0, 1]`, where
/// the series does not hold.
struct Weights(Option<([f32; EBERLY_N], [f32; EBERLY_N], f32)>);

impl Weights {
    #[inline]
    fn new(t: f32) -> Self {
        if !(0.0..=1.0).contains(&t) {
            return Self(None);
        }
        let d = 1.0 - t;
        let (t2, d2) = (t * t, d * d);
        let ct = core::array::from_fn(|i| EBERLY[0][i] * t2 - EBERLY[1][i]);
        let cd = core::array::from_fn(|i| EBERLY[0][i] * d2 - EBERLY[1][i]);
        Self(Some((cd, ct, t)))
    }

    /// `(weight of a, weight of b)`, NaN when `t` is out of range (the caller falls back).
    #[inline]
    fn eval(&self, xm1: f32) -> (f32, f32) {
        let Some((cd, ct, t)) = &self.0 else {
            return (f32::NAN, f32::NAN);
        };
        let (mut ad, mut at) = (1.0, 1.0);
        for i in (0..EBERLY_N).rev() {
            ad = 1.0 + cd[i] * xm1 * ad;
            at = 1.0 + ct[i] * xm1 * at;
        }
        ((1.0 - t) * ad, t * at)
    }

    /// [`Weights::eval`] for four `x - 1` at once (four independent chains, which the
    /// processor overlaps).
    #[inline]
    fn eval4(&self, xm1: [f32; 4]) -> ([f32; 4], [f32; 4]) {
        let Some((cd, ct, t)) = &self.0 else {
            return ([f32::NAN; 4], [f32::NAN; 4]);
        };
        let (ad, at) = series4(cd, ct, xm1);
        let d = 1.0 - t;
        (
            [ad[0] * d, ad[1] * d, ad[2] * d, ad[3] * d],
            [at[0] * t, at[1] * t, at[2] * t, at[3] * t],
        )
    }
}

/// Both chains of the series for four `x - 1`: with SIMD128 in one `v128` each (the
/// intrinsics compile to single instructions at any optimization level), else in scalars.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn series4(cd: &[f32; EBERLY_N], ct: &[f32; EBERLY_N], xm1: [f32; 4]) -> ([f32; 4], [f32; 4]) {
    use core::arch::wasm32::{
        f32x4, f32x4_add, f32x4_extract_lane as lane, f32x4_mul, f32x4_splat,
    };
    let x = f32x4(xm1[0], xm1[1], xm1[2], xm1[3]);
    let one = f32x4_splat(1.0);
    let (mut ad, mut at) = (one, one);
    for i in (0..EBERLY_N).rev() {
        ad = f32x4_add(one, f32x4_mul(f32x4_mul(x, f32x4_splat(cd[i])), ad));
        at = f32x4_add(one, f32x4_mul(f32x4_mul(x, f32x4_splat(ct[i])), at));
    }
    (
        [lane::<0>(ad), lane::<1>(ad), lane::<2>(ad), lane::<3>(ad)],
        [lane::<0>(at), lane::<1>(at), lane::<2>(at), lane::<3>(at)],
    )
}

/// Both chains of the series for four `x - 1`, in scalars.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
fn series4(cd: &[f32; EBERLY_N], ct: &[f32; EBERLY_N], xm1: [f32; 4]) -> ([f32; 4], [f32; 4]) {
    let (mut ad, mut at) = ([1.0f32; 4], [1.0f32; 4]);
    for i in (0..EBERLY_N).rev() {
        for k in 0..4 {
            ad[k] = 1.0 + cd[i] * xm1[k] * ad[k];
            at[k] = 1.0 + ct[i] * xm1[k] * at[k];
        }
    }
    (ad, at)
}

/// A pair ready for the series: `a / |a|`, `±b / |b|` in `a`'s hemisphere, and `cos θ - 1`.
type Prepared = ([f32; 4], [f32; 4], f32);

/// Normalizes a pair for the series and puts `b` in `a`'s hemisphere, or `None` for a zero,
/// tiny, huge or non-finite input (left to the f64 slerp).
fn prepare(a: &[f32; 4], b: &[f32; 4]) -> Option<Prepared> {
    let [ax, ay, az, aw] = *a;
    let [bx, by, bz, bw] = *b;
    let la = (ax * ax + ay * ay + az * az + aw * aw).sqrt();
    let lb = (bx * bx + by * by + bz * bz + bw * bw).sqrt();
    // Written so that NaN fails.
    if !(la > 1e-18 && lb > 1e-18 && la < 1e18 && lb < 1e18) {
        return None;
    }
    // The hemisphere is chosen by the sign of the dot product in f64 of the inputs as given,
    // as `interp::slerp` does, so both go the same way round for rotations 180 degrees apart.
    let d = f64::from(ax) * f64::from(bx)
        + f64::from(ay) * f64::from(by)
        + f64::from(az) * f64::from(bz)
        + f64::from(aw) * f64::from(bw);
    let ia = 1.0 / la;
    let ib = if d < 0.0 { -1.0 / lb } else { 1.0 / lb };
    let a = [ax * ia, ay * ia, az * ia, aw * ia];
    let b = [bx * ib, by * ib, bz * ib, bw * ib];
    let x = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    Some((a, b, x.clamp(0.0, 1.0) - 1.0))
}

/// One slerp by the polynomial weights, or `None` when this path cannot take it (`t` outside
/// `[0, 1]`, zero, huge or non-finite inputs): the caller then uses [`interp::slerp_exact`].
#[inline]
pub(crate) fn slerp_one(a: Quat, b: Quat, t: f32) -> Option<Quat> {
    let (a, b, xm1) = prepare(&a.to_array(), &b.to_array())?;
    let (wa, wb) = Weights::new(t).eval(xm1);
    // Normalized in f64, not f32 as in the kernels: a single value is held to |q| - 1 within
    // 1e-7 (the value API's promise); f32 normalization leaves up to about 1.2e-7.
    let q = glam::DVec4::from_array(core::array::from_fn(|i| f64::from(a[i] * wa + b[i] * wb)));
    let len = q.length();
    if len.is_finite() && len > 0.5 {
        Some(Quat::from_vec4((q / len).as_vec4()))
    } else {
        None
    }
}

/// `normalize(wa a + wb b)`, or `None` if anything went wrong (then the f64 slerp decides).
fn finish(pair: Option<Prepared>, wa: f32, wb: f32) -> Option<[f32; 4]> {
    let (a, b, _) = pair?;
    let q = [
        a[0] * wa + b[0] * wb,
        a[1] * wa + b[1] * wb,
        a[2] * wa + b[2] * wb,
        a[3] * wa + b[3] * wb,
    ];
    let len = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    if len.is_finite() && len > 0.5 {
        let inv = 1.0 / len;
        Some([q[0] * inv, q[1] * inv, q[2] * inv, q[3] * inv])
    } else {
        None
    }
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
    Kernel::TransformPoints.count(&[matrix.len(), points.len(), out.len()])?;
    // `count` checked that `matrix` is exactly 16 floats, so this does not panic.
    let m = Mat4::from_cols_slice(matrix);
    let affine = m.row(3) == glam::Vec4::W;
    let (p, _) = points.as_chunks::<3>();
    let (o, _) = out.as_chunks_mut::<3>();
    // glam's SIMD point transforms are fast here, unlike its other operators (measured).
    if affine {
        for (o, p) in o.iter_mut().zip(p) {
            *o = m.transform_point3(Vec3::from_array(*p)).to_array();
        }
    } else {
        for (o, p) in o.iter_mut().zip(p) {
            *o = m.project_point3(Vec3::from_array(*p)).to_array();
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
    Kernel::RotateVec3s.count(&[rotations.len(), vectors.len(), out.len()])?;
    let (r, _) = rotations.as_chunks::<4>();
    let (v, _) = vectors.as_chunks::<3>();
    let (o, _) = out.as_chunks_mut::<3>();
    for ((o, r), v) in o.iter_mut().zip(r).zip(v) {
        *o = qrotate(r, v);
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
    Kernel::FromEuler.count(&[angles.len(), out.len()])?;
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
    Kernel::ToEuler.count(&[quats.len(), out.len()])?;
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
    Kernel::NormalizeQuats.count(&[quats.len(), out.len()])?;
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
