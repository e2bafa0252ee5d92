// Seeded fuzz of the whole public API of the built package.
//
// Every export is enumerated, and for every exported class every static and prototype method,
// getter and setter (Object.getOwnPropertyNames and ...Symbols on the class and its prototype),
// so a new export or method is fuzzed without editing this file. Each is called with argument
// lists drawn from a seeded generator (mulberry32) over a catalog of hostile and valid values,
// with wrong `this` values, on freed resources, and with getters that throw, free, allocate or
// re-enter nodrift. For every call:
//   - it returns, or throws an Error (not a WebAssembly.RuntimeError) whose message names the
//     function ("Quat.mul", "new Trs", "composeTrs"); an error thrown by one of our own hostile
//     getters (a FuzzSentinel) may pass through unchanged;
//   - when every input is finite and of a sensible type, the result holds no NaN;
//   - afterwards the module still computes known answers, and wasm memory stays bounded.
// Failures are collected (not thrown at the first), grouped, and reported with the seed, the
// call number, the function and a printable call.
//
//   NODRIFT_FUZZ_SEED=123 NODRIFT_FUZZ_CALLS=60 node --test tests/js/fuzz.test.mjs
//   NODRIFT_FUZZ_ONLY=Quat.slerp,composeTrs ... (only those functions; the generator differs)
//   NODRIFT_FUZZ_TRACE=Quat.slerp ...          (print every call to that function and its outcome)
import assert from "node:assert/strict";
import { rng } from "./helpers.mjs";
import { test } from "node:test";
import * as nd from "../../dist/nodrift.js";

const { memory } = await nd.default();

const SEED = Number(process.env.NODRIFT_FUZZ_SEED ?? 205) >>> 0;
/** Calls per covered function: about 4400 calls in all for the current API. */
const CALLS_PER_FUNCTION = Number(process.env.NODRIFT_FUZZ_CALLS ?? 40);
const ONLY = process.env.NODRIFT_FUZZ_ONLY ? new Set(process.env.NODRIFT_FUZZ_ONLY.split(",")) : null;
/** Known answers are checked after every call; this is how often memory is also reported. */
const REPORT_EVERY = 250;
const MEMORY_BOUND = 64 * 2 ** 20;
const PROMISE_TIMEOUT_MS = 5000;

/**
 * Results that may hold NaN from finite input, because the JS doc comment of that function
 * says so, with the quote: the batch kernels that cannot fail do not check values (as gl-matrix
 * and three.js do not), and say so in their doc comments.
 */
const BATCH_UNCHECKED = "Values are not checked: NaN in gives NaN out, and values whose results overflow f32 give infinities or NaN (batch.js)";
const NAN_DOCUMENTED = {
  composeTrs: BATCH_UNCHECKED,
  mulQuats: BATCH_UNCHECKED,
  hamiltonQuats: BATCH_UNCHECKED,
  mulMat4s: BATCH_UNCHECKED,
  transformPoints: BATCH_UNCHECKED,
  rotateVec3s: BATCH_UNCHECKED,
  eulerToQuats: BATCH_UNCHECKED,
};

/**
 * Arguments that set how much work or memory a call takes, by design (documented ranges): a
 * value above the cap is redrawn, or the fuzz would run for hours (`step(2**32)` is ~1 h) or
 * keep 1.6 GiB of wasm memory for good (`new TransformPool(2**24)`: the last test makes that
 * one on its own, after the memory bound is checked).
 */
const COST_CAPS = {
  "DriftSimulator.step": { arg: 0, max: 4096 },
  "new TransformPool": { arg: 0, max: 65536 },
  "new F32Buffer": { arg: 0, max: 65536 },
  "new TransformTree": { arg: 0, max: 65536 },
};

// ---------------------------------------------------------------------------------------------
// The generator

const int = (r, n) => Math.floor(r() * n);
const pick = (r, a) => a[int(r, a.length)];

// ---------------------------------------------------------------------------------------------
// What the package exports, and every callable member of every exported class

const isClass = (f) => typeof f === "function" && /^class[\s{]/.test(Function.prototype.toString.call(f));
const isAsync = (f) => typeof f === "function" && f.constructor?.name === "AsyncFunction";
const keyName = (k) => (typeof k === "symbol" ? `[${k.toString()}]` : k);

/** The parameter names in a function's source (defaults and all), for matching error messages. */
function paramsOf(f, isCtor = false) {
  let src;
  try {
    src = Function.prototype.toString.call(f);
  } catch {
    return [];
  }
  if (isCtor) {
    const at = src.search(/\bconstructor\s*\(/);
    if (at < 0) return [];
    src = src.slice(at);
  }
  const open = src.indexOf("(");
  if (open < 0) return [];
  let depth = 0;
  let quote = null;
  let piece = "";
  const pieces = [];
  for (let i = open; i < src.length; i++) {
    const ch = src[i];
    if (quote) {
      if (ch === "\\") i++;
      else if (ch === quote) quote = null;
      if (depth > 0) piece += ch;
      continue;
    }
    if (ch === '"' || ch === "'" || ch === "`") quote = ch;
    if ("([{".includes(ch)) {
      depth++;
      if (depth === 1) continue;
    }
    if (")]}".includes(ch)) {
      depth--;
      if (depth === 0) break;
    }
    if (ch === "," && depth === 1) {
      pieces.push(piece);
      piece = "";
      continue;
    }
    piece += ch;
  }
  if (piece.trim() !== "") pieces.push(piece);
  return pieces.map((p) => p.trim().replace(/^\.\.\./, "").match(/^[A-Za-z_$][\w$]*/)?.[0] ?? "?");
}

const exportNames = Object.keys(nd).sort();
const classes = Object.fromEntries(exportNames.filter((k) => isClass(nd[k])).map((k) => [k, nd[k]]));
const classList = Object.values(classes);
const isResourceClass = (C) => typeof C.prototype.free === "function";
const classOf = (v) => {
  try {
    return classList.find((C) => v instanceof C);
  } catch {
    return undefined;
  }
};

/** Every callable the fuzz targets, and every export or member it cannot call (a failure). */
const targets = [];
const uncallable = [];

for (const name of exportNames) {
  const v = nd[name];
  if (isClass(v)) {
    targets.push({ key: `new ${name}`, kind: "ctor", C: v, cls: name, fn: v, params: paramsOf(v, true), names: [`new ${name}`] });
    for (const k of [...Object.getOwnPropertyNames(v), ...Object.getOwnPropertySymbols(v)]) {
      if (k === "length" || k === "name" || k === "prototype") continue;
      addMember(name, v, v, k, true);
    }
    for (const k of [...Object.getOwnPropertyNames(v.prototype), ...Object.getOwnPropertySymbols(v.prototype)]) {
      if (k === "constructor") continue;
      addMember(name, v, v.prototype, k, false);
    }
  } else if (isAsync(v)) {
    targets.push({ key: name, kind: "async", fn: v, params: paramsOf(v), names: [name, v.name].filter(Boolean) });
  } else if (typeof v === "function") {
    targets.push({ key: name, kind: "function", fn: v, params: paramsOf(v), names: [name, v.name].filter(Boolean) });
  } else {
    uncallable.push(`export \`${name}\` is a ${v === null ? "null" : typeof v}, not a function or class: the fuzz cannot call it`);
  }
}

function addMember(cls, C, holder, k, isStatic) {
  const d = Object.getOwnPropertyDescriptor(holder, k);
  const key = `${cls}.${keyName(k)}`;
  const base = { cls, C, isStatic, prop: k };
  let any = false;
  if (d.get) {
    targets.push({ ...base, key, kind: "getter", fn: d.get, params: [], names: [key] });
    any = true;
  }
  if (d.set) {
    targets.push({ ...base, key: `${key}=`, kind: "setter", fn: d.set, params: paramsOf(d.set), names: [key] });
    any = true;
  }
  if (typeof d.value === "function") {
    const alias = d.value.name && d.value.name !== keyName(k) ? `${cls}.${d.value.name}` : null;
    targets.push({ ...base, key, kind: isStatic ? "static" : "method", fn: d.value, params: paramsOf(d.value), names: [key, alias].filter(Boolean) });
    any = true;
  }
  if (!any) uncallable.push(`\`${key}\` (${isStatic ? "static" : "prototype"}) is a ${typeof d.value}, not a method or accessor: the fuzz cannot call it`);
}

for (const t of targets) t.cost = COST_CAPS[t.key];
const fuzzTargets = ONLY ? targets.filter((t) => ONLY.has(t.key)) : targets;

// ---------------------------------------------------------------------------------------------
// Hostile and valid values: a catalog of kinds, each made fresh for every call

/** Thrown by our own hostile getters: it may pass through a nodrift function unchanged. */
class FuzzSentinel extends Error {}
const sentinel = (what) => {
  throw new FuzzSentinel(`fuzz: ${what}`);
};

const fmt = (x) => (typeof x === "bigint" ? `${x}n` : Object.is(x, -0) ? "-0" : String(x));
const list = (a) => Array.from(a, fmt).join(", ");
const F32 = Float32Array;

/**
 * Kinds: { id, cat, desc, make(ctx), clean, valid, t, len, int }
 *   clean: every number in it is finite and it is of a type a nodrift argument can be (the NaN
 *          check applies when every argument and `this` is clean);
 *   valid: offered when searching for argument lists that succeed;
 *   t/len: its shape, for hints from error messages and for same-shape mutations.
 */
const K = [];
function kind(cat, desc, make, o = {}) {
  K.push({ id: K.length, cat, desc, make, clean: !!o.clean, valid: !!o.valid, t: o.t ?? cat, len: o.len, int: o.int, num: o.num, freed: !!o.freed });
}
const crng = rng(SEED ^ 0x9e3779b9);
const randf = (lo, hi) => Math.fround(lo + (hi - lo) * crng());
const unitQuat = () => {
  for (;;) {
    const q = [randf(-1, 1), randf(-1, 1), randf(-1, 1), randf(-1, 1)];
    const n = Math.hypot(...q);
    if (n > 0.2 && n <= 1) return q.map((v) => Math.fround(v / n));
  }
};
function trsMatrix(t, [x, y, z, w], s) {
  const r = [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y), 2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x), 2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)];
  return Array.from(new F32([r[0] * s[0], r[1] * s[0], r[2] * s[0], 0, r[3] * s[1], r[4] * s[1], r[5] * s[1], 0, r[6] * s[2], r[7] * s[2], r[8] * s[2], 0, t[0], t[1], t[2], 1]));
}
const ID16 = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** A resource made for this call, freed after it. */
function own(ctx, r) {
  ctx.resources.push(r);
  return r;
}
function freeIt(r) {
  try {
    const C = classOf(r);
    if (C && typeof C.prototype.free === "function") C.prototype.free.call(r);
  } catch (e) {
    return e;
  }
  return null;
}

