// `Quat`: a quaternion value, four numbers in a plain JS object. The small operations run in
// JS (kernels.js: the core's formulas, the core's bits); the rest, and every error, come from
// the core through one wasm call.
import * as raw from "./nodrift_bg.js";
import { F32, finite, finite32, num, numbers, numbersInto, object, result, typeError, typedArrayTag, writeInto } from "./args.js";
import {
  A, K, quatAngleTo, quatConjugate, quatDot, quatEquals, quatFromAxisAngle, quatFromEuler, quatHamilton, quatInverse,
  quatLength, quatMul, quatNlerp, quatNormalize, quatRotateVec3, quatSlerp, quatToEuler, quatToMat3, quatToMat4,
} from "./kernels.js";
import { clip, fail, I, O, order } from "./wasm.js";

const fround = Math.fround;

// The components of the last quaternion read by `readQ` and vector read by `readV`: in
// typed arrays, so that reading allocates nothing (a double in a module-level `let` is boxed
// on every store). Callers copy them to locals before reading the next.
export const Q = new Float64Array(4);
export const V = new Float64Array(3);

// What `raw.quat_pair` computes (see crates/nodrift-wasm/src/quat.rs).
const MUL = 0;
const HAMILTON = 1;
const DOT = 2;
const ANGLE = 3;
const EQUALS = 4;

/** Throws the TypeError for an argument that is not a quaternion-like object. */
function notQuat(func, name, q) {
  throw typeError(func, name, "a Quat (an object with numbers x, y, z, w)", q);
}

/** Reads a quaternion-like `{x, y, z, w}` (a `Quat`, a copy of one, a three.js `Quaternion`). */
export function readQ(func, name, q) {
  if (q === null || typeof q !== "object") throw typeError(func, name, "a Quat (an object with numbers x, y, z, w)", q);
  const x = q.x;
  const y = q.y;
  const z = q.z;
  const w = q.w;
  if (typeof x !== "number" || typeof y !== "number" || typeof z !== "number" || typeof w !== "number") {
    throw typeError(func, name, "a Quat (an object with numbers x, y, z, w)", q);
  }
  Q[0] = x;
  Q[1] = y;
  Q[2] = z;
  Q[3] = w;
}

/** Throws the error for components that are not all finite numbers. */
function badComponents(F, x, y, z, w) {
  finite32(F, "x", x);
  finite32(F, "y", y);
  finite32(F, "z", z);
  finite32(F, "w", w);
}

/** Whether four values are numbers that are finite as f32 (no user code runs: types first). */
function f32s(x, y, z, w) {
  return (
    typeof x === "number" && typeof y === "number" && typeof z === "number" && typeof w === "number" &&
    Number.isFinite(fround(x)) && Number.isFinite(fround(y)) && Number.isFinite(fround(z)) && Number.isFinite(fround(w))
  );
}

/**
 * `setQ` of the kernel's results `K[0..4]`: read here, not passed (doubles passed to a call V8
 * does not inline are boxed, an allocation each).
 */
function setK(func, out) {
  if (out === null || typeof out !== "object" || Array.isArray(out) || typedArrayTag(out) !== undefined) {
    return setQ(func, out, K[0], K[1], K[2], K[3]);
  }
  const x = K[0];
  const y = K[1];
  const z = K[2];
  const w = K[3];
  try {
    out.x = x;
    out.y = y;
    out.z = z;
    out.w = w;
  } catch (e) {
    throw new TypeError(`${func}: could not write the result into \`out\`: ${clip(e?.message ?? e)}`);
  }
  return out;
}

/** Writes four operands of a kernel into `A[0..4]` (see kernels.js: kernels take no number arguments). */
function stage4(x, y, z, w) {
  A[0] = x;
  A[1] = y;
  A[2] = z;
  A[3] = w;
}

/**
 * After a kernel declined (see kernels.js): the wasm twin's `status`, and its first `n`
 * results copied into `K`, or its error thrown. (`O()` first: before init it throws the
 * clear error, and the twin is called only after it.)
 */
export function twin(F, status, n) {
  if (status !== 0) throw fail(F);
  const o = O();
  for (let i = 0; i < n; i++) K[i] = o[i];
}

/** The result area's first four numbers as `out` (a new Quat when it is undefined). */
function give(func, out, o) {
  const x = o[0];
  const y = o[1];
  const z = o[2];
  const w = o[3];
  if (out === undefined) return new Quat(x, y, z, w);
  return setQ(func, out, x, y, z, w);
}

