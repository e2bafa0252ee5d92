// `npm run bench`: nodrift's batch calls against gl-matrix and three.js loops, in one Node
// process, on the same data. Prints the median time per element of each and the ratios.
//
//   node scripts/bench.mjs [--n 10000] [--runs 25] [--markdown]
//
// Each library gets its idiomatic fast path: gl-matrix functions on Float32Array views made
// once (no allocation in the loop), three.js's flat-array helpers where it has them
// (multiplyQuaternionsFlat, slerpFlat) and reused objects otherwise; nodrift one batch call
// per run (its arrays copied into and out of wasm memory each call) and, for compose, a
// TransformPool whose data already lives in wasm memory (no copies).
import { existsSync } from "node:fs";
import { join } from "node:path";
import { fail, root } from "./lib.mjs";

const arg = (name, dflt) => {
  const i = process.argv.indexOf(name);
  return i >= 0 ? Number(process.argv[i + 1]) : dflt;
};
const N = arg("--n", 10000);
const RUNS = arg("--runs", 25);
const markdown = process.argv.includes("--markdown");

if (!existsSync(join(root, "dist", "nodrift_bg.wasm"))) fail("dist/ is missing: run `npm run build` first");
const nd = await import("nodrift");
await nd.default();
const { default: glm } = await import("gl-matrix");
const THREE = await import("three");
const { quat, mat4, vec3 } = glm;

// Data: N random unit quaternions (two sets), translations, scales, points, one matrix.
let seed = 12345;
const rand = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
const quats = (n) => {
  const a = new Float32Array(4 * n);
  for (let i = 0; i < n; i++) {
    const q = [rand(), rand(), rand(), rand()];
    const l = Math.hypot(...q);
    a.set(q.map((v) => v / l), 4 * i);
  }
  return a;
};
const vecs = (n, s = 10) => new Float32Array(3 * n).map(() => rand() * s);
const A = quats(N);
const B = quats(N);
const T = vecs(N);
const S = vecs(N, 2);
const P = vecs(N);
const M = nd.Trs.fromParts([1, 2, 3], nd.Quat.fromAxisAngle(1, 2, 3, 0.7), [2, 1, 0.5]).toMat4();
const outQ = new Float32Array(4 * N);
const outM = new Float32Array(16 * N);
const outP = new Float32Array(3 * N);

// gl-matrix works on one small array per value: views made once, outside the timed loop.
const views = (arr, k) => Array.from({ length: arr.length / k }, (_, i) => arr.subarray(k * i, k * i + k));
const vA = views(A, 4);
const vB = views(B, 4);
const vT = views(T, 3);
const vS = views(S, 3);
const vP = views(P, 3);
const vOutQ = views(outQ, 4);
const vOutM = views(outM, 16);
const vOutP = views(outP, 3);

// three.js objects, reused.
const tq = new THREE.Quaternion();
const tv = new THREE.Vector3();
const ts = new THREE.Vector3();
const tm = new THREE.Matrix4();
const tM = new THREE.Matrix4().fromArray(M);

const pool = new nd.TransformPool(N);
pool.translations.set(T);
pool.rotations.set(A);
pool.scales.set(S);

const cases = {
  "quat multiply": {
    "gl-matrix": () => { for (let i = 0; i < N; i++) quat.multiply(vOutQ[i], vA[i], vB[i]); },
    "three.js": () => { for (let i = 0; i < N; i++) THREE.Quaternion.multiplyQuaternionsFlat(outQ, 4 * i, A, 4 * i, B, 4 * i); },
    "nodrift mulQuats": () => nd.mulQuats(outQ, A, B),
  },
  "TRS compose": {
    "gl-matrix": () => { for (let i = 0; i < N; i++) mat4.fromRotationTranslationScale(vOutM[i], vA[i], vT[i], vS[i]); },
    "three.js": () => {
      for (let i = 0; i < N; i++) {
        tm.compose(tv.fromArray(T, 3 * i), tq.fromArray(A, 4 * i), ts.fromArray(S, 3 * i)).toArray(outM, 16 * i);
      }
    },
    "nodrift composeTrs": () => nd.composeTrs(outM, T, A, S),
    "nodrift TransformPool.compose": () => pool.compose(),
  },
  slerp: {
    "gl-matrix": () => { for (let i = 0; i < N; i++) quat.slerp(vOutQ[i], vA[i], vB[i], 0.3); },
    "three.js": () => { for (let i = 0; i < N; i++) THREE.Quaternion.slerpFlat(outQ, 4 * i, A, 4 * i, B, 4 * i, 0.3); },
    "nodrift slerpQuats": () => nd.slerpQuats(outQ, A, B, 0.3),
  },
  "transform points": {
    "gl-matrix": () => { for (let i = 0; i < N; i++) vec3.transformMat4(vOutP[i], vP[i], M); },
    "three.js": () => { for (let i = 0; i < N; i++) tv.fromArray(P, 3 * i).applyMatrix4(tM).toArray(outP, 3 * i); },
    "nodrift transformPoints": () => nd.transformPoints(outP, M, P),
  },
};

function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s[s.length >> 1];
}

function time(fn) {
  for (let i = 0; i < 5; i++) fn(); // warm up (JIT, wasm tier-up)
  const samples = [];
  for (let r = 0; r < RUNS; r++) {
    const t0 = process.hrtime.bigint();
    fn();
    samples.push(Number(process.hrtime.bigint() - t0) / N);
  }
  return median(samples);
}

const rows = [];
for (const [op, libs] of Object.entries(cases)) {
  const results = Object.entries(libs).map(([lib, fn]) => [lib, time(fn)]);
  const ours = results.find(([lib]) => lib.startsWith("nodrift"))[1];
  for (const [lib, ns] of results) rows.push([op, lib, ns, ns / ours]);
}

const simd = WebAssembly.validate(new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]));
console.log(`nodrift bench: ${N} elements, median of ${RUNS} runs, Node ${process.versions.node}, SIMD128 ${simd ? "available" : "unavailable"}`);
console.log("ratio = time of the row / time of the first nodrift row of the operation (higher: nodrift faster)\n");
if (markdown) {
  console.log("| operation | implementation | ns / element | ratio |");
  console.log("| --- | --- | ---: | ---: |");
  for (const [op, lib, ns, ratio] of rows) console.log(`| ${op} | ${lib} | ${ns.toFixed(2)} | ${ratio.toFixed(2)} |`);
} else {
  for (const [op, lib, ns, ratio] of rows) {
    console.log(`${op.padEnd(18)} ${lib.padEnd(32)} ${ns.toFixed(2).padStart(8)} ns ${ratio.toFixed(2).padStart(7)}x`);
  }
}
