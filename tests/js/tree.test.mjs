// TransformTree: differential against three.js 0.187 `Object3D.updateMatrixWorld` on random
// hierarchies, large worlds with an anchor, dirty tracking, reparent and remove, the three.js
// interop recipe (as the README shows it), and hostile use: wrong `this`, copies, bad ids,
// lengths and values, getters that free the tree, views detached after free().
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { fileURLToPath } from "node:url";
import * as THREE from "three";
import init, { F32Buffer, Quat, TransformPool, TransformTree, Trs, mulQuats } from "nodrift";
import { maxDiff, randomQuat, rng } from "./helpers.mjs";

const { memory } = await init();

/**
 * A random hierarchy of `n` Object3Ds (each parent an earlier node), non-uniform and negative
 * scales included. Rotations are f32 quaternions (what the tree stores, in `userData.q`);
 * three.js gets them normalized in f64, as the tree normalizes them: three.js uses a
 * quaternion as given, and an f32-rounded unit quaternion is off unit length by up to about
 * 1e-7, which would scale three.js's matrices by that at every level (its error, not ours).
 */
function randomScene(r, n) {
  const scene = new THREE.Object3D();
  const nodes = [];
  for (let i = 0; i < n; i++) {
    const o = new THREE.Object3D();
    o.position.set((r() - 0.5) * 10, (r() - 0.5) * 10, (r() - 0.5) * 10);
    o.userData.q = randomQuat(r);
    o.quaternion.fromArray(o.userData.q).normalize();
    const s = () => Math.fround((0.3 + 1.7 * r()) * (r() < 0.1 ? -1 : 1));
    o.scale.set(s(), s(), s());
    const parent = i === 0 || r() < 0.05 ? scene : nodes[Math.floor(r() * i)];
    parent.add(o);
    nodes.push(o);
  }
  return { scene, nodes };
}

/** The interop recipe: mirror an Object3D hierarchy (children after parents) into a tree. */
function mirror(nodes, tree) {
  const ids = new Map();
  for (const o of nodes) {
    const parent = ids.has(o.parent) ? ids.get(o.parent) : -1;
    const q = o.userData.q ? new Quat(...o.userData.q) : o.quaternion;
    ids.set(o, tree.add(parent, o.position.toArray(), q, o.scale.toArray()));
  }
  return ids;
}

/** Largest |a - b| over the largest |b| of each matrix (relative, as the 1e-6). */
function relDiff(a, b) {
  let worst = 0;
  for (let m = 0; m < b.length; m += 16) {
    let scale = 1;
    for (let k = 0; k < 16; k++) scale = Math.max(scale, Math.abs(b[m + k]));
    for (let k = 0; k < 16; k++) worst = Math.max(worst, Math.abs(a[m + k] - b[m + k]) / scale);
  }
  return worst;
}

test("world matrices equal three.js updateMatrixWorld within 1e-6 relative on random hierarchies", () => {
  for (const seed of [1, 2, 3]) {
    const r = rng(seed);
    const { scene, nodes } = randomScene(r, 1500);
    const tree = new TransformTree(nodes.length);
    const ids = mirror(nodes, tree);
    scene.updateMatrixWorld(true);
    const ours = tree.update().writeWorldMatrices(new Float32Array(16 * nodes.length));
    const theirs = new Float64Array(16 * nodes.length);
    nodes.forEach((o, i) => {
      assert.equal(ids.get(o), i);
      theirs.set(o.matrixWorld.elements, 16 * i);
    });
    const d = relDiff(ours, theirs);
    assert.ok(d <= 1e-6, `seed ${seed}: ${d}`);
    // The same after changing 10 % of the rotations through the view, on both sides.
    const view = tree.localRotations;
    for (let i = 0; i < nodes.length; i += 10) {
      const q = randomQuat(r);
      nodes[i].quaternion.fromArray(q).normalize();
      view.set(q, 4 * i);
      tree.markChanged(i);
    }
    scene.updateMatrixWorld(true);
    tree.writeWorldMatrices(ours);
    nodes.forEach((o, i) => theirs.set(o.matrixWorld.elements, 16 * i));
    assert.ok(relDiff(ours, theirs) <= 1e-6, `seed ${seed} after changes`);
    // worldMatrix agrees with the bulk write, bit for bit.
    assert.deepEqual(tree.worldMatrix(7), ours.subarray(16 * 7, 16 * 8));
    tree.free();
  }
});

