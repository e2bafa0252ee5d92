// How the playground is served, seen from the browser (run by scripts/test-playground.mjs):
// a compressed first load whose loading bar never passes 100 %, the bytes a first visit costs,
// and a reload that does not download the .wasm again.
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { pkgDir } from "../../scripts/build-playground.mjs";
import { serve } from "../../scripts/serve.mjs";
import { assert, open, waitHook } from "./helpers.mjs";

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

/** The issue's target for the bytes over the wire of a first visit (brotli). */
const FIRST_VISIT_BUDGET = 1_400_000;

/** A server of web/ of our own, which logs every request it answers: [path, status, bytes]. */
async function countingServer() {
  const { server, url } = await serve(join(pkgDir, ".."), 0);
  const log = [];
  server.on("request", (req, res) => {
    let bytes = 0;
    const write = res.write;
    res.write = function (chunk, ...rest) {
      bytes += chunk?.length ?? 0;
      return write.call(this, chunk, ...rest);
    };
    res.on("finish", () => log.push([new URL(req.url, url).pathname, res.statusCode, bytes, res.getHeader("content-encoding") ?? null]));
  });
  return { server, url, log };
}

/** Slows the page's network to 8 Mbit/s, so that the loading bar moves through many steps. */
async function throttle(page) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Network.enable");
  await cdp.send("Network.emulateNetworkConditions", {
    offline: false, latency: 20, downloadThroughput: 1_000_000, uploadThroughput: -1,
  });
}

/** Records every text and bar width the loading overlay shows, from the first script on. */
function watchOverlay(page) {
  return page.addInitScript(() => {
    const seen = (window.__overlaySeen = { texts: [], widths: [] });
    new MutationObserver(() => {
      const text = document.getElementById("status-text")?.textContent;
      const width = document.querySelector("#status-bar > div")?.style.width;
      if (text && seen.texts.at(-1) !== text) seen.texts.push(text);
      if (width && seen.widths.at(-1) !== width) seen.widths.push(width);
    }).observe(document, { subtree: true, childList: true, characterData: true, attributes: true });
  });
}

/** transferSize and encodedBodySize of everything the current document loaded (itself too). */
function resources(page) {
  return page.evaluate(() =>
    [...performance.getEntriesByType("navigation"), ...performance.getEntriesByType("resource")].map((e) => ({
      name: new URL(e.name).pathname,
      transfer: e.transferSize,
      body: e.encodedBodySize,
      decoded: e.decodedBodySize,
    })));
}

