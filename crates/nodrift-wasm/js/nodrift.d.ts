// Types of the npm package `nodrift`, written by hand for TypeScript users (the JS layer in
// crates/nodrift-wasm/js is the public API; the wasm-bindgen glue under it is private).
//
// Conventions: f32 values; column-major matrices acting on column vectors (`p' = M p`), the
// layout of WebGL, three.js `Matrix4.elements` and gl-matrix; quaternions `[x, y, z, w]`;
// radians; positional Euler angles (the first angle turns about the first axis of the order).
//
// Errors: bad input throws. A `TypeError` for a value of the wrong type (a string where a
// number goes, a missing Quat), an `Error` whose `code` says what is wrong otherwise, a
// `RangeError` when memory runs out. Messages start with the function's name. Nothing traps.

/** The `code` of the Errors nodrift throws, for telling expected outcomes apart without parsing messages. */
export type ErrorCode =
  | "NON_FINITE" | "ZERO_LENGTH" | "UNKNOWN_EULER_ORDER" | "SINGULAR" | "REFLECTION" | "PROJECTIVE"
  | "SHEAR" | "OUT_OF_RANGE" | "WRONG_LENGTH" | "OUT_OF_MEMORY" | "FREED" | "UNKNOWN_NODE" | "TREE_FULL";

/** An Error thrown by nodrift. */
export interface NodriftError extends Error {
  code: ErrorCode;
}

/**
 * One of the 24 Euler orders: the 12 axis sequences, intrinsic by default (the same rotation
 * sequence as three.js's order string), or extrinsic with the suffix `"-ext"` (`"XYZ-ext"`
 * equals intrinsic `"ZYX"` with the angles reversed). Letters may be lower case.
 */
export type EulerOrder =
  | "XYZ" | "XZY" | "YXZ" | "YZX" | "ZXY" | "ZYX"
  | "XYX" | "XZX" | "YXY" | "YZY" | "ZXZ" | "ZYZ"
  | "XYZ-ext" | "XZY-ext" | "YXZ-ext" | "YZX-ext" | "ZXY-ext" | "ZYX-ext"
  | "XYX-ext" | "XZX-ext" | "YXY-ext" | "YZY-ext" | "ZXZ-ext" | "ZYZ-ext";

/** A 3-vector: a plain array, a `Float32Array`, three.js `Vector3.toArray()`, ... */
export type Vec3Like = ArrayLike<number>;

/**
 * Anything with numeric `x y z w`: a `Quat`, a copy of one (`{...q}`), a three.js `Quaternion`.
 * As the `out` of a `Quat` method, an array or typed array of length 4 is also accepted and
 * filled as `[x, y, z, w]` (as `toArray(out)` fills it); another length throws `WRONG_LENGTH`.
 */
export interface QuatLike {
  x: number;
  y: number;
  z: number;
  w: number;
}

/** Anything shaped like a `Trs`. */
export interface TrsLike {
  translation: Vec3Like;
  rotation: QuatLike;
  scale: Vec3Like;
}

/** An array to write results into (a `Float32Array`, a plain array, ...). */
export type WritableArray = { [index: number]: number; readonly length: number };

/** A rotation as axis and angle. */
export interface AxisAngle {
  /** Unit axis. */
  axis: Float32Array;
  /** Radians, in `[0, pi]`. */
  angle: number;
}

/** The swing-twist decomposition `q = swing * twist`. */
export interface SwingTwist {
  /** The rotation about an axis perpendicular to the twist axis. */
  swing: Quat;
  /** The rotation about the twist axis. */
  twist: Quat;
}

/** Where the `.wasm` can come from. */
export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

/** What `init` and `initSync` return. */
export interface InitOutput {
  /** The module's linear memory. Views of it (see `TransformPool`) are detached when it grows. */
  readonly memory: WebAssembly.Memory;
}

/**
 * Loads and instantiates the WebAssembly module. Await it once before anything else.
 * Idempotent: later calls, concurrent calls and `initSync` share one instance; a failed call
 * may be retried.
 *
 * @param source where the `.wasm` comes from. Default: `nodrift_bg.wasm` next to the package's
 *   JS, read with `node:fs` in Node, fetched in browsers, emitted as an asset by bundlers.
 */
export default function init(
  source?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>,
): Promise<InitOutput>;

/**
 * Instantiates the module synchronously; idempotent, one instance shared with `init`.
 *
 * @param module the `.wasm` bytes or a compiled module; may be omitted in Node.
 */