/**
 * Writes four numbers into the quaternion-like `out`; an array or typed array gets them as
 * `[x, y, z, w]`, as `toArray(out)` writes them.
 */
export function setQ(func, out, x, y, z, w) {
  if (out === null || typeof out !== "object") throw typeError(func, "out", "a Quat to write the result into", out);
  if (Array.isArray(out) || typedArrayTag(out) !== undefined) {
    writeInto(func, "out", out, [x, y, z, w]);
    return out;
  }
  try {
    out.x = x;
    out.y = y;
    out.z = z;
    out.w = w;
  } catch (e) {
    throw new TypeError(`${func}: could not write the result into \`out\`: ${clip(e?.message ?? e)}`);
  }
  return out;
}

/** Reads a vector given either as `x, y, z` numbers or as one array-like of 3 into `V`; returns how many arguments it took. */
export function readV(func, name, a, b, c) {
  if (typeof a === "number") {
    // (The names in messages are made only on failure: a template per call allocates.)
    if (typeof b !== "number") num(func, `${name}[1]`, b);
    if (typeof c !== "number") num(func, `${name}[2]`, c);
    V[0] = a;
    V[1] = b;
    V[2] = c;
    return 3;
  }
  numbersInto(func, name, a, 3, V, 0);
  return 1;
}

/** Shortest decimal that reads back as the same f32 (`0.1`, not `0.10000000149011612`). */
export function f32String(x) {
  if (fround(x) === x && Number.isFinite(x)) {
    for (let p = 1; p <= 9; p++) {
      const s = Number(x.toPrecision(p));
      if (fround(s) === x) return String(s);
    }
  }
  return String(x);
}

/** Writes an array-like matrix of `n` numbers into the operand area (read fully first). */
export function putMatrix(func, name, m, n) {
  const values = numbers(func, name, m, n);
  const io = I();
  for (let i = 0; i < n; i++) io[i] = values[i];
}

/**
 * A quaternion `[x, y, z, w]`; as a rotation, `v' = q v q^-1` (unit length expected).
 *
 * A plain value: four numbers in own properties (`x y z w`, rounded to f32), garbage
 * collected like any object, no `free()`. A copy (`{...q}`, `Object.assign`,
 * `structuredClone`) works wherever a `Quat` is expected; so does a three.js `Quaternion`.
 * Methods return new objects, or write into `out` when one is given (no allocation).
 */
export class Quat {
  /** A quaternion with the given components (default: the identity), stored as given, rounded to f32. */
  constructor(x = 0, y = 0, z = 0, w = 1) {
    if (typeof x !== "number" || typeof y !== "number" || typeof z !== "number" || typeof w !== "number") {
      badComponents("new Quat", x, y, z, w);
    }
    const a = fround(x);
    const b = fround(y);
    const c = fround(z);
    const d = fround(w);
    if (!(Number.isFinite(a) && Number.isFinite(b) && Number.isFinite(c) && Number.isFinite(d))) badComponents("new Quat", x, y, z, w);
    this.x = a;
    this.y = b;
    this.z = c;
    this.w = d;
  }

  /** The identity rotation `[0, 0, 0, 1]`. */
  static identity() {
    return new Quat(0, 0, 0, 1);
  }

  /** A quaternion from `array[offset .. offset + 4]` as `x y z w`. */
  static fromArray(array, offset = 0) {
    const F = "Quat.fromArray";
    object(F, "array", array, "an array of numbers");
    const at = num(F, "offset", offset);
    if (!Number.isInteger(at) || at < 0) throw new RangeError(`${F}: \`offset\` must be a non-negative integer, got ${at}`);
    let v;
    if (at === 0) {
      v = numbers(F, "array", array, 4);
    } else {
      const all = ArrayBuffer.isView(array) ? array.length : array.length;
      if (typeof all !== "number" || !(all >= at + 4)) {
        throw Object.assign(new RangeError(`${F}: \`offset\` ${at} + 4 is past the end of \`array\` (length ${all})`), { code: "OUT_OF_RANGE" });
      }
      v = numbers(F, "array", Array.prototype.slice.call(array, at, at + 4), 4);
    }
    for (let i = 0; i < 4; i++) finite32(F, `array[${at + i}]`, v[i]);
    return new Quat(v[0], v[1], v[2], v[3]);
  }

