// `Trs`: translation, rotation and scale kept apart (the seed's `Pose`), a plain JS value.
// The small operations run in JS (kernels.js: the core's formulas, the core's bits); matrix
// decomposition, and every error, come from the core through one wasm call.
import * as raw from "./nodrift_bg.js";
import { F32, finite, finite32, numbersInto, object, result, typeError, writable, writeInto } from "./args.js";
import { A, K, trsInverse, trsMul, trsToMat4, trsTransform } from "./kernels.js";
import { f32String, putMatrix, Q, Quat, readQ, readV, setQ, twin, V } from "./quat.js";
import { clip, fail, O } from "./wasm.js";

// The shared arrays under module-local `var` names (why: see kernels.js, OP and RS).
var OP = A;
var RS = K;
var QA = Q;
var VA = V;

// The numbers of the last one or two transforms read by `readT`: `this` at 0, `other` at 10,
// each as translation, rotation, scale. Read into this buffer, so that reading allocates
// nothing; `S` stages one field. Callers copy what they need before reading the next value
// (a getter may call back into nodrift, which reads transforms too).
const T = new Float64Array(20);
const S = new Float64Array(3);

// The names of the fields in messages, made once (a template per call allocates).
const FIELDS = {
  this: ["this.translation", "this.rotation", "this.scale"],
  other: ["other.translation", "other.rotation", "other.scale"],
};

/** Reads a transform-like `{translation, rotation, scale}` (named `name`) into `T[at .. at + 10]`. */
function readT(func, name, v, at = 0) {
  object(func, name, v, "a Trs (an object with translation, rotation and scale)");
  const f = FIELDS[name];
  const t = v.translation;
  const r = v.rotation;
  const s = v.scale;
  numbersInto(func, f[0], t, 3, S, 0);
  const t0 = S[0];
  const t1 = S[1];
  const t2 = S[2];
  readQ(func, f[1], r);
  const rx = QA[0];
  const ry = QA[1];
  const rz = QA[2];
  const rw = QA[3];
  numbersInto(func, f[2], s, 3, S, 0);
  // Written last, after every read of the user's objects.
  T[at + 7] = S[0];
  T[at + 8] = S[1];
  T[at + 9] = S[2];
  T[at] = t0;
  T[at + 1] = t1;
  T[at + 2] = t2;
  T[at + 3] = rx;
  T[at + 4] = ry;
  T[at + 5] = rz;
  T[at + 6] = rw;
}

/** Reads `self` into T[0..10] and `other` into T[10..20], then stages both in `A` for a kernel. */
function readPair(F, self, other) {
  readT(F, "this", self, 0);
  const a0 = T[0];
  const a1 = T[1];
  const a2 = T[2];
  const a3 = T[3];
  const a4 = T[4];
  const a5 = T[5];
  const a6 = T[6];
  const a7 = T[7];
  const a8 = T[8];
  const a9 = T[9];
  readT(F, "other", other, 10);
  T[0] = a0;
  T[1] = a1;
  T[2] = a2;
  T[3] = a3;
  T[4] = a4;
  T[5] = a5;
  T[6] = a6;
  T[7] = a7;
  T[8] = a8;
  T[9] = a9;
  for (let i = 0; i < 20; i++) OP[i] = T[i];
}

/** Stages T[0..10] in `A` for a kernel. */
function stage1() {
  for (let i = 0; i < 10; i++) OP[i] = T[i];
}

/** The ten numbers `RS[0..10]` as `out` (a new Trs when undefined). */
function give(func, out) {
  if (out === undefined) return make();
  const t0 = RS[0];
  const t1 = RS[1];
  const t2 = RS[2];
  const rx = RS[3];
  const ry = RS[4];
  const rz = RS[5];
  const rw = RS[6];
  const s0 = RS[7];
  const s1 = RS[8];
  const s2 = RS[9];
  object(func, "out", out, "a Trs to write the result into");
  const t = out.translation;
  const s = out.scale;
  const r = out.rotation;
  writable(func, "out.translation", t, 3);
  writable(func, "out.scale", s, 3);
  object(func, "out.rotation", r, "a Quat to write into");
  try {
    t[0] = t0;
    t[1] = t1;
    t[2] = t2;
    s[0] = s0;
    s[1] = s1;
    s[2] = s2;
  } catch (e) {
    throw new TypeError(`${func}: could not write the result into \`out\`: ${clip(e?.message ?? e)}`);
  }
  setQ(func, r, rx, ry, rz, rw);
  return out;
}

