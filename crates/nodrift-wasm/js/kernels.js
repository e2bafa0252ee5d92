// The value operations that run in JS: each one the core's own formula, operation for
// operation, so that it gives the core's bits (see "Where the math runs" in docs/design.md).
//
// Why this works: JS numbers are f64, the core's f64 arithmetic is plain IEEE (no fused
// multiply-add, no reassociation), and `Math.fround` is exact f32 rounding. An f32 operation
// is one f64 operation rounded by `fround` (f64 holds the exact product of two f32, and for
// +, -, *, / and sqrt, rounding first to f64 and then to f32 gives the correctly rounded f32:
// f64 has more than 2 x 24 + 2 bits). The one trigonometric function, `atan2`, is a port of the
// core's own fdlibm code, never `Math.atan2`, which engines implement differently.
//
// Every kernel takes f32 operands (a quaternion kernel as arguments the caller has rounded with
// `Math.fround`, a transform kernel from `A`, which rounds them as they are stored), as the
// wasm boundary rounds its `f32` arguments. It writes its results into `K` and returns `true`,
// or returns `false`, writing nothing the caller may read, where the core would fail or take a
// path that is not ported (a TRS product or inverse that must be decomposed). The caller then
// calls the wasm twin, which gives the result or the error. So a kernel and its twin never
// disagree on which inputs succeed.
//
// Each kernel names its twin (the raw export of crates/nodrift-wasm and the core function
// behind it) in the line above it; tests/js/twins.test.mjs holds every export of this file to
// its twin, bit for bit, and fails for an export it does not know.

// `var`, not `const`: see OP and RS below.
var fr = Math.fround;
var abs = Math.abs;
var sqrt = Math.sqrt;
var isFinite = Number.isFinite;
const PI = Math.PI;
const FRAC_PI_2 = PI / 2;
const FRAC_PI_4 = PI / 4;

/**
 * The operands of the next transform kernel call (10 to 21 numbers): callers write them here.
 * A Float32Array, so a store rounds to f32 exactly as the wasm boundary rounds an `f32`
 * argument. (Doubles passed to a call that V8 does not inline are boxed, one allocation each;
 * stores into a typed array are not. The quaternion kernels are small enough to be inlined,
 * so they take arguments: V8 inlines a function of at most 460 bytes of bytecode.)
 */
export const A = new Float32Array(24);
/** The results of the last kernel (read them at once: the next kernel overwrites them). */
export const K = new Float64Array(16);

// Module-local names of the shared typed arrays, as `var`: an imported or exported binding,
// and a module-level `const` too, is read with a hole check (V8 checks for the temporal dead
// zone), bytecode that counts against V8's inlining budget for hot functions; a `var` is not.
var OP = A;
var RS = K;

// ---------------------------------------------------------------------------------------------
// fdlibm's atan2: a port of crates/nodrift/src/fmath.rs, constant for constant.

// The core's ATAN_HI[0], ATAN_LO[0, 1, 3] (ATAN_HI[1] is pi/4; index 2 is never selected).
const ATAN_HI0 = 4.63647609000806093515e-1;
const ATAN_LO0 = 2.26987774529616870924e-17;
const ATAN_LO1 = 3.06161699786838301793e-17;
const ATAN_LO3 = 6.12323399573676603587e-17;
const AT0 = 3.33333333333329318027e-1;
const AT1 = -1.99999999998764832476e-1;
const AT2 = 1.42857142725034663711e-1;
const AT3 = -1.11111104054623557880e-1;
const AT4 = 9.09088713343650656196e-2;
const AT5 = -7.69187620504482999495e-2;
const AT6 = 6.66107313738753120669e-2;
const AT7 = -5.83357013379057348645e-2;
const AT8 = 4.97687799461593236017e-2;
const AT9 = -3.65315727442169155270e-2;
const AT10 = 1.62858201153657823623e-2;

