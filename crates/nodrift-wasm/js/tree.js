// `TransformTree`: a scene hierarchy in wasm memory, its world matrices computed in one call.
//
// Like the other resources (resources.js): a handle in a private field (a copy or another
// object as `this` is a TypeError), every argument read and checked before wasm memory is
// touched, `free()` detaches every view (`memory.grow(0)`), a FinalizationRegistry frees what
// the garbage collector finds unfreed.
//
// Ids and views: a node's id is a small integer below `capacity` (handed out lowest first,
// reused after `remove`); the local views are indexed by id (`localRotations[4 * id + k]`),
// so `writeWorldMatrices(out)` puts node `id`'s matrix at `out[16 * id]`, which is what an
// `InstancedMesh` wants when instance `i` is node `i`.
import * as raw from "./nodrift_bg.js";
import { F32, count, finite, finite32, numbers, object, result, taLength, taSet, typeError, typedArrayTag } from "./args.js";
import { Q, Quat, readQ, readV, V } from "./quat.js";
import { bufferHandle, bufferView, freed, notMade } from "./resources.js";
import { clip, describe, fail, O, wasmMemory } from "./wasm.js";

// The shared arrays under module-local `var` names (why: see kernels.js, OP and RS).
var QA = Q;
var VA = V;

const dispose = typeof Symbol.dispose === "symbol" ? Symbol.dispose : undefined;
const MAX_TREE = 2 ** 22;
/** Ids per chunk of `writeWorldMatrices(out, ids)` (IDS_CHUNK in src/tree.rs). */
const IDS_CHUNK = 4096;
const U32 = Uint32Array;
const F64 = Float64Array;

/** Frees a tree's memory and detaches every view of wasm memory (see `freePool`). */
function freeTree(h) {
  raw.tree_free(h);
  wasmMemory().grow(0);
}
const treeRegistry = new FinalizationRegistry(freeTree);

function unknownNode(F, name, v) {
  return Object.assign(new Error(`${F}: \`${name}\` ${describe(v)} is not a node of this tree (never added, or removed)`), { code: "UNKNOWN_NODE" });
}

/** A node id: an integer from 0 to 2^32 - 1 (the core says whether it is a node). */
function nodeId(F, name, v) {
  if (typeof v !== "number") throw typeError(F, name, "a node id (an integer)", v);
  if (!Number.isInteger(v) || v < 0 || v > 0xfffffffe) throw unknownNode(F, name, v);
  return v;
}

/** A parent: a node id, or -1 (or null) for none; as the raw surface takes it. */
function parentId(F, name, v) {
  if (v === -1 || v === null) return 0xffffffff;
  if (typeof v !== "number") throw typeError(F, name, "a node id or -1 (no parent)", v);
  return nodeId(F, name, v);
}

function finite3(F, name, v) {
  for (let i = 0; i < 3; i++) finite(F, `${name}[${i}]`, v[i]);
  return v;
}

function finite3f(F, name, v) {
  for (let i = 0; i < 3; i++) finite32(F, `${name}[${i}]`, v[i]);
  return v;
}

/** `[x, y, z, w]` of a rotation argument, each finite as an f32. */
function rotation(F, name, q) {
  readQ(F, name, q);
  const r = [QA[0], QA[1], QA[2], QA[3]];
  for (let i = 0; i < 4; i++) finite32(F, `${name}.${"xyzw"[i]}`, r[i]);
  return r;
}

/** A node transform from the result area: `{ translation: Float64Array, rotation: Quat, scale: Float32Array }`. */
function nodeTrs(o) {
  return {
    translation: new F64([o[0], o[1], o[2]]),
    rotation: new Quat(o[3], o[4], o[5], o[6]),
    scale: new F32([o[7], o[8], o[9]]),
  };
}

