// `Quat`: a quaternion value, four numbers in a plain JS object. The small operations run in
// JS (kernels.js: the core's formulas, the core's bits); the rest, and every error, come from
// the core through one wasm call.
import * as raw from "./nodrift_bg.js";
import { F32, finite, finite32, num, numbers, numbersInto, object, result, typeError, typedArrayTag, writeInto } from "./args.js";
import {
  K, quatAngleTo, quatConjugate, quatDot, quatEquals, quatHamilton, quatInverse, quatLength, quatMul, quatNlerp,
  quatNormalize, quatRotateVec3, quatToMat3, quatToMat4,
} from "./kernels.js";
import { clip, fail, I, O, order } from "./wasm.js";

// The shared arrays under module-local `var` names (why: see kernels.js, OP and RS).
var RS = K;

const fround = Math.fround;
// (A `var` too: the hot methods call it many times.)
var fr = Math.fround;

// The components of the last quaternion read by `readQ` and vector read by `readV`: in
// typed arrays, so that reading allocates nothing (a double in a module-level `let` is boxed
// on every store). Callers copy them to locals before reading the next.
export const Q = new Float64Array(4);
export const V = new Float64Array(3);

// (Read through `var`s, as RS above.)
var QA = Q;
var VA = V;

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
  QA[0] = x;
  QA[1] = y;
  QA[2] = z;
  QA[3] = w;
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
 * `setQ` of the kernel's results `RS[0..4]`: read here, not passed (doubles passed to a call V8
 * does not inline are boxed, an allocation each).
 */
function setK(func, out) {
  // A Quat (the common case) is neither an array nor a typed array: `instanceof` is a map
  // check for V8, where `typedArrayTag` is a call it does not inline.
  if (!(out instanceof Quat) && (out === null || typeof out !== "object" || Array.isArray(out) || typedArrayTag(out) !== undefined)) {
    return setQ(func, out, RS[0], RS[1], RS[2], RS[3]);
  }
  const x = RS[0];
  const y = RS[1];
  const z = RS[2];
  const w = RS[3];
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

/**
 * The operands of the value operation in progress, as the core takes them: `this` in P[0..4],
 * the other quaternion (or a vector) in P[4..8], a parameter in P[8]. A Float32Array, so a
 * store rounds exactly as the wasm boundary rounds an `f32` argument, and the kernels (which
 * take f32 operands) and their wasm twins get the same numbers. A `var`: see RS above.
 */
var P = new Float32Array(9);

/** Reads `self` (checked: an object with numbers x y z w) into P[0..4]. */
function read1(F, self) {
  if (self === null || typeof self !== "object") notQuat(F, "this", self);
  const x = self.x;
  const y = self.y;
  const z = self.z;
  const w = self.w;
  if (typeof x !== "number" || typeof y !== "number" || typeof z !== "number" || typeof w !== "number") notQuat(F, "this", self);
  P[0] = x;
  P[1] = y;
  P[2] = z;
  P[3] = w;
}

/** Reads `self` into P[0..4] and `r` (named `name`) into P[4..8], every field before any store. */
function read2(F, self, r, name) {
  if (self === null || typeof self !== "object") notQuat(F, "this", self);
  const ax = self.x;
  const ay = self.y;
  const az = self.z;
  const aw = self.w;
  if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", self);
  if (r === null || typeof r !== "object") notQuat(F, name, r);
  const bx = r.x;
  const by = r.y;
  const bz = r.z;
  const bw = r.w;
  if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, name, r);
  P[0] = ax;
  P[1] = ay;
  P[2] = az;
  P[3] = aw;
  P[4] = bx;
  P[5] = by;
  P[6] = bz;
  P[7] = bw;
}

/** The wasm twin `raw.quat_interp(kind)` of P[0..9]. */
function interpTwin(F, kind) {
  twin(F, (O(), raw.quat_interp(kind, P[0], P[1], P[2], P[3], P[4], P[5], P[6], P[7], P[8])), 4);
}