/** `fmath::atan_unit`: `atan(x)` for `0 <= x <= 1`. */
function atanUnit(x0) {
  let id = -1;
  let x = x0;
  if (x0 < 0.4375) {
    id = -1;
  } else if (x0 < 0.6875) {
    id = 0;
    x = (2.0 * x0 - 1.0) / (2.0 + x0);
  } else {
    id = 1;
    x = (x0 - 1.0) / (x0 + 1.0);
  }
  const z = x * x;
  const w = z * z;
  const s1 = z * (AT0 + w * (AT2 + w * (AT4 + w * (AT6 + w * (AT8 + w * AT10)))));
  const s2 = w * (AT1 + w * (AT3 + w * (AT5 + w * (AT7 + w * AT9))));
  if (id < 0) return x - x * (s1 + s2);
  return id === 0 ? ATAN_HI0 - (x * (s1 + s2) - ATAN_LO0 - x) : FRAC_PI_4 - (x * (s1 + s2) - ATAN_LO1 - x);
}

/** `fmath::atan2` for finite arguments (the zeros as C99 Annex F and the core's libm give them). */
function atan2(y, x) {
  const ay = abs(y);
  const ax = abs(x);
  if (ay === 0) {
    // atan2(+-0, x): +-0 for x > 0 or +0, +-pi for x < 0 or -0.
    const negX = x < 0 || (x === 0 && 1 / x < 0);
    return negX ? (1 / y < 0 ? -PI : PI) : y;
  }
  if (ax === 0) return y < 0 ? -FRAC_PI_2 : FRAC_PI_2;
  let a = ay <= ax ? atanUnit(ay / ax) : FRAC_PI_2 - atanUnit(ax / ay) + ATAN_LO3;
  if (x < 0) a = PI - a + 2.0 * ATAN_LO3;
  return y < 0 ? -a : a;
}

// ---------------------------------------------------------------------------------------------
// Quaternions (crates/nodrift/src/quat.rs, interp.rs, euler.rs).

/** Whether four numbers are all finite. */
function finite4(x, y, z, w) {
  return isFinite(x) && isFinite(y) && isFinite(z) && isFinite(w);
}

// twin: quat_pair(MUL) -> nodrift::quat::mul
export function quatMul(x0, y0, z0, w0, x1, y1, z1, w1) {
  if (!finite4(x0, y0, z0, w0) || !finite4(x1, y1, z1, w1)) return false;
  const x = w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1;
  const y = w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1;
  const z = w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1;
  const w = w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1;
  const n = x * x + y * y + z * z + w * w;
  let k;
  if (abs(n - 1.0) < 1e-4) k = 1.5 - 0.5 * n;
  else if (n > 0.0) k = 1.0 / sqrt(n);
  else return false;
  RS[0] = fr(x * k);
  RS[1] = fr(y * k);
  RS[2] = fr(z * k);
  RS[3] = fr(w * k);
  return true;
}

/** glam's f32 `Quat * Quat` as its SIMD128 code computes it (lane by lane) into `RS[at..]`. */
function hamiltonF32(ax, ay, az, aw, bx, by, bz, bw, at) {
  RS[at] = fr(fr(fr(aw * bx) + fr(ax * bw)) + fr(fr(ay * bz) - fr(az * by)));
  RS[at + 1] = fr(fr(fr(aw * by) - fr(ax * bz)) + fr(fr(ay * bw) + fr(az * bx)));
  RS[at + 2] = fr(fr(fr(aw * bz) + fr(ax * by)) + fr(fr(az * bw) - fr(ay * bx)));
  RS[at + 3] = fr(fr(fr(aw * bw) - fr(ax * bx)) + fr(-fr(ay * by) - fr(az * bz)));
}

// twin: quat_pair(HAMILTON) -> nodrift::quat::hamilton (glam's `*`)
export function quatHamilton(x0, y0, z0, w0, x1, y1, z1, w1) {
  if (!finite4(x0, y0, z0, w0) || !finite4(x1, y1, z1, w1)) return false;
  hamiltonF32(x0, y0, z0, w0, x1, y1, z1, w1, 0);
  return finite4(RS[0], RS[1], RS[2], RS[3]);
}

