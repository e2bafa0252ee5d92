// tests/twins/index.html in headless Chromium: every JS kernel against its wasm twin, bit for
// bit (used by scripts/test-package.mjs and scripts/test-twins.mjs).
import { fail, root, withChromium } from "./lib.mjs";

/** Runs `samples` inputs per kernel in Chromium; fails on a mismatch, prints the counts. */
export async function twinsInChromium(samples) {
  await withChromium(async ({ page, problems, url }) => {
    await page.goto(new URL(`/tests/twins/index.html?samples=${samples}`, url).href);
    await page.waitForFunction(() => window.__twins, null, { timeout: 60 * 60 * 1000, polling: 1000 });
    const t = await page.evaluate(() => window.__twins);
    if (t.error) fail(`twins in Chromium: ${t.error}`);
    if (t.untested.length) fail(`twins in Chromium: kernels without a twin: ${t.untested.join(", ")}`);
    for (const [name, r] of Object.entries(t.report)) {
      console.log(`  ${name.padEnd(18)} compared ${r.compared}, declined ${r.declined}, mismatches ${r.mismatchCount}`);
      if (r.mismatchCount !== 0) fail(`twins in Chromium: ${name}: ${r.mismatchCount} mismatches, first: ${JSON.stringify(r.mismatches)}`);
      if (r.compared <= samples / 4) fail(`twins in Chromium: ${name}: only ${r.compared} of ${samples} inputs took the JS path`);
    }
    if (problems.length) fail(`twins in Chromium: console errors:\n${problems.join("\n")}`);
    console.log(`twins: ${Object.keys(t.report).length} kernels, ${samples} inputs each, bit-identical to wasm in ${t.userAgent}`);
  }, { console: ["error"], serve: root });
}
