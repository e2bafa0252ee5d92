// Builds the npm package `nodrift` into dist/ (`npm run build`):
//
//   1. cargo build -p nodrift-wasm --target wasm32-unknown-unknown --profile wasm-release
//      (with `-C target-feature=+simd128`: glam's SIMD128 backend; see SIMD below)
//   2. wasm-bindgen --target web, into a staging folder
//   3. wasm-opt -Oz (npm binaryen)
//   4. dist/nodrift_bg.js     the wasm-bindgen glue, with clearer errors for wrong or freed objects
//      dist/nodrift.js        the entry point (crates/nodrift-wasm/js/nodrift.js): idempotent
//                             init() that works in Node (reads the file), browsers and bundlers
//      dist/nodrift.d.ts      the generated types with the init declarations replaced
//      dist/nodrift_bg.wasm   the module
//
//   node scripts/build-package.mjs [--if-stale] [--no-simd]
//
// --if-stale: do nothing when dist/ is newer than every input (used by the tests).
// --no-simd:  build without SIMD128 (for measuring; every current browser and Node >= 16.4
//             support SIMD128, so the package ships with it).
// Honours CARGO_TARGET_DIR (default: target/ in the repository).
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { isAbsolute, join, relative } from "node:path";
import { fail, root, run } from "./lib.mjs";

const args = process.argv.slice(2);
const simd = !args.includes("--no-simd");
const dist = join(root, "dist");
const stage0 = "nodrift-package-stage";
const targetDir = process.env.CARGO_TARGET_DIR
  ? (isAbsolute(process.env.CARGO_TARGET_DIR) ? process.env.CARGO_TARGET_DIR : join(root, process.env.CARGO_TARGET_DIR))
  : join(root, "target");
const stage = join(targetDir, stage0);
const jsSrc = join(root, "crates", "nodrift-wasm", "js");
const stamp = join(dist, ".build-stamp");

/** The newest modification time under the given paths (files or folders). */
function newest(paths) {
  let t = 0;
  const walk = (p) => {
    if (!existsSync(p)) return;
    const s = statSync(p);
    if (s.isDirectory()) {
      for (const e of readdirSync(p)) if (e !== "target" && e !== "node_modules") walk(join(p, e));
    } else t = Math.max(t, s.mtimeMs);
  };
  paths.forEach(walk);
  return t;
}

const inputs = [
  join(root, "Cargo.toml"),
  join(root, "Cargo.lock"),
  join(root, "crates", "nodrift", "src"),
  join(root, "crates", "nodrift", "Cargo.toml"),
  join(root, "crates", "nodrift-wasm", "src"),
  join(root, "crates", "nodrift-wasm", "Cargo.toml"),
  jsSrc,
  join(root, "scripts", "build-package.mjs"),
];
const flavour = simd ? "simd" : "no-simd";
if (args.includes("--if-stale") && existsSync(stamp) && readFileSync(stamp, "utf8") === flavour &&
    statSync(stamp).mtimeMs > newest(inputs)) {
  console.log("build-package: dist/ is up to date");
  process.exit(0);
}

// 1. cargo. RUSTFLAGS applies to the whole build (glam must see the target feature too).
const rustflags = [process.env.RUSTFLAGS ?? "", simd ? "-C target-feature=+simd128" : ""].join(" ").trim();
// `strip = false` here only: wasm-bindgen needs the target_features section that stripping
// removes; wasm-opt strips names and debug info at the end instead.
run("cargo", [
  "build", "-p", "nodrift-wasm", "--lib", "--target", "wasm32-unknown-unknown", "--profile", "wasm-release",
  "--config", "profile.wasm-release.strip=false",
  ...(process.env.NODRIFT_CARGO_CONFIG ?? "").split(" ").filter(Boolean).flatMap((c) => ["--config", c]),
], {
  env: { ...process.env, RUSTFLAGS: rustflags, CARGO_TARGET_DIR: targetDir },
});
const wasmIn = join(targetDir, "wasm32-unknown-unknown", "wasm-release", "nodrift_wasm.wasm");
if (!existsSync(wasmIn)) fail(`cargo did not produce ${wasmIn}`);

// 2. wasm-bindgen (the CLI version must equal the crate's; scripts/setup.mjs installs it).
rmSync(stage, { recursive: true, force: true });
mkdirSync(stage, { recursive: true });
run("wasm-bindgen", ["--target", "web", "--out-dir", stage, "--out-name", "nodrift", wasmIn]);

// 3. wasm-opt from the npm binaryen package (current, cross-platform). The features are those
// Rust 1.95 emits for wasm32-unknown-unknown, plus SIMD.
const wasmOpt = join(root, "node_modules", ".bin", process.platform === "win32" ? "wasm-opt.cmd" : "wasm-opt");
if (!existsSync(wasmOpt)) fail("node_modules/.bin/wasm-opt is missing: run `npm run setup` (npm ci)");
const features = [
  "--enable-bulk-memory", "--enable-nontrapping-float-to-int", "--enable-sign-ext",
  "--enable-mutable-globals", "--enable-reference-types", "--enable-multivalue",
  ...(simd ? ["--enable-simd"] : []),
];
run(wasmOpt, ["-Oz", ...features, "--strip-debug", "--strip-producers", "--strip-target-features", join(stage, "nodrift_bg.wasm"), "-o", join(stage, "nodrift_bg.opt.wasm")]);

