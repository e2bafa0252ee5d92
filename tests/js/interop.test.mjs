// Differential tests against three.js 0.187 and gl-matrix 3.4.4, for every function they share.
//
// Tolerances: three.js computes in f64 and gl-matrix in f32 (Float32Array storage, f64
// arithmetic in between); nodrift stores f32. So for unit-sized values we allow 2e-6 absolute
// (a few f32 ulps, plus the different rounding of f64-then-f32 paths), relative 2e-6 for larger
// values, and compare rotations up to the sign of the quaternion (q and -q are one rotation).
// Inputs stay away from the edge cases where the libraries are known to be inexact (nearly
// identical slerp inputs, gimbal lock); those are in accuracy.test.mjs against an f64 reference.
import assert from "node:assert/strict";
import { test } from "node:test";
import glmatrix from "gl-matrix";
import * as THREE from "three";
import init, {
  Quat, Trs, composeTrs, decompose, mulMat4s, mulQuats, rotateVec3s, slerpQuats, transformPoints,
} from "nodrift";
import { assertSameRotation, maxDiff, randomQuat, rng } from "./helpers.mjs";

await init();
const { quat, mat4, vec3 } = glmatrix;
const TOL = 2e-6;
const N = 200;
const THREE_ORDERS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"];

/** [x, y, z] angles by axis for three.js, from nodrift's positional angles in `order`. */
function byAxis(order, angles) {
  const out = { X: 0, Y: 0, Z: 0 };
  [...order].forEach((axis, i) => (out[axis] = angles[i]));
  return [out.X, out.Y, out.Z];
}

const tq = (q) => new THREE.Quaternion(...q.toArray());
const gq = (q) => quat.fromValues(...q.toArray());

test("fromAxisAngle = three setFromAxisAngle = gl-matrix setAxisAngle", () => {
  const r = rng(1);
  for (let i = 0; i < N; i++) {
    const axis = new THREE.Vector3(r() - 0.5, r() - 0.5, r() - 0.5).normalize();
    const angle = (r() - 0.5) * 4 * Math.PI;
    const ours = Quat.fromAxisAngle(axis.x, axis.y, axis.z, angle).toArray();
    assertSameRotation(ours, new THREE.Quaternion().setFromAxisAngle(axis, angle).toArray(), TOL, "three");
    assertSameRotation(ours, quat.setAxisAngle(quat.create(), [axis.x, axis.y, axis.z], angle), TOL, "gl-matrix");
  }
});

test("fromEuler = three Euler (angles by axis) = gl-matrix fromEuler (degrees), 6 orders", () => {
  const r = rng(2);
  for (const order of THREE_ORDERS) {
    for (let i = 0; i < N / 4; i++) {
      const angles = [(r() - 0.5) * 6, (r() - 0.5) * 3, (r() - 0.5) * 6];
      const ours = Quat.fromEuler(...angles, order).toArray();
      const [x, y, z] = byAxis(order, angles);
      const three = new THREE.Quaternion().setFromEuler(new THREE.Euler(x, y, z, order));
      assertSameRotation(ours, three.toArray(), TOL, `three ${order}`);
      const deg = 180 / Math.PI;
      const gl = quat.fromEuler(quat.create(), x * deg, y * deg, z * deg, order.toLowerCase());
      assertSameRotation(ours, gl, TOL, `gl-matrix ${order}`);
    }
  }
});

test("toEuler = three Euler.setFromQuaternion, 6 orders (away from gimbal lock)", () => {
  const r = rng(3);
  for (const order of THREE_ORDERS) {
    for (let i = 0; i < N / 4; i++) {
      const q = Quat.fromArray(randomQuat(r));
      if (q.gimbalLockDistance(order) < 0.05) continue; // three.js loses accuracy there
      const e = new THREE.Euler().setFromQuaternion(tq(q), order);
      const ours = q.toEuler(order);
      const three = [...order].map((axis) => e[axis.toLowerCase()]);
      assert.ok(maxDiff(ours, three) < 1e-5, `${order}: ${Array.from(ours)} vs ${three}`);
    }
  }
});

