// The value classes since their small operations run in JS (crates/nodrift-wasm/js/kernels.js):
// results into arrays, bad `out` lengths, bounded messages, and user code that calls back
// into nodrift while its arguments are read. (Their bits: tests/js/twins.test.mjs.)
import assert from "node:assert/strict";
import { test } from "node:test";
import init, { DriftSimulator, Quat, Trs } from "../../dist/nodrift.js";

await init();

test("an array or typed array as `out` of a Quat method is filled as [x, y, z, w]", () => {
  const q = Quat.fromAxisAngle(1, 2, 3, 0.7);
  const r = Quat.fromAxisAngle(0, 1, 0, -0.4);
  const want = q.mul(r);
  for (const out of [[0, 0, 0, 0], new Float32Array(4), new Float64Array(4)]) {
    assert.equal(q.mul(r, out), out);
    assert.deepEqual(Array.from(out), [want.x, want.y, want.z, want.w]);
    assert.equal(out.x, undefined, "no x y z w properties on an array");
  }
  const c = q.conjugate([9, 9, 9, 9]);
  assert.deepEqual(c, [-q.x, -q.y, -q.z, q.w]);
  assert.deepEqual(Array.from(Quat.fromEuler(0.1, 0.2, 0.3, "ZYX", new Float32Array(4))), Quat.fromEuler(0.1, 0.2, 0.3, "ZYX").toJSON());
  assert.throws(() => q.mul(r, new Float32Array(3)), (e) => e.code === "WRONG_LENGTH");
  assert.throws(() => q.normalize([]), (e) => e.code === "WRONG_LENGTH");
});

test("an `out` whose length is NaN or fractional is rejected, and nothing is written", () => {
  const q = Quat.fromAxisAngle(1, 0, 0, 1);
  for (const length of [NaN, 15.5, -Infinity]) {
    const out = { length };
    assert.throws(() => q.toMat4(out), (e) => e.code === "WRONG_LENGTH");
    assert.deepEqual(Object.keys(out), ["length"]);
  }
});

test("messages quote at most a glimpse of what was passed", () => {
  const key = "k".repeat(2 ** 25);
  assert.throws(() => new DriftSimulator({ [key]: 1 }), (e) => e.message.length < 300 && /unknown option/.test(e.message));
  const q = Quat.identity();
  const out = { set x(_) { throw new Error("x".repeat(1e6)); } };
  assert.throws(() => q.mul(q, out), (e) => e instanceof TypeError && e.message.length < 300);
});

test("user code run while a Trs is read cannot change what is computed", () => {
  const a = Trs.fromParts([1, 2, 3], Quat.fromAxisAngle(0, 0, 1, 0.5), [2, 2, 2]);
  const b = Trs.fromParts([-1, 0.5, 4], Quat.fromAxisAngle(1, 1, 0, 0.3), [1, 3, 0.5]);
  const other = Trs.fromParts([7, 8, 9], Quat.fromAxisAngle(0, 1, 1, 2), [5, 5, 5]);
  const want = a.mul(b).toJSON();
  // b's fields call into nodrift (the same scratch buffers) while they are read.
  const hostile = {
    get translation() { other.toMat4(); other.mul(other); return [-1, 0.5, 4]; },
    get rotation() { other.inverse(); Quat.fromEuler(1, 2, 3, "XYZ").toEuler("ZYX"); return b.rotation; },
    get scale() { other.transformPoint(1, 2, 3); return { length: 3, get 0() { other.lerp(a, 0.3); return 1; }, 1: 3, 2: 0.5 }; },
  };
  assert.deepEqual(a.mul(hostile).toJSON(), want);
  assert.deepEqual(Array.from(a.mulMatrix(hostile)), Array.from(a.mulMatrix(b)));
  const p = { length: 3, get 0() { a.toMat4(); return 0.25; }, 1: -2, 2: 3 };
  assert.deepEqual(Array.from(a.transformPoint(p)), Array.from(a.transformPoint(0.25, -2, 3)));
});

test("Quat.fromAxisAngle writes into `out` when one is given", () => {
  const out = new Quat();
  assert.equal(Quat.fromAxisAngle(0, 0, 2, 1, out), out);
  assert.deepEqual(out.toJSON(), Quat.fromAxisAngle([0, 0, 2], 1).toJSON());
  assert.equal(Quat.fromAxisAngle([0, 0, 2], 1, out), out);
});
