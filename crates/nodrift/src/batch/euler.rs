//! Euler angles to quaternions, four at a time: [`super::from_euler`].
//!
//! The per-element conversion ([`euler::from_euler`]) works in f64 with fdlibm's sine and
//! cosine and rounds once; here the half-angle sines and cosines are f32 polynomials in lanes
//! (Cephes' `sinf`/`cosf` minimax polynomials on `[-pi/4, pi/4]`, after a three-constant
//! Cody-Waite reduction by `pi/2`), and the three elementary rotations are multiplied in f32.
//! Every result is within 2.5e-7 of the f64 one per component, about 5e-7 rad (measured
//! over all 24 orders, angles to `±16384`). Larger or non-finite angles, where the reduction
//! would lose accuracy, are converted per element by [`euler::from_euler`].

use super::lanes::{self, F32x4};
use super::soa::{self, Quat4};
use crate::euler::{self, EulerOrder};

// Cephes sinf/cosf coefficients.
const S1: f32 = -1.666_665_5e-1;
const S2: f32 = 8.332_161e-3;
const S3: f32 = -1.951_529_6e-4;
const C1: f32 = 4.166_664_6e-2;
const C2: f32 = -1.388_731_6e-3;
const C3: f32 = 2.443_315_7e-5;

// pi/2 in three parts with few significant bits in the first two, so that `k * P1` and
// `k * P2` are exact for `|k| < 2^13`.
const P1: f32 = 1.570_312_5;
const P2: f32 = 4.837_513e-4;
const P3: f32 = 7.549_79e-8;

/// The largest half angle the reduction takes (`k` stays below `2^13`).
const LIMIT: f32 = 8192.0;

/// `(sin x, cos x)` for `|x| <= LIMIT`.
#[inline(always)]
fn sin_cos(x: F32x4) -> (F32x4, F32x4) {
    let k = (x * F32x4::splat(core::f32::consts::FRAC_2_PI)).round();
    let r = ((x - k * F32x4::splat(P1)) - k * F32x4::splat(P2)) - k * F32x4::splat(P3);
    let z = r * r;
    let s = r + r * z * ((F32x4::splat(S3) * z + F32x4::splat(S2)) * z + F32x4::splat(S1));
    let half = F32x4::splat(0.5);
    let c = F32x4::splat(1.0) - half * z
        + z * z * ((F32x4::splat(C3) * z + F32x4::splat(C2)) * z + F32x4::splat(C1));
    // The quadrant, k mod 4: (s, c), (c, -s), (-s, -c), (-c, s).
    let q = k - F32x4::splat(4.0) * (k * F32x4::splat(0.25)).floor();
    let [q1, q2, q3] = [1.0, 2.0, 3.0].map(|v| q.eq(F32x4::splat(v)));
    let odd = q1.or(q3);
    let (sin, cos) = (F32x4::select(odd, c, s), F32x4::select(odd, s, c));
    (
        F32x4::select(q2.or(q3), -sin, sin),
        F32x4::select(q1.or(q2), -cos, cos),
    )
}

/// The rotations by `angles` (one lane per element) about the axis with index `axis`.
#[inline(always)]
fn elementary(axis: usize, angle: F32x4) -> (Quat4, bool) {
    let half = angle * F32x4::splat(0.5);
    let fits = half.abs().le(F32x4::splat(LIMIT)).all();
    let (s, c) = sin_cos(half);
    let mut q = [F32x4::splat(0.0), F32x4::splat(0.0), F32x4::splat(0.0), c];
    q[axis] = s;
    (q, fits)
}

/// Four elements: 12 angles in, 16 floats out.
#[inline(always)]
pub(crate) fn four(order: EulerOrder, angles: &[f32; 12], out: &mut [f32; 16]) {
    let a = lanes::load3(angles);
    let axes = order.axes();
    let (e0, f0) = elementary(axes[0].index(), a[0]);
    let (e1, f1) = elementary(axes[1].index(), a[1]);
    let (e2, f2) = elementary(axes[2].index(), a[2]);
    let q = if order.is_extrinsic() {
        soa::hamilton(soa::hamilton(e2, e1), e0)
    } else {
        soa::hamilton(soa::hamilton(e0, e1), e2)
    };
    lanes::store4(q, out);
    if !(f0 && f1 && f2) {
        let (a, _) = angles.as_chunks::<3>();
        let (o, _) = out.as_chunks_mut::<4>();
        for (o, a) in o.iter_mut().zip(a) {
            if !a.iter().all(|v| v.abs() * 0.5 <= LIMIT) {
                *o = euler::from_euler(order, a[0], a[1], a[2]).to_array();
            }
        }
    }
}

