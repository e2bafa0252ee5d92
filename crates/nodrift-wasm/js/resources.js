// The objects that own wasm memory: `TransformPool` and `DriftSimulator`.
//
// Each holds a handle in a private field: a method called on another object (`call`, a copy,
// `Object.create`) finds no handle and throws a TypeError, and after `free()` every method
// throws. Arguments are read and checked before the handle is used. A FinalizationRegistry
// frees what the garbage collector finds unreachable and unfreed.
import * as raw from "./nodrift_bg.js";
import { F32, count, finite32, num, numbers, object } from "./args.js";
import { Q, Quat, readQ, readV, V } from "./quat.js";
import { Trs } from "./trs.js";
import { clip, describe, fail, O, RATES, SOURCES, STRATEGIES, wasmMemory } from "./wasm.js";

// The shared arrays under module-local `var` names (why: see kernels.js, OP and RS).
var QA = Q;
var VA = V;

const dispose = typeof Symbol.dispose === "symbol" ? Symbol.dispose : undefined;

export function freed(F, what) {
  const e = new Error(`${F}: this ${what} was already freed (by free() or \`using\`); it cannot be used any more`);
  e.code = "FREED";
  return e;
}

/** The TypeError for a receiver that is not an object made by the class's constructor. */
export function notMade(F, cls, self) {
  const what = self !== null && typeof self === "object" && Object.getPrototypeOf(self)?.constructor?.name === cls
    ? `an object that only looks like one (a copy, or made with Object.create): it has no memory of its own`
    : describe(self);
  return new TypeError(`${F}: \`this\` must be a ${cls} made by \`new ${cls}\`, got ${what}`);
}

const MAX_POOL = 2 ** 24;
/**
 * Frees a pool's memory and detaches every view of wasm memory (`memory.grow(0)` replaces the
 * buffer), so that a view kept from before cannot write into memory the allocator reuses: such
 * a view has length 0 afterwards, and writes to it go nowhere.
 */
function freePool(h) {
  raw.pool_free(h);
  wasmMemory().grow(0);
}
const poolRegistry = new FinalizationRegistry(freePool);

/**
 * `capacity` transforms whose translations, rotations, scales and matrices live in wasm
 * memory: write the parts through the views, call `compose()`, and hand `matrices` to WebGL
 * or three.js (`InstancedMesh`) directly. Views are detached when wasm memory grows (any
 * allocation may grow it): read the getters again after calls into nodrift.
 */
export class TransformPool {
  #h = 0;
  #len = 0;
  #ptrs = null;
  #views = null;
  #buffer = null;

  /** A pool of `capacity` identity transforms (an integer from 0 to 2^24). */
  constructor(capacity) {
    const F = "new TransformPool";
    const n = count(F, "capacity", capacity, MAX_POOL);
    O();
    const h = raw.pool_new(n);
    if (h === 0) {
      const e = fail(F);
      if (e.code === "OUT_OF_MEMORY") {
        throw Object.assign(new RangeError(`${F}: out of memory: a pool of ${n} transforms needs ${raw.pool_bytes(n)} bytes`), { code: e.code });
      }
      throw e;
    }
    if (raw.pool_columns(h) !== 0) throw fail(F);
    const o = O();
    this.#ptrs = [o[0], o[1], o[2], o[3]];
    this.#h = h;
    this.#len = n;
    poolRegistry.register(this, h, this);
  }

  static #live(self, F) {
    if (!(self !== null && typeof self === "object" && #h in self)) throw notMade(F, "TransformPool", self);
    if (self.#h === 0) throw freed(F, "TransformPool");
    return self;
  }

  static #view(self, F, k) {
    TransformPool.#live(self, F);
    const buffer = wasmMemory().buffer;
    if (self.#buffer !== buffer) {
      const n = self.#len;
      self.#views = [3, 4, 3, 16].map((w, i) => new F32(buffer, self.#ptrs[i], w * n));
      self.#buffer = buffer;
    }
    return self.#views[k];
  }

  /** The number of transforms. */
  get length() {
    return TransformPool.#live(this, "TransformPool.length").#len;
  }

  /** The translations, `3 * length` floats `x y z`, as a view of wasm memory. */
  get translations() {
    return TransformPool.#view(this, "TransformPool.translations", 0);
  }

  /** The rotations, `4 * length` floats `x y z w`, as a view of wasm memory. */
  get rotations() {
    return TransformPool.#view(this, "TransformPool.rotations", 1);
  }

  /** The scales, `3 * length` floats, as a view of wasm memory. */
  get scales() {
    return TransformPool.#view(this, "TransformPool.scales", 2);
  }

  /** The matrices, `16 * length` floats column-major, as a view of wasm memory; current after `compose()`. */
  get matrices() {
    return TransformPool.#view(this, "TransformPool.matrices", 3);
  }

  /** Composes every matrix from its parts (`T * R * S`), in place, no copies. */
  compose() {
    const F = "TransformPool.compose";
    const h = TransformPool.#live(this, F).#h;
    if (raw.pool_compose(h) !== 0) throw fail(F);
    return this;
  }

  /** Renormalizes every rotation in place. */
  normalizeRotations() {
    const F = "TransformPool.normalizeRotations";
    const h = TransformPool.#live(this, F).#h;
    if (raw.pool_normalize_rotations(h) !== 0) throw fail(F);
    return this;
  }

  static #index(self, F, index) {
    TransformPool.#live(self, F);
    const i = num(F, "index", index);
    if (!Number.isInteger(i) || i < 0 || i >= self.#len) {
      throw Object.assign(new RangeError(`${F}: \`index\` ${i} is out of range for a pool of length ${self.#len}`), { code: "OUT_OF_RANGE" });
    }
    return i;
  }

