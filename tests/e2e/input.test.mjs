// One set of input checks and the exports (issue 13, items 4 and 5): hostile links and typed
// values end inside the widgets' limits and write links that reload to the same state; a link
// opened on an open page gives what a fresh load gives; copy buttons and CSV downloads.
import { readFileSync } from "node:fs";
import { WIDE, assert, clickWidget, frames, hook, open, waitHook } from "./helpers.mjs";

export const tests = [];
const f32 = Math.fround;
const test = (name, fn, options = {}) => tests.push({ name, fn, ...options });

/** The state keys that say what each view shows (what a reload must give back). */
const KEYS = {
  drift: ["scaleX", "scaleY", "scaleZ", "deg", "axisX", "axisY", "axisZ", "exaggerate", "stale"],
  interpolation: ["keys", "keyMaxAbs", "geodesic", "eulerLength"],
  conversions: ["mode", "valid", "stale", "qx", "qy", "qz", "qw", "tx", "ty", "tz"],
  gimbal: ["a", "b", "c", "locked", "ballX", "ballW"],
  worlds: ["distance"],
};

/** Each link, and what must hold of the state it opens (inside the widgets' limits). */
const HOSTILE = [
  ["#drift?scale=-5&deg=-1&speed=0", (s) => s.scaleX === f32(0.001) && s.deg === f32(0.001)],
  ["#drift?scale=1e30&deg=1e30&speed=0", (s) => s.scaleX === 1000 && s.deg === 10],
  ["#drift?scale=1e-30&speed=0", (s) => s.scaleX === f32(0.001)],
  ["#drift?scale=NaN&deg=inf&axis=-inf,0,1&speed=0", (s) => Math.abs(s.scaleX - 1.7) < 1e-6 && s.axisX === 1],
  ["#drift?axis=0,0,0&speed=0", (s) => s.stale === 1],
  ["#interpolation?k0=-inf,0,0&k1=3e38,0,0", (s) => s.keys === 3 && s.notes >= 1],
  ["#interpolation?k0=3e38,0,0&k1=-1e30,0,0&t=0.5", (s) => s.keys === 2 && s.keyMaxAbs === 720],
  ["#conversions?input=quat&q=NaN,0,0,1", (s) => s.valid === 1 && s.notes === 1],
  ["#conversions?input=matrix&m=1e-7,0,0,0,1e-7,0,0,0,1e-7", (s) => s.valid === 1 && s.mode === 3],
  ["#conversions?input=matrix&m=-1,0,0,0,1,0,0,0,1&t=1,2,3", (s) => s.valid === 0 && s.stale === 1 && s.tx === 1],
  ["#conversions?input=euler&angles=1e30,0,-1e30", (s) => s.valid === 1],
  ["#gimbal?order=ZYX&angles=1e30,-1e30,7", (s) => s.a === 180 && s.b === -90 && s.c === 7],
  ["#gimbal?order=ZYX&angles=1e30,-1e30,NaN", (s) => s.a === 30 && s.b === 60 && s.c === 20],
  ["#worlds?distance=1e30&paused=1", (s) => s.distance === 1e8],
  ["#worlds?distance=31622.776601683792&paused=1", (s) => s.distance === 31622.776601683792],
];

/**
 * The canonical hash for `prefix`, once the app has written it: the hook carries `hash` only
 * while the URL holds the canonical link of what is shown (a change is written within 0.3 s).
 */
async function settledHash(page, prefix) {
  const h = await waitHook(page, (x) => x.hash?.startsWith(prefix), { what: `the canonical ${prefix} hash written` });
  const address = await page.evaluate(() => location.hash);
  assert(address === h.hash, `the hook says ${h.hash} is written, the address has ${address}`);
  return address;
}

function pick(state, keys) {
  return Object.fromEntries(keys.map((k) => [k, state[k]]));
}

/** A fresh load of `hash` (not a same-document navigation): its state and canonical hash. */
async function freshLoad(page, url, hash) {
  await page.goto("about:blank");
  // Two frames: the state comes from the link before the first; settledHash waits for the rest.
  await open(page, `${url}${hash}`, { minFrames: 2 });
  const view = hash.slice(1).split("?")[0];
  const canonical = await settledHash(page, `#${view}`);
  return { canonical, state: pick((await hook(page)).state, KEYS[view]), full: (await hook(page)).state };
}

