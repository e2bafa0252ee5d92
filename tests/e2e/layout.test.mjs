// Browser tests of the playground's layout at a phone's, a small window's, a laptop's and a
// desktop's size (issue 13): tabs on screen and apart, the main 3D view or plot at least
// 300 px wide and drawn, touch drags, links, typed values. Run by scripts/test-playground.mjs.
// Screenshots of every view at every size go to target/e2e-screens/ (for looking at).
import { mkdirSync, writeFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { assert, clickWidget, frames, hook, open, regionStats, shot, waitHook, widgetCenter } from "./helpers.mjs";

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const SIZES = [[390, 844], [800, 600], [1280, 800], [1920, 1080]];
/** The main 3D view of each tab (a rectangle the app publishes). */
const MAIN = {
  drift: "drift:view-naive",
  gimbal: "gimbal:view",
  interpolation: "interp:view-0",
  conversions: "conv:view",
  worlds: "worlds:view-f32",
};
const TABS = Object.keys(MAIN);
/** The top bar's other widgets, which no tab may sit under. */
const TOP = ["top:title", "top:readme", "top:npm", "top:controls", "top:stats"];
const screens = fileURLToPath(new URL("../../target/e2e-screens/", import.meta.url));

const overlap = (a, b) => a[0] < b[0] + b[2] - 0.5 && b[0] < a[0] + a[2] - 0.5 && a[1] < b[1] + b[3] - 0.5 && b[1] < a[1] + a[3] - 0.5;
const inside = (r, w, h) => r[0] >= 0 && r[1] >= 0 && r[0] + r[2] <= w + 0.5 && r[1] + r[3] <= h + 0.5;
const fmt = (r) => `[${r.map((v) => Math.round(v)).join(", ")}]`;

/** Goes to `#tab` (the first time a load, then a same-document hash change) and waits for it. */
async function show(page, url, tab, first) {
  if (first) await open(page, `${url}#${tab}`);
  else await page.goto(`${url}#${tab}`);
  await waitHook(page, (h) => h.tab === tab && h.widgets[MAIN[tab]], { what: `tab ${tab}` });
  await frames(page, 4);
  return hook(page);
}

for (const [w, h] of SIZES) {
  test(`layout ${w}x${h}: tabs on screen and apart, every view's main 3D view wide enough (>= 300 px when narrow) and drawn`, async ({ page, url }) => {
    await page.setViewportSize({ width: w, height: h });
    mkdirSync(screens, { recursive: true });
    for (const [i, tab] of TABS.entries()) {
      const hk = await show(page, url, tab, i === 0);
      const tabs = TABS.map((t) => [t, hk.widgets[`tab:${t}`]]);
      for (const [t, r] of tabs) {
        assert(r, `${tab}: tab ${t} not published`);
        assert(inside(r, w, h), `${tab}: tab ${t} ${fmt(r)} is not on the ${w}x${h} screen`);
        // Touch targets on a narrow screen.
        if (w < 900) assert(r[3] >= 28, `${tab}: tab ${t} is ${r[3]} px high`);
      }
      const others = TOP.filter((k) => hk.widgets[k]).map((k) => [k, hk.widgets[k]]);
      for (const [a, ra] of tabs) {
        for (const [b, rb] of [...tabs, ...others]) {
          if (a !== b) assert(!overlap(ra, rb), `${tab}: tab ${a} ${fmt(ra)} overlaps ${b} ${fmt(rb)}`);
        }
      }
      for (const [a, ra] of others) assert(inside(ra, w, h), `${tab}: ${a} ${fmt(ra)} is off screen`);
      // On a narrow screen the controls are under the view, and the button to hide them is there.
      if (w < 900) {
        assert(hk.widgets["top:controls"] && hk.widgets["layout:controls"], `${tab}: no controls panel at the bottom`);
      } else {
        assert(!hk.widgets["top:controls"], `${tab}: a controls button on a wide screen`);
      }
      const main = hk.widgets[MAIN[tab]];
      // Issue 13's target on a phone; wider screens show the four interpolation views in a row.
      const least = w < 900 ? 300 : 200;
      assert(main[2] >= least, `${tab}: the main view is ${main[2]} px wide`);
      assert(main[0] >= 0 && main[0] + main[2] <= w + 0.5, `${tab}: the main view ${fmt(main)} is wider than the screen`);
      // Its visible part is at least a third of it, and above the controls panel.
      const bottom = Math.min(h, hk.widgets["layout:controls"]?.[1] ?? h);
      const visible = [main[0], Math.max(main[1], 0), main[2], Math.min(main[1] + main[3], bottom) - Math.max(main[1], 0)];
      assert(visible[3] >= Math.min(main[3], 300) / 3, `${tab}: only ${visible[3]} px of the main view ${fmt(main)} show`);
      const png = await shot(page);
      writeFileSync(`${screens}${tab}-${w}x${h}.png`, png);
      const [whole, view] = await regionStats(page, png, [null, visible]);
      assert(whole.colors > 60 && whole.nonDominant > 0.12, `${tab}: page looks blank: ${JSON.stringify(whole)}`);
      assert(view.colors > 40 && view.nonDominant > 0.04, `${tab}: main view looks empty: ${JSON.stringify(view)}`);
    }
  });
}

/** A one-finger drag from (x0, y0) by (dx, dy), as touch events (Chromium's input domain). */
async function touchDrag(page, x0, y0, dx, dy) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Emulation.setTouchEmulationEnabled", { enabled: true, maxTouchPoints: 2 });
  const at = (k) => [{ x: x0 + (dx * k) / 10, y: y0 + (dy * k) / 10, id: 1 }];
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: at(0) });
  for (let k = 1; k <= 10; k++) {
    await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: at(k) });
    await page.waitForTimeout(30);
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await cdp.detach();
}