// twin: quat_pair(DOT) -> nodrift::quat::dot (RS[0], f64)
export function quatDot(x0, y0, z0, w0, x1, y1, z1, w1) {
  if (!finite4(x0, y0, z0, w0) || !finite4(x1, y1, z1, w1)) return false;
  RS[0] = x0 * x1 + y0 * y1 + z0 * z1 + w0 * w1;
  return true;
}

// twin: quat_pair(EQUALS) -> glam's `Quat::abs_diff_eq` (RS[0]: 1 or 0)
export function quatEquals(ax, ay, az, aw, bx, by, bz, bw, e) {
  RS[0] =
    abs(fr(ax - bx)) <= e && abs(fr(ay - by)) <= e && abs(fr(az - bz)) <= e &&
    abs(fr(aw - bw)) <= e ? 1 : 0;
  return true;
}

/** `unitF64`'s result. */
const U = new Float64Array(4);
/** `quat::unit_f64` into `U`; false for a non-finite or zero quaternion. */
function unitF64(x, y, z, w) {
  if (!finite4(x, y, z, w)) return false;
  const len = sqrt(x * x + y * y + z * z + w * w);
  if (len === 0) return false;
  U[0] = x / len;
  U[1] = y / len;
  U[2] = z / len;
  U[3] = w / len;
  return true;
}

/** `2 atan2(|v|, |w|)` of `a^-1 b` for unit f64 quaternions: `quat::angle_between_f64`. */
function angleBetweenF64(ax, ay, az, aw, bx, by, bz, bw) {
  // conjugate(a) * b, glam's DQuat product.
  const x0 = -ax;
  const y0 = -ay;
  const z0 = -az;
  const dx = aw * bx + x0 * bw + y0 * bz - z0 * by;
  const dy = aw * by - x0 * bz + y0 * bw + z0 * bx;
  const dz = aw * bz + x0 * by - y0 * bx + z0 * bw;
  const dw = aw * bw - x0 * bx - y0 * by - z0 * bz;
  return 2.0 * atan2(sqrt(dx * dx + dy * dy + dz * dz), abs(dw));
}

// twin: quat_pair(ANGLE) -> nodrift::quat::angle_between (RS[0], f32)
export function quatAngleTo(ax, ay, az, aw, bx, by, bz, bw) {
  if (!unitF64(ax, ay, az, aw)) return false;
  const x0 = U[0];
  const y0 = U[1];
  const z0 = U[2];
  const w0 = U[3];
  if (!unitF64(bx, by, bz, bw)) return false;
  RS[0] = fr(angleBetweenF64(x0, y0, z0, w0, U[0], U[1], U[2], U[3]));
  return true;
}

// twin: quat_conjugate -> nodrift::quat::conjugate (glam's f32 conjugate)
export function quatConjugate(a, b, c, d) {
  if (!finite4(a, b, c, d)) return false;
  RS[0] = -a;
  RS[1] = -b;
  RS[2] = -c;
  RS[3] = d;
  return true;
}

// twin: quat_inverse -> nodrift::quat::inverse
export function quatInverse(a, b, c, d) {
  if (!finite4(a, b, c, d)) return false;
  const n = a * a + b * b + c * c + d * d;
  if (n === 0 || !isFinite(n)) return false;
  const r = 1.0 / n;
  const ix = fr(-a * r);
  const iy = fr(-b * r);
  const iz = fr(-c * r);
  const iw = fr(d * r);
  if (!finite4(ix, iy, iz, iw)) return false;
  RS[0] = ix;
  RS[1] = iy;
  RS[2] = iz;
  RS[3] = iw;
  return true;
}

