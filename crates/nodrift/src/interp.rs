//! Interpolating and decomposing rotations: slerp, nlerp, squad, log / exp / pow,
//! swing-twist, from-to and look rotations.
//!
//! Every function takes quaternions that need not be unit (they are normalized), computes in
//! f64 and rounds once, and returns a unit quaternion. The 4D angle between two quaternions is
//! taken as `2 atan2(|a - b|, |a + b|)`, which stays accurate when they are nearly identical or
//! nearly opposite; the usual `acos(dot)` loses half its digits at both ends, which is why
//! gl-matrix, three.js and glam switch to a lerp fallback there.

use crate::fmath::{atan2, sin_cos};
use glam::{DMat3, DQuat, DVec3, Quat, Vec3};

use crate::error::{Error, Result};
use crate::quat::{canonical_f64, unit_dvec3, unit_f64};

/// Spherical linear interpolation from `a` (at `t = 0`) to `b` (at `t = 1`) along the shorter
/// arc, at constant angular speed.
///
/// `t` outside `[0, 1]` extrapolates along the same great circle. Within 1e-6 rad of the exact
/// result for all inputs, including nearly identical and nearly opposite rotations.
///
/// # Errors
///
/// [`Error::NonFinite`] for non-finite `a`, `b` or `t`; [`Error::ZeroLength`] for a zero
/// quaternion.
///
/// ```
/// use nodrift::{glam::Quat, interp, quat};
/// let a = Quat::IDENTITY;
/// let b = Quat::from_rotation_y(1.0);
/// let mid = interp::slerp(a, b, 0.5)?;
/// assert!(quat::angle_between(mid, Quat::from_rotation_y(0.5))? < 1e-6);
/// # Ok::<(), nodrift::Error>(())
/// ```
pub fn slerp(a: Quat, b: Quat, t: f32) -> Result<Quat> {
    // For t in [0, 1] the batch kernel's polynomial weights (within 3e-7 rad of exact, about
    // 5x faster than the trigonometry in wasm); anything it cannot take goes the exact way.
    if let Some(q) = crate::batch::slerp_one(a, b, t) {
        return Ok(q);
    }
    slerp_exact(a, b, t)
}

/// [`slerp`] computed in f64 with trigonometry and rounded once: the reference the
/// polynomial path of [`slerp`] and the batch kernels are measured against.
///
/// # Errors
///
/// As [`slerp`].
pub fn slerp_exact(a: Quat, b: Quat, t: f32) -> Result<Quat> {
    let (a, b, t) = inputs(a, b, t)?;
    let b = if a.dot(b) < 0.0 { -b } else { b };
    Ok(slerp_f64(a, b, t).as_quat())
}

/// Slerp along the *longer* arc: the rotation goes the other way round, through more than 180
/// degrees. Equal inputs turn a full 360 degrees about the local z axis of `a`.
///
/// # Errors
///
/// As [`slerp`].
pub fn slerp_long(a: Quat, b: Quat, t: f32) -> Result<Quat> {
    let (a, b, t) = inputs(a, b, t)?;
    let b = if a.dot(b) > 0.0 { -b } else { b };
    Ok(slerp_f64(a, b, t).as_quat())
}

/// Normalized linear interpolation along the shorter arc: cheaper than slerp and on the same
/// path, but not at constant speed (fastest in the middle).
///
/// # Errors
///
/// As [`slerp`]; also [`Error::ZeroLength`] if the interpolated quaternion is zero, which only
/// happens when extrapolating (`t` outside `[0, 1]`).
pub fn nlerp(a: Quat, b: Quat, t: f32) -> Result<Quat> {
    let (a, b, t) = inputs(a, b, t)?;
    let b = if a.dot(b) < 0.0 { -b } else { b };
    let q = a * (1.0 - t) + b * t;
    normalized(q, "nlerp result")
}

/// Great-circle interpolation of two unit quaternions, without choosing a hemisphere.
fn slerp_f64(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let (diff, sum) = ((a - b).length(), (a + b).length());
    if diff == 0.0 {
        return a;
    }
    if sum < 1e-12 {
        // b == -a: every great circle through a reaches b; take the one through a * k.
        let p = a * DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0);
        let (st, ct) = sin_cos(t * core::f64::consts::PI);
        return (a * ct + p * st).normalize();
    }
    // The 4D angle between a and b, and its sine without cancellation near 0 and pi.
    let half = 2.0 * atan2(diff, sum);
    let s = 2.0 * diff * sum / (diff * diff + sum * sum);
    let wa = sin_cos((1.0 - t) * half).0 / s;
    let wb = sin_cos(t * half).0 / s;
    (a * wa + b * wb).normalize()
}

