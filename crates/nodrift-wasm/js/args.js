// Reading arguments: every value a user passes is read once, checked, and held in locals
// before anything touches wasm memory, so a getter or `valueOf` that throws, frees or
// re-enters cannot leave anything half done. Numbers must be numbers: strings, BigInts and
// objects with `valueOf` are refused (a TypeError naming the argument), never converted.
import { clip, describe } from "./wasm.js";

const TA = Object.getPrototypeOf(Float32Array.prototype);
const getter = (key) => Object.getOwnPropertyDescriptor(TA, key).get;
/** Intrinsics of typed arrays: they read the internal slots, not properties a user can replace. */
export const taLength = getter("length");
export const taBuffer = getter("buffer");
export const taByteOffset = getter("byteOffset");
const taTag = getter(Symbol.toStringTag);
export const taSet = TA.set;
export const F32 = Float32Array;
const CTORS = {
  Float32Array, Float64Array, Int8Array, Uint8Array, Uint8ClampedArray, Int16Array, Uint16Array, Int32Array, Uint32Array,
};
if (typeof Float16Array === "function") CTORS.Float16Array = Float16Array;

/** The element type of a typed array (`"Float32Array"`, ...), or undefined for anything else. */
export function typedArrayTag(v) {
  return taTag.call(v);
}

export function typeError(func, name, what, v) {
  return new TypeError(`${func}: \`${name}\` must be ${what}, got ${describe(v)}`);
}

/** `v` when it is a number (NaN and infinities included: the core names those). */
export function num(func, name, v) {
  if (typeof v !== "number") throw typeError(func, name, "a number", v);
  return v;
}

/** `v` when it is a finite number. */
export function finite(func, name, v) {
  if (typeof v !== "number") throw typeError(func, name, "a number", v);
  if (!Number.isFinite(v)) {
    const e = new Error(`${func}: \`${name}\` contains NaN or infinity`);
    e.code = "NON_FINITE";
    throw e;
  }
  return v;
}

/** `v` when it is a finite number that stays finite as an f32 (below about 3.4e38 in size). */
export function finite32(func, name, v) {
  finite(func, name, v);
  if (!Number.isFinite(Math.fround(v))) {
    const e = new RangeError(`${func}: \`${name}\` is ${v}, outside the range of f32 (about 3.4e38)`);
    e.code = "OUT_OF_RANGE";
    throw e;
  }
  return v;
}

/** An integer count from 0 to `max`. */
export function count(func, name, v, max) {
  if (typeof v !== "number") throw typeError(func, name, "an integer", v);
  if (!Number.isInteger(v) || v < 0 || v > max) {
    const e = new RangeError(`${func}: \`${name}\` must be an integer from 0 to ${max}, got ${v}`);
    e.code = "OUT_OF_RANGE";
    throw e;
  }
  return v;
}

/** `v` when it is an object (not null), for reading fields. */
export function object(func, name, v, what) {
  if (v === null || (typeof v !== "object" && typeof v !== "function")) throw typeError(func, name, what, v);
  return v;
}

function wrongLength(func, name, given, expected) {
  const e = new Error(`${func}: \`${name}\` has length ${given}, expected ${expected}`);
  e.code = "WRONG_LENGTH";
  return e;
}

/**
 * The `n` numbers of an array-like (a plain array, any number typed array, `arguments`) into
 * the Float64Array `dst[at .. at + n]`, allocating nothing. Typed arrays are read through
 * intrinsics and their elements directly (an index of a typed array reaches its buffer, never a
 * getter); other array-likes are read index by index, once each, and every value must be a
 * number.
 */
export function numbersInto(func, name, v, n, dst, at) {
  if (isPlainF32(v)) {
    // The common case (the fields of a Trs), read at a site that only ever sees Float32Array:
    // one shared site for every element type would be megamorphic, slow and boxing.
    const len = v.length;
    if (len !== n) throw wrongLength(func, name, len, n);
    copyF32(v, n, dst, at);
    return;
  }
  if (v === null || (typeof v !== "object" && typeof v !== "function")) throw typeError(func, name, `an array of ${n} numbers`, v);
  const tag = taTag.call(v);
  if (tag !== undefined) {
    if (CTORS[tag] === undefined) throw typeError(func, name, `an array of ${n} numbers`, v);
    // A detached buffer has length 0: it fails here.
    const len = taLength.call(v);
    if (len !== n) throw wrongLength(func, name, len, n);
    for (let i = 0; i < n; i++) dst[at + i] = v[i];
    return;
  }
  const len = v.length;
  if (typeof len !== "number") throw typeError(func, name, `an array of ${n} numbers`, v);
  if (len !== n) throw wrongLength(func, name, len, n);
  // Every element is read before anything is written: a getter may call back into nodrift,
  // which may use `dst` itself.
  const got = new Array(n);
  for (let i = 0; i < n; i++) {
    const x = v[i];
    if (typeof x !== "number") throw typeError(func, `${name}[${i}]`, "a number", x);
    got[i] = x;
  }
  for (let i = 0; i < n; i++) dst[at + i] = got[i];
}

