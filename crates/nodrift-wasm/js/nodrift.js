// The npm package `nodrift`: the public API, written for JS over the private wasm surface.
//
//   wasm.js       loading the module once; the result, operand and staging areas; errors
//   args.js       reading and checking what users pass, before anything touches wasm memory
//   quat.js       `Quat`, a plain value
//   trs.js        `Trs` (the seed's Pose), `decompose`, `decomposePolar`
//   matrix.js     the seed's set-rotation strategies on 4x4 matrices
//   batch.js      batch functions over typed arrays, copied through the staging area in chunks
//   resources.js  `TransformPool`, `DriftSimulator`, `F32Buffer`: handles to wasm memory, with `free()`
//   tree.js       `TransformTree`: a scene hierarchy in wasm memory, world matrices in one call
export { default, initSync, isInitialized } from "./wasm.js";
export { Quat } from "./quat.js";
export { Trs, decompose, decomposePolar } from "./trs.js";
export {
  orthogonalityError, orthonormalizeGramSchmidt, quantizeScale, scaleOf, setRotationAndScale, setRotationNaive,
  setRotationQuantized,
} from "./matrix.js";
export {
  composeTrs, eulerToQuats, hamiltonQuats, mulMat4s, mulQuats, normalizeQuats, quatsToEuler, rotateVec3s, slerpQuats,
  slerpQuatsEach, transformPoints,
} from "./batch.js";
export { DriftSimulator, F32Buffer, TransformPool } from "./resources.js";
export { TransformTree } from "./tree.js";
