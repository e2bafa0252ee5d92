// Batch functions: one call for many elements. The arrays are copied through the staging
// area in chunks (kept between calls: no allocation, no zero-fill, no growth of memory); the
// lengths of the whole arrays are checked first, by the core.
//
// Values are not checked by the kernels that cannot fail (that would cost as much as the math,
// and gl-matrix and three.js do not either): NaN in gives NaN out, and inputs outside what the
// operation means, such as non-unit quaternions with components near f32::MAX, matrices whose
// w is 0 for `transformPoints`, or numbers beyond the f32 range in a plain array, give
// infinities or NaN, the documented result. `slerpQuats`, `slerpQuatsEach`, `quatsToEuler` and
// `normalizeQuats` do check, and throw.
import * as raw from "./nodrift_bg.js";
import { F32, count, num, object, taBuffer, taByteOffset, taLength, taSet, typeError, typedArrayTag } from "./args.js";
import { CHECKS_VALUES, CHUNK, O, STRIDES, fail, order, slot } from "./wasm.js";
import { bufferHandle, bufferView } from "./resources.js";

// The kernels, in the order of `KERNELS` in crates/nodrift-wasm/src/batch.rs.
const COMPOSE_TRS = 0;
const MUL_QUATS = 1;
const HAMILTON_QUATS = 2;
const MUL_MAT4S = 3;
const SLERP_QUATS = 4;
const SLERP_QUATS_EACH = 5;
const TRANSFORM_POINTS = 6;
const ROTATE_VEC3S = 7;
const FROM_EULER = 8;
const TO_EULER = 9;
const NORMALIZE_QUATS = 10;

/** The largest array a batch argument may be, in floats (what wasm32 can address). */
const MAX_FLOATS = 2 ** 30;

/** Our own view of a typed array's memory, or a TypeError naming it when it is detached. */
function viewOf(F, name, a, C, len) {
  // A detached array has length 0: it is then an empty array, like any other of length 0.
  if (len === 0) return new C(0);
  try {
    return new C(taBuffer.call(a), taByteOffset.call(a), len);
  } catch {
    throw typeError(F, name, "a Float32Array that is not detached (its buffer was transferred, or it is a view of wasm memory from before memory grew: read the view again)", a);
  }
}

/** A batch input: its length now, and how to get a Float32Array of it that no user code can change. */
function input(F, name, a) {
  if (bufferHandle(a, F, name) !== 0) {
    // Its view is made last, when no more user code can run (memory may grow before then).
    const len = bufferView(a).length;
    return { len, typed: true, get: () => bufferView(a) };
  }
  const tag = typedArrayTag(a);
  if (tag !== undefined) {
    const C = tag === "Float32Array" ? F32 : TYPED[tag];
    if (C === undefined) throw typeError(F, name, "a Float32Array or an array of numbers", a);
    const len = taLength.call(a);
    // The view is made when it is needed, after every array-like has been read (which may run
    // user code that detaches this one): then a changed length is an error naming it.
    const typed = () => {
      if (taLength.call(a) !== len) throw typeError(F, name, `an array of length ${len} (it changed while the inputs were read)`, a);
      const view = viewOf(F, name, a, C, len);
      // Other number arrays (Float64Array, ...) are converted to f32: copied, no user code.
      return C === F32 ? view : new F32(view);
    };
    return { len, typed: true, get: typed };
  }
  object(F, name, a, "a Float32Array or an array of numbers");
  const len = a.length;
  if (typeof len !== "number") throw typeError(F, name, "a Float32Array or an array of numbers", a);
  count(F, `${name}.length`, len, MAX_FLOATS);
  return {
    len,
    get: () => {
      let f;
      try {
        f = new F32(len);
      } catch {
        throw Object.assign(new RangeError(`${F}: out of memory: could not copy \`${name}\` (${len} numbers)`), { code: "OUT_OF_MEMORY" });
      }
      for (let i = 0; i < len; i++) {
        const x = a[i];
        if (typeof x !== "number") throw typeError(F, `${name}[${i}]`, "a number", x);
        f[i] = x;
      }
      return f;
    },
  };
}

const TYPED = {
  Float64Array, Int8Array, Uint8Array, Uint8ClampedArray, Int16Array, Uint16Array, Int32Array, Uint32Array,
};
if (typeof Float16Array === "function") TYPED.Float16Array = Float16Array;

