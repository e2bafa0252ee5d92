// The entry point of the npm package `nodrift` (copied to dist/nodrift.js by
// scripts/build-package.mjs). It re-exports the wasm-bindgen glue (dist/nodrift_bg.js) and
// replaces its `init` / `initSync` with versions that:
//   - are idempotent: every call after the first returns the same exports, concurrent calls
//     share one instantiation, and a failed call can be retried;
//   - accept a URL or string, a Response (or a promise of one), bytes (ArrayBuffer, typed
//     array), a WebAssembly.Module, or `{ module_or_path }` / `{ module }` objects;
//   - work in plain Node >= 20 with no flags: `fetch` cannot read file: URLs there, so the
//     .wasm next to this file (or any file: URL or path given) is read with node:fs;
//   - work in browsers and bundlers: the default location is
//     `new URL("./nodrift_bg.wasm", import.meta.url)`, which Vite, webpack 5, Rollup and
//     esbuild recognise and emit as an asset.
import glueInit, { initSync as glueInitSync } from "./nodrift_bg.js";

export * from "./nodrift_bg.js";

let exports_ = undefined;
let pending = undefined;

const isNode = typeof process === "object" && process !== null && typeof process.versions?.node === "string";

function defaultUrl() {
  return new URL("./nodrift_bg.wasm", import.meta.url);
}

// Hidden from bundlers on purpose: browser builds never reach this path.
const FS = "node:fs/promises";

async function readFileUrl(url) {
  const { readFile } = await import(/* @vite-ignore */ /* webpackIgnore: true */ FS);
  return readFile(url);
}

function fileUrlOf(source) {
  if (!isNode) return null;
  if (source instanceof URL) return source.protocol === "file:" ? source : null;
  if (typeof source === "string") {
    if (source.startsWith("file:")) return new URL(source);
    if (/^[a-z][a-z0-9+.-]*:/i.test(source) && !/^[a-z]:[\\/]/i.test(source)) return null; // http: etc.
    // A plain path in Node: relative to the working directory, as fs would read it.
    return new URL(`file://${encodeURI(pathToAbsolute(source))}`);
  }
  return null;
}

function pathToAbsolute(path) {
  const cwd = process.cwd().replace(/\\/g, "/");
  const p = path.replace(/\\/g, "/");
  const abs = p.startsWith("/") || /^[a-z]:\//i.test(p) ? p : `${cwd}/${p}`;
  return abs.startsWith("/") ? abs : `/${abs}`;
}

async function resolveSource(source) {
  source = await source;
  if (source === undefined || source === null) source = defaultUrl();
  const file = fileUrlOf(source);
  return file ? readFileUrl(file) : source;
}

/**
 * Loads and instantiates the WebAssembly module. Call (and await) it once before using any
 * other export; further calls return the same result at once.
 *
 * @param {*} [source] where the `.wasm` comes from: a URL or string, a `Response` or a
 *   promise of one, bytes (`ArrayBuffer`, typed array), a `WebAssembly.Module`, or
 *   `{ module_or_path: ... }`. Default: `nodrift_bg.wasm` next to this file (read with
 *   `node:fs` in Node, fetched elsewhere).
 * @returns {Promise<*>} the raw exports of the instance (`memory` among them).
 */
export default async function init(source) {
  if (exports_ !== undefined) return exports_;
  if (pending === undefined) {
    if (source !== null && typeof source === "object" && Object.getPrototypeOf(source) === Object.prototype) {
      source = source.module_or_path;
    }
    pending = resolveSource(source)
      .then((module_or_path) => glueInit({ module_or_path }))
      .then((out) => (exports_ = out));
    pending.catch(() => {
      pending = undefined;
    });
  }
  return pending;
}

/**
 * Instantiates the WebAssembly module synchronously (no `await`; browsers limit synchronous
 * compilation to small modules on the main thread, this one is small). Idempotent like `init`.
 *
 * @param {*} [module] the `.wasm` bytes or a `WebAssembly.Module`, or `{ module }`. May be
 *   omitted in Node, which then reads `nodrift_bg.wasm` next to this file.
 * @returns {*} the raw exports of the instance.
 */
export function initSync(module) {
  if (exports_ !== undefined) return exports_;
  if (module !== null && typeof module === "object" && Object.getPrototypeOf(module) === Object.prototype) {
    module = module.module;
  }
  if (module === undefined || module === null) {
    const fs = isNode ? process.getBuiltinModule?.("node:fs") : undefined;
    if (!fs) {
      throw new Error("initSync(module): `module` is required here (the .wasm bytes or a WebAssembly.Module); only Node can read the default file synchronously");
    }
    module = fs.readFileSync(defaultUrl());
  }
  if (!(module instanceof WebAssembly.Module) && !ArrayBuffer.isView(module) && !(module instanceof ArrayBuffer)) {
    throw new TypeError("initSync(module): `module` must be the .wasm bytes (ArrayBuffer or typed array) or a WebAssembly.Module");
  }
  exports_ = glueInitSync({ module });
  return exports_;
}

/**
 * Whether `init` or `initSync` has completed.
 * @returns {boolean}
 */
export function isInitialized() {
  return exports_ !== undefined;
}
