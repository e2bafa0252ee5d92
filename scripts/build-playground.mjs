// Builds the playground for the web into web/pkg/:
//   cargo build (wasm32, profile wasm-release, the pinned nightly) -> wasm-bindgen --target web
//   -> wasm-opt -Os -> the .wasm renamed after its content (nodrift_playground_bg.<hash>.wasm,
//   so the server can let browsers cache it for good), and prints the sizes (raw, gzip, brotli)
//   against the budget. web/pkg/size.json names that file and its sizes (the page reads it).
// Then it writes the precompressed siblings the server sends (scripts/serve.mjs): `.br`
// (brotli, quality 11) and `.gz` (gzip -9) next to the .wasm, the JS glue and web/index.html.
// Cargo output goes to <target>/playground-web (its flags differ from every other build).
//
//   node scripts/build-playground.mjs            release build (what `npm start` serves)
//   node scripts/build-playground.mjs --check    and fail over the raw budget or the gzip ceiling
//   node scripts/build-playground.mjs --stable   build with stable Rust instead (bigger)
//   node scripts/build-playground.mjs --no-opt   skip wasm-opt (faster, bigger)
import { createHash } from "node:crypto";
import { existsSync, mkdirSync, readdirSync, readFileSync, renameSync, rmSync, statSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { brotliCompressSync, constants, gzipSync } from "node:zlib";
import { cargoTargetDir, fail, playgroundToolchain, root, run, wasmOpt } from "./lib.mjs";

export const pkgDir = join(root, "web", "pkg");
/** What wasm-bindgen writes; the build then renames it after its content (see `servedWasm`). */
export const wasmName = "nodrift_playground_bg.wasm";
/** The content-hashed name of a .wasm: nodrift_playground_bg.<16 hex digits>.wasm. */
export const hashedWasm = /^nodrift_playground_bg\.[0-9a-f]{16}\.wasm$/;

/** The path of the .wasm the page loads (named in web/pkg/size.json), or null without a build. */
export function servedWasm() {
  const sizeFile = join(pkgDir, "size.json");
  if (!existsSync(sizeFile)) return null;
  const { file } = JSON.parse(readFileSync(sizeFile, "utf8"));
  return typeof file === "string" && hashedWasm.test(file) && existsSync(join(pkgDir, file)) ? join(pkgDir, file) : null;
}

/** wasm-opt's optimization level for the playground (its measurements: `buildPlayground`). */
const OPT_LEVEL = "-Os";

/** gzip as the server's `.gz` files are made (and as the budget counts): zlib level 9. */
export const gzip = (bytes) => gzipSync(bytes, { level: 9 });
/** brotli as the server's `.br` files are made: the highest quality, a 16 MiB window. */
export const brotli = (bytes) => brotliCompressSync(bytes, {
  params: {
    [constants.BROTLI_PARAM_QUALITY]: constants.BROTLI_MAX_QUALITY,
    [constants.BROTLI_PARAM_LGWIN]: constants.BROTLI_MAX_WINDOW_BITS,
    [constants.BROTLI_PARAM_SIZE_HINT]: bytes.length,
  },
});

/**
 * The playground's size budget (issue 5), in bytes of the final .wasm (gzip: zlib level 9),
 * and issue 13's target for a first visit: everything the page loads, brotli, over the wire.
 */
export const budget = { raw: 4_000_000, gzip: 1_500_000, firstVisit: 1_400_000 };
/**
 * What `--check` (and so `npm test`) enforces for gzip until the budget is met: the size
 * measured when this was set plus 0.5%, so that growth fails instead of creeping.
 * Lower it as the wasm shrinks; never raise it without saying why.
 * Raised once, from 1.539 MB (1.532 MB measured), to 1.569 MB measured plus 0.5%: the fifth
 * view (Large worlds, issue 11: 15 kB with the core's TransformTree) and issue 13's
 * explanations, tooltips, input checks and exports (22 kB, most of it English text).
 */
export const ceiling = { gzip: 1_577_000 };

/**
 * Builds the playground; returns { raw, gzip } sizes in bytes of the final .wasm.
 * `stable`: build with the default toolchain, without the nightly size options.
 */
export function buildPlayground({ opt = true, stable = false, check = false } = {}) {
  const targetDir = join(cargoTargetDir(), stable ? "playground-web-stable" : "playground-web");
  // WebAssembly SIMD (every current browser has it): egui's glyph rasterizer (vello_cpu, via
  // fearless_simd) otherwise compiles a scalar fallback of every 16-lane operation, which
  // alone was 2.8 MB of the 6.8 MB of code.
  const flags = ["-C target-feature=+simd128"];
  const nightly = [];
  if (!stable) {
    // A panic aborts (a trap, which the page reports) instead of formatting its message,
    // panics carry no file/line strings, and a derived `Debug` prints only the type or variant
    // name. (Not `-Z fmt-debug=none`: naga's GLSL writer builds identifiers from `{:?}` of an
    // enum, so the shaders stopped linking.)
    flags.push("-Zunstable-options", "-C panic=immediate-abort", "-Z location-detail=none", "-Z fmt-debug=shallow");
    // Inlining left to LLVM, whose size heuristics know better than MIR's at opt-level "z".
    flags.push("-Z inline-mir=no");
    nightly.push(`+${playgroundToolchain}`);
  }
  const rustflags = [process.env.RUSTFLAGS ?? "", ...flags].join(" ").trim();
  /** What size.json records of wasm-opt: its level, or false without it. */
  const optLevel = opt ? OPT_LEVEL : false;
  run("cargo", [
    ...nightly, "build", "--lib", "-p", "nodrift-playground",
    "--target", "wasm32-unknown-unknown", "--profile", "wasm-release",
    // std rebuilt for size (its smaller sort, hash and formatting code paths).
    ...(stable ? [] : ["-Z", "build-std=std,panic_abort", "-Z", "build-std-features=optimize_for_size"]),
  ], { env: { ...process.env, RUSTFLAGS: rustflags, CARGO_TARGET_DIR: targetDir } });
  const built = join(targetDir, "wasm32-unknown-unknown", "wasm-release", "nodrift_playground.wasm");
  if (!existsSync(built)) fail(`cargo did not produce ${built}`);

  // Up to date: cargo did not relink, and web/pkg holds what the same options made from it.
  const sizeFile = join(pkgDir, "size.json");
  const wasm = join(pkgDir, wasmName);
  const served = servedWasm();
  if (served) {
    const last = JSON.parse(readFileSync(sizeFile, "utf8"));
    if (last.cargoMtimeMs === statSync(built).mtimeMs && last.wasmOpt === optLevel && last.raw === statSync(served).size &&
      last.toolchain === (stable ? "stable" : playgroundToolchain) && last.brotli !== undefined) {
      console.log("\nplayground wasm: up to date (web/pkg/size.json)");
      precompress();
      return report(last, check);
    }
  }

  mkdirSync(pkgDir, { recursive: true });
  run("wasm-bindgen", [
    "--target", "web", "--no-typescript", "--out-dir", pkgDir, "--out-name", "nodrift_playground", built,
  ]);
  const afterBindgen = statSync(wasm).size;
  if (opt) {
    const tmp = `${wasm}.opt`;
    // --low-memory-unused: Rust's stack sits below the data and grows down, so the first
    // 1 KiB is never addressed; constant addresses then fold into load/store offsets.
    // -Os, once. Measured on one build (wasm-opt is one thread here): -Oz 127 s, 3.848 MB raw,
    // 1.5726 MB gzip, 1.2112 MB brotli; -Os 107 s, 3.874 MB raw but 1.1 kB less gzip and 1.0 kB
    // less brotli (what is sent); -O2 is bigger. -O1 compresses far better (1.519 MB gzip,
    // 1.168 MB brotli, 27 s) but is 4.19 MB raw, over the raw budget. --converge (repeat until
    // nothing changes) with -Oz took 237 s instead of 94 s for 4.1 kB less gzip (0.27 %).
    wasmOpt(wasm, tmp, [OPT_LEVEL, "--low-memory-unused", "--strip-debug", "--strip-producers"]);
    rmSync(wasm);
    renameSync(tmp, wasm);
  }
  const bytes = readFileSync(wasm);
  // Named after its content: a new build is a new URL, so the server may tell browsers to keep
  // this one forever (`immutable`) and a reload asks for nothing. Older builds' files go.
  const file = `nodrift_playground_bg.${createHash("sha256").update(bytes).digest("hex").slice(0, 16)}.wasm`;
  for (const old of readdirSync(pkgDir)) {
    if (/^nodrift_playground_bg\.[0-9a-f]{16}\.wasm(\.br|\.gz)?$/.test(old)) rmSync(join(pkgDir, old));
  }
  renameSync(wasm, join(pkgDir, file));
  // Compressed once (brotli at quality 11 takes seconds): measured here and written as the
  // server's siblings, so `precompress` finds them fresh.
  const compressed = { ".br": brotli(bytes), ".gz": gzip(bytes) };
  for (const [ext, data] of Object.entries(compressed)) writeAtomically(join(pkgDir, file + ext), data);
  const sizes = {
    file,
    cargo: statSync(built).size,
    cargoMtimeMs: statSync(built).mtimeMs,
    wasmBindgen: afterBindgen,
    raw: bytes.length,
    gzip: compressed[".gz"].length,
    brotli: compressed[".br"].length,
    wasmOpt: optLevel,
    toolchain: stable ? "stable" : playgroundToolchain,
  };
  writeFileSync(sizeFile, `${JSON.stringify(sizes, null, 2)}\n`);
  precompress();
  return report(sizes, check);
}

/** The files the page loads that the server sends precompressed (size.json is 0.3 kB: plain). */
export function precompressed() {
  const wasm = servedWasm();
  return [join(root, "web", "index.html"), join(pkgDir, "nodrift_playground.js"), ...(wasm ? [wasm] : [])];
}

/**
 * Writes `<file>.br` and `<file>.gz` for every file in `precompressed()` whose siblings are
 * missing or older than it. The server sends a sibling only while it is not older than its
 * source (scripts/serve.mjs), so an edited web/index.html is never shadowed by a stale one.
 */
export function precompress() {
  for (const src of precompressed()) {
    const { mtimeMs } = statSync(src);
    let bytes = null;
    for (const [ext, compress] of [[".br", brotli], [".gz", gzip]]) {
      const out = src + ext;
      if (existsSync(out) && statSync(out).mtimeMs >= mtimeMs) continue;
      bytes ??= readFileSync(src);
      writeAtomically(out, compress(bytes));
    }
  }
}

/** Writes a file whole or not at all (a reader never sees half of it). */
function writeAtomically(path, data) {
  writeFileSync(`${path}.tmp`, data);
  renameSync(`${path}.tmp`, path);
}

/** Prints the sizes against the budget; with `check`, fails when over it. */
export function report(sizes, check) {
  const mb = (n) => `${(n / 1e6).toFixed(3)} MB`;
  console.log(
    `\nplayground wasm: ${mb(sizes.raw)} raw, ${mb(sizes.gzip)} gzip, ${mb(sizes.brotli)} brotli (what is sent)` +
      ` (budget ${mb(budget.raw)} / ${mb(budget.gzip)}; cargo ${mb(sizes.cargo)},` +
      ` after wasm-bindgen ${mb(sizes.wasmBindgen)}, ${sizes.wasmOpt ? `after wasm-opt ${sizes.wasmOpt}` : "no wasm-opt"}, ${sizes.toolchain})`,
  );
  // What a first visit downloads: every file the page loads, as the server sends it to a
  // browser that accepts brotli (tests/e2e/serving.test.mjs measures it in Chromium).
  const parts = [...precompressed().map((f) => [f, `${f}.br`]), [join(pkgDir, "size.json"), join(pkgDir, "size.json")]]
    .filter(([, sent]) => existsSync(sent))
    .map(([f, sent]) => [f.slice(root.length + 1), statSync(sent).size]);
  const wire = parts.reduce((n, [, b]) => n + b, 0);
  console.log(
    `playground first visit over the wire (brotli): ${mb(wire)} (target ${mb(budget.firstVisit)}): ` +
      parts.map(([f, b]) => `${f} ${b < 1e5 ? `${(b / 1e3).toFixed(1)} kB` : mb(b)}`).join(", "),
  );
  if (sizes.gzip > budget.gzip) {
    console.log(`playground wasm: gzip is over the ${mb(budget.gzip)} budget by ${((sizes.gzip - budget.gzip) / 1e3).toFixed(1)} kB`);
  }
  if (check && (sizes.raw > budget.raw || sizes.gzip > ceiling.gzip)) {
    fail(
      `the playground's .wasm is ${mb(sizes.raw)} raw, ${mb(sizes.gzip)} gzip: over ` +
        `${sizes.raw > budget.raw ? `the ${mb(budget.raw)} raw budget` : `the ${mb(ceiling.gzip)} gzip ceiling`}`,
    );
  }
  return sizes;
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const args = process.argv.slice(2);
  buildPlayground({ opt: !args.includes("--no-opt"), stable: args.includes("--stable"), check: args.includes("--check") });
}
