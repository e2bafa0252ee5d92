// The seed's "set rotation" strategies on a column-major 4x4 matrix, changed in place.
import * as raw from "./nodrift_bg.js";
import { num, numbers, result, writeInto } from "./args.js";
import { putMatrix, Q, readQ, readV, V } from "./quat.js";
import { O, fail } from "./wasm.js";

// The shared arrays under module-local `var` names (why: see kernels.js, OP and RS).
var QA = Q;
var VA = V;

/** Runs `f` on the matrix `m` (read first, 16 numbers) and writes the result back into `m`. */
function inPlace(F, m, f) {
  putMatrix(F, "m", m, 16);
  const o = O();
  if (f() !== 0) throw fail(F);
  return writeInto(F, "m", m, Array.from(o.subarray(0, 16)));
}

/** Reads the rotation argument and returns its four numbers. */
function rotation(F, q) {
  readQ(F, "rotation", q);
  return [QA[0], QA[1], QA[2], QA[3]];
}

/**
 * The seed's first listing, in place on `m`: read the scale back from the column lengths,
 * rebuild the 3x3 from `rotation`, rescale. **It drifts**; kept, clearly named, to compare.
 */
export function setRotationNaive(m, q) {
  const F = "setRotationNaive";
  const [x, y, z, w] = rotation(F, q);
  return inPlace(F, m, () => raw.matrix_set_rotation_naive(x, y, z, w));
}

/** The seed's second listing, in place: the 3x3 becomes `rotation` times the given scale (drift-free). */
export function setRotationAndScale(m, q, a, b, c) {
  const F = "setRotationAndScale";
  const [x, y, z, w] = rotation(F, q);
  readV(F, "scale", a, b, c);
  const s = [VA[0], VA[1], VA[2]];
  return inPlace(F, m, () => raw.matrix_set_rotation_and_scale(x, y, z, w, s[0], s[1], s[2]));
}

/** The quantized-scale fix, in place: the scale read back is snapped to a multiple of `grid` first. */
export function setRotationQuantized(m, q, grid) {
  const F = "setRotationQuantized";
  const [x, y, z, w] = rotation(F, q);
  const g = num(F, "grid", grid);
  return inPlace(F, m, () => raw.matrix_set_rotation_quantized(x, y, z, w, g));
}

/** Gram-Schmidt re-orthonormalization of the upper 3x3 of `m`, in place, keeping column lengths. */
export function orthonormalizeGramSchmidt(m) {
  return inPlace("orthonormalizeGramSchmidt", m, () => raw.matrix_orthonormalize());
}

/** The column lengths of the upper 3x3 of `m` (as the naive strategy reads the scale). */
export function scaleOf(m, out = undefined) {
  const F = "scaleOf";
  putMatrix(F, "m", m, 16);
  const o = O();
  if (raw.matrix_scale_of() !== 0) throw fail(F);
  return result(F, out, o, 3);
}

/** The largest |cos| of the angle between two columns of the upper 3x3 (0: orthogonal). */
export function orthogonalityError(m) {
  const F = "orthogonalityError";
  putMatrix(F, "m", m, 16);
  const o = O();
  if (raw.matrix_orthogonality_error() !== 0) throw fail(F);
  return o[0];
}

/** `scale` snapped to the nearest non-zero multiple of `grid`, as `setRotationQuantized` does. */
export function quantizeScale(scale, grid, out = undefined) {
  const F = "quantizeScale";
  const s = numbers(F, "scale", scale, 3);
  const g = num(F, "grid", grid);
  const o = O();
  if (raw.matrix_quantize_scale(s[0], s[1], s[2], g) !== 0) throw fail(F);
  return result(F, out, o, 3);
}