  /**
   * The rotation of `angle` radians about `axis` (`x, y, z` or `[x, y, z]`; any non-zero
   * length), as a new Quat or into `out`.
   */
  static fromAxisAngle(a, b, c, d, e) {
    const F = "Quat.fromAxisAngle";
    const used = readV(F, "axis", a, b, c);
    const angle = num(F, "angle", used === 3 ? d : b);
    const out = used === 3 ? e : c;
    const x = V[0];
    const y = V[1];
    const z = V[2];
    stage4(x, y, z, angle);
    if (!quatFromAxisAngle()) twin(F, (O(), raw.quat_from_axis_angle(x, y, z, angle)), 4);
    return out === undefined ? new Quat(K[0], K[1], K[2], K[3]) : setK(F, out);
  }

  /** The rotation of positional Euler angles `a, b, c` (radians) in `order` (default `"XYZ"`). */
  static fromEuler(a, b, c, ord = "XYZ", out = undefined) {
    const k = order("Quat.fromEuler", ord);
    if (typeof a !== "number" || typeof b !== "number" || typeof c !== "number") {
      num("Quat.fromEuler", "a", a);
      num("Quat.fromEuler", "b", b);
      num("Quat.fromEuler", "c", c);
    }
    A[0] = a;
    A[1] = b;
    A[2] = c;
    if (!quatFromEuler(k)) twin("Quat.fromEuler", (O(), raw.quat_from_euler(a, b, c, k)), 4);
    return out === undefined ? new Quat(K[0], K[1], K[2], K[3]) : setK("Quat.fromEuler", out);
  }

  /** The rotation of a column-major 3x3 matrix (9 numbers). */
  static fromMat3(m) {
    return fromMatrix("Quat.fromMat3", 9, m, raw.quat_from_mat3);
  }

  /** The rotation of the upper 3x3 of a column-major 4x4 matrix (16 numbers). */
  static fromMat4(m) {
    return fromMatrix("Quat.fromMat4", 16, m, raw.quat_from_mat4);
  }

  /** The shortest rotation turning direction `from` onto direction `to` (arrays of 3). */
  static fromRotationArc(from, to) {
    return fromVectors("Quat.fromRotationArc", 0, ["from", "to"], from, to);
  }

  /** The rotation turning `+Z` onto `forward` with `+Y` as close to `up` as it can. */
  static lookRotation(forward, up) {
    return fromVectors("Quat.lookRotation", 1, ["forward", "up"], forward, up);
  }

