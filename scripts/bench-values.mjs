// The value classes (the "JS face") against three.js doing the same work with the same
// allocation pattern. Prints median ns/op of each, the ratio nodrift / three.js and its target.
//
//   node scripts/bench-values.mjs [--runs 21] [--markdown] [--case NAME]
//
// Every (case, implementation) measurement is a fresh `node` child (`--child CASE IMPL`):
// V8 compiles the second loop of a kind in one process differently from the first, so sharing
// a process would favour whichever ran first. The children run round-robin (nodrift, three,
// nodrift, ...) so that noise from a busy machine hits both sides alike; medians absorb the rest.
// Exits 1 when the two implementations compute different results or a child fails; a missed
// target is only reported.
import { spawnSync } from "node:child_process";
import { fileURLToPath } from "node:url";

const WARMUP = 200_000; // enough for the loop to reach optimized code before timing
const ITERS = 2_000_000;
const argv = process.argv.slice(2);
const opt = (name, dflt) => (argv.includes(name) ? argv[argv.indexOf(name) + 1] : dflt);

// Inputs vary per iteration from tables (read as `i & 1023`), so nothing is a constant V8 can
// fold, and a table load costs both sides the same. Middle Euler angle (X) stays away from gimbal
// lock, where the decomposition is not unique and the two libraries may legitimately differ.
let seed = 12345;
const rand = (lo, hi) => lo + ((seed = (seed * 16807) % 2147483647) / 2147483647) * (hi - lo);
const table = (lo, hi) => Float64Array.from({ length: 1024 }, () => rand(lo, hi));
const [EY, EX, EZ, T] = [table(-3, 3), table(-1.4, 1.4), table(-3, 3), table(0, 1)];

// Each case: a factory per implementation, given the library, returning `run(n, i0)` that does
// iterations i0 .. i0+n and returns its result. The same `run` is timed in the child and checked
// in the parent. `quat`: the result is a quaternion (q and -q are the same rotation).
const cases = {
  "mul-new": {
    target: 1.5, quat: true,
    nodrift: ({ Quat }) => {
      const d = Quat.fromAxisAngle(1, 2, 3, 0.01);
      return (n) => {
        let q = Quat.identity();
        for (let i = 0; i < n; i++) q = q.mul(d);
        return [q.x, q.y, q.z, q.w];
      };
    },
    three: ({ Quaternion, Vector3 }) => {
      const d = new Quaternion().setFromAxisAngle(new Vector3(1, 2, 3).normalize(), 0.01);
      return (n) => {
        let q = new Quaternion();
        for (let i = 0; i < n; i++) q = q.clone().multiply(d);
        return [q.x, q.y, q.z, q.w];
      };
    },
  },
  "mul-out": {
    target: 3, quat: true,
    nodrift: ({ Quat }) => {
      const d = Quat.fromAxisAngle(1, 2, 3, 0.01);
      return (n) => {
        const q = Quat.identity();
        for (let i = 0; i < n; i++) q.mul(d, q);
        return [q.x, q.y, q.z, q.w];
      };
    },
    three: ({ Quaternion, Vector3 }) => {
      const d = new Quaternion().setFromAxisAngle(new Vector3(1, 2, 3).normalize(), 0.01);
      return (n) => {
        const q = new Quaternion();
        for (let i = 0; i < n; i++) q.multiply(d);
        return [q.x, q.y, q.z, q.w];
      };
    },
  },
  "euler-roundtrip": {
    // nodrift takes angles by position in the order (Y, X, Z for "YXZ"), three.js by axis name.
    target: 2, quat: false,
    nodrift: ({ Quat }) => (n, i0 = 0) => {
      let s = 0;
      for (let i = i0; i < i0 + n; i++) {
        const j = i & 1023;
        const e = Quat.fromEuler(EY[j], EX[j], EZ[j], "YXZ").toEuler("YXZ");
        s += e[0] + e[1] + e[2];
      }
      return [s];
    },
    three: ({ Quaternion, Euler }) => {
      const q = new Quaternion();
      const e = new Euler();
      return (n, i0 = 0) => {
        let s = 0;
        for (let i = i0; i < i0 + n; i++) {
          const j = i & 1023;
          q.setFromEuler(e.set(EX[j], EY[j], EZ[j], "YXZ"));
          e.setFromQuaternion(q, "YXZ");
          s += e.x + e.y + e.z;
        }
        return [s];
      };
    },
  },
  slerp: {
    // a and b are 1 radian apart (b = a turned 1 rad about Y). The result is the component-wise
    // sum of all slerps: it keeps every result alive and, for n = 1, is the slerp itself.
    target: 1.5, quat: true,
    nodrift: ({ Quat }) => {
      const a = Quat.fromAxisAngle(1, 2, 3, 0.4);
      const b = Quat.fromAxisAngle(0, 1, 0, 1).mul(a);
      return (n, i0 = 0) => {
        let x = 0, y = 0, z = 0, w = 0;
        for (let i = i0; i < i0 + n; i++) {
          const r = a.slerp(b, T[i & 1023]);
          x += r.x; y += r.y; z += r.z; w += r.w;
        }
        return [x, y, z, w];
      };
    },
    three: ({ Quaternion, Vector3 }) => {
      const a = new Quaternion().setFromAxisAngle(new Vector3(1, 2, 3).normalize(), 0.4);
      const b = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), 1).multiply(a);
      const o = new Quaternion();
      return (n, i0 = 0) => {
        let x = 0, y = 0, z = 0, w = 0;
        for (let i = i0; i < i0 + n; i++) {
          o.slerpQuaternions(a, b, T[i & 1023]);
          x += o.x; y += o.y; z += o.z; w += o.w;
        }
        return [x, y, z, w];
      };
    },
  },
};
const IMPLS = ["nodrift", "three"];
const load = async (impl) => (impl === "three" ? import("three") : import("nodrift").then(async (nd) => (await nd.default(), nd)));

