// Every export of the built package, through `import ... from "nodrift"` in plain Node.
import assert from "node:assert/strict";
import { test } from "node:test";
import * as nd from "nodrift";
import init, {
  DriftSimulator, Quat, TransformPool, Trs, composeTrs, decompose, decomposePolar, eulerToQuats, hamiltonQuats,
  initSync, isInitialized, mulMat4s, mulQuats, normalizeQuats, orthogonalityError, orthonormalizeGramSchmidt,
  quantizeScale, quatsToEuler, rotateVec3s, scaleOf, setRotationAndScale, setRotationNaive, setRotationQuantized,
  slerpQuats, slerpQuatsEach, transformPoints,
} from "nodrift";
import { angleBetween, assertSameRotation, maxDiff } from "./helpers.mjs";

const exports_ = await init();
const PI = Math.PI;

test("init is idempotent and returns the instance: a frozen { memory }", async () => {
  assert.ok(isInitialized());
  assert.ok(exports_.memory instanceof WebAssembly.Memory);
  assert.deepEqual(Object.keys(exports_), ["memory"]);
  assert.ok(Object.isFrozen(exports_));
  assert.equal(await init(), exports_);
  assert.equal(await init("ignored once initialized"), exports_);
  assert.equal(initSync(), exports_);
  const both = await Promise.all([init(), init()]);
  assert.equal(both[0], both[1]);
});

test("the package exports exactly the documented API", () => {
  const expected = [
    "DriftSimulator", "F32Buffer", "Quat", "TransformPool", "TransformTree", "Trs", "composeTrs", "decompose", "decomposePolar", "default",
    "eulerToQuats", "hamiltonQuats", "initSync", "isInitialized", "mulMat4s", "mulQuats", "normalizeQuats", "orthogonalityError",
    "orthonormalizeGramSchmidt", "quantizeScale", "quatsToEuler", "rotateVec3s", "scaleOf", "setRotationAndScale",
    "setRotationNaive", "setRotationQuantized", "slerpQuats", "slerpQuatsEach", "transformPoints",
  ];
  assert.deepEqual(Object.keys(nd).sort(), expected.sort());
});

test("Quat: construction", () => {
  const q = new Quat(1, 2, 3, 4);
  assert.deepEqual([q.x, q.y, q.z, q.w], [1, 2, 3, 4]);
  // A plain value: four own enumerable numbers, rounded to f32.
  assert.deepEqual(Object.keys(q), ["x", "y", "z", "w"]);
  assert.deepEqual({ ...new Quat(0.1, -0.2, 1e-3, 0.7) }, { x: Math.fround(0.1), y: Math.fround(-0.2), z: Math.fround(1e-3), w: Math.fround(0.7) });
  assert.deepEqual({ ...new Quat() }, { x: 0, y: 0, z: 0, w: 1 }, "the default is the identity");
  assert.equal(q.set(0.1, 0, 0, 1), q, "set returns this");
  assert.equal(q.x, Math.fround(0.1), "set rounds to f32");
  assert.equal(Quat.identity().copy(q).x, q.x);
  assert.deepEqual(Array.from(Quat.identity().toArray()), [0, 0, 0, 1]);
  assert.deepEqual(Array.from(Quat.fromArray([0.5, 0.5, 0.5, 0.5]).toArray()), [0.5, 0.5, 0.5, 0.5]);
  const z90 = Quat.fromAxisAngle(0, 0, 5, PI / 2); // the axis need not be unit
  assertSameRotation(z90.toArray(), [0, 0, Math.SQRT1_2, Math.SQRT1_2], 1e-7, "fromAxisAngle");
  assertSameRotation(Quat.fromEuler(PI / 2, 0, 0, "ZYX").toArray(), z90.toArray(), 1e-7, "fromEuler");
  assertSameRotation(Quat.fromMat3(z90.toMat3()).toArray(), z90.toArray(), 1e-7, "fromMat3");
  assertSameRotation(Quat.fromMat4(z90.toMat4()).toArray(), z90.toArray(), 1e-7, "fromMat4");
  assertSameRotation(Quat.fromRotationArc([1, 0, 0], [0, 3, 0]).toArray(), z90.toArray(), 1e-7, "fromRotationArc");
  // lookRotation: +Z onto forward.
  const look = Quat.lookRotation([1, 0, 0], [0, 1, 0]);
  assert.ok(maxDiff(look.rotateVec3(0, 0, 1), [1, 0, 0]) < 1e-6);
  assert.ok(maxDiff(look.rotateVec3(0, 1, 0), [0, 1, 0]) < 1e-6);
  // Every single-vector argument also takes one array-like [x, y, z].
  assert.deepEqual(look.rotateVec3([0, 0, 1]), look.rotateVec3(0, 0, 1));
  assert.deepEqual(look.rotateVec3(new Float64Array([0, 0, 1])), look.rotateVec3(0, 0, 1));
  assert.deepEqual(Quat.fromAxisAngle([0, 0, 5], PI / 2), z90);
  assert.equal(String(Quat.identity()), "Quat(0, 0, 0, 1)");
  assert.equal(String(new Quat(0.1, 0, 0, 1)), "Quat(0.1, 0, 0, 1)", "shortest decimal that reads back as the f32");
  assert.equal(JSON.stringify(new Quat(0.5, 0, 0, 1)), "[0.5,0,0,1]");
  assert.ok(z90.clone().equals(z90));
  assert.ok(!z90.equals(Quat.identity()));
});

