// The static server of `npm start` (scripts/serve.mjs), over real HTTP: content negotiation of
// the precompressed files, caching headers, MIME types and refused paths.
// `node --test tests/serve/`; scripts/test-playground.mjs runs it (so `npm test` does).
import assert from "node:assert/strict";
import { mkdtempSync, readFileSync, rmSync, utimesSync, writeFileSync, mkdirSync, existsSync } from "node:fs";
import { request } from "node:http";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { brotliDecompressSync, gunzipSync } from "node:zlib";
import { brotli, gzip, pkgDir, precompressed, servedWasm } from "../../scripts/build-playground.mjs";
import { immutable, revalidate, serve } from "../../scripts/serve.mjs";

/** One request with exactly these headers (no fetch: it would add and decode Accept-Encoding). */
function get(url, path, headers = {}, method = "GET") {
  return new Promise((resolve, reject) => {
    const req = request(new URL(url), { method, path, headers }, (res) => {
      const chunks = [];
      res.on("data", (c) => chunks.push(c));
      res.on("end", () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
    });
    req.on("error", reject);
    req.end();
  });
}

function decode(res) {
  const enc = res.headers["content-encoding"];
  if (enc === "br") return brotliDecompressSync(res.body);
  if (enc === "gzip") return gunzipSync(res.body);
  assert.equal(enc, undefined, `unexpected content-encoding ${enc}`);
  return res.body;
}

// A folder like web/ with a content-hashed .wasm, its glue, a page and a JSON file, each with
// its .br and .gz siblings as the build writes them, and a secret next to (outside) the folder.
const tmp = mkdtempSync(join(tmpdir(), "nodrift-serve-"));
const dir = join(tmp, "web");
const wasmPath = "/pkg/nodrift_playground_bg.0123456789abcdef.wasm";
const files = {
  "/index.html": Buffer.from(`<!doctype html><title>t</title>${"<p>hello</p>".repeat(200)}`),
  "/pkg/nodrift_playground.js": Buffer.from(`export const x = ${JSON.stringify("glue ".repeat(500))};\n`),
  [wasmPath]: Buffer.concat([Buffer.from([0, 0x61, 0x73, 0x6d, 1, 0, 0, 0]), Buffer.alloc(20000, 7)]),
  "/pkg/size.json": Buffer.from('{"raw": 20008}\n'),
};
let server;
let url;

before(async () => {
  mkdirSync(join(dir, "pkg"), { recursive: true });
  for (const [path, bytes] of Object.entries(files)) {
    writeFileSync(join(dir, path), bytes);
    if (path !== "/pkg/size.json") {
      writeFileSync(join(dir, `${path}.br`), brotli(bytes));
      writeFileSync(join(dir, `${path}.gz`), gzip(bytes));
    }
  }
  writeFileSync(join(tmp, "secret.txt"), "secret");
  writeFileSync(join(dir, ".env"), "secret");
  ({ server, url } = await serve(dir, 0));
});

after(() => {
  server?.close();
  rmSync(tmp, { recursive: true, force: true });
});

test("listens on 127.0.0.1 only", () => {
  assert.match(url, /^http:\/\/127\.0\.0\.1:\d+\/$/);
  assert.equal(server.address().address, "127.0.0.1");
});

for (const [path, bytes] of Object.entries(files).filter(([p]) => p !== "/pkg/size.json")) {
  test(`${path}: brotli for br, gzip for gzip only, identity otherwise; each decodes to the file`, async () => {
    for (const [accept, want] of [
      ["gzip, deflate, br, zstd", "br"],
      ["br", "br"],
      ["gzip, deflate", "gzip"],
      ["gzip", "gzip"],
      [undefined, undefined],
      ["identity", undefined],
      ["deflate", undefined],
    ]) {
      const res = await get(url, path, accept === undefined ? {} : { "accept-encoding": accept });
      assert.equal(res.status, 200, `${path} with ${accept}`);
      assert.equal(res.headers["content-encoding"], want, `${path} with Accept-Encoding ${accept}`);
      assert.equal(res.headers.vary, "Accept-Encoding");
      assert.equal(Number(res.headers["content-length"]), res.body.length, "content-length is the bytes sent");
      assert.ok(decode(res).equals(bytes), `${path} with ${accept}: body does not decode to the file`);
      if (want === "br") assert.ok(res.body.length < bytes.length, "brotli body is not smaller");
    }
  });
}

test("content types, application/wasm included", async () => {
  const want = {
    "/": "text/html;charset=utf-8",
    "/index.html": "text/html;charset=utf-8",
    "/pkg/nodrift_playground.js": "text/javascript",
    [wasmPath]: "application/wasm",
    "/pkg/size.json": "application/json",
  };
  for (const [path, type] of Object.entries(want)) {
    for (const accept of ["br", "gzip", "identity"]) {
      const res = await get(url, path, { "accept-encoding": accept });
      assert.equal(res.status, 200, path);
      assert.equal(res.headers["content-type"].replace(/\s/g, ""), type, `${path} (${accept})`);
    }
  }
});

test("ETag on every file; If-None-Match gives an empty 304, per encoding", async () => {
  for (const path of Object.keys(files)) {
    const etags = new Set();
    for (const accept of ["br", "gzip", "identity"]) {
      const first = await get(url, path, { "accept-encoding": accept });
      const etag = first.headers.etag;
      assert.ok(etag, `${path}: no ETag`);
      etags.add(etag);
      const again = await get(url, path, { "accept-encoding": accept, "if-none-match": etag });
      assert.equal(again.status, 304, `${path} (${accept}) revalidation`);
      assert.equal(again.body.length, 0);
      assert.equal(again.headers["cache-control"], first.headers["cache-control"], "304 keeps Cache-Control");
      assert.equal(again.headers.vary, "Accept-Encoding", "304 keeps Vary");
      const other = await get(url, path, { "accept-encoding": accept, "if-none-match": 'W/"0-0"' });
      assert.equal(other.status, 200, "a different ETag gets the file");
    }
    if (path !== "/pkg/size.json") assert.equal(etags.size, 3, `${path}: each encoding has its own ETag`);
  }
});

test("Cache-Control: the content-hashed .wasm immutable, everything else revalidated", async () => {
  assert.equal((await get(url, wasmPath, { "accept-encoding": "br" })).headers["cache-control"], immutable);
  assert.equal((await get(url, wasmPath)).headers["cache-control"], immutable);
  for (const path of ["/", "/index.html", "/pkg/nodrift_playground.js", "/pkg/size.json"]) {
    assert.equal((await get(url, path, { "accept-encoding": "br" })).headers["cache-control"], revalidate, path);
  }
  assert.match(immutable, /max-age=31536000/);
  assert.equal(revalidate, "no-cache");
});

test("a sibling older than its source (edited after the build) is not sent", async () => {
  const path = "/pkg/nodrift_playground.js";
  const edited = Buffer.from("export const x = 'edited';\n");
  writeFileSync(join(dir, path), edited);
  const old = new Date(Date.now() - 60_000);
  utimesSync(join(dir, `${path}.br`), old, old);
  utimesSync(join(dir, `${path}.gz`), old, old);
  try {
    const res = await get(url, path, { "accept-encoding": "gzip, br" });
    assert.equal(res.headers["content-encoding"], undefined);
    assert.ok(res.body.equals(edited));
    // Only brotli stale: gzip still goes out.
    writeFileSync(join(dir, `${path}.gz`), gzip(edited));
    const res2 = await get(url, path, { "accept-encoding": "gzip, br" });
    assert.equal(res2.headers["content-encoding"], "gzip");
    assert.ok(decode(res2).equals(edited));
  } finally {
    const bytes = files[path];
    writeFileSync(join(dir, path), bytes);
    writeFileSync(join(dir, `${path}.br`), brotli(bytes));
    writeFileSync(join(dir, `${path}.gz`), gzip(bytes));
  }
});

test("HEAD has the headers and no body; other methods are refused", async () => {
  const head = await get(url, wasmPath, { "accept-encoding": "br" }, "HEAD");
  assert.equal(head.status, 200);
  assert.equal(head.body.length, 0);
  assert.equal(head.headers["content-encoding"], "br");
  assert.equal(head.headers["content-type"], "application/wasm");
  for (const method of ["POST", "PUT", "DELETE"]) {
    assert.equal((await get(url, "/index.html", {}, method)).status, 405, method);
  }
});

test("paths outside the folder, dotfiles and missing files are refused", async () => {
  for (const path of [
    "/../secret.txt",
    "/pkg/../../secret.txt",
    "/%2e%2e/secret.txt",
    "/pkg/%2e%2e/%2e%2e/secret.txt",
    "/..%2fsecret.txt",
    "/pkg/..%2f..%2fsecret.txt",
    "/..%5csecret.txt",
    "/.env",
    "/%2eenv",
    "/pkg/%00",
    "/%E0%A4%A",
  ]) {
    for (const accept of ["br", "identity"]) {
      const res = await get(url, path, { "accept-encoding": accept });
      assert.ok([400, 403, 404].includes(res.status), `${path}: status ${res.status}`);
      assert.ok(!res.body.toString().includes("secret"), `${path}: leaked the file`);
    }
  }
  assert.equal((await get(url, "/no-such-file.js")).status, 404);
  assert.equal((await get(url, "/pkg/nodrift_playground.js.missing")).status, 404);
});

// The real build, when there is one: every file the page loads has current .br and .gz
// siblings, they decode to the file, and size.json names the .wasm with its true sizes.
test("the playground build: precompressed siblings of web/ match their files", { skip: servedWasm() ? false : "no playground build in web/pkg" }, async () => {
  const sizes = JSON.parse(readFileSync(join(pkgDir, "size.json"), "utf8"));
  const wasm = readFileSync(servedWasm());
  assert.equal(sizes.raw, wasm.length);
  assert.equal(sizes.brotli, readFileSync(`${servedWasm()}.br`).length);
  assert.equal(sizes.gzip, readFileSync(`${servedWasm()}.gz`).length);
  for (const file of precompressed()) {
    const bytes = readFileSync(file);
    assert.ok(existsSync(`${file}.br`) && existsSync(`${file}.gz`), `${file}: siblings missing`);
    assert.ok(brotliDecompressSync(readFileSync(`${file}.br`)).equals(bytes), `${file}.br is stale`);
    assert.ok(gunzipSync(readFileSync(`${file}.gz`)).equals(bytes), `${file}.gz is stale`);
  }
  const { server: real, url: realUrl } = await serve(join(pkgDir, ".."), 0);
  try {
    const res = await get(realUrl, `/pkg/${sizes.file}`, { "accept-encoding": "gzip, deflate, br" });
    assert.equal(res.headers["content-encoding"], "br");
    assert.equal(res.body.length, sizes.brotli);
    assert.equal(res.headers["cache-control"], immutable);
    assert.ok(decode(res).equals(wasm));
  } finally {
    real.close();
  }
});
