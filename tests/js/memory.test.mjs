// Wasm memory: TransformPool views across its growth; values (Quat, Trs) never touch it;
// resources (TransformPool, DriftSimulator) give it back on free(), and the finalization
// registry frees the ones that were dropped without free().
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { test } from "node:test";
import init, { DriftSimulator, Quat, TransformPool, Trs, composeTrs, mulQuats } from "nodrift";

const { memory } = await init();

test("pool views: a stale view is detected, a fresh one reads and writes the same storage", () => {
  const pool = new TransformPool(8);
  const stale = pool.translations;
  stale.set([1, 2, 3], 3 * 5);
  const bufferBefore = memory.buffer;
  assert.equal(stale.buffer, bufferBefore);

  // Grow memory between calls: directly, and through a big allocation inside wasm.
  memory.grow(4);
  const big = new TransformPool(200_000);
  assert.notEqual(memory.buffer, bufferBefore, "memory grew");
  assert.equal(stale.length, 0, "the view taken before the growth is detached (this is the hazard)");
  stale[0] = 99; // a write to a detached view goes nowhere...
  assert.equal(stale[0], undefined);

  // ...but the getter always returns a view of the current memory, with the old contents.
  const fresh = pool.translations;
  assert.equal(fresh.buffer, memory.buffer);
  assert.deepEqual(Array.from(fresh.subarray(15, 18)), [1, 2, 3], "no stale read");
  assert.equal(pool.get(0).translation[0], 0, "the write to the stale view did not land anywhere");
  fresh[0] = 7;
  pool.rotations.set(Quat.fromAxisAngle(0, 0, 1, 1).toArray(), 4 * 5);
  pool.compose();
  const m = pool.matrices;
  assert.equal(m[12], 7, "the write through the fresh view reached wasm (no stale write)");
  assert.deepEqual(Array.from(m.subarray(16 * 5 + 12, 16 * 5 + 15)), [1, 2, 3]);
  assert.deepEqual(Array.from(m.subarray(16 * 5, 16 * 6)), Array.from(pool.get(5).toMat4()));

  // Views are 16-byte aligned and never overlap another pool's.
  for (const v of [pool.translations, pool.rotations, pool.scales, pool.matrices, big.matrices]) {
    assert.equal(v.byteOffset % 16, 0);
  }
  big.matrices.fill(5);
  assert.deepEqual(Array.from(pool.matrices.subarray(0, 4)), [1, 0, 0, 0]);
  big.free();
  pool.free();
});

test("batch functions keep working across memory growth (their arrays are copied per call)", () => {
  const out = new Float32Array(16);
  composeTrs(out, [1, 2, 3], [0, 0, 0, 1], [1, 1, 1]);
  memory.grow(1);
  composeTrs(out, [4, 5, 6], [0, 0, 0, 1], [1, 1, 1]);
  assert.deepEqual(Array.from(out.subarray(12)), [4, 5, 6, 1]);
});

test("10^6 value objects created and dropped leave wasm memory unchanged", () => {
  const buffer = memory.buffer;
  const bytes = buffer.byteLength;
  const step = Quat.fromAxisAngle(1, 2, 3, 1e-3);
  const t = Trs.fromParts([1, 2, 3], step, [1.5, 1.5, 1.5]);
  let q = Quat.identity();
  let sink = 0;
  for (let i = 0; i < 1_000_000; i++) {
    const k = i % 6;
    if (k === 0) sink += new Quat(0, 0, Math.sin(i), Math.cos(i)).w;
    else if (k === 1) sink += new Trs([i, 0, 0], q, [1, 2, 3]).translation[0];
    else if (k === 2) q = q.mul(step);
    else if (k === 3) sink += q.slerp(step, 0.5).w;
    else if (k === 4) sink += q.toEuler("ZYX")[0];
    else sink += t.toMat4()[12];
  }
  assert.ok(Number.isFinite(sink) && Math.abs(q.length() - 1) < 1e-6);
  assert.equal(memory.buffer, buffer, "memory never grew (the buffer was never replaced)");
  assert.equal(memory.buffer.byteLength, bytes);
});

test("resources freed in a loop do not grow wasm memory without bound", () => {
  const round = () => {
    const pool = new TransformPool(10_000);
    pool.rotations.fill(0.5);
    pool.compose();
    pool.free();
    const sim = new DriftSimulator({ seriesPointsPerDecade: 1000 });
    sim.step(2000);
    sim.series("naive");
    sim.free();
    // Batch calls in between: their staging area is kept, never re-allocated.
    mulQuats(new Float32Array(4 * 5000), new Float32Array(4 * 5000).fill(0.5), new Float32Array(4 * 5000).fill(0.5));
  };
  for (let i = 0; i < 5; i++) round();
  const settled = memory.buffer.byteLength;
  // 200 rounds leaked would be over 200 MB of pools alone.
  for (let i = 0; i < 200; i++) round();
  assert.equal(memory.buffer.byteLength, settled, `memory grew from ${settled} to ${memory.buffer.byteLength}`);
});

test("unfreed resources are reclaimed by the finalization registry", () => {
  // In a child process with --expose-gc: allocate many pools and simulators without free(),
  // collect, and check that wasm memory stops growing (the registry frees them).
  const script = `
    import init, { DriftSimulator, TransformPool } from "nodrift";
    const { memory } = await init();
    const tick = () => new Promise((r) => setTimeout(r, 0));
    async function round() {
      for (let i = 0; i < 200; i++) { new TransformPool(1000); new DriftSimulator().step(10); }
      for (let i = 0; i < 5; i++) { globalThis.gc(); await tick(); }
    }
    await round();
    const after1 = memory.buffer.byteLength;
    for (let k = 0; k < 6; k++) await round();
    console.log(JSON.stringify({ after1, after7: memory.buffer.byteLength }));
  `;
  const res = spawnSync(process.execPath, ["--expose-gc", "--input-type=module", "-e", script], { encoding: "utf8" });
  assert.equal(res.status, 0, res.stderr);
  const { after1, after7 } = JSON.parse(res.stdout);
  // 1200 pools of 1000 transforms leaked would need over 120 MB; reclaimed, the memory stays put.
  assert.ok(after7 - after1 < 4 << 20, `memory grew from ${after1} to ${after7}`);
});