/** A new Trs of `RS[0..10]` (f32 values already: nothing to check). */
function make() {
  const t = Object.create(Trs.prototype);
  const tr = new F32(3);
  tr[0] = RS[0];
  tr[1] = RS[1];
  tr[2] = RS[2];
  const sc = new F32(3);
  sc[0] = RS[7];
  sc[1] = RS[8];
  sc[2] = RS[9];
  t.translation = tr;
  t.rotation = new Quat(RS[3], RS[4], RS[5], RS[6]);
  t.scale = sc;
  return t;
}

function finite3(func, name, v) {
  for (let i = 0; i < 3; i++) finite32(func, `${name}[${i}]`, v[i]);
  return v;
}

/** Fills `self` from the parts, checked (`F` names the caller in errors). */
function build(self, F, translation, rotation, scale) {
  const t = vec3Of(F, "translation", translation);
  let q;
  if (rotation === undefined) {
    q = new Quat();
  } else {
    q = rotationOf(F, rotation);
  }
  const s = vec3Of(F, "scale", scale);
  store(F, self, "translation", t);
  store(F, self, "rotation", q);
  store(F, self, "scale", s);
  return self;
}

/** A new Float32Array(3) of the array-like `v`, each number finite as an f32 (no garbage made). */
function vec3Of(F, name, v) {
  numbersInto(F, name, v, 3, S, 0);
  const x = S[0];
  const y = S[1];
  const z = S[2];
  if (!(Number.isFinite(Math.fround(x)) && Number.isFinite(Math.fround(y)) && Number.isFinite(Math.fround(z)))) {
    finite32(F, `${name}[0]`, x);
    finite32(F, `${name}[1]`, y);
    finite32(F, `${name}[2]`, z);
  }
  const out = new F32(3);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** `self[key] = value`, or a TypeError naming the caller when `self` does not take it. */
function store(F, self, key, value) {
  try {
    self[key] = value;
  } catch (e) {
    throw new TypeError(`${F}: could not write \`this.${key}\`: ${clip(e?.message ?? e)}`);
  }
}

/** A new Quat of the rotation argument, each component finite as an f32. */
function rotationOf(F, rotation) {
  readQ(F, "rotation", rotation);
  const x = QA[0];
  const y = QA[1];
  const z = QA[2];
  const w = QA[3];
  if (!(Number.isFinite(Math.fround(x)) && Number.isFinite(Math.fround(y)) && Number.isFinite(Math.fround(z)) && Number.isFinite(Math.fround(w)))) {
    finite32(F, "rotation.x", x);
    finite32(F, "rotation.y", y);
    finite32(F, "rotation.z", z);
    finite32(F, "rotation.w", w);
  }
  return new Quat(x, y, z, w);
}

function notTrs(F, self) {
  throw typeError(F, "this", "a Trs (an object with translation, rotation and scale)", self);
}

/**
 * A transform kept as translation, rotation and scale (`M = T * R * S`, column-major,
 * `p' = M p`): the matrix is composed on demand, and `setRotation` never touches the scale,
 * so nothing drifts.
 *
 * A plain mutable value: `translation` and `scale` are Float32Array(3), `rotation` a `Quat`,
 * all own properties; copies work wherever a `Trs` is expected. No `free()`.
 */
export class Trs {
  /** A transform from its parts (default: the identity). */
  constructor(translation = [0, 0, 0], rotation = undefined, scale = [1, 1, 1]) {
    build(this, "new Trs", translation, rotation, scale);
  }

  /** The identity transform. */
  static identity() {
    return new Trs();
  }

  /** A transform from its parts: `translation` and `scale` arrays of 3, `rotation` a Quat. */
  static fromParts(translation, rotation, scale) {
    readQ("Trs.fromParts", "rotation", rotation);
    return build(Object.create(Trs.prototype), "Trs.fromParts", translation, rotation, scale);
  }

  /**
   * Decomposes an affine column-major 4x4 matrix (16 numbers) into translation, rotation and
   * scale; exact for negative and tiny scales. Throws (code `"SHEAR"`, `"SINGULAR"`,
   * `"PROJECTIVE"`) when the matrix is not a TRS.
   */
  static fromMat4(m) {
    return decomposeAs("Trs.fromMat4", m);
  }

  /** Sets the translation (`x, y, z` or `[x, y, z]`); returns `this`. */
  setTranslation(a, b, c) {
    const F = "Trs.setTranslation";
    if (this == null) notTrs(F, this);
    readV(F, "translation", a, b, c);
    writeInto(F, "this.translation", this.translation, finite3(F, "translation", [VA[0], VA[1], VA[2]]));
    return this;
  }

  /** Sets the rotation; the scale is not read or written (bit-exact forever). Returns `this`. */
  setRotation(q) {
    const F = "Trs.setRotation";
    if (this === null || typeof this !== "object") notTrs(F, this);
    store(F, this, "rotation", rotationOf(F, q));
    return this;
  }

  /** Sets the scale (`x, y, z` or `[x, y, z]`; negative components are reflections); returns `this`. */
  setScale(a, b, c) {
    const F = "Trs.setScale";
    if (this == null) notTrs(F, this);
    readV(F, "scale", a, b, c);
    writeInto(F, "this.scale", this.scale, finite3(F, "scale", [VA[0], VA[1], VA[2]]));
    return this;
  }

  /** Copies `other` into this; returns `this`. */
  copy(other) {
    const F = "Trs.copy";
    if (this === null || typeof this !== "object") notTrs(F, this);
    readT(F, "other", other);
    const v = Array.from(T.subarray(0, 10));
    return build(this, F, v.slice(0, 3), { x: v[3], y: v[4], z: v[5], w: v[6] }, v.slice(7, 10));
  }

  /** A copy (with its own arrays). */
  clone() {
    readT("Trs.clone", "this", this);
    const v = Array.from(T.subarray(0, 10));
    return build(Object.create(Trs.prototype), "Trs.clone", v.slice(0, 3), { x: v[3], y: v[4], z: v[5], w: v[6] }, v.slice(7, 10));
  }

  /** The column-major matrix `T * R * S`, a new Float32Array(16) or into `out`. */
  toMat4(out = undefined) {
    return matrixOf(this, "Trs.toMat4", TO_MAT4, out);
  }

  /** The inverse (world-to-local) matrix `S^-1 R^T T^-1`; throws (`"SINGULAR"`) for a zero scale. */
  inverseMatrix(out = undefined) {
    return matrixOf(this, "Trs.inverseMatrix", INVERSE_MATRIX, out);
  }

  /** The inverse as a Trs; throws (code `"SHEAR"`) when it is not one: see `tryInverse`, `inverseMatrix`. */
  inverse(out = undefined) {
    return inverse(this, "Trs.inverse", out);
  }

  /** The inverse as a Trs, or `null` when it has shear or the scale is zero. */
  tryInverse(out = undefined) {
    try {
      return inverse(this, "Trs.tryInverse", out);
    } catch (e) {
      if (e.code === "SHEAR" || e.code === "SINGULAR" || e.code === "ZERO_LENGTH" || e.code === "OUT_OF_RANGE") return null;
      throw e;
    }
  }

  /** The product `this * other` (`other` first) as a Trs; throws (code `"SHEAR"`) when it is not one. */
  mul(other, out = undefined) {
    return pair(this, "Trs.mul", MUL, other, 0, out);
  }

  /** `this * other` as a Trs, or `null` when the product has shear or is singular (Rust: `Trs::try_mul`). */
  tryMul(other, out = undefined) {
    try {
      return pair(this, "Trs.tryMul", MUL, other, 0, out);
    } catch (e) {
      if (e.code === "SHEAR" || e.code === "SINGULAR") return null;
      throw e;
    }
  }

  /** The exact product `this * other` as a column-major matrix, shear and all. */
  mulMatrix(other, out = undefined) {
    const F = "Trs.mulMatrix";
    readPair(F, this, other);
    const o = O();
    if (rawPair(MUL_MATRIX, 0) !== 0) throw fail(F);
    return result(F, out, o, 16);
  }

  /** Interpolates to `other`: translation and scale linearly, rotation by slerp. */
  lerp(other, t, out = undefined) {
    return pair(this, "Trs.lerp", LERP, other, finite32("Trs.lerp", "t", t), out);
  }

  /** `R (S p) + T` for the point (`x, y, z` or `[x, y, z]`), a new Float32Array(3) or into `out`. */
  transformPoint(a, b, c, d) {
    return transform(this, "Trs.transformPoint", 1, a, b, c, d);
  }

  /** `R (S v)` for the direction (`x, y, z` or `[x, y, z]`): translation does not move it. */
  transformVector(a, b, c, d) {
    return transform(this, "Trs.transformVector", 0, a, b, c, d);
  }

  /** Whether translation, rotation and scale are each within `epsilon` (default 1e-6) component-wise. */
  equals(other, epsilon = 1e-6) {
    const F = "Trs.equals";
    readPair(F, this, other);
    if (finite(F, "epsilon", epsilon) < 0) throw new RangeError(`${F}: \`epsilon\` must be >= 0, got ${epsilon}`);
    for (let i = 0; i < 10; i++) if (!(Math.abs(T[i] - T[10 + i]) <= epsilon)) return false;
    return true;
  }

  /** `{translation: [..], rotation: [..], scale: [..]}` of plain arrays, for `JSON.stringify`. */
  toJSON() {
    readT("Trs.toJSON", "this", this);
    return { translation: Array.from(T.subarray(0, 3)), rotation: Array.from(T.subarray(3, 7)), scale: Array.from(T.subarray(7, 10)) };
  }

  /** `"Trs(t: [x, y, z], r: [x, y, z, w], s: [x, y, z])"`. */
  toString() {
    readT("Trs.toString", "this", this);
    const list = (a, b) => Array.from(T.subarray(a, b), f32String).join(", ");
    return `Trs(t: [${list(0, 3)}], r: [${list(3, 7)}], s: [${list(7, 10)}])`;
  }
}

// What `raw.trs_single` and `raw.trs_pair` compute (see crates/nodrift-wasm/src/trs.rs).
const TO_MAT4 = 0;
const INVERSE_MATRIX = 1;
const INVERSE = 2;
const MUL = 0;
const MUL_MATRIX = 1;
const LERP = 2;

/** `raw.trs_single(op)` of the transform in `T[0..10]`. */
function rawSingle(op) {
  return raw.trs_single(op, T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7], T[8], T[9]);
}

