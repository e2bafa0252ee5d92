
/** Where the `.wasm` can come from: a URL or string, a `Response`, bytes or a compiled module. */
export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

/** What the bytes for {@link initSync} can be. */
export type SyncInitInput = BufferSource | WebAssembly.Module;

/** The raw exports of the WebAssembly instance. Only `memory` is meant for users. */
export interface InitOutput {
  /** The module's linear memory. Views of it are detached when it grows (see `TransformPool`). */
  readonly memory: WebAssembly.Memory;
  readonly [name: string]: unknown;
}

/**
 * Loads and instantiates the WebAssembly module. Await it once before using any other export.
 *
 * Idempotent: every later call returns the same result at once (the argument is then
 * ignored), concurrent calls share one instantiation, and a failed call may be retried.
 *
 * @param source where the `.wasm` comes from. Default: `nodrift_bg.wasm` next to
 *   `nodrift.js` — read with `node:fs` in Node (no flags needed), fetched in browsers, and
 *   emitted as an asset by Vite and other bundlers. A `file:` URL or a path is read with
 *   `node:fs` in Node.
 * @throws if the module cannot be fetched, read or compiled (the promise rejects).
 */
export default function init(
  source?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>,
): Promise<InitOutput>;

/**
 * Instantiates the WebAssembly module synchronously. Idempotent like {@link init}.
 *
 * @param module the `.wasm` bytes or a compiled `WebAssembly.Module`; may be omitted in Node,
 *   which then reads `nodrift_bg.wasm` next to `nodrift.js`.
 * @throws TypeError for anything that is not bytes or a module; Error when `module` is
 *   omitted outside Node, or the bytes do not compile.
 */
export function initSync(module?: { module: SyncInitInput } | SyncInitInput): InitOutput;

/** Whether {@link init} or {@link initSync} has completed. */
export function isInitialized(): boolean;
