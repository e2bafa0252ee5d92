// A typed example of the package API, checked by `tsc --noEmit -p tests/types` in `npm test`:
// it must compile against the published dist/nodrift.d.ts (resolved through package.json's
// `exports`), and the `@ts-expect-error` lines prove the types are not `any`.
import init, {
  DriftSimulator, Quat, TransformPool, Trs, composeTrs, decomposePolar, initSync, mulQuats, setRotationNaive,
  slerpQuats, type DriftResult, type EulerOrder, type InitOutput, type SwingTwist,
} from "nodrift";

const out: InitOutput = await init();
const memory: WebAssembly.Memory = out.memory;
initSync(new Uint8Array(0)); // idempotent: ignored after init

const order: EulerOrder = "YXZ";
const q: Quat = Quat.fromEuler(0.1, 0.2, 0.3, order);
const ext: Quat = Quat.fromEuler(0.1, 0.2, 0.3, "ZYX-ext");
const angles: Float32Array = q.toEuler("ZYX");
const v: Float32Array = q.rotateVec3(1, 0, 0);
const { swing, twist }: SwingTwist = q.swingTwist(0, 1, 0);
const { axis, angle } = q.toAxisAngle();
const len: number = q.mul(ext).slerp(swing, 0.5).nlerp(twist, 0.5).length();
const locked: boolean = q.isGimbalLocked("XYZ");
const m4: Float32Array = q.toMat4();
const back: Quat = Quat.fromMat4(m4);

const t = Trs.fromParts([1, 2, 3], q, [1, 1, 1]);
t.setRotation(back);
t.setScale(2, 2, 2);
const m: Float32Array = t.toMat4();
setRotationNaive(m, q);
const { trs, residual } = decomposePolar(m);
const scale: Float32Array = trs.scale;

const mats = new Float32Array(16);
composeTrs(mats, [0, 0, 0], q.toArray(), [1, 1, 1]);
mulQuats(new Float32Array(4), q.toArray(), q.toArray());
slerpQuats(new Float32Array(4), [0, 0, 0, 1], q.toArray(), 0.5);

const pool = new TransformPool(16);
pool.rotations.set(q.toArray(), 0);
pool.compose();
const view: Float32Array = pool.matrices;

const sim = new DriftSimulator({ scale: 1.7, anglePerFrame: 0.001, source: "fresh", mantissaBits: null });
sim.step(100);
const r: DriftResult = sim.result("naive");
const firstFrame: number | null = r.table[0].frame;

{
  using disposable = Quat.identity();
  disposable.toArray();
}
q.free();

// @ts-expect-error: not an Euler order
Quat.fromEuler(0, 0, 0, "XYW");
// @ts-expect-error: strategies are named
sim.result("best");
// @ts-expect-error: unknown option
new DriftSimulator({ scal: 1 });
// @ts-expect-error: a Quat, not an array
t.setRotation([0, 0, 0, 1]);

export { angles, axis, angle, firstFrame, len, locked, memory, residual, scale, v, view };