export function initSync(module?: { module: BufferSource | WebAssembly.Module } | BufferSource | WebAssembly.Module): InitOutput;

/** Whether `init` or `initSync` has completed. */
export function isInitialized(): boolean;

/**
 * A quaternion `[x, y, z, w]`; as a rotation, `v' = q v q^-1` (unit length expected).
 *
 * A plain value: four numbers in own properties, rounded to f32, garbage collected, no
 * `free()`. Copies (`{...q}`, `structuredClone`) and three.js `Quaternion`s work wherever a
 * `Quat` is expected. Methods return a new object, or write into `out` and return it (for hot
 * loops: no allocation; `out` may be `this`).
 */
export class Quat implements QuatLike {
  /** A quaternion with these components (default: the identity), stored as given, rounded to f32. @throws for non-finite components. */
  constructor(x?: number, y?: number, z?: number, w?: number);
  x: number;
  y: number;
  z: number;
  w: number;

  /** The identity rotation `[0, 0, 0, 1]`. */
  static identity(): Quat;
  /** `array[offset .. offset + 4]` as `x y z w`. */
  static fromArray(array: ArrayLike<number>, offset?: number): Quat;
  /** The rotation of `angle` radians about `axis` (any non-zero length; right-handed). @throws code ZERO_LENGTH, NON_FINITE. */
  static fromAxisAngle(axis: Vec3Like, angle: number): Quat;
  static fromAxisAngle(ax: number, ay: number, az: number, angle: number): Quat;
  /** The same, written into `out` (no allocation); returns `out`. */
  static fromAxisAngle<T extends QuatLike>(axis: Vec3Like, angle: number, out: T): T;
  static fromAxisAngle<T extends QuatLike>(ax: number, ay: number, az: number, angle: number, out: T): T;
  /**
   * The rotation of positional Euler angles (radians): `fromEuler(a, b, c, "YXZ") = qY(a) qX(b) qZ(c)`.
   * three.js names angles by axis: `new THREE.Euler(x, y, z, "YXZ")` is `Quat.fromEuler(y, x, z, "YXZ")`.
   * @param order default `"XYZ"`. @throws code UNKNOWN_EULER_ORDER, NON_FINITE.
   */
  static fromEuler(a: number, b: number, c: number, order?: EulerOrder, out?: QuatLike): Quat;
  /** The rotation of a column-major 3x3 matrix (scaled and slightly drifted ones too). @throws code SINGULAR, REFLECTION. */
  static fromMat3(m: ArrayLike<number>): Quat;
  /** The rotation of the upper 3x3 of a column-major 4x4 matrix. @throws as fromMat3, and code PROJECTIVE. */
  static fromMat4(m: ArrayLike<number>): Quat;
  /** The shortest rotation turning direction `from` onto `to`; exact for nearly (anti)parallel ones. */
  static fromRotationArc(from: Vec3Like, to: Vec3Like): Quat;
  /** The rotation turning `+Z` onto `forward` with `+Y` as close to `up` as it can (three.js `lookAt` for objects). */
  static lookRotation(forward: Vec3Like, up: Vec3Like): Quat;
  /** Squad between `q1` (t = 0) and `q2` (t = 1) with neighbours `q0`, `q3` (pass an end key twice at the ends). */
  static squad(q0: QuatLike, q1: QuatLike, q2: QuatLike, q3: QuatLike, t: number, out?: QuatLike): Quat;
  /** The inner squad control point at `cur` (Shoemake). */
  static squadTangent(prev: QuatLike, cur: QuatLike, next: QuatLike, out?: QuatLike): Quat;

