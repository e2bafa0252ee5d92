// The JS kernels against their wasm twins with 10^7 inputs per kernel (or --samples N) under
// the machine's Node, Node 24 and headless Chromium (`npm run test:twins`; `npm test` runs the
// same tests with 10^6). Exits 1 on any mismatch.
import { machineNode, node24, nodeVersion, root, run } from "./lib.mjs";
import { twinsInChromium } from "./twins-chromium.mjs";

const argv = process.argv.slice(2);
const samples = argv.includes("--samples") ? argv[argv.indexOf("--samples") + 1] : "10000000";
const env = { ...process.env, NODRIFT_TWIN_SAMPLES: String(Number(samples)) };
run("node", ["scripts/build-package.mjs", "--if-stale"]);
for (const bin of [machineNode(), node24()]) {
  console.log(`\ntest-twins: Node ${nodeVersion(bin)}, ${Number(samples)} inputs per kernel`);
  run(bin, ["--test", "--test-reporter=spec", "tests/js/twins.test.mjs"], { env, cwd: root });
}
console.log(`\ntest-twins: Chromium, ${Number(samples)} inputs per kernel`);
await twinsInChromium(Number(samples));
