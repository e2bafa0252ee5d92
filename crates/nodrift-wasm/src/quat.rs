//! `Quat`: the quaternion value class.

use nodrift::glam::{self, Vec3};
use nodrift::{euler, interp, quat};
use wasm_bindgen::prelude::*;

use crate::util::{err, f32s, finite, mat3, mat4, num, parse_order, quat4, set, vec3, xyz};

#[wasm_bindgen(typescript_custom_section)]
const TS_EULER_ORDER: &'static str = r#"
/**
 * One of the 24 Euler orders: the 12 axis sequences, intrinsic by default (the same rotation
 * sequence as three.js's order string), or extrinsic with the suffix `"-ext"` (`"XYZ-ext"`
 * equals intrinsic `"ZYX"` with the angles reversed). Letters may be lower case.
 */
export type EulerOrder =
  | "XYZ" | "XZY" | "YXZ" | "YZX" | "ZXY" | "ZYX"
  | "XYX" | "XZX" | "YXY" | "YZY" | "ZXZ" | "ZYZ"
  | "XYZ-ext" | "XZY-ext" | "YXZ-ext" | "YZX-ext" | "ZXY-ext" | "ZYX-ext"
  | "XYX-ext" | "XZX-ext" | "YXY-ext" | "YZY-ext" | "ZXZ-ext" | "ZYZ-ext";

/** A rotation as axis and angle: `axis` is a unit `Float32Array(3)`, `angle` radians in `[0, pi]`. */
export interface AxisAngle {
  axis: Float32Array;
  angle: number;
}

/** The swing-twist decomposition `q = swing * twist`. */
export interface SwingTwist {
  /** The rotation about an axis perpendicular to the twist axis. */
  swing: Quat;
  /** The rotation about the twist axis. */
  twist: Quat;
}
"#;

/// A quaternion `[x, y, z, w]`; as a rotation, `v' = q v q^-1` (unit length expected).
///
/// An immutable value: every operation returns a new `Quat`. Each one owns a little wasm
/// memory, freed by `free()`, by `using` (`Symbol.dispose`) or, eventually, by the garbage
/// collector. For many rotations at once use the batch functions (`mulQuats`, `slerpQuats`,
/// ...) on `Float32Array`s instead: one call for all of them.
///
/// Every method throws an `Error` naming the argument for NaN or infinite input, and on use
/// after `free()`.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug)]
pub struct Quat(pub(crate) glam::Quat);

impl Quat {
    fn wrap(r: nodrift::Result<glam::Quat>, func: &'static str) -> Result<Quat, JsError> {
        r.map(Quat).map_err(err(func))
    }
}

#[wasm_bindgen]
impl Quat {
    /// A quaternion with the given components, stored as given (not normalized; call
    /// `normalize()` to make a rotation of it).
    ///
    /// @throws {Error} if a component is NaN or infinite.
    #[wasm_bindgen(constructor)]
    pub fn new(x: f32, y: f32, z: f32, w: f32) -> Result<Quat, JsError> {
        const F: &str = "new Quat";
        Ok(Quat(glam::Quat::from_xyzw(
            finite(F, "x", x)?,
            finite(F, "y", y)?,
            finite(F, "z", z)?,
            finite(F, "w", w)?,
        )))
    }

    /// The identity rotation `[0, 0, 0, 1]`.
    pub fn identity() -> Quat {
        Quat(quat::IDENTITY)
    }

    /// A quaternion from an array `[x, y, z, w]` (a `Float32Array`, a plain array or a three.js
    /// / gl-matrix quaternion's array), stored as given.
    ///
    /// @throws {Error} unless `array` has length 4 and finite values.
    #[wasm_bindgen(js_name = fromArray)]
    pub fn from_array(array: &[f32]) -> Result<Quat, JsError> {
        quat4("Quat.fromArray", "array", array).map(Quat)
    }

    /// The rotation of `angle` radians about the axis `(ax, ay, az)` (right-handed: counter-
    /// clockwise looking down the axis at the origin). The axis need not be unit length.
    ///
    /// @throws {Error} for a zero or non-finite axis or a non-finite angle.
    #[wasm_bindgen(js_name = fromAxisAngle)]
    pub fn from_axis_angle(ax: f32, ay: f32, az: f32, angle: f32) -> Result<Quat, JsError> {
        Self::wrap(
            quat::from_axis_angle(Vec3::new(ax, ay, az), angle),
            "Quat.fromAxisAngle",
        )
    }