test("input: hostile links land inside the widgets' limits and write links that reload the same", async ({ page, url }) => {
  // 30 fresh loads, on the default page size (the state does not depend on it).
  for (const [hash, inside] of HOSTILE) {
    const first = await freshLoad(page, url, hash);
    assert(inside(first.full), `${hash}: state outside the limits: ${JSON.stringify(first.full)}`);
    assert(!/inf|nan/i.test(first.canonical), `${hash} wrote ${first.canonical}`);
    // No number wider than a field: the 39-digit label is gone.
    const widest = Math.max(...first.canonical.split(/[?&=,]/).map((x) => x.length));
    assert(widest <= 20, `${hash} wrote a ${widest}-character value: ${first.canonical}`);
    const again = await freshLoad(page, url, first.canonical);
    assert(again.canonical === first.canonical, `${hash}: ${first.canonical} reloads as ${again.canonical}`);
    assert(
      JSON.stringify(again.state) === JSON.stringify(first.state),
      `${hash}: reload differs: ${JSON.stringify(first.state)} vs ${JSON.stringify(again.state)}`,
    );
  }
});

test("input: a link opened on an open page gives exactly what a fresh load gives", async ({ page, url }) => {
  for (const [before, link] of [
    ["#drift?scale=3&deg=2&bits=8&axis=0,1,0&speed=0", "#drift?deg=1&speed=0"],
    ["#interpolation?order=XYZ&k0=1,2,3&k1=4,5,6&t=0.5", "#interpolation?k0=9,9,9&k1=8,8,8"],
    ["#conversions?input=matrix&m=0,1,0,-1,0,0,0,0,1&t=1,2,3", "#conversions?input=matrix"],
  ]) {
    const fresh = await freshLoad(page, url, link);
    await page.goto("about:blank");
    await open(page, `${url}${before}`);
    await settledHash(page, before.split("?")[0]);
    // Same document, new hash: the app sees it change.
    await page.goto(`${url}${link}`);
    const view = link.slice(1).split("?")[0];
    await waitHook(page, (h) => JSON.stringify(pick(h.state, KEYS[view])) === JSON.stringify(fresh.state), {
      what: `${link} on an open page as a fresh load: ${JSON.stringify(fresh.state)}`,
    });
    const canonical = await settledHash(page, `#${view}`);
    assert(canonical === fresh.canonical, `${before} then ${link}: ${canonical}, fresh: ${fresh.canonical}`);
  }
});

/** Clicks a drag value, replaces its text with `text` and presses Enter. */
async function typeInto(page, widget, text) {
  await clickWidget(page, widget);
  await frames(page, 2);
  await page.keyboard.press("Control+A");
  await page.keyboard.type(text);
  await page.keyboard.press("Enter");
  await frames(page, 3);
}

test("input: typed values are refused when not finite and held inside the field's limits", async ({ page, url }) => {
  await open(page, `${url}#drift?speed=0`);
  await typeInto(page, "drift:axis-0", "inf");
  let h = await hook(page);
  assert(h.state.axisX === 1, `inf typed into the axis: ${h.state.axisX}`);
  // egui parses the text at every keystroke: "5", "5e", "5e3", "5e30"; 5e3 and 5e30 are
  // outside the limit and move to it (a refusal would leave 5).
  await typeInto(page, "drift:axis-0", "5e30");
  h = await waitHook(page, (x) => x.state.axisX === 1000, { what: "axis x held at its limit 1000" });
  const hash = await settledHash(page, "#drift");
  assert(hash.includes("axis=1000,2,3"), hash);

  await page.goto("about:blank");
  await open(page, `${url}#conversions?input=quat&q=0,0,0.6,0.8`);
  await typeInto(page, "conv:qx", "NaN");
  h = await hook(page);
  assert(h.state.valid === 1 && Math.abs(h.state.qw - 0.8) < 1e-6, `NaN typed: ${JSON.stringify(h.state)}`);
  const q = await settledHash(page, "#conversions");
  assert(q.includes("q=0,0,0.6,0.8"), q);
});

