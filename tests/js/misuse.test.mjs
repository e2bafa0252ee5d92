// Hostile and mistaken uses of the JS layer, one test per case: getters and `valueOf` that
// free or allocate, methods called on the wrong object, copies, racing initialization,
// throwing and re-entering array-likes, detached buffers, absurd lengths, extreme magnitudes,
// resources used after free(). Each test asserts what the protection guarantees (and would
// fail without it), and that the module still computes a known answer afterwards.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { test } from "node:test";
import { fileURLToPath } from "node:url";
import init, {
  DriftSimulator, Quat, TransformPool, Trs, composeTrs, mulQuats, normalizeQuats, orthonormalizeGramSchmidt,
  quatsToEuler, rotateVec3s, scaleOf, setRotationAndScale, setRotationNaive, setRotationQuantized, slerpQuats,
  slerpQuatsEach, transformPoints,
} from "nodrift";
import { maxDiff, finiteOrError } from "./helpers.mjs";

const { memory } = await init();
const root = fileURLToPath(new URL("../..", import.meta.url));
const IDENTITY = { translation: [0, 0, 0], rotation: [0, 0, 0, 1], scale: [1, 1, 1] };

/** The module still computes known answers: a value method, a batch call, a pool, a simulator. */
function stillWorks() {
  assert.ok(maxDiff(Quat.fromAxisAngle(0, 0, 1, Math.PI / 2).rotateVec3(1, 0, 0), [0, 1, 0]) < 1e-6, "rotateVec3");
  const out = new Float32Array(4);
  mulQuats(out, [0, 0, Math.SQRT1_2, Math.SQRT1_2], [0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  assert.ok(maxDiff(out, [0, 0, 1, 0]) < 1e-6, "mulQuats");
  const pool = new TransformPool(2);
  pool.setTranslation(1, 1, 2, 3);
  pool.compose();
  assert.deepEqual(Array.from(pool.matrices.subarray(28, 32)), [1, 2, 3, 1], "pool");
  pool.free();
  const sim = new DriftSimulator();
  sim.step(10);
  assert.equal(sim.framesDone, 10, "simulator");
  sim.free();
}

/** Asserts that `fn` throws an Error of `type` (never a wasm trap) with `code`, matching `pattern`. */
function throwsLike(fn, { type = Error, code, pattern } = {}) {
  let thrown;
  try {
    fn();
  } catch (e) {
    thrown = e;
  }
  assert.ok(thrown !== undefined, "did not throw");
  assert.ok(!(thrown instanceof WebAssembly.RuntimeError), `wasm trap: ${thrown.message}`);
  assert.ok(thrown instanceof type, `${thrown?.constructor?.name}: ${thrown?.message} is not a ${type.name}`);
  if (code !== undefined) assert.equal(thrown.code, code, thrown.message);
  if (pattern !== undefined) assert.match(thrown.message, pattern);
  return thrown;
}

/** An allocation in wasm, and growth of its memory for sure (every view taken before is detached). */
function allocateAndGrow() {
  const pool = new TransformPool(10_000);
  memory.grow(1);
  return pool;
}

/** Detaches the buffer of a typed array (Node 20 has no ArrayBuffer.prototype.transfer). */
function detach(a) {
  const buf = a.buffer;
  if (typeof buf.transfer === "function") buf.transfer();
  else structuredClone(buf, { transfer: [buf] });
  assert.equal(a.length, 0, "detached");
  return a;
}

const allFinite = (values) => Array.from(values).every(Number.isFinite);


// ---- getters and valueOf that free the receiver or allocate ----

test("TransformPool.set: a getter of the Trs that frees the pool throws FREED and writes nowhere", (t) => {
  for (const field of ["translation", "rotation", "scale"]) {
    const pool = new TransformPool(4);
    const offsets = [pool.translations.byteOffset, pool.rotations.byteOffset, pool.scales.byteOffset];
    let other = null;
    const trs = { translation: [9, 9, 9], rotation: Quat.fromAxisAngle(0, 0, 1, 1), scale: [5, 5, 5] };
    const value = trs[field];
    // The getter frees the pool and allocates another of the same size: it takes the freed
    // memory, so a write through views taken before the arguments were read would land in it.
    Object.defineProperty(trs, field, {
      get() {
        pool.free();
        other = new TransformPool(4);
        return value;
      },
    });
    throwsLike(() => pool.set(1, trs), { code: "FREED", pattern: /^TransformPool\.set: this TransformPool was already freed/ });
    const reused = [other.translations.byteOffset, other.rotations.byteOffset, other.scales.byteOffset].some((o, i) => o === offsets[i]);
    t.diagnostic(`${field}: the new pool ${reused ? "reuses" : "does not reuse"} the freed memory`);
    for (let i = 0; i < 4; i++) assert.deepEqual(other.get(i).toJSON(), IDENTITY, `${field}: the other pool was written into`);
    other.free();
  }
  stillWorks();
});

test("TransformPool.setTranslation / setRotation / setScale: an argument getter that frees the pool throws FREED", () => {
  const cases = [
    ["setTranslation", (pool) => [{ length: 3, 0: 1, get 1() { pool.free(); return 2; }, 2: 3 }]],
    ["setScale", (pool) => [Object.defineProperty([1, 1, 1], 2, { get() { pool.free(); return 1; } })]],
    ["setRotation", (pool) => [{ x: 0, y: 0, z: 0, get w() { pool.free(); return 1; } }]],
  ];
  for (const [method, args] of cases) {
    const pool = new TransformPool(2);
    let other = null;
    const a = args(pool);
    throwsLike(() => {
      pool[method](1, ...a);
      other = "not reached";
    }, { code: "FREED", pattern: new RegExp(`^TransformPool\\.${method}: this TransformPool was already freed`) });
    assert.equal(other, null);
  }
  stillWorks();
});

test("TransformPool.set: a getter that allocates (wasm memory grows) still lands the values in the pool", () => {
  const pool = new TransformPool(4);
  const q = Quat.fromAxisAngle(0, 0, 1, 1);
  const before = memory.buffer;
  let big = null;
  pool.set(2, {
    get translation() {
      big = allocateAndGrow();
      return [1, 2, 3];
    },
    rotation: q,
    scale: [4, 5, 6],
  });
  assert.notEqual(memory.buffer, before, "memory grew inside the getter");
  assert.deepEqual(pool.get(2).toJSON(), { translation: [1, 2, 3], rotation: q.toJSON(), scale: [4, 5, 6] });
  // The same for the single-part setters.
  const grow = allocateAndGrow;
  const held = [];
  pool.setTranslation(3, { length: 3, get 0() { held.push(grow()); return 7; }, 1: 8, 2: 9 });
  pool.setRotation(3, { get x() { held.push(grow()); return q.x; }, y: q.y, z: q.z, w: q.w });
  pool.setScale(3, Object.defineProperty([1, 2, 3], 1, { get() { held.push(grow()); return 2; } }));
  assert.deepEqual(pool.get(3).toJSON(), { translation: [7, 8, 9], rotation: q.toJSON(), scale: [1, 2, 3] });
  pool.compose();
  assert.deepEqual(Array.from(pool.matrices.subarray(16 * 2, 16 * 3)), Array.from(pool.get(2).toMat4()));
  for (const p of [big, ...held, pool]) p.free();
  stillWorks();
});

test("value methods whose argument getters allocate (memory grows) or throw: the right answer, or nothing changed", () => {
  const a = Quat.fromAxisAngle(1, 2, 3, 0.7);
  const b = Quat.fromAxisAngle(-1, 0, 2, 1.1);
  const trs = Trs.fromParts([1, 2, 3], a, [2, 3, 4]);
  const uniform = Trs.fromParts([1, 2, 3], a, [2, 2, 2]);
  const held = [];
  const growing = (q) => ({ get x() { held.push(allocateAndGrow()); return q.x; }, y: q.y, z: q.z, w: q.w });
  const growingArray = (values) => {
    let last = values[values.length - 1];
    return Object.defineProperty(Array.from(values), values.length - 1, {
      get() {
        held.push(allocateAndGrow());
        return last;
      },
      set(v) {
        last = v;
      },
    });
  };
  const growingTrs = (t) => ({ get translation() { held.push(allocateAndGrow()); return t.translation; }, rotation: growing(t.rotation), scale: growingArray(t.scale) });
  const cases = [
    ["Quat.mul", () => a.mul(growing(b)), () => a.mul(b)],
    ["Quat.mul (this)", () => Quat.prototype.mul.call(growing(a), b), () => a.mul(b)],
    ["Quat.slerp", () => a.slerp(growing(b), 0.3), () => a.slerp(b, 0.3)],
    ["Quat.angleTo", () => a.angleTo(growing(b)), () => a.angleTo(b)],
    ["Quat.rotateVec3", () => a.rotateVec3(growingArray([1, 2, 3])), () => a.rotateVec3(1, 2, 3)],
    ["Quat.squad", () => Quat.squad(a, growing(b), a, growing(b), 0.5), () => Quat.squad(a, b, a, b, 0.5)],
    ["Quat.fromMat4", () => Quat.fromMat4(growingArray(a.toMat4())), () => Quat.fromMat4(a.toMat4())],
    ["Trs.mul", () => uniform.mul(growingTrs(uniform)), () => uniform.mul(uniform)],
    ["Trs.toMat4 (this)", () => Trs.prototype.toMat4.call(growingTrs(trs)), () => trs.toMat4()],
    ["Trs.transformPoint", () => trs.transformPoint(growingArray([1, 2, 3])), () => trs.transformPoint(1, 2, 3)],
    ["Trs.fromMat4", () => Trs.fromMat4(growingArray(trs.toMat4())), () => Trs.fromMat4(trs.toMat4())],
    ["setRotationNaive", () => setRotationNaive(growingArray(trs.toMat4()), growing(b)), () => setRotationNaive(trs.toMat4(), b)],
  ];
  for (const [name, hostile, plain] of cases) {
    const before = memory.buffer;
    const got = hostile();
    assert.notEqual(memory.buffer, before, `${name}: memory grew during the call`);
    const want = plain();
    const norm = (r) => (r instanceof Trs ? r.toJSON() : typeof r === "number" ? r : Array.from(r instanceof Quat ? r.toArray() : r));
    assert.deepEqual(norm(got), norm(want), name);
  }
  for (const p of held.splice(0)) p.free();
  // A getter that throws part-way: the receiver is left as it was.
  const t = Trs.fromParts([1, 2, 3], a, [2, 2, 2]);
  const snapshot = JSON.stringify(t);
  const boom = new Error("boom");
  const bad = { translation: [9, 9, 9], rotation: b, get scale() { throw boom; } };
  assert.throws(() => t.copy(bad), (e) => e === boom);
  assert.throws(() => t.setRotation({ x: 0, y: 0, z: 0, get w() { throw boom; } }), (e) => e === boom);
  assert.throws(() => t.setTranslation(growingArray([1, 2]).concat([{ valueOf: () => 3 }])), TypeError);
  assert.equal(JSON.stringify(t), snapshot);
  const q = a.clone();
  assert.throws(() => q.copy({ x: 1, y: 2, z: 3, get w() { throw boom; } }), (e) => e === boom);
  assert.deepEqual(q, a);
  for (const p of held) p.free();
  stillWorks();
});

test("TransformPool methods with an object index: TypeError, valueOf never runs, nothing changes", () => {
  const pool = new TransformPool(4);
  pool.setTranslation(0, 1, 2, 3);
  let ran = 0;
  const index = { valueOf: () => (ran++, pool.free(), 0), [Symbol.toPrimitive]: () => (ran++, pool.free(), 0) };
  const trs = Trs.fromParts([9, 9, 9], Quat.identity(), [9, 9, 9]);
  const calls = {
    get: () => pool.get(index),
    set: () => pool.set(index, trs),
    setTranslation: () => pool.setTranslation(index, 9, 9, 9),
    setRotation: () => pool.setRotation(index, Quat.fromAxisAngle(1, 0, 0, 1)),
    setScale: () => pool.setScale(index, [9, 9, 9]),
  };
  for (const [name, call] of Object.entries(calls)) {
    throwsLike(call, { type: TypeError, pattern: new RegExp(`^TransformPool\\.${name}: \`index\` must be a number`) });
  }
  for (const bad of ["0", 0n, [0], new Number(0), null]) throwsLike(() => pool.set(bad, trs), { type: TypeError });
  assert.equal(ran, 0, "valueOf was never called");
  assert.equal(pool.length, 4, "the pool was not freed");
  assert.deepEqual(pool.get(0).toJSON(), { ...IDENTITY, translation: [1, 2, 3] });
  for (let i = 1; i < 4; i++) assert.deepEqual(pool.get(i).toJSON(), IDENTITY);
  throwsLike(() => new TransformPool(index), { type: TypeError, pattern: /^new TransformPool: `capacity` must be an integer/ });
  assert.equal(ran, 0);
  pool.free();
  stillWorks();
});

test("DriftSimulator.step with an object: TypeError, valueOf never runs, nothing changes", () => {
  const sim = new DriftSimulator();
  sim.step(100);
  const before = JSON.stringify([sim.results(), sim.series("naive")], (k, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v));
  let ran = 0;
  const hostile = [
    { valueOf: () => (ran++, sim.free(), 5) },
    { [Symbol.toPrimitive]: () => (ran++, sim.step(1000), 5) },
    "5", 5n, [5], new Number(5), null, undefined,
  ];
  for (const frames of hostile) {
    throwsLike(() => sim.step(frames), { type: TypeError, pattern: /^DriftSimulator\.step: `frames` must be an integer/ });
  }
  assert.equal(ran, 0, "valueOf / toPrimitive was never called");
  assert.equal(sim.framesDone, 100);
  const after = JSON.stringify([sim.results(), sim.series("naive")], (k, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v));
  assert.equal(after, before, "no frame ran, no result changed");
  // Options are read the same way: a number option given as an object is refused.
  throwsLike(() => new DriftSimulator({ anglePerFrame: { valueOf: () => (ran++, 0.1) } }), { type: TypeError });
  assert.equal(ran, 0);
  sim.step(1);
  assert.equal(sim.framesDone, 101);
  sim.free();
  stillWorks();
});

// ---- methods called on the wrong object ----

test("a method of one class called on the other: a TypeError, or harmless to the receiver", () => {
  const trs = Trs.fromParts([1, 2, 3], Quat.fromAxisAngle(0, 1, 0, 0.5), [2, 2, 2]);
  throwsLike(() => Quat.prototype.toString.call(trs), { type: TypeError, pattern: /^Quat\.toString: `this` must be a Quat/ });
  const q = Quat.fromAxisAngle(1, 0, 0, 0.25);
  const qBefore = { ...q };
  throwsLike(() => Trs.prototype.setTranslation.call(q, 1, 2, 3), { type: TypeError, pattern: /^Trs\.setTranslation: `this\.translation` must be an array of 3 numbers/ });
  assert.deepEqual({ ...q }, qBefore, "the Quat was not written to");
  assert.deepEqual(Object.keys(q), ["x", "y", "z", "w"]);

  // Every method, both ways. Methods that only read throw a TypeError; the few that only
  // assign fields (Quat#set, Quat#copy, Trs#setRotation, Trs#copy) may add those fields, but
  // never change what the receiver is as its own class.
  const qArgs = { set: [0, 0, 0, 1], copy: [Quat.identity()], mul: [q], hamilton: [q], dot: [q], equals: [q], angleTo: [q],
    rotateVec3: [1, 0, 0], slerp: [q, 0.5], slerpLong: [q, 0.5], nlerp: [q, 0.5], pow: [0.5], swingTwist: [0, 1, 0] };
  const mat = trs.toMat4();
  for (const name of Object.getOwnPropertyNames(Quat.prototype)) {
    if (name === "constructor") continue;
    const victim = trs.clone();
    let threw = null;
    try {
      Quat.prototype[name].apply(victim, qArgs[name] ?? []);
    } catch (e) {
      threw = e;
    }
    if (threw) assert.ok(threw instanceof TypeError, `Quat#${name} on a Trs: ${threw}`);
    else assert.ok(["set", "copy"].includes(name), `Quat#${name} on a Trs did not throw`);
    assert.deepEqual(victim.toMat4(), mat, `Quat#${name} changed the Trs`);
  }
  const tArgs = { setTranslation: [1, 2, 3], setRotation: [Quat.identity()], setScale: [1, 2, 3], copy: [trs], mul: [trs], tryMul: [trs],
    mulMatrix: [trs], lerp: [trs, 0.5], transformPoint: [1, 2, 3], transformVector: [1, 2, 3], equals: [trs] };
  for (const name of Object.getOwnPropertyNames(Trs.prototype)) {
    if (name === "constructor") continue;
    const victim = q.clone();
    let threw = null;
    try {
      Trs.prototype[name].apply(victim, tArgs[name] ?? []);
    } catch (e) {
      threw = e;
    }
    if (threw) assert.ok(threw instanceof TypeError, `Trs#${name} on a Quat: ${threw}`);
    // tryInverse calls `this.inverse()`, which a Quat has: it returns the Quat's inverse.
    else assert.ok(["setRotation", "copy", "tryInverse"].includes(name), `Trs#${name} on a Quat did not throw`);
    assert.deepEqual([victim.x, victim.y, victim.z, victim.w], [q.x, q.y, q.z, q.w], `Trs#${name} changed the Quat`);
    assert.deepEqual(victim.rotateVec3(1, 2, 3), q.rotateVec3(1, 2, 3));
  }
  // Resources are brand-checked against each other too.
  const pool = new TransformPool(1);
  const sim = new DriftSimulator();
  throwsLike(() => TransformPool.prototype.compose.call(sim), { type: TypeError, pattern: /`this` must be a TransformPool/ });
  throwsLike(() => DriftSimulator.prototype.step.call(pool, 1), { type: TypeError, pattern: /`this` must be a DriftSimulator/ });
  throwsLike(() => TransformPool.prototype.free.call(q), { type: TypeError });
  pool.free();
  sim.free();
  stillWorks();
});

// ---- copies ----

test("a copied Quat ({...q}, Object.assign onto its prototype, structuredClone) is a value that computes the same", () => {
  const q = Quat.fromAxisAngle(1, 2, 3, 0.7);
  const r = Quat.fromAxisAngle(-1, 0, 2, 1.1);
  const copies = {
    "Object.assign(Object.create(Quat.prototype), q)": Object.assign(Object.create(Quat.prototype), q),
    "{ ...q }": { ...q },
    "structuredClone(q)": structuredClone(q),
    "JSON round trip": JSON.parse(JSON.stringify({ ...q })),
  };
  const m = Trs.fromParts([1, 2, 3], Quat.identity(), [1.5, 1.5, 1.5]).toMat4();
  const pool = new TransformPool(1);
  for (const [name, c] of Object.entries(copies)) {
    const P = Quat.prototype;
    assert.deepEqual(r.mul(c), r.mul(q), `${name} as an argument`);
    assert.deepEqual(P.mul.call(c, r), q.mul(r), `${name} as this`);
    assert.deepEqual(P.hamilton.call(c, r), q.hamilton(r), name);
    assert.deepEqual(P.rotateVec3.call(c, [1, 2, 3]), q.rotateVec3(1, 2, 3), name);
    assert.deepEqual(P.toEuler.call(c, "ZYX"), q.toEuler("ZYX"), name);
    assert.deepEqual(P.toMat4.call(c), q.toMat4(), name);
    assert.deepEqual(P.slerp.call(c, r, 0.3), q.slerp(r, 0.3), name);
    assert.equal(P.angleTo.call(c, r), q.angleTo(r), name);
    assert.equal(P.toString.call(c), String(q), name);
    assert.deepEqual(Quat.squad(c, c, r, r, 0.5), Quat.squad(q, q, r, r, 0.5), name);
    assert.deepEqual(Trs.fromParts([0, 0, 0], c, [1, 1, 1]).toMat4(), Trs.fromParts([0, 0, 0], q, [1, 1, 1]).toMat4(), name);
    assert.deepEqual(setRotationNaive(m.slice(), c), setRotationNaive(m.slice(), q), name);
    pool.setRotation(0, c);
    assert.deepEqual(pool.get(0).rotation, q, name);
    // A value, not a handle: changing the copy leaves the original as it was.
    c.x = 0.5;
    assert.notEqual(q.x, 0.5, `${name}: writing the copy changed the original`);
  }
  const before = { ...q };
  const copy = Object.assign(Object.create(Quat.prototype), q);
  copy.set(0, 0, 0, 1);
  assert.deepEqual({ ...q }, before);
  pool.free();
  stillWorks();
});

test("a copied Trs (structuredClone, spread, Object.assign onto its prototype) is a value that computes the same", () => {
  const trs = Trs.fromParts([1, 2, 3], Quat.fromAxisAngle(0, 1, 0, 0.5), [2, 3, 4]);
  const other = Trs.fromParts([-1, 0, 2], Quat.fromAxisAngle(1, 0, 0, 0.2), [1, 1, 1]);
  const pool = new TransformPool(1);
  for (const c of [structuredClone(trs), { ...trs }, Object.assign(Object.create(Trs.prototype), structuredClone(trs))]) {
    assert.deepEqual(Trs.prototype.toMat4.call(c), trs.toMat4());
    assert.deepEqual(other.mulMatrix(c), other.mulMatrix(trs));
    assert.deepEqual(Trs.prototype.transformPoint.call(c, 1, 1, 1), trs.transformPoint(1, 1, 1));
    assert.ok(Trs.prototype.equals.call(c, trs));
    pool.set(0, c);
    assert.ok(pool.get(0).equals(trs));
  }
  pool.free();
  stillWorks();
});

test("a copied TransformPool or DriftSimulator throws a TypeError on every method and getter; the original is untouched", () => {
  const pool = new TransformPool(2);
  pool.setTranslation(1, 4, 5, 6);
  const sim = new DriftSimulator();
  sim.step(50);
  const poolArgs = { get: [0], set: [0, new Trs()], setTranslation: [0, 1, 2, 3], setScale: [0, 1, 2, 3], setRotation: [0, Quat.identity()] };
  const simArgs = { step: [10], result: ["naive"], series: ["naive"] };
  for (const [Class, original, args] of [[TransformPool, pool, poolArgs], [DriftSimulator, sim, simArgs]]) {
    const fakes = {
      "Object.assign(Object.create(prototype), original)": Object.assign(Object.create(Class.prototype), original),
      "Object.create(prototype)": Object.create(Class.prototype),
      "a Proxy of the original": new Proxy(original, {}),
      "{ ...original }": { ...original },
    };
    const keys = [...Object.getOwnPropertyNames(Class.prototype), ...Object.getOwnPropertySymbols(Class.prototype)].filter((k) => k !== "constructor");
    assert.ok(keys.length >= (Class === TransformPool ? 13 : 6));
    for (const [how, fake] of Object.entries(fakes)) {
      for (const key of keys) {
        const d = Object.getOwnPropertyDescriptor(Class.prototype, key);
        const call = d.get ? () => d.get.call(fake) : () => d.value.apply(fake, args[key] ?? []);
        throwsLike(call, { type: TypeError, pattern: new RegExp(`\`this\` must be an? ${Class.name}`) });
      }
      void how;
    }
  }
  // free() on the copies did not free the originals.
  assert.equal(pool.length, 2);
  assert.deepEqual(Array.from(pool.get(1).translation), [4, 5, 6]);
  assert.equal(sim.framesDone, 50);
  pool.free();
  sim.free();
  stillWorks();
});

// ---- initialization ----

test("init() racing initSync() gives one instance, whatever the order (fresh processes)", () => {
  for (const order of ["init-then-initSync", "initSync-then-init", "many", "init-twice-then-initSync-late"]) {
    const res = spawnSync(process.execPath, [fileURLToPath(new URL("./fixtures/init-race.mjs", import.meta.url)), order], { encoding: "utf8", cwd: root });
    assert.equal(res.status, 0, `${order}: ${res.stderr}`);
    assert.equal(res.stderr, "", `${order}: no warnings`);
    const r = JSON.parse(res.stdout);
    assert.equal(r.initialized, true, order);
    assert.ok(r.results >= 2, order);
    assert.equal(r.allSame, true, `${order}: every call returned the same object`);
    assert.equal(r.sameMemory, true, `${order}: one memory`);
    assert.equal(r.frozen, true, order);
    assert.deepEqual(r.keys, ["memory"], order);
    assert.equal(r.strategies, 5, `${order}: the name tables were read once`);
    assert.equal(r.sources, 3, order);
    assert.deepEqual(r.poolMatrix, [7, 8, 9, 1], `${order}: a pool made before the race settled still works`);
    assert.equal(r.poolViewOfMemory, true, order);
    assert.deepEqual(r.rotated, [0, 1, 0], order);
    assert.deepEqual(r.euler, [0.1, 0.2, 0.3], order);
  }
});

// ---- batch calls: array-likes that throw or re-enter ----

const N = 3000; // three chunks of the staging area (1024 elements each)

function batchData() {
  const a = new Float32Array(4 * N);
  const b = new Float32Array(4 * N);
  const v = new Float32Array(3 * N);
  for (let i = 0; i < N; i++) {
    a.set(Quat.fromAxisAngle(1, 0.5, 0, i * 1e-3).toArray(), 4 * i);
    b.set(Quat.fromAxisAngle(0, 1, 2, 1 + i * 2e-3).toArray(), 4 * i);
    v.set([Math.sin(i), Math.cos(i), i / N], 3 * i);
  }
  return { a, b, v, t: new Float32Array(N).map((_, i) => i / N), s: new Float32Array(3 * N).fill(1.5) };
}

/** A plain-array copy of `typed` whose element `at` runs `hook` when read. */
function hostileArray(typed, at, hook) {
  const arr = Array.from(typed);
  return new Proxy(arr, {
    get(target, key, receiver) {
      if (key === String(at)) hook();
      return Reflect.get(target, key, receiver);
    },
  });
}

test("a throw inside a batch call's read of an array-like input: `out` untouched, the module keeps working", () => {
  const d = batchData();
  const calls = {
    mulQuats: [4 * N, (x) => mulQuats(x.out, x.a, d.b), "a"],
    composeTrs: [16 * N, (x) => composeTrs(x.out, d.v, d.a, x.s), "s"],
    slerpQuatsEach: [4 * N, (x) => slerpQuatsEach(x.out, d.a, d.b, x.t), "t"],
    rotateVec3s: [3 * N, (x) => rotateVec3s(x.out, d.a, x.v), "v"],
    transformPoints: [3 * N, (x) => transformPoints(x.out, Trs.fromParts([1, 2, 3], Quat.identity(), [2, 2, 2]).toMat4(), x.v), "v"],
  };
  for (const [name, [len, run, which]] of Object.entries(calls)) {
    const expected = new Float32Array(len);
    run({ out: expected, a: d.a, s: d.s, t: d.t, v: d.v });
    for (const at of [5, d[which].length - 2]) { // early, and in the last chunk
      const out = new Float32Array(len).fill(7);
      const boom = new Error("boom");
      const args = { out, a: d.a, s: d.s, t: d.t, v: d.v };
      args[which] = hostileArray(d[which], at, () => {
        throw boom;
      });
      assert.throws(() => run(args), (e) => e === boom, `${name}: the getter's own error passes through`);
      assert.ok(out.every((x) => x === 7), `${name}: \`out\` was written before the inputs were all read (throw at ${at})`);
      // The next call gives the right answer.
      const again = new Float32Array(len);
      run({ out: again, a: d.a, s: d.s, t: d.t, v: d.v });
      assert.deepEqual(again, expected, name);
    }
  }
  stillWorks();
});

test("an array-like input whose getter re-enters nodrift (batch calls, allocations) gets the right answer", () => {
  const d = batchData();
  const expected = mulQuats(new Float32Array(4 * N), d.a, d.b);
  const held = [];
  const before = memory.buffer;
  const a = hostileArray(d.a, 5, () => {
    // Another batch call uses the same staging area; an allocation grows memory.
    slerpQuats(new Float32Array(4 * N), d.b, d.b, 0.5);
    held.push(allocateAndGrow());
  });
  const out = new Float32Array(4 * N);
  mulQuats(out, a, d.b);
  assert.notEqual(memory.buffer, before, "memory grew during the call");
  assert.deepEqual(out, expected);
  // The same with the re-entering input last among several.
  const mats = new Float32Array(16 * N);
  const want = composeTrs(new Float32Array(16 * N), d.v, d.a, d.s);
  composeTrs(mats, d.v, d.a, hostileArray(d.s, 3 * N - 1, () => quatsToEuler(new Float32Array(3 * N), d.b, "ZYX")));
  assert.deepEqual(mats, want);
  for (const p of held) p.free();
  stillWorks();
});

// ---- detached buffers ----

test("a detached `out` of a value method or a matrix function: a clear Error naming it, not a trap", () => {
  const q = Quat.fromAxisAngle(1, 2, 3, 0.5);
  const trs = Trs.fromParts([1, 2, 3], q, [2, 2, 2]);
  const cases = [
    ["Quat.rotateVec3", 3, (o) => q.rotateVec3(1, 0, 0, o)],
    ["Quat.rotateVec3", 3, (o) => q.rotateVec3([1, 0, 0], o)],
    ["Quat.toEuler", 3, (o) => q.toEuler("XYZ", o)],
    ["Quat.toMat3", 9, (o) => q.toMat3(o)],
    ["Quat.toMat4", 16, (o) => q.toMat4(o)],
    ["Trs.toMat4", 16, (o) => trs.toMat4(o)],
    ["Trs.inverseMatrix", 16, (o) => trs.inverseMatrix(o)],
    ["Trs.mulMatrix", 16, (o) => trs.mulMatrix(trs, o)],
    ["Trs.transformPoint", 3, (o) => trs.transformPoint(1, 2, 3, o)],
    ["Trs.transformVector", 3, (o) => trs.transformVector([1, 2, 3], o)],
    ["scaleOf", 3, (o) => scaleOf(trs.toMat4(), o)],
  ];
  for (const [name, n, call] of cases) {
    const out = detach(new Float32Array(n));
    throwsLike(() => call(out), { code: "WRONG_LENGTH", pattern: new RegExp(`^${name.replace(".", "\\.")}: \`out\` has length 0, expected ${n}$`) });
  }
  // In-place matrix functions: the matrix is the input, so a detached one is refused before anything runs.
  for (const [name, call] of [
    ["setRotationNaive", (m) => setRotationNaive(m, q)],
    ["setRotationAndScale", (m) => setRotationAndScale(m, q, 1, 2, 3)],
    ["setRotationQuantized", (m) => setRotationQuantized(m, q, 1 / 1024)],
    ["orthonormalizeGramSchmidt", (m) => orthonormalizeGramSchmidt(m)],
  ]) {
    throwsLike(() => call(detach(trs.toMat4())), { code: "WRONG_LENGTH", pattern: new RegExp(`^${name}: \`m\` has length 0, expected 16$`) });
  }
  // Detached inputs are arrays of length 0.
  throwsLike(() => Quat.fromArray(detach(new Float32Array(4))), { code: "WRONG_LENGTH", pattern: /^Quat\.fromArray: `array` has length 0, expected 4$/ });
  throwsLike(() => mulQuats(new Float32Array(4), [0, 0, 0, 1], detach(new Float32Array(4))), { code: "WRONG_LENGTH", pattern: /^mulQuats: `b` has length 0, expected 4$/ });
  stillWorks();
});

test("a detached `out` of a batch call: a clear Error naming the function and `out`", () => {
  for (const [name, call] of [
    ["mulQuats", (o) => mulQuats(o, [0, 0, 0, 1], [0, 0, 0, 1])],
    ["normalizeQuats", (o) => normalizeQuats(o, [0, 0, 0, 2])],
    ["composeTrs", (o) => composeTrs(o, [0, 0, 0], [0, 0, 0, 1], [1, 1, 1])],
  ]) {
    throwsLike(() => call(detach(new Float32Array(name === "composeTrs" ? 16 : 4))), { pattern: new RegExp(`^${name}: \`out\``) });
    stillWorks();
  }
  // A pool view passed as `out`, detached by an allocation in an input's getter during the call.
  const pool = new TransformPool(2);
  const held = [];
  const t = hostileArray([1, 2, 3, 4, 5, 6], 1, () => held.push(allocateAndGrow()));
  throwsLike(() => composeTrs(pool.matrices, t, [0, 0, 0, 1, 0, 0, 0, 1], [1, 1, 1, 1, 1, 1]), { pattern: /^composeTrs: `out`/ });
  for (const p of [...held, pool]) p.free();
  stillWorks();
});

test("Quat.toArray into a detached or short typed array: an Error, not a silent partial write", () => {
  const q = Quat.fromAxisAngle(0, 0, 1, 1);
  throwsLike(() => q.toArray(detach(new Float32Array(4))), { pattern: /^Quat\.toArray: `out`/ });
  throwsLike(() => q.toArray(new Float32Array(2)), { pattern: /^Quat\.toArray: `out`/ });
  throwsLike(() => q.toArray(new Float32Array(8), 6), { pattern: /^Quat\.toArray: `out`/ });
  // The same for a Trs `out` whose arrays cannot hold the result.
  const into = { translation: detach(new Float32Array(3)), rotation: new Quat(), scale: new Float32Array(3) };
  throwsLike(() => Trs.identity().mul(Trs.fromParts([1, 2, 3], q, [1, 1, 1]), into), { pattern: /^Trs\.mul: `out/ });
  stillWorks();
});

// ---- absurd lengths ----

test("Quat.fromArray with absurd lengths ({length: -1}, NaN, 1e10 ...): a clear error, no element read", () => {
  for (const length of [-1, NaN, Infinity, -Infinity, 2 ** 53, 1e10, 3.5]) {
    let reads = 0;
    const a = new Proxy({ length }, { get: (t, k) => (k === "length" ? t.length : (reads++, 0)) });
    throwsLike(() => Quat.fromArray(a), { code: "WRONG_LENGTH", pattern: new RegExp(`^Quat\\.fromArray: \`array\` has length ${length}, expected 4$`) });
    assert.equal(reads, 0, `length ${length}: elements were read`);
  }
  throwsLike(() => Quat.fromArray({ length: -1 }, 1), { code: "OUT_OF_RANGE", pattern: /^Quat\.fromArray: `offset` 1 \+ 4 is past the end of `array` \(length -1\)$/ });
  throwsLike(() => Quat.fromArray({ length: "4" }), { type: TypeError, pattern: /^Quat\.fromArray: `array` must be an array/ });
  throwsLike(() => Quat.fromArray([0, 0, 0, 1], -1), { type: RangeError, pattern: /`offset` must be a non-negative integer/ });
  throwsLike(() => Quat.fromArray([0, 0, 0, 1], 1), { code: "OUT_OF_RANGE", pattern: /`offset` 1 \+ 4 is past the end/ });
  assert.deepEqual(Quat.fromArray([9, 0, 0, 0, 1], 1), Quat.identity());
  stillWorks();
});

