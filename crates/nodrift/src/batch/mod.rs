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
//! The kernels work on four elements at a time in structure-of-arrays form (private modules
//! `lanes`, `soa`, `slerp`, `euler`): one `v128` per component with wasm's SIMD128, which the
//! npm package is built with, plain per-lane arithmetic elsewhere, and the same bits either
//! way (only exactly rounded IEEE operations). The last one to three elements are padded to a
//! whole group, so they go through the same code. While one group is computed, the memory of
//! a group further on is read, so that it is in cache when the kernel gets there (wasm has no
//! prefetch instruction).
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

mod euler;
mod lanes;
mod lanes64;
mod slerp;
mod soa;

pub(crate) use lanes64::F64x2;
pub(crate) use slerp::slerp_one;
pub(crate) use soa::{hamilton, rotation_columns};

use glam::Quat;

use lanes::F32x4;
use soa::Quat4;

use crate::euler::EulerOrder;
use crate::quat;
use crate::{Error, Result};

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

/// The last `rest.len() < N` floats of a slice, followed by `fill`: the batch's tail as one
/// more whole group of four elements, so it runs through the same code as the rest.
#[inline]
fn padded<const N: usize>(rest: &[f32], fill: [f32; N]) -> [f32; N] {
    let mut a = fill;
    a[..rest.len()].copy_from_slice(rest);
    a
}

/// Reads one float of every 64-byte line of `slices` before a compute-bound kernel works on
/// them: these loads are independent, so the processor fetches many lines at once, where
/// [`ahead`]'s loads, behind a kernel's long chains of arithmetic, would each hold up the
/// instructions behind them (measured: slerp 25 -> 16 ns per pair with cold caches). For
/// the memory-bound kernels [`ahead`] is as good and needs no blocks.
#[inline(always)]
pub(crate) fn touch(slices: &[&[f32]]) {
    let mut lines = 0u32;
    for s in slices {
        for x in s.iter().step_by(16) {
            lines |= x.to_bits();
        }
    }
    core::hint::black_box(lines);
}

/// Groups of four elements per block of [`touch`]: 256 elements.
const BLOCK: usize = 64;

/// How far ahead [`ahead`] reads, in groups of four elements.
const AHEAD: usize = 16;

/// Reads one float of each 64-byte line of the group `AHEAD` groups after `g`, if there is
/// one, so it is in cache when the kernel gets there. Wasm has no prefetch instruction, and
/// the kernels' own loads, behind long chains of arithmetic, would otherwise wait for memory
/// one by one; these are independent of everything, so the processor fetches many at once.
/// The caller ORs the results together and passes them to `black_box`, to keep the loads.
#[inline(always)]
pub(crate) fn ahead<const N: usize>(x: &[[f32; N]], g: usize) -> u32 {
    x.get(g + AHEAD).map_or(0, |x| {
        x.iter().step_by(16).fold(0, |acc, v| acc | v.to_bits())
    })
}

/// Identity quaternions, to pad a tail of quaternions.
const IDENTITY4: [f32; 16] = [
    0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
];

/// `out[i] = f(a[i], b[i])` for quaternions, four at a time.
#[inline(always)]
fn quat_pairs<F: Fn(Quat4, Quat4) -> Quat4>(a: &[f32], b: &[f32], out: &mut [f32], f: F) {
    let (a4, a1) = a.as_chunks::<16>();
    let (b4, b1) = b.as_chunks::<16>();
    let (o4, o1) = out.as_chunks_mut::<16>();
    quat_groups(a4, b4, o4, &f);
    if !o1.is_empty() {
        let mut o = [[0.0; 16]];
        quat_groups(
            &[padded(a1, IDENTITY4)],
            &[padded(b1, IDENTITY4)],
            &mut o,
            &f,
        );
        o1.copy_from_slice(&o[0][..o1.len()]);
    }
}