  /** Sets the components (rounded to f32). */
  set(x: number, y: number, z: number, w: number): this;
  /** Copies `q` into this. */
  copy(q: QuatLike): this;
  /** A copy. */
  clone(): Quat;
  /**
   * The rotation `this * r` (first `r`, then `this`), computed in f64 and renormalized: chains
   * of products do not drift (10^6 keep `| |q| - 1 |` below 1e-7). @throws code ZERO_LENGTH.
   */
  mul<T extends QuatLike = Quat>(r: QuatLike, out?: T): T;
  /** The exact Hamilton product `this * r` of any two quaternions, not renormalized. */
  hamilton<T extends QuatLike = Quat>(r: QuatLike, out?: T): T;
  /** `[-x, -y, -z, w]`: the inverse rotation of a unit quaternion. */
  conjugate<T extends QuatLike = Quat>(out?: T): T;
  /** `conjugate / |q|^2`. @throws code ZERO_LENGTH. */
  inverse<T extends QuatLike = Quat>(out?: T): T;
  /** `this / |this|`, in f64 (tiny and huge quaternions too). @throws code ZERO_LENGTH. */
  normalize<T extends QuatLike = Quat>(out?: T): T;
  /** The logarithm `[axis * theta, ln |q|]`. */
  log<T extends QuatLike = Quat>(out?: T): T;
  /** The exponential, the inverse of `log`. */
  exp<T extends QuatLike = Quat>(out?: T): T;
  /** `|q|`, in f64 (finite for every finite quaternion). */
  length(): number;
  /** The 4D dot product, in f64. */
  dot(r: QuatLike): number;
  /** Whether every component is within `epsilon` (default 1e-6) of `r`'s; `q` and `-q` differ here. */
  equals(r: QuatLike, epsilon?: number): boolean;
  /** The angle in `[0, pi]` of the rotation from `this` to `b`, exact down to the smallest angles. */
  angleTo(b: QuatLike): number;
  /** Rotates a vector: `q v q^-1`. */
  rotateVec3(v: Vec3Like, out?: WritableArray): Float32Array;
  rotateVec3(x: number, y: number, z: number, out?: WritableArray): Float32Array;
  /**
   * The positional Euler angles `[a, b, c]` of `order` (default `"XYZ"`): first and third in
   * `[-pi, pi]`, the middle in `[-pi/2, pi/2]` (Tait-Bryan) or `[0, pi]` (proper). At gimbal
   * lock the third is 0. Round trips within 1e-6 rad, also near gimbal lock.
   */
  toEuler(order?: EulerOrder, out?: WritableArray): Float32Array;
  /** Whether the middle Euler angle of `order` is within 1e-3 rad of its singular value. */
  isGimbalLocked(order?: EulerOrder): boolean;
  /** The distance in radians of the middle Euler angle from gimbal lock (0 at the singularity). */
  gimbalLockDistance(order?: EulerOrder): number;
  /** The rotation matrix, column-major 3x3. */
  toMat3(out?: WritableArray): Float32Array;
  /** The rotation matrix as a column-major 4x4 with no translation. */
  toMat4(out?: WritableArray): Float32Array;
  /** Axis and angle (the identity gives axis `+X`, angle 0). */
  toAxisAngle(): AxisAngle;
  /** Slerp to `b` along the shorter arc at constant speed; within 1e-6 rad of exact, also for nearly equal or opposite inputs. */
  slerp<T extends QuatLike = Quat>(b: QuatLike, t: number, out?: T): T;
  /** Slerp along the longer arc. */
  slerpLong<T extends QuatLike = Quat>(b: QuatLike, t: number, out?: T): T;
  /** Normalized linear interpolation along the shorter arc. */
  nlerp<T extends QuatLike = Quat>(b: QuatLike, t: number, out?: T): T;
  /** This rotation to the power `t`. */
  pow<T extends QuatLike = Quat>(t: number, out?: T): T;
  /** Splits this rotation into `swing * twist`, `twist` about `axis`. */
  swingTwist(axis: Vec3Like): SwingTwist;
  swingTwist(ax: number, ay: number, az: number): SwingTwist;
  /** `[x, y, z, w]` as a new Float32Array, or written into `out` at `offset`. */
  toArray(): Float32Array;
  toArray<T extends WritableArray>(out: T, offset?: number): T;
  /** `[x, y, z, w]`. */
  toJSON(): [number, number, number, number];
  /** `"Quat(x, y, z, w)"`. */
  toString(): string;
}

/**
 * A transform kept as translation, rotation and scale (`M = T * R * S`), the seed's `Pose`:
 * the matrix is composed on demand and `setRotation` never touches the scale, so it cannot
 * drift. A plain mutable value (own properties), no `free()`.
 *
 * The product of two TRS (or an inverse) is in general not a TRS (a non-uniform scale under a
 * rotation is shear): `mul` / `inverse` throw then (code `"SHEAR"`), `tryMul` / `tryInverse`
 * return `null`, and `mulMatrix` / `inverseMatrix` always give the exact matrix.
 */