test("the three.js interop recipe: matrixWorld.elements with matrixAutoUpdate = false, and an InstancedMesh", () => {
  const r = rng(7);
  const { scene, nodes } = randomScene(r, 200);
  scene.updateMatrixWorld(true);
  const expected = nodes.map((o) => o.matrixWorld.clone());
  // Mirror once; from then on the tree computes the world matrices and three.js only reads them.
  const tree = new TransformTree(nodes.length);
  const ids = mirror(nodes, tree);
  const matrices = new Float32Array(16 * nodes.length);
  for (const o of nodes) {
    o.matrixAutoUpdate = false;
    o.matrixWorldAutoUpdate = false;
    o.matrixWorld.identity();
  }
  tree.update().writeWorldMatrices(matrices);
  for (const o of nodes) o.matrixWorld.fromArray(matrices, 16 * ids.get(o));
  nodes.forEach((o, i) => assert.ok(relDiff(o.matrixWorld.elements, expected[i].elements) <= 1e-6, `node ${i}`));
  scene.updateMatrixWorld(); // three.js leaves them alone now
  nodes.forEach((o, i) => assert.ok(relDiff(o.matrixWorld.elements, expected[i].elements) <= 1e-6, `node ${i} kept`));

  // Straight into an InstancedMesh: instance i is node i, no copy through Matrix4s.
  const mesh = new THREE.InstancedMesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial(), nodes.length);
  tree.writeWorldMatrices(mesh.instanceMatrix.array);
  mesh.instanceMatrix.needsUpdate = true;
  const m = new THREE.Matrix4();
  for (let i = 0; i < nodes.length; i++) {
    mesh.getMatrixAt(i, m);
    assert.ok(relDiff(m.elements, expected[i].elements) <= 1e-6, `instance ${i}`);
  }
  // A subset, relative to a camera, into the first instances.
  const camera = [3, -2, 1];
  tree.writeWorldMatrices(mesh.instanceMatrix.array.subarray(0, 32), [5, 9], camera);
  mesh.getMatrixAt(1, m);
  const e = expected[9].clone().premultiply(new THREE.Matrix4().makeTranslation(-3, 2, -1));
  assert.ok(relDiff(m.elements, e.elements) <= 1e-6);
  tree.free();
});

test("large worlds: 10^7 m from the origin, an anchor keeps 1e-4 m where f32 world matrices are off by about 1 m", () => {
  const r = rng(11);
  const base = [1e7 + 0.123456, -3e6 + 0.654321, 2.5e6 + 0.5];
  const tree = new TransformTree(8);
  const three = [];
  let parent = -1;
  for (let i = 0; i < 8; i++) {
    const t = i === 0 ? base : [(r() - 0.5) * 8, (r() - 0.5) * 8, (r() - 0.5) * 8];
    const q = randomQuat(r);
    parent = tree.add(parent, t, { x: q[0], y: q[1], z: q[2], w: q[3] });
    const o = new THREE.Object3D();
    o.position.fromArray(t);
    o.quaternion.fromArray(q).normalize(); // the rotation the tree uses, exactly (see randomScene)
    (three.length ? three[three.length - 1] : new THREE.Object3D()).add(o);
    three.push(o);
  }
  three[0].parent.updateMatrixWorld(true); // three.js in f64: the truth here
  const camera = [base[0] + 20, base[1] - 10, base[2] + 20];
  const anchored = tree.writeWorldMatrices(new Float32Array(16 * 8), null, camera);
  const plain = tree.writeWorldMatrices(new Float32Array(16 * 8));
  let worstAnchored = 0;
  let worstPlain = 0;
  for (let i = 0; i < 8; i++) {
    for (let k = 0; k < 3; k++) {
      const truth = three[i].matrixWorld.elements[12 + k] - camera[k];
      worstAnchored = Math.max(worstAnchored, Math.abs(anchored[16 * i + 12 + k] - truth));
      worstPlain = Math.max(worstPlain, Math.abs(plain[16 * i + 12 + k] - Math.fround(camera[k]) - truth));
    }
  }
  assert.ok(worstAnchored <= 1e-4, `anchored ${worstAnchored} m`);
  assert.ok(worstPlain >= 0.05, `plain f32 ${worstPlain} m shows the problem`);
  // worldPosition is the f64 truth.
  const p = tree.worldPosition(7);
  assert.ok(maxDiff(p, three[7].matrixWorld.elements.slice(12, 15)) < 1e-8);
  tree.free();
});