    /// The rotation of the Euler angles `a, b, c` (radians) in `order`. Positional, as in glam,
    /// Eigen and SciPy: `a` turns about the first axis of the order, so
    /// `fromEuler(a, b, c, "YXZ") = qY(a) qX(b) qZ(c)` (intrinsic), and the seed's Eq. 5 is
    /// `fromEuler(yaw, pitch, roll, "ZYX")`. three.js names angles by axis instead:
    /// `new THREE.Euler(x, y, z, "YXZ")` is `Quat.fromEuler(y, x, z, "YXZ")`.
    ///
    /// @throws {Error} for an unknown order or a non-finite angle.
    #[wasm_bindgen(js_name = fromEuler)]
    pub fn from_euler(
        a: f32,
        b: f32,
        c: f32,
        #[wasm_bindgen(unchecked_param_type = "EulerOrder")] order: &str,
    ) -> Result<Quat, JsError> {
        const F: &str = "Quat.fromEuler";
        let o = parse_order(F, order)?;
        Self::wrap(euler::try_from_euler(o, a, b, c), F)
    }

    /// The rotation of a column-major 3x3 matrix (`Float32Array(9)`). Scaled columns are
    /// accepted (the scale is divided out) and so are slightly drifted matrices (the nearest
    /// rotation is returned); rotations near 180 degrees are exact. The result has `w >= 0`.
    ///
    /// @throws {Error} unless `m` has 9 finite values; for a singular matrix, or a reflection
    /// (negative determinant: no rotation equals a mirror).
    #[wasm_bindgen(js_name = fromMat3)]
    pub fn from_mat3(m: &[f32]) -> Result<Quat, JsError> {
        const F: &str = "Quat.fromMat3";
        Self::wrap(quat::from_mat3(&mat3(F, "m", m)?), F)
    }

    /// The rotation of the upper 3x3 of a column-major 4x4 matrix (`Float32Array(16)`, e.g.
    /// three.js `Matrix4.elements` or a gl-matrix `mat4`); see `fromMat3`.
    ///
    /// @throws {Error} as `fromMat3`, and for a projective matrix (bottom row not `0 0 0 1`).
    #[wasm_bindgen(js_name = fromMat4)]
    pub fn from_mat4(m: &[f32]) -> Result<Quat, JsError> {
        const F: &str = "Quat.fromMat4";
        Self::wrap(quat::from_mat4(&mat4(F, "m", m)?), F)
    }

    /// The shortest rotation that turns direction `from` onto direction `to` (arrays of 3,
    /// any non-zero length). Exact for nearly parallel and nearly opposite directions.
    ///
    /// @throws {Error} for a zero or non-finite direction, or arrays not of length 3.
    #[wasm_bindgen(js_name = fromRotationArc)]
    pub fn from_rotation_arc(from: &[f32], to: &[f32]) -> Result<Quat, JsError> {
        const F: &str = "Quat.fromRotationArc";
        Self::wrap(
            interp::from_rotation_arc(vec3(F, "from", from)?, vec3(F, "to", to)?),
            F,
        )
    }

    /// The rotation that turns `+Z` onto `forward` and `+Y` as close to `up` as it can
    /// (three.js `Object3D.lookAt` for objects, Unity's `LookRotation`). For a camera, which
    /// looks down `-Z`, pass the negated view direction.
    ///
    /// @throws {Error} for zero or non-finite vectors, or `up` parallel to `forward`.
    #[wasm_bindgen(js_name = lookRotation)]
    pub fn look_rotation(forward: &[f32], up: &[f32]) -> Result<Quat, JsError> {
        const F: &str = "Quat.lookRotation";
        Self::wrap(
            interp::look_rotation(vec3(F, "forward", forward)?, vec3(F, "up", up)?),
            F,
        )
    }

