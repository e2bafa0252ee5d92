// A typed example that uses every export of the package, checked by `tsc --strict --noEmit
// -p tests/types` in `npm test`: it must compile against the published dist/nodrift.d.ts
// (resolved through package.json's `exports`), and the `@ts-expect-error` lines prove the types
// are not `any`. tests/js/types.test.mjs checks that every runtime export appears here.
import init, {
  DriftSimulator, F32Buffer, Quat, TransformPool, Trs, composeTrs, decompose, decomposePolar, eulerToQuats, hamiltonQuats,
  initSync, isInitialized, mulMat4s, mulQuats, normalizeQuats, orthogonalityError, orthonormalizeGramSchmidt,
  quantizeScale, quatsToEuler, rotateVec3s, scaleOf, setRotationAndScale, setRotationNaive, setRotationQuantized,
  slerpQuats, slerpQuatsEach, transformPoints, TransformTree,
  type AxisAngle, type DriftOptions, type DriftResult, type DriftSeries, type DriftSource, type DriftStrategy,
  type ErrorCode, type EulerOrder, type InitOutput, type NodriftError, type PolarDecomposition, type QuatLike,
  type SwingTwist, type TrsLike, type NodeTrs, type ReparentOptions,
} from "nodrift";

const out: InitOutput = await init();
const memory: WebAssembly.Memory = out.memory;
const same: InitOutput = initSync(); // idempotent: the same instance
const ready: boolean = isInitialized() && same === out;

// Quat: a plain value.
const order: EulerOrder = "YXZ";
const q: Quat = Quat.fromEuler(0.1, 0.2, 0.3, order);
const ext: Quat = Quat.fromEuler(0.1, 0.2, 0.3, "ZYX-ext");
const id = Quat.identity();
const fromArr = Quat.fromArray([0, 0, 0, 1]);
const aa1 = Quat.fromAxisAngle([0, 0, 1], Math.PI / 2);
const aa2 = Quat.fromAxisAngle(0, 0, 1, Math.PI / 2);
const m3 = Quat.fromMat3(q.toMat3());
const m4 = Quat.fromMat4(q.toMat4());
const arc = Quat.fromRotationArc([1, 0, 0], [0, 1, 0]);
const look = Quat.lookRotation([0, 0, 1], [0, 1, 0]);
const sq = Quat.squad(id, q, ext, arc, 0.5);
const tan = Quat.squadTangent(id, q, ext);
const angles: Float32Array = q.toEuler("ZYX");
q.toEuler("ZYX", angles); // allocation-free
const v1: Float32Array = q.rotateVec3(1, 0, 0);
const v2: Float32Array = q.rotateVec3([1, 0, 0], new Float32Array(3));
const { swing, twist }: SwingTwist = q.swingTwist(0, 1, 0);
const st2: SwingTwist = q.swingTwist([0, 1, 0]);
const { axis, angle }: AxisAngle = q.toAxisAngle();
const len: number = q.mul(ext).slerp(swing, 0.5).nlerp(twist, 0.5).slerpLong(st2.twist, 0.1).length();
const inPlace: Quat = q.clone().mul(ext, q.clone()); // writes into and returns `out`
const raw: Quat = q.hamilton(ext).conjugate().inverse().normalize().log().exp().pow(0.5);
const copy: QuatLike = { ...q }; // a copy is a valid argument
const d: number = q.dot(copy) + q.angleTo(copy) + q.gimbalLockDistance("XYZ");
const flags: boolean = q.equals(copy, 1e-6) && !q.isGimbalLocked(order);
const three = { x: 0, y: 0, z: 0, w: 1, extra: "a three.js Quaternion has more fields" };
const withThree: Quat = q.mul(three);
const arr: Float32Array = q.toArray();
const into: number[] = q.toArray([0, 0, 0, 0, 0], 1);
const json: [number, number, number, number] = q.toJSON();
const s: string = `${q.set(0, 0, 0, 1).copy(ext)}`;
// @ts-expect-error: toEuler takes an order string, not a number
q.toEuler(3);
// @ts-expect-error: there is no compose on Quat: `mul` is the drift-free product
q.compose(ext);

// Trs: translation, rotation and scale kept apart.
const pose: Trs = Trs.fromParts([1, 2, 3], q, [2, 2, 2]);
const made = new Trs([1, 2, 3], q, [2, 2, 2]);
pose.setRotation(ext).setTranslation(4, 5, 6).setScale([1, 1, 1]);
const scale: Float32Array = pose.scale;
const m: Float32Array = pose.toMat4();
const inv: Float32Array = pose.inverseMatrix();
const product: Trs | null = pose.tryMul(made);
const productOut: Trs = pose.mul(Trs.identity(), new Trs());
const invTrs: Trs | null = pose.tryInverse();
const inv2: Trs = Trs.fromParts([0, 0, 0], id, [2, 2, 2]).inverse();
const mm: Float32Array = pose.mulMatrix(made);
const p: Float32Array = pose.transformPoint(1, 2, 3);
const dir: Float32Array = pose.transformVector([1, 0, 0]);
const mid: Trs = pose.lerp(made, 0.5);
const back: Trs = Trs.fromMat4(m).clone().copy(decompose(m));
const like: TrsLike = { translation: [0, 0, 0], rotation: { x: 0, y: 0, z: 0, w: 1 }, scale: [1, 1, 1] };
const eq: boolean = pose.equals(like) && pose.toJSON().scale.length === 3 && pose.toString().length > 0;
const polar: PolarDecomposition = decomposePolar(m);
const residual: number = polar.residual;
try {
  pose.mul(made);
} catch (e) {
  const code: ErrorCode = (e as NodriftError).code; // "SHEAR" when the product has shear
}