// Numbers
const NUMS = [
  NaN, Infinity, -Infinity, 1e-45, -1e-45, 1e-40, 3.4e38, -3.4e38, 3.5e38, -1e39, 1e300, -0, 0, 1, -1, 2, 0.5, -0.5,
  Math.PI / 2, Math.PI, -Math.PI, 1e-7, 3, 4, 9, 15, 16, 17, 1000, 4096, 2 ** 24, 2 ** 24 + 1, 2 ** 32, 2 ** 53,
  -(2 ** 31), -(2 ** 53), 1.5,
];
for (const x of NUMS) {
  kind("number", fmt(x), () => x, { clean: Number.isFinite(x), valid: Number.isFinite(x), t: "num", int: Number.isInteger(x), num: x });
}

// Strings (some harvested from zero-argument statics that return lists of names)
const harvested = new Set();
for (const C of classList) {
  for (const k of Object.getOwnPropertyNames(C)) {
    const f = Object.getOwnPropertyDescriptor(C, k).value;
    if (typeof f !== "function" || f.length !== 0 || isClass(f)) continue;
    try {
      const r = f.call(C);
      if (Array.isArray(r) && r.every((s) => typeof s === "string")) r.forEach((s) => harvested.add(s));
    } catch {
      // not a name list
    }
  }
}
const BIG = "x".repeat(1e6);
for (const s of ["XYZ", "xyz-EXT", "ZYX-ext", "YXZ", "", "XYQ", "XXY", " XYZ", "4", "NaN", "__proto__", "toString", ...harvested]) {
  kind("string", JSON.stringify(s), () => s, { clean: true, valid: true, t: "str" });
}
kind("string", `"x".repeat(1e6)`, () => BIG, { clean: true, t: "str" });
kind("string", `"XYZ" + "\\u0000".repeat(1e5)`, () => `XYZ${"\u0000".repeat(1e5)}`, { clean: true, t: "str" });

// Other primitives and odd objects
kind("special", "undefined", () => undefined, { clean: true, valid: true, t: "undef" });
kind("special", "null", () => null, { clean: true, t: "null" });
kind("special", "true", () => true, { t: "bool" });
kind("special", "false", () => false, { t: "bool" });
kind("special", "1n", () => 1n, { t: "bigint" });
kind("special", "2n ** 64n", () => 2n ** 64n, { t: "bigint" });
kind("special", `Symbol("s")`, () => Symbol("s"), { t: "symbol" });
kind("special", "Symbol.iterator", () => Symbol.iterator, { t: "symbol" });
kind("special", "() => 1", () => () => 1, { t: "fn" });
kind("special", "class {}", () => class {}, { t: "fn" });
kind("special", "Math.max", () => Math.max, { t: "fn" });
kind("object", "{}", () => ({}), { t: "obj", clean: true });
kind("object", "Object.create(null)", () => Object.create(null), { t: "obj" });
kind("object", "new Date(0)", () => new Date(0), { t: "obj" });
kind("object", "/re/", () => /re/, { t: "obj" });
kind("object", "new Map()", () => new Map(), { t: "obj" });
kind("object", "Promise.resolve(1)", () => Promise.resolve(1), { t: "obj" });
kind("object", "{ then(r) { r(1) } }", () => ({ then: (r) => r(1) }), { t: "obj" });
kind("object", "new ArrayBuffer(16)", () => new ArrayBuffer(16), { t: "obj" });
kind("object", "new DataView(new ArrayBuffer(64))", () => new DataView(new ArrayBuffer(64)), { t: "obj" });
kind("object", "new String(\"abcd\")", () => new String("abcd"), { t: "arraylike", len: 4 });
kind("object", "new WebAssembly.Memory({ initial: 1 })", () => new WebAssembly.Memory({ initial: 1 }), { t: "obj" });
kind("object", "{ valueOf: () => 1 }", () => ({ valueOf: () => 1 }), { t: "obj" });
kind("object", "{ [Symbol.toPrimitive]: () => 2 }", () => ({ [Symbol.toPrimitive]: () => 2 }), { t: "obj" });
kind("object", "{ toString() { throw } }", () => ({ toString: () => sentinel("toString") }), { t: "obj" });
kind("object", "a Proxy that throws on every trap", () => new Proxy({}, new Proxy({}, { get: () => () => sentinel("proxy trap") })), { t: "obj" });
// (Not a Proxy of a typed array: its own `length` throws a TypeError in any code, not only in nodrift.)
kind("object", "new Proxy([0, 0, 0, 1], {})", () => new Proxy([0, 0, 0, 1], {}), { t: "arr", len: 4, clean: true, valid: true });

// Arrays and typed arrays of many lengths
const LENS = [0, 1, 2, 3, 4, 6, 8, 9, 12, 15, 16, 17, 32, 48, 64];
const EXTREMES = [3.4e38, -3.4e38, 1e-45, -1e-45, 1e-40, -0, 0, 1, -1, 3.5e38, 1e300];
function content(variant, L) {
  switch (variant) {
    case "rand":
      return Array.from({ length: L }, () => randf(-2, 2));
    case "unit":
      return Array.from({ length: L / 4 }, unitQuat).flat();
    case "mat":
      return Array.from({ length: L / 16 }, () => trsMatrix([randf(-9, 9), randf(-9, 9), randf(-9, 9)], unitQuat(), [randf(0.2, 3), randf(0.2, 3), randf(0.2, 3)])).flat();
    case "extreme":
      return Array.from({ length: L }, () => EXTREMES[int(crng, EXTREMES.length)]);
    case "zero":
      return new Array(L).fill(0);
    case "nan": {
      const a = Array.from({ length: L }, () => randf(-2, 2));
      if (L > 0) a[int(crng, L)] = pick(crng, [NaN, Infinity, -Infinity]);
      return a;
    }
    case "ints":
      return Array.from({ length: L }, () => int(crng, 7) - 3);
  }
}
const describeArray = (ctor, a) => (a.length > 17 ? `${ctor}(${a.length}) [${list(a.slice(0, 8))}, ...]` : ctor ? `new ${ctor}([${list(a)}])` : `[${list(a)}]`);
for (const L of LENS) {
  const variants = ["rand", "extreme", "zero", "nan", ...(L % 4 === 0 && L > 0 ? ["unit"] : []), ...(L % 16 === 0 && L > 0 ? ["mat"] : [])];
  for (const v of variants) {
    const c = content(v, L);
    const fin = c.every(Number.isFinite);
    // As stored: 1e300 in a Float32Array is Infinity.
    const c32 = Array.from(new F32(c));
    const fin32 = c32.every(Number.isFinite);
    kind("f32", describeArray("Float32Array", c32), () => new F32(c32), { clean: fin32, valid: fin32 && v !== "extreme", t: "f32", len: L });
    if (v !== "zero") kind("array", describeArray("", c), () => [...c], { clean: fin, valid: fin && v === "rand", t: "arr", len: L });
    if (v === "rand" || v === "nan" || v === "unit") kind("f64", describeArray("Float64Array", c), () => new Float64Array(c), { clean: fin, valid: fin, t: "f64", len: L });
  }
  const ints = content("ints", L);
  kind("typed", describeArray("Int8Array", ints), () => new Int8Array(ints), { clean: true, t: "ta", len: L });
  if ([0, 1, 3, 4, 9, 15, 16, 17].includes(L)) {
    kind("typed", `new Uint8Array(${L})`, () => new Uint8Array(L), { clean: true, t: "ta", len: L });
    kind("typed", `new BigInt64Array(${L})`, () => new BigInt64Array(L), { t: "bigta", len: L });
    const sub = content("rand", L);
    kind("f32", `new Float32Array(${L + 3}).subarray(1, ${L + 1}) = [${list(sub)}]`, () => {
      const b = new F32(L + 3);
      b.set(sub, 1);
      return b.subarray(1, L + 1);
    }, { clean: true, valid: true, t: "f32", len: L });
  }
  kind("array", `new Array(${L}) (holes)`, () => new Array(L), { t: "arr", len: L });
}
for (const [ctor, L] of [[F32, 4], [F32, 16], [F32, 3], [Float64Array, 4], [Float64Array, 16], [Int8Array, 4]]) {
  kind("detached", `a detached ${ctor.name}(${L}) (structuredClone(b.buffer, { transfer: [b.buffer] }))`, () => {
    const b = new ctor(L);
    structuredClone(b.buffer, { transfer: [b.buffer] });
    return b;
  }, { t: "detached", len: L });
}
kind("typed", "new Float32Array(new SharedArrayBuffer(64))", () => new F32(new SharedArrayBuffer(64)), { clean: true, t: "f32", len: 16 });
kind("typed", "a Float32Array with an own `length` property of 4 (really 16)", () => Object.defineProperty(new F32(ID16), "length", { value: 4 }), { t: "f32", len: 16 });
kind("typed", "a Float32Array(4) whose prototype is Array.prototype", () => Object.setPrototypeOf(new F32([0, 0, 0, 1]), Array.prototype), { t: "f32", len: 4 });
kind("typed", "a Uint8ClampedArray(16)", () => new Uint8ClampedArray(16), { t: "ta", len: 16, clean: true });