    /// Spherical cubic interpolation (squad) between keys `q1` (at `t = 0`) and `q2` (at
    /// `t = 1`), with the neighbouring keys `q0` and `q3`, for curves through many keys with
    /// continuous angular velocity. At the ends of a key list pass the end key twice.
    ///
    /// @throws {Error} for a zero or non-finite key or `t`.
    pub fn squad(q0: &Quat, q1: &Quat, q2: &Quat, q3: &Quat, t: f32) -> Result<Quat, JsError> {
        Self::wrap(interp::squad(q0.0, q1.0, q2.0, q3.0, t), "Quat.squad")
    }

    /// The inner control point of squad at key `cur`, from its neighbours (Shoemake).
    ///
    /// @throws {Error} for a zero or non-finite key.
    #[wasm_bindgen(js_name = squadTangent)]
    pub fn squad_tangent(prev: &Quat, cur: &Quat, next: &Quat) -> Result<Quat, JsError> {
        Self::wrap(
            interp::squad_tangent(prev.0, cur.0, next.0),
            "Quat.squadTangent",
        )
    }

    /// The `x` component.
    #[wasm_bindgen(getter)]
    pub fn x(&self) -> f32 {
        self.0.x
    }

    /// The `y` component.
    #[wasm_bindgen(getter)]
    pub fn y(&self) -> f32 {
        self.0.y
    }

    /// The `z` component.
    #[wasm_bindgen(getter)]
    pub fn z(&self) -> f32 {
        self.0.z
    }

    /// The `w` (scalar) component.
    #[wasm_bindgen(getter)]
    pub fn w(&self) -> f32 {
        self.0.w
    }

    /// `[x, y, z, w]` as a new `Float32Array(4)`; `new THREE.Quaternion().fromArray(q.toArray())`
    /// and gl-matrix `quat` read it as is.
    #[wasm_bindgen(js_name = toArray)]
    pub fn to_array(&self) -> js_sys::Float32Array {
        f32s(&self.0.to_array())
    }

    /// A copy of this quaternion.
    #[wasm_bindgen(js_name = clone)]
    pub fn clone_js(&self) -> Quat {
        *self
    }

    /// The Hamilton product `this * r`: as rotations, first `r`, then `this`
    /// (`quat.multiply(out, this, r)` in gl-matrix, `multiplyQuaternions(this, r)` in three.js).
    /// Not renormalized: the exact product; see `compose` to chain rotations without drift.
    pub fn mul(&self, r: &Quat) -> Quat {
        Quat(quat::mul(self.0, r.0))
    }

    /// The rotation `this * r` (first `r`, then `this`), computed in f64 and renormalized:
    /// chain it 10^6 times and `|q|` stays within 1e-7 of 1.
    ///
    /// @throws {Error} if either quaternion is zero.
    pub fn compose(&self, r: &Quat) -> Result<Quat, JsError> {
        Self::wrap(quat::compose(self.0, r.0), "Quat.compose")
    }

    /// The conjugate `[-x, -y, -z, w]`: the inverse rotation of a unit quaternion.
    pub fn conjugate(&self) -> Quat {
        Quat(quat::conjugate(self.0))
    }

    /// The inverse `conjugate / |q|^2`, for any non-zero quaternion.
    ///
    /// @throws {Error} for a zero quaternion.
    pub fn inverse(&self) -> Result<Quat, JsError> {
        Self::wrap(quat::inverse(self.0), "Quat.inverse")
    }

    /// `this / |this|` (computed in f64, so tiny and huge quaternions normalize too).
    ///
    /// @throws {Error} for a zero quaternion.
    pub fn normalize(&self) -> Result<Quat, JsError> {
        Self::wrap(quat::normalize(self.0), "Quat.normalize")
    }

    /// The length `|q| = sqrt(x² + y² + z² + w²)`.
    pub fn length(&self) -> f32 {
        self.0.length()
    }

    /// The 4D dot product with `r`.
    pub fn dot(&self, r: &Quat) -> f32 {
        self.0.dot(r.0)
    }

    /// Whether every component is within `epsilon` of `r`'s (default 1e-6). `q` and `-q` are
    /// the same rotation but not equal here; use `angleTo` to compare rotations.
    pub fn equals(&self, r: &Quat, epsilon: Option<f32>) -> bool {
        self.0.abs_diff_eq(r.0, epsilon.unwrap_or(1e-6))
    }

