// A small Vite app using the package as an app would: `import ... from "nodrift"`. The test
// installs the packed package (npm pack) into tests/vite-app/node_modules, runs `vite build`,
// and loads the result in headless Chromium.
import * as nd from "nodrift";
import { runAndReport } from "../browser/checks.js";

await runAndReport(nd);