// twin: quat_normalize -> nodrift::quat::normalize
export function quatNormalize(x, y, z, w) {
  // unitF64, written out (see rotateVec3).
  if (!finite4(x, y, z, w)) return false;
  const len = sqrt(x * x + y * y + z * z + w * w);
  if (len === 0) return false;
  RS[0] = fr(x / len);
  RS[1] = fr(y / len);
  RS[2] = fr(z / len);
  RS[3] = fr(w / len);
  return true;
}

// twin: quat_length -> nodrift::quat::length (RS[0], f64)
export function quatLength(a, b, c, d) {
  if (!finite4(a, b, c, d)) return false;
  RS[0] = sqrt(a * a + b * b + c * c + d * d);
  return true;
}

// twin: quat_rotate_vec3 -> nodrift::quat::rotate_vec3
export function quatRotateVec3(x, y, z, w, a, b, c) {
  if (!isFinite(a) || !isFinite(b) || !isFinite(c)) return false;
  // unitF64 and glam's DQuat * DVec3, written out: V8 inlines small functions only up to a budget, and a
  // call it does not inline boxes every double argument (an allocation each).
  if (!finite4(x, y, z, w)) return false;
  const len = sqrt(x * x + y * y + z * z + w * w);
  if (len === 0) return false;
  const qx = x / len;
  const qy = y / len;
  const qz = z / len;
  const qw = w / len;
  const b2 = qx * qx + qy * qy + qz * qz;
  const k1 = qw * qw - b2;
  const d = (a * qx + b * qy + c * qz) * 2.0;
  const k3 = qw * 2.0;
  const rx = fr(a * k1 + qx * d + (qy * c - b * qz) * k3);
  const ry = fr(b * k1 + qy * d + (qz * a - c * qx) * k3);
  const rz = fr(c * k1 + qz * d + (qx * b - a * qy) * k3);
  if (!isFinite(rx) || !isFinite(ry) || !isFinite(rz)) return false;
  RS[0] = rx;
  RS[1] = ry;
  RS[2] = rz;
  return true;
}

/** glam's `DMat3::from_quat` of a unit f64 quaternion, rounded to f32, column-major into K. */
function mat3F64(x, y, z, w, four) {
  const x2 = x + x;
  const y2 = y + y;
  const z2 = z + z;
  const xx = x * x2;
  const xy = x * y2;
  const xz = x * z2;
  const yy = y * y2;
  const yz = y * z2;
  const zz = z * z2;
  const wx = w * x2;
  const wy = w * y2;
  const wz = w * z2;
  const s = four ? 4 : 3;
  RS[0] = fr(1.0 - (yy + zz));
  RS[1] = fr(xy + wz);
  RS[2] = fr(xz - wy);
  RS[s] = fr(xy - wz);
  RS[s + 1] = fr(1.0 - (xx + zz));
  RS[s + 2] = fr(yz + wx);
  RS[2 * s] = fr(xz + wy);
  RS[2 * s + 1] = fr(yz - wx);
  RS[2 * s + 2] = fr(1.0 - (xx + yy));
  if (four) {
    RS[3] = 0;
    RS[7] = 0;
    RS[11] = 0;
    RS[12] = 0;
    RS[13] = 0;
    RS[14] = 0;
    RS[15] = 1;
  }
}

// twin: quat_to_mat3 -> nodrift::quat::to_mat3
export function quatToMat3(x, y, z, w) {
  if (!unitF64(x, y, z, w)) return false;
  mat3F64(U[0], U[1], U[2], U[3], false);
  return true;
}

// twin: quat_to_mat4 -> Mat4::from_mat3(nodrift::quat::to_mat3)
export function quatToMat4(x, y, z, w) {
  if (!unitF64(x, y, z, w)) return false;
  mat3F64(U[0], U[1], U[2], U[3], true);
  return true;
}