/** The Float32Array `out`, as our own view of its memory. */
function output(F, out) {
  if (bufferHandle(out, F, "out") !== 0) return bufferView(out);
  if (typedArrayTag(out) !== "Float32Array") throw typeError(F, "out", "a Float32Array or an F32Buffer", out);
  return viewOf(F, "out", out, F32, taLength.call(out));
}

/**
 * Runs kernel `k` over whole arrays: `ins` (batch inputs), into `outArg`.
 *
 * Lengths are checked before anything is copied (the core's rules and messages); then every
 * user-supplied value is read (array-likes are copied, which may run user code), and only
 * then does the copying through the staging area start, during which no user code runs. On a
 * length error `out` is untouched; for a kernel that rejects values (a zero quaternion in
 * `slerpQuats`, ...) the values of all chunks are checked by the core first (no computing), so
 * `out` is untouched then too.
 */
function run(F, k, outArg, names, args, t = 0, ord = 0) {
  const outLen = output(F, outArg).length;
  const ins = args.map((a, i) => input(F, names[i], a));
  const lens = [...ins.map((x) => x.len), outLen, 0, 0, 0];
  O();
  if (raw.batch_count(k, lens[0], lens[1], lens[2], lens[3]) !== 0) throw fail(F);
  const n = O()[0];
  // Every array an F32Buffer, none of them `out`: the kernel runs on their memory, no copies.
  const hOut = bufferHandle(outArg, F, "out");
  const hIns = args.map((a, i) => bufferHandle(a, F, names[i]));
  if (hOut !== 0 && hIns.every((h) => h !== 0 && h !== hOut)) {
    // A value error must leave `out` as it was: check the values first, then compute.
    if (CHECKS_VALUES[k] && raw.batch_check_direct(k, t, hIns[0] ?? 0, hIns[1] ?? 0, hIns[2] ?? 0) !== 0) throw fail(F);
    if (raw.batch_run_direct(k, t, ord, hOut, hIns[0] ?? 0, hIns[1] ?? 0, hIns[2] ?? 0) !== 0) throw fail(F);
    return outArg;
  }

  const strides = STRIDES[k];
  const outStride = strides[strides.length - 1];
  // Array-likes first (their getters are user code), typed arrays after (no user code runs).
  const got = ins.map((x) => (x.typed ? null : x.get()));
  let srcs = ins.map((x, i) => (x.typed ? x.get() : got[i]));
  // Reading array-likes may have run user code that detached or shrank `out`: look again.
  const again = output(F, outArg);
  if (again.length !== outLen) {
    throw typeError(F, "out", `a Float32Array of length ${outLen} (it was detached or resized while the inputs were read)`, outArg);
  }
  // An input that overlaps `out` other than element for element is read before `out` is written.
  const outBuf = taBuffer.call(again);
  const o0 = taByteOffset.call(again);
  srcs = srcs.map((s, j) => {
    if (taBuffer.call(s) !== outBuf) return s;
    const s0 = taByteOffset.call(s);
    const overlaps = s0 < o0 + 4 * outLen && o0 < s0 + 4 * s.length;
    return overlaps && !(s0 === o0 && strides[j] === outStride) ? new F32(s) : s;
  });
  if (n === 0) return outArg;
  if (CHECKS_VALUES[k] && n > CHUNK) chunks(F, k, n, srcs, strides, null, 0, t, ord);
  chunks(F, k, n, srcs, strides, again, outStride, t, ord);
  return outArg;
}

/** Streams the batch through the staging area; with `outV` null only checks the values. */
function chunks(F, k, n, srcs, strides, outV, outStride, t, ord) {
  for (let i = 0; i < n; i += CHUNK) {
    const m = Math.min(CHUNK, n - i);
    for (let j = 0; j < srcs.length; j++) {
      const s = srcs[j];
      const w = strides[j];
      const len = w === 0 ? 16 : w * m;
      const from = w === 0 ? 0 : w * i;
      taSet.call(slot(j, len), new F32(taBuffer.call(s), taByteOffset.call(s) + 4 * from, len));
    }
    if (outV === null) {
      if (raw.batch_check(k, m, t) !== 0) throw fail(F);
      continue;
    }
    if (raw.batch_run(k, m, t, ord) !== 0) throw fail(F);
    taSet.call(outV, slot(3, outStride * m), outStride * i);
  }
}

