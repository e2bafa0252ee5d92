// Every JS kernel of the package (crates/nodrift-wasm/js/kernels.js) against its wasm twin,
// bit for bit, on random inputs and the edge cases: run by tests/js/twins.test.mjs in Node and
// by tests/twins/index.html in Chromium. No Node or browser APIs here.
//
// For each sample the kernel and the raw export get the same numbers. Where the kernel
// succeeds, the raw call must succeed too and give the same f64 values (`Object.is`, so -0 and
// +0 differ). Where the kernel declines, the twin decides: for a kernel marked `complete` it
// must then fail (the kernel covers every success of its twin); for the others (paths not
// ported: huge angles, slerp inputs the series cannot take, products that must be decomposed)
// either is fine, and the share of declines is reported.

/** xorshift128+ on two 32-bit halves: the same numbers in every engine. */
export function rng(seed) {
  let a = seed | 0 || 1;
  let b = (seed * 2654435761) | 0 || 2;
  return () => {
    let t = a ^ (a << 11);
    a = b;
    b = b ^ (b >>> 19) ^ (t ^ (t >>> 8));
    return (b >>> 0) / 4294967296;
  };
}

const F32_MAX = 3.4028234663852886e38;
const SPECIAL = [
  0, -0, 1, -1, 0.5, -0.5, 1e-45, -1e-45, 1.4e-45, 3e-39, -1e-40, 1.1754943508222875e-38, F32_MAX, -F32_MAX, 3e38, -2e38,
  1e-20, 1e20, 1e-7, 2 ** -24, 1 - 2 ** -24, 1 + 2 ** -23, 0.1, Math.PI, -Math.PI, Math.PI / 2, 1e5, -1e5, 2.5e5,
];
const RARE = [NaN, Infinity, -Infinity, 1e39, -1e300];

// Lists the makers pick from (made once: a literal in a maker would allocate per sample).
const L0 = [1 + 4.9e-5, 1 - 4.9e-5, 1 + 5.1e-5, 1 - 5.1e-5, 1 + 1e-7, 2, 1e-20, 1e19, 1e-42, 1e30, 1 + 2 ** -23];
const L1 = [1, -1, 0.5, Math.SQRT1_2, -Math.SQRT1_2];
const L2 = [0, 1, -0, 0.5, 1 - 2 ** -24, 2 ** -24];
const L3 = [0, 1e-6, 1e-3, 0.5, 2, 1e-45, 3e38];
const L4 = [0, 1, 2];
const L5 = [Math.PI / 2, -Math.PI / 2];
const L6 = [0, Math.PI];
const L7 = [1, -1];
const L8 = [10, 14, 17, 20, 24, 30];
const L9 = [0, 1];

