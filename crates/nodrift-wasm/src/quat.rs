//! Quaternions and Euler angles: numbers in, results in the output area (see [`crate::io`]).
//!
//! Quaternions arrive as four `f32` arguments `x y z w`; the JS class `Quat` holds them.

use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Mat4, Quat};
use nodrift::{Error, interp, quat};
use wasm_bindgen::prelude::*;

use crate::io::{
    fail, finite_quat, in_array, in_mat3, in_mat4, put, put_name, ret_f32, ret_mat4, ret_quat,
    ret_vec3, v3,
};

/// A quaternion from its components, or `NonFinite` naming `arg`.
#[inline]
fn q(arg: &'static str, x: f32, y: f32, z: f32, w: f32) -> nodrift::Result<Quat> {
    finite_quat(arg, Quat::from_xyzw(x, y, z, w))
}

/// The Euler order with index `i` in [`EulerOrder::ALL`].
#[inline]
pub(crate) fn order(i: u32) -> nodrift::Result<EulerOrder> {
    EulerOrder::ALL
        .get(i as usize)
        .copied()
        .ok_or(Error::OutOfRange {
            arg: "order",
            expected: "one of the 24 Euler orders",
        })
}

/// The number of Euler orders (24).
#[wasm_bindgen]
#[must_use]
pub fn euler_order_count() -> u32 {
    EulerOrder::ALL.len() as u32
}

/// The name of Euler order `i` (`"XYZ"`, ..., `"ZYZ-ext"`) as bytes in the result area;
/// returns its length (0 past the end).
#[wasm_bindgen]
#[must_use]
pub fn euler_order_name(i: u32) -> u32 {
    let Ok(o) = order(i) else { return 0 };
    let mut name = [0u8; 7];
    for (b, a) in name.iter_mut().zip(o.axes()) {
        *b = a.letter() as u8;
    }
    if o.is_extrinsic() {
        name[3..].copy_from_slice(b"-ext");
        put_name(core::str::from_utf8(&name).unwrap_or_default())
    } else {
        put_name(core::str::from_utf8(&name[..3]).unwrap_or_default())
    }
}

/// The index of the order `name` parses to (letters in either case, `-ext` suffix), or -1
/// with the error kept.
#[wasm_bindgen]
#[must_use]
pub fn euler_order_parse(name: &str) -> i32 {
    match name.parse::<EulerOrder>() {
        Ok(o) => EulerOrder::ALL
            .iter()
            .position(|a| *a == o)
            .and_then(|i| i32::try_from(i).ok())
            .unwrap_or(-1),
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// What [`quat_pair`] computes from two quaternions.
const MUL: u32 = 0;
const HAMILTON: u32 = 1;
const DOT: u32 = 2;
const ANGLE: u32 = 3;
const EQUALS: u32 = 4;

/// An operation on two quaternions `a`, `b`: the drift-free product `a * b` normalized in f64
/// (`op` 0), the exact Hamilton product (1), the dot product in f64 (2), the angle between
/// them as rotations (3), or whether every component differs by at most `epsilon` (4: 1 or 0).
/// The result goes to the output area.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn quat_pair(
    op: u32,
    ax: f32,
    ay: f32,
    az: f32,
    aw: f32,
    bx: f32,
    by: f32,
    bz: f32,
    bw: f32,
    epsilon: f32,
) -> u32 {
    let (a, b) = (
        Quat::from_xyzw(ax, ay, az, aw),
        Quat::from_xyzw(bx, by, bz, bw),
    );
    match op {
        MUL => ret_quat(quat::mul(a, b)),
        HAMILTON => ret_quat(
            finite_quat("q", a)
                .and_then(|a| Ok(quat::hamilton(a, finite_quat("r", b)?)))
                .and_then(|p| {
                    finite_quat("r", p).map_err(|_| Error::OutOfRange {
                        arg: "r",
                        expected: "quaternions whose product fits in f32 (below about 3.4e38)",
                    })
                }),
        ),
        DOT => match finite_quat("q", a).and_then(|a| Ok((a, finite_quat("r", b)?))) {
            Ok((a, b)) => {
                crate::io::put64(0, &[quat::dot(a, b)]);
                0
            }
            Err(e) => fail(e),
        },
        ANGLE => ret_f32(quat::angle_between(a, b)),
        EQUALS => {
            put(&[f32::from(u8::from(a.abs_diff_eq(b, epsilon)))]);
            0
        }
        _ => fail(Error::OutOfRange {
            arg: "op",
            expected: "0 to 4",
        }),
    }
}

/// The conjugate `[-x, -y, -z, w]`.
#[wasm_bindgen]
#[must_use]
pub fn quat_conjugate(x: f32, y: f32, z: f32, w: f32) -> u32 {
    ret_quat(q("q", x, y, z, w).map(quat::conjugate))
}

/// The inverse `q* / |q|²`.
#[wasm_bindgen]
#[must_use]
pub fn quat_inverse(x: f32, y: f32, z: f32, w: f32) -> u32 {
    ret_quat(quat::inverse(Quat::from_xyzw(x, y, z, w)))
}

/// `q / |q|`, in f64.
#[wasm_bindgen]
#[must_use]
pub fn quat_normalize(x: f32, y: f32, z: f32, w: f32) -> u32 {
    ret_quat(quat::normalize(Quat::from_xyzw(x, y, z, w)))
}

/// `|q|`, in f64 (finite for every finite quaternion).
#[wasm_bindgen]
#[must_use]
pub fn quat_length(x: f32, y: f32, z: f32, w: f32) -> u32 {
    match q("q", x, y, z, w) {
        Ok(q) => {
            crate::io::put64(0, &[quat::length(q)]);
            0
        }
        Err(e) => fail(e),
    }
}

/// `q v q^-1`.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn quat_rotate_vec3(x: f32, y: f32, z: f32, w: f32, vx: f32, vy: f32, vz: f32) -> u32 {
    ret_vec3(v3("v", vx, vy, vz).and_then(|v| quat::rotate_vec3(Quat::from_xyzw(x, y, z, w), v)))
}