/** The ids argument of `writeWorldMatrices` as a Uint32Array (a Uint32Array is used as it is). */
function readIds(F, ids) {
  const tag = typedArrayTag(ids);
  if (tag === "Uint32Array") return ids;
  object(F, "ids", ids, "an array of node ids");
  const len = tag !== undefined ? taLength.call(ids) : ids.length;
  if (typeof len !== "number" || !Number.isInteger(len) || len < 0 || len > 2 ** 32) throw typeError(F, "ids", "an array of node ids", ids);
  const out = new U32(len);
  for (let i = 0; i < len; i++) out[i] = nodeId(F, `ids[${i}]`, ids[i]);
  return out;
}

const OPTIONS = ["keepWorld"];

/**
 * A scene hierarchy whose world transforms live in wasm memory: local translation (f64),
 * rotation and scale (f32) per node, world transforms in f64, dirty tracking. `update()`
 * recomputes only what changed (nothing at all for an unchanged frame); world matrices come
 * out as f32, optionally relative to an anchor subtracted in f64, so a world of 10^7 m keeps
 * sub-millimetre precision on the GPU. Owns wasm memory: `free()` it (or `using`).
 */
export class TransformTree {
  #h = 0;
  #cap = 0;
  #ptrs = null;
  #buffer = null;
  #views = null;
  #kept = null;
  #keptPtr = 0;

  /** An empty tree with room for `capacity` nodes (an integer from 0 to 2^22). */
  constructor(capacity) {
    const F = "new TransformTree";
    const n = count(F, "capacity", capacity, MAX_TREE);
    O();
    const h = raw.tree_new(n);
    if (h === 0) {
      const e = fail(F);
      if (e.code === "OUT_OF_MEMORY") {
        throw Object.assign(new RangeError(`${F}: out of memory: a tree of ${n} nodes needs ${raw.tree_bytes(n)} bytes`), { code: e.code });
      }
      throw e;
    }
    if (raw.tree_views(h) !== 0) throw fail(F);
    const o = O();
    this.#ptrs = [o[0], o[1], o[2], o[3], o[4]];
    this.#h = h;
    this.#cap = n;
    treeRegistry.register(this, h, this);
  }

  static #live(self, F) {
    if (!(self !== null && typeof self === "object" && #h in self)) throw notMade(F, "TransformTree", self);
    if (self.#h === 0) throw freed(F, "TransformTree");
    return self.#h;
  }

  /** The views `[translations, rotations, scales, matrix area, id area]`, re-made after memory growth. */
  static #v(self) {
    const buffer = wasmMemory().buffer;
    if (self.#buffer !== buffer) {
      const n = self.#cap;
      const room = Math.min(Math.max(n, 1), IDS_CHUNK);
      const p = self.#ptrs;
      self.#views = [new F64(buffer, p[0], 3 * n), new F32(buffer, p[1], 4 * n), new F32(buffer, p[2], 3 * n), new F32(buffer, p[3], 16 * room), new U32(buffer, p[4], room)];
      self.#buffer = buffer;
    }
    return self.#views;
  }

  static #info(self, F, k) {
    const h = TransformTree.#live(self, F);
    const o = O();
    if (raw.tree_info(h) !== 0) throw fail(F);
    return o[k];
  }

  /** The number of nodes. */
  get size() {
    return TransformTree.#info(this, "TransformTree.size", 0);
  }

  /** The most nodes the tree can hold; ids are below it. */
  get capacity() {
    TransformTree.#live(this, "TransformTree.capacity");
    return this.#cap;
  }

  /** One more than the largest id handed out so far: every node's id is below it. */
  get idLimit() {
    return TransformTree.#info(this, "TransformTree.idLimit", 2);
  }

  /** The local translations, `3 * capacity` f64 `x y z` indexed by id, a view of wasm memory. */
  get localTranslations() {
    TransformTree.#live(this, "TransformTree.localTranslations");
    return TransformTree.#v(this)[0];
  }

