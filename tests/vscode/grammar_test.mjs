// Grammar tests: runs vscode-tmgrammar-test on tests/grammar/textmate/*.test.mgf against the
// committed grammar, and checks that those files assert the keyword scope of every entity the
// grammar knows (so an entity added to the table without a grammar test fails here).
//   node grammar_test.mjs REPOSITORY_ROOT
import { spawnSync } from "node:child_process";
import * as fs from "node:fs";
import * as path from "node:path";

const root = path.resolve(process.argv[2] ?? ".");
const grammarFile = path.join(root, "grammar", "mgf.tmLanguage.json");
const testDir = path.join(root, "tests", "grammar", "textmate");
const tool = path.join(root, "editors", "vscode", "node_modules", "vscode-tmgrammar-test", "dist", "unit.js");

const grammar = JSON.parse(fs.readFileSync(grammarFile, "utf8"));
const tests = fs.readdirSync(testDir).filter((f) => f.endsWith(".test.mgf")).sort();
if (tests.length === 0) {
  console.error(`no grammar tests in ${testDir}`);
  process.exit(1);
}
const assertions = tests.map((f) => fs.readFileSync(path.join(testDir, f), "utf8")).join("\n");

let missing = 0;
const entities = Object.entries(grammar.repository).filter(([name]) => name.startsWith("entity-"));
for (const [name, rule] of entities) {
  const scope = rule.beginCaptures["1"].name;
  // An assertion line names the scope as a whole word.
  if (!new RegExp(`^#.*(?:<-|\\^)[^\\n]*\\s${scope.replace(/\./g, "\\.")}(\\s|$)`, "m").test(assertions)) {
    console.error(`no grammar test asserts ${scope} (${name})`);
    ++missing;
  }
}
console.log(`${entities.length} entities in the grammar, ${entities.length - missing} with tests`);
if (entities.length < 29) {
  console.error("the grammar has fewer than the 29 MGF entities");
  process.exit(1);
}

const run = spawnSync(process.execPath, [tool, "--compact", "-g", grammarFile, ...tests], {
  cwd: testDir,
  encoding: "utf8",
});
process.stdout.write(run.stdout);
process.stderr.write(run.stderr);
if (run.status !== 0) console.error(`vscode-tmgrammar-test exited with ${run.status}`);
process.exit(run.status !== 0 || missing ? 1 : 0);