export class Trs implements TrsLike {
  /** A transform from its parts (default: the identity). */
  constructor(translation?: Vec3Like, rotation?: QuatLike, scale?: Vec3Like);
  /** `x y z`. */
  translation: Float32Array;
  /** Unit quaternion expected. */
  rotation: Quat;
  /** `x y z`; negative components are reflections. */
  scale: Float32Array;

  /** The identity transform. */
  static identity(): Trs;
  /** A transform from its parts. */
  static fromParts(translation: Vec3Like, rotation: QuatLike, scale: Vec3Like): Trs;
  /** Decomposes an affine column-major 4x4 matrix; exact for negative and tiny scales. @throws code SHEAR, SINGULAR, PROJECTIVE. */
  static fromMat4(m: ArrayLike<number>): Trs;

  /** Sets the translation. */
  setTranslation(v: Vec3Like): this;
  setTranslation(x: number, y: number, z: number): this;
  /** Sets the rotation; the scale is not read or written (bit-exact forever). */
  setRotation(q: QuatLike): this;
  /** Sets the scale. */
  setScale(v: Vec3Like): this;
  setScale(x: number, y: number, z: number): this;
  /** Copies `other` into this. */
  copy(other: TrsLike): this;
  /** A copy with its own arrays. */
  clone(): Trs;
  /** The column-major matrix `T * R * S`. */
  toMat4(out?: WritableArray): Float32Array;
  /** The inverse (world-to-local) matrix `S^-1 R^T T^-1`. @throws code SINGULAR for a zero scale. */
  inverseMatrix(out?: WritableArray): Float32Array;
  /** The inverse as a Trs. @throws code SHEAR when it has shear, SINGULAR for a zero scale. */
  inverse<T extends TrsLike = Trs>(out?: T): T;
  /** The inverse as a Trs, or `null` when it is not one. */
  tryInverse<T extends TrsLike = Trs>(out?: T): T | null;
  /** `this * other` (`other` applied first) as a Trs. @throws code SHEAR when the product has shear. */
  mul<T extends TrsLike = Trs>(other: TrsLike, out?: T): T;
  /** `this * other` as a Trs, or `null` when it has shear or is singular (Rust: `Trs::try_mul`). */
  tryMul<T extends TrsLike = Trs>(other: TrsLike, out?: T): T | null;
  /** The exact product `this * other` as a column-major matrix, shear and all. */
  mulMatrix(other: TrsLike, out?: WritableArray): Float32Array;
  /** Translation and scale linearly, rotation by slerp; `t = 0` gives this. */
  lerp<T extends TrsLike = Trs>(other: TrsLike, t: number, out?: T): T;
  /** `R (S p) + T`. */
  transformPoint(p: Vec3Like, out?: WritableArray): Float32Array;
  transformPoint(x: number, y: number, z: number, out?: WritableArray): Float32Array;
  /** `R (S v)` (translation does not move a direction). */
  transformVector(v: Vec3Like, out?: WritableArray): Float32Array;
  transformVector(x: number, y: number, z: number, out?: WritableArray): Float32Array;
  /** Whether every part is within `epsilon` (default 1e-6) component-wise. */
  equals(other: TrsLike, epsilon?: number): boolean;
  /** Plain arrays, for `JSON.stringify`. */
  toJSON(): { translation: number[]; rotation: number[]; scale: number[] };
  /** `"Trs(t: [..], r: [..], s: [..])"`. */
  toString(): string;
}

/** Decomposes an affine column-major matrix into a `Trs` (as `Trs.fromMat4`). */
export function decompose(m: ArrayLike<number>): Trs;

/** The nearest TRS to a non-singular affine matrix, from {@link decomposePolar}. */
export interface PolarDecomposition {
  /** Rotation: the orthogonal polar factor; scale: the best diagonal for it. */
  trs: Trs;
  /** `|A - R S|` (Frobenius) of the 3x3: rounding-sized for a TRS, larger with shear. */
  residual: number;
}

/** The nearest translation, rotation and scale to any non-singular affine matrix (polar decomposition in f64). */
export function decomposePolar(m: ArrayLike<number>): PolarDecomposition;

/**
 * The seed's first listing, in place on the column-major `m`: read the scale from the column
 * lengths, rebuild the 3x3 from `rotation`, rescale. **It drifts** (1e-5 after about 200
 * calls); kept, clearly named, for comparison. Use `Trs.setRotation` or `setRotationAndScale`.
 */