/** `raw.trs_pair(op)` of the transforms in `T[0..10]` and `T[10..20]`. */
function rawPair(op, t) {
  return raw.trs_pair(
    op, T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7], T[8], T[9],
    T[10], T[11], T[12], T[13], T[14], T[15], T[16], T[17], T[18], T[19], t,
  );
}

/** `raw.trs_single(op)` of `self`: the result area (the operations with no JS kernel). */
function single(self, F, op) {
  readT(F, "this", self);
  const o = O();
  if (rawSingle(op) !== 0) throw fail(F);
  return o;
}

function inverse(self, F, out) {
  readT(F, "this", self);
  stage1();
  if (!trsInverse()) twin(F, (O(), rawSingle(INVERSE)), 10);
  return give(F, out);
}

function matrixOf(self, F, op, out) {
  if (op !== TO_MAT4) return result(F, out, single(self, F, op), 16);
  readT(F, "this", self);
  stage1();
  if (!trsToMat4()) twin(F, (O(), rawSingle(TO_MAT4)), 16);
  return result(F, out, K, 16);
}

function pair(self, F, op, other, t, out) {
  readPair(F, self, other);
  OP[20] = t;
  // (lerp is all in wasm: its slerp is, see Quat.slerp.)
  const ok = op === MUL && trsMul();
  if (!ok) twin(F, (O(), rawPair(op, t)), 10);
  return give(F, out);
}

