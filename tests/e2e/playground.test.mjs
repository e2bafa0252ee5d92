// Browser end-to-end tests of the playground, run by scripts/test-playground.mjs.
// Each test gets a fresh page; any console error or uncaught page error fails it.
import { WIDE, assert, clickWidget, frames, hook, open, pixelStats, regionStats, shot, waitHook, widgetCenter } from "./helpers.mjs";

const TABS = ["drift", "gimbal", "interpolation", "conversions", "worlds"];
/** The main 3D viewport of each tab (a rectangle the app publishes). */
const VIEW = {
  drift: "drift:view-naive",
  gimbal: "gimbal:view",
  interpolation: "interp:view-1",
  conversions: "conv:view",
  worlds: "worlds:view-anchored",
};

export const tests = [];
const test = (name, fn, options = {}) => tests.push({ name, fn, ...options });

for (const tab of TABS) {
  test(`#${tab} loads, draws 3D and UI, no errors`, async ({ page, url }) => {
    const h = await open(page, `${url}#${tab}`);
    assert(h.tab === tab, `hook.tab is ${h.tab}, expected ${tab}`);
    assert(h.has3d, "3D renderer missing");
    assert(h.backend === "WebGL2", `backend ${h.backend}`);
    await frames(page, 5);
    const png = await shot(page);
    const rect = (await hook(page)).widgets[VIEW[tab]];
    assert(rect, `viewport ${VIEW[tab]} not published`);
    const [whole, view] = await regionStats(page, png, [null, rect]);
    assert(whole.colors > 60 && whole.nonDominant > 0.12, `page looks blank: ${JSON.stringify(whole)}`);
    // Inside the viewport: more than the flat background, i.e. meshes were drawn.
    assert(view.colors > 40 && view.nonDominant > 0.04, `3D viewport looks empty: ${JSON.stringify(view)}`);
    const title = await page.evaluate(() => document.getElementById("status").classList.contains("hidden"));
    assert(title, "loading overlay still visible");
  }, tab === "worlds" ? WIDE : {});
}

test("key press 1-4 switches tabs and the URL hash follows", async ({ page, url }) => {
  await open(page, `${url}#drift`);
  await page.locator("canvas").focus();
  const before = await shot(page);
  await page.keyboard.press("2");
  await waitHook(page, (h) => h.tab === "gimbal", { what: "tab gimbal" });
  await frames(page, 3);
  await page.waitForFunction(() => location.hash.startsWith("#gimbal"), null, { timeout: 5000 });
  const after = await shot(page);
  const d = await pixelStats(page, after, null, before);
  assert(d.differing > 0.05, `screen did not change: ${JSON.stringify(d)}`);
  await page.keyboard.press("4");
  await waitHook(page, (h) => h.tab === "conversions", { what: "tab conversions" });
});

test("clicking a tab button switches the view", async ({ page, url }) => {
  await open(page, `${url}#conversions`);
  await clickWidget(page, "tab:interpolation");
  await waitHook(page, (h) => h.tab === "interpolation", { what: "tab interpolation" });
});

test("hash parameters are applied: gimbal order and angles at lock", async ({ page, url }) => {
  const h = await open(page, `${url}#gimbal?order=XZX-ext&angles=10,0,20`);
  assert(h.state.locked === 1, `expected lock for XZX-ext with b = 0: ${JSON.stringify(h.state)}`);
  // Same page, new hash: a same-document navigation, so the old hook is still there at first;
  // wait for the app to apply the new hash instead of reading the hook at once.
  await page.goto(`${url}#gimbal?order=ZYX&angles=10,40,20`);
  await waitHook(page, (x) => x.state.locked === 0 && x.state.b === 40, { what: "the new hash applied" });
});

test("gimbal: clicking 'lock' aligns the rings, is reported, and changes the picture", async ({ page, url }) => {
  await open(page, `${url}#gimbal?order=ZYX&angles=30,40,20`);
  await frames(page, 3);
  const rect = (await hook(page)).widgets["gimbal:view"];
  const before = await shot(page);
  await clickWidget(page, "gimbal:lock");
  const h = await waitHook(page, (x) => x.state.locked === 1, { what: "gimbal lock" });
  assert(Math.abs(h.state.b - 90) < 1e-3, `b = ${h.state.b}`);
  await frames(page, 3);
  const after = await shot(page);
  const d = await pixelStats(page, after, rect, before);
  assert(d.differing > 0.01, `gimbal view did not change: ${JSON.stringify(d)}`);
  await page.waitForFunction(() => location.hash.includes("angles=30,90,20"), null, { timeout: 5000 });
});