export function setRotationNaive<T extends WritableArray>(m: T, rotation: QuatLike): T;
/** The seed's second listing, in place: the 3x3 becomes `rotation` times `scale`, which the caller keeps. Drift-free. */
export function setRotationAndScale<T extends WritableArray>(m: T, rotation: QuatLike, scale: Vec3Like): T;
export function setRotationAndScale<T extends WritableArray>(m: T, rotation: QuatLike, sx: number, sy: number, sz: number): T;
/** The quantized-scale fix, in place: the scale read back is snapped to a multiple of `grid` (> 0) first. */
export function setRotationQuantized<T extends WritableArray>(m: T, rotation: QuatLike, grid: number): T;
/** Gram-Schmidt re-orthonormalization of the upper 3x3, in place, keeping column lengths (fixes orthogonality, not scale drift). */
export function orthonormalizeGramSchmidt<T extends WritableArray>(m: T): T;
/** The column lengths of the upper 3x3 (the scale as the naive strategy reads it). */
export function scaleOf(m: ArrayLike<number>, out?: WritableArray): Float32Array;
/** The largest |cos| between two columns of the upper 3x3 (0 orthogonal, 1 parallel). */
export function orthogonalityError(m: ArrayLike<number>): number;
/** `scale` snapped to the nearest non-zero multiple of `grid`. */
export function quantizeScale(scale: Vec3Like, grid: number, out?: WritableArray): Float32Array;

/** A batch input: a `Float32Array` or an {@link F32Buffer}, another number typed array or a plain array (converted). */
export type BatchInput = ArrayLike<number> | F32Buffer;

/** A batch output: a `Float32Array` or an {@link F32Buffer}. */
export type BatchOutput = Float32Array | F32Buffer;

/**
 * A float array that lives in wasm memory, for batch calls with no copies: every batch function
 * accepts one wherever it accepts a `Float32Array`. When every array argument of a call is an
 * `F32Buffer` (and `out` is not also an input) the kernel runs directly on their memory; otherwise
 * they are read and written like `Float32Array`s. Owns wasm memory: `free()` it (or `using`).
 */
export class F32Buffer {
  /** `length` zeros (an integer from 0 to 2^28). @throws RangeError (code OUT_OF_MEMORY) when memory runs out. */
  constructor(length: number);
  /** The number of floats. */
  readonly length: number;
  /** A `Float32Array` view of the buffer; read it again after calls that may grow wasm memory. */
  readonly array: Float32Array;
  /** Frees the buffer's memory (its views are detached); harmless twice. */
  free(): void;
  [Symbol.dispose](): void;
}

/**
 * Batch functions: one call for `n` elements in packed arrays (quaternions `x y z w`, vectors
 * `x y z`, column-major 4x4 matrices), `out` first as in gl-matrix. `out` must be a
 * `Float32Array` or an `F32Buffer`; it may be the same array as an input of the same layout. Lengths are checked
 * before anything is written (the error names the array); on any error `out` is unchanged.
 * The arrays move through a fixed staging area in wasm memory in chunks: no allocation per call.
 */
/** `out[i] = T(translations[i]) R(rotations[i]) S(scales[i])` as column-major 4x4 (`16n` floats); `n = rotations.length / 4`. */
export function composeTrs<T extends BatchOutput>(out: T, translations: BatchInput, rotations: BatchInput, scales: BatchInput): T;
/** The drift-free products of rotations, `out[i] = a[i] * b[i]` renormalized (a zero product stays zero). */
export function mulQuats<T extends BatchOutput>(out: T, a: BatchInput, b: BatchInput): T;
/** The exact Hamilton products `out[i] = a[i] * b[i]`, not renormalized. */
export function hamiltonQuats<T extends BatchOutput>(out: T, a: BatchInput, b: BatchInput): T;
/** `out[i] = a[i] * b[i]` of column-major 4x4 matrices. */
export function mulMat4s<T extends BatchOutput>(out: T, a: BatchInput, b: BatchInput): T;
/** `out[i] = slerp(a[i], b[i], t)` along the shorter arc, within 1e-6 rad. @throws for a zero or non-finite quaternion. */
export function slerpQuats<T extends BatchOutput>(out: T, a: BatchInput, b: BatchInput, t: number): T;
/** `out[i] = slerp(a[i], b[i], t[i])`. */
export function slerpQuatsEach<T extends BatchOutput>(out: T, a: BatchInput, b: BatchInput, t: BatchInput): T;
/** `out[i] = M p[i]` for points (`w = 1`, divided by `w` when `matrix` is projective). */
export function transformPoints<T extends BatchOutput>(out: T, matrix: BatchInput, points: BatchInput): T;
/** `out[i] = q[i] v[i] q[i]^-1`. */
export function rotateVec3s<T extends BatchOutput>(out: T, rotations: BatchInput, vectors: BatchInput): T;
/**
 * Positional Euler angle triples of `order` (default `"XYZ"`) to quaternions, in f32 SIMD lanes:
 * within 2.5e-7 per component of `Quat.fromEuler` (about 5e-7 rad).
 */
