// Browser tests of the Large worlds view (a TransformTree far from the origin, plain f32 world
// matrices next to anchored ones), run by scripts/test-playground.mjs.
import { assert, clickWidget, frames, hook, open, pixelStats, shot, waitHook } from "./helpers.mjs";

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

test("worlds: at 10^7 m the f32 path is off by >= 0.1 m, the anchored one by <= 1e-4 m", async ({ page, url }) => {
  const h = await open(page, `${url}#worlds?distance=1e7&paused=1`);
  assert(h.tab === "worlds", `tab ${h.tab}`);
  assert(h.state.distance === 1e7 && h.state.paused === 1, `hash not applied: ${JSON.stringify(h.state)}`);
  assert(h.state.f32Error >= 0.1, `f32 error ${h.state.f32Error}`);
  assert(h.state.anchoredError <= 1e-4, `anchored error ${h.state.anchoredError}`);
  // What this frame draws: the anchored matrices are as good as the sampled ones.
  assert(h.state.anchoredErrorNow <= 1e-4, `anchored error this frame ${h.state.anchoredErrorNow}`);
  for (const w of ["worlds:view-f32", "worlds:view-anchored", "worlds:plot", "worlds:distance", "worlds:pause", "worlds:update-time"]) {
    assert(h.widgets[w], `widget ${w} not published`);
  }
  // Paused: the phase stands still.
  await frames(page, 3);
  assert((await hook(page)).state.phase === h.state.phase, "phase moved while paused");
  // Near the origin both paths are exact to f32's rounding of small numbers.
  await page.goto(`${url}#worlds?distance=10&paused=1`);
  const near = await waitHook(page, (x) => x.state.distance === 10, { what: "distance 10 applied" });
  assert(near.state.f32Error < 1e-4 && near.state.anchoredError < 1e-4, `errors at 10 m: ${JSON.stringify(near.state)}`);
});

test("worlds: it animates, Space pauses, the update time is measured", async ({ page, url }) => {
  await open(page, `${url}#worlds`);
  const a = await waitHook(page, (x) => x.state.updateMs > 0, { what: "an update time" });
  assert(a.state.paused === 0 && a.state.distance === 1e7, `defaults: ${JSON.stringify(a.state)}`);
  assert(a.state.updateMs < 1, `update() of six nodes took ${a.state.updateMs} ms`);
  await page.waitForTimeout(400);
  const b = await hook(page);
  assert(b.state.phase > a.state.phase, `phase did not move: ${a.state.phase} -> ${b.state.phase}`);
  await page.locator("canvas").focus();
  await page.keyboard.press("Space");
  const c = await waitHook(page, (x) => x.state.paused === 1, { what: "paused" });
  await page.waitForTimeout(300);
  assert((await hook(page)).state.phase === c.state.phase, "phase moved while paused");
  await page.waitForFunction(() => location.hash.includes("paused=1"), null, { timeout: 5000 });
});

test("worlds: a distance button moves the arm and changes the f32 picture", async ({ page, url }) => {
  await open(page, `${url}#worlds?distance=1e8&paused=1`);
  await frames(page, 3);
  const rect = (await hook(page)).widgets["worlds:view-f32"];
  const before = await shot(page);
  await clickWidget(page, "worlds:d0");
  const h = await waitHook(page, (x) => x.state.distance === 1, { what: "distance 1 m" });
  assert(h.state.f32ErrorNow < 1e-4, `f32 error at 1 m: ${h.state.f32ErrorNow}`);
  await frames(page, 3);
  const d = await pixelStats(page, await shot(page), rect, before);
  assert(d.differing > 0.002, `f32 view did not change: ${JSON.stringify(d)}`);
  await page.waitForFunction(() => /distance=1(&|$)/.test(location.hash), null, { timeout: 5000 });
});

test("worlds: key 5 and the fifth tab switch to it", async ({ page, url }) => {
  await open(page, `${url}#drift?speed=0`);
  await page.locator("canvas").focus();
  await page.keyboard.press("5");
  await waitHook(page, (h) => h.tab === "worlds", { what: "tab worlds" });
  await page.waitForFunction(() => location.hash.startsWith("#worlds"), null, { timeout: 5000 });
  await clickWidget(page, "tab:conversions");
  await waitHook(page, (h) => h.tab === "conversions", { what: "tab conversions" });
  await clickWidget(page, "tab:worlds");
  await waitHook(page, (h) => h.tab === "worlds", { what: "tab worlds by click" });
});