    /// The angle in radians, in `[0, pi]`, of the rotation from `this` to `b`. Accurate to
    /// f32 rounding for every angle down to the smallest (gl-matrix's `getAngle` returns NaN
    /// or 0 for small ones); `q` and `-q` give 0.
    ///
    /// @throws {Error} if either quaternion is zero.
    #[wasm_bindgen(js_name = angleTo)]
    pub fn angle_to(&self, b: &Quat) -> Result<f32, JsError> {
        quat::angle_between(self.0, b.0).map_err(err("Quat.angleTo"))
    }

    /// Rotates the vector `(x, y, z)`: `q v q^-1`; returns a new `Float32Array(3)`.
    /// `this` need not be unit (the result does not depend on its length).
    ///
    /// @throws {Error} for a zero quaternion or a non-finite vector.
    #[wasm_bindgen(js_name = rotateVec3)]
    pub fn rotate_vec3(&self, x: f32, y: f32, z: f32) -> Result<js_sys::Float32Array, JsError> {
        quat::rotate_vec3(self.0, Vec3::new(x, y, z))
            .map(|v| f32s(&v.to_array()))
            .map_err(err("Quat.rotateVec3"))
    }

    /// The Euler angles `[a, b, c]` (radians, positional; see `fromEuler`) as a new
    /// `Float32Array(3)`. The first and third in `[-pi, pi]`, the middle in `[-pi/2, pi/2]`
    /// (Tait-Bryan) or `[0, pi]` (proper Euler). At gimbal lock the third angle is 0. Round
    /// trips within 1e-6 rad of orientation, also near gimbal lock.
    ///
    /// @throws {Error} for an unknown order or a zero quaternion.
    #[wasm_bindgen(js_name = toEuler)]
    pub fn to_euler(
        &self,
        #[wasm_bindgen(unchecked_param_type = "EulerOrder")] order: &str,
    ) -> Result<js_sys::Float32Array, JsError> {
        const F: &str = "Quat.toEuler";
        let o = parse_order(F, order)?;
        euler::to_euler(o, self.0).map(|a| f32s(&a)).map_err(err(F))
    }

    /// Whether this rotation, written as Euler angles in `order`, is at gimbal lock (the
    /// middle angle within 1e-3 rad of its singular value). `false` for a zero quaternion.
    ///
    /// @throws {Error} for an unknown order.
    #[wasm_bindgen(js_name = isGimbalLocked)]
    pub fn is_gimbal_locked(
        &self,
        #[wasm_bindgen(unchecked_param_type = "EulerOrder")] order: &str,
    ) -> Result<bool, JsError> {
        Ok(euler::is_gimbal_locked(
            parse_order("Quat.isGimbalLocked", order)?,
            self.0,
        ))
    }

    /// The distance in radians of the Euler middle angle from gimbal lock in `order`: 0 at
    /// the singularity, up to pi/2.
    ///
    /// @throws {Error} for an unknown order or a zero quaternion.
    #[wasm_bindgen(js_name = gimbalLockDistance)]
    pub fn gimbal_lock_distance(
        &self,
        #[wasm_bindgen(unchecked_param_type = "EulerOrder")] order: &str,
    ) -> Result<f32, JsError> {
        const F: &str = "Quat.gimbalLockDistance";
        euler::gimbal_lock_distance(parse_order(F, order)?, self.0).map_err(err(F))
    }

    /// The rotation matrix as a new column-major `Float32Array(9)` (`M v = q v q^-1`).
    ///
    /// @throws {Error} for a zero quaternion.
    #[wasm_bindgen(js_name = toMat3)]
    pub fn to_mat3(&self) -> Result<js_sys::Float32Array, JsError> {
        quat::to_mat3(self.0)
            .map(|m| f32s(&m.to_cols_array()))
            .map_err(err("Quat.toMat3"))
    }

    /// The rotation matrix as a new column-major `Float32Array(16)`, no translation:
    /// `new THREE.Matrix4().fromArray(q.toMat4())` and gl-matrix read it as is.
    ///
    /// @throws {Error} for a zero quaternion.
    #[wasm_bindgen(js_name = toMat4)]
    pub fn to_mat4(&self) -> Result<js_sys::Float32Array, JsError> {
        quat::to_mat3(self.0)
            .map(|m| f32s(&glam::Mat4::from_mat3(m).to_cols_array()))
            .map_err(err("Quat.toMat4"))
    }