export function eulerToQuats<T extends BatchOutput>(out: T, angles: BatchInput, order?: EulerOrder): T;
/**
 * Quaternions to positional Euler angle triples of `order`, in f32 SIMD lanes: the rotation of
 * the angles within 1e-6 rad of the quaternion's, also near gimbal lock. @throws for a zero quaternion.
 */
export function quatsToEuler<T extends BatchOutput>(out: T, quats: BatchInput, order?: EulerOrder): T;
/** `out[i] = q[i] / |q[i]|` (in f64). @throws for a zero or non-finite quaternion. */
export function normalizeQuats<T extends BatchOutput>(out: T, quats: BatchInput): T;

/**
 * `length` transforms whose parts and matrices live in wasm memory, for work on many objects
 * without copies: write the parts through the views, `compose()`, hand `matrices` to WebGL or
 * an `InstancedMesh`. Owns wasm memory: `free()` it (or `using`); the garbage collector frees
 * forgotten ones eventually. Methods on a freed pool throw (code `"FREED"`).
 *
 * **Views and memory growth**: a view of wasm memory is detached (length 0) when the memory
 * grows, which any allocation may cause. Read the getters again after calls into nodrift.
 */
export class TransformPool {
  /** `capacity` identity transforms (an integer from 0 to 2^24). @throws RangeError (code OUT_OF_MEMORY) when memory runs out. */
  constructor(capacity: number);
  /** The number of transforms. */
  readonly length: number;
  /** `3 * length` floats `x y z`, a view of wasm memory. */
  readonly translations: Float32Array;
  /** `4 * length` floats `x y z w`, a view of wasm memory. */
  readonly rotations: Float32Array;
  /** `3 * length` floats, a view of wasm memory. */
  readonly scales: Float32Array;
  /** `16 * length` floats, column-major, a view of wasm memory; current after `compose()`. */
  readonly matrices: Float32Array;
  /** Composes every matrix from its parts, in place. */
  compose(): this;
  /** Renormalizes every rotation in place. */
  normalizeRotations(): this;
  /** Transform `index` as a new `Trs`. */
  get(index: number): Trs;
  /** Sets transform `index` (its matrix changes at the next `compose()`). */
  set(index: number, trs: TrsLike): this;
  /** Sets the translation of transform `index`. */
  setTranslation(index: number, v: Vec3Like): this;
  setTranslation(index: number, x: number, y: number, z: number): this;
  /** Sets the rotation of transform `index`. */
  setRotation(index: number, q: QuatLike): this;
  /** Sets the scale of transform `index`. */
  setScale(index: number, v: Vec3Like): this;
  setScale(index: number, x: number, y: number, z: number): this;
  /** Frees the pool's memory; harmless twice. */
  free(): void;
  [Symbol.dispose](): void;
}

/** A strategy of the drift experiment. */
export type DriftStrategy = "naive" | "rotation_and_scale" | "quantized_scale" | "gram_schmidt" | "trs";

/** How each frame's rotation is made. */
export type DriftSource = "fresh" | "fresh_f64" | "incremental";

/** Settings of {@link DriftSimulator}; every field is optional (the defaults reproduce the seed's table). */
export interface DriftOptions {
  /** Initial scale: a number (uniform) or `[x, y, z]`; finite, non-zero. Default 1.7. */
  scale?: number | Vec3Like;
  /** Radians turned per frame. Default 0.02. */
  anglePerFrame?: number;
  /** Axis turned about, any non-zero length. Default `[1, 2, 3]`. */
  axis?: Vec3Like;
  /** `"fresh"` (default): a new f32 quaternion from the accumulated angle each frame, as an engine makes it;
   * `"fresh_f64"`: the same made in f64 and rounded once; `"incremental"`: last frame's quaternion times the step. */
  source?: DriftSource;
  /** Grid step of the quantized-scale strategy, > 0. Default 1/1024. */
  quantizeGrid?: number;
  /** Round every matrix to this many mantissa bits (1 to 23) after each frame, to exaggerate drift; `null` (default) is plain f32. */
  mantissaBits?: number | null;
  /** Points per decade of frames in the series, 1 to 1000. Default 20. */
  seriesPointsPerDecade?: number;
}

