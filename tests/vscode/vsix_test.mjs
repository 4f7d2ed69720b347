// Builds the .vsix exactly as `npm run package` does, from a staged copy of editors/vscode (so the
// test never writes into the source tree), then unpacks it and checks the manifest, the files in
// it, and that the bundled server answers `initialize` over stdio.
//   node vsix_test.mjs REPOSITORY_ROOT MGFLS WORK_DIR
import assert from "node:assert/strict";
import { execFileSync, spawn } from "node:child_process";
import * as fs from "node:fs";
import { createRequire } from "node:module";
import * as path from "node:path";

const [root, mgfls, work] = process.argv.slice(2).map((p) => path.resolve(p));
const ext = path.join(root, "editors", "vscode");
const require = createRequire(path.join(ext, "package.json"));
const yauzl = require("yauzl");

// ---- build ----------------------------------------------------------------------------------
const stage = path.join(work, "stage");
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(stage, { recursive: true });
const generated = new Set(["node_modules", "dist", "out", "server", "syntaxes", "media"]);
for (const entry of fs.readdirSync(ext)) {
  if (generated.has(entry) || entry.endsWith(".vsix")) continue;
  fs.cpSync(path.join(ext, entry), path.join(stage, entry), { recursive: true });
}
fs.symlinkSync(path.join(ext, "node_modules"), path.join(stage, "node_modules"), "dir");
execFileSync(process.execPath, [path.join(stage, "scripts", "build.mjs"), "package"], {
  cwd: stage,
  env: { ...process.env, MGF_ROOT: root, MGF_SERVER: mgfls, MGF_VSIX_OUT: work },
  stdio: ["ignore", "inherit", "inherit"],
});
const manifestIn = JSON.parse(fs.readFileSync(path.join(ext, "package.json"), "utf8"));
const vsixes = fs.readdirSync(work).filter((f) => f.endsWith(".vsix"));
assert.equal(vsixes.length, 1, `one .vsix expected, found ${vsixes}`);
const vsix = path.join(work, vsixes[0]);
const target = /-([a-z0-9]+-[a-z0-9]+)\.vsix$/.exec(vsixes[0])?.[1];
assert.ok(target, `the .vsix name ${vsixes[0]} carries no platform target`);
console.log(`built ${vsix}`);

// ---- unpack ---------------------------------------------------------------------------------
function readZip(file) {
  return new Promise((resolve, reject) => {
    yauzl.open(file, { lazyEntries: true }, (err, zip) => {
      if (err) return reject(err);
      const entries = new Map();
      zip.on("entry", (entry) => {
        zip.openReadStream(entry, (e, stream) => {
          if (e) return reject(e);
          const chunks = [];
          stream.on("data", (c) => chunks.push(c));
          stream.on("end", () => {
            entries.set(entry.fileName, { mode: entry.externalFileAttributes >>> 16, data: Buffer.concat(chunks) });
            zip.readEntry();
          });
        });
      });
      zip.on("end", () => resolve(entries));
      zip.on("error", reject);
      zip.readEntry();
    });
  });
}
const files = await readZip(vsix);
const file = (name) => {
  const f = files.get(name);
  assert.ok(f, `${name} is not in the .vsix (it has: ${[...files.keys()].join(", ")})`);
  return f;
};