test("mul = three multiply = gl-matrix multiply; mulQuats the same in batch", () => {
  const r = rng(4);
  const a = new Float32Array(4 * N);
  const b = new Float32Array(4 * N);
  for (let i = 0; i < N; i++) {
    a.set(randomQuat(r), 4 * i);
    b.set(randomQuat(r), 4 * i);
  }
  const out = new Float32Array(4 * N);
  mulQuats(out, a, b);
  const threeOut = new Float32Array(4 * N);
  for (let i = 0; i < N; i++) THREE.Quaternion.multiplyQuaternionsFlat(threeOut, 4 * i, a, 4 * i, b, 4 * i);
  assert.ok(maxDiff(out, threeOut) < TOL, "three multiplyQuaternionsFlat");
  for (let i = 0; i < N; i++) {
    const qa = Quat.fromArray(a.subarray(4 * i, 4 * i + 4));
    const qb = Quat.fromArray(b.subarray(4 * i, 4 * i + 4));
    const gl = quat.multiply(quat.create(), a.subarray(4 * i, 4 * i + 4), b.subarray(4 * i, 4 * i + 4));
    assert.ok(maxDiff(qa.mul(qb).toArray(), gl) < TOL, "gl-matrix multiply");
    assert.ok(maxDiff(qa.mul(qb).toArray(), tq(qa).multiply(tq(qb)).toArray()) < TOL, "three multiply");
  }
});

test("slerp = three slerp = gl-matrix slerp; slerpQuats the same in batch", () => {
  const r = rng(5);
  const a = new Float32Array(4 * N);
  const b = new Float32Array(4 * N);
  for (let i = 0; i < N; i++) {
    a.set(randomQuat(r), 4 * i);
    b.set(randomQuat(r), 4 * i);
  }
  for (const t of [0, 0.1, 0.5, 0.77, 1]) {
    const out = new Float32Array(4 * N);
    slerpQuats(out, a, b, t);
    const threeOut = new Float32Array(4 * N);
    for (let i = 0; i < N; i++) THREE.Quaternion.slerpFlat(threeOut, 4 * i, a, 4 * i, b, 4 * i, t);
    for (let i = 0; i < N; i++) {
      const ours = out.subarray(4 * i, 4 * i + 4);
      assertSameRotation(ours, threeOut.subarray(4 * i, 4 * i + 4), TOL, `three slerpFlat t=${t}`);
      const gl = quat.slerp(quat.create(), a.subarray(4 * i, 4 * i + 4), b.subarray(4 * i, 4 * i + 4), t);
      assertSameRotation(ours, gl, TOL, `gl-matrix slerp t=${t}`);
    }
  }
});

test("rotateVec3 = three applyQuaternion = gl-matrix transformQuat; rotateVec3s in batch", () => {
  const r = rng(6);
  const qs = new Float32Array(4 * N);
  const vs = new Float32Array(3 * N);
  for (let i = 0; i < N; i++) {
    qs.set(randomQuat(r), 4 * i);
    vs.set([r() * 10 - 5, r() * 10 - 5, r() * 10 - 5], 3 * i);
  }
  const out = new Float32Array(3 * N);
  rotateVec3s(out, qs, vs);
  for (let i = 0; i < N; i++) {
    const q = Quat.fromArray(qs.subarray(4 * i, 4 * i + 4));
    const v = vs.subarray(3 * i, 3 * i + 3);
    const ours = q.rotateVec3(...v);
    const three = new THREE.Vector3(...v).applyQuaternion(tq(q)).toArray();
    const gl = vec3.transformQuat(vec3.create(), v, gq(q));
    assert.ok(maxDiff(ours, three) < 5 * TOL * 5, "three (values up to ~9)");
    assert.ok(maxDiff(ours, gl) < 5 * TOL * 5, "gl-matrix");
    assert.ok(maxDiff(out.subarray(3 * i, 3 * i + 3), ours) < 5 * TOL * 5, "batch");
  }
});