/** One row of the seed's table: when the relative scale error first reached `rate`. */
export interface DriftTableRow {
  rate: number;
  /** The first frame (from 1) with an error >= `rate`, or `null` if not reached yet. */
  frame: number | null;
  /** `frame / 60`, or `null`. */
  secondsAt60Hz: number | null;
}

/** What {@link DriftSimulator} measured for one strategy so far. */
export interface DriftResult {
  strategy: DriftStrategy;
  /** The scale at frame 0. */
  initialScale: Float32Array;
  /** The scale the strategy carries now. */
  scale: Float32Array;
  /** Its matrix after the last frame, column-major. */
  matrix: Float32Array;
  /** Relative scale error after the last frame, `max |s - s0| / |s0|`. */
  scaleError: number;
  maxScaleError: number;
  /** The largest relative error of the matrix's column lengths. */
  maxMatrixScaleError: number;
  /** The largest |cos| between two matrix columns seen. */
  maxOrthogonalityError: number;
  /** The seed's table, one row per rate from 1e-5 to 1e-2. */
  table: DriftTableRow[];
}

/** The downsampled history of one strategy (maxima per bucket of frames). */
export interface DriftSeries {
  frames: Float64Array;
  scaleErrors: Float64Array;
  orthogonalityErrors: Float64Array;
}

/**
 * The seed's drift experiment: every "set rotation" strategy applied to its own copy of a pose,
 * frame after frame, errors measured in f64. Deterministic in every browser, in Node and natively.
 * Owns wasm memory: `free()` it (or `using`).
 */
export class DriftSimulator {
  /** A simulator at frame 0. @throws for an unknown option or a value out of range. */
  constructor(options?: DriftOptions);
  /** The strategies, in the order of the seed. */
  static strategies(): DriftStrategy[];
  /** The rotation sources. */
  static sources(): DriftSource[];
  /** Runs `frames` more frames (an integer up to 2^53). */
  step(frames: number): this;
  /** How many frames have run. */
  readonly framesDone: number;
  /** What was measured so far for `strategy`. */
  result(strategy: DriftStrategy): DriftResult;
  /** What was measured so far, for every strategy in the order of `strategies()`. */
  results(): DriftResult[];
  /** The downsampled history of `strategy`, for plotting. */
  series(strategy: DriftStrategy): DriftSeries;
  /** Frees the simulator's memory; harmless twice. */
  free(): void;
  [Symbol.dispose](): void;
}

/** A node transform of a {@link TransformTree}: translation in f64, rotation and scale in f32 (a valid `TrsLike`). */
export interface NodeTrs {
  translation: Float64Array;
  rotation: Quat;
  scale: Float32Array;
}

/** Options of {@link TransformTree.reparent}. */
export interface ReparentOptions {
  /** Solve the local transform so the world transform stays (default `false`: keep the local). */
  keepWorld?: boolean;
}

/**
 * A scene hierarchy in wasm memory: per node a local translation (f64), rotation and scale
 * (f32) and a parent; world transforms held in f64 and computed in one call, for the changed
 * nodes and their descendants only (`update()`; nothing at all when nothing changed). World
 * matrices come out as f32 column-major, optionally relative to an anchor subtracted in f64
 * (a camera or floating origin), so a scene 10^7 m from the origin keeps sub-millimetre
 * precision on the GPU. World transforms are recomputed from the locals, never accumulated:
 * the same locals give bit-identical matrices forever.
 *
 * **Ids**: `add` returns a node id, a small integer below `capacity`, handed out lowest first
 * and reused after `remove`. The local views are indexed by id (`localRotations[4 * id + k]`)
 * and `writeWorldMatrices(out)` puts node `id`'s matrix at `out[16 * id]`.
 *
 * **Bulk writes**: write the views, then call `markChanged(first, count)` (or
 * `markAllChanged()`) for the ids written; the values are checked there. Views are detached
 * when wasm memory grows: read the getters again after calls into nodrift.
 *
 * Owns wasm memory: `free()` it (or `using`). Methods on a freed tree throw (code `"FREED"`);
 * a bad id throws code `"UNKNOWN_NODE"`, a full tree `"TREE_FULL"`.
 */
