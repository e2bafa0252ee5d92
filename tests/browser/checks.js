// The checks both browser tests run (the plain page and the Vite app): init (twice, and
// initSync after it), a few computations through the value classes, the batch API and the
// pool, values as plain data (structuredClone, as postMessage copies them), and errors with codes.
export async function runChecks(nd) {
  const { default: init, initSync, Quat, Trs, TransformPool, composeTrs, hamiltonQuats, mulQuats, slerpQuats } = nd;
  const out = await init();
  const again = await init();
  const q = Quat.fromAxisAngle(0, 0, 1, Math.PI / 2);
  const v = q.rotateVec3(1, 0, 0);
  const euler = Quat.fromEuler(0.3, 0.2, 0.1, "ZYX").toEuler("ZYX");
  const mats = new Float32Array(32);
  composeTrs(mats, [1, 2, 3, 4, 5, 6], [...q.toArray(), 0, 0, 0, 1], [1, 1, 1, 2, 2, 2]);
  const slerped = new Float32Array(4);
  slerpQuats(slerped, [0, 0, 0, 1], q.toArray(), 0.5);
  // mul renormalizes, hamilton does not; the same in batch.
  const two = new Quat(0, 0, 0, 2);
  const products = [...two.mul(two).toArray(), ...two.hamilton(two).toArray(),
    ...mulQuats(new Float32Array(4), [0, 0, 0, 2], [0, 0, 0, 2]), ...hamiltonQuats(new Float32Array(4), [0, 0, 0, 2], [0, 0, 0, 2])];
  // A value is its own fields: a structured clone computes the same.
  const cloned = structuredClone(q);
  const clonedTrs = structuredClone(Trs.fromParts([1, 2, 3], q, [2, 2, 2]));
  const pool = new TransformPool(100);
  pool.translations.set([7, 8, 9], 3 * 99);
  out.memory.grow(1);
  pool.compose();
  const poolOk = [...pool.matrices.subarray(16 * 99 + 12, 16 * 99 + 15)];
  pool.free();
  pool.free();
  const trs = Trs.fromMat4(Trs.fromParts([1, 2, 3], q, [2, 3, 4]).toMat4());
  const stretch = Trs.fromParts([0, 0, 0], Quat.identity(), [2, 1, 1]);
  const turn = Trs.fromParts([0, 0, 0], Quat.fromAxisAngle(0, 0, 1, 0.5), [1, 1, 1]);
  const codeOf = (f) => {
    try {
      f();
    } catch (e) {
      return `${e.constructor.name} ${e.code}: ${e.message}`;
    }
    return "no error";
  };
  const error = codeOf(() => Quat.fromEuler(0, 0, 0, "XYQ"));
  const close = (a, b) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) < 1e-5);
  return {
    idempotent: out === again && initSync() === out && Object.isFrozen(out) && out.memory instanceof WebAssembly.Memory,
    rotate: close([...v], [0, 1, 0]),
    euler: close([...euler], [0.3, 0.2, 0.1]),
    compose: close([...mats.subarray(12, 16)], [1, 2, 3, 1]) && close([...mats.subarray(16 + 12, 32)], [4, 5, 6, 1]),
    slerp: close([...slerped], [0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)]),
    mul: close(products, [0, 0, 0, 1, 0, 0, 0, 4, 0, 0, 0, 1, 0, 0, 0, 4]),
    plain: Object.keys(q).join() === "x,y,z,w" && close([...Quat.prototype.rotateVec3.call(cloned, 1, 0, 0)], [...v]) &&
      close([...Trs.prototype.toMat4.call(clonedTrs)], [...Trs.fromParts([1, 2, 3], q, [2, 2, 2]).toMat4()]),
    pool: close(poolOk, [7, 8, 9]) && codeOf(() => pool.compose()).startsWith("Error FREED: TransformPool.compose:"),
    decompose: close([...trs.scale], [2, 3, 4]),
    shear: codeOf(() => stretch.mul(turn)).startsWith("Error SHEAR: Trs.mul: matrix has shear") && stretch.tryMul(turn) === null,
    error: error.startsWith("Error UNKNOWN_EULER_ORDER: Quat.fromEuler: unknown Euler order \"XYQ\""),
    typeError: codeOf(() => q.rotateVec3("1", 0, 0)).startsWith("TypeError undefined: Quat.rotateVec3:"),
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