// Matrices (column-major 4x4 and 3x3)
const MATS = {
  "identity": ID16,
  "TRS": content("mat", 16),
  "sheared": [1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
  "singular": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1],
  "projective": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1],
  "mirror": [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
  "scale 1e-40": [1e-40, 0, 0, 0, 0, 1e-40, 0, 0, 0, 0, 1e-40, 0, 0, 0, 0, 1],
  "scale 1e-20": [1e-20, 0, 0, 0, 0, 1e-20, 0, 0, 0, 0, 1e-20, 0, 0, 0, 0, 1],
  "scale 3.4e38": [3.4e38, 0, 0, 0, 0, 3.4e38, 0, 0, 0, 0, 3.4e38, 0, 3.4e38, 3.4e38, 3.4e38, 1],
  "mixed 3.4e38 / 1e-45": [3.4e38, 1e-45, 0, 0, 1e-45, 3.4e38, 0, 0, 0, 0, 1e-45, 0, -3.4e38, 0, 0, 1],
  "zero": new Array(16).fill(0),
  "w = 0": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0],
  "huge translation, w tiny": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1e-45, 3.4e38, 3.4e38, 3.4e38, 1e-45],
  "NaN": [NaN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
};
for (const [name, m] of Object.entries(MATS)) {
  const fin = m.every(Number.isFinite);
  kind("matrix", `new Float32Array([${list(m)}]) /* ${name} 4x4 */`, () => new F32(m), { clean: fin, valid: fin, t: "f32", len: 16 });
  kind("matrix", `[${list(m)}] /* ${name} 4x4 */`, () => [...m], { clean: fin, valid: fin, t: "arr", len: 16 });
  const m3 = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
  kind("matrix", `new Float32Array([${list(m3)}]) /* ${name} 3x3 */`, () => new F32(m3), { clean: fin, valid: fin, t: "f32", len: 9 });
}

// Array-likes
for (const [desc, make, o] of [
  ["{ length: -1 }", () => ({ length: -1 }), { len: -1 }],
  ["{ length: 1e10 }", () => ({ length: 1e10 }), { len: 1e10 }],
  ["{ length: 2 ** 29 }", () => ({ length: 2 ** 29 }), { len: 2 ** 29 }],
  ["{ length: 2 ** 32 }", () => ({ length: 2 ** 32 }), { len: 2 ** 32 }],
  ["{ length: 4.5 }", () => ({ length: 4.5 }), { len: 4.5 }],
  ["{ length: NaN }", () => ({ length: NaN }), {}],
  ["{ length: \"4\", 0: 0, 1: 0, 2: 0, 3: 1 }", () => ({ length: "4", 0: 0, 1: 0, 2: 0, 3: 1 }), {}],
  ["{ length: 4n }", () => ({ length: 4n }), {}],
  ["{ length: 4, 0: 0, 1: 0, 2: 0, 3: 1 }", () => ({ length: 4, 0: 0, 1: 0, 2: 0, 3: 1 }), { len: 4, clean: true, valid: true }],
  ["{ length: 3, 0: 1, 1: 2, 2: 3 }", () => ({ length: 3, 0: 1, 1: 2, 2: 3 }), { len: 3, clean: true, valid: true }],
  ["{ length: 16, ...identity }", () => ({ length: 16, ...ID16 }), { len: 16, clean: true, valid: true }],
  ["(function () { return arguments })(0, 0, 0, 1)", function () { return (function () { return arguments; })(0, 0, 0, 1); }, { len: 4, clean: true }],
  ["{ length: 4, 0: \"0\", 1: 0, 2: 0, 3: 1 }", () => ({ length: 4, 0: "0", 1: 0, 2: 0, 3: 1 }), { len: 4 }],
  ["{ length: 3, 0: 1n, 1: 2, 2: 3 }", () => ({ length: 3, 0: 1n, 1: 2, 2: 3 }), { len: 3 }],
]) kind("arraylike", desc, make, { t: "arraylike", ...o });

// Values whose getters throw
for (const L of [3, 4, 9, 16]) {
  kind("throwing", `an array of ${L} whose [1] getter throws`, () => Object.defineProperty(new Array(L).fill(0), 1, { get: () => sentinel("index getter") }), { t: "arr", len: L });
}
kind("throwing", "an array-like whose `length` getter throws", () => ({ get length() { return sentinel("length getter"); } }), { t: "arraylike" });
kind("throwing", "a quat-like whose `x` getter throws", () => ({ get x() { return sentinel("x getter"); }, y: 0, z: 0, w: 1 }), { t: "quat" });
kind("throwing", "a Trs-like whose `rotation` getter throws", () => ({ translation: [0, 0, 0], get rotation() { return sentinel("rotation getter"); }, scale: [1, 1, 1] }), { t: "trs" });
kind("throwing", "an object whose `then` getter throws", () => ({ get then() { return sentinel("then getter"); } }), { t: "obj" });

// Quats
const Q = nd.Quat;
const quatKinds = (q, desc, o = {}) => {
  const [x, y, z, w] = q;
  const fin = q.every(Number.isFinite);
  if (Q) kind("quat", `new Quat(${list(q)})${desc ? ` /* ${desc} */` : ""}`, () => new Q(x, y, z, w), { clean: true, valid: !o.odd, t: "quat" });
  kind("quat", `{ x: ${fmt(x)}, y: ${fmt(y)}, z: ${fmt(z)}, w: ${fmt(w)} }${desc ? ` /* ${desc} */` : ""}`, () => ({ x, y, z, w }), { clean: fin, valid: fin && !o.odd, t: "quat" });
};
quatKinds([0, 0, 0, 1], "identity");
for (let i = 0; i < 4; i++) quatKinds(unitQuat(), "unit");
quatKinds([0, 0, 0, 0], "zero", { odd: true });
quatKinds([3.4e38, 3.4e38, 3.4e38, 3.4e38], "huge", { odd: true });
quatKinds([1e-45, 0, 0, 1e-45], "denormal", { odd: true });
quatKinds([1e-40, -1e-40, 1e-40, 0], "denormal", { odd: true });
quatKinds([-0, -0, -0, -1], "-identity");
quatKinds([0, Math.fround(Math.SQRT1_2), 0, Math.fround(Math.SQRT1_2)], "gimbal lock in XYZ");
quatKinds([0.5, 0.5, 0.5, 0.5]);
quatKinds([1, 2, 3, 4], "not unit", { odd: true });
quatKinds([3.4e38, 0, 0, 1e-45], "huge and tiny", { odd: true });
kind("quat", "{ x: 3.5e38, y: 0, z: 0, w: 1 } /* finite, above f32 max */", () => ({ x: 3.5e38, y: 0, z: 0, w: 1 }), { clean: true, t: "quat" });
kind("quat", "{ x: 1e300, y: 1e300, z: 0, w: 1 } /* finite, above f32 max */", () => ({ x: 1e300, y: 1e300, z: 0, w: 1 }), { clean: true, t: "quat" });
kind("quat", "{ x: NaN, y: 0, z: 0, w: 1 }", () => ({ x: NaN, y: 0, z: 0, w: 1 }), { t: "quat" });
kind("quat", "{ x: 0, y: 0, z: 0, w: Infinity }", () => ({ x: 0, y: 0, z: 0, w: Infinity }), { t: "quat" });
kind("quat", "{ x: \"0\", y: 0, z: 0, w: 1 }", () => ({ x: "0", y: 0, z: 0, w: 1 }), { t: "quat" });
kind("quat", "{ x: 0n, y: 0, z: 0, w: 1 }", () => ({ x: 0n, y: 0, z: 0, w: 1 }), { t: "quat" });
kind("quat", "{ x: 0, y: 0, z: 0 } /* no w */", () => ({ x: 0, y: 0, z: 0 }), { t: "quat" });
if (Q) {
  const u = unitQuat();
  kind("quat", `{ ...new Quat(${list(u)}) }`, () => ({ ...new Q(...u) }), { clean: true, valid: true, t: "quat" });
  kind("quat", `Object.assign(Object.create(Quat.prototype), new Quat(${list(u)}))`, () => Object.assign(Object.create(Q.prototype), new Q(...u)), { clean: true, valid: true, t: "quat" });
  kind("quat", `structuredClone(new Quat(${list(u)}))`, () => structuredClone(new Q(...u)), { clean: true, valid: true, t: "quat" });
  kind("quat", "Object.freeze(new Quat(0, 0, 0, 1))", () => Object.freeze(new Q()), { clean: true, t: "quat" });
  kind("quat", "Object.create(new Quat(0, 0, 0, 1)) /* fields inherited */", () => Object.create(new Q()), { clean: true, t: "quat" });
  kind("quat", "a Quat with read-only `x` (getter only)", () => Object.defineProperty(new Q(), "x", { get: () => 0 }), { clean: true, t: "quat" });
  kind("quat", "a Quat with `w` replaced by 1e300", () => Object.assign(new Q(), { w: 1e300 }), { clean: true, t: "quat" });
}