/// The loop of [`quat_pairs`], out of line: one copy of the SIMD code for the body and the
/// padded tail (the package's size budget), called once for each.
#[inline(never)]
fn quat_groups<F: Fn(Quat4, Quat4) -> Quat4>(
    a: &[[f32; 16]],
    b: &[[f32; 16]],
    o: &mut [[f32; 16]],
    f: &F,
) {
    let mut lines = 0;
    for g in 0..o.len() {
        lines |= ahead(a, g) | ahead(b, g) | ahead(o, g);
        lanes::store4(f(lanes::load4(&a[g]), lanes::load4(&b[g])), &mut o[g]);
    }
    core::hint::black_box(lines);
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

/// The loop of [`compose_trs`] (out of line, as [`quat_groups`]).
#[inline(never)]
fn compose_groups(t: &[[f32; 12]], r: &[[f32; 16]], s: &[[f32; 12]], m: &mut [[f32; 64]]) {
    let mut lines = 0;
    for g in 0..m.len() {
        lines |= ahead(t, g) | ahead(r, g) | ahead(s, g) | ahead(m, g);
        soa::compose(
            lanes::load3(&t[g]),
            lanes::load4(&r[g]),
            lanes::load3(&s[g]),
            &mut m[g],
        );
    }
    core::hint::black_box(lines);
}

/// Composes `n` transforms from translation, rotation and scale into column-major 4x4
/// matrices: `out[i] = T(translations[i]) * R(rotations[i]) * S(scales[i])`, the same matrix
/// as [`glam::Mat4::from_scale_rotation_translation`] and `Trs::to_mat4` compute it (the same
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
    let (t4, t1) = translations.as_chunks::<12>();
    let (r4, r1) = rotations.as_chunks::<16>();
    let (s4, s1) = scales.as_chunks::<12>();
    let (m4, m1) = out.as_chunks_mut::<64>();
    compose_groups(t4, r4, s4, m4);
    if !m1.is_empty() {
        let (t, r, s) = (
            padded(t1, [0.0; 12]),
            padded(r1, IDENTITY4),
            padded(s1, [1.0; 12]),
        );
        let mut m = [[0.0; 64]];
        compose_groups(&[t], &[r], &[s], &mut m);
        m1.copy_from_slice(&m[0][..m1.len()]);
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
    quat_pairs(a, b, out, |a, b| soa::renormalize(soa::hamilton(a, b)));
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
    quat_pairs(a, b, out, soa::hamilton);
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
/// `out[i] = slerp(a[i], b[i], t)` along the shorter arc, within 1e-6 rad of the f64
/// [`crate::interp::slerp_exact`], also for nearly identical and nearly opposite pairs.
/// Inputs need not be unit; the results are.
///
/// For speed it does not use `sin` and `acos`: for `t` in `[0, 1]` the slerp weights
/// `sin((1 - t) θ) / sin θ` and `sin(t θ) / sin θ` are evaluated in `f32` as polynomials in
/// `cos θ - 1` (Eberly, "A Fast and Accurate Algorithm for Computing SLERP", 2011), which is
/// accurate over the whole half-sphere after the shorter-arc sign flip and vectorizes.
/// For `t` outside `[0, 1]` and for inputs that are zero, tiny, huge or not finite it falls
/// back to [`crate::interp::slerp_exact`] per element (which also reports the error).
///
/// `n` is `a.len() / 4`; `b` and `out` must hold `4 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit; the
/// error of [`crate::interp::slerp_exact`] for the first pair it rejects (non-finite `t` or element, zero
/// quaternion), with `out` holding the results before it.
pub fn slerp_quats(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> Result<()> {
    Kernel::SlerpQuats.count(&[a.len(), b.len(), out.len()])?;
    if !t.is_finite() {
        return Err(Error::NonFinite { arg: "t" });
    }
    slerp::run(a, b, slerp::Param::All(t), out)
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
    slerp::run(a, b, slerp::Param::Each(t), out)
}

/// The loop of [`transform_points`] (out of line, as [`quat_groups`]); `PROJECT` divides by
/// `w`.
#[inline(never)]
fn transform_groups<const PROJECT: bool>(m: &[F32x4; 16], p: &[[f32; 12]], o: &mut [[f32; 12]]) {
    let mut lines = 0;
    for g in 0..o.len() {
        lines |= ahead(p, g) | ahead(o, g);
        lanes::store3(
            soa::transform_point(m, lanes::load3(&p[g]), PROJECT),
            &mut o[g],
        );
    }
    core::hint::black_box(lines);
}

/// The loop of [`rotate_vec3s`] (out of line, as [`quat_groups`]).
#[inline(never)]
fn rotate_groups(r: &[[f32; 16]], v: &[[f32; 12]], o: &mut [[f32; 12]]) {
    let mut lines = 0;
    for g in 0..o.len() {
        lines |= ahead(r, g) | ahead(v, g) | ahead(o, g);
        lanes::store3(
            soa::rotate(lanes::load4(&r[g]), lanes::load3(&v[g])),
            &mut o[g],
        );
    }
    core::hint::black_box(lines);
}

/// The loop of [`from_euler`] (out of line, as [`quat_groups`]).
#[inline(never)]
fn from_euler_groups(order: EulerOrder, a: &[[f32; 12]], o: &mut [[f32; 16]]) {
    for (o, a) in o.chunks_mut(BLOCK).zip(a.chunks(BLOCK)) {
        touch(&[a.as_flattened(), o.as_flattened()]);
        for (o, a) in o.iter_mut().zip(a) {
            euler::four(order, a, o);
        }
    }
}

/// The loop of [`to_euler`] (out of line, as [`quat_groups`]): the first `used` elements of
/// each group are real. Lanes the kernel cannot take are converted per element, which also
/// reports the error of the first invalid quaternion.
#[inline(never)]
fn to_euler_groups(
    order: EulerOrder,
    q: &[[f32; 16]],
    o: &mut [[f32; 12]],
    used: usize,
) -> Result<()> {
    for (o, q) in o.chunks_mut(BLOCK).zip(q.chunks(BLOCK)) {
        touch(&[q.as_flattened(), o.as_flattened()]);
        for (o, q) in o.iter_mut().zip(q) {
            let left = euler::to_four(order, q, o);
            if left.contains(&true) {
                let (q, _) = q.as_chunks::<4>();
                let (o, _) = o.as_chunks_mut::<3>();
                for k in (0..used).filter(|&k| left[k]) {
                    o[k] = crate::euler::to_euler(order, quat(&q[k]))?;
                }
            }
        }
    }
    Ok(())
}

/// Transforms `n` points by one column-major 4x4 matrix: `out[i] = M points[i]` with
/// `w = 1`. When the bottom row of `M` is `0 0 0 1` (an affine transform) this is exactly
/// [`glam::Mat4::transform_point3`]; otherwise the result is divided by `w`, as
/// [`glam::Mat4::project_point3`], `vec3.transformMat4` in gl-matrix and `Vector3.applyMatrix4`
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
    let m: [F32x4; 16] = core::array::from_fn(|i| F32x4::splat(matrix[i]));
    let project = [matrix[3], matrix[7], matrix[11], matrix[15]] != [0.0, 0.0, 0.0, 1.0];
    let (p4, p1) = points.as_chunks::<12>();
    let (o4, o1) = out.as_chunks_mut::<12>();
    // Two loops, so that the affine one has no division.
    let run = |p: &[[f32; 12]], o: &mut [[f32; 12]]| {
        if project {
            transform_groups::<true>(&m, p, o);
        } else {
            transform_groups::<false>(&m, p, o);
        }
    };
    run(p4, o4);
    if !o1.is_empty() {
        let mut o = [[0.0; 12]];
        run(&[padded(p1, [0.0; 12])], &mut o);
        o1.copy_from_slice(&o[0][..o1.len()]);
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
    let (r4, r1) = rotations.as_chunks::<16>();
    let (v4, v1) = vectors.as_chunks::<12>();
    let (o4, o1) = out.as_chunks_mut::<12>();
    rotate_groups(r4, v4, o4);
    if !o1.is_empty() {
        let mut o = [[0.0; 12]];
        rotate_groups(&[padded(r1, IDENTITY4)], &[padded(v1, [0.0; 12])], &mut o);
        o1.copy_from_slice(&o[0][..o1.len()]);
    }
    Ok(())
}

/// Converts `n` triples of Euler angles (radians, positional: the first angle turns about the
/// first axis of `order`) into quaternions.
///
/// Computed in f32, four at a time, with polynomial sines and cosines: within 2.5e-7 per
/// component (about 5e-7 rad) of [`crate::euler::from_euler`], which works in f64 and rounds once.
/// Angles beyond `±16384` rad and non-finite ones are converted by [`crate::euler::from_euler`]
/// itself.
///
/// `n` is `angles.len() / 3`; `out` must hold `4 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit.
pub fn from_euler(order: EulerOrder, angles: &[f32], out: &mut [f32]) -> Result<()> {
    Kernel::FromEuler.count(&[angles.len(), out.len()])?;
    let (a4, a1) = angles.as_chunks::<12>();
    let (o4, o1) = out.as_chunks_mut::<16>();
    from_euler_groups(order, a4, o4);
    if !o1.is_empty() {
        let mut o = [[0.0; 16]];
        from_euler_groups(order, &[padded(a1, [0.0; 12])], &mut o);
        o1.copy_from_slice(&o[0][..o1.len()]);
    }
    Ok(())
}

/// Converts `n` quaternions into Euler angles of `order` (radians, positional), by the
/// method of [`crate::euler::to_euler`] (one `atan2` formula for all orders, the same ranges,
/// the same handling of gimbal lock).
///
/// Computed in f32, four at a time, with a polynomial `atan2`: the rotation of the angles is
/// within 1e-6 rad of the quaternion's (measured worst about 6e-7), also near gimbal lock.
/// Away from lock the angles are within a few ulp of the per-element ones; near it the
/// first and third angles can split their sum differently (each split is the same rotation).
/// Zero, tiny, huge and non-finite quaternions, and those with `w = 0` exactly, are
/// converted per element by [`crate::euler::to_euler`] (which reports the invalid ones).
///
/// `n` is `quats.len() / 4`; `out` must hold `3 n` floats.
///
/// # Errors
///
/// [`Error::OutOfRange`] or [`Error::WrongLength`] naming the slice that does not fit, or the
/// error of [`crate::euler::to_euler`] for the first quaternion it rejects (say, one of zero
/// length); `out` then holds the angles of the elements before it.
pub fn to_euler(order: EulerOrder, quats: &[f32], out: &mut [f32]) -> Result<()> {
    Kernel::ToEuler.count(&[quats.len(), out.len()])?;
    let (q4, q1) = quats.as_chunks::<16>();
    let (o4, o1) = out.as_chunks_mut::<12>();
    to_euler_groups(order, q4, o4, 4)?;
    if !o1.is_empty() {
        let mut o = [[0.0; 12]];
        to_euler_groups(order, &[padded(q1, IDENTITY4)], &mut o, q1.len() / 4)?;
        o1.copy_from_slice(&o[0][..o1.len()]);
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