test("no drift: the same locals give bit-identical matrices; set-rotation leaves scales exact", () => {
  const r = rng(3);
  const { nodes } = randomScene(r, 1000);
  const tree = new TransformTree(1000);
  mirror(nodes, tree);
  const first = tree.writeWorldMatrices(new Float32Array(16000));
  const rotations = tree.localRotations.slice();
  const scales = tree.localScales.slice();
  for (let frame = 0; frame < 200; frame++) {
    if (frame % 2) {
      tree.localRotations.set(rotations);
      tree.markAllChanged();
    } else {
      for (let id = 0; id < 1000; id += 7) tree.setRotation(id, new Quat(...rotations.subarray(4 * id, 4 * id + 4)));
    }
    tree.update();
  }
  const last = tree.writeWorldMatrices(new Float32Array(16000));
  assert.deepEqual(new Uint32Array(last.buffer), new Uint32Array(first.buffer));
  assert.deepEqual(tree.localScales, scales);
  for (let frame = 0; frame < 10000; frame++) tree.setRotation(frame % 1000, Quat.fromAxisAngle(1, 2, 3, frame * 0.01));
  assert.deepEqual(tree.localScales, scales, "scales bit for bit");
  tree.free();
});

test("update recomputes only what changed and its descendants; an unchanged update is immediate", () => {
  const tree = new TransformTree(4);
  const a = tree.add(-1, [1, 0, 0]);
  const b = tree.add(a, [0, 1, 0]);
  const c = tree.add(-1, [0, 0, 1]);
  tree.update();
  // Write a view without marking: nothing recomputes (that is the contract of the views).
  tree.localTranslations[3 * c] = 5;
  assert.equal(tree.worldMatrix(c)[12], 0);
  tree.markChanged(c);
  assert.equal(tree.worldMatrix(c)[12], 5);
  tree.setTranslation(a, 2, 0, 0);
  assert.deepEqual(Array.from(tree.worldMatrix(b).subarray(12, 15)), [2, 1, 0], "the child follows its parent");
  const t0 = performance.now();
  for (let i = 0; i < 10000; i++) tree.update();
  assert.ok(performance.now() - t0 < 200);
  tree.free();
});

test("getLocal, worldTrs and tryWorldTrs; shear is reported, never a wrong TRS", () => {
  const tree = new TransformTree(4);
  const stretched = tree.add(-1, [0, 0, 0], Quat.identity(), [3, 1, 1]);
  const child = tree.add(stretched, [1, 0, 0], Quat.fromAxisAngle(0, 0, 1, 0.5), [1, 1, 1]);
  const local = tree.getLocal(child);
  assert.ok(local.translation instanceof Float64Array && local.scale instanceof Float32Array && local.rotation instanceof Quat);
  assert.deepEqual(Array.from(local.translation), [1, 0, 0]);
  assert.throws(() => tree.worldTrs(child), (e) => e.code === "SHEAR" && /^TransformTree\.worldTrs: matrix has shear/.test(e.message));
  assert.equal(tree.tryWorldTrs(child), null);
  const w = tree.worldTrs(stretched);
  assert.deepEqual(Array.from(w.scale), [3, 1, 1]);
  // A NodeTrs is a TrsLike.
  assert.ok(Trs.fromParts(local.translation, local.rotation, local.scale).toMat4().length === 16);
  tree.free();
});