// Trs
const TR = nd.Trs;
if (TR && Q) {
  const trsKinds = (t, q, s, desc, o = {}) => {
    const d = `new Trs([${list(t)}], new Quat(${list(q)}), [${list(s)}])${desc ? ` /* ${desc} */` : ""}`;
    kind("trs", d, () => new TR(t, new Q(...q), s), { clean: true, valid: !o.odd, t: "trs" });
    const fin = [...t, ...q, ...s].every(Number.isFinite);
    kind("trs", `{ translation: [${list(t)}], rotation: { x: ${fmt(q[0])}, y: ${fmt(q[1])}, z: ${fmt(q[2])}, w: ${fmt(q[3])} }, scale: [${list(s)}] }`, () => ({ translation: [...t], rotation: { x: q[0], y: q[1], z: q[2], w: q[3] }, scale: [...s] }), { clean: fin, valid: fin && !o.odd, t: "trs" });
  };
  trsKinds([0, 0, 0], [0, 0, 0, 1], [1, 1, 1], "identity");
  for (let i = 0; i < 3; i++) trsKinds([randf(-9, 9), randf(-9, 9), randf(-9, 9)], unitQuat(), [randf(0.2, 3), randf(0.2, 3), randf(0.2, 3)]);
  trsKinds([1, 2, 3], unitQuat(), [0, 1, 1], "zero scale", { odd: true });
  trsKinds([1, 2, 3], unitQuat(), [-1, 2, 3], "reflection");
  trsKinds([1, 2, 3], unitQuat(), [1e-40, 1e-40, 1e-40], "denormal scale", { odd: true });
  trsKinds([3.4e38, -3.4e38, 3.4e38], unitQuat(), [1, 1, 1], "huge translation", { odd: true });
  trsKinds([0, 0, 0], unitQuat(), [3.4e38, 1, 1e-45], "huge and tiny scale", { odd: true });
  trsKinds([0, 0, 0], [0, 0, 0, 0], [1, 1, 1], "zero rotation", { odd: true });
  trsKinds([0, 0, 0], [3.4e38, 0, 0, 3.4e38], [1, 1, 1], "huge rotation", { odd: true });
  trsKinds([0, 0, 0], [0, 0, 0, 1], [2, 3, 4], "non-uniform scale");
  kind("trs", "{ ...new Trs([1, 2, 3]) }", () => ({ ...new TR([1, 2, 3]) }), { clean: true, valid: true, t: "trs" });
  kind("trs", "Object.assign(Object.create(Trs.prototype), new Trs([1, 2, 3]))", () => Object.assign(Object.create(TR.prototype), new TR([1, 2, 3])), { clean: true, valid: true, t: "trs" });
  kind("trs", "structuredClone(new Trs([1, 2, 3]))", () => structuredClone(new TR([1, 2, 3])), { clean: true, valid: true, t: "trs" });
  kind("trs", "Object.freeze(new Trs())", () => Object.freeze(new TR()), { clean: true, t: "trs" });
  kind("trs", "{ translation: new Float64Array([1, 2, 3]), rotation: new Quat(), scale: new Int8Array([1, 2, 3]) }", () => ({ translation: new Float64Array([1, 2, 3]), rotation: new Q(), scale: new Int8Array([1, 2, 3]) }), { clean: true, t: "trs" });
  kind("trs", "a Trs with `scale` [1e300, 1, 1] (finite, above f32 max)", () => Object.assign(new TR(), { scale: [1e300, 1, 1] }), { clean: true, t: "trs" });
  kind("trs", "a Trs with `translation` [NaN, 0, 0]", () => Object.assign(new TR(), { translation: [NaN, 0, 0] }), { t: "trs" });
  kind("trs", "a Trs with `rotation` [0, 0, 0, 1] (an array)", () => Object.assign(new TR(), { rotation: [0, 0, 0, 1] }), { t: "trs" });
  kind("trs", "a Trs with `scale` null", () => Object.assign(new TR(), { scale: null }), { t: "trs" });
  kind("trs", "a Trs with `translation` a detached Float32Array(3)", () => {
    const t = new TR();
    structuredClone(t.translation.buffer, { transfer: [t.translation.buffer] });
    return t;
  }, { t: "trs" });
}

// Resources: live, freed, and views of their memory
const TP = nd.TransformPool;
const DS = nd.DriftSimulator;
if (TP) {
  for (const n of [0, 1, 4, 17]) kind("resource", `new TransformPool(${n})`, (ctx) => own(ctx, new TP(n)), { clean: true, valid: true, t: "pool" });
  kind("resource", "a TransformPool(4) with transforms set", (ctx) => {
    const p = own(ctx, new TP(4));
    p.setTranslation(1, 1, 2, 3);
    p.setScale(2, 2, 3, 4);
    p.setRotation(3, { x: 0, y: Math.SQRT1_2, z: 0, w: Math.SQRT1_2 });
    return p;
  }, { clean: true, valid: true, t: "pool" });
  kind("resource", "a freed TransformPool(4)", (ctx) => {
    const p = own(ctx, new TP(4));
    p.free();
    return p;
  }, { clean: true, t: "pool", freed: true });
  const view = (cap, getter, sub) => (ctx) => {
    ctx.viewPools[cap] ??= own(ctx, new TP(cap));
    const v = ctx.viewPools[cap][getter];
    return sub ? v.subarray(...sub) : v;
  };
  for (const [cap, g, w] of [[1, "translations", 3], [1, "rotations", 4], [1, "scales", 3], [1, "matrices", 16], [4, "translations", 3], [4, "rotations", 4], [4, "scales", 3], [4, "matrices", 16]]) {
    kind("view", `(a TransformPool(${cap}) of this call).${g}`, view(cap, g), { clean: true, valid: true, t: "f32", len: cap * w });
  }
  kind("view", "(a TransformPool(4) of this call).rotations.subarray(4, 8)", view(4, "rotations", [4, 8]), { clean: true, valid: true, t: "f32", len: 4 });
  kind("view", "(a TransformPool(4) of this call).matrices.subarray(16, 32)", view(4, "matrices", [16, 32]), { clean: true, valid: true, t: "f32", len: 16 });
  kind("view", "(a TransformPool(4) of this call).matrices.subarray(2, 18) (unaligned)", view(4, "matrices", [2, 18]), { clean: true, t: "f32", len: 16 });
  kind("view", "the views of a freed TransformPool(4) (.matrices)", (ctx) => {
    const p = own(ctx, new TP(4));
    const m = p.matrices;
    p.free();
    return m;
  }, { t: "f32", len: 64 });
}
if (DS) {
  kind("resource", "new DriftSimulator()", (ctx) => own(ctx, new DS()), { clean: true, valid: true, t: "sim" });
  kind("resource", "new DriftSimulator().step(100)", (ctx) => own(ctx, new DS()).step(100), { clean: true, valid: true, t: "sim" });
  kind("resource", "a freed DriftSimulator", (ctx) => {
    const d = own(ctx, new DS());
    d.free();
    return d;
  }, { clean: true, t: "sim", freed: true });
}
// Any exported class that constructs with no arguments (covers classes added later).
for (const [name, C] of Object.entries(classes)) {
  try {
    const probe = new C();
    freeIt(probe);
  } catch {
    continue;
  }
  kind("instance", `new ${name}()`, (ctx) => {
    const v = new C();
    if (isResourceClass(C)) own(ctx, v);
    return v;
  }, { clean: true, valid: true, t: name });
  if (isResourceClass(C)) {
    kind("instance", `a freed new ${name}()`, (ctx) => {
      const v = own(ctx, new C());
      v.free();
      return v;
    }, { clean: true, t: name, freed: true });
  }
  kind("instance", `Object.assign(Object.create(${name}.prototype), new ${name}())`, (ctx) => {
    const v = new C();
    if (isResourceClass(C)) own(ctx, v);
    return Object.assign(Object.create(C.prototype), v);
  }, { clean: !isResourceClass(C), t: name });
  kind("instance", `{ ...new ${name}() }`, (ctx) => {
    const v = new C();
    if (isResourceClass(C)) own(ctx, v);
    return { ...v };
  }, { clean: !isResourceClass(C), t: name });
  kind("instance", `Object.create(${name}.prototype)`, () => Object.create(C.prototype), { t: name });
}

// Overlapping views of one buffer (aliasing of batch inputs and `out`)
const SHARED = content("unit", 80);
for (const [o, L] of [[0, 4], [4, 4], [2, 4], [0, 16], [4, 16], [16, 16], [0, 3], [1, 3], [3, 3], [0, 12], [4, 12], [0, 64], [16, 64]]) {
  kind("shared", `new Float32Array(shared).subarray(${o}, ${o + L}) (one 80-float buffer of unit quats per call)`, (ctx) => {
    ctx.shared ??= new F32(SHARED);
    return ctx.shared.subarray(o, o + L);
  }, { clean: true, valid: true, t: "f32", len: L });
}