  /** The local rotations, `4 * capacity` f32 `x y z w` indexed by id, a view of wasm memory. */
  get localRotations() {
    TransformTree.#live(this, "TransformTree.localRotations");
    return TransformTree.#v(this)[1];
  }

  /** The local scales, `3 * capacity` f32 indexed by id, a view of wasm memory. */
  get localScales() {
    TransformTree.#live(this, "TransformTree.localScales");
    return TransformTree.#v(this)[2];
  }

  /**
   * Adds a node under `parent` (a node id, or -1 for a root) and returns its id. Translation and
   * scale are arrays of 3 (default `[0, 0, 0]` and `[1, 1, 1]`), the rotation a Quat-like
   * (default the identity).
   */
  add(parent, translation = undefined, rotation = undefined, scale = undefined) {
    const F = "TransformTree.add";
    TransformTree.#live(this, F);
    const p = parentId(F, "parent", parent);
    const t = translation === undefined ? [0, 0, 0] : finite3(F, "translation", numbers(F, "translation", translation, 3));
    const q = rotation === undefined ? [0, 0, 0, 1] : TransformTree.#rotation(F, rotation);
    const s = scale === undefined ? [1, 1, 1] : finite3f(F, "scale", numbers(F, "scale", scale, 3));
    const h = TransformTree.#live(this, F);
    const o = O();
    if (raw.tree_add(h, p, t[0], t[1], t[2], q[0], q[1], q[2], q[3], s[0], s[1], s[2]) !== 0) throw fail(F);
    return o[0];
  }