/// The tangent (inner control point) of squad at key `cur`, from its neighbours:
/// `s = cur exp(-(log(cur^-1 next) + log(cur^-1 prev)) / 4)` (Shoemake).
///
/// The neighbours are first moved to `cur`'s hemisphere, so `q` and `-q` keys give the same
/// curve. At the ends of a key list pass the end key as its own neighbour.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid key.
pub fn squad_tangent(prev: Quat, cur: Quat, next: Quat) -> Result<Quat> {
    let c = unit_f64(cur, "cur")?;
    let p = hemisphere(unit_f64(prev, "prev")?, c);
    let n = hemisphere(unit_f64(next, "next")?, c);
    Ok(tangent_f64(p, c, n).as_quat())
}

fn tangent_f64(p: DQuat, c: DQuat, n: DQuat) -> DQuat {
    let ci = c.conjugate();
    let l = (log_unit(ci * n) + log_unit(ci * p)) * -0.25;
    (c * exp_pure(l)).normalize()
}

/// Spherical cubic interpolation (squad) between keys `q1` (at `t = 0`) and `q2` (at `t = 1`),
/// with `q0` and `q3` the keys before and after, for a curve through many keys that is smooth
/// (continuous angular velocity) at every key.
///
/// `squad(q1, q2, s1, s2, t) = slerp(slerp(q1, q2, t), slerp(s1, s2, t), 2t(1 - t))` with the
/// tangents `s1`, `s2` of [`squad_tangent`]. At the ends of a key list pass the end key twice.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid key or `t`.
pub fn squad(q0: Quat, q1: Quat, q2: Quat, q3: Quat, t: f32) -> Result<Quat> {
    if !t.is_finite() {
        return Err(Error::NonFinite { arg: "t" });
    }
    let k1 = unit_f64(q1, "q1")?;
    let k0 = hemisphere(unit_f64(q0, "q0")?, k1);
    let k2 = hemisphere(unit_f64(q2, "q2")?, k1);
    let k3 = hemisphere(unit_f64(q3, "q3")?, k2);
    let s1 = tangent_f64(k0, k1, k2);
    let s2 = tangent_f64(k1, k2, k3);
    let t = f64::from(t);
    // No slerp here may pick a hemisphere of its own: where the outer and inner curves are
    // more than 90 degrees apart that choice flips mid-segment and the curve jumps.
    let outer = slerp_f64(k1, k2, t);
    let inner = slerp_f64(s1, s2, t);
    Ok(slerp_f64(outer, inner, 2.0 * t * (1.0 - t)).as_quat())
}

/// The quaternion logarithm: for `q = |q| [v̂ sin θ, cos θ]`, `log q = [v̂ θ, ln |q|]`.
///
/// For a unit quaternion `w` is 0 and the vector part is half the rotation vector (axis times
/// half the angle). `exp(log(q)) == q` for every non-zero `q`.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] (the logarithm of zero is undefined).
pub fn log(q: Quat) -> Result<Quat> {
    if !q.is_finite() {
        return Err(Error::NonFinite { arg: "q" });
    }
    let d = q.as_dquat();
    let len = d.length();
    if len == 0.0 {
        return Err(Error::ZeroLength { arg: "q" });
    }
    let v = log_unit(d / len);
    Ok(DQuat::from_xyzw(v.x, v.y, v.z, len.ln()).as_quat())
}

/// The quaternion exponential: `exp [v, w] = e^w [v̂ sin |v|, cos |v|]`.
///
/// # Errors
///
/// [`Error::NonFinite`] for a non-finite `q` or a result too large for f32.
pub fn exp(q: Quat) -> Result<Quat> {
    if !q.is_finite() {
        return Err(Error::NonFinite { arg: "q" });
    }
    let d = q.as_dquat();
    let out = (exp_pure(DVec3::new(d.x, d.y, d.z)) * d.w.exp()).as_quat();
    if !out.is_finite() {
        return Err(Error::OutOfRange {
            arg: "q",
            expected: "w small enough that e^w fits in f32 (w < 88)",
        });
    }
    Ok(out)
}

/// The rotation `q` raised to the power `t`: the same axis, `t` times the angle
/// (`exp(t log q)`). The angle is taken in `[0, pi]` (the shorter way), so `pow(q, 0.5)` is
/// the halfway rotation.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid `q` or `t`.
pub fn pow(q: Quat, t: f32) -> Result<Quat> {
    if !t.is_finite() {
        return Err(Error::NonFinite { arg: "t" });
    }
    let d = canonical_f64(q, "q")?;
    Ok(exp_pure(log_unit(d) * f64::from(t)).as_quat())
}