/**
 * Composes `n` transforms into column-major 4x4 matrices: `out[i] = T(translations[i]) *
 * R(rotations[i]) * S(scales[i])`. `n = rotations.length / 4`.
 *
 * Values are not checked: NaN in gives NaN out, and values whose results overflow f32 give
 * infinities or NaN (see the top of this file).
 */
export function composeTrs(out, translations, rotations, scales) {
  return run("composeTrs", COMPOSE_TRS, out, ["translations", "rotations", "scales"], [translations, rotations, scales]);
}

/**
 * The drift-free products of `n` pairs of rotations: `out[i] = a[i] * b[i]`, renormalized.
 *
 * Values are not checked: NaN in gives NaN out, and values whose results overflow f32 give
 * infinities or NaN (see the top of this file).
 */
export function mulQuats(out, a, b) {
  return run("mulQuats", MUL_QUATS, out, ["a", "b"], [a, b]);
}

/**
 * The exact Hamilton products of `n` pairs of quaternions (not renormalized).
 *
 * Values are not checked: NaN in gives NaN out, and values whose results overflow f32 give
 * infinities or NaN (see the top of this file).
 */
export function hamiltonQuats(out, a, b) {
  return run("hamiltonQuats", HAMILTON_QUATS, out, ["a", "b"], [a, b]);
}

/**
 * Multiplies `n` pairs of column-major 4x4 matrices: `out[i] = a[i] * b[i]`.
 *
 * Values are not checked: NaN in gives NaN out, and values whose results overflow f32 give
 * infinities or NaN (see the top of this file).
 */
export function mulMat4s(out, a, b) {
  return run("mulMat4s", MUL_MAT4S, out, ["a", "b"], [a, b]);
}

/** Slerps `n` pairs at one parameter along the shorter arc, within 1e-6 rad of exact. */
export function slerpQuats(out, a, b, t) {
  return run("slerpQuats", SLERP_QUATS, out, ["a", "b"], [a, b], num("slerpQuats", "t", t));
}

/** Slerps `n` pairs, each at its own parameter `t[i]`. */
export function slerpQuatsEach(out, a, b, t) {
  return run("slerpQuatsEach", SLERP_QUATS_EACH, out, ["a", "b", "t"], [a, b, t]);
}

/**
 * Transforms `n` points by one column-major 4x4 `matrix` (divided by w when projective).
 *
 * Values are not checked: NaN in gives NaN out, and values whose results overflow f32 give
 * infinities or NaN (see the top of this file).
 */
export function transformPoints(out, matrix, points) {
  return run("transformPoints", TRANSFORM_POINTS, out, ["matrix", "points"], [matrix, points]);
}

/**
 * Rotates `n` vectors, each by its own quaternion.
 *
 * Values are not checked: NaN in gives NaN out, and values whose results overflow f32 give
 * infinities or NaN (see the top of this file).
 */
export function rotateVec3s(out, rotations, vectors) {
  return run("rotateVec3s", ROTATE_VEC3S, out, ["rotations", "vectors"], [rotations, vectors]);
}

/**
 * Converts `n` triples of positional Euler angles in `order` into quaternions. Computed in f32
 * SIMD lanes: within 2.5e-7 per component of `Quat.fromEuler` (which works in f64), about
 * 5e-7 rad.
 *
 * Values are not checked: NaN in gives NaN out, and values whose results overflow f32 give
 * infinities or NaN (see the top of this file).
 */
export function eulerToQuats(out, angles, ord = "XYZ") {
  return run("eulerToQuats", FROM_EULER, out, ["angles"], [angles], 0, order("eulerToQuats", ord));
}

/**
 * Converts `n` quaternions into positional Euler angles of `order`, by the method of
 * `Quat.toEuler` in f32 SIMD lanes: the rotation of the angles is within 1e-6 rad of the
 * quaternion's, also near gimbal lock, where the first and third angles may split their sum
 * differently from `Quat.toEuler` (the same rotation).
 */
export function quatsToEuler(out, quats, ord = "XYZ") {
  return run("quatsToEuler", TO_EULER, out, ["quats"], [quats], 0, order("quatsToEuler", ord));
}

/** Normalizes `n` quaternions (in f64). */
export function normalizeQuats(out, quats) {
  return run("normalizeQuats", NORMALIZE_QUATS, out, ["quats"], [quats]);
}