/** The input makers, each `(r) => number` or filling an array. */
export function makers(r) {
  const pick = (list) => list[Math.floor(r() * list.length)];
  const sign = () => (r() < 0.5 ? -1 : 1);
  /** Any component: ordinary, any magnitude, a special value, now and then a non-finite one. */
  const any = () => {
    const u = r();
    if (u < 0.45) return r() * 4 - 2;
    if (u < 0.7) return sign() * 2 ** (r() * 276 - 149);
    if (u < 0.98) return pick(SPECIAL);
    return pick(RARE);
  };
  // Unit quaternions (Shoemake's uniform method), made once: a sample takes one, permutes its
  // components and flips their signs (still unit), so inputs stay cheap to make and distinct.
  const UNITS = new Float64Array(4 * 8192);
  for (let i = 0; i < 8192; i++) {
    const u1 = r();
    const u2 = 2 * Math.PI * r();
    const u3 = 2 * Math.PI * r();
    UNITS[4 * i] = Math.fround(Math.sqrt(1 - u1) * Math.sin(u2));
    UNITS[4 * i + 1] = Math.fround(Math.sqrt(1 - u1) * Math.cos(u2));
    UNITS[4 * i + 2] = Math.fround(Math.sqrt(u1) * Math.sin(u3));
    UNITS[4 * i + 3] = Math.fround(Math.sqrt(u1) * Math.cos(u3));
  }
  const PERMS = [[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0], [0, 2, 1, 3], [3, 1, 2, 0], [1, 2, 3, 0], [2, 0, 3, 1]];
  /** A unit quaternion into `q[at..]`. */
  const unit = (q, at) => {
    const bits = (r() * 4294967296) >>> 0;
    const from = 4 * (bits & 8191);
    const p = PERMS[(bits >>> 13) & 7];
    q[at] = (bits & (1 << 16) ? -1 : 1) * UNITS[from + p[0]];
    q[at + 1] = (bits & (1 << 17) ? -1 : 1) * UNITS[from + p[1]];
    q[at + 2] = (bits & (1 << 18) ? -1 : 1) * UNITS[from + p[2]];
    q[at + 3] = (bits & (1 << 19) ? -1 : 1) * UNITS[from + p[3]];
  };
  /** A quaternion into `q[at..]`: mostly unit, sometimes scaled, sparse or arbitrary. */
  const quat = (q, at) => {
    const u = r();
    if (u < 0.55) return unit(q, at);
    if (u < 0.7) {
      // Unit times a factor: norms on both sides of the renormalization's switch (1e-4),
      // huge and tiny ones.
      unit(q, at);
      const f = pick(L0);
      for (let i = 0; i < 4; i++) q[at + i] = Math.fround(q[at + i] * f);
      return;
    }
    if (u < 0.8) {
      // Axis-aligned and sparse: zeros (of either sign) and exact values.
      for (let i = 0; i < 4; i++) q[at + i] = r() < 0.6 ? (r() < 0.5 ? 0 : -0) : pick(L1);
      return;
    }
    for (let i = 0; i < 4; i++) q[at + i] = any();
  };
  /** A second quaternion related to the one at `q[0..4]`: equal, opposite, one ulp off, or unrelated. */
  const related = (q, at) => {
    const u = r();
    if (u < 0.12) {
      for (let i = 0; i < 4; i++) q[at + i] = q[i];
    } else if (u < 0.22) {
      for (let i = 0; i < 4; i++) q[at + i] = -q[i];
    } else if (u < 0.34) {
      const s = r() < 0.5 ? 1 : -1;
      for (let i = 0; i < 4; i++) q[at + i] = Math.fround(s * q[i] * (1 + (r() - 0.5) * 2 ** -21));
    } else {
      quat(q, at);
    }
  };
  /** A vector component: ordinary, large, small, special. */
  const vec = () => {
    const u = r();
    if (u < 0.6) return r() * 20 - 10;
    if (u < 0.75) return sign() * 2 ** (r() * 250 - 125);
    return any();
  };
  /** An angle: ordinary, huge, tiny, near multiples of pi/2. */
  const angle = () => {
    const u = r();
    if (u < 0.6) return (r() * 2 - 1) * 7;
    if (u < 0.8) return (Math.floor(r() * 9) - 4) * (Math.PI / 2) + sign() * 2 ** -(r() * 30);
    if (u < 0.95) return sign() * 2 ** (r() * 60 - 40);
    return any();
  };
  /** An interpolation parameter: mostly in [0, 1], the ends, just outside, anything. */
  const param = () => {
    const u = r();
    if (u < 0.7) return r();
    if (u < 0.8) return pick(L2);
    if (u < 0.9) return r() * 4 - 2;
    return any();
  };
  /** A transform into `v[at..at + 10]`: uniform scale, identity rotation and general ones. */
  const trs = (v, at) => {
    for (let i = 0; i < 3; i++) v[at + i] = vec();
    const u = r();
    if (u < 0.25) {
      v[at + 3] = 0;
      v[at + 4] = 0;
      v[at + 5] = 0;
      v[at + 6] = r() < 0.8 ? 1 : -1;
    } else {
      unit(v, at + 3);
      if (r() < 0.1) quat(v, at + 3);
    }
    const w = r();
    if (w < 0.4) {
      const s = r() < 0.8 ? r() * 4 - 2 : vec();
      v[at + 7] = s;
      v[at + 8] = s;
      v[at + 9] = s;
    } else {
      for (let i = 7; i < 10; i++) v[at + i] = r() < 0.9 ? r() * 4 - 2 : vec();
    }
  };
  return { any, unit, quat, related, vec, angle, param, trs, pick };
}