  /** Transform `index` as a new `Trs`. */
  get(index) {
    const F = "TransformPool.get";
    const i = TransformPool.#index(this, F, index);
    const t = TransformPool.#view(this, F, 0);
    const r = TransformPool.#view(this, F, 1);
    const s = TransformPool.#view(this, F, 2);
    return new Trs([t[3 * i], t[3 * i + 1], t[3 * i + 2]], new Quat(r[4 * i], r[4 * i + 1], r[4 * i + 2], r[4 * i + 3]), [s[3 * i], s[3 * i + 1], s[3 * i + 2]]);
  }

  /** Sets transform `index` from a `Trs` (its matrix is updated by the next `compose()`). */
  set(index, trs) {
    const F = "TransformPool.set";
    const i = TransformPool.#index(this, F, index);
    object(F, "trs", trs, "a Trs");
    const tv = numbers(F, "trs.translation", trs.translation, 3);
    readQ(F, "trs.rotation", trs.rotation);
    const q = [QA[0], QA[1], QA[2], QA[3]];
    const sv = numbers(F, "trs.scale", trs.scale, 3);
    for (const v of [...tv, ...q, ...sv]) finite32(F, "trs", v);
    // Views taken after every argument was read: a getter may have grown memory or freed this.
    TransformPool.#view(this, F, 0).set(tv, 3 * i);
    TransformPool.#view(this, F, 1).set(q, 4 * i);
    TransformPool.#view(this, F, 2).set(sv, 3 * i);
    return this;
  }

  /** Sets the translation of transform `index` (`[x, y, z]` or `x, y, z`). */
  setTranslation(index, a, b, c) {
    return TransformPool.#setVec(this, "TransformPool.setTranslation", "translation", 0, index, a, b, c);
  }

  /** Sets the scale of transform `index` (`[x, y, z]` or `x, y, z`). */
  setScale(index, a, b, c) {
    return TransformPool.#setVec(this, "TransformPool.setScale", "scale", 2, index, a, b, c);
  }

  /** Sets the rotation of transform `index`. */
  setRotation(index, q) {
    const F = "TransformPool.setRotation";
    const i = TransformPool.#index(this, F, index);
    readQ(F, "rotation", q);
    const v = [QA[0], QA[1], QA[2], QA[3]];
    for (const x of v) finite32(F, "rotation", x);
    TransformPool.#view(this, F, 1).set(v, 4 * i);
    return this;
  }

