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
