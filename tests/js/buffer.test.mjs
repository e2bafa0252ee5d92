// F32Buffer: arrays in wasm memory, and batch calls that run on them with no copies.
import assert from "node:assert/strict";
import { test } from "node:test";
import init, { F32Buffer, TransformPool, composeTrs, mulQuats, normalizeQuats, slerpQuats, transformPoints } from "../../dist/nodrift.js";
import { qmul, qnormalize, randomQuat, rng } from "./helpers.mjs";

const { memory } = await init();

function fill(buf, values) {
  buf.array.set(values);
  return buf;
}

test("batch calls on F32Buffers give what they give on Float32Arrays, in place", () => {
  const r = rng(3);
  const n = 3000; // several staging chunks
  const qa = Array.from({ length: n }, () => randomQuat(r)).flat();
  const qb = Array.from({ length: n }, () => randomQuat(r)).flat();
  const a = fill(new F32Buffer(4 * n), qa);
  const b = fill(new F32Buffer(4 * n), qb);
  const out = new F32Buffer(4 * n);
  const plain = new Float32Array(4 * n);
  assert.equal(mulQuats(out, a, b), out, "returns `out`");
  mulQuats(plain, new Float32Array(qa), new Float32Array(qb));
  assert.deepEqual(Array.from(out.array), Array.from(plain), "zero-copy equals the copying path, bit for bit");
  for (let i = 0; i < n; i += 499) {
    const want = qnormalize(qmul(qa.slice(4 * i, 4 * i + 4), qb.slice(4 * i, 4 * i + 4)));
    const got = Array.from(out.array.subarray(4 * i, 4 * i + 4));
    assert.ok(got.every((v, k) => Math.abs(v - want[k]) < 1e-6), `element ${i}`);
  }
  // Mixed arguments (a buffer and a plain array) take the copying path, same answer.
  const mixed = new Float32Array(4 * n);
  mulQuats(mixed, a, qb);
  assert.deepEqual(Array.from(mixed), Array.from(plain));
  // `out` may be an input: then it is computed through the staging area, still in place.
  mulQuats(a, a, b);
  assert.deepEqual(Array.from(a.array), Array.from(plain));
  for (const x of [a, b, out]) x.free();
});

test("composeTrs and transformPoints on buffers; lengths checked like any array", () => {
  const t = fill(new F32Buffer(6), [1, 2, 3, 4, 5, 6]);
  const q = fill(new F32Buffer(8), [0, 0, 0, 1, 0, 0, 0, 1]);
  const s = fill(new F32Buffer(6), [1, 1, 1, 2, 2, 2]);
  const m = new F32Buffer(32);
  composeTrs(m, t, q, s);
  assert.deepEqual(Array.from(m.array.subarray(16)), [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 4, 5, 6, 1]);
  const p = fill(new F32Buffer(3), [1, 1, 1]);
  const o = new F32Buffer(3);
  transformPoints(o, fill(new F32Buffer(16), m.array.subarray(16)), p);
  assert.deepEqual(Array.from(o.array), [6, 7, 8]);
  assert.throws(() => composeTrs(new F32Buffer(16), t, q, s), (e) => e.code === "WRONG_LENGTH" && /^composeTrs: `out` has length 16, expected 32$/.test(e.message));
  for (const x of [t, q, s, m, p, o]) x.free();
});

test("a value error leaves an F32Buffer `out` untouched", () => {
  const a = fill(new F32Buffer(8), [0, 0, 0, 1, 0, 0, 0, 0]);
  const b = fill(new F32Buffer(8), [0, 0, 0, 1, 0, 0, 0, 1]);
  const out = fill(new F32Buffer(8), [7, 7, 7, 7, 7, 7, 7, 7]);
  assert.throws(() => slerpQuats(out, a, b, 0.5), (e) => e.code === "ZERO_LENGTH");
  assert.throws(() => normalizeQuats(out, a), (e) => e.code === "ZERO_LENGTH");
  assert.deepEqual(Array.from(out.array), [7, 7, 7, 7, 7, 7, 7, 7]);
  for (const x of [a, b, out]) x.free();
});

test("F32Buffer is a safe handle: brand-checked, free() detaches its views, use after free throws", () => {
  const buf = fill(new F32Buffer(4), [1, 2, 3, 4]);
  assert.equal(buf.length, 4);
  const view = buf.array;
  const copy = Object.assign(Object.create(F32Buffer.prototype), buf);
  assert.throws(() => copy.array, TypeError);
  assert.throws(() => F32Buffer.prototype.free.call(new TransformPool(1)), TypeError);
  // A copy is not a buffer: the batch functions read it as an array-like (it has no length).
  assert.throws(() => mulQuats(new Float32Array(4), copy, [0, 0, 0, 1]), TypeError);
  buf.free();
  buf.free();
  assert.equal(view.length, 0, "views of a freed buffer are detached, so stale writes cannot reach reused memory");
  assert.throws(() => buf.array, (e) => e.code === "FREED");
  assert.throws(() => mulQuats(buf, [0, 0, 0, 1], [0, 0, 0, 1]), (e) => e.code === "FREED" && /^mulQuats: `out`/.test(e.message));
  assert.throws(() => new F32Buffer(-1), RangeError);
  assert.throws(() => new F32Buffer("4"), TypeError);
});

test("a batch call on buffers neither allocates nor grows memory", () => {
  const n = 100000;
  const a = new F32Buffer(4 * n);
  const b = new F32Buffer(4 * n);
  const out = new F32Buffer(4 * n);
  a.array.fill(0.5);
  b.array.fill(0.5);
  mulQuats(out, a, b);
  const bytes = memory.buffer.byteLength;
  for (let i = 0; i < 20; i++) mulQuats(out, a, b);
  assert.equal(memory.buffer.byteLength, bytes);
  for (const x of [a, b, out]) x.free();
});
