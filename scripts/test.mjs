// `npm test`: every test the project has, in the order that fails fastest.
// Set-up first (installs what is missing), then Rust checks, then the browser and package tests.
import { browserTests, countPassed, run, runTee } from "./lib.mjs";

const started = Date.now();
const wasm = ["--target", "wasm32-unknown-unknown"];

run("node", ["scripts/setup.mjs"]);

// Formatting and lints, natively and for the wasm target (the crates compile differently there).
run("cargo", ["fmt", "--all", "--check"]);
run("cargo", ["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]);
run("cargo", ["clippy", "--workspace", "--all-targets", ...wasm, "--", "-D", "warnings"]);
// Every doc comment and intra-doc link of the workspace, for the wasm target every crate builds
// for (the dependencies' metadata is the clippy run's).
run("cargo", ["doc", "--workspace", "--no-deps", ...wasm], { env: { ...process.env, RUSTDOCFLAGS: "-D warnings" } });

// The core: unit, property, accuracy and doc tests natively (the scalar path of the batch
// lanes), then the same bodies in Chromium with SIMD128, as the npm package is built.
let passed = countPassed(await runTee("cargo", ["test", "-p", "nodrift"]));
passed += await browserTests("crates/nodrift", { rustflags: "-C target-feature=+simd128", targetSuffix: "browser-simd" });
// The playground's unit tests (routes, gimbal rings, font coverage), natively.
passed += countPassed(await runTee("cargo", ["test", "-p", "nodrift-playground", "--lib", "--no-default-features"]));

// A suite whose script is missing fails here (node cannot load it) instead of being skipped.
for (const part of ["scripts/test-package.mjs", "scripts/test-playground.mjs"]) {
  passed += countPassed(await runTee("node", [part]));
}

console.log(`\nnpm test: every step passed in ${((Date.now() - started) / 60000).toFixed(1)} min`);
// The one closing line for the whole run (every failure above exits before this).
console.log(`nodrift: ${passed} passed, 0 failed`);