/// The rotation of `angle` about `axis`.
#[wasm_bindgen]
#[must_use]
pub fn quat_from_axis_angle(ax: f32, ay: f32, az: f32, angle: f32) -> u32 {
    ret_quat(v3("axis", ax, ay, az).and_then(|axis| quat::from_axis_angle(axis, angle)))
}

/// The rotation of positional Euler angles in order `order` (an index).
#[wasm_bindgen]
#[must_use]
pub fn quat_from_euler(a: f32, b: f32, c: f32, order_index: u32) -> u32 {
    ret_quat(order(order_index).and_then(|o| euler::try_from_euler(o, a, b, c)))
}

/// The positional Euler angles of `q` in order `order`.
#[wasm_bindgen]
#[must_use]
pub fn quat_to_euler(x: f32, y: f32, z: f32, w: f32, order_index: u32) -> u32 {
    match order(order_index).and_then(|o| euler::to_euler(o, q("q", x, y, z, w)?)) {
        Ok(a) => {
            put(&a);
            0
        }
        Err(e) => fail(e),
    }
}

/// Whether `q` is at gimbal lock in `order`: 1 or 0 (2 with the error kept).
#[wasm_bindgen]
#[must_use]
pub fn quat_is_gimbal_locked(x: f32, y: f32, z: f32, w: f32, order_index: u32) -> u32 {
    match order(order_index).and_then(|o| Ok((o, q("q", x, y, z, w)?))) {
        Ok((o, q)) => u32::from(euler::is_gimbal_locked(o, q)),
        Err(e) => fail(e) + 1,
    }
}

/// The distance of the middle Euler angle from gimbal lock.
#[wasm_bindgen]
#[must_use]
pub fn quat_gimbal_lock_distance(x: f32, y: f32, z: f32, w: f32, order_index: u32) -> u32 {
    ret_f32(order(order_index).and_then(|o| euler::gimbal_lock_distance(o, q("q", x, y, z, w)?)))
}

/// The rotation matrix, 9 numbers column-major.
#[wasm_bindgen]
#[must_use]
pub fn quat_to_mat3(x: f32, y: f32, z: f32, w: f32) -> u32 {
    match quat::to_mat3(Quat::from_xyzw(x, y, z, w)) {
        Ok(m) => {
            put(&m.to_cols_array());
            0
        }
        Err(e) => fail(e),
    }
}

/// The rotation matrix as a 4x4, 16 numbers column-major.
#[wasm_bindgen]
#[must_use]
pub fn quat_to_mat4(x: f32, y: f32, z: f32, w: f32) -> u32 {
    ret_mat4(quat::to_mat3(Quat::from_xyzw(x, y, z, w)).map(Mat4::from_mat3))
}

/// The rotation of the 3x3 matrix in the operand area.
#[wasm_bindgen]
#[must_use]
pub fn quat_from_mat3() -> u32 {
    ret_quat(quat::from_mat3(&in_mat3()))
}

