// The static file server of `npm start` and the browser tests: sirv (a small, well-kept static
// file handler) behind node:http, on 127.0.0.1 only.
//
// - Precompressed files: for a request of `x`, sirv sends `x.br` when the request's
//   Accept-Encoding names br, else `x.gz` when it names gzip, else `x` itself, with
//   `Content-Encoding` and `Vary: Accept-Encoding`. The playground build writes the siblings
//   (scripts/build-playground.mjs). A sibling older than its source is not sent (the source has
//   been edited since the build), so nothing stale is served.
// - Caching: every response has an `ETag` (sirv: size and mtime of the file sent). The
//   playground's .wasm is named after its content (nodrift_playground_bg.<hash>.wasm), so it is
//   sent `Cache-Control: public, max-age=31536000, immutable`: a reload or a second visit does
//   not even ask for it. Everything else (index.html, the JS glue, size.json, which names the
//   current .wasm) is `no-cache`: the browser keeps it but asks each time, and gets an empty
//   304 while it is unchanged. A rebuild is therefore picked up by the next load.
// - MIME types from mrmime (sirv's), `application/wasm` included.
// - Only GET and HEAD; paths with a segment starting with "." (`..`, dotfiles) are refused
//   with 403, and sirv refuses whatever resolves outside the served folder.
import { existsSync, statSync } from "node:fs";
import { createServer } from "node:http";
import { join, resolve, sep } from "node:path";
import { pathToFileURL } from "node:url";
import { root } from "./lib.mjs";

/** Content-hashed files (the build names the .wasm so): cached for a year, never revalidated. */
const hashed = /\.[0-9a-f]{16}\.wasm$/;
export const immutable = "public, max-age=31536000, immutable";
export const revalidate = "no-cache";

/** Serves `dir` on 127.0.0.1:`port` (0 = any free port). Resolves to { server, url }. */
export async function serve(dir = join(root, "web"), port = 0) {
  // Imported here, not at the top: start.mjs and the test scripts import this module before
  // their set-up step has installed the npm dependencies.
  const { default: sirv } = await import("sirv");
  const base = resolve(dir);
  // `dev`: look files up on each request instead of listing the folder once at start, so a
  // rebuild is served without a restart (and serving the repository root stays cheap). sirv then
  // marks everything `no-cache`; the hashed .wasm's header is replaced below.
  const files = sirv(base, { dev: true, etag: true, brotli: true, gzip: true });
  const server = createServer((req, res) => {
    if (req.method !== "GET" && req.method !== "HEAD") {
      res.writeHead(405, { allow: "GET, HEAD", "content-type": "text/plain" }).end("method not allowed");
      return;
    }
    let path;
    let raw;
    try {
      path = decodeURIComponent(new URL(req.url ?? "/", "http://x").pathname);
      // The raw target too, not only the URL-normalized one: `GET /../x` must not become `/x`.
      raw = decodeURIComponent((req.url ?? "/").split(/[?#]/)[0]);
    } catch {
      res.writeHead(400, { "content-type": "text/plain" }).end("bad request");
      return;
    }
    if ([...path.split("/"), ...raw.split(/[/\\]/)].some((s) => s.startsWith(".")) || path.includes("\0")) {
      res.writeHead(403, { "content-type": "text/plain" }).end("forbidden");
      return;
    }
    dropStaleEncodings(req, base, path);
    // Set before sirv writes, so its 200s and its bare 304s carry them too.
    res.setHeader("cache-control", hashed.test(path) ? immutable : revalidate);
    res.setHeader("vary", "Accept-Encoding");
    files(req, res, () => {
      res.removeHeader("cache-control");
      res.writeHead(404, { "content-type": "text/plain" }).end("not found");
    });
  });
  return new Promise((resolvePromise, reject) => {
    server.once("error", reject);
    server.listen(port, "127.0.0.1", () => {
      const { port: actual } = server.address();
      resolvePromise({ server, url: `http://127.0.0.1:${actual}/` });
    });
  });
}

/**
 * sirv sends `x.br` / `x.gz` whenever they exist. When one is older than `x` itself (edited
 * after the build), take its encoding out of this request's Accept-Encoding so that `x` (or a
 * sibling that is current) goes out instead.
 */
function dropStaleEncodings(req, base, path) {
  let file = join(base, path);
  if (!file.startsWith(base + sep) && file !== base) return;
  try {
    if (statSync(file).isDirectory()) file = join(file, "index.html");
    const { mtimeMs } = statSync(file);
    const stale = (ext) => existsSync(file + ext) && statSync(file + ext).mtimeMs < mtimeMs;
    let accept = String(req.headers["accept-encoding"] ?? "");
    if (stale(".br")) accept = accept.replace(/\b(br|brotli)\b/gi, "");
    if (stale(".gz")) accept = accept.replace(/\bgzip\b/gi, "");
    req.headers["accept-encoding"] = accept;
  } catch {
    // No such file: sirv answers 404.
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const { url } = await serve(join(root, "web"), Number(process.env.PORT ?? 8080));
  console.log(`serving web/ at ${url}`);
}