  /** Squad between `q1` (t = 0) and `q2` (t = 1) with neighbours `q0` and `q3`. */
  static squad(q0, q1, q2, q3, t, out = undefined) {
    const F = "Quat.squad";
    const keys = [q0, q1, q2, q3].map((q, i) => {
      readQ(F, `q${i}`, q);
      return [Q[0], Q[1], Q[2], Q[3]];
    });
    num(F, "t", t);
    const io = I();
    for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) io[4 * i + j] = keys[i][j];
    const o = O();
    if (raw.quat_squad(t) !== 0) throw fail(F);
    return give(F, out, o);
  }

  /** The inner squad control point at `cur`, from its neighbours. */
  static squadTangent(prev, cur, next, out = undefined) {
    const F = "Quat.squadTangent";
    const keys = [prev, cur, next].map((q, i) => {
      readQ(F, ["prev", "cur", "next"][i], q);
      return [Q[0], Q[1], Q[2], Q[3]];
    });
    const io = I();
    for (let i = 0; i < 3; i++) for (let j = 0; j < 4; j++) io[4 * i + j] = keys[i][j];
    const o = O();
    if (raw.quat_squad_tangent() !== 0) throw fail(F);
    return give(F, out, o);
  }

  /** Sets the components (rounded to f32); returns `this`. */
  set(x, y, z, w) {
    if (this === null || typeof this !== "object") notQuat("Quat.set", "this", this);
    if (!f32s(x, y, z, w)) badComponents("Quat.set", x, y, z, w);
    return setQ("Quat.set", this, fround(x), fround(y), fround(z), fround(w));
  }

  /** Copies `q` into this; returns `this`. */
  copy(q) {
    readQ("Quat.copy", "this", this);
    readQ("Quat.copy", "q", q);
    if (!f32s(Q[0], Q[1], Q[2], Q[3])) badComponents("Quat.copy", Q[0], Q[1], Q[2], Q[3]);
    return setQ("Quat.copy", this, fround(Q[0]), fround(Q[1]), fround(Q[2]), fround(Q[3]));
  }

  /** A copy. */
  clone() {
    readQ("Quat.clone", "this", this);
    if (!f32s(Q[0], Q[1], Q[2], Q[3])) badComponents("Quat.clone", Q[0], Q[1], Q[2], Q[3]);
    return new Quat(Q[0], Q[1], Q[2], Q[3]);
  }

  /**
   * The rotation `this * r` (first `r`, then `this`), computed in f64 and renormalized, so
   * chains of products do not drift (10^6 of them keep `| |q| - 1 |` below 1e-7).
   */
  mul(r, out) {
    if (this == null) notQuat("Quat.mul", "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat("Quat.mul", "this", this);
    if (r === null || typeof r !== "object") notQuat("Quat.mul", "r", r);
    const bx = r.x;
    const by = r.y;
    const bz = r.z;
    const bw = r.w;
    if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat("Quat.mul", "r", r);
    stage4(ax, ay, az, aw);
    A[4] = bx;
    A[5] = by;
    A[6] = bz;
    A[7] = bw;
    if (!quatMul()) twin("Quat.mul", (O(), raw.quat_pair(MUL, ax, ay, az, aw, bx, by, bz, bw, 0)), 4);
    return out === undefined ? new Quat(K[0], K[1], K[2], K[3]) : setK("Quat.mul", out);
  }

  /** The exact Hamilton product `this * r` of any two quaternions (not renormalized). */
  hamilton(r, out = undefined) {
    pair(this, "Quat.hamilton", HAMILTON, quatHamilton, r, "r", 0);
    return out === undefined ? new Quat(K[0], K[1], K[2], K[3]) : setK("Quat.hamilton", out);
  }

  /** The conjugate `[-x, -y, -z, w]`: the inverse rotation of a unit quaternion. */
  conjugate(out = undefined) {
    return unary(this, "Quat.conjugate", quatConjugate, raw.quat_conjugate, out);
  }

  /** The inverse `conjugate / |q|^2`. */
  inverse(out = undefined) {
    return unary(this, "Quat.inverse", quatInverse, raw.quat_inverse, out);
  }

  /** `this / |this|` (in f64). */
  normalize(out = undefined) {
    return unary(this, "Quat.normalize", quatNormalize, raw.quat_normalize, out);
  }

  /** The quaternion logarithm. */
  log(out = undefined) {
    return unary(this, "Quat.log", null, raw.quat_log, out);
  }

  /** The quaternion exponential. */
  exp(out = undefined) {
    return unary(this, "Quat.exp", null, raw.quat_exp, out);
  }


  /** The length `|q|`, in f64 (finite for every finite quaternion). */
  length() {
    const F = "Quat.length";
    readQ(F, "this", this);
    stage4(Q[0], Q[1], Q[2], Q[3]);
    if (!quatLength()) twin(F, (O(), raw.quat_length(Q[0], Q[1], Q[2], Q[3])), 1);
    return K[0];
  }

  /** The 4D dot product with `r`, in f64. */
  dot(r) {
    pair(this, "Quat.dot", DOT, quatDot, r, "r", 0);
    return K[0];
  }

  /** Whether every component is within `epsilon` (default 1e-6, finite and >= 0) of `r`'s. */
  equals(r, epsilon = 1e-6) {
    const F = "Quat.equals";
    if (finite(F, "epsilon", epsilon) < 0) throw new RangeError(`${F}: \`epsilon\` must be >= 0, got ${epsilon}`);
    pair(this, F, EQUALS, quatEquals, r, "r", epsilon);
    return K[0] === 1;
  }

  /** The angle in radians, in `[0, pi]`, of the rotation from `this` to `b`; exact for tiny angles. */
  angleTo(b) {
    pair(this, "Quat.angleTo", ANGLE, quatAngleTo, b, "b", 0);
    return K[0];
  }

  /** Rotates the vector (`x, y, z` or `[x, y, z]`): `q v q^-1`, as a new Float32Array(3) or into `out`. */
  rotateVec3(a, b, c, d) {
    const F = "Quat.rotateVec3";
    const used = readV(F, "v", a, b, c);
    const out = used === 3 ? d : b;
    const x = V[0];
    const y = V[1];
    const z = V[2];
    readQ(F, "this", this);
    stage4(Q[0], Q[1], Q[2], Q[3]);
    A[4] = x;
    A[5] = y;
    A[6] = z;
    if (!quatRotateVec3()) twin(F, (O(), raw.quat_rotate_vec3(Q[0], Q[1], Q[2], Q[3], x, y, z)), 3);
    if (out === undefined) {
      const v = new F32(3);
      v[0] = K[0];
      v[1] = K[1];
      v[2] = K[2];
      return v;
    }
    return result(F, out, K, 3);
  }

  /** The positional Euler angles `[a, b, c]` in `order` (default `"XYZ"`), as a Float32Array(3) or into `out`. */
  toEuler(ord = "XYZ", out = undefined) {
    const k = order("Quat.toEuler", ord);
    if (this == null) notQuat("Quat.toEuler", "this", this);
    const x = this.x;
    const y = this.y;
    const z = this.z;
    const w = this.w;
    if (typeof x !== "number" || typeof y !== "number" || typeof z !== "number" || typeof w !== "number") notQuat("Quat.toEuler", "this", this);
    stage4(x, y, z, w);
    if (!quatToEuler(k)) twin("Quat.toEuler", (O(), raw.quat_to_euler(x, y, z, w, k)), 3);
    if (out === undefined) {
      const e = new F32(3);
      e[0] = K[0];
      e[1] = K[1];
      e[2] = K[2];
      return e;
    }
    return result("Quat.toEuler", out, K, 3);
  }

  /** Whether this rotation is at gimbal lock in `order` (middle angle within 1e-3 rad of singular). */
  isGimbalLocked(ord = "XYZ") {
    const F = "Quat.isGimbalLocked";
    const k = order(F, ord);
    readQ(F, "this", this);
    O();
    const r = raw.quat_is_gimbal_locked(Q[0], Q[1], Q[2], Q[3], k);
    if (r > 1) throw fail(F);
    return r === 1;
  }

  /** The distance in radians of the middle Euler angle from gimbal lock in `order`. */
  gimbalLockDistance(ord = "XYZ") {
    const F = "Quat.gimbalLockDistance";
    const k = order(F, ord);
    readQ(F, "this", this);
    const o = O();
    if (raw.quat_gimbal_lock_distance(Q[0], Q[1], Q[2], Q[3], k) !== 0) throw fail(F);
    return o[0];
  }

  /** The rotation matrix, column-major, as a new Float32Array(9) or into `out`. */
  toMat3(out = undefined) {
    const F = "Quat.toMat3";
    readQ(F, "this", this);
    stage4(Q[0], Q[1], Q[2], Q[3]);
    if (!quatToMat3()) twin(F, (O(), raw.quat_to_mat3(Q[0], Q[1], Q[2], Q[3])), 9);
    return result(F, out, K, 9);
  }

  /** The rotation matrix as a column-major 4x4 (no translation), a new Float32Array(16) or into `out`. */
  toMat4(out = undefined) {
    const F = "Quat.toMat4";
    readQ(F, "this", this);
    stage4(Q[0], Q[1], Q[2], Q[3]);
    if (!quatToMat4()) twin(F, (O(), raw.quat_to_mat4(Q[0], Q[1], Q[2], Q[3])), 16);
    return result(F, out, K, 16);
  }

  /** The axis (unit Float32Array(3)) and angle (radians, in `[0, pi]`). */
  toAxisAngle() {
    const F = "Quat.toAxisAngle";
    readQ(F, "this", this);
    const o = O();
    if (raw.quat_to_axis_angle(Q[0], Q[1], Q[2], Q[3]) !== 0) throw fail(F);
    return { axis: new F32([o[0], o[1], o[2]]), angle: o[3] };
  }

  /** Spherical linear interpolation to `b` along the shorter arc; within 1e-6 rad of exact. */
  slerp(b, t, out = undefined) {
    return interp(this, "Quat.slerp", SLERP, quatSlerp, b, t, out);
  }

  /** Slerp along the longer arc. */
  slerpLong(b, t, out = undefined) {
    return interp(this, "Quat.slerpLong", SLERP_LONG, null, b, t, out);
  }

  /** Normalized linear interpolation along the shorter arc. */
  nlerp(b, t, out = undefined) {
    return interp(this, "Quat.nlerp", NLERP, quatNlerp, b, t, out);
  }


  /** This rotation to the power `t`: the same axis, `t` times the angle. */
  pow(t, out = undefined) {
    const F = "Quat.pow";
    num(F, "t", t);
    readQ(F, "this", this);
    const o = O();
    if (raw.quat_pow(Q[0], Q[1], Q[2], Q[3], t) !== 0) throw fail(F);
    return give(F, out, o);
  }

  /** Splits this rotation into `swing * twist`, `twist` about `axis` (`[x, y, z]` or `x, y, z`). */
  swingTwist(a, b, c) {
    const F = "Quat.swingTwist";
    readV(F, "axis", a, b, c);
    const x = V[0];
    const y = V[1];
    const z = V[2];
    readQ(F, "this", this);
    const o = O();
    if (raw.quat_swing_twist(Q[0], Q[1], Q[2], Q[3], x, y, z) !== 0) throw fail(F);
    return { swing: new Quat(o[0], o[1], o[2], o[3]), twist: new Quat(o[4], o[5], o[6], o[7]) };
  }

  /** `[x, y, z, w]` as a new Float32Array(4), or into `out` from `offset`. */
  toArray(out = undefined, offset = 0) {
    const F = "Quat.toArray";
    readQ(F, "this", this);
    const v = [Q[0], Q[1], Q[2], Q[3]];
    if (out === undefined) return new F32(v);
    const at = num(F, "offset", offset);
    if (!Number.isInteger(at) || at < 0) throw new RangeError(`${F}: \`offset\` must be a non-negative integer, got ${at}`);
    return writeInto(F, "out", out, v, at);
  }

  /** `[x, y, z, w]`, for `JSON.stringify`. */
  toJSON() {
    readQ("Quat.toJSON", "this", this);
    return [Q[0], Q[1], Q[2], Q[3]];
  }

  /** `"Quat(x, y, z, w)"` with the shortest decimals that read back as the same f32. */
  toString() {
    readQ("Quat.toString", "this", this);
    return `Quat(${f32String(Q[0])}, ${f32String(Q[1])}, ${f32String(Q[2])}, ${f32String(Q[3])})`;
  }
}

