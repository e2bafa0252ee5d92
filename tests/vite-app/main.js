// A small Vite app using the package as an app would: `import ... from "nodrift"`. The test
// installs the packed package (npm pack) into tests/vite-app/node_modules, runs `vite build`,
// and loads the result in headless Chromium.
import * as nd from "nodrift";
import { runChecks } from "../browser/checks.js";

try {
  const result = await runChecks(nd);
  document.getElementById("out").textContent = JSON.stringify(result, null, 2);
  window.__result = result;
} catch (e) {
  window.__error = `${e?.constructor?.name}: ${e?.message}`;
  document.getElementById("out").textContent = window.__error;
}
