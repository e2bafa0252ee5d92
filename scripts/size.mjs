// `npm run size`: the size of the package's .wasm, raw and compressed (what a page downloads).
//
//   node scripts/size.mjs [--check] [--markdown]
//
// --check: exit 1 when the gzip size is over the budget (64 KiB; the npm tests use this).
import { existsSync, readFileSync, statSync } from "node:fs";
import { join } from "node:path";
import { brotliCompressSync, constants, gzipSync } from "node:zlib";
import { fail, root } from "./lib.mjs";

const BUDGET = 64 * 1024;
const files = ["nodrift_bg.wasm", "nodrift_bg.js", "nodrift.js"].map((f) => join(root, "dist", f));
if (!existsSync(files[0])) fail("dist/nodrift_bg.wasm is missing: run `npm run build` first");

const kib = (n) => `${(n / 1024).toFixed(1)} KiB`;
const rows = files.map((file) => {
  const bytes = readFileSync(file);
  const gz = gzipSync(bytes, { level: 9 }).length;
  const br = brotliCompressSync(bytes, { params: { [constants.BROTLI_PARAM_QUALITY]: 11 } }).length;
  return [file.slice(root.length + 1), statSync(file).size, gz, br];
});

if (process.argv.includes("--markdown")) {
  console.log("| file | raw | gzip -9 | brotli -11 |");
  console.log("| --- | ---: | ---: | ---: |");
  for (const [f, raw, gz, br] of rows) console.log(`| \`${f}\` | ${kib(raw)} | ${kib(gz)} | ${kib(br)} |`);
} else {
  for (const [f, raw, gz, br] of rows) {
    console.log(`${f.padEnd(22)} raw ${kib(raw).padStart(10)}   gzip ${kib(gz).padStart(9)}   brotli ${kib(br).padStart(9)}`);
  }
}
const wasmGzip = rows[0][2];
console.log(`\n.wasm gzip ${wasmGzip} bytes: ${wasmGzip <= BUDGET ? "within" : "OVER"} the budget of ${kib(BUDGET)} (${kib(BUDGET - wasmGzip)} left)`);
if (process.argv.includes("--check") && wasmGzip > BUDGET) fail(`the .wasm is ${kib(wasmGzip)} gzip, over the ${kib(BUDGET)} budget`);
