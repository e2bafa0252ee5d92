// The accuracy targets of DESIGN.md, re-checked through the JS API against an f64 reference
// (tests/js/helpers.mjs, independent of nodrift). Each test prints the worst error it saw.
import assert from "node:assert/strict";
import { test } from "node:test";
import init, { Quat, Trs, slerpQuats } from "nodrift";
import { ALL_ORDERS, angleBetween, eulerRef, mat3Ref, qaxis, qmul, randomQuat, rng, slerpRef } from "./helpers.mjs";

await init();

function report(t, what, worst, limit) {
  t.diagnostic(`${what}: worst ${worst.toExponential(2)} (limit ${limit.toExponential(0)})`);
  assert.ok(worst <= limit, `${what}: ${worst} > ${limit}`);
}

test("Euler round trip within 1e-6 rad for all 24 orders, also within 1e-4 rad of gimbal lock", (t) => {
  const r = rng(21);
  let worst = 0;
  for (const order of ALL_ORDERS) {
    const proper = order[0] === order[2];
    const singular = proper ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2];
    const cases = [];
    for (let i = 0; i < 60; i++) cases.push(randomQuat(r));
    // Near gimbal lock: middle angle within 1e-4 rad of a singular value (and exactly at it).
    for (const s of singular) {
      for (const off of [0, 1e-7, -1e-6, 1e-5, -3e-5, 1e-4, -1e-4]) {
        const mid = s + off;
        const q = eulerRef(order, (r() - 0.5) * 6, mid, (r() - 0.5) * 6);
        cases.push(Array.from(new Float32Array(q)));
      }
    }
    for (const q of cases) {
      const angles = Quat.fromArray(q).toEuler(order);
      // The orientation the returned f32 angles describe, computed in f64.
      const back = eulerRef(order, angles[0], angles[1], angles[2]);
      worst = Math.max(worst, angleBetween(q, back));
    }
  }
  report(t, "Euler round trip (rad)", worst, 1e-6);
});

test("angleTo accurate to 1e-6 relative down to 1e-6 rad", (t) => {
  const r = rng(22);
  let worst = 0;
  for (let i = 0; i < 300; i++) {
    const a = randomQuat(r);
    const angle = 10 ** (-6 + 6.5 * r()); // 1e-6 .. ~3 rad
    const axis = [r() - 0.5, r() - 0.5, r() - 0.5];
    const n = Math.hypot(...axis);
    const b = Array.from(new Float32Array(qmul(a, qaxis(axis.map((v) => v / n), angle))));
    const exact = angleBetween(a, b); // of the f32 inputs as given
    if (exact < 1e-6) continue;
    const ours = Quat.fromArray(a).angleTo(Quat.fromArray(b));
    worst = Math.max(worst, Math.abs(ours - exact) / exact);
  }
  report(t, "angleTo relative error", worst, 1e-6);
});

test("matrix -> quat -> matrix within 2e-6, including rotations near 180 degrees", (t) => {
  const r = rng(23);
  let worst = 0;
  for (let i = 0; i < 400; i++) {
    let q;
    if (i % 2) {
      // Near 180 degrees: an angle of pi - tiny about a random axis.
      const axis = [r() - 0.5, r() - 0.5, r() - 0.5];
      const n = Math.hypot(...axis);
      q = qaxis(axis.map((v) => v / n), Math.PI - 10 ** (-7 * r()));
    } else q = randomQuat(r);
    const m = new Float32Array(16);
    const m3 = mat3Ref(q);
    m.set(m3.slice(0, 3), 0);
    m.set(m3.slice(3, 6), 4);
    m.set(m3.slice(6, 9), 8);
    m[15] = 1;
    const back = Quat.fromMat4(m).toMat4();
    for (let k = 0; k < 16; k++) worst = Math.max(worst, Math.abs(back[k] - m[k]));
  }
  report(t, "matrix round trip (abs)", worst, 2e-6);
});