/** A one-quaternion operation: `kernel` (or null: wasm only), else its twin `f`. */
function unary(self, F, kernel, f, out) {
  if (self == null) notQuat(F, "this", self);
  const x = self.x;
  const y = self.y;
  const z = self.z;
  const w = self.w;
  if (typeof x !== "number" || typeof y !== "number" || typeof z !== "number" || typeof w !== "number") notQuat(F, "this", self);
  stage4(x, y, z, w);
  if (kernel === null || !kernel()) twin(F, (O(), f(x, y, z, w)), 4);
  return out === undefined ? new Quat(K[0], K[1], K[2], K[3]) : setK(F, out);
}

// What `raw.quat_interp` computes (see crates/nodrift-wasm/src/quat.rs).
const SLERP = 0;
const SLERP_LONG = 1;
const NLERP = 2;

function interp(self, F, kind, kernel, b, t, out) {
  if (self == null) notQuat(F, "this", self);
  const ax = self.x;
  const ay = self.y;
  const az = self.z;
  const aw = self.w;
  if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", self);
  if (b === null || typeof b !== "object") notQuat(F, "b", b);
  const bx = b.x;
  const by = b.y;
  const bz = b.z;
  const bw = b.w;
  if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, "b", b);
  if (typeof t !== "number") num(F, "t", t);
  stage4(ax, ay, az, aw);
  A[4] = bx;
  A[5] = by;
  A[6] = bz;
  A[7] = bw;
  A[8] = t;
  if (kernel === null || !kernel()) {
    twin(F, (O(), raw.quat_interp(kind, ax, ay, az, aw, bx, by, bz, bw, t)), 4);
  }
  return out === undefined ? new Quat(K[0], K[1], K[2], K[3]) : setK(F, out);
}

