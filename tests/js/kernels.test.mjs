// The SIMD batch kernels as shipped (the package is built with SIMD128), against an f64
// reference, for every length from 0 to 41: whole groups of four and eight elements, and every
// tail, which the kernels pad to a whole group. Each output is a view into a larger array with
// sentinels on both sides, so a tail written past its end shows.
import assert from "node:assert/strict";
import { test } from "node:test";
import init, {
  F32Buffer, composeTrs, eulerToQuats, quatsToEuler, hamiltonQuats, mulQuats, rotateVec3s, slerpQuats, slerpQuatsEach, transformPoints,
} from "../../dist/nodrift.js";
import { ALL_ORDERS, angleBetween, eulerRef, mat3Ref, qconj, qmul, qnormalize, randomQuat, rng, slerpRef } from "./helpers.mjs";

await init();

const SENTINEL = 7.25;
const PAD = 5;

/** A view of `len` floats with `PAD` sentinels on each side, and a check that they survive. */
function guarded(len) {
  const all = new Float32Array(len + 2 * PAD).fill(SENTINEL);
  const out = all.subarray(PAD, PAD + len);
  const intact = (what) => {
    for (let i = 0; i < PAD; i++) {
      assert.equal(all[i], SENTINEL, `${what}: wrote before out`);
      assert.equal(all[PAD + len + i], SENTINEL, `${what}: wrote past out`);
    }
  };
  return [out, intact];
}

const quats = (r, n) => Array.from({ length: n }, () => randomQuat(r));
const vecs = (r, n, scale, offset = 0) => Array.from({ length: n }, () => [0, 1, 2].map(() => offset + scale * (r() * 2 - 1)));
const f32 = (rows) => new Float32Array(rows.flat());
const el = (a, i, k) => Array.from(a.subarray(k * i, k * i + k));

test("quaternion kernels match the f64 reference for every length 0..41", () => {
  const r = rng(41);
  for (let n = 0; n <= 41; n++) {
    const [qa, qb] = [quats(r, n), quats(r, n)];
    const [a, b] = [f32(qa), f32(qb)];
    const ts = Array.from({ length: n }, (_, i) => (i % 5) / 4); // 0, 0.25, .. 1, including the ends

    const [m, mOk] = guarded(4 * n);
    mulQuats(m, a, b);
    mOk(`mulQuats n=${n}`);
    const [h, hOk] = guarded(4 * n);
    hamiltonQuats(h, a, b);
    hOk(`hamiltonQuats n=${n}`);
    const [s, sOk] = guarded(4 * n);
    slerpQuats(s, a, b, 0.3);
    sOk(`slerpQuats n=${n}`);
    const [e, eOk] = guarded(4 * n);
    slerpQuatsEach(e, a, b, ts);
    eOk(`slerpQuatsEach n=${n}`);

    for (let i = 0; i < n; i++) {
      const want = qmul(qa[i], qb[i]);
      const got = el(m, i, 4);
      assert.ok(got.every((v, k) => Math.abs(v - want[k]) <= 3e-7), `mulQuats n=${n} element ${i}: ${got} vs ${want}`);
      assert.ok(Math.abs(Math.hypot(...got) - 1) <= 2e-7, `mulQuats n=${n} element ${i} is unit`);
      assert.ok(el(h, i, 4).every((v, k) => Math.abs(v - want[k]) <= 3e-7), `hamiltonQuats n=${n} element ${i}`);
      const ds = angleBetween(el(s, i, 4), slerpRef(qa[i], qb[i], 0.3));
      assert.ok(ds <= 1e-6, `slerpQuats n=${n} element ${i}: ${ds} rad`);
      const de = angleBetween(el(e, i, 4), slerpRef(qa[i], qb[i], ts[i]));
      assert.ok(de <= 1e-6, `slerpQuatsEach n=${n} element ${i} (t = ${ts[i]}): ${de} rad`);
    }
  }
});

