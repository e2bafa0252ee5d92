// `npm test`: every test the project has, in the order that fails fastest.
// Set-up first (installs what is missing), then Rust checks, then the browser and package tests.
import { existsSync } from "node:fs";
import { join } from "node:path";
import { chromedriver, countPassed, fail, root, run, runTee } from "./lib.mjs";

const started = Date.now();
const wasm = ["--target", "wasm32-unknown-unknown"];

run("node", ["scripts/setup.mjs"]);

// Formatting and lints, natively and for the wasm target (the crates compile differently there).
run("cargo", ["fmt", "--all", "--check"]);
run("cargo", ["clippy", "--workspace", "--all-targets", "--exclude", "nodrift-playground", "--", "-D", "warnings"]);
run("cargo", ["clippy", "--workspace", "--all-targets", ...wasm, "--", "-D", "warnings"]);

// The core: unit, property, accuracy and doc tests natively, then the same bodies in Chromium.
let passed = countPassed(await runTee("cargo", ["test", "-p", "nodrift"]));
passed += await browserTests("crates/nodrift");
// The playground's unit tests (routes, gimbal rings, font coverage), natively.
passed += countPassed(await runTee("cargo", ["test", "-p", "nodrift-playground", "--lib", "--no-default-features"]));

for (const part of ["scripts/test-package.mjs", "scripts/test-playground.mjs"]) {
  if (existsSync(join(root, part))) passed += countPassed(await runTee("node", [part]));
}

console.log(`\nnpm test: every step passed in ${((Date.now() - started) / 60000).toFixed(1)} min`);
// The one closing line for the whole run (every failure above exits before this).
console.log(`nodrift: ${passed} passed, 0 failed`);

/** `wasm-pack test` in headless Chromium; fails unless tests really ran there. */
async function browserTests(crate) {
  const out = await runTee("wasm-pack", [
    "test", "--headless", "--chrome", "--chromedriver", chromedriver, "--mode", "no-install", crate,
  ], { env: { ...process.env, WASM_BINDGEN_USE_BROWSER: "1", CHROMEDRIVER: chromedriver } });
  // Without run_in_browser the runner would pick Node, skip everything and still exit 0.
  const counts = [...out.matchAll(/test result: ok\. (\d+) passed/g)].map((m) => Number(m[1]));
  const ran = counts.reduce((a, b) => a + b, 0);
  if (ran === 0) fail(`no test ran in the browser for ${crate}`);
  console.log(`browser: ${ran} tests passed in headless Chromium for ${crate}`);
  return ran;
}