test("reparent keeps the world with keepWorld and reports the residual; remove takes the subtree and ids are reused", () => {
  const tree = new TransformTree(6);
  const a = tree.add(-1, [5, 1, -2], Quat.fromAxisAngle(0, 1, 0, 0.7), [2, 2, 2]);
  const s = tree.add(-1, [-3, 0, 1], Quat.identity(), [3, 1, 1]);
  const c = tree.add(a, [1, 2, 3], Quat.fromAxisAngle(1, 0, 0, 0.4), [1, 0.5, 2]);
  const g = tree.add(c, [1, 0, 0]);
  const before = tree.worldMatrix(g);
  const root2 = tree.add(-1, [0, 9, 0], Quat.fromAxisAngle(0, 0, 1, 1.1), [0.5, 0.5, 0.5]);
  assert.ok(tree.reparent(c, root2, { keepWorld: true }) < 1e-6);
  assert.equal(tree.parentOf(c), root2);
  assert.ok(maxDiff(tree.worldMatrix(g), before) < 1e-5);
  assert.ok(tree.reparent(c, s, { keepWorld: true }) > 0.1, "shear it could not keep");
  assert.equal(tree.reparent(c, -1), 0);
  assert.equal(tree.parentOf(c), -1);
  assert.throws(() => tree.reparent(c, g), (e) => e.code === "OUT_OF_RANGE" && /`parent` is out of range: expected a node outside the subtree/.test(e.message));
  assert.equal(tree.remove(c), 2);
  assert.equal(tree.size, 3);
  assert.equal(tree.has(g), false);
  assert.deepEqual(Array.from(tree.localTranslations.subarray(3 * g, 3 * g + 3)), [0, 0, 0], "a free id holds the identity");
  assert.equal(tree.add(-1), g, "the last removed id comes back first");
  assert.equal(tree.idLimit, 5);
  const all = tree.writeWorldMatrices(new Float32Array(16 * 6));
  assert.ok(all.subarray(16 * c, 16 * c + 16).every((v) => v === 0), "zeros for an id that is not a node");
  tree.free();
});

test("worldMatricesView: the kept matrices without a copy, current after update(), rewritten for a new anchor", () => {
  const tree = new TransformTree(4);
  const a = tree.add(-1, [1e7, 2, 3]);
  const b = tree.add(a, [1, 0, 0], Quat.fromAxisAngle(0, 0, 1, Math.PI / 2));
  const v = tree.worldMatricesView([1e7, 0, 0]);
  assert.equal(v.length, 64);
  assert.equal(v.buffer, memory.buffer, "a view of wasm memory");
  assert.deepEqual(Array.from(v.subarray(12, 16)), [0, 2, 3, 1]);
  tree.setTranslation(b, 0, 5, 0).update();
  assert.deepEqual(Array.from(v.subarray(28, 32)), [0, 7, 3, 1], "update() rewrote the changed matrix in place");
  assert.deepEqual(v.subarray(16, 32), tree.writeWorldMatrices(new Float32Array(16), [b], [1e7, 0, 0]));
  const w = tree.worldMatricesView();
  assert.equal(w[12], 1e7, "a new anchor rewrites all");
  assert.ok(v.subarray(32).every((x) => x === 0), "zeros for ids that are not nodes");
  throwsLike(() => tree.worldMatricesView([0, NaN, 0]), Error, "NON_FINITE", /^TransformTree\.worldMatricesView: `anchor\[1\]` contains NaN/);
  tree.free();
  assert.equal(w.length, 0, "detached by free()");
});