test("input: the paste box refuses NaN at the field; 9 and 16 numbers of a mirror both grey the outputs", async ({ page, url }) => {
  await open(page, `${url}#conversions?input=quat&q=0,0,0.6,0.8`);
  // A paste arrives as one insertion, not as keystrokes.
  const paste = async (text) => {
    await clickWidget(page, "conv:paste");
    await page.keyboard.press("Control+A");
    await page.keyboard.insertText(text);
    await page.keyboard.press("Enter");
    await frames(page, 3);
    return hook(page);
  };
  let h = await paste("NaN, 0, 0, 1");
  assert(h.state.pasteError === 1 && h.state.valid === 1 && h.state.stale === 0, `NaN: ${JSON.stringify(h.state)}`);
  let hash = await settledHash(page, "#conversions");
  assert(!/inf|nan/i.test(hash) && hash.includes("q=0,0,0.6,0.8"), hash);

  for (const mirror of ["-1 0 0  0 1 0  0 0 1", "-1 0 0 0  0 1 0 0  0 0 1 0  4 5 6 1"]) {
    await paste("0, 0, 0.6, 0.8");
    h = await paste(mirror);
    assert(h.state.pasteError === 0 && h.state.mode === 3, `${mirror}: ${JSON.stringify(h.state)}`);
    assert(h.state.valid === 0 && h.state.stale === 1, `${mirror} not stale: ${JSON.stringify(h.state)}`);
    // The outputs keep the last valid rotation and the 3D view is still there.
    assert(Math.abs(h.state.qz - 0.6) < 1e-6 && h.widgets["conv:view"], `${mirror}: ${JSON.stringify(h.state)}`);
  }
  assert(h.state.tx === 4 && h.state.tz === 6, `the 4x4's translation: ${JSON.stringify(h.state)}`);
  hash = await settledHash(page, "#conversions");
  assert(hash.includes("t=4,5,6"), hash);
});

test("export: copy buttons write full precision to the clipboard; copy link; CSV download", async ({ page, url }) => {
  await page.context().grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(url).origin });
  await open(page, `${url}#conversions?input=matrix&m=0,-1,0,1,0,0,0,0,1&t=1e-7,2.5,-3`);
  const clipboard = () => page.evaluate(() => navigator.clipboard.readText());

  await clickWidget(page, "conv:copy-quat");
  let h = await waitHook(page, (x) => x.lastCopy?.startsWith("["), { what: "quaternion copied" });
  // Full precision: each number reads back to the f32 the app holds (which the hook shows).
  const q = JSON.parse(h.lastCopy);
  assert(["qx", "qy", "qz", "qw"].every((k, i) => f32(q[i]) === h.state[k]), `quaternion ${h.lastCopy} vs ${JSON.stringify(h.state)}`);
  assert(Math.abs(q[2] - Math.SQRT1_2) < 1e-7 && h.lastCopy.length < 40, `quaternion: ${h.lastCopy}`);
  assert((await clipboard()) === h.lastCopy, `clipboard: ${await clipboard()}`);

  await clickWidget(page, "conv:copy-mat4");
  h = await waitHook(page, (x) => x.lastCopy?.split(",").length === 16, { what: "matrix copied" });
  const m = JSON.parse(h.lastCopy);
  assert(m[12] === 1e-7 && m[13] === 2.5 && m[14] === -3 && m[15] === 1, `translation in the copy: ${h.lastCopy}`);
  assert((await clipboard()) === h.lastCopy, "clipboard has the matrix");

  await clickWidget(page, "conv:copy-euler-deg");
  h = await waitHook(page, (x) => x.lastCopy?.endsWith("degrees"), { what: "Euler copied" });
  const e = JSON.parse(h.lastCopy.replace(/^ZYX /, "").replace(/ degrees$/, ""));
  assert(Math.abs(e[0] - 90) < 1e-4 && Math.abs(e[1]) < 1e-4 && Math.abs(e[2]) < 1e-4, `Euler: ${h.lastCopy}`);

  await settledHash(page, "#conversions");
  await clickWidget(page, "copy-link");
  h = await waitHook(page, (x) => x.lastCopy?.startsWith("http"), { what: "link copied" });
  assert(h.lastCopy === (await page.evaluate(() => location.href)), `link ${h.lastCopy}`);
  assert((await clipboard()) === h.lastCopy, "clipboard has the link");

  await page.goto("about:blank");
  await open(page, `${url}#drift?speed=10000`);
  await waitHook(page, (x) => x.framesSimulated >= 20_000, { what: "20k frames" });
  const [download] = await Promise.all([page.waitForEvent("download"), clickWidget(page, "drift:download-curves")]);
  assert(download.suggestedFilename() === "nodrift-drift-curves.csv", download.suggestedFilename());
  const csv = readFileSync(await download.path(), "utf8").trim().split("\n");
  assert(csv[0] === "strategy,frame,relative_scale_error,orthogonality_error", csv[0]);
  const naive = csv.filter((r) => r.startsWith("naive")).map((r) => Number(r.split(",")[2]));
  assert(naive.length > 10 && Math.max(...naive) > 1e-5, `naive rows: ${naive.length}, max ${Math.max(...naive)}`);
  await clickWidget(page, "drift:copy-curves");
  h = await waitHook(page, (x) => x.lastCopy?.startsWith("strategy,"), { what: "CSV copied" });
  assert((await clipboard()).startsWith("strategy,frame"), "clipboard has the CSV");
}, WIDE);