// Re-entrancy: getters and valueOf that free, allocate or call nodrift mid-call
function nested(ctx, f) {
  try {
    f();
  } catch (e) {
    if (!(e instanceof Error) || e instanceof WebAssembly.RuntimeError) ctx.nestedFailures.push(`a nested call inside a hook threw ${show(e)}`);
  }
}
const HOOKS = {
  "frees the first resource of the call": (ctx) => ctx.resources[0] && freeIt(ctx.resources[0]),
  "frees every resource of the call": (ctx) => ctx.resources.forEach(freeIt),
  "allocates new TransformPool(1000)": (ctx) => TP && ctx.allocs++ < 4 && nested(ctx, () => ctx.extra.push(new TP(1000))),
  "allocates new TransformPool(65536)": (ctx) => TP && ctx.allocs++ < 4 && nested(ctx, () => ctx.extra.push(new TP(65536))),
  "calls other nodrift functions": (ctx) => nested(ctx, () => {
    if (Q) Q.fromEuler(0.1, 0.2, 0.3, "ZYX").slerp(Q.identity(), 0.3).toMat4();
    if (TR) new TR([1, 2, 3], undefined, [2, 2, 2]).inverse().toMat4();
    if (nd.composeTrs) nd.composeTrs(new F32(32), new F32(6), new F32([0, 0, 0, 1, 0, 0, 0, 1]), new F32(6).fill(1));
    if (nd.decomposePolar) nd.decomposePolar(MATS.sheared);
  }),
  "calls a nodrift function that throws": (ctx) => nested(ctx, () => {
    if (Q) Q.fromMat3(new F32(9));
  }),
  "frees the first resource and allocates new TransformPool(1000)": (ctx) => {
    if (ctx.resources[0]) freeIt(ctx.resources[0]);
    if (TP && ctx.allocs++ < 4) nested(ctx, () => ctx.extra.push(new TP(1000)));
  },
};
for (const [what, hook] of Object.entries(HOOKS)) {
  for (const [L, values] of [[3, [1, 1, 1]], [4, [0, 0, 0, 1]], [16, ID16]]) {
    kind("hook", `[${list(values.slice(0, L - 1))}, <getter that ${what}, returns ${values[L - 1]}>]`, (ctx) => {
      const a = values.slice(0, L - 1);
      Object.defineProperty(a, L - 1, { get: () => (hook(ctx), values[L - 1]), enumerable: true });
      return a;
    }, { clean: true, t: "arr", len: L });
  }
  kind("hook", `{ x: 0, y: 0, z: 0, get w() { /* ${what} */ return 1 } }`, (ctx) => ({ x: 0, y: 0, z: 0, get w() { hook(ctx); return 1; } }), { clean: true, t: "quat" });
  kind("hook", `{ translation: [1, 2, 3], rotation: { x: 0, y: 0, z: 0, w: 1 }, get scale() { /* ${what} */ return [1, 1, 1] } }`, (ctx) => ({ translation: [1, 2, 3], rotation: { x: 0, y: 0, z: 0, w: 1 }, get scale() { hook(ctx); return [1, 1, 1]; } }), { clean: true, t: "trs" });
  kind("hook", `{ get length() { /* ${what} */ return 4 }, 0: 0, 1: 0, 2: 0, 3: 1 }`, (ctx) => ({ get length() { hook(ctx); return 4; }, 0: 0, 1: 0, 2: 0, 3: 1 }), { clean: true, t: "arraylike", len: 4 });
  kind("hook", `{ valueOf() { /* ${what} */ return 1 } }`, (ctx) => ({ valueOf() { hook(ctx); return 1; } }), { t: "obj" });
  kind("hook", `{ [Symbol.toPrimitive]() { /* ${what} */ return 0 } }`, (ctx) => ({ [Symbol.toPrimitive]() { hook(ctx); return 0; } }), { t: "obj" });
}

// Sort out which kinds are instances of which class (for `this`), by making each once.
const CATS = [...new Set(K.map((k) => k.cat))];
const byCat = Object.fromEntries(CATS.map((c) => [c, K.filter((k) => k.cat === c)]));
const VALID = K.filter((k) => k.valid);
const instanceKinds = new Map(classList.map((C) => [C, { live: [], freed: [], copies: [] }]));
const dropped = [];
{
  const ctx = newCtx();
  for (const k of K) {
    let v;
    try {
      v = k.make(ctx);
    } catch (e) {
      dropped.push(`${k.desc}: ${e.message}`);
      k.broken = true;
      continue;
    }
    if (v !== null && typeof v === "object") {
      try {
        k.keys = Object.keys(v);
      } catch {
        // a Proxy
      }
    }
    const C = classOf(v);
    if (C) {
      const slot = instanceKinds.get(C);
      if (k.freed) slot.freed.push(k);
      else if (k.clean && k.valid) slot.live.push(k);
      else slot.copies.push(k);
    }
  }
  cleanup(ctx, undefined);
}

function newCtx() {
  return { resources: [], extra: [], viewPools: {}, allocs: 0, nestedFailures: [], shared: null, made: new Set() };
}

// ---------------------------------------------------------------------------------------------
// Recipes: what one call passes, as catalog indices (so it can be printed and mutated)
//
// An entry is a kind index, or { cls } (the class itself, as `this` of a static), or
// { opt: [[key, entry], ...] } (an options object), or { ctor: key, recipe } (an instance
// made by a constructor call that once succeeded: for classes with no catalog kinds).

const learnedOptionKeys = new Set();

function entryDesc(e) {
  if (typeof e === "number") return K[e].desc;
  if (e.cls) return e.cls;
  if (e.opt) return `{ ${e.opt.map(([k, v]) => `${k}: ${entryDesc(v)}`).join(", ")} }`;
  if (e.ctor) return `${e.ctor}(${e.recipe.args.map(entryDesc).join(", ")})`;
  return "?";
}
function entryClean(e) {
  if (typeof e === "number") return K[e].clean;
  if (e.cls) return true;
  if (e.opt) return e.opt.every(([, v]) => entryClean(v));
  if (e.ctor) return e.recipe.args.every(entryClean);
  return false;
}
function materialize(e, ctx) {
  if (typeof e === "number") {
    const v = K[e].make(ctx);
    if (v !== null && typeof v === "object") ctx.made.add(v);
    return v;
  }
  if (e.cls) return classes[e.cls];
  if (e.opt) return Object.fromEntries(e.opt.map(([k, v]) => [k, materialize(v, ctx)]));
  if (e.ctor) {
    const v = Reflect.construct(classes[e.ctor.slice(4)], e.recipe.args.map((a) => materialize(a, ctx)));
    if (isResourceClass(classOf(v) ?? Object)) own(ctx, v);
    return v;
  }
  throw new Error(`bad recipe entry ${JSON.stringify(e)}`);
}

function describeCall(t, r) {
  const args = r.args.map(entryDesc).join(", ");
  const self = r.self === undefined ? "undefined" : entryDesc(r.self);
  switch (t.kind) {
    case "ctor":
      return `new ${t.cls}(${args})`;
    case "function":
    case "async":
      return `${t.key}(${args})`;
    case "static":
      return r.self?.cls === t.cls ? `${t.cls}.${keyName(t.prop)}(${args})` : `${t.cls}.${keyName(t.prop)}.call(${self}${args ? `, ${args}` : ""})`;
    case "method":
      return `${t.cls}.prototype${typeof t.prop === "symbol" ? keyName(t.prop) : `.${t.prop}`}.call(${self}${args ? `, ${args}` : ""})`;
    case "getter":
    case "setter":
      return `Object.getOwnPropertyDescriptor(${t.cls}${t.isStatic ? "" : ".prototype"}, ${JSON.stringify(keyName(t.prop))}).${t.kind === "getter" ? "get" : "set"}.call(${self}${args ? `, ${args}` : ""})`;
  }
  return `${t.key}(${args})`;
}

const anyKind = (r) => {
  const list_ = byCat[pick(r, CATS)];
  for (;;) {
    const k = pick(r, list_);
    if (!k.broken) return k.id;
  }
};
const validKind = (r, filter) => {
  const ok = VALID.filter((k) => !k.broken && (!filter || filter(k)));
  if (ok.length > 0) return pick(r, ok).id;
  const any = K.filter((k) => !k.broken && filter && filter(k));
  return any.length > 0 ? pick(r, any).id : pick(r, VALID).id;
};

/** A valid `this` for a member of class C: a live instance, or one a successful constructor made. */
function validSelf(r, t) {
  if (t.kind === "static" || (t.isStatic && (t.kind === "getter" || t.kind === "setter"))) return { cls: t.cls };
  const slot = instanceKinds.get(t.C);
  const ctorState = state.get(`new ${t.cls}`);
  const fromCtor = ctorState?.corpus.length ? { ctor: `new ${t.cls}`, recipe: pick(r, ctorState.corpus) } : null;
  if (slot.live.length > 0 && (!fromCtor || r() < 0.8)) return pick(r, slot.live).id;
  if (fromCtor) return fromCtor;
  if (slot.copies.length > 0) return pick(r, slot.copies).id;
  return anyKind(r);
}
/** A hostile `this`: a freed or copied instance, another class's instance, null, a plain object... */
function hostileSelf(r, t) {
  const slot = instanceKinds.get(t.C);
  const others = classList.filter((C) => C !== t.C).flatMap((C) => instanceKinds.get(C).live);
  const choices = [
    () => (slot.freed.length ? pick(r, slot.freed).id : null),
    () => (slot.copies.length ? pick(r, slot.copies).id : null),
    () => (others.length ? pick(r, others).id : null),
    () => K.find((k) => k.desc === "null").id,
    () => K.find((k) => k.desc === "undefined").id,
    () => K.find((k) => k.desc === "{}").id,
    () => anyKind(r),
  ];
  for (;;) {
    const e = pick(r, choices)();
    if (e !== null) return e;
  }
}

function argCount(r, t) {
  const n = Math.max(t.params.length, t.fn.length);
  return int(r, n + 3);
}