test("mulQuats(new Float32Array(2**24), [1], [1]) throws, `out` untouched, memory unchanged", () => {
  const bytes = memory.buffer.byteLength;
  const out = new Float32Array(2 ** 24).fill(7);
  throwsLike(() => mulQuats(out, [1], [1]), { code: "OUT_OF_RANGE", pattern: /^mulQuats: `a` is out of range: expected a length that is a multiple of 4/ });
  throwsLike(() => mulQuats(out, new Float32Array(4), [1]), { code: "WRONG_LENGTH", pattern: /^mulQuats: `b` has length 1, expected 4$/ });
  throwsLike(() => mulQuats(out, new Float32Array(2 ** 24), new Float32Array(4)), { code: "WRONG_LENGTH", pattern: /^mulQuats: `b` has length 4, expected 16777216$/ });
  throwsLike(() => composeTrs(out, [0, 0, 0], [0, 0, 0, 1], [1, 1, 1]), { code: "WRONG_LENGTH", pattern: /^composeTrs: `out` has length 16777216, expected 16$/ });
  assert.equal(memory.buffer.byteLength, bytes);
  assert.ok(out.every((x) => x === 7), "`out` was written");
  stillWorks();
});

test("{length: 1e10} (or 2**30) as a batch input: an error before any element is read, memory unchanged", () => {
  const bytes = memory.buffer.byteLength;
  for (const length of [1e10, 2 ** 32, -1, 2 ** 30 + 4]) {
    let reads = 0;
    const a = new Proxy({ length }, { get: (t, k) => (k === "length" ? t.length : (reads++, 0)) });
    throwsLike(() => mulQuats(new Float32Array(4), a, [0, 0, 0, 1]), { type: RangeError, code: "OUT_OF_RANGE", pattern: /^mulQuats: `a\.length` must be an integer from 0 to 1073741824/ });
    assert.equal(reads, 0, `length ${length}: elements were read`);
  }
  // A length the core can address but that does not match: refused by the length rules, before
  // the array-like is copied (copying it would allocate 4 GiB).
  let reads = 0;
  const huge = new Proxy({ length: 2 ** 30 }, { get: (t, k) => (k === "length" ? t.length : (reads++, 0)) });
  throwsLike(() => mulQuats(new Float32Array(4), huge, [0, 0, 0, 1]), { code: "WRONG_LENGTH", pattern: /^mulQuats: `b` has length 4, expected 1073741824$/ });
  throwsLike(() => slerpQuatsEach(new Float32Array(4), [0, 0, 0, 1], [0, 0, 0, 1], huge), { code: "WRONG_LENGTH", pattern: /^slerpQuatsEach: `t` has length 1073741824, expected 1$/ });
  assert.equal(reads, 0);
  assert.equal(memory.buffer.byteLength, bytes);
  stillWorks();
});