function transform(self, F, point, a, b, c, d) {
  const used = readV(F, point ? "point" : "vector", a, b, c);
  const out = used === 3 ? d : b;
  const x = VA[0];
  const y = VA[1];
  const z = VA[2];
  readT(F, "this", self);
  stage1();
  OP[10] = x;
  OP[11] = y;
  OP[12] = z;
  if (!trsTransform(point)) {
    twin(F, (O(), raw.trs_transform(point, T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7], T[8], T[9], x, y, z)), 3);
  }
  if (out === undefined) {
    const v = new F32(3);
    v[0] = RS[0];
    v[1] = RS[1];
    v[2] = RS[2];
    return v;
  }
  return result(F, out, K, 3);
}

function decomposeAs(F, m) {
  putMatrix(F, "m", m, 16);
  twin(F, (O(), raw.trs_from_mat4()), 10);
  return give(F, undefined);
}

/** Decomposes an affine column-major matrix into a `Trs`; the same as `Trs.fromMat4`. */
export function decompose(m) {
  return decomposeAs("decompose", m);
}

/** The nearest TRS to any non-singular affine matrix (sheared or not) and the residual it leaves. */
export function decomposePolar(m) {
  const F = "decomposePolar";
  putMatrix(F, "m", m, 16);
  twin(F, (O(), raw.trs_decompose_polar()), 11);
  const residual = RS[10];
  return { trs: give(F, undefined), residual };
}