// The seed's matrix strategies, in place.
const mat = new Float32Array(m);
setRotationNaive(mat, q);
setRotationAndScale(mat, q, [1, 2, 3]);
setRotationAndScale(mat, q, 1, 2, 3);
setRotationQuantized(mat, q, 1 / 1024);
orthonormalizeGramSchmidt(mat);
const sc: Float32Array = scaleOf(mat);
const oe: number = orthogonalityError(mat);
const qs: Float32Array = quantizeScale([1, 2, 3], 1 / 1024);

// Batch calls.
const n = 2;
const matrices = new Float32Array(16 * n);
const rotations = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1]);
composeTrs(matrices, new Float32Array(3 * n), rotations, [1, 1, 1, 2, 2, 2]);
const qs2 = new Float32Array(4 * n);
mulQuats(qs2, rotations, rotations);
hamiltonQuats(qs2, rotations, rotations);
slerpQuats(qs2, rotations, rotations, 0.5);
slerpQuatsEach(qs2, rotations, rotations, [0.1, 0.9]);
normalizeQuats(qs2, rotations);
mulMat4s(matrices, matrices, matrices);
const pts = new Float32Array(3 * n);
transformPoints(pts, m, pts);
rotateVec3s(pts, rotations, pts);
eulerToQuats(qs2, pts, "ZYX");
quatsToEuler(pts, qs2, "ZYX");
// @ts-expect-error: out must be a Float32Array or an F32Buffer
composeTrs([], [], [], []);
// Zero-copy: every array in wasm memory.
const qa = new F32Buffer(4 * n);
qa.array.set(rotations);
const qb: F32Buffer = mulQuats(new F32Buffer(4 * n), qa, qa);
const bufLen: number = qb.length + qb.array.length;
qa.free();
qb.free();

// Resources: free() or `using`.
const pool = new TransformPool(n);
pool.rotations.set(rotations);
pool.compose().normalizeRotations();
const first: Trs = pool.get(0);
pool.set(1, first).setTranslation(0, [1, 2, 3]).setRotation(0, q).setScale(1, 2, 2, 2);
const views: number = pool.translations.length + pool.scales.length + pool.matrices.length + pool.length;
pool.free();
{
  using scoped = new TransformPool(1);
  scoped.compose();
}

// TransformTree: a hierarchy, world matrices in one call.
const tree = new TransformTree(8);
const root: number = tree.add(-1, [1e7, 0, 0]);
const arm: number = tree.add(root, [0, 2, 0], q, [1, 1, 1]);
const tip = tree.add(arm);
tree.setLocal(tip, [0, 1, 0], Quat.identity(), [2, 2, 2]).setTranslation(tip, 0, 1, 0).setTranslation(tip, [0, 1, 0]);
tree.setRotation(arm, q).setScale(arm, 1, 1, 1).setScale(arm, [1, 2, 1]);
tree.localRotations.set([0, 0, 0, 1], 4 * tip);
tree.markChanged(tip, 1).markAllChanged().update();
const treeViews: number = tree.localTranslations.length + tree.localScales.length + tree.size + tree.capacity + tree.idLimit;
const wm: Float32Array = tree.worldMatrix(tip, new Float32Array(16));
const wp: Float64Array = tree.worldPosition(tip);
const wt: NodeTrs = tree.worldTrs(tip);
const wt2: NodeTrs | null = tree.tryWorldTrs(tip);
const instances: Float32Array = tree.writeWorldMatrices(new Float32Array(16 * tree.capacity), null, wp);
const some: F32Buffer = tree.writeWorldMatrices(new F32Buffer(32), [root, tip], [1e7, 0, 0]);
const kept: Float32Array = tree.worldMatricesView(wp);
const keptLen: number = kept.length + tree.worldMatricesView().length;
const ro: ReparentOptions = { keepWorld: true };
const treeResidual: number = tree.reparent(tip, root, ro) + tree.reparent(tip, -1);
const parentOfTip: number = tree.parentOf(tip);
const isNode: boolean = tree.has(tip);
const localOfTip: NodeTrs = tree.getLocal(tip);
const treeTrs: Trs = Trs.fromParts(localOfTip.translation, localOfTip.rotation, localOfTip.scale);
const removed: number = tree.remove(arm);
// @ts-expect-error: reparent takes an options object, not a boolean
tree.reparent(tip, root, true);
some.free();
tree.free();

const options: DriftOptions = { scale: 1.7, source: "fresh_f64", mantissaBits: null };
const sim = new DriftSimulator(options);
sim.step(100);
const strategy: DriftStrategy = DriftSimulator.strategies()[0];
const source: DriftSource = DriftSimulator.sources()[0];
const r: DriftResult = sim.result(strategy);
const all: DriftResult[] = sim.results();
const series: DriftSeries = sim.series("naive");
const frames: number = sim.framesDone + series.frames.length + r.scaleError + all.length;
sim.free();
// @ts-expect-error: unknown strategy names are rejected by the types
sim.result("fancy");

export {
  memory, ready, angles, v1, v2, axis, angle, len, inPlace, raw, d, flags, withThree, arr, into, json, s, scale, inv,
  product, productOut, invTrs, inv2, mm, p, dir, mid, back, eq, residual, sc, oe, qs, views, frames, source,
  fromArr, aa1, aa2, m3, m4, arc, look, sq, tan, bufLen,
  treeViews, wm, wt, wt2, instances, keptLen, treeResidual, parentOfTip, isNode, treeTrs, removed,
};