test("serving: a compressed first load, the bar within 100 %, then a reload without the .wasm", async ({ page }) => {
  const sizes = JSON.parse(readFileSync(join(pkgDir, "size.json"), "utf8"));
  const wasmPath = `/pkg/${sizes.file}`;
  const { server, url, log } = await countingServer();
  try {
    await watchOverlay(page);
    await throttle(page);

    // First visit.
    await open(page, `${url}#drift`, { timeout: 120_000 });
    const dl = await page.evaluate(() => window.__nodriftDownload);
    const seen = await page.evaluate(() => window.__overlaySeen);
    assert(dl.encoding === "br", `the .wasm came with content-encoding ${dl.encoding}`);
    assert(dl.total === sizes.raw && dl.received === sizes.raw, `bar total ${dl.total}, received ${dl.received}, file ${sizes.raw}`);
    assert(dl.maxShown <= 1 && dl.maxShown > 0.999, `the bar showed up to ${dl.maxShown * 100} %`);
    assert(dl.wire === sizes.brotli, `the text names ${dl.wire} bytes, the brotli file is ${sizes.brotli}`);
    const percents = seen.texts.flatMap((t) => [...t.matchAll(/(\d+(?:\.\d+)?) %/g)].map((m) => Number(m[1])));
    const widths = seen.widths.map((w) => Number.parseFloat(w));
    assert(percents.length >= 3, `the text showed too few steps: ${JSON.stringify(seen.texts)}`);
    assert(Math.max(...percents) <= 100 && Math.max(...widths) <= 100, `over 100 %: ${JSON.stringify(seen)}`);
    const wasmFirst = log.filter(([p]) => p === wasmPath);
    assert(wasmFirst.length === 1 && wasmFirst[0][1] === 200 && wasmFirst[0][2] === sizes.brotli && wasmFirst[0][3] === "br",
      `first visit: .wasm requests ${JSON.stringify(wasmFirst)}`);
    const first = await resources(page);
    const firstTransfer = first.reduce((n, r) => n + r.transfer, 0);
    const firstBodies = first.reduce((n, r) => n + r.body, 0);
    console.log(`        first visit: ${first.length} responses, ${firstTransfer} bytes transferred (bodies ${firstBodies}; ` +
      `${first.map((r) => `${r.name} ${r.body}`).join(", ")})`);
    assert(firstTransfer <= FIRST_VISIT_BUDGET, `first visit: ${firstTransfer} bytes over the wire, over ${FIRST_VISIT_BUDGET}`);

    // Reload: the .wasm comes from the browser's cache without a request; the rest revalidates.
    const before = log.length;
    await page.reload();
    await waitHook(page, (h) => h.frames >= 6, { timeout: 120_000, what: "frames after the reload" });
    const again = log.slice(before);
    const reload = await resources(page);
    const wasmReload = reload.filter((r) => r.name === wasmPath);
    console.log(`        reload: ${again.map(([p, s, b]) => `${p} ${s} ${b}`).join(", ")}; ` +
      `.wasm transferSize ${wasmReload.map((r) => r.transfer).join(", ")}`);
    assert(!again.some(([p]) => p.endsWith(".wasm")), `reload asked the server for the .wasm: ${JSON.stringify(again)}`);
    assert(wasmReload.length === 1 && wasmReload[0].transfer === 0 && wasmReload[0].decoded === sizes.raw,
      `reload: .wasm resource timing ${JSON.stringify(wasmReload)}`);
    // Unchanged, so the page, the JS glue and size.json each come back as an empty 304.
    assert(again.length >= 3 && again.every(([, status, bytes]) => status === 304 && bytes === 0), `reload: ${JSON.stringify(again)}`);
  } finally {
    server.close();
  }
});

test("serving: without a published size (an older build's layout) the bar is indeterminate", async ({ page }) => {
  // web/ as an older build left it: the .wasm under wasm-bindgen's plain name, a size.json
  // without the file name (nor a brotli size).
  const sizes = JSON.parse(readFileSync(join(pkgDir, "size.json"), "utf8"));
  const tmp = mkdtempSync(join(tmpdir(), "nodrift-web-"));
  mkdirSync(join(tmp, "pkg"));
  const web = join(pkgDir, "..");
  for (const ext of ["", ".br", ".gz"]) {
    copyFileSync(join(web, `index.html${ext}`), join(tmp, `index.html${ext}`));
    copyFileSync(join(pkgDir, `nodrift_playground.js${ext}`), join(tmp, "pkg", `nodrift_playground.js${ext}`));
    copyFileSync(join(pkgDir, `${sizes.file}${ext}`), join(tmp, "pkg", `nodrift_playground_bg.wasm${ext}`));
  }
  const { file, brotli, ...old } = sizes;
  writeFileSync(join(tmp, "pkg", "size.json"), JSON.stringify(old));
  const { server, url } = await serve(tmp, 0);
  try {
    await watchOverlay(page);
    await throttle(page);
    await open(page, `${url}#drift`, { timeout: 120_000 });
    const dl = await page.evaluate(() => window.__nodriftDownload);
    const seen = await page.evaluate(() => window.__overlaySeen);
    assert(dl.encoding === "br" && dl.total === 0 && dl.maxShown === 0 && dl.received === sizes.raw, `download ${JSON.stringify(dl)}`);
    assert(dl.wire === brotli, `the text names ${dl.wire} bytes (Content-Length), the brotli file is ${brotli} (${file})`);
    assert(seen.texts.some((t) => /unpacked so far/.test(t)), `no progress text: ${JSON.stringify(seen.texts)}`);
    assert(!seen.texts.some((t) => /%/.test(t)) && seen.widths.every((w) => !w || w === "0px"), `a percentage was shown: ${JSON.stringify(seen)}`);
  } finally {
    server.close();
    rmSync(tmp, { recursive: true, force: true });
  }
});
