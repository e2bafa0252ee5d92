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
    [() => Quat.fromArray([0, 0, NaN, 1]), /`array` contains NaN/],
    [() => Quat.fromAxisAngle(0, 0, 0, 1), /^Quat\.fromAxisAngle: `axis` has zero length/],
    [() => Quat.fromAxisAngle(0, 1, 0, NaN), /`angle` contains NaN/],
    [() => Quat.fromEuler(0, 0, 0, "XYQ"), /^Quat\.fromEuler: unknown Euler order "XYQ": expected one of XYZ/],
    [() => Quat.fromEuler(0, 0, 0, "XXY"), /unknown Euler order "XXY"/],
    [() => Quat.fromEuler(0, 0, 0), /`order` must be a string, got undefined/],
    [() => Quat.fromEuler(0, NaN, 0, "XYZ"), /`b` contains NaN/],
    [() => Quat.fromMat3(new Float32Array(16)), /^Quat\.fromMat3: `m` has length 16, expected 9$/],
    [() => Quat.fromMat3(new Float32Array(9)), /matrix is singular/],
    [() => Quat.fromMat4(mirror), /matrix is a reflection/],
    [() => Quat.fromMat4(projective), /matrix is projective/],
    [() => Quat.fromMat4(undefined), /`m` must be a Float32Array or an array of numbers, got undefined/],
    [() => Quat.fromMat4("1,0,0"), /`m` must be a Float32Array or an array of numbers, got string/],
    [() => Quat.fromRotationArc([0, 0, 0], [1, 0, 0]), /`from` has zero length/],
    [() => Quat.fromRotationArc([1, 0], [1, 0, 0]), /`from` has length 2, expected 3/],
    [() => Quat.lookRotation([0, 0, 1], [0, 0, 2]), /`up` is out of range/],
    [() => Quat.squad(I(), I(), I(), I(), NaN), /^Quat\.squad: `t` contains NaN/],
    [() => Quat.squad(I(), new Quat(0, 0, 0, 0), I(), I(), 0.5), /`q1` has zero length/],
    [() => Quat.squadTangent(I(), I(), {}), /`next` must be a Quat, got Object/],
    // Quat methods
    [() => I().mul(null), /`r` must be a Quat, got null/],
    [() => I().mul([0, 0, 0, 1]), /`r` must be a Quat, got Array/],
    [() => new Quat(0, 0, 0, 0).normalize(), /^Quat\.normalize: `q` has zero length/],
    [() => new Quat(0, 0, 0, 0).inverse(), /^Quat\.inverse: `q` has zero length/],
    [() => new Quat(0, 0, 0, 0).compose(I()), /^Quat\.compose: `q` has zero length/],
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
    [() => Trs.fromParts([0, 0, 0], I(), [1, NaN, 1]), /`scale` contains NaN/],
    [() => Trs.fromMat4(singular), /^Trs\.fromMat4: matrix is singular \(determinant of the 3x3 part is 0e0\)/],
    [() => Trs.fromMat4(projective), /matrix is projective/],
    [() => Trs.fromMat4(sheared), /matrix has shear \(largest \|cos\| between axes is 4\.472136e-1\)/],
    [() => Trs.fromMat4(new Float32Array(15)), /`m` has length 15, expected 16/],
    [() => new Trs().setTranslation(NaN, 0, 0), /`translation` contains NaN/],
    [() => new Trs().setScale(1, 1, Infinity), /`scale` contains NaN/],
    [() => new Trs().setRotation(new Quat(0, 0, 0, 1).constructor.prototype), /`rotation` is a Quat that was already freed|must be a Quat/],
    [() => new Trs().transformPoint(NaN, 0, 0), /`point` contains NaN/],
    [() => new Trs().lerp(new Trs(), NaN), /^Trs\.lerp: `t` contains NaN/],
    [() => Trs.fromParts([0, 0, 0], I(), [0, 1, 1]).inverse(), /^Trs\.inverse: matrix is singular/],
    [() => Trs.fromParts([0, 0, 0], I(), [2, 1, 1]).mul(Trs.fromParts([0, 0, 0], Quat.fromAxisAngle(0, 0, 1, 0.5), [1, 1, 1])), /^Trs\.mul: matrix has shear/],
    [() => decompose(sheared), /^decompose: matrix has shear/],
    [() => decomposePolar(singular), /^decomposePolar: matrix is singular/],
    // matrix strategies
    [() => setRotationNaive([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], I()), /^setRotationNaive: `m` must be a Float32Array\(16\)/],
    [() => setRotationNaive(new Float32Array(9), I()), /`m` has length 9, expected 16/],
    [() => setRotationNaive(M(), "q"), /`rotation` must be a Quat, got string/],
    [() => setRotationAndScale(M(), I(), 1, NaN, 1), /`scale` contains NaN/],
    [() => setRotationQuantized(M(), I(), 0), /^setRotationQuantized: `grid` is out of range: expected a finite number > 0$/],
    [() => orthonormalizeGramSchmidt(new Float32Array(16)), /matrix is singular/],
    [() => orthonormalizeGramSchmidt(new Float32Array(16).fill(NaN)), /`m` contains NaN/],
    [() => scaleOf([1, 2]), /^scaleOf: `m` has length 2, expected 16$/],
    [() => orthogonalityError(null), /`m` must be a Float32Array or an array of numbers, got null/],
    [() => quantizeScale([1, 1, 1], -1), /`grid` is out of range/],
    // drift simulator
    [() => new DriftSimulator({ bogus: 1 }), /unknown option `bogus`/],
    [() => new DriftSimulator({ scale: 0 }), /`options\.scale` is out of range/],
    [() => new DriftSimulator({ scale: [1, 2] }), /`options\.scale` must be an array of 3 numbers/],
    [() => new DriftSimulator({ axis: [0, 0, 0] }), /`options\.axis` has zero length/],
    [() => new DriftSimulator({ anglePerFrame: "fast" }), /`options\.anglePerFrame` must be a number/],
    [() => new DriftSimulator({ source: "other" }), /`options\.source` must be "fresh" or "incremental"/],
    [() => new DriftSimulator({ mantissaBits: 30 }), /`options\.mantissaBits` must be an integer from 0 to 23, got 30/],
    [() => new DriftSimulator({ quantizeGrid: 0 }), /`options\.quantizeGrid` is out of range/],
    [() => new DriftSimulator().step(1.5), /^DriftSimulator\.step: `frames` must be an integer from 0 to 9007199254740992, got 1\.5$/],
    [() => new DriftSimulator().step(-1), /`frames` must be an integer/],
    [() => new DriftSimulator().result("best"), /`strategy` is out of range: expected one of naive/],
    [() => new DriftSimulator().series(3), /`strategy` must be a string, got number/],
    // batch
    [() => composeTrs(new Float32Array(16), [0, 0, 0], [0, 0, 0, 1, 0], [1, 1, 1]), /^composeTrs: `rotations` is out of range: expected a length that is a multiple of 4/],
    [() => composeTrs(new Float32Array(15), [0, 0, 0], [0, 0, 0, 1], [1, 1, 1]), /^composeTrs: `out` has length 15, expected 16$/],
    [() => composeTrs(new Array(16), [0, 0, 0], [0, 0, 0, 1], [1, 1, 1]), /^composeTrs: `out` must be a Float32Array$/],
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
    [() => new TransformPool(2).get(2), /^TransformPool\.get: `index` must be an integer from 0 to 1, got 2$/],
    [() => new TransformPool(0).get(0), /^TransformPool\.get: `index` 0 is out of range for a pool of length 0$/],
    [() => new TransformPool(2).set(0.5, new Trs()), /`index` must be an integer/],
    [() => new TransformPool(2).setTranslation(0, [1, 2]), /`translation` has length 2, expected 3/],
  ];
  for (const [fn, pattern] of cases) {
    throws(fn, pattern);
    stillWorks();
  }
});