/**
 * Whether `v` is a Float32Array made by `Float32Array` itself (no subclass that could override
 * `length`): then `v.length` is the intrinsic, and V8 compiles this check and that read to a few
 * instructions, where it calls the intrinsic getters through `.call` without inlining them.
 */
function isPlainF32(v) {
  return v instanceof Float32Array && v.constructor === Float32Array;
}

/** `out[i] = o[i]` for a Float32Array `out` (a site of its own, as `copyF32`). */
function copyTo(out, o, n) {
  for (let i = 0; i < n; i++) out[i] = o[i];
}

/** `dst[at + i] = v[i]` for a Float32Array `v`. */
function copyF32(v, n, dst, at) {
  for (let i = 0; i < n; i++) dst[at + i] = v[i];
}

/** The `n` numbers of an array-like as a new plain array (see `numbersInto`). */
export function numbers(func, name, v, n) {
  const f64 = new Float64Array(n);
  numbersInto(func, name, v, n, f64, 0);
  return Array.from(f64);
}

/**
 * Checks that `out` can take `n` numbers from `offset` (an array-like, a number typed array
 * that is not detached) and returns its length.
 */
export function writable(func, name, out, n, offset = 0) {
  if (isPlainF32(out)) {
    // The common case (a Trs's fields, a Float32Array `out`), without the intrinsic getters.
    const len = out.length;
    if (len < offset + n || (offset === 0 && len !== n)) throw wrongLength(func, name, len, offset === 0 ? n : `at least ${offset + n}`);
    return len;
  }
  const what = `an array of ${n} numbers to write into`;
  object(func, name, out, what);
  const tag = taTag.call(out);
  if (tag !== undefined && CTORS[tag] === undefined) throw typeError(func, name, what, out);
  const len = tag !== undefined ? taLength.call(out) : out.length;
  if (typeof len !== "number") throw typeError(func, name, what, out);
  // A detached typed array has length 0, so it fails here too; so does a NaN or fractional
  // `length` of an array-like (`len < offset + n` alone lets NaN through).
  if (!Number.isInteger(len) || len < offset + n || (offset === 0 && len !== n && tag !== undefined)) {
    throw wrongLength(func, name, len, offset === 0 ? n : `at least ${offset + n}`);
  }
  return len;
}

/** Writes `values` into the user's array-like `out` of the same length (checked first). */
export function writeInto(func, name, out, values, offset = 0) {
  writable(func, name, out, values.length, offset);
  try {
    for (let i = 0; i < values.length; i++) out[offset + i] = values[i];
  } catch (e) {
    throw new TypeError(`${func}: could not write the result into \`${name}\`: ${clip(e?.message ?? e)}`);
  }
  return out;
}

/**
 * The first `n` numbers of the result area `o` as a new Float32Array, or written into `out`
 * when it is given. Index writes into a number typed array run no user code, so those are
 * copied straight from the result area; other array-likes (whose setters may call back into
 * nodrift and overwrite it) get the numbers read out first.
 */
export function result(func, out, o, n) {
  if (out === undefined) {
    const r = new F32(n);
    for (let i = 0; i < n; i++) r[i] = o[i];
    return r;
  }
  if (isPlainF32(out)) {
    const len = out.length;
    if (len !== n) throw wrongLength(func, "out", len, n);
    copyTo(out, o, n);
    return out;
  }
  const tag = taTag.call(out);
  if (tag === "Float32Array" || tag === "Float64Array") {
    const len = taLength.call(out);
    if (len !== n) throw wrongLength(func, "out", len, n);
    for (let i = 0; i < n; i++) out[i] = o[i];
    return out;
  }
  return writeInto(func, "out", out, Array.from(o.subarray(0, n)));
}
