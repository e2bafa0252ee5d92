// Regenerates the README's screenshots of the five views into docs/screenshots/*.png,
// from a release build in headless Chromium (software WebGL2 here).
//
//   node scripts/screenshots.mjs             build, then shoot
//   node scripts/screenshots.mjs --no-build  shoot what is in web/pkg/
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { root, withChromium } from "./lib.mjs";
import { buildPlayground } from "./build-playground.mjs";
import { serve } from "./serve.mjs";

if (!process.argv.includes("--no-build")) buildPlayground();
const { server, url } = await serve(join(root, "web"), 0);
const out = join(root, "docs", "screenshots");
mkdirSync(out, { recursive: true });

const shots = [
  // The naive path after 200k frames, next to the seed's table.
  { name: "drift", hash: "#drift?speed=10000", until: (h) => h.framesSimulated >= 200_000, pause: "Space" },
  // At the singularity: rings 1 and 3 aligned, the lost axis shown.
  { name: "gimbal", hash: "#gimbal?order=ZYX&angles=30,90,20" },
  { name: "interpolation", hash: "#interpolation?t=0.62" },
  { name: "conversions", hash: "#conversions?input=euler&order=ZYX&angles=30,45,60" },
  // 10^7 m from the origin, animating: the plain f32 arm off its ghost by up to a metre.
  { name: "worlds", hash: "#worlds?distance=1e7" },
];

for (const s of shots) {
  await withChromium(async ({ page }) => {
    await page.goto(`${url}${s.hash}`);
    const deadline = Date.now() + 120_000;
    for (;;) {
      const h = await page.evaluate(() => window.__nodrift ?? null);
      if (h && h.frames > 10 && (!s.until || s.until(h))) break;
      if (Date.now() > deadline) throw new Error(`${s.name}: app did not get ready`);
      // A view that does not animate repaints on input only: nudge the mouse in a corner.
      await page.mouse.move(1270 - (Date.now() % 2), 790);
      await page.waitForTimeout(200);
    }
    if (s.pause) {
      await page.locator("canvas").focus();
      await page.keyboard.press(s.pause);
    }
    await page.mouse.move(1270, 790);
    await page.waitForTimeout(600);
    const file = join(out, `${s.name}.png`);
    await page.screenshot({ path: file, type: "png" });
    console.log(`wrote ${file}`);
  });
}
server.close();