/// The rotation of the 4x4 matrix in the operand area.
#[wasm_bindgen]
#[must_use]
pub fn quat_from_mat4() -> u32 {
    ret_quat(quat::from_mat4(&in_mat4()))
}

/// Axis (3 numbers) and angle.
#[wasm_bindgen]
#[must_use]
pub fn quat_to_axis_angle(x: f32, y: f32, z: f32, w: f32) -> u32 {
    match quat::to_axis_angle(Quat::from_xyzw(x, y, z, w)) {
        Ok((axis, angle)) => {
            put(&[axis.x, axis.y, axis.z, angle]);
            0
        }
        Err(e) => fail(e),
    }
}

/// Which interpolation [`quat_interp`] runs.
const SLERP: u32 = 0;
const SLERP_LONG: u32 = 1;
const NLERP: u32 = 2;

/// Slerp (`kind` 0), slerp along the longer arc (1) or nlerp (2) from `a` to `b` at `t`.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn quat_interp(
    kind: u32,
    ax: f32,
    ay: f32,
    az: f32,
    aw: f32,
    bx: f32,
    by: f32,
    bz: f32,
    bw: f32,
    t: f32,
) -> u32 {
    let (a, b) = (
        Quat::from_xyzw(ax, ay, az, aw),
        Quat::from_xyzw(bx, by, bz, bw),
    );
    ret_quat(match kind {
        SLERP => interp::slerp(a, b, t),
        SLERP_LONG => interp::slerp_long(a, b, t),
        NLERP => interp::nlerp(a, b, t),
        _ => Err(Error::OutOfRange {
            arg: "kind",
            expected: "0, 1 or 2",
        }),
    })
}

/// The quaternion logarithm.
#[wasm_bindgen]
#[must_use]
pub fn quat_log(x: f32, y: f32, z: f32, w: f32) -> u32 {
    ret_quat(q("q", x, y, z, w).and_then(interp::log))
}

/// The quaternion exponential.
#[wasm_bindgen]
#[must_use]
pub fn quat_exp(x: f32, y: f32, z: f32, w: f32) -> u32 {
    ret_quat(q("q", x, y, z, w).and_then(interp::exp))
}

/// `q` to the power `t`.
#[wasm_bindgen]
#[must_use]
pub fn quat_pow(x: f32, y: f32, z: f32, w: f32, t: f32) -> u32 {
    ret_quat(interp::pow(Quat::from_xyzw(x, y, z, w), t))
}

/// Swing (4 numbers) then twist (4 numbers) about `axis`.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn quat_swing_twist(x: f32, y: f32, z: f32, w: f32, ax: f32, ay: f32, az: f32) -> u32 {
    match v3("axis", ax, ay, az).and_then(|axis| interp::swing_twist(q("q", x, y, z, w)?, axis)) {
        Ok((swing, twist)) => {
            put(&[
                swing.x, swing.y, swing.z, swing.w, twist.x, twist.y, twist.z, twist.w,
            ]);
            0
        }
        Err(e) => fail(e),
    }
}

/// Squad between the keys in the operand area (`q0 q1 q2 q3`, 16 numbers) at `t`.
#[wasm_bindgen]
#[must_use]
pub fn quat_squad(t: f32) -> u32 {
    let k = |i: usize| {
        let [x, y, z, w] = in_array::<4>(4 * i);
        Quat::from_xyzw(x, y, z, w)
    };
    ret_quat(interp::squad(k(0), k(1), k(2), k(3), t))
}

/// The squad control point at `cur` (the three keys in the operand area, 12 numbers).
#[wasm_bindgen]
#[must_use]
pub fn quat_squad_tangent() -> u32 {
    let k = |i: usize| {
        let [x, y, z, w] = in_array::<4>(4 * i);
        Quat::from_xyzw(x, y, z, w)
    };
    ret_quat(interp::squad_tangent(k(0), k(1), k(2)))
}

/// The shortest rotation from direction `f` to direction `t` (`kind` 0), or the rotation
/// turning `+Z` onto `f` with `+Y` as close to `t` as it can (1: look rotation, `t` is up).
#[wasm_bindgen]
#[must_use]
pub fn quat_from_vectors(kind: u32, fx: f32, fy: f32, fz: f32, tx: f32, ty: f32, tz: f32) -> u32 {
    ret_quat(if kind == 0 {
        v3("from", fx, fy, fz).and_then(|f| interp::from_rotation_arc(f, v3("to", tx, ty, tz)?))
    } else {
        v3("forward", fx, fy, fz).and_then(|f| interp::look_rotation(f, v3("up", tx, ty, tz)?))
    })
}