async function touchTap(page, x, y) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Emulation.setTouchEmulationEnabled", { enabled: true, maxTouchPoints: 2 });
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x, y, id: 1 }] });
  await page.waitForTimeout(60);
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await cdp.detach();
}

test("layout 390x844: a finger orbits the gimbal, hides the controls and turns the arcball", async ({ page, url }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  const before = (await open(page, `${url}#gimbal`)).state;
  const view = await widgetCenter(page, "gimbal:view");
  await touchDrag(page, view.x - 60, view.y, 120, 0);
  const orbited = await waitHook(page, (x) => Math.abs(x.state.orbitYaw - before.orbitYaw) > 0.3, { what: "the orbit to turn" });
  // Tapping "Controls" hides the panel at the bottom: the arcball view below comes up.
  const button = await widgetCenter(page, "top:controls");
  await touchTap(page, button.x, button.y);
  const open2 = await waitHook(page, (x) => !x.widgets["layout:controls"], { what: "the controls to hide" });
  const r = open2.widgets["gimbal:arcball"];
  const box = await page.locator("canvas").boundingBox();
  // The middle of the arcball's visible part.
  const y = box.y + (Math.max(r[1], 0) + Math.min(r[1] + r[3], 844)) / 2;
  await touchDrag(page, box.x + r[0] + r[2] / 2 - 80, y, 160, 40);
  const after = (await waitHook(page, (x) => x.state.ballW !== orbited.state.ballW, { what: "the arcball to turn" })).state;
  const dot = before.ballX * after.ballX + before.ballY * after.ballY + before.ballZ * after.ballZ + before.ballW * after.ballW;
  assert(Math.abs(dot) < 0.995, `quaternion barely moved: dot ${dot}`);
  assert(Math.abs(Math.hypot(after.ballX, after.ballY, after.ballZ, after.ballW) - 1) < 1e-5, "quaternion not unit");
});

test("gimbal: typing 89.9 into b gives just off lock (no 0.5-degree step)", async ({ page, url }) => {
  await open(page, `${url}#gimbal?order=ZYX&angles=30,40,20`);
  const { rect } = await widgetCenter(page, "gimbal:slider-b");
  const box = await page.locator("canvas").boundingBox();
  // The slider's number box sits right of its rail (egui: 100 px, then the item spacing).
  await page.mouse.click(box.x + rect[0] + 100 + 8 + 14, box.y + rect[1] + rect[3] / 2);
  await frames(page, 2);
  await page.keyboard.press("Control+A");
  await page.keyboard.type("89.9");
  await page.keyboard.press("Enter");
  const h = await waitHook(page, (x) => Math.abs(x.state.b - 89.9) < 1e-4, { what: "b = 89.9" });
  assert(h.state.locked === 0, "89.9 is reported as locked");
  assert(Math.abs(h.state.lockDistance - (0.1 * Math.PI) / 180) < 1e-5, `lock distance ${h.state.lockDistance}`);
});

test("the top bar links open the README and the npm package in a new tab", async ({ page, url }) => {
  // No network here: answer for the two sites.
  await page.context().route(/^https:\/\/(github\.com|www\.npmjs\.com)\//, (r) => r.fulfill({ body: "ok", contentType: "text/plain" }));
  await open(page, `${url}#drift?speed=0`);
  for (const [widget, expected] of [["top:readme", /^https:\/\/github\.com\/nodrift\/nodrift#readme$/], ["top:npm", /^https:\/\/www\.npmjs\.com\/package\/nodrift$/]]) {
    const [popup] = await Promise.all([page.waitForEvent("popup"), clickWidget(page, widget)]);
    await popup.waitForLoadState();
    assert(expected.test(popup.url()), `${widget} opened ${popup.url()}`);
    await popup.close();
  }
  // The playground kept its state.
  assert((await hook(page)).tab === "drift", "the playground navigated away");
});