  static #rotation(F, q) {
    return rotation(F, "rotation", q);
  }

  /** Removes node `id` and its whole subtree; returns how many nodes were removed. Their ids are reused by later `add`s. */
  remove(id) {
    const F = "TransformTree.remove";
    const h = TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    const o = O();
    if (raw.tree_remove(h, i) !== 0) throw fail(F);
    return o[0];
  }

  /** Whether `id` is a node of the tree. */
  has(id) {
    const F = "TransformTree.has";
    const h = TransformTree.#live(this, F);
    if (typeof id !== "number") throw typeError(F, "id", "a node id (an integer)", id);
    if (!Number.isInteger(id) || id < 0 || id > 0xfffffffe) return false;
    const o = O();
    if (raw.tree_contains(h, id) !== 0) throw fail(F);
    return o[0] === 1;
  }

  /** The parent of node `id`, or -1 for a root. */
  parentOf(id) {
    const F = "TransformTree.parentOf";
    const h = TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    const o = O();
    if (raw.tree_parent(h, i) !== 0) throw fail(F);
    return o[0];
  }

  /** Sets the local transform of node `id` (translation and scale arrays of 3, rotation a Quat-like). */
  setLocal(id, translation, rotation, scale) {
    const F = "TransformTree.setLocal";
    TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    const t = finite3(F, "translation", numbers(F, "translation", translation, 3));
    const q = TransformTree.#rotation(F, rotation);
    const s = finite3f(F, "scale", numbers(F, "scale", scale, 3));
    const h = TransformTree.#live(this, F);
    if (raw.tree_set_local(h, i, t[0], t[1], t[2], q[0], q[1], q[2], q[3], s[0], s[1], s[2]) !== 0) throw fail(F);
    return this;
  }

  /** Sets the local translation of node `id` (`x, y, z` or `[x, y, z]`, kept in f64). */
  setTranslation(id, a, b, c) {
    const F = "TransformTree.setTranslation";
    TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    readV(F, "translation", a, b, c);
    const v = finite3(F, "translation", [VA[0], VA[1], VA[2]]);
    const h = TransformTree.#live(this, F);
    if (raw.tree_set_translation(h, i, v[0], v[1], v[2]) !== 0) throw fail(F);
    return this;
  }

  /** Sets the local rotation of node `id`; its scale is not read or written, so it stays exact. */
  setRotation(id, q) {
    const F = "TransformTree.setRotation";
    TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    const r = TransformTree.#rotation(F, q);
    const h = TransformTree.#live(this, F);
    if (raw.tree_set_rotation(h, i, r[0], r[1], r[2], r[3]) !== 0) throw fail(F);
    return this;
  }

  /** Sets the local scale of node `id` (`x, y, z` or `[x, y, z]`). */
  setScale(id, a, b, c) {
    const F = "TransformTree.setScale";
    TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    readV(F, "scale", a, b, c);
    const v = finite3f(F, "scale", [VA[0], VA[1], VA[2]]);
    const h = TransformTree.#live(this, F);
    if (raw.tree_set_scale(h, i, v[0], v[1], v[2]) !== 0) throw fail(F);
    return this;
  }

  /** The local transform of node `id`: `{ translation: Float64Array(3), rotation: Quat, scale: Float32Array(3) }`. */
  getLocal(id) {
    const F = "TransformTree.getLocal";
    const h = TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    const o = O();
    if (raw.tree_local(h, i) !== 0) throw fail(F);
    return nodeTrs(o);
  }

  /**
   * After writing locals through the views, marks the nodes with ids `first` to
   * `first + count - 1` as changed (ids in the range that are not nodes are skipped). Their
   * locals are checked as the setters check them; on an error nothing is marked.
   */
  markChanged(first, count = 1) {
    const F = "TransformTree.markChanged";
    const h = TransformTree.#live(this, F);
    const a = TransformTree.#count(F, "first", first);
    const n = TransformTree.#count(F, "count", count);
    return TransformTree.#marked(this, F, raw.tree_mark_changed(h, a, n));
  }

  /** After writing locals through the views, marks every node as changed (checked as `markChanged`). */
  markAllChanged() {
    const F = "TransformTree.markAllChanged";
    const h = TransformTree.#live(this, F);
    return TransformTree.#marked(this, F, raw.tree_mark_all_changed(h));
  }

  static #count(F, name, v) {
    if (typeof v !== "number") throw typeError(F, name, "an integer", v);
    if (!Number.isInteger(v) || v < 0 || v > 0xffffffff) {
      throw Object.assign(new RangeError(`${F}: \`${name}\` must be an integer from 0 to 2^32 - 1, got ${v}`), { code: "OUT_OF_RANGE" });
    }
    return v;
  }

  static #marked(self, F, status) {
    if (status === 0) return self;
    const bad = O()[0];
    const e = fail(F);
    if (e.code !== "OUT_OF_RANGE" || /`local/.test(e.message)) e.message += ` (node ${bad})`;
    throw e;
  }

  /** Recomputes the world transforms of the changed nodes and their descendants; nothing when nothing changed. */
  update() {
    const F = "TransformTree.update";
    if (raw.tree_update(TransformTree.#live(this, F)) !== 0) throw fail(F);
    return this;
  }

  /** The world matrix of node `id` (brought up to date first): f32, column-major, a new Float32Array(16) or into `out`. */
  worldMatrix(id, out = undefined) {
    const F = "TransformTree.worldMatrix";
    const h = TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    const o = O();
    if (raw.tree_world_matrix(h, i, 0, 0, 0) !== 0) throw fail(F);
    return result(F, out, o, 16);
  }

  /** The world position of node `id` in f64 (for an anchor that follows a node), a new Float64Array(3) or into `out`. */
  worldPosition(id, out = undefined) {
    const F = "TransformTree.worldPosition";
    const h = TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    const o = O();
    if (raw.tree_world_position(h, i) !== 0) throw fail(F);
    if (out === undefined) return new F64([o[0], o[1], o[2]]);
    return result(F, out, o, 3);
  }

  /**
   * The world transform of node `id` as `{ translation (Float64Array), rotation, scale }`.
   * Throws (code `"SHEAR"`) when it has shear, which no TRS can hold (a non-uniformly scaled
   * ancestor and a rotation below it): see `tryWorldTrs`, `worldMatrix`.
   */
  worldTrs(id) {
    return TransformTree.#worldTrs(this, "TransformTree.worldTrs", id);
  }

  static #worldTrs(self, F, id) {
    const h = TransformTree.#live(self, F);
    const i = nodeId(F, "id", id);
    const o = O();
    if (raw.tree_world_trs(h, i) !== 0) throw fail(F);
    return nodeTrs(o);
  }

  /** `worldTrs(id)`, or `null` when the world transform has shear or is singular. */
  tryWorldTrs(id) {
    try {
      return TransformTree.#worldTrs(this, "TransformTree.tryWorldTrs", id);
    } catch (e) {
      if (e.code === "SHEAR" || e.code === "SINGULAR") return null;
      throw e;
    }
  }

  /**
   * Writes f32 column-major world matrices into `out` (a Float32Array or an F32Buffer), brought
   * up to date first. With `ids`, matrix `k` is node `ids[k]`'s and `out` has `16 * ids.length`
   * floats. Without, matrix `i` is node `i`'s, for `out.length / 16` ids from `idLimit` to
   * `capacity`, and ids that are not nodes get zeros (a zero matrix draws nothing). `anchor`
   * (`[x, y, z]`, default the origin) is subtracted from every translation in f64 before
   * rounding: pass the camera position to keep far-away scenes precise.
   */
  writeWorldMatrices(out, ids = undefined, anchor = undefined) {
    const F = "TransformTree.writeWorldMatrices";
    TransformTree.#live(this, F);
    const bh = bufferHandle(out, F, "out");
    let len;
    if (bh === 0) {
      if (typedArrayTag(out) !== "Float32Array") throw typeError(F, "out", "a Float32Array or an F32Buffer", out);
      len = taLength.call(out);
    } else {
      len = taLength.call(bufferView(out));
    }
    const list = ids === undefined || ids === null ? null : readIds(F, ids);
    const a = anchor === undefined || anchor === null ? [0, 0, 0] : finite3(F, "anchor", numbers(F, "anchor", anchor, 3));
    const h = TransformTree.#live(this, F);
    const cap = this.#cap;
    const wrong = (expected) => Object.assign(new Error(`${F}: \`out\` has length ${len}, expected ${expected}`), { code: "WRONG_LENGTH" });
    if (list === null) {
      O();
      if (raw.tree_info(h) !== 0) throw fail(F);
      const limit = O()[2];
      if (len % 16 !== 0 || len > 16 * cap || len < 16 * limit) throw wrong(16 * Math.min(Math.max(Math.floor(len / 16), limit), cap));
      const k = len / 16;
      if (bh !== 0) {
        if (raw.tree_write_matrices_to_buffer(h, bh, 0, 0, k, a[0], a[1], a[2]) !== 0) throw fail(F);
      } else {
        // The tree keeps its f32 matrices up to date (only the changed ones are rewritten by
        // `update`, for the same anchor): one copy out of wasm memory.
        const o = O();
        if (raw.tree_world_matrices(h, a[0], a[1], a[2]) !== 0) throw fail(F);
        // (Nothing to copy for an empty `out`, which may be a detached array.)
        if (len > 0) taSet.call(out, new F32(wasmMemory().buffer, o[0], len));
      }
      return out;
    }
    const m = taLength.call(list);
    if (len !== 16 * m) throw wrong(16 * m);
    const room = Math.min(Math.max(cap, 1), IDS_CHUNK);
    const v = TransformTree.#v(this);
    if (m > room) {
      // More ids than fit in one chunk: all are checked before anything is written.
      for (let at = 0; at < m; at += room) {
        const c = Math.min(room, m - at);
        taSet.call(v[4], list.subarray(at, at + c));
        if (raw.tree_check_ids(h, c) !== 0) throw fail(F);
      }
    }
    for (let at = 0; at < m; at += room) {
      const c = Math.min(room, m - at);
      taSet.call(v[4], m <= room ? list : list.subarray(at, at + c));
      if (bh !== 0) {
        if (raw.tree_write_matrices_to_buffer(h, bh, at, 1, c, a[0], a[1], a[2]) !== 0) throw fail(F);
      } else {
        if (raw.tree_write_matrices(h, 1, c, a[0], a[1], a[2]) !== 0) throw fail(F);
        taSet.call(out, v[3].subarray(0, 16 * c), 16 * at);
      }
    }
    return out;
  }

  /**
   * The tree's own f32 world matrices, relative to `anchor` (default the origin), brought up to
   * date: a Float32Array **view of wasm memory**, `16 * capacity` floats, node `id`'s matrix at
   * `16 * id` (zeros for ids that are not nodes). No copy: the fastest way to read every
   * matrix. `update()` keeps it current for the same anchor (only the recomputed nodes'
   * matrices are rewritten), a new anchor rewrites all. Read it again after calls into
   * nodrift (memory growth detaches views, as for `TransformPool.matrices`); do not write it.
   */
  worldMatricesView(anchor = undefined) {
    const F = "TransformTree.worldMatricesView";
    TransformTree.#live(this, F);
    const a = anchor === undefined || anchor === null ? [0, 0, 0] : finite3(F, "anchor", numbers(F, "anchor", anchor, 3));
    const h = TransformTree.#live(this, F);
    const o = O();
    if (raw.tree_world_matrices(h, a[0], a[1], a[2]) !== 0) throw fail(F);
    const ptr = o[0];
    const buffer = wasmMemory().buffer;
    if (this.#kept === null || this.#kept.buffer !== buffer || this.#keptPtr !== ptr) {
      this.#kept = new F32(buffer, ptr, 16 * this.#cap);
      this.#keptPtr = ptr;
    }
    return this.#kept;
  }

  /**
   * Moves node `id` (with its subtree) under `newParent` (a node id, or -1 for a root). With
   * `{ keepWorld: true }` the local transform is solved so the world transform stays; returns
   * the residual, how much of the local 3x3 no TRS could keep (rounding-sized normally; larger
   * when a non-uniformly scaled new parent would need shear). Without, the local is kept and 0
   * is returned. Throws (`OUT_OF_RANGE`) when `newParent` is in the subtree of `id`.
   */
  reparent(id, newParent, options = undefined) {
    const F = "TransformTree.reparent";
    TransformTree.#live(this, F);
    const i = nodeId(F, "id", id);
    const p = parentId(F, "newParent", newParent);
    let keep = false;
    if (options !== undefined && options !== null) {
      object(F, "options", options, "an object of options ({ keepWorld })");
      for (const key of Object.keys(options)) {
        if (!OPTIONS.includes(key)) throw new Error(`${F}: unknown option \`${clip(key)}\` (known: ${OPTIONS.join(", ")})`);
      }
      const k = options.keepWorld;
      if (k !== undefined && typeof k !== "boolean") throw typeError(F, "options.keepWorld", "a boolean", k);
      keep = k === true;
    }
    const h = TransformTree.#live(this, F);
    const o = O();
    if (raw.tree_reparent(h, i, p, keep ? 1 : 0) !== 0) throw fail(F);
    return o[0];
  }

  /** Frees the tree's memory and detaches its views; later calls throw. Calling it twice is harmless. */
  free() {
    if (!(this !== null && typeof this === "object" && #h in this)) throw notMade("TransformTree.free", "TransformTree", this);
    const h = this.#h;
    if (h !== 0) {
      this.#h = 0;
      this.#views = null;
      this.#buffer = null;
      this.#kept = null;
      treeRegistry.unregister(this);
      freeTree(h);
    }
  }
}
if (dispose) TransformTree.prototype[dispose] = TransformTree.prototype.free;
