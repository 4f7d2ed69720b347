// Every snippet of the extension, expanded with its defaults (first choice, default text, empty
// tab stops), is checked by mgflint: inserted as offered, none may make an error. The names the
// face and include snippets refer to are given first (vertices, a file to include), as a scene
// would have them; warnings (unused names and the like) are allowed.
//   node snippets_test.mjs SOURCE_ROOT MGFLINT
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

const [root, mgflint] = process.argv.slice(2);
const snippets = JSON.parse(
  fs.readFileSync(path.join(root, "editors/vscode/snippets/mgf.code-snippets"), "utf8"),
);

// ${1:text} and ${1|a,b|} take their default (innermost first, for nested ones); $1 is empty.
export function expand(body) {
  let s = body;
  for (let before = ""; before !== s; ) {
    before = s;
    s = s.replace(/\$\{\d+:([^{}$]*)\}/g, "$1").replace(/\$\{\d+\|([^,|]*)[^|]*\|\}/g, "$1");
  }
  return s.replace(/\$\d+/g, "");
}
assert.equal(expand("a ${1:x ${2:y}} ${3|p,q|}$0"), "a x y p");

const dir = fs.mkdtempSync(path.join(os.tmpdir(), "mgf-snippets-"));
fs.writeFileSync(path.join(dir, "file.mgf"), "# included\n");
const names = ["v1", "v2", "v3", "v4", "o1", "o2", "o3", "o4", "h1", "h2", "h3"];
const points = [
  [0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0], [0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0],
  [1, 1, 0], [2, 1, 0], [1, 2, 0],
];
const prelude = names.map((n, i) => `v ${n} =\n\tp ${points[i].join(" ")}\n`).join("");

let checked = 0;
for (const [title, s] of Object.entries(snippets)) {
  const text = prelude + expand(s.body.join("\n")) + "\n";
  const run = spawnSync(
    mgflint,
    ["--no-config", "--format=json", "--stdin-filename", path.join(dir, "scene.mgf"), "-"],
    { input: text, encoding: "utf8" },
  );
  assert.ok(run.status === 0 || run.status === 1, `${title}: mgflint failed: ${run.stderr}`);
  const errors = JSON.parse(run.stdout).diagnostics.filter((d) => d.severity === "error");
  assert.deepEqual(
    errors.map((d) => `${d.code} ${d.message}`),
    [],
    `snippet "${title}" expands to\n${text}`,
  );
  ++checked;
}
assert.ok(checked >= 10, `only ${checked} snippets`);
fs.rmSync(dir, { recursive: true });
console.log(`${checked} snippets expand to MGF without errors`);
