// TransformPool views across wasm memory growth, and the finalization registry as a safety net.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { test } from "node:test";
import init, { Quat, TransformPool, Trs, composeTrs } from "nodrift";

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

test("unfreed objects are reclaimed by the finalization registry", () => {
  // In a child process with --expose-gc: allocate many objects without free(), collect, and
  // check that wasm memory stops growing (the registry frees them).
  const script = `
    import init, { Quat, Trs } from "nodrift";
    const { memory } = await init();
    const tick = () => new Promise((r) => setTimeout(r, 0));
    async function round() {
      for (let i = 0; i < 50000; i++) { Quat.fromAxisAngle(1, 0, 0, i); new Trs(); }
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
  // 300k Quat + 300k Trs leaked would need over 20 MB; reclaimed, the memory stays put.
  assert.ok(after7 - after1 < 4 << 20, `memory grew from ${after1} to ${after7}`);
  void Quat;
  void Trs;
});
