// Measures the playground's frame time in headless Chromium (software WebGL2 on SwiftShader
// here, no GPU): for each view, the app's own readout (window.__nodrift: CPU time per frame
// and the smoothed interval) and frames drawn per second of wall time, while the view
// animates (drift running, interpolation playing, gimbal sweeping) or, for the static
// conversions view, while the mouse moves over it (every move repaints).
//
//   node scripts/frametime.mjs [--no-build] [--seconds 5] [--size 1280x800]
import { join } from "node:path";
import { root, withChromium } from "./lib.mjs";
import { buildPlayground } from "./build-playground.mjs";
import { serve } from "./serve.mjs";

const arg = (name, dflt) => {
  const i = process.argv.indexOf(name);
  return i >= 0 ? process.argv[i + 1] : dflt;
};
const seconds = Number(arg("--seconds", "5"));
const [width, height] = arg("--size", "1280x800").split("x").map(Number);
if (!process.argv.includes("--no-build")) buildPlayground();

const { server, url } = await serve(join(root, "web"), 0);

const views = [
  { tab: "drift", hash: "#drift?speed=100" },
  { tab: "gimbal", hash: "#gimbal", click: "gimbal:animate" },
  { tab: "interpolation", hash: "#interpolation" },
  { tab: "conversions", hash: "#conversions", wiggle: true },
];
const rows = [];
for (const v of views) {
  await withChromium(async ({ page, problems }) => {
    await page.goto(`${url}${v.hash}`);
    await page.waitForFunction(() => window.__nodrift?.frames >= 3, null, { timeout: 60_000, polling: 200 }).catch(async (e) => {
      const status = await page.evaluate(() => document.getElementById("status")?.innerText);
      throw new Error(`${v.tab}: the app did not start (${status}): ${e.message}`);
    });
    if (v.click) {
      const h = await page.evaluate(() => window.__nodrift);
      const r = h.widgets[v.click];
      await page.mouse.click(r[0] + r[2] / 2, r[1] + r[3] / 2);
    }
    await page.waitForTimeout(1500);
    const sample = () => page.evaluate(() => ({ ...window.__nodrift, now: performance.now() }));
    const a = await sample();
    const cpu = [];
    const end = Date.now() + seconds * 1000;
    let x = 0;
    while (Date.now() < end) {
      if (v.wiggle) await page.mouse.move(700 + (x++ % 40) * 5, 400);
      await page.waitForTimeout(v.wiggle ? 16 : 250);
      cpu.push((await sample()).cpuMs);
    }
    const b = await sample();
    const fps = ((b.frames - a.frames) * 1000) / (b.now - a.now);
    rows.push({
      view: v.tab,
      backend: b.backend,
      fps: fps.toFixed(1),
      "interval ms (mean)": (1000 / fps).toFixed(1),
      "app interval ms (smoothed)": b.frameMs.toFixed(1),
      "worst ms (last 120)": b.worstFrameMs.toFixed(1),
      "CPU ms/frame": (cpu.reduce((s, c) => s + c, 0) / cpu.length).toFixed(1),
    });
    for (const p of problems) console.log(`${v.tab}: ${p}`);
  }, { viewport: { width, height } });
}
server.close();
console.log(`\nframe time, headless Chromium ${width}x${height}, ${seconds} s per view:`);
console.table(rows);
