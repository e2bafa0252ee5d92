//! The arithmetic of the batch kernels, four elements at a time in structure-of-arrays form
//! (see [`super::lanes`]): products, renormalization, rotation, compose, point transforms.
//!
//! Each formula is written once, here, in the operation order of glam's scalar backend; the
//! kernels in [`super`] run it on four elements per step and on a zero-padded copy of the
//! last one to three, so the tail of a batch gets the same bits as its body.

use core::ops::{Add, Mul, Sub};

use super::lanes::{self, F32x4};

/// Four quaternions, one component per field.
pub(crate) type Quat4 = [F32x4; 4];
/// Four 3-vectors, one component per field.
pub(crate) type Vec4x3 = [F32x4; 3];

/// The Hamilton product `a * b` of `[x, y, z, w]` quaternions in f32, in one fixed order: of
/// four lanes at once (`T = F32x4`) in the kernels, or of single quaternions (`T = f32`), as
/// the drift simulator's incremental rotation uses it.
#[inline(always)]
#[must_use]
pub(crate) fn hamilton<T>(a: [T; 4], b: [T; 4]) -> [T; 4]
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<Output = T>,
{
    let [x0, y0, z0, w0] = a;
    let [x1, y1, z1, w1] = b;
    [
        w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1,
        w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1,
        w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1,
        w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1,
    ]
}

/// `q / |q|` in f32, or `q` itself where `|q|²` is zero or not finite: `1 / sqrt(0)` is
/// infinite and `0 * inf` NaN, so a zero product stays zero rather than turning into NaN.
///
/// Products of unit quaternions have `|q|²` within a few ulp of 1, where one Newton step for
/// `1 / sqrt(n)` at `n = 1`, `(3 - n) / 2`, is exact to `(n - 1)²` (below 4e-9 when
/// `|n - 1| < 1e-4`) and costs two operations where a square root and a division take tens
/// of cycles; only groups with a lane farther from 1 take the exact way.
#[inline(always)]
#[must_use]
pub(crate) fn renormalize(q: Quat4) -> Quat4 {
    let n2 = F32x4::dot4(q, q);
    let one = F32x4::splat(1.0);
    if (n2 - one).abs().lt(F32x4::splat(1e-4)).all() {
        let inv = F32x4::splat(1.5) - F32x4::splat(0.5) * n2;
        return q.map(|c| c * inv);
    }
    let ok = F32x4::splat(0.0)
        .lt(n2)
        .and(n2.lt(F32x4::splat(f32::INFINITY)));
    let inv = one / n2.sqrt();
    q.map(|c| F32x4::select(ok, c * inv, c))
}

/// `q v q^-1` for unit `q`: `v (w² - |b|²) + 2 (v · b) b + 2 w (b × v)`.
#[inline(always)]
#[must_use]
pub(crate) fn rotate(q: Quat4, v: Vec4x3) -> Vec4x3 {
    let [bx, by, bz, w] = q;
    let [vx, vy, vz] = v;
    let two = F32x4::splat(2.0);
    let k = w * w - (bx * bx + by * by + bz * bz);
    let d = two * (vx * bx + vy * by + vz * bz);
    let w2 = w * two;
    [
        vx * k + bx * d + (by * vz - bz * vy) * w2,
        vy * k + by * d + (bz * vx - bx * vz) * w2,
        vz * k + bz * d + (bx * vy - by * vx) * w2,
    ]
}

/// The columns of the rotation matrix of `q = [x, y, z, w]`, for `f = 2 / |q|²` (2 for a unit
/// `q`: then no division is needed): the one quaternion -> matrix formula of the crate's
/// kernels, in the operation order of glam's `Mat3::from_quat`, for four lanes (`F32x4`, the
/// batch compose) or one `f64` (the transform tree).
#[inline(always)]
#[must_use]
pub(crate) fn rotation_columns<T>(q: [T; 4], f: T, one: T) -> [[T; 3]; 3]
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<Output = T>,
{
    let [x, y, z, w] = q;
    let (xf, yf, zf) = (x * f, y * f, z * f);
    let (xx, xy, xz) = (x * xf, x * yf, x * zf);
    let (yy, yz, zz) = (y * yf, y * zf, z * zf);
    let (wx, wy, wz) = (w * xf, w * yf, w * zf);
    [
        [one - (yy + zz), xy + wz, xz - wy],
        [xy - wz, one - (xx + zz), yz + wx],
        [xz + wy, yz - wx, one - (xx + yy)],
    ]
}

/// `T * R * S` for four transforms, written as four column-major 4x4 matrices: the formula
/// of glam's `Mat4::from_scale_rotation_translation`.
#[inline(always)]
pub(crate) fn compose(t: Vec4x3, r: Quat4, s: Vec4x3, out: &mut [f32; 64]) {
    let (one, zero) = (F32x4::splat(1.0), F32x4::splat(0.0));
    let [c0, c1, c2] = rotation_columns(r, F32x4::splat(2.0), one);
    // Each transpose turns one column of the four matrices (one lane per matrix) into four
    // columns, one per matrix.
    let scaled = |c: [F32x4; 3], s: F32x4| lanes::transpose([c[0] * s, c[1] * s, c[2] * s, zero]);
    let c0 = scaled(c0, s[0]);
    let c1 = scaled(c1, s[1]);
    let c2 = scaled(c2, s[2]);
    let c3 = lanes::transpose([t[0], t[1], t[2], one]);
    let (m, _) = out.as_chunks_mut::<16>();
    for (e, m) in m.iter_mut().enumerate() {
        let (cols, _) = m.as_chunks_mut::<4>();
        c0[e].store(&mut cols[0]);
        c1[e].store(&mut cols[1]);
        c2[e].store(&mut cols[2]);
        c3[e].store(&mut cols[3]);
    }
}

/// `M p` with `w = 1` for four points, `m` the columns of `M` (16 floats, column-major),
/// each splatted: `((c0 x + c1 y) + c2 z) + c3`, the order of glam's `transform_point3`.
/// With `project`, divided by the resulting `w` (glam's `project_point3`).
#[inline(always)]
#[must_use]
pub(crate) fn transform_point(m: &[F32x4; 16], p: Vec4x3, project: bool) -> Vec4x3 {
    let [x, y, z] = p;
    let row = |r: usize| m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
    let out = [row(0), row(1), row(2)];
    if project {
        let w = row(3);
        out.map(|c| c / w)
    } else {
        out
    }
}