/**
 * The twins: per kernel, how to make inputs into `x` (a Float64Array), call the kernel and
 * the raw export on them, and how many results to compare. `order` counts the Euler orders.
 */
export function twins(k, raw, orders) {
  const validOrders = Array.from({ length: orders }, (_, i) => i);
  const orderList = [...validOrders, orders];
  const T = (n, f) => ({ n, ...f });
  const q8 = (m, x) => {
    m.quat(x, 0);
    m.related(x, 4);
  };
  const q4 = (m, x) => m.quat(x, 0);
  // Quaternion kernels take f32 arguments (callers round them, as the wasm boundary does);
  // transform kernels read `k.A`, a Float32Array the runner fills from the sample first.
  const f = Math.fround;
  const kq8 = (g) => (x) => g(f(x[0]), f(x[1]), f(x[2]), f(x[3]), f(x[4]), f(x[5]), f(x[6]), f(x[7]));
  const kq4 = (g) => (x) => g(f(x[0]), f(x[1]), f(x[2]), f(x[3]));
  const kq9 = (g) => (x) => g(f(x[0]), f(x[1]), f(x[2]), f(x[3]), f(x[4]), f(x[5]), f(x[6]), f(x[7]), f(x[8]));
  const pair = (op) => (x) => raw.quat_pair(op, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]);
  const rq4 = (f) => (x) => f(x[0], x[1], x[2], x[3]);
  const trsPair = (m, x) => {
    m.trs(x, 0);
    if (m.any() < 0 && Math.abs(x[0]) < 3) {
      for (let i = 0; i < 10; i++) x[10 + i] = x[i];
    } else {
      m.trs(x, 10);
    }
    x[20] = m.param();
  };
  return {
    quatMul: T(4, { complete: true, make: q8, js: kq8(k.quatMul), wasm: pair(0) }),
    quatHamilton: T(4, { complete: true, make: q8, js: kq8(k.quatHamilton), wasm: pair(1) }),
    quatDot: T(1, { complete: true, make: q8, js: kq8(k.quatDot), wasm: pair(2) }),
    quatAngleTo: T(1, { complete: true, make: q8, js: kq8(k.quatAngleTo), wasm: pair(3) }),
    quatEquals: T(1, {
      complete: true,
      make: (m, x) => {
        q8(m, x);
        x[8] = m.pick(L3);
      },
      js: kq9(k.quatEquals),
      wasm: pair(4),
    }),
    quatConjugate: T(4, { complete: true, make: q4, js: kq4(k.quatConjugate), wasm: rq4(raw.quat_conjugate) }),
    quatInverse: T(4, { complete: true, make: q4, js: kq4(k.quatInverse), wasm: rq4(raw.quat_inverse) }),
    quatNormalize: T(4, { complete: true, make: q4, js: kq4(k.quatNormalize), wasm: rq4(raw.quat_normalize) }),
    quatLength: T(1, { complete: true, make: q4, js: kq4(k.quatLength), wasm: rq4(raw.quat_length) }),
    quatToMat3: T(9, { complete: true, make: q4, js: kq4(k.quatToMat3), wasm: rq4(raw.quat_to_mat3) }),
    quatToMat4: T(16, { complete: true, make: q4, js: kq4(k.quatToMat4), wasm: rq4(raw.quat_to_mat4) }),
    quatRotateVec3: T(3, {
      complete: true,
      make: (m, x) => {
        m.quat(x, 0);
        x[4] = m.vec();
        x[5] = m.vec();
        x[6] = m.vec();
      },
      js: (x) => k.quatRotateVec3(f(x[0]), f(x[1]), f(x[2]), f(x[3]), f(x[4]), f(x[5]), f(x[6])),
      wasm: (x) => raw.quat_rotate_vec3(x[0], x[1], x[2], x[3], x[4], x[5], x[6]),
    }),
    quatNlerp: T(4, {
      complete: true,
      make: (m, x) => {
        q8(m, x);
        x[8] = m.param();
      },
      js: kq9(k.quatNlerp),
      wasm: (x) => raw.quat_interp(2, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]),
    }),
    trsToMat4: T(16, {
      complete: true,
      make: (m, x) => m.trs(x, 0),
      js: () => k.trsToMat4(),
      wasm: (x) => raw.trs_single(0, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9]),
    }),
    trsInverse: T(10, {
      complete: false,
      make: (m, x) => m.trs(x, 0),
      js: () => k.trsInverse(),
      wasm: (x) => raw.trs_single(2, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9]),
    }),
    trsTransform: T(3, {
      complete: true,
      make: (m, x) => {
        m.trs(x, 0);
        x[10] = m.vec();
        x[11] = m.vec();
        x[12] = m.vec();
        x[13] = m.pick(L9);
      },
      js: (x) => k.trsTransform(x[13]),
      wasm: (x) => raw.trs_transform(x[13], x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10], x[11], x[12]),
    }),
    trsMul: T(10, {
      complete: false,
      make: trsPair,
      js: () => k.trsMul(),
      wasm: (x) => raw.trs_pair(0, x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10], x[11], x[12], x[13], x[14], x[15], x[16], x[17], x[18], x[19], 0),
    }),
  };
}