/// Splits `q` into `swing * twist`, where `twist` turns about `axis` and `swing` turns about
/// an axis perpendicular to it (the usual decomposition for joint limits and twist bones).
///
/// When `q` turns exactly 180 degrees about an axis perpendicular to `axis`, the twist is the
/// identity. `axis` need not be unit length.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid `q` or `axis`.
///
/// ```
/// use nodrift::{glam::{Quat, Vec3}, interp, quat};
/// let q = Quat::from_rotation_x(0.4) * Quat::from_rotation_y(0.7);
/// let (swing, twist) = interp::swing_twist(q, Vec3::Y)?;
/// assert!(quat::angle_between(swing * twist, q)? < 1e-6);
/// assert!(quat::angle_between(twist, Quat::from_rotation_y(0.7))? < 1e-6);
/// # Ok::<(), nodrift::Error>(())
/// ```
pub fn swing_twist(q: Quat, axis: Vec3) -> Result<(Quat, Quat)> {
    let d = unit_f64(q, "q")?;
    let n = unit_dvec3(axis, "axis")?;
    let v = DVec3::new(d.x, d.y, d.z);
    let p = n * v.dot(n);
    let raw = DQuat::from_xyzw(p.x, p.y, p.z, d.w);
    let len = raw.length();
    let twist = if len == 0.0 {
        DQuat::IDENTITY
    } else {
        raw / len
    };
    let swing = (d * twist.conjugate()).normalize();
    Ok((swing.as_quat(), twist.as_quat()))
}

/// The shortest rotation that turns direction `from` onto direction `to`.
///
/// Neither needs to be unit length. Accurate for nearly parallel and nearly opposite
/// directions; exactly opposite ones turn 180 degrees about an axis perpendicular to `from`.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid direction.
pub fn from_rotation_arc(from: Vec3, to: Vec3) -> Result<Quat> {
    let f = unit_dvec3(from, "from")?;
    let t = unit_dvec3(to, "to")?;
    // The rotation by twice the angle between f and h, the half-way direction, is f -> t.
    let sum = f + t;
    let len = sum.length();
    if len < 1e-12 {
        let axis = f.any_orthonormal_vector();
        return Ok(DQuat::from_xyzw(axis.x, axis.y, axis.z, 0.0).as_quat());
    }
    let h = sum / len;
    let c = f.cross(h);
    Ok(DQuat::from_xyzw(c.x, c.y, c.z, f.dot(h))
        .normalize()
        .as_quat())
}

/// The rotation that turns `+Z` onto `forward` and `+Y` as close to `up` as it can go
/// (the convention of three.js `Object3D.lookAt` for objects and Unity's `LookRotation`).
/// For a camera that looks down `-Z` (WebGL, three.js cameras) pass `-forward`.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid vector, and
/// [`Error::OutOfRange`] when `up` is parallel to `forward`.
pub fn look_rotation(forward: Vec3, up: Vec3) -> Result<Quat> {
    let z = unit_dvec3(forward, "forward")?;
    let u = unit_dvec3(up, "up")?;
    let x = u.cross(z);
    let len = x.length();
    if len < 1e-9 {
        return Err(Error::OutOfRange {
            arg: "up",
            expected: "a direction not parallel to forward",
        });
    }
    let x = x / len;
    let y = z.cross(x);
    crate::quat::from_mat3(&DMat3::from_cols(x, y, z).as_mat3())
}

/// `log` of a unit quaternion: its vector part `v̂ θ`, with `θ = atan2(|v|, w)`.
fn log_unit(q: DQuat) -> DVec3 {
    let v = DVec3::new(q.x, q.y, q.z);
    let s = v.length();
    if s == 0.0 {
        return DVec3::ZERO;
    }
    v * (atan2(s, q.w) / s)
}

/// `exp` of a pure quaternion `[v, 0]`: `[v̂ sin |v|, cos |v|]`.
fn exp_pure(v: DVec3) -> DQuat {
    let theta = v.length();
    // sin(θ)/θ -> 1 as θ -> 0; below 1e-8 its f64 value is exactly 1.
    let k = if theta < 1e-8 {
        1.0
    } else {
        sin_cos(theta).0 / theta
    };
    DQuat::from_xyzw(v.x * k, v.y * k, v.z * k, sin_cos(theta).1)
}

/// `q` or `-q`, whichever lies in the same hemisphere as `reference`.
#[inline]
fn hemisphere(q: DQuat, reference: DQuat) -> DQuat {
    if q.dot(reference) < 0.0 { -q } else { q }
}

fn normalized(q: DQuat, arg: &'static str) -> Result<Quat> {
    let len = q.length();
    if len == 0.0 || !len.is_finite() {
        return Err(Error::ZeroLength { arg });
    }
    Ok((q / len).as_quat())
}

fn inputs(a: Quat, b: Quat, t: f32) -> Result<(DQuat, DQuat, f64)> {
    if !t.is_finite() {
        return Err(Error::NonFinite { arg: "t" });
    }
    Ok((unit_f64(a, "a")?, unit_f64(b, "b")?, f64::from(t)))
}