test("freed objects: a clear Error, whichever side the freed object is on", () => {
  const q = I();
  q.free();
  throws(() => q.toArray(), /this object was already freed/);
  throws(() => I().mul(q), /`r` is a Quat that was already freed/);
  throws(() => setRotationNaive(M(), q), /`rotation` is a Quat that was already freed/);
  const t = new Trs();
  t.free();
  throws(() => t.translation, /already freed/);
  throws(() => new Trs().mul(t), /`other` is a Trs that was already freed/);
  const p = new TransformPool(1);
  p.free();
  throws(() => p.compose(), /already freed/);
  q.free(); // freeing twice is harmless
  stillWorks();
});

test("fuzz: no export ever traps, whatever it is given", () => {
  const garbage = [undefined, null, NaN, -1, 0, 1.5, 1e300, "XYZ", "", {}, [], [1, 2, 3], new Float32Array(16),
    new Float32Array(5), new Float64Array(4), () => 0, Symbol("s"), 10n, I(), new Trs()];
  let calls = 0;
  let r = 1;
  const pick = () => garbage[(r = (r * 48271) % 2147483647) % garbage.length];
  const targets = [];
  for (const [name, value] of Object.entries(nd)) {
    if (name === "default" || name === "initSync") continue;
    if (typeof value !== "function") continue;
    if (/^[A-Z]/.test(name)) {
      for (const key of Object.getOwnPropertyNames(value)) {
        if (typeof value[key] === "function" && !["length", "name", "prototype", "__wrap"].includes(key)) {
          targets.push([`${name}.${key}`, (...a) => value[key](...a)]);
        }
      }
      for (const key of Object.getOwnPropertyNames(value.prototype)) {
        if (["constructor", "free", "__destroy_into_raw"].includes(key)) continue;
        const make = { Quat: () => I(), Trs: () => new Trs(), TransformPool: () => new TransformPool(2), DriftSimulator: () => new DriftSimulator() }[name];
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