export class TransformTree {
  /** An empty tree with room for `capacity` nodes (an integer from 0 to 2^22). @throws RangeError (code OUT_OF_MEMORY) when memory runs out. */
  constructor(capacity: number);
  /** The number of nodes. */
  readonly size: number;
  /** The most nodes the tree can hold; ids are below it. */
  readonly capacity: number;
  /** One more than the largest id handed out so far: every node's id is below it. */
  readonly idLimit: number;
  /** `3 * capacity` f64 `x y z` indexed by id, a view of wasm memory; call `markChanged` after writing. */
  readonly localTranslations: Float64Array;
  /** `4 * capacity` f32 `x y z w` indexed by id, a view of wasm memory; call `markChanged` after writing. */
  readonly localRotations: Float32Array;
  /** `3 * capacity` f32 indexed by id, a view of wasm memory; call `markChanged` after writing. */
  readonly localScales: Float32Array;
  /** Adds a node under `parent` (a node id, or -1 / null for a root); returns its id. Defaults: no translation, identity rotation, unit scale. */
  add(parent: number | null, translation?: Vec3Like, rotation?: QuatLike, scale?: Vec3Like): number;
  /** Removes node `id` and its subtree; returns how many nodes were removed. */
  remove(id: number): number;
  /** Whether `id` is a node of the tree. */
  has(id: number): boolean;
  /** The parent of node `id`, or -1 for a root. */
  parentOf(id: number): number;
  /** Sets the local transform of node `id`. */
  setLocal(id: number, translation: Vec3Like, rotation: QuatLike, scale: Vec3Like): this;
  /** Sets the local translation of node `id` (kept in f64). */
  setTranslation(id: number, v: Vec3Like): this;
  setTranslation(id: number, x: number, y: number, z: number): this;
  /** Sets the local rotation of node `id`; its scale is not touched (exact forever). */
  setRotation(id: number, q: QuatLike): this;
  /** Sets the local scale of node `id`. */
  setScale(id: number, v: Vec3Like): this;
  setScale(id: number, x: number, y: number, z: number): this;
  /** The local transform of node `id`. */
  getLocal(id: number): NodeTrs;
  /** Marks ids `first .. first + count - 1` as changed after writing their locals through the views (checked; ids that are not nodes are skipped). */
  markChanged(first: number, count?: number): this;
  /** Marks every node as changed after writing through the views (checked). */
  markAllChanged(): this;
  /** Recomputes the world transforms of the changed nodes and their descendants only. */
  update(): this;
  /** The world matrix of node `id` (brought up to date first): f32, column-major. */
  worldMatrix(id: number, out?: Float32Array | Float64Array): Float32Array;
  /** The world position of node `id` in f64 (an anchor that follows a node). */
  worldPosition(id: number): Float64Array;
  worldPosition<T extends Float32Array | Float64Array>(id: number, out: T): T;
  /** The world transform of node `id`. @throws Error (code SHEAR) when it has shear: see `tryWorldTrs`. */
  worldTrs(id: number): NodeTrs;
  /** The world transform of node `id`, or `null` when it has shear or is singular. */
  tryWorldTrs(id: number): NodeTrs | null;
  /**
   * f32 column-major world matrices into `out` (e.g. `InstancedMesh.instanceMatrix.array`):
   * for `ids` (`out.length === 16 * ids.length`), or for ids `0 .. out.length / 16 - 1`
   * (from `16 * idLimit` to `16 * capacity` floats; zeros for ids that are not nodes).
   * `anchor` is subtracted from every translation in f64 before rounding.
   */
  writeWorldMatrices<T extends Float32Array | F32Buffer>(out: T, ids?: ArrayLike<number> | null, anchor?: Vec3Like | null): T;
  /**
   * The tree's own f32 world matrices relative to `anchor`, brought up to date, as a view of wasm
   * memory (`16 * capacity` floats, node `id` at `16 * id`, zeros for ids that are not nodes): no
   * copy. Kept current by `update()` for the same anchor. Read it again after calls into nodrift;
   * do not write it.
   */
  worldMatricesView(anchor?: Vec3Like | null): Float32Array;
  /** Moves node `id` under `newParent` (-1 / null: a root); returns the residual of `keepWorld` (0 without). */
  reparent(id: number, newParent: number | null, options?: ReparentOptions): number;
  /** Frees the tree's memory; harmless twice. */
  free(): void;
  [Symbol.dispose](): void;
}
