// Small helpers shared by the build, test and start scripts. No npm dependencies here:
// these run before `npm install` has happened.
import { spawnSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { homedir } from "node:os";
import { delimiter, dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

export const root = dirname(dirname(fileURLToPath(import.meta.url)));

// cargo-installed tools live here; a fresh shell may not have it on PATH yet.
const cargoBin = join(process.env.CARGO_HOME ?? join(homedir(), ".cargo"), "bin");
if (!(process.env.PATH ?? "").split(delimiter).includes(cargoBin)) {
  process.env.PATH = `${cargoBin}${delimiter}${process.env.PATH ?? ""}`;
}

/** Runs a command with inherited output; exits the process when it fails. */
export function run(cmd, args, options = {}) {
  const shown = [cmd, ...args].join(" ");
  console.log(`\n$ ${shown}`);
  const result = spawnSync(cmd, args, { stdio: "inherit", cwd: root, ...options });
  if (result.error) fail(`could not start \`${shown}\`: ${result.error.message}`);
  if (result.status !== 0) fail(`\`${shown}\` failed with exit code ${result.status}`);
}

/** Runs a command and returns its output (stdout + stderr), also echoing it. */
export function runCapture(cmd, args, options = {}) {
  const shown = [cmd, ...args].join(" ");
  console.log(`\n$ ${shown}`);
  const result = spawnSync(cmd, args, { cwd: root, encoding: "utf8", maxBuffer: 256 << 20, ...options });
  if (result.error) fail(`could not start \`${shown}\`: ${result.error.message}`);
  const out = `${result.stdout ?? ""}${result.stderr ?? ""}`;
  process.stdout.write(out);
  if (result.status !== 0) fail(`\`${shown}\` failed with exit code ${result.status}`);
  return out;
}

/** Output of a command, or null when it cannot run. Quiet. */
export function probe(cmd, args) {
  const result = spawnSync(cmd, args, { encoding: "utf8" });
  if (result.error || result.status !== 0) return null;
  return `${result.stdout}${result.stderr}`.trim();
}

export function fail(message) {
  console.error(`\nerror: ${message}`);
  process.exit(1);
}

/** The wasm-bindgen version the workspace pins (Cargo.lock wins, then the `=` pin). */
export function pinnedWasmBindgen() {
  const lock = join(root, "Cargo.lock");
  if (existsSync(lock)) {
    const m = readFileSync(lock, "utf8").match(/name = "wasm-bindgen"\nversion = "([^"]+)"/);
    if (m) return m[1];
  }
  const m = readFileSync(join(root, "Cargo.toml"), "utf8").match(/wasm-bindgen = "=([^"]+)"/);
  if (!m) fail("Cargo.toml does not pin wasm-bindgen with `=`");
  return m[1];
}

/**
 * The toolchain the playground's web build uses: a pinned nightly, for three size options
 * stable Rust lacks (std rebuilt with `optimize_for_size`, panics that abort without
 * formatting a message, no `Debug` formatting code). Together they take 0.5 MB off the .wasm,
 * which is what brings it inside its size budget. Everything else builds on stable.
 */
export const playgroundToolchain = "nightly-2026-05-20";

export const chromium = process.env.CHROME_BIN ?? "/usr/bin/chromium";
export const chromedriver = process.env.CHROMEDRIVER ?? "/usr/bin/chromedriver";

/** Flags for headless Chromium on these machines (root: no sandbox; closed network). */
export const chromiumArgs = [
  "--headless=new",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-dev-shm-usage",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--disable-quic",
  "--no-first-run",
];

/** Runs a command, streaming its output live and also returning it; exits when it fails. */
export async function runTee(cmd, args, options = {}) {
  const { spawn } = await import("node:child_process");
  const shown = [cmd, ...args].join(" ");
  console.log(`\n$ ${shown}`);
  return new Promise((resolve) => {
    const child = spawn(cmd, args, { cwd: root, stdio: ["ignore", "pipe", "pipe"], ...options });
    let out = "";
    const keep = (stream, sink) => stream.on("data", (chunk) => {
      out += chunk;
      sink.write(chunk);
    });
    keep(child.stdout, process.stdout);
    keep(child.stderr, process.stderr);
    child.on("error", (e) => fail(`could not start \`${shown}\`: ${e.message}`));
    child.on("close", (code) => {
      if (code !== 0) fail(`\`${shown}\` failed with exit code ${code}`);
      resolve(out);
    });
  });
}

/** How many tests an output says passed: cargo / wasm-bindgen-test, node:test and our own lines. */
export function countPassed(out) {
  const sum = (re) => [...out.matchAll(re)].reduce((n, m) => n + Number(m[1]), 0);
  return (
    sum(/test result: ok\. (\d+) passed/g) +
    sum(/^ℹ pass (\d+)$/gm) +
    sum(/: (\d+) checks passed/g) +
    sum(/e2e: (\d+) passed, 0 failed/g)
  );
}