// Child: one measurement, one JSON line. Only the library under test is loaded.
if (argv[0] === "--child") {
  const [, name, impl] = argv;
  const run = cases[name][impl](await load(impl));
  run(WARMUP);
  const t0 = process.hrtime.bigint();
  const result = run(ITERS);
  const ns = Number(process.hrtime.bigint() - t0) / ITERS;
  console.log(JSON.stringify({ ns, checksum: result.reduce((a, b) => a + b, 0) }));
  process.exit(0);
}

const die = (msg) => { console.error(`error: ${msg}`); process.exit(1); };
const RUNS = Number(opt("--runs", 21));
const only = opt("--case", undefined);
if (!(RUNS >= 1)) die("--runs needs a positive number");
if (only !== undefined && !cases[only]) die(`unknown case ${only}; cases: ${Object.keys(cases).join(", ")}`);
const names = only ? [only] : Object.keys(cases);

// Same inputs, same results (1e-5; f32 vs f64 rounding stays well below): every single
// iteration of the first 1024 (i0 = i, n = 1), then a 256-long run (the mul chains).
const libs = { nodrift: await load("nodrift"), three: await load("three") };
for (const name of names) {
  const c = cases[name];
  const [ours, theirs] = IMPLS.map((impl) => c[impl](libs[impl]));
  const diff = (a, b, sign) => Math.max(...a.map((v, k) => Math.abs(v - sign * b[k])));
  for (const [n, i0] of [...Array.from({ length: 1024 }, (_, i) => [1, i]), [256, 0]]) {
    const [a, b] = [ours(n, i0), theirs(n, i0)];
    const err = c.quat ? Math.min(diff(a, b, 1), diff(a, b, -1)) : diff(a, b, 1);
    if (!(err <= 1e-5)) die(`${name}: outputs differ by ${err} (n=${n}, i0=${i0}): nodrift [${a}] vs three.js [${b}]`);
  }
}

// The measurements: per case, RUNS rounds of one fresh child per implementation, alternating.
const script = fileURLToPath(import.meta.url);
const median = (xs) => { const s = [...xs].sort((a, b) => a - b), m = s.length >> 1; return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2; };
const rows = [];
for (const name of names) {
  const ns = { nodrift: [], three: [] };
  const sums = { nodrift: new Set(), three: new Set() };
  for (let r = 0; r < RUNS; r++) {
    for (const impl of IMPLS) {
      const p = spawnSync(process.execPath, [script, "--child", name, impl], { encoding: "utf8" });
      let out = null;
      try { out = JSON.parse(p.stdout.trim().split("\n").pop()); } catch {}
      if (p.status !== 0 || !out || !Number.isFinite(out.ns)) die(`child ${name} ${impl} failed (exit ${p.status}):\n${p.stderr}${p.stdout}`);
      ns[impl].push(out.ns);
      sums[impl].add(out.checksum);
    }
  }
  // Deterministic code: a checksum that changes between runs means something is broken.
  for (const impl of IMPLS) if (sums[impl].size !== 1) die(`${name} ${impl}: checksum varies between runs: ${[...sums[impl]]}`);
  const [a, b] = IMPLS.map((impl) => median(ns[impl])), ratio = a / b;
  rows.push([name, a.toFixed(2), b.toFixed(2), `${ratio.toFixed(2)}x`, `<= ${cases[name].target}x`, ratio <= cases[name].target ? "PASS" : "FAIL"]);
}

const head = ["case", "nodrift ns/op", "three.js ns/op", "ratio", "target", "result"];
const about = `Node ${process.version}, median of ${RUNS} runs per implementation (each a fresh process), ` +
  `${ITERS} timed iterations after ${WARMUP} warm-up; ratio = nodrift / three.js`;
if (argv.includes("--markdown")) {
  console.log(`\`${["node scripts/bench-values.mjs", ...argv].join(" ")}\`: ${about}\n`);
  console.log(`| ${head.join(" | ")} |\n| --- | ---: | ---: | ---: | ---: | --- |`);
  for (const row of rows) console.log(`| ${row.join(" | ")} |`);
} else {
  console.log(`${about}\n`);
  const widths = head.map((h, k) => Math.max(h.length, ...rows.map((row) => row[k].length)));
  for (const row of [head, ...rows]) console.log(row.map((v, k) => (k ? v.padStart(widths[k]) : v.padEnd(widths[k]))).join("  "));
}