// 4. Assemble dist/.
let glue = readFileSync(join(stage, "nodrift.js"), "utf8");
let dts = readFileSync(join(stage, "nodrift.d.ts"), "utf8");

/** Replaces `from` in `text`, failing loudly when the generated code no longer has it. */
function patch(text, from, to, what) {
  const re = from instanceof RegExp ? from : null;
  if (re ? !re.test(text) : !text.includes(from)) {
    fail(`build-package: the wasm-bindgen output changed, cannot ${what} (see scripts/build-package.mjs)`);
  }
  return re ? text.replace(new RegExp(re.source, re.flags.includes("g") ? re.flags : `${re.flags}g`), to) : text.split(from).join(to);
}

// Errors that name the argument: `_assertClass(q, Quat)` gets the parameter name, and says
// whether the object was freed; wasm-bindgen's "null pointer passed to rust" (a method
// called on a freed object) says what happened.
glue = patch(glue, /_assertClass\((\w+), (\w+)\);/g, '_assertClass($1, $2, "$1");', "name the argument of _assertClass");
glue = patch(
  glue,
  /function _assertClass\(instance, klass\) \{\n\s+if \(!\(instance instanceof klass\)\) \{\n\s+throw new Error\(`expected instance of \$\{klass\.name\}`\);\n\s+\}\n\}/,
  `function _assertClass(instance, klass, name) {
    if (!(instance instanceof klass)) {
        const got = instance === null ? "null" : typeof instance === "object" ? (instance.constructor?.name ?? "an object") : typeof instance;
        throw new TypeError(\`\\\`\${name}\\\` must be a \${klass.name}, got \${got}\`);
    }
    if (!instance.__wbg_ptr) {
        throw new Error(\`\\\`\${name}\\\` is a \${klass.name} that was already freed (by free() or \\\`using\\\`)\`);
    }
}`,
  "replace _assertClass",
);
glue = patch(
  glue,
  "throw new Error(getStringFromWasm0(arg0, arg1));",
  "throw new Error(__nodrift_message(getStringFromWasm0(arg0, arg1)));",
  "reword wasm-bindgen's throw",
);
// free() (and Symbol.dispose) twice is harmless, as for other disposables.
glue = patch(glue, /(\n\s+)wasm\.(__wbg_\w+_free)\(ptr, 0\);/g, "$1if (ptr !== 0) wasm.$2(ptr, 0);", "make free() idempotent");

// Arrays and strings: a clear TypeError naming the parameter instead of "Cannot read
// properties of undefined (reading 'length')" from deep inside the glue.
glue = patch(glue, /(?<!function )passArrayF32ToWasm0\((\w+), /g, 'passArrayF32ToWasm0(__nodrift_array($1, "$1"), ', "check array arguments");
glue = patch(glue, /(?<!function )passStringToWasm0\((\w+), /g, 'passStringToWasm0(__nodrift_string($1, "$1"), ', "check string arguments");
glue += `
function __nodrift_describe(v) {
    return v === null ? "null" : typeof v === "object" ? (v.constructor?.name ?? "an object") : typeof v;
}
function __nodrift_array(a, name) {
    if (a === null || typeof a !== "object" || typeof a.length !== "number") {
        throw new TypeError(\`\\\`\${name}\\\` must be a Float32Array or an array of numbers, got \${__nodrift_describe(a)}\`);
    }
    return a;
}
function __nodrift_string(s, name) {
    if (typeof s !== "string") {
        throw new TypeError(\`\\\`\${name}\\\` must be a string, got \${__nodrift_describe(s)}\`);
    }
    return s;
}
function __nodrift_message(m) {
    if (m === "null pointer passed to rust") return "this object was already freed (by free() or \`using\`); it cannot be used any more";
    if (m.startsWith("recursive use of an object")) return "this object is in use by a call that has not returned (re-entrant use)";
    return m;
}
`;

// The generated init declarations are replaced by those of the entry point.
const tail = dts.indexOf("export type InitInput");
if (tail < 0) fail("build-package: the wasm-bindgen .d.ts changed: no `export type InitInput`");
dts = dts.slice(0, tail).trimEnd() + "\n" + readFileSync(join(jsSrc, "init.d.ts"), "utf8");
dts = dts.replace("/* tslint:disable */\n/* eslint-disable */\n", "");
dts = `// Types of the npm package \`nodrift\` (generated by wasm-bindgen from crates/nodrift-wasm, with\n// the init declarations of crates/nodrift-wasm/js/init.d.ts).\n${dts}`;

rmSync(dist, { recursive: true, force: true });
mkdirSync(dist, { recursive: true });
writeFileSync(join(dist, "nodrift_bg.js"), glue.replace('/* @ts-self-types="./nodrift.d.ts" */\n', ""));
writeFileSync(join(dist, "nodrift.d.ts"), dts);
copyFileSync(join(jsSrc, "nodrift.js"), join(dist, "nodrift.js"));
copyFileSync(join(stage, "nodrift_bg.opt.wasm"), join(dist, "nodrift_bg.wasm"));
writeFileSync(stamp, flavour);

const size = statSync(join(dist, "nodrift_bg.wasm")).size;
console.log(`\nbuild-package: ${relative(root, dist)}/ ready (${flavour}; nodrift_bg.wasm ${(size / 1024).toFixed(1)} KiB, \`npm run size\` for gzip)`);
