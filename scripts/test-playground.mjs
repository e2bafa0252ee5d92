// The playground's browser end-to-end tests (part of `npm test`):
// build the playground (release), test the static server over HTTP (node --test tests/serve/),
// serve web/ on a free port, drive the system Chromium with playwright-core through
// tests/e2e/*.test.mjs, and print "N passed, N failed".
//
//   node scripts/test-playground.mjs              build, then test
//   node scripts/test-playground.mjs --no-build   test what is in web/pkg/
//   node scripts/test-playground.mjs gimbal       only tests whose name contains "gimbal"
import { readdirSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { fail, launchChromium, root, runCapture, withPage } from "./lib.mjs";
import { buildPlayground, servedWasm } from "./build-playground.mjs";
import { serve } from "./serve.mjs";

const args = process.argv.slice(2);
// The page size of a test that does not ask for one (`viewport` in its entry): small, since
// software WebGL's cost per frame grows with the pixels (960x600 is above the 900 px width where
// the controls move below the views).
const VIEWPORT = { width: 960, height: 600 };
const filter = args.find((a) => !a.startsWith("--"));
if (!args.includes("--no-build")) buildPlayground({ check: true });
if (!servedWasm()) fail("web/pkg has no build: run without --no-build");

// The server itself (brotli/gzip/identity, ETags and 304s, Cache-Control, MIME types, refused
// paths), and the build's precompressed files; its "ℹ pass N" line counts in npm test's total.
if (!filter || filter.includes("serv")) {
  runCapture("node", ["--test", "--test-reporter=spec", join("tests", "serve", "serve.test.mjs")]);
}

const { server, url } = await serve(join(root, "web"), 0);

const dir = join(root, "tests", "e2e");
const tests = [];
for (const file of readdirSync(dir).filter((f) => f.endsWith(".test.mjs")).sort()) {
  const mod = await import(pathToFileURL(join(dir, file)).href);
  for (const t of mod.tests) tests.push({ ...t, file });
}

let passed = 0;
let failed = 0;
const failures = [];
// One browser, a context of its own per test (its own cache, storage and permissions, as a
// fresh browser has): the suite took 193 s here with a browser per test, 167 and 184 s with
// one. A test that crashes the browser (software WebGL has, with many pages) fails, and the
// next test gets a new one.
let browser = null;
for (const t of tests) {
  if (filter && !t.name.includes(filter)) continue;
  const started = Date.now();
  try {
    if (!browser?.isConnected()) browser = await launchChromium();
    await withPage(browser, async ({ page, problems }) => {
      await t.fn({ page, url, browser });
      const panic = await page.evaluate(() => (typeof window.__nodriftPanic === "function" ? window.__nodriftPanic() : null));
      if (panic) throw new Error(`panic: ${panic}`);
      if (problems.length) throw new Error(`errors in the page:\n    ${problems.join("\n    ")}`);
    }, { viewport: t.viewport ?? VIEWPORT });
    passed++;
    console.log(`  ok    ${t.name} (${((Date.now() - started) / 1000).toFixed(1)} s)`);
  } catch (e) {
    failed++;
    failures.push(t.name);
    console.log(`  FAIL  ${t.name}\n        ${String(e?.message ?? e).split("\n").join("\n        ")}`);
  }
}
await browser?.close().catch(() => {});
server.close();

console.log(`\nplayground e2e: ${passed} passed, ${failed} failed`);
if (failed > 0) {
  console.log(`failed: ${failures.join("; ")}`);
  process.exit(1);
}
if (passed === 0) fail("no playground test ran");
