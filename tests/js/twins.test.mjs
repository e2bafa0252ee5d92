// The JS kernels of the value classes against their wasm twins, bit for bit (the body is
// tests/twins/twins.mjs; tests/twins/index.html runs the same in Chromium). 10^6 inputs per
// kernel in `npm test` (about a minute); NODRIFT_TWIN_SAMPLES sets another count, and
// `npm run test:twins` runs 10^7 in Node 20, Node 24 and Chromium.
import assert from "node:assert/strict";
import { test } from "node:test";
import init from "../../dist/nodrift.js";
import * as kernels from "../../dist/kernels.js";
import * as raw from "../../dist/nodrift_bg.js";
import { EULER_ORDERS, O } from "../../dist/wasm.js";
import { runTwins } from "../twins/twins.mjs";

await init();
const samples = Number(process.env.NODRIFT_TWIN_SAMPLES ?? 1e6);

test(`every JS kernel gives its wasm twin's bits (${samples} inputs each)`, () => {
  const { report, untested, exported } = runTwins({ kernels, raw, out: O, orders: EULER_ORDERS.length, samples });
  assert.deepEqual(untested, [], "kernels without a twin in tests/twins/twins.mjs");
  assert.ok(exported.length >= 15, `only ${exported.length} kernels exported`);
  for (const [name, r] of Object.entries(report)) {
    console.log(`${name.padEnd(18)} compared ${r.compared}, declined ${r.declined}, mismatches ${r.mismatchCount}`);
  }
  for (const [name, r] of Object.entries(report)) {
    assert.equal(r.mismatchCount, 0, `${name}: ${r.mismatchCount} mismatches, first: ${JSON.stringify(r.mismatches)}`);
    assert.ok(r.compared > samples / 4, `${name}: only ${r.compared} of ${samples} inputs took the JS path`);
  }
});