// twin: quat_interp(NLERP) -> nodrift::interp::nlerp
export function quatNlerp(ax, ay, az, aw, bx, by, bz, bw, t) {
  if (!isFinite(t)) return false;
  // unitF64 of each, written out (see quatRotateVec3).
  if (!finite4(ax, ay, az, aw) || !finite4(bx, by, bz, bw)) return false;
  const la = sqrt(ax * ax + ay * ay + az * az + aw * aw);
  const lb = sqrt(bx * bx + by * by + bz * bz + bw * bw);
  if (la === 0 || lb === 0) return false;
  const x0 = ax / la;
  const y0 = ay / la;
  const z0 = az / la;
  const w0 = aw / la;
  let x1 = bx / lb;
  let y1 = by / lb;
  let z1 = bz / lb;
  let w1 = bw / lb;
  if (x0 * x1 + y0 * y1 + z0 * z1 + w0 * w1 < 0) {
    x1 = -x1;
    y1 = -y1;
    z1 = -z1;
    w1 = -w1;
  }
  const s = 1.0 - t;
  const x = x0 * s + x1 * t;
  const y = y0 * s + y1 * t;
  const z = z0 * s + z1 * t;
  const w = w0 * s + w1 * t;
  const len = sqrt(x * x + y * y + z * z + w * w);
  if (len === 0 || !isFinite(len)) return false;
  RS[0] = fr(x / len);
  RS[1] = fr(y / len);
  RS[2] = fr(z / len);
  RS[3] = fr(w / len);
  return true;
}

// ---------------------------------------------------------------------------------------------
// Transforms (crates/nodrift/src/trs.rs): ten numbers `tx ty tz rx ry rz rw sx sy sz`.

// twin: trs_single(TO_MAT4) -> nodrift::trs::Trs::to_mat4 (glam's f32 from_scale_rotation_translation)
export function trsToMat4() {
  // One load of each shared array (a `var` is re-read at every use), results in locals, one
  // finiteness test for all of them: V8 does not inline this kernel (too large), so it is
  // written to do as little besides the arithmetic as it can.
  const op = OP;
  const rs = RS;
  const px0 = op[0];
  const py0 = op[1];
  const pz0 = op[2];
  const x = op[3];
  const y = op[4];
  const z = op[5];
  const w = op[6];
  const ax = op[7];
  const ay = op[8];
  const az = op[9];
  // Finite inputs, tested as one sum: x - x is 0 for a finite x and NaN otherwise.
  if (px0 - px0 + (py0 - py0) + (pz0 - pz0) + (x - x) + (y - y) + (z - z) + (w - w) + (ax - ax) + (ay - ay) + (az - az) !== 0) {
    return false;
  }
  const x2 = fr(x + x);
  const y2 = fr(y + y);
  const z2 = fr(z + z);
  const xx = fr(x * x2);
  const xy = fr(x * y2);
  const xz = fr(x * z2);
  const yy = fr(y * y2);
  const yz = fr(y * z2);
  const zz = fr(z * z2);
  const wx = fr(w * x2);
  const wy = fr(w * y2);
  const wz = fr(w * z2);
  const m0 = fr(fr(1 - fr(yy + zz)) * ax);
  const m1 = fr(fr(xy + wz) * ax);
  const m2 = fr(fr(xz - wy) * ax);
  const m4 = fr(fr(xy - wz) * ay);
  const m5 = fr(fr(1 - fr(xx + zz)) * ay);
  const m6 = fr(fr(yz + wx) * ay);
  const m8 = fr(fr(xz + wy) * az);
  const m9 = fr(fr(yz - wx) * az);
  const m10 = fr(fr(1 - fr(xx + yy)) * az);
  // `fits`: an f32 overflow is an error (the twin reports it).
  if (m0 - m0 + (m1 - m1) + (m2 - m2) + (m4 - m4) + (m5 - m5) + (m6 - m6) + (m8 - m8) + (m9 - m9) + (m10 - m10) !== 0) return false;
  rs[0] = m0;
  rs[1] = m1;
  rs[2] = m2;
  rs[3] = 0 * ax;
  rs[4] = m4;
  rs[5] = m5;
  rs[6] = m6;
  rs[7] = 0 * ay;
  rs[8] = m8;
  rs[9] = m9;
  rs[10] = m10;
  rs[11] = 0 * az;
  rs[12] = px0;
  rs[13] = py0;
  rs[14] = pz0;
  rs[15] = 1;
  return true;
}