test("toMat4 / fromMat4 = three makeRotationFromQuaternion / setFromRotationMatrix = gl-matrix fromQuat / getRotation", () => {
  const r = rng(7);
  for (let i = 0; i < N; i++) {
    const q = Quat.fromArray(randomQuat(r));
    const m = q.toMat4();
    assert.ok(maxDiff(m, new THREE.Matrix4().makeRotationFromQuaternion(tq(q)).elements) < TOL, "three matrix");
    assert.ok(maxDiff(m, mat4.fromQuat(mat4.create(), gq(q))) < TOL, "gl-matrix matrix");
    const three = new THREE.Quaternion().setFromRotationMatrix(new THREE.Matrix4().fromArray(m));
    assertSameRotation(Quat.fromMat4(m).toArray(), three.toArray(), TOL, "three from matrix");
    assertSameRotation(Quat.fromMat4(m).toArray(), mat4.getRotation(quat.create(), m), TOL, "gl-matrix from matrix");
    const m3 = q.toMat3();
    assert.ok(maxDiff(m3, new THREE.Matrix3().setFromMatrix4(new THREE.Matrix4().fromArray(m)).elements) < TOL);
  }
});

test("composeTrs / Trs.toMat4 = three Matrix4.compose = gl-matrix fromRotationTranslationScale", () => {
  const r = rng(8);
  const t = new Float32Array(3 * N);
  const q = new Float32Array(4 * N);
  const s = new Float32Array(3 * N);
  for (let i = 0; i < N; i++) {
    t.set([r() * 20 - 10, r() * 20 - 10, r() * 20 - 10], 3 * i);
    q.set(randomQuat(r), 4 * i);
    s.set([r() * 4 - 2, r() * 4 - 2, r() * 4 - 2], 3 * i); // negative scales too
  }
  const out = new Float32Array(16 * N);
  composeTrs(out, t, q, s);
  for (let i = 0; i < N; i++) {
    const [ti, qi, si] = [t.subarray(3 * i, 3 * i + 3), q.subarray(4 * i, 4 * i + 4), s.subarray(3 * i, 3 * i + 3)];
    const ours = out.subarray(16 * i, 16 * i + 16);
    const three = new THREE.Matrix4().compose(new THREE.Vector3(...ti), new THREE.Quaternion(...qi), new THREE.Vector3(...si));
    assert.ok(maxDiff(ours, three.elements) < 4 * TOL, "three compose (values up to 10: relative 2e-6 + ulp)");
    assert.ok(maxDiff(ours, mat4.fromRotationTranslationScale(mat4.create(), qi, ti, si)) < 4 * TOL, "gl-matrix");
    assert.ok(maxDiff(ours, Trs.fromParts(ti, Quat.fromArray(qi), si).toMat4()) < 4 * TOL, "Trs.toMat4");
  }
});

test("Trs.fromMat4 = three Matrix4.decompose = gl-matrix getTranslation/getScaling/getRotation (positive scales)", () => {
  const r = rng(9);
  for (let i = 0; i < N; i++) {
    const q = Quat.fromArray(randomQuat(r));
    const tr = [r() * 10, r() * 10, r() * 10];
    const sc = [0.1 + r() * 3, 0.1 + r() * 3, 0.1 + r() * 3];
    const m = Trs.fromParts(tr, q, sc).toMat4();
    const ours = decompose(m);
    const [tp, tq_, ts] = [new THREE.Vector3(), new THREE.Quaternion(), new THREE.Vector3()];
    new THREE.Matrix4().fromArray(m).decompose(tp, tq_, ts);
    assert.ok(maxDiff(ours.translation, tp.toArray()) === 0, "translation is copied");
    assert.ok(maxDiff(ours.scale, ts.toArray()) < 4 * TOL, "three scale");
    assertSameRotation(ours.rotation.toArray(), tq_.toArray(), 4 * TOL, "three rotation");
    assert.ok(maxDiff(ours.scale, mat4.getScaling(vec3.create(), m)) < 4 * TOL, "gl-matrix scale");
    // gl-matrix 3.4.4 getRotation divides each row by the wrong column's scale, so it is only
    // right for uniform scales (ANCHORS.md): compare there.
    const uniform = Trs.fromParts(tr, q, [sc[0], sc[0], sc[0]]).toMat4();
    const gl = mat4.getRotation(quat.create(), uniform);
    assertSameRotation(decompose(uniform).rotation.toArray(), gl, 4 * TOL, "gl-matrix rotation");
  }
});