// ---- extreme values ----

test("Trs.inverseMatrix of a zero scale throws SINGULAR, never NaN", () => {
  for (const scale of [[0, 1, 1], [1, 0, 1], [1, 1, 0], [0, 0, 0], [-0, 2, 2]]) {
    const trs = Trs.fromParts([1, 2, 3], Quat.identity(), scale);
    throwsLike(() => trs.inverseMatrix(), { code: "SINGULAR", pattern: /^Trs\.inverseMatrix: matrix is singular/ });
    throwsLike(() => trs.inverse(), { code: "SINGULAR" });
    assert.equal(trs.tryInverse(), null);
    const out = new Float32Array(16).fill(7);
    throwsLike(() => trs.inverseMatrix(out), { code: "SINGULAR" });
    assert.ok(out.every((x) => x === 7), "`out` untouched");
  }
  // Scales so small that the inverse overflows f32: an error, or finite values.
  for (const s of [1e-30, 1e-38, 1e-40, 1e-45]) {
    const trs = Trs.fromParts([1, 2, 3], Quat.fromAxisAngle(1, 2, 3, 1), [s, s, s]);
    finiteOrError(() => trs.inverseMatrix(), `inverseMatrix of scale ${s}`);
  }
  stillWorks();
});

test("setRotationNaive on a matrix with a 3e38 column: finite values or an error (and the matrix untouched)", () => {
  const q = Quat.fromAxisAngle(1, 2, 3, 0.5);
  for (const column of [[3e38, 0, 0], [0, -3e38, 0], [3e38, 3e38, 3e38], [3.4028234663852886e38, 0, 0], [2e38, -2e38, 1]]) {
    for (let c = 0; c < 3; c++) {
      const m = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1]);
      m.set(column, 4 * c);
      const before = m.slice();
      for (const [name, run] of [
        ["setRotationNaive", (x) => setRotationNaive(x, q)],
        ["setRotationQuantized", (x) => setRotationQuantized(x, q, 1 / 1024)],
        ["orthonormalizeGramSchmidt", (x) => orthonormalizeGramSchmidt(x)],
      ]) {
        const x = before.slice();
        const r = finiteOrError(() => run(x), `${name} of column ${c} = ${column}`);
        if (r instanceof Error) assert.deepEqual(x, before, `${name}: the matrix was changed before the error`);
        else assert.equal(r, x, "in place");
      }
    }
  }
  stillWorks();
});