// Cephes atanf coefficients, on [-tan(pi/8), tan(pi/8)].
const A1: f32 = -3.333_295e-1;
const A2: f32 = 1.997_771_1e-1;
const A3: f32 = -1.387_768_6e-1;
const A4: f32 = 8.053_744_5e-2;
const TAN_PI_8: f32 = 0.414_213_57;

/// `atan2(y, x)` for finite `y`, `x` (not both zero: the callers do not use that lane).
#[inline(always)]
fn atan2(y: F32x4, x: F32x4) -> F32x4 {
    use core::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    let (ax, ay) = (x.abs(), y.abs());
    let t = ax.min(ay) / ax.max(ay);
    let one = F32x4::splat(1.0);
    let big = F32x4::splat(TAN_PI_8).lt(t);
    let u = F32x4::select(big, (t - one) / (t + one), t);
    let z = u * u;
    let p = (((F32x4::splat(A4) * z + F32x4::splat(A3)) * z + F32x4::splat(A2)) * z
        + F32x4::splat(A1))
        * z
        * u
        + u;
    let r = F32x4::select(big, F32x4::splat(FRAC_PI_4) + p, p);
    let r = F32x4::select(ax.lt(ay), F32x4::splat(FRAC_PI_2) - r, r);
    let r = F32x4::select(x.lt(F32x4::splat(0.0)), F32x4::splat(PI) - r, r);
    F32x4::select(y.lt(F32x4::splat(0.0)), -r, r)
}

/// Four quaternions to Euler angles of `order` (16 floats in, 12 out), by the same method as
/// [`euler::to_euler`] (Bernardes and Viollet's `atan2` formulas) in f32 lanes. Returns the
/// lanes it could not take (zero, tiny, huge or non-finite quaternions, and `w = 0`, where the
/// per-element conversion's choice between `q` and `-q` depends on the other components):
/// the caller converts those per element.
#[inline(always)]
pub(crate) fn to_four(order: EulerOrder, q: &[f32; 16], out: &mut [f32; 12]) -> [bool; 4] {
    use core::f32::consts::{FRAC_PI_2, PI};
    let [x, y, z, w] = lanes::load4(q);
    let zero = F32x4::splat(0.0);
    let n2 = F32x4::dot4([x, y, z, w], [x, y, z, w]);
    let ok = F32x4::splat(1e-30)
        .lt(n2)
        .and(n2.lt(F32x4::splat(1e30)))
        .and(zero.lt(w.abs()));
    // The hemisphere w > 0, as the per-element conversion takes it (the angles of q and -q).
    let s = F32x4::select(w.lt(zero), F32x4::splat(-1.0), F32x4::splat(1.0));
    let (v, w) = ([x * s, y * s, z * s], w * s);
    let ([i, j, k], proper, sign) = euler::permutation(order);
    let sign = if sign < 0.0 { -1.0 } else { 1.0 };
    let vk = v[k] * F32x4::splat(sign);
    let [a, b, c, d] = if proper {
        [w, v[i], v[j], vk]
    } else {
        [w - v[j], v[i] + vk, v[j] + w, vk - v[i]]
    };
    let ab = (a * a + b * b).sqrt();
    let cd = (c * c + d * d).sqrt();
    let two = F32x4::splat(2.0);
    let mut middle = two * atan2(cd, ab);
    let (half_sum, half_diff) = (atan2(b, a), atan2(d, c));
    // At the singularity exactly, only one combination of the outer angles is defined; it all
    // goes into the angle that ends up first (see `euler::to_euler`).
    let ext = order.is_extrinsic();
    let (lock_sum, lock_diff) = (cd.eq(zero), ab.eq(zero));
    let (sum2, diff2) = (two * half_sum, two * half_diff);
    let (locked_first, locked_third) = if ext {
        (F32x4::select(lock_sum, sum2, -diff2), zero)
    } else {
        (zero, F32x4::select(lock_sum, sum2, diff2))
    };
    let locked = lock_sum.or(lock_diff);
    let mut first = F32x4::select(locked, locked_first, half_sum - half_diff);
    let mut third = F32x4::select(locked, locked_third, half_sum + half_diff);
    if !proper {
        third = third * F32x4::splat(sign);
        middle = middle - F32x4::splat(FRAC_PI_2);
    }
    if !ext {
        core::mem::swap(&mut first, &mut third);
    }
    let wrap = |x: F32x4| {
        let tau = F32x4::splat(2.0 * PI);
        let x = F32x4::select(F32x4::splat(PI).lt(x), x - tau, x);
        F32x4::select(x.lt(F32x4::splat(-PI)), x + tau, x)
    };
    lanes::store3([wrap(first), middle, wrap(third)], out);
    ok.to_array().map(|ok| !ok)
}
