// The README's first JavaScript example runs as written (with the arrays and the three.js
// mesh it leaves to the reader filled in), and its comments' claims hold.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { fileURLToPath } from "node:url";

const readme = readFileSync(new URL("../../README.md", import.meta.url), "utf8");
const example = readme.match(/```js\n([\s\S]*?)```/)[1];
const dist = fileURLToPath(new URL("../../dist/nodrift.js", import.meta.url));

test("the README's JavaScript example runs and its claims hold", () => {
  assert.match(example, /from "nodrift";/);
  const given = `
    const translations = new Float32Array(3 * 1000).map((_, i) => i % 7);
    const rotations = new Float32Array(4 * 1000).map((_, i) => (i % 4 === 3 ? 1 : 0));
    const scales = new Float32Array(3 * 1000).fill(2);
    const instancedMesh = { instanceMatrix: { array: new Float32Array(16 * 1000) } };
  `;
  const checks = `
    const fail = (what) => { console.error(what); process.exit(1); };
    if (Math.abs(r.length() - 1) > 1e-7) fail("r drifted: " + r.length());
    if (!pose.scale.every((s) => s === Math.fround(1.7))) fail("scale changed: " + pose.scale);
    if (Trs.fromParts([0, 0, 0], Quat.identity(), [1, 2, 1]).tryMul(child) !== null) fail("tryMul did not report shear");
    if (q.isGimbalLocked("ZYX")) fail("locked");
    if (Math.abs(yaw - 0.3) > 1e-6 || Math.abs(pitch - 1.2) > 1e-6 || Math.abs(roll + 0.4) > 1e-6) fail("euler round trip");
    if (instancedMesh.instanceMatrix.array[15] !== 1 || matrices[16 * 999 + 12] !== translations[3 * 999]) fail("compose");
    if (out.array.length !== 4000) fail("buffer");
    console.log("ok");
  `;
  // The example imports the package by name and uses the arrays after `await init()`.
  const script = example
    .replace(/from "nodrift";/, `from ${JSON.stringify(dist)};`)
    .replace(/(await init\(\);[^\n]*\n)/, `$1${given}\n`) + checks;
  const res = spawnSync(process.execPath, ["--input-type=module", "-e", script], { encoding: "utf8" });
  assert.equal(res.status, 0, `${res.stderr}\n${res.stdout}`);
  assert.match(res.stdout, /ok/);
});