test("q.dot(r), q.mul(r), q.length() of quaternions with 3e38 components are finite", () => {
  const big = new Quat(3e38, 3e38, 3e38, 3e38);
  const f = Math.fround(3e38);
  assert.equal(big.length(), 2 * f);
  assert.equal(big.dot(big), 4 * f * f);
  assert.deepEqual(big.mul(big), new Quat(0.5, 0.5, 0.5, -0.5));
  const max = 3.4028234663852886e38;
  const mixed = [new Quat(max, -max, max, -max), new Quat(3e38, 0, 0, 1), new Quat(0, 0, -3e38, 3e38), new Quat(3e38, 1e-45, -3e38, 0)];
  for (const a of mixed) {
    for (const b of [...mixed, Quat.fromAxisAngle(1, 2, 3, 0.5)]) {
      assert.ok(Number.isFinite(a.length()), `${a}.length()`);
      assert.ok(Number.isFinite(a.dot(b)), `${a}.dot(${b})`);
      const p = a.mul(b);
      assert.ok(allFinite([p.x, p.y, p.z, p.w]) && Math.abs(p.length() - 1) < 1e-6, `${a}.mul(${b}) = ${p}`);
      for (const [name, run] of [["angleTo", () => a.angleTo(b)], ["slerp", () => a.slerp(b, 0.3)], ["nlerp", () => a.nlerp(b, 0.3)],
        ["normalize", () => a.normalize()], ["toMat4", () => a.toMat4()], ["toEuler", () => a.toEuler("ZXZ")], ["pow", () => a.pow(0.5)],
        ["rotateVec3", () => a.rotateVec3(1, 0, 0)], ["hamilton", () => a.hamilton(b)], ["equals", () => Number(a.equals(b))]]) {
        finiteOrError(run, `${a}.${name}`);
      }
    }
  }
  stillWorks();
});

