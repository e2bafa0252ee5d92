// Shared by the JS tests: a seeded generator and an independent f64 reference for the math.
import assert from "node:assert/strict";

/** A small seeded generator (mulberry32), uniform in [0, 1). */
export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A random unit quaternion [x, y, z, w] rounded to f32 (uniform on the sphere). */
export function randomQuat(r) {
  for (;;) {
    const q = [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1, r() * 2 - 1];
    const n = Math.hypot(...q);
    if (n > 0.1 && n <= 1) return Array.from(new Float32Array(q.map((v) => v / n)));
  }
}

// ---- f64 reference (independent of nodrift; plain formulas in double precision) ----

/** Hamilton product a * b of [x, y, z, w] quaternions. */
export function qmul(a, b) {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

export function qnormalize(q) {
  const n = Math.hypot(...q);
  return q.map((v) => v / n);
}

export function qconj([x, y, z, w]) {
  return [-x, -y, -z, w];
}

/** The rotation angle from a to b, accurate for every angle: 2 atan2(|v|, |w|) of a^-1 b. */
export function angleBetween(a, b) {
  const d = qmul(qconj(qnormalize(a)), qnormalize(b));
  return 2 * Math.atan2(Math.hypot(d[0], d[1], d[2]), Math.abs(d[3]));
}

const AXES = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

export function qaxis(axis, angle) {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/** Euler angles (positional) to a quaternion, for "XYZ" (intrinsic) or "XYZ-ext". */
export function eulerRef(order, a, b, c) {
  const ext = order.endsWith("-ext");
  const [i, j, k] = order.slice(0, 3);
  const q1 = qaxis(AXES[i], a);
  const q2 = qaxis(AXES[j], b);
  const q3 = qaxis(AXES[k], c);
  return ext ? qmul(qmul(q3, q2), q1) : qmul(qmul(q1, q2), q3);
}

/** Reference slerp (shortest arc) in f64, via the accurate 4D angle. */
export function slerpRef(a, b, t) {
  a = qnormalize(a);
  b = qnormalize(b);
  if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0) b = b.map((v) => -v);
  const diff = Math.hypot(...a.map((v, i) => v - b[i]));
  const sum = Math.hypot(...a.map((v, i) => v + b[i]));
  const half = 2 * Math.atan2(diff, sum);
  if (half === 0) return a;
  const s = Math.sin(half);
  const wa = Math.sin((1 - t) * half) / s;
  const wb = Math.sin(t * half) / s;
  return qnormalize(a.map((v, i) => v * wa + b[i] * wb));
}

/** Column-major 3x3 rotation matrix of a unit quaternion, in f64. */
export function mat3Ref(q) {
  const [x, y, z, w] = qnormalize(q);
  return [
    1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
    2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
    2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y),
  ];
}

export const ORDERS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"];
export const ALL_ORDERS = [...ORDERS, ...ORDERS.map((o) => `${o}-ext`)];

/** Largest absolute difference between two arrays. */
export function maxDiff(a, b) {
  assert.equal(a.length, b.length, "lengths differ");
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/** Asserts two quaternions are the same rotation (q or -q) within `tol` per component. */
export function assertSameRotation(a, b, tol, what = "") {
  const d = Math.min(maxDiff(a, b), maxDiff(a, Array.from(b, (v) => -v)));
  assert.ok(d <= tol, `${what}: ${Array.from(a)} vs ${Array.from(b)} differ by ${d} > ${tol}`);
}

/** Asserts that `fn` throws an Error (not a wasm trap) whose message matches `pattern`. */
export function assertThrowsNamed(fn, pattern, what = String(pattern)) {
  let thrown;
  try {
    fn();
  } catch (e) {
    thrown = e;
  }
  assert.ok(thrown !== undefined, `${what}: did not throw`);
  assert.ok(thrown instanceof Error, `${what}: threw a non-Error ${thrown}`);
  assert.ok(!(thrown instanceof WebAssembly.RuntimeError), `${what}: wasm trap ${thrown.message}`);
  assert.match(thrown.message, pattern, what);
  return thrown;
}

/** The numbers of a result: a number, a Quat-like, a Trs-like or an array-like. */
export function numbersOf(r) {
  if (typeof r === "number") return [r];
  if (r !== null && typeof r === "object" && "translation" in r) return [...r.translation, r.rotation.x, r.rotation.y, r.rotation.z, r.rotation.w, ...r.scale];
  if (r !== null && typeof r === "object" && "w" in r) return [r.x, r.y, r.z, r.w];
  return Array.from(r);
}

/**
 * Runs `fn`: it must throw an Error with a `code` (never a wasm trap) or return only finite
 * numbers. Returns the result, or the Error it threw.
 */
export function finiteOrError(fn, what) {
  let r;
  try {
    r = fn();
  } catch (e) {
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${what}: wasm trap`);
    assert.ok(e instanceof Error && typeof e.code === "string", `${what}: ${e} has no code`);
    return e;
  }
  const values = numbersOf(r);
  assert.ok(values.every(Number.isFinite), `${what}: ${values} from finite input`);
  return r;
}
