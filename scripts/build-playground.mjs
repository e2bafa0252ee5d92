// Builds the playground for the web into web/pkg/:
//   cargo build (wasm32, profile wasm-release) -> wasm-bindgen --target web -> wasm-opt -Oz
// and prints the sizes (raw and gzip). Honours CARGO_TARGET_DIR (default: target/).
//
//   node scripts/build-playground.mjs            release build (what `npm start` serves)
//   node scripts/build-playground.mjs --no-opt   skip wasm-opt (faster, bigger)
import { existsSync, mkdirSync, readFileSync, renameSync, rmSync, statSync, writeFileSync } from "node:fs";
import { isAbsolute, join } from "node:path";
import { pathToFileURL } from "node:url";
import { gzipSync } from "node:zlib";
import { fail, root, run } from "./lib.mjs";

export const pkgDir = join(root, "web", "pkg");
export const wasmName = "nodrift_playground_bg.wasm";

/** Builds the playground; returns { raw, gzip } sizes in bytes of the final .wasm. */
export function buildPlayground({ opt = true } = {}) {
  const targetDir = process.env.CARGO_TARGET_DIR
    ? (isAbsolute(process.env.CARGO_TARGET_DIR) ? process.env.CARGO_TARGET_DIR : join(root, process.env.CARGO_TARGET_DIR))
    : join(root, "target");
  // WebAssembly SIMD (every current browser has it): egui's glyph rasterizer (vello_cpu, via
  // fearless_simd) otherwise compiles a scalar fallback of every 16-lane operation, which
  // alone was 2.8 MB of the 6.8 MB of code.
  const rustflags = `${process.env.RUSTFLAGS ?? ""} -C target-feature=+simd128`.trim();
  run("cargo", [
    "build", "--lib", "-p", "nodrift-playground",
    "--target", "wasm32-unknown-unknown", "--profile", "wasm-release",
  ], { env: { ...process.env, RUSTFLAGS: rustflags } });
  const built = join(targetDir, "wasm32-unknown-unknown", "wasm-release", "nodrift_playground.wasm");
  if (!existsSync(built)) fail(`cargo did not produce ${built}`);

  // Up to date: cargo did not relink, and web/pkg holds what the same options made from it.
  const sizeFile = join(pkgDir, "size.json");
  const wasm = join(pkgDir, wasmName);
  if (existsSync(sizeFile) && existsSync(wasm)) {
    const last = JSON.parse(readFileSync(sizeFile, "utf8"));
    if (last.cargoMtimeMs === statSync(built).mtimeMs && last.wasmOpt === opt && last.raw === statSync(wasm).size) {
      console.log("\nplayground wasm: up to date (web/pkg/size.json)");
      return last;
    }
  }

  mkdirSync(pkgDir, { recursive: true });
  run("wasm-bindgen", [
    "--target", "web", "--no-typescript", "--out-dir", pkgDir, "--out-name", "nodrift_playground", built,
  ]);
  const afterBindgen = statSync(wasm).size;
  if (opt) {
    const wasmOpt = join(root, "node_modules", ".bin", process.platform === "win32" ? "wasm-opt.cmd" : "wasm-opt");
    if (!existsSync(wasmOpt)) fail("node_modules/.bin/wasm-opt is missing: run `npm install` (binaryen)");
    const tmp = `${wasm}.opt`;
    run(wasmOpt, [
      "-Oz", "--strip-debug", "--strip-producers",
      "--enable-bulk-memory", "--enable-nontrapping-float-to-int", "--enable-sign-ext",
      "--enable-mutable-globals", "--enable-reference-types", "--enable-multivalue", "--enable-simd",
      wasm, "-o", tmp,
    ]);
    rmSync(wasm);
    renameSync(tmp, wasm);
  }
  const bytes = readFileSync(wasm);
  const sizes = {
    cargo: statSync(built).size,
    cargoMtimeMs: statSync(built).mtimeMs,
    wasmBindgen: afterBindgen,
    raw: bytes.length,
    gzip: gzipSync(bytes, { level: 9 }).length,
    wasmOpt: opt,
  };
  writeFileSync(sizeFile, `${JSON.stringify(sizes, null, 2)}\n`);
  const mb = (n) => `${(n / 1e6).toFixed(2)} MB`;
  console.log(
    `\nplayground wasm: ${mb(sizes.raw)} raw, ${mb(sizes.gzip)} gzip` +
      ` (cargo ${mb(sizes.cargo)}, after wasm-bindgen ${mb(sizes.wasmBindgen)}${opt ? ", after wasm-opt -Oz" : ", no wasm-opt"})`,
  );
  return sizes;
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  buildPlayground({ opt: !process.argv.includes("--no-opt") });
}
