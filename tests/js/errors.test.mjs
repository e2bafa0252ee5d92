// Bad input: every export throws an Error naming the problem and the argument, never a wasm
// trap (RuntimeError: unreachable), and the module keeps working afterwards.
import assert from "node:assert/strict";
import { test } from "node:test";
import * as nd from "nodrift";
import init, {
  DriftSimulator, Quat, TransformPool, Trs, composeTrs, decompose, decomposePolar, eulerToQuats, mulMat4s,
  mulQuats, normalizeQuats, orthogonalityError, orthonormalizeGramSchmidt, quantizeScale, quatsToEuler,
  rotateVec3s, scaleOf, setRotationAndScale, setRotationNaive, setRotationQuantized, slerpQuats, slerpQuatsEach,
  transformPoints,
} from "nodrift";
import { assertThrowsNamed as throws } from "./helpers.mjs";

await init();
const I = () => Quat.identity();
const M = () => new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const singular = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]);
const projective = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1]);
const sheared = new Float32Array([1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const mirror = new Float32Array([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

/** Works after every error: a small computation through several exports. */
function stillWorks() {
  const q = Quat.fromEuler(0.1, 0.2, 0.3, "XYZ");
  const out = new Float32Array(16);
  composeTrs(out, [1, 2, 3], q.toArray(), [1, 1, 1]);
  assert.equal(out[12], 1);
  assert.ok(Math.abs(q.toEuler("XYZ")[2] - 0.3) < 1e-6);
}

test("each bad input gets an Error whose message names the problem and the argument", () => {
  const cases = [
    // Quat construction
    [() => new Quat(NaN, 0, 0, 1), /^new Quat: `x` contains NaN or infinity$/],
    [() => new Quat(0, 0, 0, Infinity), /`w` contains NaN/],
    [() => Quat.fromArray([1, 2, 3]), /^Quat\.fromArray: `array` has length 3, expected 4$/],
    [() => Quat.fromAxisAngle(0, 0, 0, 1), /^Quat\.fromAxisAngle: `axis` has zero length/],
    [() => Quat.fromAxisAngle(0, 1, 0, NaN), /`angle` contains NaN/],
    [() => Quat.fromEuler(0, 0, 0, "XYQ"), /^Quat\.fromEuler: unknown Euler order "XYQ": expected one of XYZ/],
    [() => Quat.fromEuler(0, 0, 0, "XXY"), /unknown Euler order "XXY"/],
    [() => Quat.fromEuler(0, 0, 0, 5), /^Quat\.fromEuler: `order` must be an Euler order string like "XYZ" or "ZYX-ext", got 5$/],
    [() => Quat.fromEuler(0, 0, 0, null), /`order` must be an Euler order string .*got null/],
    [() => Quat.fromEuler(0, NaN, 0, "XYZ"), /`b` contains NaN/],
    [() => Quat.fromMat3(new Float32Array(16)), /^Quat\.fromMat3: `m` has length 16, expected 9$/],
    [() => Quat.fromMat3(new Float32Array(9)), /matrix is singular/],
    [() => Quat.fromMat4(mirror), /matrix is a reflection/],
    [() => Quat.fromMat4(projective), /matrix is projective/],
    [() => Quat.fromMat4(undefined), /^Quat\.fromMat4: `m` must be an array of 16 numbers, got undefined$/],
    [() => Quat.fromMat4("1,0,0"), /`m` must be an array of 16 numbers, got the string "1,0,0"/],
    [() => Quat.fromMat4(new BigInt64Array(16)), /`m` must be an array of 16 numbers, got an? BigInt64Array/],
    [() => Quat.fromMat4([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, "0", 1]), /`m\[14\]` must be a number, got the string "0"/],
    [() => Quat.fromRotationArc([0, 0, 0], [1, 0, 0]), /`from` has zero length/],
    [() => Quat.fromRotationArc([1, 0], [1, 0, 0]), /`from` has length 2, expected 3/],
    [() => Quat.lookRotation([0, 0, 1], [0, 0, 2]), /`up` is out of range/],
    [() => Quat.squad(I(), I(), I(), I(), NaN), /^Quat\.squad: `t` contains NaN/],
    [() => Quat.squad(I(), new Quat(0, 0, 0, 0), I(), I(), 0.5), /`q1` has zero length/],
    [() => Quat.squadTangent(I(), I(), {}), /^Quat\.squadTangent: `next` must be a Quat \(an object with numbers x, y, z, w\), got an? Object$/],
    // Quat methods
    [() => I().mul(null), /^Quat\.mul: `r` must be a Quat .*got null$/],
    [() => I().mul([0, 0, 0, 1]), /`r` must be a Quat .*got an? Array/],
    [() => I().hamilton({ x: 0, y: 0, z: 0, w: "1" }), /^Quat\.hamilton: `r` must be a Quat/],
    [() => new Quat(0, 0, 0, 0).normalize(), /^Quat\.normalize: `q` has zero length/],
    [() => new Quat(0, 0, 0, 0).inverse(), /^Quat\.inverse: `q` has zero length/],
    [() => new Quat(0, 0, 0, 0).mul(I()), /^Quat\.mul: `q` has zero length/],
    [() => I().mul(new Quat(0, 0, 0, 0)), /^Quat\.mul: `.*` has zero length/],
    [() => I().angleTo(new Quat(0, 0, 0, 0)), /`b` has zero length/],
    [() => I().rotateVec3(1, NaN, 0), /`v` contains NaN/],
    [() => I().toEuler("xyzw"), /unknown Euler order "xyzw"/],
    [() => new Quat(0, 0, 0, 0).toEuler("XYZ"), /`q` has zero length/],
    [() => I().isGimbalLocked("nope"), /unknown Euler order/],
    [() => new Quat(0, 0, 0, 0).toMat4(), /^Quat\.toMat4: `q` has zero length/],
    [() => new Quat(0, 0, 0, 0).toAxisAngle(), /`q` has zero length/],
    [() => I().slerp(I(), Infinity), /^Quat\.slerp: `t` contains NaN or infinity/],
    [() => I().nlerp(new Quat(0, 0, 0, 0), 0.5), /`b` has zero length/],
    [() => new Quat(0, 0, 0, 0).log(), /^Quat\.log: `q` has zero length/],
    [() => new Quat(0, 0, 0, 100).exp(), /^Quat\.exp: /],
    [() => I().pow(NaN), /`t` contains NaN/],
    [() => I().swingTwist(0, 0, 0), /`axis` has zero length/],
    // Trs
    [() => Trs.fromParts([0, 0], I(), [1, 1, 1]), /`translation` has length 2, expected 3/],
    [() => Trs.fromParts([0, 0, 0], I(), [1, NaN, 1]), /`scale\[1\]` contains NaN/],
    [() => Trs.fromMat4(singular), /^Trs\.fromMat4: matrix is singular \(determinant of the 3x3 part is 0e0\)/],
    [() => Trs.fromMat4(projective), /matrix is projective/],
    [() => Trs.fromMat4(sheared), /matrix has shear \(largest \|cos\| between axes is 4\.472136e-1\)/],
    [() => Trs.fromMat4(new Float32Array(15)), /`m` has length 15, expected 16/],
    [() => new Trs().setTranslation(NaN, 0, 0), /^Trs\.setTranslation: `translation\[0\]` contains NaN/],
    [() => new Trs().setScale(1, 1, Infinity), /^Trs\.setScale: `scale\[2\]` contains NaN/],
    [() => new Trs().setScale([1, 1]), /^Trs\.setScale: `scale` has length 2, expected 3$/],
    [() => new Trs().setRotation(Quat.prototype), /^Trs\.setRotation: `rotation` must be a Quat/],
    [() => new Trs().transformPoint(NaN, 0, 0), /`point` contains NaN/],
    [() => new Trs().lerp(new Trs(), NaN), /^Trs\.lerp: `t` contains NaN/],
    [() => Trs.fromParts([0, 0, 0], I(), [0, 1, 1]).inverse(), /^Trs\.inverse: matrix is singular/],
    [() => Trs.fromParts([0, 0, 0], I(), [2, 1, 1]).mul(Trs.fromParts([0, 0, 0], Quat.fromAxisAngle(0, 0, 1, 0.5), [1, 1, 1])), /^Trs\.mul: matrix has shear/],
    [() => decompose(sheared), /^decompose: matrix has shear/],
    [() => decomposePolar(singular), /^decomposePolar: matrix is singular/],
    // matrix strategies
    [() => setRotationNaive(new BigInt64Array(16), I()), /^setRotationNaive: `m` must be an array of 16 numbers/],
    [() => setRotationNaive(new Float32Array(9), I()), /`m` has length 9, expected 16/],
    [() => setRotationNaive(M(), "q"), /`rotation` must be a Quat .*got the string "q"/],
    [() => setRotationAndScale(M(), I(), 1, NaN, 1), /`scale` contains NaN/],
    [() => setRotationQuantized(M(), I(), 0), /^setRotationQuantized: `grid` is out of range: expected a finite number > 0$/],
    [() => orthonormalizeGramSchmidt(new Float32Array(16)), /matrix is singular/],
    [() => orthonormalizeGramSchmidt(new Float32Array(16).fill(NaN)), /`m` contains NaN/],
    [() => scaleOf([1, 2]), /^scaleOf: `m` has length 2, expected 16$/],
    [() => orthogonalityError(null), /^orthogonalityError: `m` must be an array of 16 numbers, got null$/],
    [() => quantizeScale([1, 1, 1], -1), /`grid` is out of range/],
    // drift simulator
    [() => new DriftSimulator({ bogus: 1 }), /unknown option `bogus`/],
    [() => new DriftSimulator({ scale: 0 }), /`options\.scale` is out of range/],
    [() => new DriftSimulator({ scale: [1, 2] }), /`options\.scale` has length 2, expected 3/],
    [() => new DriftSimulator({ scale: "big" }), /`options\.scale` must be an array of 3 numbers/],
    [() => new DriftSimulator(5), /`options` must be an object of options/],
    [() => new DriftSimulator({ axis: [0, 0, 0] }), /`options\.axis` has zero length/],
    [() => new DriftSimulator({ anglePerFrame: "fast" }), /`options\.anglePerFrame` must be a number/],
    [() => new DriftSimulator({ source: "other" }), /^new DriftSimulator: `options\.source` must be one of "fresh", "fresh_f64", "incremental", got the string "other"$/],
    [() => new DriftSimulator({ source: 0 }), /`options\.source` must be one of .*got 0/],
    [() => new DriftSimulator({ mantissaBits: 30 }), /`options\.mantissaBits` must be an integer from 0 to 23, got 30/],
    [() => new DriftSimulator({ quantizeGrid: 0 }), /`options\.quantizeGrid` is out of range/],
    [() => new DriftSimulator().step(1.5), /^DriftSimulator\.step: `frames` must be an integer from 0 to 9007199254740992, got 1\.5$/],
    [() => new DriftSimulator().step(-1), /`frames` must be an integer/],
    [() => new DriftSimulator().result("best"), /^DriftSimulator\.result: `strategy` must be one of "naive", "rotation_and_scale", "quantized_scale", "gram_schmidt", "trs", got the string "best"$/],
    [() => new DriftSimulator().series(3), /^DriftSimulator\.series: `strategy` must be one of .*got 3$/],
    // batch
    [() => composeTrs(new Float32Array(16), [0, 0, 0], [0, 0, 0, 1, 0], [1, 1, 1]), /^composeTrs: `rotations` is out of range: expected a length that is a multiple of 4/],
    [() => composeTrs(new Float32Array(15), [0, 0, 0], [0, 0, 0, 1], [1, 1, 1]), /^composeTrs: `out` has length 15, expected 16$/],
    [() => composeTrs(new Array(16), [0, 0, 0], [0, 0, 0, 1], [1, 1, 1]), /^composeTrs: `out` must be a Float32Array or an F32Buffer, got an? Array$/],
    [() => mulQuats(new Float32Array(4), [0, 0, 0, "1"], [0, 0, 0, 1]), /^mulQuats: `a\[3\]` must be a number, got the string "1"$/],
    [() => mulQuats(new Float32Array(4), new BigInt64Array(4), [0, 0, 0, 1]), /^mulQuats: `a` must be a Float32Array or an array of numbers/],
    [() => composeTrs(new Float32Array(16), [0, 0, 0], [0, 0, 0, 1]), /`scales` must be a Float32Array or an array of numbers, got undefined/],
    [() => mulQuats(new Float32Array(8), new Float32Array(8), new Float32Array(4)), /^mulQuats: `b` has length 4, expected 8$/],
    [() => mulMat4s(new Float32Array(16), new Float32Array(16), new Float32Array(15)), /`b` has length 15, expected 16/],
    [() => slerpQuats(new Float32Array(4), [0, 0, 0, 1], [0, 0, 0, 1], NaN), /^slerpQuats: `t` contains NaN/],
    [() => slerpQuats(new Float32Array(4), [0, 0, 0, 0], [0, 0, 0, 1], 0.5), /`a` has zero length/],
    [() => slerpQuatsEach(new Float32Array(8), new Float32Array(8), new Float32Array(8), [0.5]), /`t` has length 1, expected 2/],
    [() => transformPoints(new Float32Array(3), new Float32Array(12), [0, 0, 0]), /^transformPoints: `matrix` has length 12, expected 16$/],
    [() => transformPoints(new Float32Array(3), M(), [0, 0]), /`points` is out of range: expected a length that is a multiple of 3/],
    [() => rotateVec3s(new Float32Array(3), [0, 0, 0, 1], [0, 0, 0, 0]), /`vectors` has length 4, expected 3/],
    [() => eulerToQuats(new Float32Array(4), [0, 0, 0], "QQQ"), /^eulerToQuats: unknown Euler order "QQQ"/],
    [() => eulerToQuats(new Float32Array(4), [0, 0, 0, 0], "XYZ"), /`angles` is out of range/],
    [() => quatsToEuler(new Float32Array(3), [0, 0, 0, 0], "XYZ"), /^quatsToEuler: `q` has zero length/],
    [() => normalizeQuats(new Float32Array(4), [0, 0, 0, 0]), /^normalizeQuats: `quats` has zero length/],
    [() => normalizeQuats(new Float32Array(4), [NaN, 0, 0, 1]), /`quats` contains NaN/],
    // pool
    [() => new TransformPool(-1), /^new TransformPool: `capacity` must be an integer from 0 to 16777216, got -1$/],
    [() => new TransformPool(2 ** 30), /`capacity` must be an integer/],
    [() => new TransformPool(2).get(2), /^TransformPool\.get: `index` 2 is out of range for a pool of length 2$/],
    [() => new TransformPool(0).get(0), /^TransformPool\.get: `index` 0 is out of range for a pool of length 0$/],
    [() => new TransformPool(2).set(0.5, new Trs()), /^TransformPool\.set: `index` 0\.5 is out of range/],
    [() => new TransformPool(2).set(0, { translation: [0, 0, 0], rotation: I(), scale: [1, NaN, 1] }), /^TransformPool\.set: `trs` contains NaN/],
    [() => new TransformPool(2).setTranslation(0, [1, 2]), /`translation` has length 2, expected 3/],
  ];
  for (const [fn, pattern] of cases) {
    throws(fn, pattern);
    stillWorks();
  }
});

test("freed resources: every method and getter throws code FREED; values cannot be freed", () => {
  const pool = new TransformPool(2);
  const sim = new DriftSimulator();
  pool.free();
  sim.free();
  const uses = [
    ["TransformPool.compose", () => pool.compose()],
    ["TransformPool.normalizeRotations", () => pool.normalizeRotations()],
    ["TransformPool.length", () => pool.length],
    ["TransformPool.translations", () => pool.translations],
    ["TransformPool.rotations", () => pool.rotations],
    ["TransformPool.scales", () => pool.scales],
    ["TransformPool.matrices", () => pool.matrices],
    ["TransformPool.get", () => pool.get(0)],
    ["TransformPool.set", () => pool.set(0, new Trs())],
    ["TransformPool.setTranslation", () => pool.setTranslation(0, 1, 2, 3)],
    ["TransformPool.setRotation", () => pool.setRotation(0, I())],
    ["TransformPool.setScale", () => pool.setScale(0, [1, 2, 3])],
    ["DriftSimulator.step", () => sim.step(1)],
    ["DriftSimulator.framesDone", () => sim.framesDone],
    ["DriftSimulator.result", () => sim.result("naive")],
    ["DriftSimulator.results", () => sim.results()],
    ["DriftSimulator.series", () => sim.series("naive")],
  ];
  for (const [name, use] of uses) {
    const e = throws(use, new RegExp(`^${name.replace(".", "\\.")}: this (TransformPool|DriftSimulator) was already freed`), name);
    assert.equal(e.code, "FREED", name);
  }
  pool.free(); // freeing twice is harmless
  sim.free();
  // Values have no free(): a Quat or Trs used as an argument is always valid.
  const q = I();
  assert.equal(q.free, undefined);
  assert.equal(new Trs().free, undefined);
  assert.ok(I().mul(q).equals(q));
  stillWorks();
});

test("every error carries a code", () => {
  const cases = [
    ["NON_FINITE", () => new Quat(NaN, 0, 0, 1)],
    ["NON_FINITE", () => normalizeQuats(new Float32Array(4), [0, 0, NaN, 1])],
    ["ZERO_LENGTH", () => Quat.fromAxisAngle(0, 0, 0, 1)],
    ["UNKNOWN_EULER_ORDER", () => I().toEuler("XYQ")],
    ["UNKNOWN_EULER_ORDER", () => eulerToQuats(new Float32Array(4), [0, 0, 0], "XYZW")],
    ["SINGULAR", () => Trs.fromMat4(singular)],
    ["REFLECTION", () => Quat.fromMat4(mirror)],
    ["PROJECTIVE", () => decompose(projective)],
    ["SHEAR", () => decompose(sheared)],
    ["OUT_OF_RANGE", () => setRotationQuantized(M(), I(), -1)],
    ["OUT_OF_RANGE", () => new TransformPool(-1)],
    ["WRONG_LENGTH", () => Quat.fromArray([0, 0, 1])],
    ["WRONG_LENGTH", () => mulMat4s(new Float32Array(16), M(), new Float32Array(4))],
  ];
  for (const [code, fn] of cases) {
    const e = throws(fn, /./, code);
    assert.equal(e.code, code, `${e.message}: code ${e.code}, expected ${code}`);
  }
  stillWorks();
});

test("non-numbers are a TypeError naming the argument: strings, BigInts and valueOf objects are never converted", () => {
  let converted = 0;
  const sneaky = { valueOf: () => (converted++, 1), [Symbol.toPrimitive]: () => (converted++, 1) };
  const cases = [
    [() => new Quat("1", 0, 0, 1), /^new Quat: `x` must be a number, got the string "1"$/],
    [() => new Quat(0, 1n, 0, 1), /^new Quat: `y` must be a number, got bigint$/],
    [() => new Quat(0, 0, sneaky, 1), /^new Quat: `z` must be a number, got an? Object$/],
    [() => I().set(0, 0, 0, "1"), /^Quat\.set: `w` must be a number/],
    [() => Quat.fromAxisAngle(0, 0, 1, "1"), /^Quat\.fromAxisAngle: `angle` must be a number/],
    [() => Quat.fromAxisAngle([0, 0, 1n], 1), /`axis\[2\]` must be a number, got bigint/],
    [() => Quat.fromEuler(sneaky, 0, 0, "XYZ"), /^Quat\.fromEuler: `a` must be a number/],
    [() => I().rotateVec3(1, "2", 3), /^Quat\.rotateVec3: `v\[1\]` must be a number/],
    [() => I().rotateVec3([1, 2, sneaky]), /`v\[2\]` must be a number/],
    [() => I().slerp(I(), "0.5"), /^Quat\.slerp: `t` must be a number/],
    [() => I().pow(sneaky), /^Quat\.pow: `t` must be a number/],
    [() => I().mul({ x: 0, y: 0, z: 0, w: sneaky }), /^Quat\.mul: `r` must be a Quat/],
    [() => I().equals(I(), "0.1"), /^Quat\.equals: `epsilon` must be a number/],
    [() => Quat.fromArray([0, 0, 0, 1], "1"), /^Quat\.fromArray: `offset` must be a number/],
    [() => new Trs([1, 2, sneaky]), /^new Trs: `translation\[2\]` must be a number/],
    [() => new Trs().setTranslation(1n, 2n, 3n), /^Trs\.setTranslation: `translation` must be an array of 3 numbers, got bigint/],
    [() => new Trs().lerp(new Trs(), sneaky), /^Trs\.lerp: `t` must be a number/],
    [() => new Trs().transformPoint("1", 2, 3), /^Trs\.transformPoint: `point` must be an array of 3 numbers/],
    [() => setRotationQuantized(M(), I(), "0.25"), /^setRotationQuantized: `grid` must be a number/],
    [() => setRotationAndScale(M(), I(), 1, sneaky, 1), /^setRotationAndScale: `scale\[1\]` must be a number/],
    [() => quantizeScale([1, 1, 1], 1n), /^quantizeScale: `grid` must be a number/],
    [() => slerpQuats(new Float32Array(4), [0, 0, 0, 1], [0, 0, 0, 1], sneaky), /^slerpQuats: `t` must be a number/],
    [() => slerpQuatsEach(new Float32Array(4), [0, 0, 0, 1], [0, 0, 0, 1], [sneaky]), /^slerpQuatsEach: `t\[0\]` must be a number/],
    [() => mulQuats(new Float32Array(4), { length: "4" }, [0, 0, 0, 1]), /^mulQuats: `a` must be a Float32Array or an array of numbers/],
    [() => new TransformPool("4"), /^new TransformPool: `capacity` must be an integer, got the string "4"$/],
    [() => new TransformPool(sneaky), /^new TransformPool: `capacity` must be an integer/],
    [() => new TransformPool(2).get(sneaky), /^TransformPool\.get: `index` must be a number/],
    [() => new TransformPool(2).setScale(0, 1, 1, 1n), /^TransformPool\.setScale: `scale\[2\]` must be a number/],
    [() => new DriftSimulator({ anglePerFrame: sneaky }), /`options\.anglePerFrame` must be a number/],
    [() => new DriftSimulator({ mantissaBits: "8" }), /`options\.mantissaBits` must be an integer/],
    [() => new DriftSimulator().step(10n), /^DriftSimulator\.step: `frames` must be an integer, got bigint$/],
    [() => new DriftSimulator().step(sneaky), /^DriftSimulator\.step: `frames` must be an integer/],
  ];
  for (const [fn, pattern] of cases) {
    const e = throws(fn, pattern);
    assert.ok(e instanceof TypeError, `${e.message}: a ${e.constructor.name}, expected a TypeError`);
  }
  assert.equal(converted, 0, "valueOf / Symbol.toPrimitive was never called");
  stillWorks();
});

// Reported to the owner of crates/nodrift-wasm/js: these messages name another function or an
// argument the caller did not pass (see the report of the test port).
test("messages name the function that was called and its own argument", () => {
  throws(() => Quat.fromArray([0, 0, NaN, 1]), /^Quat\.fromArray: `array(\[2\])?` contains NaN/);
  throws(() => Quat.fromArray(new Float32Array([0, Infinity, 0, 1, 0]), 1), /^Quat\.fromArray: `array/);
  const pool = new TransformPool(1);
  const copy = Object.assign(Object.create(TransformPool.prototype), pool);
  const e = throws(() => copy.compose(), /^TransformPool\.compose: `this` must be a TransformPool/);
  assert.doesNotMatch(e.message, /got a TransformPool$/, "the message contradicts itself");
  pool.free();
});

test("fuzz: no export ever traps, whatever it is given", () => {
  const garbage = [undefined, null, NaN, -1, 0, 1.5, 1e300, "XYZ", "", {}, [], [1, 2, 3], new Float32Array(16),
    new Float32Array(5), new Float64Array(4), () => 0, Symbol("s"), 10n, I(), new Trs(), { ...I() }, { valueOf: () => 1 },
    { length: 1e10 }, { length: -1 }, new BigInt64Array(4), 3e38, [3e38, 3e38, 3e38]];
  let calls = 0;
  let r = 1;
  const pick = () => garbage[(r = (r * 48271) % 2147483647) % garbage.length];
  const targets = [];
  for (const [name, value] of Object.entries(nd)) {
    if (name === "default" || name === "initSync") continue;
    if (typeof value !== "function") continue;
    if (/^[A-Z]/.test(name)) {
      for (const key of Object.getOwnPropertyNames(value)) {
        if (typeof value[key] === "function" && !["length", "name", "prototype"].includes(key)) {
          targets.push([`${name}.${key}`, (...a) => value[key](...a)]);
        }
      }
      for (const key of Object.getOwnPropertyNames(value.prototype)) {
        if (["constructor", "free"].includes(key)) continue;
        const make = {
          Quat: () => I(), Trs: () => new Trs(), TransformPool: () => new TransformPool(2), DriftSimulator: () => new DriftSimulator(),
          F32Buffer: () => new nd.F32Buffer(4), TransformTree: () => { const t = new nd.TransformTree(2); t.add(-1); return t; },
        }[name];
        targets.push([`${name}#${key}`, (...a) => {
          const obj = make();
          const d = Object.getOwnPropertyDescriptor(value.prototype, key);
          return d.get ? d.get.call(obj) : obj[key](...a);
        }]);
      }
      targets.push([`new ${name}`, (...a) => new value(...a)]);
    } else targets.push([name, value]);
  }
  for (const [name, fn] of targets) {
    for (let i = 0; i < 40; i++) {
      const args = Array.from({ length: i % 6 }, pick);
      try {
        fn(...args);
      } catch (e) {
        assert.ok(e instanceof Error, `${name}: threw a non-Error`);
        assert.ok(!(e instanceof WebAssembly.RuntimeError), `${name}(${args.map(String)}): wasm trap: ${e.message}`);
      }
      calls++;
    }
  }
  stillWorks();
  assert.ok(calls > 3000, `${calls} calls`);
});