test("decompose(compose(t, r, s)) within 1e-6 relative for negative and tiny scales", (t) => {
  const r = rng(24);
  let worst = 0;
  const scales = [[1, 1, 1], [-1, 1, 1], [1, -1, 1], [-2, -3, 0.5], [1e-6, 2e-6, 3e-6], [1e-20, -1e-20, 1e-20], [1e6, 1e-3, -7]];
  for (const s of scales) {
    for (let i = 0; i < 30; i++) {
      const trs = Trs.fromParts([r() * 10, -r() * 10, r()], Quat.fromArray(randomQuat(r)), s);
      const m = trs.toMat4();
      const d = Trs.fromMat4(m);
      // Reflections come back on the x axis, so compare magnitudes and the recomposed matrix
      // column by column, relative to each column's length.
      const ds = d.scale;
      for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(Math.abs(ds[k]) - Math.abs(s[k])) / Math.abs(s[k]));
      const back = d.toMat4();
      for (let c = 0; c < 3; c++) {
        const len = Math.hypot(m[4 * c], m[4 * c + 1], m[4 * c + 2]);
        for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(back[4 * c + k] - m[4 * c + k]) / len);
      }
    }
  }
  report(t, "decompose relative error", worst, 1e-6);
});

test("slerp within 1e-6 rad for nearly identical and nearly opposite inputs", (t) => {
  const r = rng(25);
  let worst = 0;
  const n = 200;
  const a = new Float32Array(4 * n);
  const b = new Float32Array(4 * n);
  for (let i = 0; i < n; i++) {
    const qa = randomQuat(r);
    const axis = [r() - 0.5, r() - 0.5, r() - 0.5];
    const len = Math.hypot(...axis);
    const tiny = 10 ** (-7 * r() - 1);
    // nearly identical (angle tiny) or nearly opposite (angle 2 pi - tiny: q vs -q nearby, and pi - tiny).
    const angle = [tiny, 2 * Math.PI - tiny, Math.PI - tiny][i % 3];
    a.set(qa, 4 * i);
    b.set(qmul(qa, qaxis(axis.map((v) => v / len), angle)), 4 * i);
  }
  for (const tt of [0.25, 0.5, 0.9]) {
    const out = new Float32Array(4 * n);
    slerpQuats(out, a, b, tt);
    for (let i = 0; i < n; i++) {
      const exact = slerpRef(Array.from(a.subarray(4 * i, 4 * i + 4)), Array.from(b.subarray(4 * i, 4 * i + 4)), tt);
      worst = Math.max(worst, angleBetween(Array.from(out.subarray(4 * i, 4 * i + 4)), exact));
      const one = Quat.fromArray(a.subarray(4 * i, 4 * i + 4)).slerp(Quat.fromArray(b.subarray(4 * i, 4 * i + 4)), tt);
      worst = Math.max(worst, angleBetween(Array.from(one.toArray()), exact));
    }
  }
  report(t, "slerp error (rad)", worst, 1e-6);
});

test("|q| - 1 within 1e-6 after 10^6 chained mul through the API", (t) => {
  const step = Quat.fromAxisAngle(1, 2, 3, 0.001);
  let q = Quat.identity();
  for (let i = 0; i < 1_000_000; i++) q = q.mul(step);
  report(t, "| |q| - 1 | after 1e6 mul", Math.abs(q.length() - 1), 1e-6);
  // The same chain written into one object through `out`.
  const r = Quat.identity();
  for (let i = 0; i < 1_000_000; i++) r.mul(step, r);
  assert.deepEqual(r, q, "mul(step, out) computes what mul(step) does");
  // The exact product (hamilton, not renormalized) is what gl-matrix and three.js do; it drifts.
  let p = Quat.identity();
  for (let i = 0; i < 100_000; i++) p = p.hamilton(step);
  t.diagnostic(`for comparison, | |q| - 1 | after 1e5 hamilton (no renormalization): ${Math.abs(p.length() - 1).toExponential(2)}`);
  assert.ok(Math.abs(p.length() - 1) > Math.abs(q.length() - 1), "the raw product drifts more than the renormalized one");
});