/** `raw.quat_pair(op)` of `self` and `r` (named `name`), by its kernel where it can: into `K`. */
function pair(self, F, op, kernel, r, name, epsilon) {
  readQ(F, "this", self);
  const ax = Q[0];
  const ay = Q[1];
  const az = Q[2];
  const aw = Q[3];
  readQ(F, name, r);
  stage4(ax, ay, az, aw);
  A[4] = Q[0];
  A[5] = Q[1];
  A[6] = Q[2];
  A[7] = Q[3];
  A[8] = epsilon;
  if (!kernel()) twin(F, (O(), raw.quat_pair(op, ax, ay, az, aw, Q[0], Q[1], Q[2], Q[3], epsilon)), 1 + 3 * (op === HAMILTON));
}

function fromVectors(F, kind, names, a, b) {
  const f = numbers(F, names[0], a, 3);
  const t = numbers(F, names[1], b, 3);
  const o = O();
  if (raw.quat_from_vectors(kind, f[0], f[1], f[2], t[0], t[1], t[2]) !== 0) throw fail(F);
  return give(F, undefined, o);
}

function fromMatrix(F, n, m, f) {
  putMatrix(F, "m", m, n);
  const o = O();
  if (f() !== 0) throw fail(F);
  return give(F, undefined, o);
}
