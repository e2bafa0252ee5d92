// The hand-written types cover the runtime: every export of the package is declared in
// dist/nodrift.d.ts and used by tests/types/example.ts (which `tsc --strict` checks), and
// every method of the exported classes is declared on its class.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import * as nd from "../../dist/nodrift.js";

const dts = readFileSync(new URL("../../dist/nodrift.d.ts", import.meta.url), "utf8");
const example = readFileSync(new URL("../types/example.ts", import.meta.url), "utf8");
const exampleImports = example.slice(example.indexOf("import init, {"), example.indexOf('} from "nodrift"'));

test("every export is declared in the .d.ts and used by the typed example", () => {
  const names = Object.keys(nd).filter((k) => k !== "default");
  assert.ok(names.length >= 25, `only ${names.length} exports`);
  for (const name of names) {
    assert.match(dts, new RegExp(`export (declare )?(function|class|const) ${name}\\b`), `${name} is not declared in nodrift.d.ts`);
    assert.match(exampleImports, new RegExp(`\\b${name}\\b`), `${name} is not used by tests/types/example.ts`);
  }
  assert.match(dts, /export default function init\(/);
});

test("every public method of the exported classes is declared on its class", () => {
  for (const [name, value] of Object.entries(nd)) {
    if (typeof value !== "function" || !/^class\b/.test(Function.prototype.toString.call(value))) continue;
    const start = dts.indexOf(`export class ${name} `);
    assert.ok(start >= 0, `class ${name} missing`);
    const body = dts.slice(start, dts.indexOf("\n}\n", start));
    const members = [
      ...Object.getOwnPropertyNames(value).filter((k) => !["length", "name", "prototype"].includes(k)),
      ...Object.getOwnPropertyNames(value.prototype).filter((k) => k !== "constructor"),
    ];
    for (const m of members) {
      assert.match(body, new RegExp(`\\b${m}\\b[(<:?]|readonly ${m}\\b`), `${name}.${m} is not declared in nodrift.d.ts`);
    }
  }
});