/**
 * Runs `samples` inputs through every twin; returns per kernel the counts and the first
 * mismatches, and the kernels of `kernels` that have no twin here (a failure for the caller).
 */
export function runTwins({ kernels, raw, out, orders, samples, seed = 1, only = null }) {
  const table = twins(kernels, raw, orders);
  const exported = Object.keys(kernels).filter((name) => typeof kernels[name] === "function");
  const untested = exported.filter((name) => !(name in table));
  const report = {};
  const x = new Float64Array(32);
  const y = new Float64Array(32);
  for (const [name, t] of Object.entries(table)) {
    if (only && !only.includes(name)) continue;
    const m = makers(rng(seed * 7919 + name.length * 104729 + name.charCodeAt(4)));
    let compared = 0;
    let declined = 0;
    let mismatchCount = 0;
    const mismatches = [];
    const record = (entry) => {
      mismatchCount++;
      if (mismatches.length < 5) mismatches.push(entry);
    };
    const O = out();
    for (let s = 0; s < samples; s++) {
      t.make(m, x);
      y.set(x);
      kernels.A.set(x.subarray(0, kernels.A.length));
      const ok = t.js(x);
      const status = t.wasm(y);
      if (ok) {
        compared++;
        let same = status === 0;
        for (let i = 0; same && i < t.n; i++) same = Object.is(kernels.K[i], O[i]);
        if (!same) {
          record({
            input: Array.from(x.subarray(0, 21)),
            js: Array.from(kernels.K.subarray(0, t.n)),
            wasm: status === 0 ? Array.from(O.subarray(0, t.n)) : `error status ${status}`,
          });
        }
      } else {
        declined++;
        if (t.complete && status === 0) record({ input: Array.from(x.subarray(0, 21)), js: "declined", wasm: Array.from(O.subarray(0, t.n)) });
      }
    }
    report[name] = { samples, compared, declined, mismatchCount, mismatches };
  }
  return { report, untested, exported };
}