test("new DriftSimulator({axis: [1e-45, 0, 0]}) gives finite results, the same as axis [1, 0, 0]", () => {
  const tiny = new DriftSimulator({ axis: [1e-45, 0, 0] });
  const unit = new DriftSimulator({ axis: [1, 0, 0] });
  for (const s of [tiny, unit]) s.step(3000);
  const dump = (s) => JSON.stringify([s.results(), ...DriftSimulator.strategies().map((k) => s.series(k))], (k, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v));
  for (const r of tiny.results()) {
    const values = [r.scaleError, r.maxScaleError, r.maxMatrixScaleError, r.maxOrthogonalityError, ...r.scale, ...r.initialScale, ...r.matrix];
    assert.ok(allFinite(values), `${r.strategy}: ${values}`);
  }
  for (const k of DriftSimulator.strategies()) {
    const s = tiny.series(k);
    assert.ok(allFinite(s.frames) && allFinite(s.scaleErrors) && allFinite(s.orthogonalityErrors), k);
  }
  assert.equal(dump(tiny), dump(unit), "a denormal axis has the direction of its components");
  for (const axis of [[1e-45, 1e-45, 1e-45], [3e38, 3e38, 3e38], [-1e-45, 0, 1e-45]]) {
    const s = new DriftSimulator({ axis });
    s.step(500);
    assert.ok(s.results().every((r) => allFinite([r.scaleError, r.maxOrthogonalityError, ...r.matrix])), `axis ${axis}`);
    s.free();
  }
  tiny.free();
  unit.free();
  stillWorks();
});

