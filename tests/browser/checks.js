// The checks both browser tests run (the plain page and the Vite app): init twice, a few
// computations through the value classes, the batch API and the pool, and an error.
export async function runChecks(nd) {
  const { default: init, Quat, Trs, TransformPool, composeTrs, slerpQuats } = nd;
  const out = await init();
  const again = await init();
  const q = Quat.fromAxisAngle(0, 0, 1, Math.PI / 2);
  const v = q.rotateVec3(1, 0, 0);
  const euler = Quat.fromEuler(0.3, 0.2, 0.1, "ZYX").toEuler("ZYX");
  const mats = new Float32Array(32);
  composeTrs(mats, [1, 2, 3, 4, 5, 6], [...q.toArray(), 0, 0, 0, 1], [1, 1, 1, 2, 2, 2]);
  const slerped = new Float32Array(4);
  slerpQuats(slerped, [0, 0, 0, 1], q.toArray(), 0.5);
  const pool = new TransformPool(100);
  pool.translations.set([7, 8, 9], 3 * 99);
  out.memory.grow(1);
  pool.compose();
  const trs = Trs.fromMat4(Trs.fromParts([1, 2, 3], q, [2, 3, 4]).toMat4());
  let error = "";
  try {
    Quat.fromEuler(0, 0, 0, "XYQ");
  } catch (e) {
    error = `${e.constructor.name}: ${e.message}`;
  }
  const close = (a, b) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) < 1e-5);
  return {
    idempotent: out === again,
    rotate: close([...v], [0, 1, 0]),
    euler: close([...euler], [0.3, 0.2, 0.1]),
    compose: close([...mats.subarray(12, 16)], [1, 2, 3, 1]) && close([...mats.subarray(16 + 12, 32)], [4, 5, 6, 1]),
    slerp: close([...slerped], [0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)]),
    pool: close([...pool.matrices.subarray(16 * 99 + 12, 16 * 99 + 15)], [7, 8, 9]),
    decompose: close([...trs.scale], [2, 3, 4]),
    error: error.startsWith("Error: Quat.fromEuler: unknown Euler order \"XYQ\""),
  };
}

/** Runs the checks and reports to the page and to the test: `window.__result` or `window.__error`. */
export async function runAndReport(nd) {
  const out = document.getElementById("out");
  try {
    const result = await runChecks(nd);
    out.textContent = JSON.stringify(result, null, 2);
    window.__result = result;
  } catch (e) {
    window.__error = `${e?.constructor?.name}: ${e?.message}`;
    out.textContent = window.__error;
  }
}