test("Quat: algebra", () => {
  const a = Quat.fromAxisAngle(1, 2, 3, 0.7);
  const b = Quat.fromAxisAngle(-1, 0.5, 2, 1.1);
  const ab = a.mul(b);
  assert.ok(maxDiff(ab.rotateVec3(1, 2, 3), a.rotateVec3(...b.rotateVec3(1, 2, 3))) < 1e-5);
  // mul is the renormalized product, hamilton the raw one: the same rotation for unit inputs.
  assertSameRotation(a.hamilton(b).toArray(), ab.toArray(), 1e-6, "hamilton");
  assert.deepEqual(new Quat(0, 0, 0, 2).hamilton(new Quat(0, 0, 0, 3)).toArray(), new Float32Array([0, 0, 0, 6]), "hamilton is not renormalized");
  assert.deepEqual(new Quat(0, 0, 0, 2).mul(new Quat(0, 0, 0, 3)).toArray(), new Float32Array([0, 0, 0, 1]), "mul is renormalized");
  assert.ok(Math.abs(new Quat(1, 2, 3, 4).mul(new Quat(-2, 1, 0.5, 3)).length() - 1) < 1e-7);
  // `out`: written into and returned, no new object.
  const out = new Quat();
  assert.equal(a.mul(b, out), out);
  assert.deepEqual(out, ab);
  assert.equal(a.conjugate(out), out);
  assert.deepEqual(out, a.conjugate());
  const plain = { x: 0, y: 0, z: 0, w: 0 };
  assert.equal(a.slerp(b, 0.3, plain), plain, "any object with x y z w is an `out`");
  assert.deepEqual({ ...plain }, { ...a.slerp(b, 0.3) });
  assertSameRotation(a.conjugate().toArray(), a.inverse().toArray(), 1e-6, "conjugate = inverse");
  assertSameRotation(new Quat(0, 0, 0, 2).inverse().toArray(), [0, 0, 0, 0.5], 0, "inverse of 2");
  assert.equal(new Quat(0, 3, 0, 4).length(), 5);
  assertSameRotation(new Quat(0, 3, 0, 4).normalize().toArray(), [0, 0.6, 0, 0.8], 1e-7, "normalize");
  assert.ok(Math.abs(a.dot(a) - 1) < 1e-6);
  assert.ok(Math.abs(a.angleTo(a.mul(Quat.fromAxisAngle(0, 1, 0, 0.25))) - 0.25) < 1e-6);
  const { axis, angle } = a.toAxisAngle();
  assert.ok(maxDiff(axis, [1 / Math.sqrt(14), 2 / Math.sqrt(14), 3 / Math.sqrt(14)]) < 1e-6);
  assert.ok(Math.abs(angle - 0.7) < 1e-6);
});

