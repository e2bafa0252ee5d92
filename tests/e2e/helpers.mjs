// Helpers for the playground's browser tests: waiting on the app's read-only test hook
// (`window.__nodrift`), pixel statistics of screenshots (decoded in the page, no npm deps),
// and clicking widgets at the positions the app publishes.

/**
 * The page size for a test that needs the whole wide layout in view (`WIDE` as the options of its
 * entry); the others run on scripts/test-playground.mjs's smaller default.
 */
export const WIDE = { viewport: { width: 1400, height: 900 } };

/** Loads `url` and waits until the app has drawn `minFrames` frames and the overlay is gone. */
export async function open(page, url, { minFrames = 6, timeout = 60_000 } = {}) {
  await page.goto(url);
  await waitHook(page, (h) => h.frames >= minFrames, { timeout, what: `${minFrames} frames after load` });
  await page.waitForFunction(() => document.getElementById("status")?.classList.contains("hidden"), null, { timeout });
  return hook(page);
}

let pokes = 0;
/**
 * egui repaints only when something changes: a view that is not animating draws no new
 * frames. Moving the mouse by a pixel in an empty corner of the canvas makes it repaint.
 */
async function poke(page) {
  pokes++;
  const vp = page.viewportSize();
  if (vp) await page.mouse.move(vp.width - 4 - (pokes % 2), vp.height - 4);
}

/** The current hook object (a plain copy). */
export function hook(page) {
  return page.evaluate(() => (window.__nodrift ? JSON.parse(JSON.stringify(window.__nodrift)) : null));
}

/** Waits until `pred(hook)` holds; `pred` runs in Node on a copy of the hook. */
export async function waitHook(page, pred, { timeout = 20_000, what = "condition" } = {}) {
  const start = Date.now();
  let last = null;
  while (Date.now() - start < timeout) {
    last = await hook(page);
    if (last && pred(last)) return last;
    const err = await page.evaluate(() => window.__nodriftError ?? null);
    if (err) throw new Error(`page shows an error: ${err}`);
    await poke(page);
    await page.waitForTimeout(100);
  }
  throw new Error(`timed out after ${timeout} ms waiting for ${what}; last hook: ${JSON.stringify(last)?.slice(0, 400)}`);
}

/** Waits for `n` more app frames. */
export async function frames(page, n = 3) {
  const start = (await hook(page)).frames;
  await waitHook(page, (h) => h.frames >= start + n, { what: `${n} more frames` });
}

/** The centre of a published widget rectangle, in page coordinates. */
export async function widgetCenter(page, name) {
  const h = await hook(page);
  const r = h?.widgets?.[name];
  if (!r) throw new Error(`widget ${name} not published; have: ${Object.keys(h?.widgets ?? {}).join(", ")}`);
  const box = await page.locator("canvas").boundingBox();
  return { x: box.x + r[0] + r[2] / 2, y: box.y + r[1] + r[3] / 2, rect: r };
}

/** Clicks a published widget. */
export async function clickWidget(page, name) {
  const { x, y } = await widgetCenter(page, name);
  await page.mouse.click(x, y);
}

/**
 * Pixel statistics of a PNG screenshot, optionally of a sub-rectangle [x, y, w, h] (CSS px),
 * and optionally the fraction of pixels that differ from another PNG.
 */
export async function pixelStats(page, png, rect = null, other = null) {
  return (await regionStats(page, png, [rect], other))[0];
}

/**
 * `pixelStats` of several regions of one screenshot (`null`: all of it), decoded once: a
 * 1920x1080 PNG takes a while to send and decode on the page's busy main thread.
 */
export async function regionStats(page, png, rects, other = null) {
  return page.evaluate(
    async ({ a, b, rects }) => {
      const load = async (b64) => {
        const img = new Image();
        img.src = `data:image/png;base64,${b64}`;
        await img.decode();
        const c = new OffscreenCanvas(img.width, img.height);
        const ctx = c.getContext("2d");
        ctx.drawImage(img, 0, 0);
        return ctx.getImageData(0, 0, img.width, img.height);
      };
      const ia = await load(a);
      const ib = b ? await load(b) : null;
      const scale = ia.width / window.innerWidth;
      return rects.map((rect) => {
        const [x0, y0, w, h] = rect
          ? rect.map((v) => Math.round(v * scale))
          : [0, 0, ia.width, ia.height];
        // Colours to 5 bits a channel: 32768 bins, counted in a typed array (a Map took seconds
        // for a 1920x1080 screenshot on the page's busy main thread).
        const counts = new Uint32Array(1 << 15);
        let differing = 0;
        let total = 0;
        for (let y = Math.max(0, y0); y < Math.min(ia.height, y0 + h); y++) {
          for (let x = Math.max(0, x0); x < Math.min(ia.width, x0 + w); x++) {
            const i = (y * ia.width + x) * 4;
            const key = ((ia.data[i] >> 3) << 10) | ((ia.data[i + 1] >> 3) << 5) | (ia.data[i + 2] >> 3);
            counts[key]++;
            if (ib) {
              const d = Math.abs(ia.data[i] - ib.data[i]) + Math.abs(ia.data[i + 1] - ib.data[i + 1]) + Math.abs(ia.data[i + 2] - ib.data[i + 2]);
              if (d > 24) differing++;
            }
            total++;
          }
        }
        let dominant = 0;
        let colors = 0;
        for (const n of counts) {
          if (n > 0) colors++;
          if (n > dominant) dominant = n;
        }
        return {
          colors,
          nonDominant: 1 - dominant / total,
          differing: ib ? differing / total : null,
          pixels: total,
        };
      });
    },
    { a: png.toString("base64"), b: other ? other.toString("base64") : null, rects },
  );
}

/** A PNG of the page. */
export function shot(page) {
  return page.screenshot({ type: "png" });
}

export function assert(cond, message) {
  if (!cond) throw new Error(message);
}