/** The wasm twin `f` of P[0..4] (a one-quaternion raw export), `n` results. */
function unaryTwin(F, f, n) {
  twin(F, (O(), f(P[0], P[1], P[2], P[3])), n);
}

/** A new Quat of `K[0..4]`, or `K[0..4]` written into `out`. */
function giveK(F, out) {
  return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
}

/** `K[0..3]` as a new Float32Array(3), or written into `out`. */
function give3(F, out) {
  if (out === undefined) {
    const v = new F32(3);
    v[0] = RS[0];
    v[1] = RS[1];
    v[2] = RS[2];
    return v;
  }
  return result(F, out, RS, 3);
}

/**
 * After a kernel declined (see kernels.js): the wasm twin's `status`, and its first `n`
 * results copied into `K`, or its error thrown. (`O()` first: before init it throws the
 * clear error, and the twin is called only after it.)
 */
export function twin(F, status, n) {
  if (status !== 0) throw fail(F);
  const o = O();
  for (let i = 0; i < n; i++) RS[i] = o[i];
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
    VA[0] = a;
    VA[1] = b;
    VA[2] = c;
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
    const a = fr(x);
    const b = fr(y);
    const c = fr(z);
    const d = fr(w);
    // Finite, as one sum (x - x is 0 for a finite x, NaN otherwise): small bytecode, so that V8
    // inlines the constructor into the methods that return a new Quat (a call it does not
    // inline boxes every double argument).
    if (a - a + (b - b) + (c - c) + (d - d) !== 0) badComponents("new Quat", x, y, z, w);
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
    const x = VA[0];
    const y = VA[1];
    const z = VA[2];
    // In wasm: a JS port of the core's sin and cos measured no faster here (docs/design.md).
    twin(F, (O(), raw.quat_from_axis_angle(x, y, z, angle)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
  }

  /** The rotation of positional Euler angles `a, b, c` (radians) in `order` (default `"XYZ"`). */
  static fromEuler(a, b, c, ord = "XYZ", out = undefined) {
    const k = order("Quat.fromEuler", ord);
    if (typeof a !== "number" || typeof b !== "number" || typeof c !== "number") {
      num("Quat.fromEuler", "a", a);
      num("Quat.fromEuler", "b", b);
      num("Quat.fromEuler", "c", c);
    }
    // In wasm: the JS port of the core's trigonometry was slower here (docs/design.md).
    twin("Quat.fromEuler", (O(), raw.quat_from_euler(a, b, c, k)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK("Quat.fromEuler", out);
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
      return [QA[0], QA[1], QA[2], QA[3]];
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
      return [QA[0], QA[1], QA[2], QA[3]];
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
    if (!f32s(QA[0], QA[1], QA[2], QA[3])) badComponents("Quat.copy", QA[0], QA[1], QA[2], QA[3]);
    return setQ("Quat.copy", this, fround(QA[0]), fround(QA[1]), fround(QA[2]), fround(QA[3]));
  }

  /** A copy. */
  clone() {
    readQ("Quat.clone", "this", this);
    if (!f32s(QA[0], QA[1], QA[2], QA[3])) badComponents("Quat.clone", QA[0], QA[1], QA[2], QA[3]);
    return new Quat(QA[0], QA[1], QA[2], QA[3]);
  }

  /**
   * The rotation `this * r` (first `r`, then `this`), computed in f64 and renormalized, so
   * chains of products do not drift (10^6 of them keep `| |q| - 1 |` below 1e-7).
   */
  mul(r, out) {
    const F = "Quat.mul";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (r === null || typeof r !== "object") notQuat(F, "r", r);
    const bx = r.x;
    const by = r.y;
    const bz = r.z;
    const bw = r.w;
    if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, "r", r);
    if (!quatMul(fr(ax), fr(ay), fr(az), fr(aw), fr(bx), fr(by), fr(bz), fr(bw))) twin(F, (O(), raw.quat_pair(MUL, ax, ay, az, aw, bx, by, bz, bw, 0)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
  }

  /** The exact Hamilton product `this * r` of any two quaternions (not renormalized). */
  hamilton(r, out = undefined) {
    const F = "Quat.hamilton";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (r === null || typeof r !== "object") notQuat(F, "r", r);
    const bx = r.x;
    const by = r.y;
    const bz = r.z;
    const bw = r.w;
    if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, "r", r);
    if (!quatHamilton(fr(ax), fr(ay), fr(az), fr(aw), fr(bx), fr(by), fr(bz), fr(bw))) twin(F, (O(), raw.quat_pair(HAMILTON, ax, ay, az, aw, bx, by, bz, bw, 0)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
  }

  /** The conjugate `[-x, -y, -z, w]`: the inverse rotation of a unit quaternion. */
  conjugate(out = undefined) {
    const F = "Quat.conjugate";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (!quatConjugate(fr(ax), fr(ay), fr(az), fr(aw))) twin(F, (O(), raw.quat_conjugate(ax, ay, az, aw)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
  }

  /** The inverse `conjugate / |q|^2`. */
  inverse(out = undefined) {
    const F = "Quat.inverse";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (!quatInverse(fr(ax), fr(ay), fr(az), fr(aw))) twin(F, (O(), raw.quat_inverse(ax, ay, az, aw)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
  }

  /** `this / |this|` (in f64). */
  normalize(out = undefined) {
    const F = "Quat.normalize";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (!quatNormalize(fr(ax), fr(ay), fr(az), fr(aw))) twin(F, (O(), raw.quat_normalize(ax, ay, az, aw)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
  }

  /** The quaternion logarithm. */
  log(out = undefined) {
    read1("Quat.log", this);
    unaryTwin("Quat.log", raw.quat_log, 4);
    return giveK("Quat.log", out);
  }

  /** The quaternion exponential. */
  exp(out = undefined) {
    read1("Quat.exp", this);
    unaryTwin("Quat.exp", raw.quat_exp, 4);
    return giveK("Quat.exp", out);
  }

  /** The length `|q|`, in f64 (finite for every finite quaternion). */
  length() {
    const F = "Quat.length";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (!quatLength(fr(ax), fr(ay), fr(az), fr(aw))) twin(F, (O(), raw.quat_length(ax, ay, az, aw)), 1);
    return RS[0];
  }

  /** The 4D dot product with `r`, in f64. */
  dot(r) {
    const F = "Quat.dot";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (r === null || typeof r !== "object") notQuat(F, "r", r);
    const bx = r.x;
    const by = r.y;
    const bz = r.z;
    const bw = r.w;
    if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, "r", r);
    if (!quatDot(fr(ax), fr(ay), fr(az), fr(aw), fr(bx), fr(by), fr(bz), fr(bw))) twin(F, (O(), raw.quat_pair(DOT, ax, ay, az, aw, bx, by, bz, bw, 0)), 1);
    return RS[0];
  }

  /** Whether every component is within `epsilon` (default 1e-6, finite and >= 0) of `r`'s. */
  equals(r, epsilon = 1e-6) {
    const F = "Quat.equals";
    if (finite(F, "epsilon", epsilon) < 0) throw new RangeError(`${F}: \`epsilon\` must be >= 0, got ${epsilon}`);
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (r === null || typeof r !== "object") notQuat(F, "r", r);
    const bx = r.x;
    const by = r.y;
    const bz = r.z;
    const bw = r.w;
    if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, "r", r);
    quatEquals(fr(ax), fr(ay), fr(az), fr(aw), fr(bx), fr(by), fr(bz), fr(bw), fr(epsilon));
    return RS[0] === 1;
  }

  /** The angle in radians, in `[0, pi]`, of the rotation from `this` to `b`; exact for tiny angles. */
  angleTo(b) {
    const F = "Quat.angleTo";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (b === null || typeof b !== "object") notQuat(F, "b", b);
    const bx = b.x;
    const by = b.y;
    const bz = b.z;
    const bw = b.w;
    if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, "b", b);
    if (!quatAngleTo(fr(ax), fr(ay), fr(az), fr(aw), fr(bx), fr(by), fr(bz), fr(bw))) twin(F, (O(), raw.quat_pair(ANGLE, ax, ay, az, aw, bx, by, bz, bw, 0)), 1);
    return RS[0];
  }

  /** Rotates the vector (`x, y, z` or `[x, y, z]`): `q v q^-1`, as a new Float32Array(3) or into `out`. */
  rotateVec3(a, b, c, d) {
    const F = "Quat.rotateVec3";
    let x = a;
    let y = b;
    let z = c;
    let out = d;
    // Three numbers, the common case, are taken as they are; anything else goes through readV.
    if (typeof a !== "number" || typeof b !== "number" || typeof c !== "number") {
      out = readV(F, "v", a, b, c) === 3 ? d : b;
      x = VA[0];
      y = VA[1];
      z = VA[2];
    }
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (!quatRotateVec3(fr(ax), fr(ay), fr(az), fr(aw), fr(x), fr(y), fr(z))) {
      twin(F, (O(), raw.quat_rotate_vec3(ax, ay, az, aw, x, y, z)), 3);
    }
    return give3(F, out);
  }

  /** The positional Euler angles `[a, b, c]` in `order` (default `"XYZ"`), as a Float32Array(3) or into `out`. */
  toEuler(ord = "XYZ", out = undefined) {
    const k = order("Quat.toEuler", ord);
    const F = "Quat.toEuler";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    // In wasm: the JS port of the core's atan2 and branches was slower here (docs/design.md).
    twin(F, (O(), raw.quat_to_euler(ax, ay, az, aw, k)), 3);
    return give3(F, out);
  }

  /** Whether this rotation is at gimbal lock in `order` (middle angle within 1e-3 rad of singular). */
  isGimbalLocked(ord = "XYZ") {
    const F = "Quat.isGimbalLocked";
    const k = order(F, ord);
    readQ(F, "this", this);
    O();
    const r = raw.quat_is_gimbal_locked(QA[0], QA[1], QA[2], QA[3], k);
    if (r > 1) throw fail(F);
    return r === 1;
  }

  /** The distance in radians of the middle Euler angle from gimbal lock in `order`. */
  gimbalLockDistance(ord = "XYZ") {
    const F = "Quat.gimbalLockDistance";
    const k = order(F, ord);
    readQ(F, "this", this);
    const o = O();
    if (raw.quat_gimbal_lock_distance(QA[0], QA[1], QA[2], QA[3], k) !== 0) throw fail(F);
    return o[0];
  }

  /** The rotation matrix, column-major, as a new Float32Array(9) or into `out`. */
  toMat3(out = undefined) {
    const F = "Quat.toMat3";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (!quatToMat3(fr(ax), fr(ay), fr(az), fr(aw))) twin(F, (O(), raw.quat_to_mat3(ax, ay, az, aw)), 9);
    return result(F, out, K, 9);
  }

  /** The rotation matrix as a column-major 4x4 (no translation), a new Float32Array(16) or into `out`. */
  toMat4(out = undefined) {
    const F = "Quat.toMat4";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (!quatToMat4(fr(ax), fr(ay), fr(az), fr(aw))) twin(F, (O(), raw.quat_to_mat4(ax, ay, az, aw)), 16);
    return result(F, out, K, 16);
  }

  /** The axis (unit Float32Array(3)) and angle (radians, in `[0, pi]`). */
  toAxisAngle() {
    const F = "Quat.toAxisAngle";
    readQ(F, "this", this);
    const o = O();
    if (raw.quat_to_axis_angle(QA[0], QA[1], QA[2], QA[3]) !== 0) throw fail(F);
    return { axis: new F32([o[0], o[1], o[2]]), angle: o[3] };
  }

  /** Spherical linear interpolation to `b` along the shorter arc; within 1e-6 rad of exact. */
  slerp(b, t, out = undefined) {
    const F = "Quat.slerp";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (b === null || typeof b !== "object") notQuat(F, "b", b);
    const bx = b.x;
    const by = b.y;
    const bz = b.z;
    const bw = b.w;
    if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, "b", b);
    if (typeof t !== "number") num(F, "t", t);
    // In wasm: the core's f32 series is SIMD there; its JS port took twice as long (docs/design.md).
    twin(F, (O(), raw.quat_interp(SLERP, ax, ay, az, aw, bx, by, bz, bw, t)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
  }

  /** Slerp along the longer arc. */
  slerpLong(b, t, out = undefined) {
    read2("Quat.slerpLong", this, b, "b");
    if (typeof t !== "number") num("Quat.slerpLong", "t", t);
    P[8] = t;
    interpTwin("Quat.slerpLong", SLERP_LONG);
    return giveK("Quat.slerpLong", out);
  }

  /** Normalized linear interpolation along the shorter arc. */
  nlerp(b, t, out = undefined) {
    const F = "Quat.nlerp";
    if (this === null || typeof this !== "object") notQuat(F, "this", this);
    const ax = this.x;
    const ay = this.y;
    const az = this.z;
    const aw = this.w;
    if (typeof ax !== "number" || typeof ay !== "number" || typeof az !== "number" || typeof aw !== "number") notQuat(F, "this", this);
    if (b === null || typeof b !== "object") notQuat(F, "b", b);
    const bx = b.x;
    const by = b.y;
    const bz = b.z;
    const bw = b.w;
    if (typeof bx !== "number" || typeof by !== "number" || typeof bz !== "number" || typeof bw !== "number") notQuat(F, "b", b);
    if (typeof t !== "number") num(F, "t", t);
    if (!quatNlerp(fr(ax), fr(ay), fr(az), fr(aw), fr(bx), fr(by), fr(bz), fr(bw), fr(t))) twin(F, (O(), raw.quat_interp(NLERP, ax, ay, az, aw, bx, by, bz, bw, t)), 4);
    return out === undefined ? new Quat(RS[0], RS[1], RS[2], RS[3]) : setK(F, out);
  }


  /** This rotation to the power `t`: the same axis, `t` times the angle. */
  pow(t, out = undefined) {
    const F = "Quat.pow";
    num(F, "t", t);
    readQ(F, "this", this);
    const o = O();
    if (raw.quat_pow(QA[0], QA[1], QA[2], QA[3], t) !== 0) throw fail(F);
    return give(F, out, o);
  }

  /** Splits this rotation into `swing * twist`, `twist` about `axis` (`[x, y, z]` or `x, y, z`). */
  swingTwist(a, b, c) {
    const F = "Quat.swingTwist";
    readV(F, "axis", a, b, c);
    const x = VA[0];
    const y = VA[1];
    const z = VA[2];
    readQ(F, "this", this);
    const o = O();
    if (raw.quat_swing_twist(QA[0], QA[1], QA[2], QA[3], x, y, z) !== 0) throw fail(F);
    return { swing: new Quat(o[0], o[1], o[2], o[3]), twist: new Quat(o[4], o[5], o[6], o[7]) };
  }

  /** `[x, y, z, w]` as a new Float32Array(4), or into `out` from `offset`. */
  toArray(out = undefined, offset = 0) {
    const F = "Quat.toArray";
    readQ(F, "this", this);
    const v = [QA[0], QA[1], QA[2], QA[3]];
    if (out === undefined) return new F32(v);
    const at = num(F, "offset", offset);
    if (!Number.isInteger(at) || at < 0) throw new RangeError(`${F}: \`offset\` must be a non-negative integer, got ${at}`);
    return writeInto(F, "out", out, v, at);
  }

  /** `[x, y, z, w]`, for `JSON.stringify`. */
  toJSON() {
    readQ("Quat.toJSON", "this", this);
    return [QA[0], QA[1], QA[2], QA[3]];
  }

  /** `"Quat(x, y, z, w)"` with the shortest decimals that read back as the same f32. */
  toString() {
    readQ("Quat.toString", "this", this);
    return `Quat(${f32String(QA[0])}, ${f32String(QA[1])}, ${f32String(QA[2])}, ${f32String(QA[3])})`;
  }
}

// What `raw.quat_interp` computes (see crates/nodrift-wasm/src/quat.rs).
const SLERP = 0;
const SLERP_LONG = 1;
const NLERP = 2;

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