test("Quat: Euler angles", () => {
  const q = Quat.fromEuler(0.3, -0.5, 1.1, "YXZ");
  assert.ok(maxDiff(q.toEuler("YXZ"), [0.3, -0.5, 1.1]) < 1e-6);
  assert.ok(q.toEuler("YXZ") instanceof Float32Array);
  assert.deepEqual(Quat.fromEuler(0.3, -0.5, 1.1), Quat.fromEuler(0.3, -0.5, 1.1, "XYZ"), "the default order is XYZ");
  assert.deepEqual(q.toEuler(), Quat.fromEuler(0.3, -0.5, 1.1, "YXZ").toEuler("XYZ"));
  const into = [0, 0, 0];
  assert.equal(q.toEuler("YXZ", into), into);
  assert.ok(maxDiff(into, [0.3, -0.5, 1.1]) < 1e-6);
  const qo = new Quat();
  assert.equal(Quat.fromEuler(0.3, -0.5, 1.1, "YXZ", qo), qo);
  assert.deepEqual(qo, q);
  const ext = Quat.fromEuler(1.1, -0.5, 0.3, "ZXY-ext"); // extrinsic ZXY = intrinsic YXZ reversed
  assertSameRotation(ext.toArray(), q.toArray(), 1e-7, "extrinsic");
  const locked = Quat.fromEuler(0.2, PI / 2, 0.1, "XYZ");
  assert.equal(locked.isGimbalLocked("XYZ"), true);
  assert.equal(locked.isGimbalLocked("ZYX"), false);
  assert.ok(locked.gimbalLockDistance("XYZ") < 1e-6);
  assert.ok(Math.abs(Quat.fromEuler(0, 0.5, 0, "ZXZ").gimbalLockDistance("ZXZ") - 0.5) < 1e-6);
});

test("Quat: interpolation", () => {
  const a = Quat.identity();
  const b = Quat.fromAxisAngle(0, 1, 0, 1);
  assertSameRotation(a.slerp(b, 0.5).toArray(), Quat.fromAxisAngle(0, 1, 0, 0.5).toArray(), 1e-7, "slerp");
  assertSameRotation(a.nlerp(b, 0.5).toArray(), Quat.fromAxisAngle(0, 1, 0, 0.5).toArray(), 1e-7, "nlerp midpoint");
  assert.ok(Math.abs(a.angleTo(a.slerpLong(b, 0.5)) - (PI - 0.5)) < 1e-6, "slerpLong goes the long way");
  assertSameRotation(b.pow(0.5).toArray(), Quat.fromAxisAngle(0, 1, 0, 0.5).toArray(), 1e-7, "pow");
  assertSameRotation(b.log().exp().toArray(), b.toArray(), 1e-7, "exp(log(q))");
  assert.ok(Math.abs(b.log().y - 0.5) < 1e-7 && Math.abs(b.log().w) < 1e-7, "log is half the rotation vector");
  const { swing, twist } = Quat.fromAxisAngle(1, 0, 0, 0.4).mul(b).swingTwist(0, 1, 0);
  assertSameRotation(twist.toArray(), b.toArray(), 1e-6, "twist");
  assertSameRotation(swing.toArray(), Quat.fromAxisAngle(1, 0, 0, 0.4).toArray(), 1e-6, "swing");
  const keys = [0, 0.5, 1.5, 2].map((t) => Quat.fromAxisAngle(0, 0, 1, t));
  const mid = Quat.squad(keys[0], keys[1], keys[2], keys[3], 0.5);
  assert.ok(Math.abs(mid.angleTo(Quat.fromAxisAngle(0, 0, 1, 1))) < 1e-5, "squad on one axis");
  assertSameRotation(Quat.squad(...keys, 0).toArray(), keys[1].toArray(), 1e-6, "squad(t=0)");
  assert.ok(Quat.squadTangent(keys[0], keys[1], keys[2]) instanceof Quat);
});