// ---- contents -------------------------------------------------------------------------------
const pkg = JSON.parse(file("extension/package.json").data.toString("utf8"));
assert.match(file("extension.vsixmanifest").data.toString("utf8"), new RegExp(`TargetPlatform="${target}"`));
file(`extension/${pkg.main.replace(/^\.\//, "")}`);
assert.deepEqual(
  file("extension/syntaxes/mgf.tmLanguage.json").data,
  fs.readFileSync(path.join(root, "grammar", "mgf.tmLanguage.json")),
  "the packaged grammar is not the generated grammar/mgf.tmLanguage.json",
);
assert.deepEqual(
  file("extension/language-configuration.json").data,
  fs.readFileSync(path.join(ext, "language-configuration.json")),
);
assert.deepEqual([...file(`extension/${pkg.icon}`).data.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
JSON.parse(file("extension/snippets/mgf.code-snippets").data.toString("utf8"));
for (const name of files.keys())
  assert.ok(!/^extension\/(src|node_modules|scripts|out)\//.test(name), `${name} should not be packaged`);
const server = file("extension/server/mgfls");
assert.equal(server.mode & 0o111, 0o111, `server/mgfls has mode ${server.mode.toString(8)}, not executable`);
assert.deepEqual(server.data, fs.readFileSync(mgfls), "the packaged server is not the build's mgfls");

// ---- manifest -------------------------------------------------------------------------------
assert.deepEqual(pkg.contributes, manifestIn.contributes);
const lang = pkg.contributes.languages.find((l) => l.id === "mgf");
assert.ok(lang && lang.extensions.includes(".mgf"));
file(`extension/${lang.configuration.replace(/^\.\//, "")}`);
const grammar = pkg.contributes.grammars.find((g) => g.language === "mgf");
assert.equal(grammar.scopeName, "source.mgf");
file(`extension/${grammar.path.replace(/^\.\//, "")}`);
for (const s of pkg.contributes.snippets) file(`extension/${s.path.replace(/^\.\//, "")}`);

const props = pkg.contributes.configuration.properties;
for (const [key, p] of Object.entries(props)) {
  assert.ok(key.startsWith("mgf."), key);
  assert.ok(p.description || p.markdownDescription, `${key} has no description`);
  assert.ok("default" in p, `${key} has no default`);
}
for (const key of ["mgf.server.path", "mgf.trace.server", "mgf.lint.select", "mgf.lint.ignore", "mgf.lint.rules",
  "mgf.preload", "mgf.includePath", "mgf.diagnostics.debounce.minMs", "mgf.diagnostics.debounce.maxMs"])
  assert.ok(key in props, `setting ${key} is not contributed`);
assert.equal(props["mgf.server.path"].scope, "machine", "a workspace must not choose the server binary");
assert.equal(props["mgf.preload"].scope, "machine-overridable");
assert.equal(props["mgf.includePath"].scope, "machine-overridable");
assert.equal(props["mgf.contexts"].scope, "machine-overridable");
assert.equal(props["mgf.includerContext"].default, true);
assert.equal(props["mgf.lint.extendSelect"].type, "array");
assert.equal(props["mgf.diagnostics.debounce.maxMs"].maximum, 60000);
assert.deepEqual(props["mgf.lint.rules"].additionalProperties.enum, ["error", "warning", "info", "hint", "off"]);
assert.deepEqual(props["mgf.trace.server"].enum, ["off", "messages", "verbose"]);

const trust = pkg.capabilities.untrustedWorkspaces;
assert.equal(trust.supported, "limited");
for (const key of ["mgf.server.path", "mgf.preload", "mgf.includePath", "mgf.contexts"])
  assert.ok(trust.restrictedConfigurations.includes(key), `${key} is not restricted in untrusted workspaces`);
for (const key of trust.restrictedConfigurations) assert.ok(key in props, `restricted ${key} is not a setting`);

const commands = new Map(pkg.contributes.commands.map((c) => [c.command, c]));
for (const id of ["mgf.restartServer", "mgf.showServerOutput", "mgf.lintWorkspace"]) {
  assert.ok(commands.has(id), `command ${id} is not contributed`);
  assert.equal(commands.get(id).category, "MGF");
}
// Every contributed command is registered by the extension (its name survives minification).
const bundle = file(`extension/${pkg.main.replace(/^\.\//, "")}`).data.toString("utf8");
for (const id of commands.keys()) assert.ok(bundle.includes(`"${id}"`), `${id} is not registered in the bundle`);
const client = JSON.parse(fs.readFileSync(path.join(ext, "node_modules", "vscode-languageclient", "package.json"), "utf8"));
assert.equal(pkg.engines.vscode, client.engines.vscode, "engines.vscode must be what vscode-languageclient requires");

// ---- the bundled server answers initialize over stdio ---------------------------------------
const bin = path.join(work, "mgfls-from-vsix");
fs.writeFileSync(bin, server.data, { mode: server.mode & 0o777 });
const child = spawn(bin, [], { stdio: ["pipe", "pipe", "inherit"] });
const frame = (msg) => {
  const body = Buffer.from(JSON.stringify(msg), "utf8");
  return Buffer.concat([Buffer.from(`Content-Length: ${body.length}\r\n\r\n`, "ascii"), body]);
};
let buffer = Buffer.alloc(0);
const responses = [];
let wake = () => {};
child.stdout.on("data", (chunk) => {
  buffer = Buffer.concat([buffer, chunk]);
  for (;;) {
    const end = buffer.indexOf("\r\n\r\n");
    if (end < 0) break;
    const length = Number(/Content-Length: *(\d+)/i.exec(buffer.subarray(0, end).toString("ascii"))?.[1]);
    if (buffer.length < end + 4 + length) break;
    responses.push(JSON.parse(buffer.subarray(end + 4, end + 4 + length).toString("utf8")));
    buffer = buffer.subarray(end + 4 + length);
    wake();
  }
});
async function response(id) {
  const deadline = Date.now() + 20000;
  for (;;) {
    const r = responses.find((m) => m.id === id && !("method" in m));
    if (r) return r;
    assert.ok(Date.now() < deadline, `no response to request ${id}`);
    await new Promise((resolve) => ((wake = resolve), setTimeout(resolve, 200)));
  }
}
const exited = new Promise((resolve) => child.on("exit", (code) => resolve(code)));
child.stdin.write(frame({ jsonrpc: "2.0", id: 1, method: "initialize",
  params: { processId: process.pid, rootUri: null, capabilities: {}, initializationOptions: { diagnostics: { debounce: { minMs: 0, maxMs: 0 } } } } }));
const init = await response(1);
assert.equal(init.error, undefined, JSON.stringify(init.error));
assert.equal(init.result.serverInfo.name, "mgfls");
assert.ok(init.result.capabilities.textDocumentSync, "no textDocumentSync capability");
assert.ok(init.result.capabilities.hoverProvider, "no hoverProvider capability");
child.stdin.write(frame({ jsonrpc: "2.0", method: "initialized", params: {} }));
child.stdin.write(frame({ jsonrpc: "2.0", id: 2, method: "shutdown", params: null }));
await response(2);
child.stdin.write(frame({ jsonrpc: "2.0", method: "exit", params: null }));
assert.equal(await exited, 0, "mgfls did not exit with status 0 after shutdown and exit");
console.log(`server ${init.result.serverInfo.name} ${init.result.serverInfo.version} answered initialize`);
console.log("PASS");