test("writeWorldMatrices into an F32Buffer, with ids in chunks larger than the capacity, and anchors", () => {
  const tree = new TransformTree(3);
  const a = tree.add(-1, [1, 2, 3]);
  const b = tree.add(a, [1, 0, 0], Quat.fromAxisAngle(0, 0, 1, Math.PI / 2));
  const ids = [b, a, b, b, a, a, b];
  const plain = tree.writeWorldMatrices(new Float32Array(16 * ids.length), ids, [1, 1, 1]);
  const buf = new F32Buffer(16 * ids.length);
  tree.writeWorldMatrices(buf, new Uint32Array(ids), [1, 1, 1]);
  assert.deepEqual(buf.array, plain);
  assert.deepEqual(Array.from(plain.subarray(12, 15)), [1, 1, 2]);
  const all = new F32Buffer(48);
  tree.writeWorldMatrices(all);
  assert.deepEqual(all.array.subarray(0, 32), tree.writeWorldMatrices(new Float32Array(32)));
  // A bad id in a later chunk: nothing is written.
  const out = new Float32Array(16 * 5).fill(7);
  assert.throws(() => tree.writeWorldMatrices(out, [a, b, a, b, 2]), (e) => e.code === "UNKNOWN_NODE" && /`ids` 2 is not a node/.test(e.message));
  assert.ok(out.every((v) => v === 7));
  buf.free();
  all.free();
  tree.free();
  // More ids than one chunk (4096) on a large tree: the same as one id at a time.
  const big = new TransformTree(5000);
  for (let i = 0; i < 5000; i++) big.add(i === 0 ? -1 : Math.floor((i - 1) / 2), [i % 7, 1, 0], Quat.fromAxisAngle(0, 1, 0, i * 0.01));
  const many = Uint32Array.from({ length: 9000 }, (_, k) => (k * 7919) % 5000);
  const got = big.writeWorldMatrices(new Float32Array(16 * many.length), many);
  for (const k of [0, 4095, 4096, 8999]) assert.deepEqual(got.subarray(16 * k, 16 * k + 16), big.worldMatrix(many[k]));
  many[8000] = 5000;
  const keep = new Float32Array(16 * many.length).fill(3);
  throwsLike(() => big.writeWorldMatrices(keep, many), Error, "UNKNOWN_NODE", /`ids` 5000 is not a node/);
  assert.ok(keep.every((v) => v === 3), "nothing written when an id in a later chunk is bad");
  big.free();
});

/** Asserts that `fn` throws `type` (never a wasm trap) with `code`, matching `pattern`. */
function throwsLike(fn, type, code, pattern) {
  let thrown;
  try {
    fn();
  } catch (e) {
    thrown = e;
  }
  assert.ok(thrown !== undefined, `did not throw: ${fn}`);
  assert.ok(!(thrown instanceof WebAssembly.RuntimeError), `wasm trap: ${thrown.message}`);
  assert.ok(thrown instanceof type, `${thrown.constructor.name}: ${thrown.message}`);
  if (code !== undefined) assert.equal(thrown.code, code, thrown.message);
  if (pattern) assert.match(thrown.message, pattern);
}