function randomRecipe(r, t) {
  const self = t.kind === "ctor" || t.kind === "function" || t.kind === "async" ? undefined : r() < 0.5 ? validSelf(r, t) : hostileSelf(r, t);
  const n = argCount(r, t);
  const args = Array.from({ length: n }, () => (learnedOptionKeys.size > 0 && r() < 0.08 ? randomOptions(r, false) : anyKind(r)));
  return { self, args };
}
function randomOptions(r, valid) {
  const keys = [...learnedOptionKeys];
  const n = 1 + int(r, 2);
  return { opt: Array.from({ length: n }, () => [pick(r, keys), valid ? validKind(r) : anyKind(r)]) };
}
function validRecipe(r, t) {
  const self = t.kind === "ctor" || t.kind === "function" || t.kind === "async" ? undefined : validSelf(r, t);
  const n = Math.max(t.params.length, t.fn.length);
  return { self, args: Array.from({ length: n }, () => validKind(r)) };
}

/** What an error message says about the argument it names: which one, and what it should be. */
function hintOf(msg, t) {
  msg = msg.replace(/, got .*$/s, "");
  const named = [...msg.matchAll(/`([^`]+)`/g)].map((m) => m[1]);
  const first = named[0] ?? "";
  const base = first.split(/[.[]/)[0];
  const sub = first.slice(base.length);
  let pos = base === "this" ? "this" : t.params.indexOf(base);
  // Messages may name an argument differently from the source (`order` for `ord`, `axis` for `a`).
  if (pos === -1 && base) pos = t.params.findIndex((p) => p.length >= 3 && (base.startsWith(p) || p.startsWith(base)));
  if (pos === -1) pos = null;
  let m;
  // No argument named, but a value quoted ("unknown Euler order "XYQ""): the argument holding it.
  const quoted = base ? null : msg.match(/"([^"]*)"/);
  if (pos === null && quoted) pos = { quoted: JSON.stringify(quoted[1]) };
  let filter = null;
  let wantOptions = false;
  if ((m = msg.match(/\(known: ([^)]+)\)/))) {
    m[1].split(/,\s*/).forEach((k) => learnedOptionKeys.add(k.trim()));
    wantOptions = true;
  } else if (/an object of options|options/.test(msg) && base === "options" && sub === "") wantOptions = true;
  if ((m = msg.match(/has length (\d+), expected (\d+)/))) {
    const n = Number(m[2]);
    filter = (k) => k.len === n;
  } else if ((m = msg.match(/multiple of (\d+)/))) {
    const n = Number(m[1]);
    filter = (k) => k.len > 0 && k.len % n === 0 && k.t !== "num";
  } else if ((m = msg.match(/an array of (\d+) numbers/))) {
    const n = Number(m[1]);
    filter = (k) => k.len === n;
  } else if (/must be a Float32Array$/.test(msg)) filter = (k) => k.t === "f32";
  else if (/must be a Float32Array or an array|an array of numbers|an array to write into/.test(msg)) filter = (k) => ["f32", "f64", "arr", "ta"].includes(k.t);
  else if ((m = msg.match(/out of range for an? \w+ of length (\d+)/))) {
    const n = Number(m[1]);
    filter = (k) => k.t === "num" && k.int && k.num >= 0 && k.num < n;
    if (n === 0) pos = "this"; // nothing fits an empty container: another one
  } else if ((m = msg.match(/integer from (\d+) to (\d+)/))) {
    const [lo, hi] = [Number(m[1]), Number(m[2])];
    filter = (k) => k.t === "num" && k.int && k.num >= lo && k.num <= hi;
  } else if (/non-negative integer|an integer/.test(msg)) filter = (k) => k.t === "num" && k.int && k.num >= 0;
  else if (/must be >= 0/.test(msg)) filter = (k) => k.t === "num" && k.num >= 0;
  else if (/must be a number/.test(msg)) filter = (k) => k.t === "num";
  else if (/must be a Quat/.test(msg)) filter = (k) => k.t === "quat";
  else if (/must be a Trs/.test(msg)) filter = (k) => k.t === "trs";
  else if (/must be a TransformPool/.test(msg)) filter = (k) => k.t === "pool";
  else if (/must be a DriftSimulator/.test(msg)) filter = (k) => k.t === "sim";
  else if (/string|order|must be one of/.test(msg)) filter = (k) => k.t === "str";
  else if (/must be an object|must be an array/.test(msg)) filter = (k) => ["obj", "trs", "quat", "arr"].includes(k.t);
  else if (/freed/.test(msg)) filter = (k) => !k.freed;
  return { pos, sub, filter, wantOptions };
}

/** The next argument list of the search for one that succeeds, from the last one and its error. */
function searchStep(r, t, st) {
  if (!st.cur || st.tries > 14) {
    st.cur = validRecipe(r, t);
    st.tries = 0;
    st.hint = null;
    return st.cur;
  }
  st.tries++;
  const rec = { self: st.cur.self, args: [...st.cur.args] };
  let h = st.hint;
  if (h && h.pos?.quoted) {
    const i = rec.args.findIndex((e) => typeof e === "number" && K[e].desc === h.pos.quoted);
    h = { ...h, pos: i >= 0 ? i : null };
  }
  // An argument named by a name the source does not use: one of the first two that do not fit yet.
  if (h && h.pos === null && h.filter) {
    const n = Math.max(rec.args.length, t.params.length);
    const misfits = Array.from({ length: n }, (_, i) => i).filter((i) => typeof rec.args[i] !== "number" || !h.filter(K[rec.args[i]]));
    if (misfits.length > 0) h = { ...h, sub: "", pos: misfits[int(r, Math.min(2, misfits.length))] };
  }
  // The same argument named again and again (its fix may lie in another one): change another.
  st.stuck = h && typeof h.pos === "number" && st.lastPos === h.pos ? st.stuck + 1 : 0;
  st.lastPos = h?.pos;
  if (st.stuck >= 3 && r() < 0.5 && rec.args.length > 0) {
    rec.args[int(r, rec.args.length)] = validKind(r);
    st.cur = rec;
    return rec;
  }
  const shapeOf = (e) => (typeof e === "number" ? K[e] : null);
  if (h && h.pos === "this" && rec.self !== undefined && !rec.self?.cls) {
    rec.self = validSelf(r, t);
  } else if (h && typeof h.pos === "number") {
    while (rec.args.length <= h.pos) rec.args.push(K.findIndex((k) => k.desc === "undefined"));
    const cur = rec.args[h.pos];
    if (h.wantOptions) rec.args[h.pos] = learnedOptionKeys.size > 0 && r() < 0.7 ? randomOptions(r, true) : K.findIndex((k) => k.desc === "{}");
    else if (h.sub && cur?.opt) {
      const key = h.sub.replace(/^\./, "").split(/[.[]/)[0];
      const opt = cur.opt.map(([k, v]) => [k, k === key ? validKind(r, h.filter) : v]);
      rec.args[h.pos] = { opt };
    } else if (h.sub && !h.sub.startsWith("[")) {
      // `other.translation`: something that has a `translation`.
      const field = h.sub.slice(1).split(/[.[]/)[0];
      rec.args[h.pos] = validKind(r, (k) => k.keys?.includes(field));
    }
    else if (h.sub && shapeOf(cur)?.len !== undefined) rec.args[h.pos] = validKind(r, (k) => k.len === shapeOf(cur).len && k.t !== "num");
    else rec.args[h.pos] = validKind(r, h.filter ?? (shapeOf(cur) ? (k) => k.t === shapeOf(cur).t && k.len === shapeOf(cur).len : null));
  } else {
    // Nothing named (a core error such as "singular"): new content for one argument of the same shape, or a new `this`.
    if (rec.self !== undefined && !rec.self?.cls && (rec.args.length === 0 || r() < 0.25)) rec.self = validSelf(r, t);
    else if (rec.args.length > 0) {
      const i = int(r, rec.args.length);
      const s = shapeOf(rec.args[i]);
      rec.args[i] = validKind(r, s ? (k) => k.t === s.t && k.len === s.len : null);
    } else if (r() < 0.5) rec.args.push(validKind(r));
  }
  st.cur = rec;
  return rec;
}

/** A successful argument list with one or two things made hostile. */
function mutate(r, t, base) {
  const rec = { self: base.self, args: [...base.args] };
  const rounds = 1 + int(r, 2);
  for (let i = 0; i < rounds; i++) {
    const op = int(r, 7);
    if (op === 0 && rec.self !== undefined) {
      rec.self = hostileSelf(r, t);
    } else if (op === 1) {
      rec.args.push(anyKind(r));
    } else if (op === 2 && rec.args.length > 0) {
      rec.args.pop();
    } else if (rec.args.length > 0) {
      const j = int(r, rec.args.length);
      const cur = rec.args[j];
      const s = typeof cur === "number" ? K[cur] : null;
      if (cur?.opt) {
        const opt = cur.opt.map(([k, v]) => [k, r() < 0.5 ? anyKind(r) : v]);
        if (r() < 0.3 && learnedOptionKeys.size) opt.push([pick(r, [...learnedOptionKeys]), anyKind(r)]);
        rec.args[j] = { opt };
      } else if (op <= 4 && s && (s.len !== undefined || ["quat", "trs", "num", "str"].includes(s.t))) {
        // Same shape, hostile content: NaN or extreme entries, throwing or re-entrant getters, detached...
        const same = K.filter((k) => !k.broken && k.id !== s.id && (s.len !== undefined ? k.len === s.len : k.t === s.t));
        rec.args[j] = same.length ? pick(r, same).id : anyKind(r);
      } else {
        rec.args[j] = anyKind(r);
      }
    } else {
      rec.args.push(anyKind(r));
    }
  }
  return rec;
}

/** Redraws an argument whose value would make the call cost minutes or gigabytes (see COST_CAPS). */
function capCost(r, t, rec) {
  const c = t.cost;
  if (!c || rec.args.length <= c.arg) return rec;
  const e = rec.args[c.arg];
  if (typeof e === "number" && K[e].t === "num" && K[e].num > c.max) {
    rec.args[c.arg] = validKind(r, (k) => k.t === "num" && k.int && k.num >= 0 && k.num <= c.max);
  }
  return rec;
}

// ---------------------------------------------------------------------------------------------
// Running one call and checking what happened

const state = new Map(fuzzTargets.map((t) => [t.key, { corpus: [], cur: null, tries: 0, hint: null, calls: 0, returned: 0, threw: 0 }]));
const failures = [];
const infinities = new Map();
let calls = 0;

function show(e) {
  if (e instanceof Error) return `${e.constructor?.name ?? "Error"}: ${String(e.message).slice(0, 300)}`;
  try {
    return `a non-Error ${typeof e} ${String(e).slice(0, 100)}`;
  } catch {
    return `a non-Error ${typeof e}`;
  }
}

/**
 * Getters of exported classes: reading a property of an argument (`length` of a freed
 * TransformPool passed as an array) runs them, and their errors name them, not the callee.
 */
const GETTERS = targets.filter((t) => t.kind === "getter").map((t) => t.key);
const longMessages = new Map();

/** The problem with a thrown value, or null when it is an acceptable error. */
function badThrow(e, t) {
  if (e instanceof FuzzSentinel) return null;
  if (e instanceof Error && String(e.message).length > 10000 && !longMessages.has(t.key)) longMessages.set(t.key, String(e.message).length);
  if (e instanceof Error && !(e instanceof WebAssembly.RuntimeError) && GETTERS.some((g) => String(e.message).startsWith(`${g}:`))) return null;
  if (e instanceof WebAssembly.RuntimeError) return { cat: "wasm trap", what: `WebAssembly.RuntimeError (a trap): ${e.message}` };
  if (!(e instanceof Error)) return { cat: "non-Error throw", what: `threw ${show(e)}` };
  const msg = String(e.message);
  if (!t.names.some((n) => msg.startsWith(`${n}:`) || msg.includes(n))) {
    return { cat: "error does not name the function", what: `${show(e)} (expected the message to name ${t.names.map((n) => `"${n}"`).join(" or ")})` };
  }
  return null;
}

/** The values of an object's own data properties (getters are not run: they may be hostile). */
function dataValues(v) {
  const out = [];
  for (const [k, d] of Object.entries(Object.getOwnPropertyDescriptors(v))) if ("value" in d && d.enumerable) out.push([k, d.value]);
  return out;
}

/** The path of the first NaN in a result (numbers, arrays, typed arrays, plain objects, instances). */
function findNaN(v, path = "result", seen = new Set(), depth = 0, budget = { n: 2e6 }) {
  if (typeof v === "number") return Number.isNaN(v) ? path : null;
  if (v === null || typeof v !== "object" || seen.has(v) || depth > 5 || budget.n <= 0) return null;
  seen.add(v);
  if (ArrayBuffer.isView(v)) {
    if (!(v instanceof Float32Array || v instanceof Float64Array)) return null;
    budget.n -= v.length;
    const i = v.findIndex(Number.isNaN);
    return i >= 0 ? `${path}[${i}]` : null;
  }
  const proto = Object.getPrototypeOf(v);
  const C = classOf(v);
  if (!(Array.isArray(v) || proto === Object.prototype || proto === null || C)) return null;
  for (const [k, x] of dataValues(v)) {
    const p = findNaN(x, `${path}.${k}`, seen, depth + 1, budget);
    if (p) return p;
  }
  if (C && isResourceClass(C)) {
    // Getters of a live resource (e.g. the views of a TransformPool).
    for (const [k, d] of Object.entries(Object.getOwnPropertyDescriptors(C.prototype))) {
      if (!d.get) continue;
      let x;
      try {
        x = d.get.call(v);
      } catch {
        continue;
      }
      const p = findNaN(x, `${path}.${k}`, seen, depth + 1, budget);
      if (p) return p;
    }
  }
  return null;
}
function hasInfinity(v, seen = new Set(), depth = 0) {
  if (typeof v === "number") return v === Infinity || v === -Infinity;
  if (v === null || typeof v !== "object" || seen.has(v) || depth > 4) return false;
  seen.add(v);
  if (ArrayBuffer.isView(v)) return (v instanceof Float32Array || v instanceof Float64Array) && v.some((x) => x === Infinity || x === -Infinity);
  const proto = Object.getPrototypeOf(v);
  if (!(Array.isArray(v) || proto === Object.prototype || classOf(v))) return false;
  return dataValues(v).some(([, x]) => hasInfinity(x, seen, depth + 1));
}

function cleanup(ctx, result) {
  const problems = [];
  const all = [...ctx.resources, ...ctx.extra];
  const seen = new Set();
  const collect = (v, depth) => {
    if (v === null || typeof v !== "object" || seen.has(v) || depth > 2) return;
    seen.add(v);
    try {
      const C = classOf(v);
      // Only what the call made: an argument handed back (a copy of an instance, say) is not ours to free.
      if (C && isResourceClass(C) && !ctx.made.has(v)) all.push(v);
      if (Array.isArray(v) || Object.getPrototypeOf(v) === Object.prototype) dataValues(v).forEach(([, x]) => collect(x, depth + 1));
    } catch {
      // a hostile object handed back: it holds nothing nodrift made
    }
  };
  collect(result, 0);
  for (const r of all) {
    const e = freeIt(r);
    if (e) problems.push(`free() threw ${show(e)}`);
  }
  return problems;
}

async function settle(p) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(Object.assign(new Error("fuzz: the promise did not settle"), { fuzzTimeout: true })), PROMISE_TIMEOUT_MS);
  });
  try {
    return await Promise.race([p, timeout]);
  } finally {
    clearTimeout(timer);
  }
}

function record(cat, t, callNo, callDesc, what) {
  failures.push({ cat, fn: t ? t.key : "-", call: callNo, desc: callDesc, what });
}

async function execute(t, rec) {
  const callNo = ++calls;
  const st = state.get(t.key);
  st.calls++;
  const ctx = newCtx();
  const desc = describeCall(t, rec);
  let self;
  let args;
  try {
    self = rec.self === undefined ? undefined : materialize(rec.self, ctx);
    args = rec.args.map((e) => materialize(e, ctx));
  } catch (e) {
    cleanup(ctx, undefined);
    if (e instanceof WebAssembly.RuntimeError) record("wasm trap", t, callNo, desc, `making the arguments (nodrift constructors, views) trapped: ${show(e)}`);
    else record("fuzz harness", t, callNo, desc, `could not make the arguments: ${show(e)}`);
    return { threw: true, error: e };
  }
  const clean = (rec.self === undefined || entryClean(rec.self)) && rec.args.every(entryClean);
  let threw = false;
  let error;
  let result;
  try {
    switch (t.kind) {
      case "ctor":
        result = Reflect.construct(t.C, args);
        break;
      case "getter":
        result = Reflect.apply(t.fn, self, []);
        break;
      case "setter":
        result = Reflect.apply(t.fn, self, args.slice(0, 1));
        break;
      default:
        result = Reflect.apply(t.fn, self, args);
    }
    if (result instanceof Promise) result = await settle(result);
  } catch (e) {
    threw = true;
    error = e;
  }
  if (threw) {
    st.threw++;
    if (error?.fuzzTimeout) record("promise never settled", t, callNo, desc, error.message);
    else {
      const bad = badThrow(error, t);
      if (bad) record(bad.cat, t, callNo, desc, bad.what);
    }
  } else {
    st.returned++;
    if (clean && !NAN_DOCUMENTED[t.key]) {
      let where = null;
      let inf = false;
      try {
        where = findNaN(result);
        inf = !where && hasInfinity(result);
      } catch (e) {
        // A hostile object handed back (e.g. `out`) whose traps throw: nothing nodrift made.
        if (!(e instanceof FuzzSentinel)) throw e;
      }
      if (where) record("NaN from finite input", t, callNo, desc, `returned NaN at ${where}`);
      else if (inf) {
        const list_ = infinities.get(t.key) ?? [];
        if (list_.length < 2) list_.push(desc);
        infinities.set(t.key, list_);
      }
    }
  }
  for (const f of ctx.nestedFailures) record("wasm trap", t, callNo, desc, f);
  for (const p of cleanup(ctx, threw ? undefined : result)) record("free failed", t, callNo, desc, p);
  return { threw, error, result };
}

/** Known answers: the module still computes correctly. Returns what is wrong ([] if nothing). */
function knownAnswers() {
  const wrong = [];
  const check = (what, f) => {
    try {
      const r = f();
      if (r !== true) wrong.push(`${what}: ${r}`);
    } catch (e) {
      wrong.push(`${what}: threw ${show(e)}`);
    }
  };
  const near = (a, b, tol) => a.length === b.length && Array.from(a).every((x, i) => Math.abs(x - b[i]) <= tol * Math.max(1, Math.abs(b[i])));
  check("Quat.fromAxisAngle(0, 0, 1, PI / 2).rotateVec3(1, 0, 0) = [0, 1, 0]", () => {
    const v = nd.Quat.fromAxisAngle(0, 0, 1, Math.PI / 2).rotateVec3(1, 0, 0);
    return near(v, [0, 1, 0], 1e-6) || `got [${list(v)}]`;
  });
  check("composeTrs(t [1, 2, 3], r 90 deg about Z, s [2, 3, 4])", () => {
    const out = new F32(16);
    nd.composeTrs(out, [1, 2, 3], [0, 0, Math.SQRT1_2, Math.SQRT1_2], [2, 3, 4]);
    const expected = [0, 2, 0, 0, -3, 0, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1];
    return near(out, expected, 1e-6) || `got [${list(out)}]`;
  });
  check("new TransformPool(10).compose()", () => {
    const p = new nd.TransformPool(10);
    try {
      p.setTranslation(3, 1, 2, 3).compose();
      const m = p.matrices;
      const ok = near(m.subarray(0, 16), ID16, 0) && near(m.subarray(48, 64), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1], 0);
      return ok || `matrices 0 and 3: [${list(m.subarray(0, 16))}] [${list(m.subarray(48, 64))}]`;
    } finally {
      p.free();
    }
  });
  check("the wasm heap still allocates and frees (pools of 0, 1, 2, 4, 10, 17 and 1000)", () => {
    const pools = [0, 1, 2, 4, 10, 17, 1000].map((n) => new nd.TransformPool(n));
    for (const p of pools.reverse()) p.free();
    return true;
  });
  return wrong;
}

// ---------------------------------------------------------------------------------------------
// The tests

const memoryAtStart = memory.buffer.byteLength;
const memoryJumps = [];
let runtimeMs = 0;
let fuzzDone = false;

test("fuzz: every export, static and prototype method and getter is callable", () => {
  const counts = {};
  for (const t of targets) counts[t.kind] = (counts[t.kind] ?? 0) + 1;
  console.log(`fuzz: ${targets.length} functions covered (${Object.entries(counts).map(([k, n]) => `${n} ${k}`).join(", ")}) from ${exportNames.length} exports`);
  if (dropped.length) console.log(`fuzz: catalog kinds that could not be made: ${dropped.join("; ")}`);
  assert.ok(targets.length > 0, "found nothing to call");
  assert.deepEqual(uncallable, [], "exports or members the fuzz cannot call");
});

test(`fuzz: hostile calls (seed ${SEED}) return or throw an Error naming the function; no trap, no NaN from finite input`, async () => {
  const started = performance.now();
  const order = [...fuzzTargets].sort((a, b) => (a.key < b.key ? -1 : 1));
  let lastMemory = memory.buffer.byteLength;
  let broken = 0;
  outer: for (let round = 0; round < CALLS_PER_FUNCTION; round++) {
    for (const t of order) {
      const st = state.get(t.key);
      const r = rng(SEED ^ Math.imul(calls + 1, 0x85ebca6b));
      const mode = st.corpus.length === 0 ? (r() < 0.6 ? "search" : "random") : pick(r, ["random", "search", "mutate", "mutate", "mutate"]);
      const rec = capCost(r, t, mode === "search" ? searchStep(r, t, st) : mode === "mutate" ? mutate(r, t, pick(r, st.corpus)) : randomRecipe(r, t));
      const callNo = calls + 1;
      const out = await execute(t, rec);
      if (process.env.NODRIFT_FUZZ_TRACE === t.key) console.log(`${mode} ${out.threw ? show(out.error) : "returned"} <- ${describeCall(t, rec).slice(0, 300)}`);
      if (mode === "search") {
        if (!out.threw) {
          if (st.corpus.length < 16 && !st.corpus.some((c) => JSON.stringify(c) === JSON.stringify(rec))) st.corpus.push(rec);
          st.cur = null;
        } else st.hint = out.error instanceof Error && !(out.error instanceof FuzzSentinel) ? hintOf(String(out.error.message), t) : null;
        if (process.env.NODRIFT_FUZZ_TRACE === t.key) console.log("  hint", st.hint && { ...st.hint, filter: String(st.hint.filter) }, t.params);
      } else if (!out.threw && st.corpus.length < 16 && mode === "random" && !st.corpus.some((c) => JSON.stringify(c) === JSON.stringify(rec))) {
        st.corpus.push(rec);
      }
      // After every call: the module still computes known answers; memory did not jump.
      const wrong = knownAnswers();
      if (wrong.length > 0) {
        record("module broken", t, callNo, describeCall(t, rec), `right after this call the known answers fail: ${wrong.join("; ")}`);
        if (++broken >= 3) {
          record("module broken", null, callNo, "-", "stopped the fuzz after 3 calls that left the module broken");
          break outer;
        }
      }
      const now = memory.buffer.byteLength;
      if (now - lastMemory > 8 * 2 ** 20) memoryJumps.push(`+${((now - lastMemory) / 2 ** 20).toFixed(1)} MiB at call #${callNo} ${t.key}: ${describeCall(t, rec)}`);
      lastMemory = now;
      if (calls % REPORT_EVERY === 0) {
        const grown = (now - memoryAtStart) / 2 ** 20;
        if (now - memoryAtStart > MEMORY_BOUND) record("memory growth", t, callNo, "-", `wasm memory grew by ${grown.toFixed(1)} MiB after ${calls} calls`);
      }
    }
  }
  runtimeMs = performance.now() - started;
  fuzzDone = true;

  const reached = [...state.entries()].filter(([, s]) => s.returned > 0).map(([k]) => k);
  const never = [...state.keys()].filter((k) => !reached.includes(k));
  console.log(`fuzz: seed ${SEED}: ${calls} calls to ${fuzzTargets.length} functions in ${(runtimeMs / 1000).toFixed(2)} s; ${reached.length} of them returned normally at least once${never.length ? ` (never: ${never.join(", ")})` : ""}`);
  console.log(`fuzz: wasm memory ${(memoryAtStart / 2 ** 20).toFixed(2)} MiB -> ${(memory.buffer.byteLength / 2 ** 20).toFixed(2)} MiB (+${((memory.buffer.byteLength - memoryAtStart) / 2 ** 20).toFixed(2)} MiB)`);
  if (memoryJumps.length) console.log(`fuzz: memory jumps over 8 MiB in one call:\n  ${memoryJumps.join("\n  ")}`);
  if (longMessages.size) console.log(`fuzz: (not a failure) error messages over 10000 characters (a long string argument echoed): ${[...longMessages].map(([k, n]) => `${k} (${n})`).join(", ")}`);
  if (infinities.size) {
    console.log(`fuzz: (not a failure) infinities returned from finite input by ${infinities.size} functions, e.g.:`);
    for (const [k, v] of infinities) console.log(`  ${k}: ${v[0]}`);
  }
  assert.equal(failures.length, 0, report());
});

