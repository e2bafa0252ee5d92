// Finite inputs near the ends of f32 (3e38, denormals): every call gives finite numbers that
// match an f64 reference, or throws an Error with a code (OUT_OF_RANGE when the exact result
// does not fit in f32). Never a silent NaN or Infinity.
//
// The `todo` tests are bugs found while porting the tests to the new JS layer, reported to the
// owner of crates/: each names the function and the input that gives a non-finite result.
import assert from "node:assert/strict";
import { test } from "node:test";
import init, {
  DriftSimulator, Quat, Trs, composeTrs, decomposePolar, mulQuats, quantizeScale, rotateVec3s, scaleOf,
  setRotationQuantized, slerpQuats, normalizeQuats,
} from "nodrift";
import { mat3Ref, maxDiff, finiteOrError } from "./helpers.mjs";

await init();

const F32_MAX = 3.4028234663852886e38;
const allFinite = (values) => Array.from(values).every(Number.isFinite);
const flat = (r) => (r instanceof Quat ? [r.x, r.y, r.z, r.w] : r instanceof Trs ? Object.values(r.toJSON()).flat() : typeof r === "number" ? [r] : Array.from(r));


/** The rotation of `v` by the unit quaternion `q` in f64. */
function rotateRef(q, v) {
  const m = mat3Ref(q);
  return [0, 1, 2].map((i) => m[i] * v[0] + m[3 + i] * v[1] + m[6 + i] * v[2]);
}

test("rotations of vectors near f32::MAX whose result fits in f32 are finite and right", () => {
  const cases = [
    [Quat.identity(), [3e38, -3e38, 3e38]],
    [Quat.fromAxisAngle(0, 0, 1, Math.PI / 2), [3e38, 0, 0]],
    [Quat.fromAxisAngle(1, 0, 0, 3), [0, 0, 3e38]],
    [Quat.fromAxisAngle(0, 1, 0, 3), [2e38, 0, 0]],
  ];
  for (const [q, v] of cases) {
    const want = rotateRef([q.x, q.y, q.z, q.w], v);
    for (const [name, got] of [
      ["Quat.rotateVec3", q.rotateVec3(v)],
      ["rotateVec3s", rotateVec3s(new Float32Array(3), q.toArray(), v)],
      ["Trs.transformVector", Trs.fromParts([0, 0, 0], q, [1, 1, 1]).transformVector(v)],
    ]) {
      assert.ok(allFinite(got) && maxDiff(got, want) <= 1e-6 * 3e38, `${name}(${q}, ${v}): ${Array.from(got)} vs ${want}`);
    }
  }
});

test("Quat.rotateVec3 of a unit quaternion and a vector whose rotation fits in f32 is finite", () => {
  const q = new Quat(0, 0.9486833, 0.3162278, 0); // unit, to f32 rounding
  const v = [0, 1e38, 3e38]; // |v| = 3.16e38 < f32::MAX: every component of the result fits
  const want = rotateRef([q.x, q.y, q.z, q.w], v); // about [0, 2.6e38, -1.8e38]
  for (const [name, run] of [
    ["Quat.rotateVec3", () => q.rotateVec3(v)],
    ["Trs.transformVector", () => Trs.fromParts([0, 0, 0], q, [1, 1, 1]).transformVector(v)],
  ]) {
    const got = run();
    assert.ok(allFinite(got) && maxDiff(got, want) <= 1e-6 * 3.2e38, `${name}: ${Array.from(got)}, expected ${want}`);
  }
});

test("Quat.rotateVec3 whose exact result exceeds f32::MAX throws OUT_OF_RANGE (as Trs.transformPoint does), not Infinity", () => {
  const q = Quat.fromAxisAngle(0, 0, 1, 0.7);
  const v = [3e38, 3e38, 3e38]; // y of the result is 3e38 (sin 0.7 + cos 0.7) = 4.2e38
  assert.throws(() => Trs.fromParts([0, 0, 0], q, [1, 1, 1]).transformPoint(v), (e) => e.code === "OUT_OF_RANGE");
  let got = null;
  assert.throws(() => {
    got = q.rotateVec3(v);
  }, (e) => e.code === "OUT_OF_RANGE", "did not throw");
  assert.equal(got, null, `returned ${got && Array.from(got)}`);
});

test("Trs.inverse gives the translation Trs.inverseMatrix gives (finite), for a translation near f32::MAX", () => {
  const trs = Trs.fromParts([0, 3e38, 3e38], Quat.fromAxisAngle(1, 0, 0, 0.3), [2, 2, 2]);
  const m = trs.inverseMatrix();
  assert.ok(allFinite(m), "inverseMatrix is finite");
  const inv = trs.inverse();
  assert.ok(allFinite(inv.translation), `Trs.inverse().translation = ${Array.from(inv.translation)}, inverseMatrix has ${Array.from(m.subarray(12, 15))}`);
  assert.ok(maxDiff(inv.translation, m.subarray(12, 15)) <= 1e-6 * 2e38);
});

test("Trs.mul of finite transforms is finite or throws, as Trs.mulMatrix of the same throws", () => {
  const a = Trs.fromParts([0, 0, -1], new Quat(1, 1, 3e38, 1e-40), [0.5, 0.5, 0.5]);
  const b = Trs.fromParts([1.7, 0, 0], new Quat(0, 0.5, 1, 1), [3e38, 1, 1]);
  assert.throws(() => a.mulMatrix(b), (e) => e.code === "OUT_OF_RANGE");
  finiteOrError(() => a.mul(b), "Trs.mul");
  finiteOrError(() => a.tryMul(b) ?? Trs.identity(), "Trs.tryMul");
});

test("scaleOf a column longer than f32::MAX throws OUT_OF_RANGE (as decomposePolar does), not Infinity", () => {
  const m = [3e38, 3e38, 3e38, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  assert.throws(() => decomposePolar(m), (e) => e.code === "OUT_OF_RANGE");
  finiteOrError(() => scaleOf(m), "scaleOf");
  assert.ok(allFinite(scaleOf([F32_MAX, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])), "a column of length f32::MAX fits");
});

test("quantizeScale and the quantized_scale strategy never give Infinity or NaN from finite input", () => {
  const q = Quat.fromAxisAngle(0, 0, 1, 0.1);
  // The grid is applied in f64, so a large scale on a fine grid (or a tiny grid) snaps exactly.
  finiteOrError(() => setRotationQuantized(Trs.fromParts([0, 0, 0], Quat.identity(), [1e38, 1, 1]).toMat4(), q, 1 / 1024), "setRotationQuantized");
  for (const [scale, grid] of [[[1e38, 1, 1], 1 / 1024], [[1, -3e38, 1], 0.5], [[1.7, 1, 1], 1e-40], [[1.7, 1, 1], 1e-45]]) {
    finiteOrError(() => quantizeScale(scale, grid), `quantizeScale(${scale}, ${grid})`);
  }
  for (const options of [{ scale: 1e38 }, { quantizeGrid: 1e-40 }, { scale: [3e38, 1, -1] }]) {
    let sim;
    try {
      sim = new DriftSimulator(options);
    } catch (e) {
      assert.ok(typeof e.code === "string", String(e));
      continue; // refusing the options is fine
    }
    sim.step(10);
    const r = sim.result("quantized_scale");
    const values = [r.scaleError, r.maxScaleError, ...r.scale, ...r.initialScale, ...r.matrix];
    sim.free();
    assert.ok(allFinite(values), `${JSON.stringify(options)}: quantized_scale gives ${values}`);
  }
});

