// Builds the npm package `nodrift` into dist/ (`npm run build`):
//
//   1. cargo build -p nodrift-wasm --target wasm32-unknown-unknown --profile wasm-package (opt-level 3)
//      (with `-C target-feature=+simd128`: glam's SIMD128 backend; see SIMD below)
//   2. wasm-bindgen --target web, into a staging folder
//   3. wasm-opt -Oz (npm binaryen)
//   4. dist/nodrift_bg.js     the wasm-bindgen glue: the private, low-level surface
//      dist/*.js              the public API, hand-written (crates/nodrift-wasm/js): nodrift.js
//                             is the entry point, the others its modules (both without their
//                             comments: TypeScript's transpiler, `removeComments`, nothing else)
//      dist/nodrift.d.ts      the hand-written types (crates/nodrift-wasm/js/nodrift.d.ts)
//      dist/nodrift_bg.wasm   the module
//
//   node scripts/build-package.mjs [--if-stale] [--no-simd]
//
// --if-stale: do nothing when dist/ is newer than every input (used by the tests).
// --no-simd:  build without SIMD128 (for measuring; every current browser and Node >= 16.4
//             support SIMD128, so the package ships with it).
// Honours CARGO_TARGET_DIR (default: target/ in the repository).
import { copyFileSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import { join, relative } from "node:path";
import { cargoTargetDir, fail, root, run, wasmOpt } from "./lib.mjs";

const args = process.argv.slice(2);
const simd = !args.includes("--no-simd");
const dist = join(root, "dist");
const stage0 = "nodrift-package-stage";
const targetDir = cargoTargetDir();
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
  "build", "-p", "nodrift-wasm", "--lib", "--target", "wasm32-unknown-unknown", "--profile", "wasm-package",
  "--config", "profile.wasm-package.strip=false",
  ...(process.env.NODRIFT_CARGO_CONFIG ?? "").split(" ").filter(Boolean).flatMap((c) => ["--config", c]),
], {
  env: { ...process.env, RUSTFLAGS: rustflags, CARGO_TARGET_DIR: targetDir },
});
const wasmIn = join(targetDir, "wasm32-unknown-unknown", "wasm-package", "nodrift_wasm.wasm");
if (!existsSync(wasmIn)) fail(`cargo did not produce ${wasmIn}`);

// 2. wasm-bindgen (the CLI version must equal the crate's; scripts/setup.mjs installs it).
rmSync(stage, { recursive: true, force: true });
mkdirSync(stage, { recursive: true });
run("wasm-bindgen", ["--target", "web", "--out-dir", stage, "--out-name", "nodrift", wasmIn]);

// 3. wasm-opt (npm binaryen).
wasmOpt(join(stage, "nodrift_bg.wasm"), join(stage, "nodrift_bg.opt.wasm"), ["-Oz", "--strip-debug", "--strip-producers", "--strip-target-features"], { simd });

// 4. Assemble dist/: the generated glue (private: nothing outside the JS layer imports it),
// the hand-written JS layer, its hand-written types, and the module. The JS goes through
// TypeScript's transpiler with `removeComments` and nothing else: the same code, readable,
// without the comments (they are the source's, in crates/nodrift-wasm/js/; the types keep the
// API docs for editors). That is 15 KiB gzip less to download, 40 % of the JS.
const ts = (await import("typescript")).default;
const uncommented = (src, fileName) => ts.transpileModule(src, {
  fileName,
  compilerOptions: { target: ts.ScriptTarget.ESNext, module: ts.ModuleKind.ESNext, allowJs: true, removeComments: true },
}).outputText;
rmSync(dist, { recursive: true, force: true });
mkdirSync(dist, { recursive: true });
const js = [[join(stage, "nodrift.js"), "nodrift_bg.js"], ...readdirSync(jsSrc).filter((f) => f.endsWith(".js")).map((f) => [join(jsSrc, f), f])];
for (const [from, to] of js) writeFileSync(join(dist, to), uncommented(readFileSync(from, "utf8"), to));
for (const f of readdirSync(jsSrc).filter((f) => f.endsWith(".d.ts"))) copyFileSync(join(jsSrc, f), join(dist, f));
copyFileSync(join(stage, "nodrift_bg.opt.wasm"), join(dist, "nodrift_bg.wasm"));
writeFileSync(stamp, flavour);

const size = statSync(join(dist, "nodrift_bg.wasm")).size;
console.log(`\nbuild-package: ${relative(root, dist)}/ ready (${flavour}; nodrift_bg.wasm ${(size / 1024).toFixed(1)} KiB, \`npm run size\` for gzip)`);