test("misuse: bad ids, lengths, values and options throw Errors naming the argument, with codes", () => {
  const tree = new TransformTree(2);
  const a = tree.add(-1);
  const cases = [
    [() => new TransformTree(-1), RangeError, "OUT_OF_RANGE", /^new TransformTree: `capacity` must be an integer from 0 to 4194304, got -1$/],
    [() => new TransformTree("4"), TypeError, undefined, /^new TransformTree: `capacity` must be an integer, got the string "4"$/],
    [() => tree.add(5), Error, "UNKNOWN_NODE", /^TransformTree\.add: `parent` 5 is not a node of this tree \(never added, or removed\)$/],
    [() => tree.add(-2), Error, "UNKNOWN_NODE", /`parent` -2 is not a node/],
    [() => tree.add(0.5), Error, "UNKNOWN_NODE", /`parent` 0\.5 is not a node/],
    [() => tree.add("0"), TypeError, undefined, /^TransformTree\.add: `parent` must be a node id or -1 \(no parent\), got the string "0"$/],
    [() => tree.add(-1, [0, NaN, 0]), Error, "NON_FINITE", /^TransformTree\.add: `translation\[1\]` contains NaN or infinity$/],
    [() => tree.add(-1, [0, 0]), Error, "WRONG_LENGTH", /`translation` has length 2, expected 3/],
    [() => tree.add(-1, [0, 0, 1e300]), Error, "OUT_OF_RANGE", /`translation` is out of range/],
    [() => tree.add(-1, [0, 0, 0], { x: 0, y: 0, z: 0, w: 0 }), Error, "ZERO_LENGTH", /^TransformTree\.add: `rotation` has zero length/],
    [() => tree.add(-1, [0, 0, 0], [0, 0, 0, 1]), TypeError, undefined, /`rotation` must be a Quat/],
    [() => tree.add(-1, [0, 0, 0], undefined, [1, 1, Infinity]), Error, "NON_FINITE", /`scale\[2\]`/],
    [() => tree.setRotation(1, Quat.identity()), Error, "UNKNOWN_NODE", /^TransformTree\.setRotation: `id` 1 is not a node/],
    [() => tree.setRotation(a, { x: 0, y: 0, z: 0, w: NaN }), Error, "NON_FINITE", /`rotation\.w`/],
    [() => tree.setScale(a, 1, 1, 1n), TypeError, undefined, /`scale\[2\]` must be a number/],
    [() => tree.setTranslation(a, [1, 2]), Error, "WRONG_LENGTH", /`translation` has length 2, expected 3/],
    [() => tree.setLocal(a, [0, 0, 0], Quat.identity()), TypeError, undefined, /`scale` must be an array of 3 numbers/],
    [() => tree.getLocal(2 ** 32), Error, "UNKNOWN_NODE", /`id` 4294967296 is not a node/],
    [() => tree.worldMatrix(a, new Float32Array(15)), Error, "WRONG_LENGTH", /`out` has length 15, expected 16/],
    [() => tree.writeWorldMatrices(new Float32Array(15)), Error, "WRONG_LENGTH", /^TransformTree\.writeWorldMatrices: `out` has length 15, expected 16$/],
    [() => tree.writeWorldMatrices(new Float32Array(48)), Error, "WRONG_LENGTH", /`out` has length 48, expected 32/],
    [() => tree.writeWorldMatrices(new Float32Array(0)), Error, "WRONG_LENGTH", /`out` has length 0, expected 16/],
    [() => tree.writeWorldMatrices(new Float64Array(32)), TypeError, undefined, /`out` must be a Float32Array or an F32Buffer, got a Float64Array/],
    [() => tree.writeWorldMatrices([]), TypeError, undefined, /`out` must be a Float32Array or an F32Buffer/],
    [() => tree.writeWorldMatrices(new Float32Array(16), [a, a]), Error, "WRONG_LENGTH", /`out` has length 16, expected 32/],
    [() => tree.writeWorldMatrices(new Float32Array(16), [-1]), Error, "UNKNOWN_NODE", /`ids\[0\]` -1 is not a node/],
    [() => tree.writeWorldMatrices(new Float32Array(16), ["0"]), TypeError, undefined, /`ids\[0\]` must be a node id/],
    [() => tree.writeWorldMatrices(new Float32Array(16), [a], [0, 0, NaN]), Error, "NON_FINITE", /`anchor\[2\]`/],
    [() => tree.writeWorldMatrices(new Float32Array(16), 7), TypeError, undefined, /`ids` must be an array of node ids/],
    [() => tree.markChanged(1, 2), Error, "OUT_OF_RANGE", /^TransformTree\.markChanged: `count` is out of range: expected first \+ count at most the tree's capacity$/],
    [() => tree.markChanged(-1), RangeError, "OUT_OF_RANGE", /`first` must be an integer/],
    [() => tree.markChanged(2 ** 32 - 1, 2 ** 32 - 1), Error, "OUT_OF_RANGE", /`count` is out of range/],
    [() => tree.reparent(a, -1, { keepworld: true }), Error, undefined, /unknown option `keepworld` \(known: keepWorld\)/],
    [() => tree.reparent(a, -1, { keepWorld: 1 }), TypeError, undefined, /`options\.keepWorld` must be a boolean, got 1/],
    [() => tree.reparent(a, a), Error, "OUT_OF_RANGE", /`parent` is out of range/],
    [() => tree.has("0"), TypeError, undefined, /`id` must be a node id/],
  ];
  for (const [fn, type, code, pattern] of cases) throwsLike(fn, type, code, pattern);
  assert.equal(tree.has(-1), false);
  assert.equal(tree.has(0.5), false);
  // A value written through a view is checked by markChanged, which names the node and marks nothing.
  tree.localRotations.fill(0, 0, 4);
  throwsLike(() => tree.markChanged(0, 2), Error, "ZERO_LENGTH", /^TransformTree\.markChanged: `localRotations` has zero length, no direction \(node 0\)$/);
  throwsLike(() => tree.markAllChanged(), Error, "ZERO_LENGTH", /\(node 0\)/);
  tree.localRotations[3] = 1;
  tree.markAllChanged();
  tree.add(a);
  throwsLike(() => tree.add(-1), Error, "TREE_FULL", /^TransformTree\.add: the tree is full: it has room for 2 nodes; make a larger one$/);
  tree.free();
});

test("misuse: wrong `this`, copies and use after free; free detaches the views", () => {
  const tree = new TransformTree(4);
  tree.add(-1, [1, 2, 3]);
  const fakes = [Object.assign(Object.create(TransformTree.prototype), tree), Object.create(TransformTree.prototype), new Proxy(tree, {}), { ...tree }, new TransformPool(1)];
  const args = { add: [-1], remove: [0], has: [0], parentOf: [0], setLocal: [0, [0, 0, 0], Quat.identity(), [1, 1, 1]], setTranslation: [0, 1, 2, 3],
    setRotation: [0, Quat.identity()], setScale: [0, 1, 1, 1], getLocal: [0], markChanged: [0], worldMatrix: [0], worldPosition: [0], worldTrs: [0],
    tryWorldTrs: [0], writeWorldMatrices: [new Float32Array(64)], worldMatricesView: [], reparent: [0, -1] };
  const keys = [...Object.getOwnPropertyNames(TransformTree.prototype), ...Object.getOwnPropertySymbols(TransformTree.prototype)].filter((k) => k !== "constructor");
  assert.ok(keys.length >= 25, `${keys.length}`);
  for (const fake of fakes) {
    for (const key of keys) {
      const d = Object.getOwnPropertyDescriptor(TransformTree.prototype, key);
      const call = d.get ? () => d.get.call(fake) : () => d.value.apply(fake, args[key] ?? []);
      throwsLike(call, TypeError, undefined, /`this` must be a TransformTree/);
    }
  }
  fakes[4].free();
  assert.equal(tree.size, 1, "the copies did not free the original");
  const view = tree.localTranslations;
  assert.equal(view[0], 1);
  tree.free();
  assert.equal(view.length, 0, "free() detached the view");
  tree.free(); // harmless twice
  for (const key of keys) {
    if (key === "free" || key === Symbol.dispose) continue;
    const d = Object.getOwnPropertyDescriptor(TransformTree.prototype, key);
    const call = d.get ? () => d.get.call(tree) : () => d.value.apply(tree, args[key] ?? []);
    throwsLike(call, Error, "FREED", /this TransformTree was already freed/);
  }
});

test("misuse: arguments that free the tree or grow memory while they are read", () => {
  const tree = new TransformTree(4);
  const a = tree.add(-1);
  // A getter that frees the tree: the call throws FREED, nothing is written to freed memory.
  const sneaky = { get x() { tree.free(); return 0; }, y: 0, z: 0, w: 1 };
  throwsLike(() => tree.setRotation(a, sneaky), Error, "FREED");
  const tree2 = new TransformTree(4);
  const b = tree2.add(-1, [1, 2, 3]);
  // ids whose element getter grows memory: the out view and the tree's views are re-made.
  const pools = [];
  const ids = { length: 1, get 0() { pools.push(new TransformPool(100_000)); return b; } };
  const before = memory.buffer;
  const out = new Float32Array(16);
  tree2.writeWorldMatrices(out, ids);
  assert.notEqual(memory.buffer, before, "memory grew while the ids were read");
  assert.deepEqual(Array.from(out.subarray(12, 16)), [1, 2, 3, 1]);
  assert.equal(tree2.localTranslations[0], 1, "a fresh view after growth");
  for (const p of pools) p.free();
  // An anchor whose getter frees the tree.
  const anchor = { length: 3, get 0() { tree2.free(); return 0; }, 1: 0, 2: 0 };
  throwsLike(() => tree2.writeWorldMatrices(new Float32Array(16), [b], anchor), Error, "FREED");
  const out2 = new Float32Array(4);
  mulQuats(out2, [0, 0, 0, 1], [0, 0, 0, 1]);
  assert.deepEqual(Array.from(out2), [0, 0, 0, 1], "the module still works");
});

test("memory: a freed tree gives its memory back for the next one", () => {
  const t = new TransformTree(100_000);
  t.free();
  const size = memory.buffer.byteLength;
  for (let i = 0; i < 5; i++) new TransformTree(100_000).free();
  assert.equal(memory.buffer.byteLength, size, "no growth from trees that were freed");
});

test("the README's TransformTree recipe runs as written, and its matrices are three.js's", () => {
  const readme = readFileSync(new URL("../../README.md", import.meta.url), "utf8");
  const block = [...readme.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]).find((b) => b.includes("new TransformTree("));
  assert.ok(block, "the README has the TransformTree example");
  const dist = fileURLToPath(new URL("../../dist/nodrift.js", import.meta.url));
  // What the example leaves to the reader: a scene, an arm, changed rotations, a mesh, a camera.
  const given = `
    const scene = new THREE.Scene();
    const nodes = [];
    let seed = 5;
    const rand = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    const unit = () => new THREE.Quaternion(rand(), rand(), rand(), rand()).normalize();
    for (let i = 0; i < 60; i++) {
      const o = new THREE.Object3D();
      o.position.set(rand() * 3, rand() * 3, rand() * 3);
      o.quaternion.copy(unit());
      o.scale.setScalar(1 + 0.5 * rand());
      (i === 0 ? scene : nodes[Math.floor(Math.abs(rand()) * i)]).add(o);
      nodes.push(o);
    }
    const arm = nodes[4];
    const armQuaternion = unit();
    const firstId = 10, count = 5;
    const someRotations = new Float32Array(4 * count);
    for (let k = 0; k < count; k++) someRotations.set(unit().toArray(), 4 * k);
    const mesh = new THREE.InstancedMesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial(), 10_000);
    const camera = { position: new THREE.Vector3(1, -2, 3) };
  `;
  // Then three.js itself, on a copy of the hierarchy with the same changes, is the reference.
  const checks = `
    const fail = (what) => { console.error(what); process.exit(1); };
    const truth = new Map();
    const reference = (o) => {
      if (truth.has(o)) return truth.get(o);
      const id = idOf.get(o);
      const l = tree.getLocal(id);
      const m = new THREE.Matrix4().compose(new THREE.Vector3(...l.translation), new THREE.Quaternion(l.rotation.x, l.rotation.y, l.rotation.z, l.rotation.w).normalize(), new THREE.Vector3(...l.scale));
      const w = o.parent === scene ? m : reference(o.parent).clone().multiply(m);
      truth.set(o, w);
      return w;
    };
    const rel = (a, b) => { let s = 1, d = 0; for (const v of b) s = Math.max(s, Math.abs(v)); for (let k = 0; k < 16; k++) d = Math.max(d, Math.abs(a[k] - b[k]) / s); return d; };
    if (Math.abs(tree.getLocal(idOf.get(arm)).rotation.x - Math.fround(armQuaternion.x)) > 0) fail("setRotation");
    for (const [o, id] of idOf) {
      const e = reference(o).elements;
      if (rel(o.matrixWorld.elements, e) > 1e-6) fail("matrixWorld of node " + id);
      const inst = mesh.instanceMatrix.array.subarray(16 * id, 16 * id + 16);
      const shifted = Array.from(e);
      shifted[12] -= 1; shifted[13] += 2; shifted[14] -= 3;
      if (rel(inst, shifted) > 1e-6) fail("instance " + id);
    }
    scene.updateMatrixWorld();
    for (const [o] of idOf) if (rel(o.matrixWorld.elements, reference(o).elements) > 1e-6) fail("three.js overwrote matrixWorld");
    if (mesh.instanceMatrix.array[16 * 100] !== 0) fail("an id that is not a node has a zero matrix");
    console.log("ok");
  `;
  const script = block
    .replace(/from "nodrift";/, `from ${JSON.stringify(dist)};`)
    .replace(/(await init\(\);[^\n]*\n)/, `$1${given}\n`) + checks;
  const res = spawnSync(process.execPath, ["--input-type=module", "-e", script], { encoding: "utf8" });
  assert.equal(res.status, 0, `${res.stderr}\n${res.stdout}`);
  assert.match(res.stdout, /ok/);
});
