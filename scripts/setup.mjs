// Installs what the build and the tests need and is missing; prints what it installs.
// Fast (well under 5 s) when everything is there already.
//
//   node scripts/setup.mjs            everything `npm test` needs
//   node scripts/setup.mjs --no-browser   skip Chromium (enough for `npm start`)
import { existsSync, statSync } from "node:fs";
import { join } from "node:path";
import { chromedriver, chromium, fail, pinnedWasmBindgen, playgroundToolchain, probe, root, run } from "./lib.mjs";

const wantBrowser = !process.argv.includes("--no-browser");
const started = Date.now();

function install(what, cmd, args) {
  console.log(`setup: installing ${what}`);
  run(cmd, args);
}

// 1. The wasm target.
const targets = probe("rustup", ["target", "list", "--installed"]);
if (targets === null) fail("rustup not found: install Rust with rustup (https://rustup.rs)");
if (!targets.split("\n").includes("wasm32-unknown-unknown")) {
  install("the wasm32-unknown-unknown target", "rustup", ["target", "add", "wasm32-unknown-unknown"]);
}

// 1b. The pinned nightly (with the standard library's source) for the playground's web build.
const nightlyParts = probe("rustup", ["component", "list", "--installed", "--toolchain", playgroundToolchain]);
if (nightlyParts === null || !nightlyParts.split("\n").some((c) => c.startsWith("rust-src"))) {
  install(`Rust ${playgroundToolchain} with rust-src (the playground's web build)`, "rustup", [
    "toolchain", "install", playgroundToolchain, "--profile", "minimal", "--component", "rust-src",
  ]);
}

// 2. wasm-bindgen-cli at exactly the version of the crate (their formats must match).
const wantBindgen = pinnedWasmBindgen();
const haveBindgen = probe("wasm-bindgen", ["--version"]);
if (haveBindgen !== `wasm-bindgen ${wantBindgen}`) {
  // No --locked: one of its locked dependency versions is not served by the registry here.
  // No default features: they are a TLS stack (rustls on aws-lc, a C build) that only the test
  // runner's downloads use; it talks to the local ChromeDriver over plain HTTP. A minute less
  // of compiling on a fresh machine.
  install(`wasm-bindgen-cli ${wantBindgen} (found: ${haveBindgen ?? "none"})`, "cargo", [
    "install", "wasm-bindgen-cli", "--version", wantBindgen, "--no-default-features", "--force",
  ]);
}

// (No wasm-pack: the Rust browser tests run through that test runner; see browserTests in lib.mjs.)

// 3. Chromium and its driver, for the browser tests.
if (wantBrowser && !(existsSync(chromium) && existsSync(chromedriver))) {
  const isRoot = process.getuid?.() === 0;
  if (isRoot && probe("apt-get", ["--version"]) !== null) {
    install("chromium and chromium-driver (apt)", "apt-get", ["update", "-qq"]);
    run("apt-get", ["install", "-y", "-qq", "chromium", "chromium-driver"], {
      env: { ...process.env, DEBIAN_FRONTEND: "noninteractive" },
    });
  } else {
    fail(
      `Chromium and ChromeDriver are needed at ${chromium} and ${chromedriver} ` +
        "(or set CHROME_BIN and CHROMEDRIVER). On Debian/Ubuntu: apt-get install chromium chromium-driver",
    );
  }
}

// 4. npm dev dependencies (three, gl-matrix, vite, playwright-core, binaryen, typescript, sirv).
const marker = join(root, "node_modules", ".package-lock.json");
const lock = join(root, "package-lock.json");
if (!existsSync(marker) || (existsSync(lock) && statSync(lock).mtimeMs > statSync(marker).mtimeMs)) {
  const ci = existsSync(lock) ? "ci" : "install";
  install(`npm dependencies (npm ${ci})`, "npm", [ci, "--no-audit", "--no-fund"]);
}

console.log(`setup: ready in ${((Date.now() - started) / 1000).toFixed(1)} s`);
