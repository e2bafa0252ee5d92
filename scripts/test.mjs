// `npm test`: every test the project has, in the order that fails fastest.
// Set-up first (installs what is missing), then Rust checks, then the browser and package tests.
// The playground's web build (the longest single step, and partly single-threaded: its LTO link
// and wasm-opt) runs in the background meanwhile, so its serial stretches overlap the other
// steps; its end-to-end tests follow it, beside the Rust tests.
import { browserTests, countPassed, run, runInBackground, runTee, timings } from "./lib.mjs";

const started = Date.now();
const wasm = ["--target", "wasm32-unknown-unknown"];

run("node", ["scripts/setup.mjs"]);
run("cargo", ["fmt", "--all", "--check"]);
const playgroundBuild = runInBackground("node", ["scripts/build-playground.mjs", "--check"]);

// Lints, natively and for the wasm target (the crates compile differently there).
run("cargo", ["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]);
run("cargo", ["clippy", "--workspace", "--all-targets", ...wasm, "--", "-D", "warnings"]);
// Every doc comment and intra-doc link of the workspace, for the wasm target every crate builds
// for (the dependencies' metadata is the clippy run's).
run("cargo", ["doc", "--workspace", "--no-deps", ...wasm], { env: { ...process.env, RUSTDOCFLAGS: "-D warnings" } });

// The npm package: build, JS tests, types, packing, Vite, Chromium, in the background beside
// the Rust tests below (much of it is one thread: its LTO link, wasm-opt, tsc, Vite; it builds
// with its own profile, so it never waits for their cargo lock). A suite whose script is
// missing fails (node cannot load it) instead of being skipped.
const packageTests = runInBackground("node", ["scripts/test-package.mjs"]);
// The playground's server and e2e tests, in the background too, as soon as its build is done
// (about when the Rust tests start): the e2e suite is software WebGL in Chromium, about 1.7 of
// the 2 cores here, and the Rust tests below leave gaps (links, test runs, Chromium starts).
const playgroundTests = playgroundBuild.then(async (built) => ({
  built,
  tested: await runInBackground("node", ["scripts/test-playground.mjs", "--no-build"]),
}));

// The core: unit, property, accuracy and doc tests natively (the scalar path of the batch
// lanes), then the same bodies in Chromium with SIMD128, as the npm package is built.
let passed = countPassed(await runTee("cargo", ["test", "-p", "nodrift"]));
passed += await browserTests("nodrift");
// The playground's unit tests (routes, gimbal rings, font coverage), natively.
passed += countPassed(await runTee("cargo", ["test", "-p", "nodrift-playground", "--lib", "--no-default-features", "--profile", "playground-test"]));

const packageOut = await packageTests;
process.stdout.write(`\n== the npm package's tests (ran in the background)\n${packageOut}`);
passed += countPassed(packageOut);

// The playground: its build's output (sizes against the budget), then the server and e2e tests.
const { built, tested } = await playgroundTests;
process.stdout.write(`\n== the playground's web build (ran in the background)\n${built}`);
process.stdout.write(`\n== the playground's server and e2e tests (ran in the background)\n${tested}`);
passed += countPassed(tested);

console.log("\nnpm test: wall time per step");
for (const { shown, seconds } of timings) console.log(`  ${seconds.toFixed(1).padStart(7)} s  ${shown.length > 100 ? `${shown.slice(0, 97)}...` : shown}`);
console.log(`\nnpm test: every step passed in ${((Date.now() - started) / 60000).toFixed(1)} min`);
// The one closing line for the whole run (every failure above exits before this).
console.log(`nodrift: ${passed} passed, 0 failed`);
