// The ways to initialize the module, each in a fresh Node process (init is idempotent, so
// one process can only show the first): no argument, a file URL, a path, bytes, a
// WebAssembly.Module, a Response, { module_or_path }, initSync, and errors.
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { fileURLToPath } from "node:url";

const wasmUrl = new URL("../../dist/nodrift_bg.wasm", import.meta.url);
const wasmPath = fileURLToPath(wasmUrl);

function runModule(body) {
  const script = `
    import init, { initSync, isInitialized, Quat } from "nodrift";
    import { readFileSync } from "node:fs";
    const wasmPath = ${JSON.stringify(wasmPath)};
    const check = () => { if (Quat.fromAxisAngle(0, 0, 1, Math.PI).toArray()[2] !== 1) throw new Error("wrong result"); };
    ${body}
    console.log("ok", isInitialized());
  `;
  const res = spawnSync(process.execPath, ["--input-type=module", "-e", script], {
    encoding: "utf8",
    cwd: fileURLToPath(new URL("../..", import.meta.url)),
  });
  return res;
}

const forms = {
  "no argument (reads the file next to nodrift.js)": "await init(); check();",
  "a file: URL": `await init(new URL("file://" + wasmPath)); check();`,
  "a path string": "await init(wasmPath); check();",
  "a relative path": `await init("dist/nodrift_bg.wasm"); check();`,
  "bytes (Buffer)": "await init(readFileSync(wasmPath)); check();",
  "bytes (ArrayBuffer)": "const b = readFileSync(wasmPath); await init(b.buffer.slice(b.byteOffset, b.byteOffset + b.length)); check();",
  "a WebAssembly.Module": "await init(new WebAssembly.Module(readFileSync(wasmPath))); check();",
  "a Response": `await init(new Response(readFileSync(wasmPath), { headers: { "content-type": "application/wasm" } })); check();`,
  "a promise of a Response": `await init(Promise.resolve(new Response(readFileSync(wasmPath), { headers: { "content-type": "application/wasm" } }))); check();`,
  "{ module_or_path }": "await init({ module_or_path: readFileSync(wasmPath) }); check();",
  "concurrent calls share one instance": "const [a, b] = await Promise.all([init(), init()]); if (a !== b) throw new Error('two instances'); check();",
  "initSync(bytes)": "initSync(readFileSync(wasmPath)); check(); if (initSync() !== (await init())) throw new Error('not idempotent');",
  "initSync({ module })": "initSync({ module: new WebAssembly.Module(readFileSync(wasmPath)) }); check();",
  "initSync() in Node": "initSync(); check();",
  "the instance is a frozen { memory }, shared by init and initSync": "const a = await init(); if (!Object.isFrozen(a) || Object.keys(a).join() !== 'memory' || !(a.memory instanceof WebAssembly.Memory) || initSync() !== a || (await init()) !== a) throw new Error('not one frozen { memory }'); check();",
  "initSync while init is pending": "const p = init(); const s = initSync(); if ((await p) !== s) throw new Error('two instances'); check();",
  "a failed init can be retried": "let failed = false; try { await init(new Uint8Array([0, 1, 2])); } catch { failed = true; } if (!failed || isInitialized()) throw new Error('should fail'); await init(); check();",
};

for (const [name, body] of Object.entries(forms)) {
  test(`init with ${name}`, () => {
    const res = runModule(body);
    assert.equal(res.status, 0, res.stderr);
    assert.equal(res.stdout.trim(), "ok true");
    assert.equal(res.stderr, "", "no warnings (wasm-bindgen's deprecation warnings are avoided)");
  });
}

test("initSync rejects what is not bytes or a module", () => {
  const res = runModule(`
    let msg = "";
    try { initSync("nodrift_bg.wasm"); } catch (e) { msg = e.message; }
    if (!/\`module\` must be the \\.wasm bytes/.test(msg)) throw new Error("unexpected: " + msg);
    initSync(readFileSync(wasmPath));
  `);
  assert.equal(res.status, 0, res.stderr);
});

test("the .wasm is reachable through the package's subpath export", async () => {
  const { resolve } = await import("node:path");
  const url = import.meta.resolve("nodrift/nodrift_bg.wasm");
  assert.equal(resolve(fileURLToPath(url)), resolve(wasmPath));
  assert.ok(readFileSync(fileURLToPath(url)).subarray(0, 4).equals(Buffer.from([0, 0x61, 0x73, 0x6d])));
});