test("gimbal: dragging the arcball turns the quaternion", async ({ page, url }) => {
  await open(page, `${url}#gimbal`);
  const before = (await hook(page)).state;
  const { x, y } = await widgetCenter(page, "gimbal:arcball");
  await page.mouse.move(x - 60, y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(x - 60 + i * 12, y + i * 4);
  await page.mouse.up();
  await frames(page, 2);
  const after = (await hook(page)).state;
  const dot = before.ballX * after.ballX + before.ballY * after.ballY + before.ballZ * after.ballZ + before.ballW * after.ballW;
  assert(Math.abs(dot) < 0.995, `quaternion barely moved: dot ${dot}`);
  const len = Math.hypot(after.ballX, after.ballY, after.ballZ, after.ballW);
  assert(Math.abs(len - 1) < 1e-5, `quaternion not unit: ${len}`);
}, WIDE);

test("drift: the simulator runs; the naive path drifts, Trs stays exact", async ({ page, url }) => {
  await open(page, `${url}#drift?speed=10000`);
  const h = await waitHook(page, (x) => x.framesSimulated >= 50_000, { what: "50k simulated frames", timeout: 60_000 });
  assert(h.state.naiveMaxError > 1e-5, `naive did not drift: ${h.state.naiveMaxError}`);
  assert(h.state.trsMaxError === 0, `trs drifted: ${h.state.trsMaxError}`);
});

test("drift: fast-forward 1M frames with a progress bar, UI stays responsive", async ({ page, url }) => {
  await open(page, `${url}#drift?speed=0`);
  const start = await hook(page);
  await clickWidget(page, "drift:ff1m");
  const mid = await waitHook(page, (x) => x.state.fastForward !== undefined, { what: "fast-forward to start" });
  assert(mid.widgets["drift:progress"], "no progress bar");
  const done = await waitHook(page, (x) => x.framesSimulated >= start.framesSimulated + 1_000_000, {
    what: "1M frames", timeout: 120_000,
  });
  // The app kept drawing while it simulated (chunks per frame, not one long block).
  assert(done.frames - mid.frames >= 10, `only ${done.frames - mid.frames} frames drawn during fast-forward`);
  assert(done.worstFrameMs < 1000, `a frame took ${done.worstFrameMs} ms`);
});

test("drift: the exaggerate checkbox is applied and shared in the hash", async ({ page, url }) => {
  await open(page, `${url}#drift?speed=0`);
  await clickWidget(page, "drift:exaggerate");
  await waitHook(page, (x) => x.state.exaggerate === 1, { what: "exaggerate on" });
  await page.waitForFunction(() => location.hash.includes("bits="), null, { timeout: 5000 });
});

test("interpolation: space pauses and t moves while playing", async ({ page, url }) => {
  await open(page, `${url}#interpolation`);
  const a = await hook(page);
  await page.waitForTimeout(400);
  const b = await hook(page);
  assert(b.state.playing === 1 && b.state.t !== a.state.t, `t did not move: ${a.state.t} -> ${b.state.t}`);
  assert(Math.abs(b.state.slerpLength - b.state.geodesic) < 1e-3, "slerp path is not the geodesic");
  assert(b.state.eulerLength > b.state.geodesic, "Euler lerp path not longer than the geodesic");
  await page.locator("canvas").focus();
  await page.keyboard.press("Space");
  const c = await waitHook(page, (x) => x.state.playing === 0, { what: "paused" });
  await page.waitForTimeout(300);
  const d = await hook(page);
  assert(c.state.t === d.state.t, "t moved while paused");
});

test("interpolation: the 'long way round' preset changes what is drawn", async ({ page, url }) => {
  await open(page, `${url}#interpolation?t=0.5`);
  await frames(page, 3);
  const rect = (await hook(page)).widgets["interp:view-0"];
  const before = await shot(page);
  await clickWidget(page, "interp:preset-long");
  const h = await waitHook(page, (x) => x.state.keys === 2, { what: "two keys" });
  assert(h.state.eulerLength > 5 && h.state.geodesic < 0.4, `lengths ${JSON.stringify(h.state)}`);
  await frames(page, 3);
  const d = await pixelStats(page, await shot(page), rect, before);
  assert(d.differing > 0.01, `Euler view did not change: ${JSON.stringify(d)}`);
});

test("conversions: typing a quaternion updates everything", async ({ page, url }) => {
  await open(page, `${url}#conversions`);
  await clickWidget(page, "conv:paste");
  await page.keyboard.type("0, 0, 0.7071068, 0.7071068");
  await page.keyboard.press("Enter");
  const h = await waitHook(page, (x) => x.state.mode === 0 && Math.abs(x.state.qz - Math.SQRT1_2) < 1e-6, {
    what: "quaternion input applied",
  });
  assert(h.state.valid === 1, "invalid");
  await page.waitForFunction(() => location.hash.includes("input=quat"), null, { timeout: 5000 });
});

test("loading indicator is shown while the wasm downloads", async ({ page, url }) => {
  await page.route("**/*.wasm", async (route) => {
    await new Promise((r) => setTimeout(r, 1500));
    await route.continue();
  });
  await page.goto(`${url}#drift`);
  await page.waitForTimeout(400);
  const text = await page.locator("#status").innerText();
  assert(/Loading|Downloading/.test(text), `no loading indicator: ${text}`);
  await waitHook(page, (h) => h.frames > 2, { timeout: 60_000, what: "start after slow download" });
});

test("without WebGL2 (and WebGPU) the page says so instead of a blank canvas", async ({ page, url }) => {
  await page.addInitScript(() => {
    Object.defineProperty(navigator, "gpu", { value: undefined });
    const orig = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
      return kind === "webgl2" || kind === "webgpu" ? null : orig.call(this, kind, ...rest);
    };
  });
  await page.goto(`${url}#drift`);
  await page.waitForFunction(() => window.__nodriftError, null, { timeout: 10_000 });
  const text = await page.locator("#status").innerText();
  assert(/No WebGL2/.test(text), `message: ${text}`);
});