test("compose, transform and rotate kernels match the f64 reference for every length 0..41", () => {
  const r = rng(42);
  for (let n = 0; n <= 41; n++) {
    const [qs, ts, ss, ps] = [quats(r, n), vecs(r, n, 100), vecs(r, n, 2, 0.5), vecs(r, n, 10)];
    const [mats, mOk] = guarded(16 * n);
    composeTrs(mats, f32(ts), f32(qs), f32(ss));
    mOk(`composeTrs n=${n}`);
    const [rot, rOk] = guarded(3 * n);
    rotateVec3s(rot, f32(qs), f32(ps));
    rOk(`rotateVec3s n=${n}`);
    // One matrix for all points: affine, then projective (bottom row not 0 0 0 1).
    const affine = new Float32Array([0.8, 0.6, 0, 0, -0.6, 0.8, 0, 0, 0, 0, 2, 0, 10, -20, 30, 1]);
    const projective = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1.2, -1, 0, 0, -2.2, 0]);
    for (const M of [affine, projective]) {
      const [pts, pOk] = guarded(3 * n);
      transformPoints(pts, M, f32(ps));
      pOk(`transformPoints n=${n}`);
      for (let i = 0; i < n; i++) {
        const p = Array.from(new Float32Array(ps[i]));
        const row = (k) => M[k] * p[0] + M[4 + k] * p[1] + M[8 + k] * p[2] + M[12 + k];
        const want = [row(0), row(1), row(2)].map((v) => v / row(3));
        const got = el(pts, i, 3);
        assert.ok(got.every((v, k) => Math.abs(v - want[k]) <= 1e-5 * Math.max(1, Math.abs(want[k]))), `transformPoints n=${n} element ${i}: ${got} vs ${want}`);
      }
    }
    for (let i = 0; i < n; i++) {
      const q = qs[i];
      const [t, sc] = [Array.from(new Float32Array(ts[i])), Array.from(new Float32Array(ss[i]))];
      const R = mat3Ref(q);
      const want = [
        R[0] * sc[0], R[1] * sc[0], R[2] * sc[0], 0,
        R[3] * sc[1], R[4] * sc[1], R[5] * sc[1], 0,
        R[6] * sc[2], R[7] * sc[2], R[8] * sc[2], 0,
        t[0], t[1], t[2], 1,
      ];
      const got = el(mats, i, 16);
      assert.ok(got.every((v, k) => Math.abs(v - want[k]) <= 1e-6 * Math.max(1, Math.abs(want[k]))), `composeTrs n=${n} element ${i}: ${got} vs ${want}`);
      const p = Array.from(new Float32Array(ps[i]));
      const v = qmul(qmul(q, [...p, 0]), qconj(q));
      assert.ok(el(rot, i, 3).every((x, k) => Math.abs(x - v[k]) <= 1e-5), `rotateVec3s n=${n} element ${i}`);
    }
  }
});

test("eulerToQuats matches the f64 reference within 2.5e-7 per component, all 24 orders, every length 0..41", () => {
  const r = rng(43);
  for (const order of ALL_ORDERS) {
    for (let n = 0; n <= 41; n++) {
      const angles = vecs(r, n, n % 2 ? 4 : 20);
      const [q, ok] = guarded(4 * n);
      eulerToQuats(q, f32(angles), order);
      ok(`eulerToQuats ${order} n=${n}`);
      for (let i = 0; i < n; i++) {
        const a = Array.from(new Float32Array(angles[i]));
        const want = qnormalize(eulerRef(order, ...a));
        const got = el(q, i, 4);
        const sign = got.reduce((acc, v, k) => acc + v * want[k], 0) < 0 ? -1 : 1;
        const d = Math.max(...got.map((v, k) => Math.abs(v - sign * want[k])));
        assert.ok(d <= 2.5e-7, `eulerToQuats ${order} n=${n} element ${i}: ${got} vs ${want} (${d})`);
      }
    }
  }
});

test("quatsToEuler: the angles' rotation within 1e-6 rad of the quaternion, all 24 orders, every length 0..41, near lock too", () => {
  const r = rng(45);
  for (const order of ALL_ORDERS) {
    const proper = order[0] === order[2];
    for (let n = 0; n <= 41; n++) {
      // Every third element within 1e-4 rad of gimbal lock (the middle angle at its singular value).
      const angles = vecs(r, n, 3).map((a, i) => {
        if (i % 3) return a;
        const lock = proper ? (i % 2 ? 0 : Math.PI) : (i % 2 ? 1 : -1) * Math.PI / 2;
        return [a[0], lock + (r() * 2 - 1) * 1e-4, a[2]];
      });
      const qs = angles.map((a) => qnormalize(eulerRef(order, ...a)));
      const [e, ok] = guarded(3 * n);
      quatsToEuler(e, f32(qs), order);
      ok(`quatsToEuler ${order} n=${n}`);
      for (let i = 0; i < n; i++) {
        const q = Array.from(new Float32Array(qs[i]));
        const back = el(e, i, 3);
        const d = angleBetween(q, eulerRef(order, ...back));
        assert.ok(d <= 1e-6, `quatsToEuler ${order} n=${n} element ${i}: ${back} is ${d} rad off`);
      }
    }
  }
});

test("the kernels give the same bits on F32Buffers as on Float32Arrays, tails included", () => {
  const r = rng(44);
  for (const n of [1, 3, 5, 7, 9, 33]) {
    const [a, b] = [f32(quats(r, n)), f32(quats(r, n))];
    const buf = (x) => {
      const B = new F32Buffer(x.length);
      B.array.set(x);
      return B;
    };
    const [A, B, O] = [buf(a), buf(b), new F32Buffer(4 * n)];
    for (const [name, run] of [["mulQuats", mulQuats], ["slerpQuats", (o, x, y) => slerpQuats(o, x, y, 0.7)]]) {
      const plain = new Float32Array(4 * n);
      run(plain, a, b);
      run(O, A, B);
      assert.deepEqual(Array.from(O.array), Array.from(plain), `${name} n=${n}`);
    }
    for (const x of [A, B, O]) x.free();
  }
});