test("Trs", () => {
  const t = new Trs();
  assert.deepEqual(Array.from(t.toMat4()), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  t.setTranslation(1, 2, 3);
  t.setRotation(Quat.fromAxisAngle(0, 0, 1, PI / 2));
  t.setScale([2, 3, 4]);
  assert.deepEqual(Object.keys(t), ["translation", "rotation", "scale"], "a plain value: three own fields");
  assert.ok(t.translation instanceof Float32Array && t.scale instanceof Float32Array);
  assert.deepEqual(Array.from(t.translation), [1, 2, 3]);
  assert.deepEqual(Array.from(t.scale), [2, 3, 4]);
  assert.ok(t.rotation instanceof Quat);
  assert.ok(maxDiff(t.transformPoint(1, 0, 0), [1, 4, 3]) < 1e-6);
  assert.ok(maxDiff(t.transformVector(1, 0, 0), [0, 2, 0]) < 1e-6);
  assert.deepEqual(t.transformPoint([1, 0, 0]), t.transformPoint(1, 0, 0));
  const p3 = new Float32Array(3);
  assert.equal(t.transformPoint(1, 0, 0, p3), p3);
  assert.deepEqual(p3, t.transformPoint(1, 0, 0));
  const back = Trs.fromMat4(t.toMat4());
  assert.ok(maxDiff(back.scale, [2, 3, 4]) < 1e-6);
  assert.ok(maxDiff(decompose(t.toMat4()).toMat4(), t.toMat4()) < 1e-6);
  const p = decomposePolar(t.toMat4());
  assert.ok(p.trs instanceof Trs && p.residual < 1e-5);
  const inv = t.inverseMatrix();
  const u = Trs.fromParts([0, 0, 0], Quat.identity(), [1, 1, 1]);
  assert.ok(maxDiff(t.mulMatrix(u), t.toMat4()) < 1e-7);
  assert.ok(maxDiff(Trs.fromMat4(inv).inverseMatrix(), t.toMat4()) < 1e-5);
  const uniform = Trs.fromParts([1, 0, 0], Quat.fromAxisAngle(0, 1, 0, 1), [2, 2, 2]);
  assert.ok(maxDiff(uniform.mul(uniform.inverse()).toMat4(), u.toMat4()) < 1e-6);
  assert.ok(maxDiff(uniform.tryMul(uniform.tryInverse()).toMat4(), u.toMat4()) < 1e-6);
  const into = new Trs();
  assert.equal(uniform.mul(u, into), into, "`out` is written into and returned");
  assert.ok(into.equals(uniform));
  // A product with shear is not a Trs: mul throws code SHEAR, tryMul returns null, mulMatrix has it.
  const stretch = Trs.fromParts([0, 0, 0], Quat.identity(), [2, 1, 1]);
  const turn = Trs.fromParts([0, 0, 0], Quat.fromAxisAngle(0, 0, 1, 0.5), [1, 1, 1]);
  assert.throws(() => stretch.mul(turn), (e) => e instanceof Error && e.code === "SHEAR" && /^Trs\.mul: matrix has shear/.test(e.message));
  assert.equal(stretch.tryMul(turn), null);
  assert.ok(orthogonalityError(stretch.mulMatrix(turn)) > 0.1);
  // The inverse of a non-uniform scale after a rotation has shear: tryInverse returns null.
  const skewed = Trs.fromParts([0, 0, 0], Quat.fromAxisAngle(0, 0, 1, 0.5), [2, 1, 1]);
  assert.throws(() => skewed.inverse(), (e) => e.code === "SHEAR");
  assert.equal(skewed.tryInverse(), null);
  assert.equal(Trs.fromParts([0, 0, 0], Quat.identity(), [0, 1, 1]).tryInverse(), null, "zero scale");
  const half = u.lerp(uniform, 0.5);
  assert.ok(maxDiff(half.translation, [0.5, 0, 0]) < 1e-7 && maxDiff(half.scale, [1.5, 1.5, 1.5]) < 1e-7);
  assert.match(String(t), /^Trs\(t: \[1, 2, 3\], r: \[.*\], s: \[2, 3, 4\]\)$/);
  assert.ok(t.clone() instanceof Trs);
  assert.ok(t.clone().equals(t) && t.clone().translation !== t.translation, "clone has its own arrays");
  assert.deepEqual(JSON.parse(JSON.stringify(t)).scale, [2, 3, 4]);
});

test("matrix strategies", () => {
  const m = Trs.fromParts([1, 2, 3], Quat.identity(), [1.7, 1.7, 1.7]).toMat4();
  const q = Quat.fromAxisAngle(1, 2, 3, 0.5);
  setRotationNaive(m, q);
  assert.ok(maxDiff(scaleOf(m), [1.7, 1.7, 1.7]) < 1e-6);
  assert.deepEqual(Array.from(m.slice(12)), [1, 2, 3, 1]);
  setRotationAndScale(m, q, 1, 2, 3);
  assert.ok(maxDiff(scaleOf(m), [1, 2, 3]) < 1e-6);
  setRotationQuantized(m, q, 1 / 1024);
  assert.ok(maxDiff(scaleOf(m), [1, 2, 3]) < 1e-6);
  assert.deepEqual(Array.from(quantizeScale([1.7001, 0.0001, -2], 0.25)), [1.75, 0.25, -2]);
  const sheared = new Float32Array([1, 0, 0, 0, 0.1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  assert.ok(orthogonalityError(sheared) > 0.09);
  orthonormalizeGramSchmidt(sheared);
  assert.ok(orthogonalityError(sheared) < 1e-7);
});

test("drift simulator", () => {
  assert.deepEqual(DriftSimulator.strategies(), ["naive", "rotation_and_scale", "quantized_scale", "gram_schmidt", "trs"]);
  assert.deepEqual(DriftSimulator.sources(), ["fresh", "fresh_f64", "incremental"]);
  const sim = new DriftSimulator({ scale: [1.7, 1.7, 1.7], anglePerFrame: 0.001, source: "fresh", mantissaBits: null });
  sim.step(2000);
  assert.equal(sim.framesDone, 2000);
  const naive = sim.result("naive");
  assert.ok(naive.maxScaleError > 1e-5, "the seed's phenomenon");
  assert.equal(naive.table[0].rate, 1e-5);
  assert.ok(naive.table[0].frame > 0 && naive.table[0].secondsAt60Hz === naive.table[0].frame / 60);
  assert.equal(naive.table.at(-1).frame, null);
  assert.equal(naive.matrix.length, 16);
  assert.equal(sim.result("trs").maxScaleError, 0);
  assert.equal(sim.results().length, 5);
  const series = sim.series("naive");
  assert.ok(series.frames.length > 10 && series.frames.length === series.scaleErrors.length);
  assert.ok(series.orthogonalityErrors instanceof Float64Array);
  const fast = new DriftSimulator({ mantissaBits: 10 });
  fast.step(500);
  assert.ok(fast.result("naive").maxScaleError > naive.maxScaleError, "fewer mantissa bits drift faster");
  for (const source of DriftSimulator.sources()) {
    const s = new DriftSimulator({ source, anglePerFrame: 0.001 });
    s.step(2000);
    assert.equal(s.framesDone, 2000, source);
    assert.equal(s.result("trs").maxScaleError, 0, `${source}: trs stays exact`);
    assert.ok(s.result("naive").maxScaleError > 0, `${source}: naive drifts`);
    s.free();
  }
  for (const s of [sim, fast]) s.free();
});

test("batch functions agree with the value classes", () => {
  const n = 3;
  const qs = [Quat.fromAxisAngle(1, 0, 0, 0.3), Quat.fromAxisAngle(0, 1, 0, 1.3), Quat.fromAxisAngle(1, 1, 1, -2)];
  const rs = [Quat.fromAxisAngle(0, 0, 1, 0.1), Quat.fromAxisAngle(1, 2, 0, 0.9), Quat.fromAxisAngle(3, 1, 1, 2.5)];
  const a = new Float32Array(qs.flatMap((q) => [...q.toArray()]));
  const b = new Float32Array(rs.flatMap((q) => [...q.toArray()]));
  const out = new Float32Array(4 * n);
  mulQuats(out, a, b);
  // The batch kernels write the math out in glam's scalar order; the value classes use glam's
  // SIMD operators: equal to within an ulp or two.
  for (let i = 0; i < n; i++) assert.ok(maxDiff(out.slice(4 * i, 4 * i + 4), qs[i].mul(rs[i]).toArray()) < 3e-7);
  // mulQuats renormalizes (as Quat.mul), hamiltonQuats does not (as Quat.hamilton).
  const big = new Float32Array([0, 0, 0, 2, 1, 2, 3, 4]);
  const raw = new Float32Array(8);
  hamiltonQuats(raw, big, big);
  assert.deepEqual(raw.subarray(0, 4), new Quat(0, 0, 0, 2).hamilton(new Quat(0, 0, 0, 2)).toArray());
  assert.ok(maxDiff(raw.subarray(4), new Quat(1, 2, 3, 4).hamilton(new Quat(1, 2, 3, 4)).toArray()) < 1e-5);
  mulQuats(raw, big, big);
  assert.deepEqual(raw.subarray(0, 4), new Float32Array([0, 0, 0, 1]));
  assert.ok(maxDiff(raw.subarray(4), new Quat(1, 2, 3, 4).mul(new Quat(1, 2, 3, 4)).toArray()) < 3e-7);
  slerpQuats(out, a, b, 0.25); // polynomial weights: within 1e-6 rad of the f64 slerp of Quat.slerp
  for (let i = 0; i < n; i++) assert.ok(angleBetween(Array.from(out.slice(4 * i, 4 * i + 4)), Array.from(qs[i].slerp(rs[i], 0.25).toArray())) < 1e-6);
  slerpQuatsEach(out, a, b, [0, 0.5, 1]);
  assertSameRotation(out.slice(8), rs[2].toArray(), 1e-7, "slerpQuatsEach t=1");
  normalizeQuats(out, a.map((v) => v * 3));
  assert.ok(maxDiff(out, a) < 1e-7);
  const t = new Float32Array([1, 2, 3, 4, 5, 6, 7, 8, 9]);
  const s = new Float32Array([1, 1, 1, 2, 2, 2, 0.5, -1, 3]);
  const mats = new Float32Array(16 * n);
  composeTrs(mats, t, a, s);
  for (let i = 0; i < n; i++) {
    const trs = Trs.fromParts(t.slice(3 * i, 3 * i + 3), qs[i], s.slice(3 * i, 3 * i + 3));
    assert.ok(maxDiff(mats.slice(16 * i, 16 * i + 16), trs.toMat4()) < 1e-6);
  }
  const prod = new Float32Array(16 * n);
  mulMat4s(prod, mats, mats);
  assert.equal(prod.length, 48);
  const pts = new Float32Array(3 * n);
  transformPoints(pts, mats.subarray(0, 16), t);
  assert.ok(maxDiff(pts.slice(0, 3), Trs.fromParts([1, 2, 3], qs[0], [1, 1, 1]).transformPoint(1, 2, 3)) < 1e-5, "matrix path vs TRS path: a few ulp of values up to ~6");
  rotateVec3s(pts, a, t);
  assert.ok(maxDiff(pts.slice(3, 6), qs[1].rotateVec3(4, 5, 6)) < 1e-5);
  const angles = new Float32Array([0.1, 0.2, 0.3, -1, 0.5, 2, 3, 0.2, 0.1]); // canonical ranges (middle in [0, pi])
  eulerToQuats(out, angles, "ZXZ");
  // f32 sine and cosine in lanes: within 2.5e-7 per component of the f64 per-element conversion.
  assertSameRotation(out.slice(4, 8), Quat.fromEuler(-1, 0.5, 2, "ZXZ").toArray(), 2.5e-7, "eulerToQuats");
  const back = new Float32Array(9);
  quatsToEuler(back, out, "ZXZ");
  assert.ok(maxDiff(back, angles) < 1e-6);
  // The same array may be input and output.
  mulQuats(a, a, b);
  assert.ok(maxDiff(a.slice(0, 4), qs[0].mul(rs[0]).toArray()) < 3e-7);
});

test("TransformPool", () => {
  const pool = new TransformPool(4);
  assert.equal(pool.length, 4);
  assert.equal(pool.translations.length, 12);
  assert.equal(pool.rotations.length, 16);
  assert.equal(pool.scales.length, 12);
  assert.equal(pool.matrices.length, 64);
  assert.deepEqual(Array.from(pool.rotations.slice(0, 4)), [0, 0, 0, 1]);
  pool.set(2, Trs.fromParts([1, 2, 3], Quat.fromAxisAngle(0, 0, 1, 1), [2, 2, 2]));
  pool.setTranslation(1, [7, 8, 9]);
  pool.compose();
  assert.deepEqual(Array.from(pool.matrices.slice(32, 48)), Array.from(pool.get(2).toMat4()));
  assert.deepEqual(Array.from(pool.matrices.slice(28, 31)), [7, 8, 9]);
  pool.rotations.set([0, 0, 0, 2], 12);
  pool.normalizeRotations();
  assert.deepEqual(Array.from(pool.rotations.slice(12, 16)), [0, 0, 0, 1]);
  pool.setRotation(3, Quat.fromAxisAngle(1, 0, 0, 1));
  pool.setScale(3, 1, 2, 3);
  const three = pool.get(3);
  assert.ok(three instanceof Trs && three.rotation.equals(Quat.fromAxisAngle(1, 0, 0, 1)));
  assert.deepEqual(Array.from(three.scale), [1, 2, 3]);
  pool.free();
  assert.throws(() => pool.length, (e) => e.code === "FREED");
});

test("values are plain objects without free(); resources have free() (and Symbol.dispose where it exists)", () => {
  for (const v of [Quat.identity(), new Trs()]) {
    assert.equal(v.free, undefined, `${v.constructor.name} has no free()`);
    if (typeof Symbol.dispose === "symbol") assert.equal(v[Symbol.dispose], undefined);
    assert.deepEqual(Object.getOwnPropertySymbols(v), [], "nothing hidden");
    assert.deepEqual(Object.keys(structuredClone(v)), Object.keys(v), "nothing but own data");
  }
  // A value is never "used up": the same object stays usable after any number of operations.
  const q = Quat.fromAxisAngle(0, 0, 1, 1);
  q.mul(q);
  Quat.identity().slerp(q, 0.5);
  assert.ok(Math.abs(q.length() - 1) < 1e-7);
  const pool = new TransformPool(1);
  const sim = new DriftSimulator();
  for (const r of [pool, sim]) {
    assert.equal(typeof r.free, "function");
    if (typeof Symbol.dispose === "symbol") assert.equal(r[Symbol.dispose], r.free);
    r.free();
    r.free(); // twice is harmless
  }
  assert.throws(() => pool.compose(), (e) => e.code === "FREED" && /^TransformPool\.compose: this TransformPool was already freed/.test(e.message));
  assert.throws(() => sim.step(1), (e) => e.code === "FREED" && /^DriftSimulator\.step: this DriftSimulator was already freed/.test(e.message));
});