test("transformPoints = three applyMatrix4 = gl-matrix transformMat4, affine and projective", () => {
  const r = rng(10);
  const pts = new Float32Array(3 * N).map(() => r() * 10 - 5);
  const affine = Trs.fromParts([1, -2, 3], Quat.fromArray(randomQuat(r)), [2, 0.5, 1.5]).toMat4();
  const proj = new Float32Array(new THREE.Matrix4().makePerspective(-1, 1, 1, -1, 0.5, 50).elements);
  for (const m of [affine, proj]) {
    const out = new Float32Array(3 * N);
    transformPoints(out, m, pts);
    const tm = new THREE.Matrix4().fromArray(m);
    for (let i = 0; i < N; i++) {
      const p = pts.subarray(3 * i, 3 * i + 3);
      const ours = out.subarray(3 * i, 3 * i + 3);
      const three = new THREE.Vector3(...p).applyMatrix4(tm).toArray();
      const gl = vec3.transformMat4(vec3.create(), p, m);
      const scale = Math.max(1, ...three.map(Math.abs));
      assert.ok(maxDiff(ours, three) < 4 * TOL * scale, `three ${Array.from(ours)} vs ${three}`);
      assert.ok(maxDiff(ours, gl) < 4 * TOL * scale, "gl-matrix");
    }
  }
});

test("mulMat4s = three multiplyMatrices = gl-matrix multiply; inverseMatrix = invert", () => {
  const r = rng(11);
  const a = new Float32Array(16 * N);
  const b = new Float32Array(16 * N);
  const trs = [];
  for (let i = 0; i < N; i++) {
    const ta = Trs.fromParts([r(), r(), r()], Quat.fromArray(randomQuat(r)), [0.5 + r(), 0.5 + r(), 0.5 + r()]);
    trs.push(ta);
    a.set(ta.toMat4(), 16 * i);
    b.set(Trs.fromParts([r(), r(), r()], Quat.fromArray(randomQuat(r)), [0.5 + r(), 0.5 + r(), 0.5 + r()]).toMat4(), 16 * i);
  }
  const out = new Float32Array(16 * N);
  mulMat4s(out, a, b);
  for (let i = 0; i < N; i++) {
    const [ai, bi] = [a.subarray(16 * i, 16 * i + 16), b.subarray(16 * i, 16 * i + 16)];
    const three = new THREE.Matrix4().multiplyMatrices(new THREE.Matrix4().fromArray(ai), new THREE.Matrix4().fromArray(bi));
    assert.ok(maxDiff(out.subarray(16 * i, 16 * i + 16), three.elements) < 4 * TOL, "three");
    assert.ok(maxDiff(out.subarray(16 * i, 16 * i + 16), mat4.multiply(mat4.create(), ai, bi)) < 4 * TOL, "gl-matrix");
    const inv = trs[i].inverseMatrix();
    assert.ok(maxDiff(inv, new THREE.Matrix4().fromArray(ai).invert().elements) < 1e-5, "three invert");
    assert.ok(maxDiff(inv, mat4.invert(mat4.create(), ai)) < 1e-5, "gl-matrix invert");
  }
});