// twin: trs_transform -> nodrift::trs::Trs::transform_point (point 1) / transform_vector (0)
export function trsTransform(point) {
  const a = OP[0];
  const b = OP[1];
  const c = OP[2];
  const x = OP[3];
  const y = OP[4];
  const z = OP[5];
  const w = OP[6];
  const s0 = OP[7];
  const s1 = OP[8];
  const s2 = OP[9];
  const v0 = OP[10];
  const v1 = OP[11];
  const v2 = OP[12];
  // Finite inputs, as one sum (see trsInverse).
  if (a - a + (b - b) + (c - c) + (x - x) + (y - y) + (z - z) + (w - w) + (s0 - s0) + (s1 - s1) + (s2 - s2) !== 0) return false;
  if (v0 - v0 + (v1 - v1) + (v2 - v2) !== 0) return false;
  // R (S v) in f64 (glam's DQuat * DVec3), plus T for a point; written out (see quatRotateVec3).
  const px = s0 * v0;
  const py = s1 * v1;
  const pz = s2 * v2;
  const b2 = x * x + y * y + z * z;
  const k1 = w * w - b2;
  const d = (px * x + py * y + pz * z) * 2.0;
  const k3 = w * 2.0;
  const ox = px * k1 + x * d + (y * pz - py * z) * k3;
  const oy = py * k1 + y * d + (z * px - pz * x) * k3;
  const oz = pz * k1 + z * d + (x * py - px * y) * k3;
  const rx = point === 1 ? fr(ox + a) : fr(ox);
  const ry = point === 1 ? fr(oy + b) : fr(oy);
  const rz = point === 1 ? fr(oz + c) : fr(oz);
  RS[0] = rx;
  RS[1] = ry;
  RS[2] = rz;
  return isFinite(rx) && isFinite(ry) && isFinite(rz);
}

/** Whether RS[0..10] (a transform just written) is finite: `trs::fits`. */
function fits10() {
  for (let i = 0; i < 10; i++) if (!isFinite(RS[i])) return false;
  return true;
}

// twin: trs_single(INVERSE) -> nodrift::trs::Trs::inverse (closed forms; decomposition in wasm)
export function trsInverse() {
  const a = OP[0];
  const b = OP[1];
  const c = OP[2];
  const x = OP[3];
  const y = OP[4];
  const z = OP[5];
  const w = OP[6];
  const s0 = OP[7];
  const s1 = OP[8];
  const s2 = OP[9];
  // Finite inputs, as one sum (x - x is 0 for a finite x, NaN otherwise); helpers written out
  // (see quatRotateVec3).
  if (a - a + (b - b) + (c - c) + (x - x) + (y - y) + (z - z) + (w - w) + (s0 - s0) + (s1 - s1) + (s2 - s2) !== 0) return false;
  if (s0 === 0 || s1 === 0 || s2 === 0) return false;
  if (s0 === s1 && s1 === s2) {
    // R^T t in f64 with the f32 conjugate (glam's DQuat * DVec3), then scaled by 1 / s in f64.
    const cx = -x;
    const cy = -y;
    const cz = -z;
    const b2 = cx * cx + cy * cy + cz * cz;
    const k1 = w * w - b2;
    const d = (a * cx + b * cy + c * cz) * 2.0;
    const k3 = w * 2.0;
    const ox = a * k1 + cx * d + (cy * c - b * cz) * k3;
    const oy = b * k1 + cy * d + (cz * a - c * cx) * k3;
    const oz = c * k1 + cz * d + (cx * b - a * cy) * k3;
    const k = 1.0 / s0;
    const inv = fr(1 / s0);
    RS[0] = fr(-ox * k);
    RS[1] = fr(-oy * k);
    RS[2] = fr(-oz * k);
    RS[3] = cx;
    RS[4] = cy;
    RS[5] = cz;
    RS[6] = w;
    RS[7] = inv;
    RS[8] = inv;
    RS[9] = inv;
    return fits10();
  }
  if (x === 0 && y === 0 && z === 0 && abs(w) === 1) {
    const i0 = fr(1 / s0);
    const i1 = fr(1 / s1);
    const i2 = fr(1 / s2);
    RS[0] = fr(-a * i0);
    RS[1] = fr(-b * i1);
    RS[2] = fr(-c * i2);
    RS[3] = 0;
    RS[4] = 0;
    RS[5] = 0;
    RS[6] = 1;
    RS[7] = i0;
    RS[8] = i1;
    RS[9] = i2;
    return fits10();
  }
  return false;
}