test("q.equals(q, NaN) throws, as does any epsilon that is not a finite number >= 0", () => {
  const q = Quat.fromAxisAngle(0, 1, 0, 1);
  const t = Trs.fromParts([1, 2, 3], q, [1, 1, 1]);
  for (const eq of [(e) => q.equals(q, e), (e) => t.equals(t, e)]) {
    throwsLike(() => eq(NaN), { code: "NON_FINITE", pattern: /\.equals: `epsilon` contains NaN or infinity$/ });
    throwsLike(() => eq(Infinity), { code: "NON_FINITE" });
    throwsLike(() => eq(-1e-6), { type: RangeError, pattern: /`epsilon` must be >= 0/ });
    throwsLike(() => eq("0.1"), { type: TypeError });
    throwsLike(() => eq(null), { type: TypeError });
    assert.equal(eq(0), true);
    assert.equal(eq(undefined), true, "undefined is the default");
  }
  assert.equal(q.equals(Quat.fromAxisAngle(0, 1, 0, 1.001), 1e-6), false);
  stillWorks();
});

// ---- resources: out of memory, use after free ----

test("new TransformPool(2**24) works or throws RangeError OUT_OF_MEMORY, and the module still works (fresh process)", () => {
  // In a child process: the pool is 1.7 GB, and the test then uses up wasm32's 4 GiB on purpose.
  const script = `
    import init, { DriftSimulator, Quat, TransformPool, mulQuats } from "nodrift";
    const { memory } = await init();
    const facts = {};
    const attempt = (n) => {
      try { const p = new TransformPool(n); return { ok: true, pool: p }; }
      catch (e) { return { ok: false, name: e.constructor.name, code: e.code, message: e.message, trap: e instanceof WebAssembly.RuntimeError }; }
    };
    const check = () => {
      const v = Quat.fromAxisAngle(0, 0, 1, Math.PI / 2).rotateVec3(1, 0, 0);
      const out = mulQuats(new Float32Array(4), [0, 0, 0, 1], [0, 0, 1, 0]);
      const small = new TransformPool(3);
      small.setTranslation(2, 7, 8, 9);
      small.compose();
      const m = Array.from(small.matrices.subarray(44, 48));
      small.free();
      const sim = new DriftSimulator();
      sim.step(10);
      const frames = sim.framesDone;
      sim.free();
      return Math.abs(v[1] - 1) < 1e-6 && out[2] === 1 && m.join() === "7,8,9,1" && frames === 10;
    };
    const first = attempt(2 ** 24);
    facts.first = { ...first, pool: undefined, length: first.ok ? first.pool.length : null };
    if (first.ok) {
      const p = first.pool;
      p.setTranslation(2 ** 24 - 1, 1, 2, 3);
      facts.lastTranslation = Array.from(p.get(2 ** 24 - 1).translation);
    }
    facts.worksAfterFirst = check();
    // Leave less than a pool's worth of address space, so the next pool cannot fit.
    const pages = memory.buffer.byteLength / 65536;
    try { memory.grow(65536 - pages - 64); } catch {}
    const second = attempt(2 ** 24);
    facts.second = { ...second, pool: undefined };
    facts.worksAfterSecond = check();
    if (first.ok) first.pool.free();
    const third = attempt(2 ** 24); // the freed pool's memory is reused
    facts.thirdAfterFree = third.ok;
    if (third.ok) third.pool.free();
    facts.worksAtEnd = check();
    console.log(JSON.stringify(facts));
  `;
  const res = spawnSync(process.execPath, ["--input-type=module", "-e", script], { encoding: "utf8", cwd: root, timeout: 120_000 });
  assert.equal(res.status, 0, res.stderr);
  const f = JSON.parse(res.stdout);
  const oom = (r) => r.ok === false && r.trap === false && r.name === "RangeError" && r.code === "OUT_OF_MEMORY" && /^new TransformPool: out of memory/.test(r.message);
  assert.ok(f.first.ok ? f.first.length === 2 ** 24 : oom(f.first), JSON.stringify(f.first));
  if (f.first.ok) assert.deepEqual(f.lastTranslation, [1, 2, 3]);
  assert.ok(oom(f.second), `no room left: ${JSON.stringify(f.second)}`);
  assert.equal(f.worksAfterFirst, true);
  assert.equal(f.worksAfterSecond, true);
  if (f.first.ok) assert.equal(f.thirdAfterFree, true, "a freed pool's memory is reused");
  assert.equal(f.worksAtEnd, true);
});