test("angleTo = three angleTo = gl-matrix getAngle (moderate angles); the rest of quat", () => {
  const r = rng(12);
  for (let i = 0; i < N; i++) {
    const a = Quat.fromArray(randomQuat(r));
    const b = Quat.fromArray(randomQuat(r));
    const ours = a.angleTo(b);
    if (ours > 0.01 && ours < Math.PI - 0.01) {
      assert.ok(Math.abs(ours - tq(a).angleTo(tq(b))) < 1e-5, "three angleTo (2 acos: 1e-5 away from 0 and pi)");
      assert.ok(Math.abs(ours - quat.getAngle(gq(a), gq(b))) < 1e-5, "gl-matrix getAngle");
    }
    assert.ok(Math.abs(a.dot(b) - quat.dot(gq(a), gq(b))) < TOL, "dot");
    assert.ok(Math.abs(a.length() - quat.length(gq(a))) < TOL, "length");
    assert.ok(maxDiff(a.conjugate().toArray(), quat.conjugate(quat.create(), gq(a))) === 0, "conjugate");
    assert.ok(maxDiff(a.inverse().toArray(), quat.invert(quat.create(), gq(a))) < TOL, "invert");
    assert.ok(maxDiff(a.normalize().toArray(), quat.normalize(quat.create(), gq(a))) < TOL, "normalize");
    const axis = vec3.create();
    const glAngle = quat.getAxisAngle(axis, gq(a.w < 0 ? new Quat(-a.x, -a.y, -a.z, -a.w) : a));
    const ax = a.toAxisAngle();
    if (ax.angle > 1e-3) {
      assert.ok(Math.abs(ax.angle - glAngle) < 1e-5, "gl-matrix getAxisAngle angle (2 acos)");
      assert.ok(maxDiff(ax.axis, axis) < 1e-4, "gl-matrix getAxisAngle axis");
    }
    const v = new THREE.Vector3(r() - 0.5, r() - 0.5, r() - 0.5).normalize();
    const w = new THREE.Vector3(r() - 0.5, r() - 0.5, r() - 0.5).normalize();
    const arc = Quat.fromRotationArc(v.toArray(), w.toArray());
    assertSameRotation(arc.toArray(), new THREE.Quaternion().setFromUnitVectors(v, w).toArray(), 1e-5, "setFromUnitVectors");
    // three Object3D.lookAt for non-cameras: Matrix4.lookAt(target, position, up) turns +Z to the target.
    const look = Quat.lookRotation(v.toArray(), [0, 1, 0]);
    const m = new THREE.Matrix4().lookAt(v, new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 1, 0));
    assertSameRotation(look.toArray(), new THREE.Quaternion().setFromRotationMatrix(m).toArray(), 1e-5, "lookAt");
  }
});

test("matrices drop into three.js and gl-matrix without copies or transposes", () => {
  const m = Trs.fromParts([1, 2, 3], Quat.fromAxisAngle(0, 1, 0, 0.5), [1, 2, 3]).toMat4();
  const tm = new THREE.Matrix4().fromArray(m);
  assert.deepEqual(tm.elements, Array.from(m));
  assert.deepEqual(new THREE.Vector3().setFromMatrixPosition(tm).toArray(), [1, 2, 3]);
  assert.deepEqual(Array.from(mat4.getTranslation(vec3.create(), m)), [1, 2, 3]);
});

test("Quat and THREE.Quaternion are interchangeable objects: x y z w fields both ways", () => {
  const r = rng(13);
  for (let i = 0; i < N; i++) {
    const a = Quat.fromArray(randomQuat(r));
    const b = Quat.fromArray(randomQuat(r));
    const ta = new THREE.Quaternion().copy(a); // three reads a Quat's own fields
    assert.deepEqual(ta.toArray(), Array.from(a.toArray()));
    // A three.js Quaternion (getters over _x ...) is accepted wherever a Quat is read.
    assert.deepEqual(b.mul(ta), b.mul(a), "as an argument");
    assert.deepEqual(Quat.prototype.slerp.call(ta, b, 0.3), a.slerp(b, 0.3), "as `this`");
    const out = new THREE.Quaternion();
    assert.equal(a.mul(b, out), out, "as `out`");
    assert.ok(maxDiff(out.toArray(), tq(a).multiply(tq(b)).toArray()) < TOL, "three multiply");
    // A Trs made of three.js parts.
    const tr = { translation: new THREE.Vector3(1, 2, 3).toArray(), rotation: ta, scale: [1, 2, 3] };
    const m = Trs.prototype.toMat4.call(tr);
    const three = new THREE.Matrix4().compose(new THREE.Vector3(1, 2, 3), ta, new THREE.Vector3(1, 2, 3));
    assert.ok(maxDiff(m, three.elements) < 4 * TOL);
  }
});