// twin: trs_pair(MUL) -> nodrift::trs::Trs::try_mul (closed forms; decomposition in wasm)
export function trsMul() {
  const a0 = OP[0];
  const a1 = OP[1];
  const a2 = OP[2];
  const ax = OP[3];
  const ay = OP[4];
  const az = OP[5];
  const aw = OP[6];
  const as0 = OP[7];
  const as1 = OP[8];
  const as2 = OP[9];
  const b0 = OP[10];
  const b1 = OP[11];
  const b2 = OP[12];
  const bx = OP[13];
  const by = OP[14];
  const bz = OP[15];
  const bw = OP[16];
  const bs0 = OP[17];
  const bs1 = OP[18];
  const bs2 = OP[19];
  // Finite inputs, as one sum (see trsInverse); helpers written out (see quatRotateVec3).
  const fa = a0 - a0 + (a1 - a1) + (a2 - a2) + (ax - ax) + (ay - ay) + (az - az) + (aw - aw) + (as0 - as0) + (as1 - as1) + (as2 - as2);
  const fb = b0 - b0 + (b1 - b1) + (b2 - b2) + (bx - bx) + (by - by) + (bz - bz) + (bw - bw) + (bs0 - bs0) + (bs1 - bs1) + (bs2 - bs2);
  if (fa + fb !== 0) return false;
  const uniform = as0 === as1 && as1 === as2;
  if (!uniform && !(bx === 0 && by === 0 && bz === 0 && abs(bw) === 1)) return false;
  // Trs::transform_point of b's translation by a: R (S p) + T in f64.
  const px = as0 * b0;
  const py = as1 * b1;
  const pz = as2 * b2;
  const q2 = ax * ax + ay * ay + az * az;
  const k1 = aw * aw - q2;
  const d = (px * ax + py * ay + pz * az) * 2.0;
  const k3 = aw * 2.0;
  RS[0] = fr(px * k1 + ax * d + (ay * pz - py * az) * k3 + a0);
  RS[1] = fr(py * k1 + ay * d + (az * px - pz * ax) * k3 + a1);
  RS[2] = fr(pz * k1 + az * d + (ax * py - px * ay) * k3 + a2);
  // glam's f32 Quat * Quat (SIMD128 lane order: see hamiltonF32).
  RS[3] = fr(fr(fr(aw * bx) + fr(ax * bw)) + fr(fr(ay * bz) - fr(az * by)));
  RS[4] = fr(fr(fr(aw * by) - fr(ax * bz)) + fr(fr(ay * bw) + fr(az * bx)));
  RS[5] = fr(fr(fr(aw * bz) + fr(ax * by)) + fr(fr(az * bw) - fr(ay * bx)));
  RS[6] = fr(fr(fr(aw * bw) - fr(ax * bx)) + fr(-fr(ay * by) - fr(az * bz)));
  RS[7] = fr(as0 * bs0);
  RS[8] = fr(as1 * bs1);
  RS[9] = fr(as2 * bs2);
  return fits10();
}