    /// The axis (unit `Float32Array(3)`) and angle (radians, in `[0, pi]`) of this rotation.
    /// The identity gives axis `+X`, angle 0.
    ///
    /// @throws {Error} for a zero quaternion.
    #[wasm_bindgen(js_name = toAxisAngle, unchecked_return_type = "AxisAngle")]
    pub fn to_axis_angle(&self) -> Result<js_sys::Object, JsError> {
        let (axis, angle) = quat::to_axis_angle(self.0).map_err(err("Quat.toAxisAngle"))?;
        let o = js_sys::Object::new();
        set(&o, "axis", f32s(&axis.to_array()));
        set(&o, "angle", angle);
        Ok(o)
    }

    /// Spherical linear interpolation from `this` (`t = 0`) to `b` (`t = 1`) along the shorter
    /// arc, at constant angular speed; `t` outside `[0, 1]` extrapolates. Within 1e-6 rad of
    /// exact, also for nearly identical and nearly opposite inputs.
    ///
    /// @throws {Error} for a zero quaternion or a non-finite `t`.
    pub fn slerp(&self, b: &Quat, t: f32) -> Result<Quat, JsError> {
        Self::wrap(interp::slerp(self.0, b.0, t), "Quat.slerp")
    }

    /// Slerp along the longer arc (through more than 180 degrees).
    ///
    /// @throws {Error} as `slerp`.
    #[wasm_bindgen(js_name = slerpLong)]
    pub fn slerp_long(&self, b: &Quat, t: f32) -> Result<Quat, JsError> {
        Self::wrap(interp::slerp_long(self.0, b.0, t), "Quat.slerpLong")
    }

    /// Normalized linear interpolation along the shorter arc: the path of slerp, not at
    /// constant speed.
    ///
    /// @throws {Error} as `slerp`.
    pub fn nlerp(&self, b: &Quat, t: f32) -> Result<Quat, JsError> {
        Self::wrap(interp::nlerp(self.0, b.0, t), "Quat.nlerp")
    }

    /// The quaternion logarithm `[axis * theta, ln |q|]` (for a unit quaternion: half the
    /// rotation vector, with `w = 0`).
    ///
    /// @throws {Error} for a zero quaternion.
    pub fn log(&self) -> Result<Quat, JsError> {
        Self::wrap(interp::log(self.0), "Quat.log")
    }

    /// The quaternion exponential `e^w [v̂ sin |v|, cos |v|]`, the inverse of `log`.
    ///
    /// @throws {Error} when the result overflows f32.
    pub fn exp(&self) -> Result<Quat, JsError> {
        Self::wrap(interp::exp(self.0), "Quat.exp")
    }

    /// This rotation to the power `t`: the same axis, `t` times the (shorter) angle.
    ///
    /// @throws {Error} for a zero quaternion or a non-finite `t`.
    pub fn pow(&self, t: f32) -> Result<Quat, JsError> {
        Self::wrap(interp::pow(self.0, t), "Quat.pow")
    }

    /// Splits this rotation into `swing * twist`, where `twist` turns about the axis
    /// `(ax, ay, az)` (any non-zero length) and `swing` about an axis perpendicular to it.
    ///
    /// @throws {Error} for a zero quaternion or a zero or non-finite axis.
    #[wasm_bindgen(js_name = swingTwist, unchecked_return_type = "SwingTwist")]
    pub fn swing_twist(&self, ax: f32, ay: f32, az: f32) -> Result<js_sys::Object, JsError> {
        const F: &str = "Quat.swingTwist";
        let (swing, twist) =
            interp::swing_twist(self.0, xyz(F, "axis", ax, ay, az)?).map_err(err(F))?;
        let o = js_sys::Object::new();
        set(&o, "swing", Quat(swing));
        set(&o, "twist", Quat(twist));
        Ok(o)
    }

    /// `"Quat(x, y, z, w)"`.
    #[wasm_bindgen(js_name = toString)]
    pub fn to_string_js(&self) -> String {
        let q = self.0;
        format!(
            "Quat({}, {}, {}, {})",
            num(q.x),
            num(q.y),
            num(q.z),
            num(q.w)
        )
    }
}