  static #setVec(self, F, name, k, index, a, b, c) {
    const i = TransformPool.#index(self, F, index);
    readV(F, name, a, b, c);
    const v = [VA[0], VA[1], VA[2]];
    for (const x of v) finite32(F, name, x);
    TransformPool.#view(self, F, k).set(v, 3 * i);
    return self;
  }

  /** Frees the pool's memory; later calls throw. Calling it twice is harmless. */
  free() {
    if (!(this !== null && typeof this === "object" && #h in this)) throw notMade("TransformPool.free", "TransformPool", this);
    const h = this.#h;
    if (h !== 0) {
      this.#h = 0;
      this.#views = null;
      this.#buffer = null;
      poolRegistry.unregister(this);
      freePool(h);
    }
  }
}
if (dispose) TransformPool.prototype[dispose] = TransformPool.prototype.free;

const OPTIONS = ["scale", "anglePerFrame", "axis", "source", "quantizeGrid", "mantissaBits", "seriesPointsPerDecade"];
const driftRegistry = new FinalizationRegistry((h) => raw.drift_free(h));

/** The core's option names in messages: `Params` fields are snake_case, JS options camelCase. */
function jsNames(e) {
  const names = {
    scale: "options.scale", axis: "options.axis", angle_per_frame: "options.anglePerFrame",
    quantize_grid: "options.quantizeGrid", mantissa_bits: "options.mantissaBits",
    series_points_per_decade: "options.seriesPointsPerDecade", source: "options.source",
  };
  e.message = e.message.replace(/`([a-z_]+)`/g, (m, n) => (names[n] ? `\`${names[n]}\`` : m));
  return e;
}

/**
 * The seed's drift experiment: every "set rotation" strategy applied to its own copy of a
 * pose, frame after frame, with the errors measured in f64. Deterministic everywhere.
 */
export class DriftSimulator {
  #h = 0;

  /** A simulator at frame 0 with the given options (all optional; defaults reproduce the seed). */
  constructor(options = undefined) {
    const F = "new DriftSimulator";
    const p = { scale: [1.7, 1.7, 1.7], anglePerFrame: 0.02, axis: [1, 2, 3], source: 0, quantizeGrid: 1 / 1024, mantissaBits: 0, seriesPointsPerDecade: 20 };
    if (options !== undefined && options !== null) {
      object(F, "options", options, "an object of options");
      for (const key of Object.keys(options)) {
        if (!OPTIONS.includes(key)) throw new Error(`${F}: unknown option \`${clip(key)}\` (known: ${OPTIONS.join(", ")})`);
        const v = options[key];
        if (v === undefined) continue;
        const name = `options.${key}`;
        switch (key) {
          case "scale":
            p.scale = typeof v === "number" ? [v, v, v] : numbers(F, name, v, 3);
            break;
          case "axis":
            p.axis = numbers(F, name, v, 3);
            break;
          case "source": {
            const i = SOURCES.indexOf(v);
            if (i < 0) throw Object.assign(new Error(`${F}: \`${name}\` must be one of ${SOURCES.map((s) => `"${s}"`).join(", ")}, got ${describe(v)}`), { code: "OUT_OF_RANGE" });
            p.source = i;
            break;
          }
          case "mantissaBits":
            p.mantissaBits = v === null ? 0 : count(F, name, v, 23);
            if (v === 0) throw Object.assign(new RangeError(`${F}: \`${name}\` must be from 1 to 23, or null`), { code: "OUT_OF_RANGE" });
            break;
          case "seriesPointsPerDecade":
            p.seriesPointsPerDecade = count(F, name, v, 1000);
            break;
          default:
            p[key] = num(F, name, v);
        }
      }
    }
    O();
    const h = raw.drift_new(p.scale[0], p.scale[1], p.scale[2], p.anglePerFrame, p.axis[0], p.axis[1], p.axis[2], p.source, p.quantizeGrid, p.mantissaBits, p.seriesPointsPerDecade);
    if (h === 0) throw jsNames(fail(F));
    this.#h = h;
    driftRegistry.register(this, h, this);
  }

  /** The strategies, in the order of the seed. */
  static strategies() {
    O();
    return [...STRATEGIES];
  }

  /** The names of the rotation sources (`options.source`). */
  static sources() {
    O();
    return [...SOURCES];
  }

  static #live(self, F) {
    if (!(self !== null && typeof self === "object" && #h in self)) throw notMade(F, "DriftSimulator", self);
    if (self.#h === 0) throw freed(F, "DriftSimulator");
    return self.#h;
  }

  /** Runs `frames` more frames (an integer, up to 2^53). */
  step(frames) {
    const F = "DriftSimulator.step";
    const n = count(F, "frames", frames, 2 ** 53);
    const h = DriftSimulator.#live(this, F);
    if (raw.drift_step(h, n) !== 0) throw fail(F);
    return this;
  }

  /** How many frames have run. */
  get framesDone() {
    const F = "DriftSimulator.framesDone";
    const h = DriftSimulator.#live(this, F);
    const o = O();
    if (raw.drift_frames_done(h) !== 0) throw fail(F);
    return o[0];
  }

  static #strategy(F, s) {
    const i = STRATEGIES.indexOf(s);
    if (i < 0) {
      throw Object.assign(new Error(`${F}: \`strategy\` must be one of ${STRATEGIES.map((x) => `"${x}"`).join(", ")}, got ${describe(s)}`), { code: "OUT_OF_RANGE" });
    }
    return i;
  }

  /** What was measured so far for `strategy`. */
  result(strategy) {
    const F = "DriftSimulator.result";
    const i = DriftSimulator.#strategy(F, strategy);
    const h = DriftSimulator.#live(this, F);
    const o = O();
    if (raw.drift_result(h, i) !== 0) throw fail(F);
    const n = RATES.length;
    return {
      strategy: STRATEGIES[i],
      initialScale: new F32(o.subarray(0, 3)),
      scale: new F32(o.subarray(3, 6)),
      matrix: new F32(o.subarray(6, 22)),
      scaleError: o[22],
      maxScaleError: o[23],
      maxMatrixScaleError: o[24],
      maxOrthogonalityError: o[25],
      table: RATES.map((rate, r) => ({
        rate,
        frame: o[26 + r] < 0 ? null : o[26 + r],
        secondsAt60Hz: o[26 + n + r] < 0 ? null : o[26 + n + r],
      })),
    };
  }

  /** What was measured so far, for every strategy in the order of `strategies()`. */
  results() {
    DriftSimulator.#live(this, "DriftSimulator.results");
    return STRATEGIES.map((s) => this.result(s));
  }

  /** The downsampled history of `strategy`, for plotting. */
  series(strategy) {
    const F = "DriftSimulator.series";
    const i = DriftSimulator.#strategy(F, strategy);
    const h = DriftSimulator.#live(this, F);
    O();
    const ptr = raw.drift_series(h, i);
    if (ptr === 0) throw fail(F);
    const n = O()[0];
    const all = new Float64Array(wasmMemory().buffer, ptr, 3 * n);
    return {
      frames: all.slice(0, n),
      scaleErrors: all.slice(n, 2 * n),
      orthogonalityErrors: all.slice(2 * n, 3 * n),
    };
  }

  /** Frees the simulator's memory; later calls throw. Calling it twice is harmless. */
  free() {
    if (!(this !== null && typeof this === "object" && #h in this)) throw notMade("DriftSimulator.free", "DriftSimulator", this);
    const h = this.#h;
    if (h !== 0) {
      this.#h = 0;
      driftRegistry.unregister(this);
      raw.drift_free(h);
    }
  }
}
if (dispose) DriftSimulator.prototype[dispose] = DriftSimulator.prototype.free;

const MAX_BUFFER = 2 ** 28;

/** The handle of a live F32Buffer, 0 for anything else (throws for a freed one). */
export let bufferHandle;
/** A fresh view of a live F32Buffer's memory. */
export let bufferView;
const bufferRegistry = new FinalizationRegistry(freeBuffer);

/** Frees a buffer's memory and detaches every view of wasm memory (as `freePool`). */
function freeBuffer(h) {
  raw.buffer_free(h);
  wasmMemory().grow(0);
}

/**
 * A float array in wasm memory, for batch calls with no copies: every batch function accepts
 * an `F32Buffer` wherever it accepts a `Float32Array`. When every array argument of a call is an
 * `F32Buffer` the kernel runs directly on their memory; otherwise the buffers are read and
 * written like any `Float32Array`. `array` is a view of the memory: read it again after any
 * call that may grow memory (any allocation), as with `TransformPool`. Owns wasm memory:
 * `free()` it (or `using`).
 */
export class F32Buffer {
  #h = 0;
  #len = 0;
  #ptr = 0;
  #view = null;

  /** A buffer of `length` zeros (an integer from 0 to 2^28). */
  constructor(length) {
    const F = "new F32Buffer";
    const n = count(F, "length", length, MAX_BUFFER);
    O();
    const h = raw.buffer_new(n);
    if (h === 0) throw fail(F);
    if (raw.buffer_ptr(h) !== 0) throw fail(F);
    this.#ptr = O()[0];
    this.#h = h;
    this.#len = n;
    bufferRegistry.register(this, h, this);
  }

  static #live(self, F) {
    if (!(self !== null && typeof self === "object" && #h in self)) throw notMade(F, "F32Buffer", self);
    if (self.#h === 0) throw freed(F, "F32Buffer");
    return self;
  }

  /** The number of floats. */
  get length() {
    return F32Buffer.#live(this, "F32Buffer.length").#len;
  }

  /** A Float32Array view of the buffer (re-made when wasm memory has grown). */
  get array() {
    F32Buffer.#live(this, "F32Buffer.array");
    if (this.#view === null || this.#view.length !== this.#len) {
      this.#view = new F32(wasmMemory().buffer, this.#ptr, this.#len);
    }
    return this.#view;
  }

  static {
    // For the batch functions, which must reach the handle and memory of a buffer without
    // going through properties a user could redefine on the instance.
    bufferHandle = (v, F, name) => {
      if (v === null || typeof v !== "object" || !(#h in v)) return 0;
      if (v.#h === 0) throw freed(`${F}: \`${name}\``, "F32Buffer");
      return v.#h;
    };
    bufferView = (v) => new F32(wasmMemory().buffer, v.#ptr, v.#len);
  }

  /** Frees the buffer's memory; later calls throw. Calling it twice is harmless. */
  free() {
    if (!(this !== null && typeof this === "object" && #h in this)) throw notMade("F32Buffer.free", "F32Buffer", this);
    const h = this.#h;
    if (h !== 0) {
      this.#h = 0;
      this.#view = null;
      bufferRegistry.unregister(this);
      freeBuffer(h);
    }
  }
}
if (dispose) F32Buffer.prototype[dispose] = F32Buffer.prototype.free;