test("after the fuzz the module still computes known answers and wasm memory stayed bounded", () => {
  assert.ok(fuzzDone, "the fuzz did not run to the end");
  assert.deepEqual(knownAnswers(), []);
  const grown = memory.buffer.byteLength - memoryAtStart;
  console.log(`fuzz: wasm memory grew by ${(grown / 2 ** 20).toFixed(2)} MiB in total (bound ${MEMORY_BOUND / 2 ** 20} MiB)`);
  assert.ok(grown <= MEMORY_BOUND, `wasm memory grew by ${(grown / 2 ** 20).toFixed(1)} MiB (> ${MEMORY_BOUND / 2 ** 20} MiB)`);
});

test("the largest documented pool, TransformPool(2**24), allocates, frees and allocates again without growing twice", () => {
  if (!nd.TransformPool) return;
  let p = new nd.TransformPool(2 ** 24);
  p.compose();
  p.free();
  const after = memory.buffer.byteLength;
  p = new nd.TransformPool(2 ** 24);
  p.free();
  assert.equal(memory.buffer.byteLength, after, "the second pool of 2^24 reused the memory of the first");
  assert.deepEqual(knownAnswers(), []);
});

/** A short name for why an error message does not name its function, to group the failures. */
function causeOf(f) {
  if (f.cat !== "error does not name the function") return "";
  const w = f.what;
  if (/Cannot (read|set) propert(y|ies) of (null|undefined)|is not a function|Cannot convert undefined or null|Cannot create property/.test(w)) return "the engine's TypeError for a wrong `this`";
  if (/only a getter|read only property|not extensible|Cannot assign|Cannot add property/.test(w)) return "the engine's TypeError for a read-only `out`";
  if (/detached ArrayBuffer/.test(w)) return "the engine's TypeError for a detached typed array";
  if (/to a BigInt|BigInt value/.test(w)) return "the engine's TypeError for a BigInt64Array";
  const other = targets.find((t) => t.names.some((n) => w.includes(`: ${n}:`) || w.startsWith(`Error: ${n}:`) || w.includes(` ${n}: `)));
  if (other) return `the message names ${other.names[0]} (called inside)`;
  return "other";
}

/** The failures, grouped by problem and function, with one reproducible example each. */
function report() {
  const groups = new Map();
  for (const f of failures) {
    const cause = causeOf(f);
    const key = `${f.cat} | ${cause} | ${f.fn}`;
    const g = groups.get(key) ?? { ...f, cause, n: 0 };
    g.n++;
    groups.set(key, g);
  }
  const lines = [...groups.values()]
    .sort((a, b) => (`${a.cat}${a.cause}${a.fn}` < `${b.cat}${b.cause}${b.fn}` ? -1 : 1))
    .map((g) => `- [${g.cat}${g.cause ? `: ${g.cause}` : ""}] ${g.fn} (${g.n}x; first at call #${g.call}, seed ${SEED})\n    call: ${g.desc.length > 600 ? `${g.desc.slice(0, 600)}...` : g.desc}\n    what: ${g.what}`);
  return `${failures.length} failures in ${groups.size} groups (reproduce: NODRIFT_FUZZ_SEED=${SEED} NODRIFT_FUZZ_CALLS=${CALLS_PER_FUNCTION} node --test tests/js/fuzz.test.mjs):\n${lines.join("\n")}`;
}