test("use after free() throws code FREED; free() twice is harmless; a freed handle never reaches a newer resource", () => {
  const a = new TransformPool(4);
  const s = new DriftSimulator();
  a.free();
  s.free();
  // New resources take the freed slots: the old objects must not reach them.
  const b = new TransformPool(4);
  const s2 = new DriftSimulator();
  s2.step(7);
  throwsLike(() => a.setTranslation(0, 9, 9, 9), { code: "FREED", pattern: /^TransformPool\.setTranslation: this TransformPool was already freed/ });
  throwsLike(() => a.compose(), { code: "FREED" });
  throwsLike(() => a.matrices, { code: "FREED" });
  throwsLike(() => s.step(1), { code: "FREED", pattern: /^DriftSimulator\.step: this DriftSimulator was already freed/ });
  throwsLike(() => s.framesDone, { code: "FREED" });
  throwsLike(() => s.result("trs"), { code: "FREED" });
  for (let i = 0; i < 3; i++) {
    a.free();
    s.free();
  }
  assert.deepEqual(b.get(0).toJSON(), IDENTITY, "the newer pool was not written through the freed one");
  assert.equal(s2.framesDone, 7, "the newer simulator was not stepped through the freed one");
  b.free();
  s2.free();
  stillWorks();
});

test("a view of a freed pool written to afterwards does not break the module (fresh process)", () => {
  const script = `
    import init, { Quat, TransformPool } from "nodrift";
    await init();
    const facts = {};
    try {
      const a = new TransformPool(1000);
      const keep = new TransformPool(1000); // so the freed columns are not merged into the top chunk
      const t = a.translations;
      a.free();
      // A stale view, as a render loop that kept it would write: free() detached it (the
      // engine refuses the write: a TypeError in the user's own code), never a heap write.
      facts.detached = t.length === 0;
      try {
        t.fill(1e30);
      } catch (e) {
        facts.staleWrite = e.constructor.name;
      }
      for (let i = 0; i < 3000; i++) t[i] = 1e30; // index writes to a detached view go nowhere
      const made = [];
      for (let k = 0; k < 20; k++) made.push(new TransformPool(10 + 37 * k));
      facts.allocated = made.length;
      facts.identity = made.every((p) => p.get(p.length - 1).toJSON().scale.join() === "1,1,1");
      keep.free();
    } catch (e) {
      facts.error = e.constructor.name + ": " + e.message;
    }
    try {
      facts.worksAfter = Quat.fromAxisAngle(0, 0, 1, 1).toArray()[3] > 0 && new TransformPool(5).length === 5;
    } catch (e) {
      facts.afterError = e.constructor.name + ": " + e.message;
    }
    console.log(JSON.stringify(facts));
  `;
  const res = spawnSync(process.execPath, ["--input-type=module", "-e", script], { encoding: "utf8", cwd: root });
  assert.equal(res.status, 0, res.stderr);
  const f = JSON.parse(res.stdout);
  assert.equal(f.detached, true, "free() detaches the views of the freed pool");
  assert.equal(f.error, undefined, `allocating after the stale write: ${f.error}`);
  assert.equal(f.afterError, undefined, `afterwards: ${f.afterError}`);
  assert.equal(f.allocated, 20);
  assert.equal(f.identity, true);
  assert.equal(f.worksAfter, true);
});
