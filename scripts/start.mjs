// `npm start`: set up what is missing, build the playground in release, serve web/ at
// http://127.0.0.1:${PORT:-8080}/ and print the URL.
import { join } from "node:path";
import { root, run } from "./lib.mjs";
import { buildPlayground } from "./build-playground.mjs";
import { serve } from "./serve.mjs";

run("node", ["scripts/setup.mjs", "--no-browser"]);
buildPlayground();
const port = Number(process.env.PORT ?? 8080);
const { url } = await serve(join(root, "web"), port).catch((e) => {
  console.error(`\nerror: cannot listen on 127.0.0.1:${port}: ${e.message} (set PORT to another port)`);
  process.exit(1);
});
console.log(`\nnodrift playground: ${url}   (Ctrl-C to stop)`);
console.log(`  tabs: ${url}#drift  ${url}#gimbal  ${url}#interpolation  ${url}#conversions`);
