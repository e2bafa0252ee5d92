// `npm run size`: the size of the package's files, raw and compressed (what a page downloads).
//
//   node scripts/size.mjs [--check] [--markdown]
//
// --check: exit 1 when the .wasm is over 96 KiB gzip or the whole package (.wasm and JS) over
// 112 KiB gzip (the npm tests use this).
import { existsSync, readdirSync, readFileSync, statSync } from "node:fs";
import { join } from "node:path";
import { brotliCompressSync, constants, gzipSync } from "node:zlib";
import { fail, root } from "./lib.mjs";

const BUDGET = 96 * 1024;
const PACKAGE_BUDGET = 112 * 1024;
const dist = join(root, "dist");
if (!existsSync(join(dist, "nodrift_bg.wasm"))) fail("dist/nodrift_bg.wasm is missing: run `npm run build` first");
const files = ["nodrift_bg.wasm", ...readdirSync(dist).filter((f) => f.endsWith(".js")).sort()].map((f) => join(dist, f));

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
const totalGzip = rows.reduce((n, r) => n + r[2], 0);
console.log(`\n.wasm gzip ${wasmGzip} bytes: ${wasmGzip <= BUDGET ? "within" : "OVER"} the budget of ${kib(BUDGET)} (${kib(BUDGET - wasmGzip)} left)`);
console.log(`package (.wasm and JS, each gzipped) ${totalGzip} bytes: ${totalGzip <= PACKAGE_BUDGET ? "within" : "OVER"} the budget of ${kib(PACKAGE_BUDGET)} (${kib(PACKAGE_BUDGET - totalGzip)} left)`);
// `npm run size --check` hands the flag to npm, which passes it on as npm_config_check.
const check = process.argv.includes("--check") || process.env.npm_config_check === "true";
if (check) {
  if (wasmGzip > BUDGET) fail(`the .wasm is ${kib(wasmGzip)} gzip, over the ${kib(BUDGET)} budget`);
  if (totalGzip > PACKAGE_BUDGET) fail(`the package is ${kib(totalGzip)} gzip, over the ${kib(PACKAGE_BUDGET)} budget`);
}
