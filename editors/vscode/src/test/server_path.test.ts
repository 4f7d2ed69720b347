// Which server binary the extension runs, and the error (with its fix) when there is none.
import assert from "node:assert/strict";
import { test } from "node:test";

import { bundledServerPath, PathEnvironment, resolveServerPath } from "../server_path";

// An in-memory file system: path → executable?
function environment(files: Record<string, boolean>, env: Record<string, string> = {}) {
  const chmodded: string[] = [];
  const e: PathEnvironment = {
    env: { PATH: "/usr/local/bin:/usr/bin", ...env },
    platform: "linux",
    home: "/home/u",
    extensionPath: "/ext",
    fs: {
      isFile: (p) => p in files,
      isExecutable: (p) => files[p] === true,
      makeExecutable: (p) => {
        if (!(p in files)) throw new Error("ENOENT");
        files[p] = true;
        chmodded.push(p);
      },
    },
  };
  return { e, chmodded };
}

test("the bundled server is used when nothing is configured", () => {
  const { e } = environment({ "/ext/server/mgfls": true, "/usr/bin/mgfls": true });
  const r = resolveServerPath("", e);
  assert.deepEqual(r, { ok: true, path: "/ext/server/mgfls", source: "bundled", notes: [] });
});

test("a lost executable bit on the bundled server is restored", () => {
  const { e, chmodded } = environment({ "/ext/server/mgfls": false });
  const r = resolveServerPath(undefined, e);
  assert.equal(r.ok && r.source, "bundled");
  assert.deepEqual(chmodded, ["/ext/server/mgfls"]);
});

test("without a bundled server, mgfls on PATH", () => {
  const { e } = environment({ "/usr/bin/mgfls": true, "/usr/local/bin/mgfls": false });
  const r = resolveServerPath(undefined, e);
  assert.deepEqual(r, { ok: true, path: "/usr/bin/mgfls", source: "PATH", notes: [] });
});

test("the setting wins over the bundled server, with ~ expanded", () => {
  const { e } = environment({ "/ext/server/mgfls": true, "/home/u/mgf/build/mgfls": true });
  const r = resolveServerPath("~/mgf/build/mgfls", e);
  assert.deepEqual(r, { ok: true, path: "/home/u/mgf/build/mgfls", source: "setting", notes: [] });
});

test("MGF_SERVER_PATH wins over the setting", () => {
  const { e } = environment({ "/dev/mgfls": true, "/set/mgfls": true }, { MGF_SERVER_PATH: "/dev/mgfls" });
  const r = resolveServerPath("/set/mgfls", e);
  assert.equal(r.ok && r.source, "environment");
  assert.equal(r.ok && r.path, "/dev/mgfls");
});

test("a configured path that does not exist is an error naming the setting, not a fallback", () => {
  const { e } = environment({ "/ext/server/mgfls": true });
  const r = resolveServerPath("/nowhere/mgfls", e);
  assert.equal(r.ok, false);
  if (!r.ok) {
    assert.match(r.message, /mgf\.server\.path/);
    assert.match(r.message, /\/nowhere\/mgfls/);
    assert.match(r.fix, /cmake --build --preset release --target mgfls/);
  }
});

test("a configured file that is not executable says how to fix it", () => {
  const { e } = environment({ "/opt/mgfls": false });
  const r = resolveServerPath("/opt/mgfls", e);
  assert.equal(r.ok, false);
  if (!r.ok) assert.match(r.fix, /chmod \+x \/opt\/mgfls/);
});

test("a bare name in the setting is looked up on PATH; a relative path is refused", () => {
  const { e } = environment({ "/usr/local/bin/mgfls-dev": true });
  const r = resolveServerPath("mgfls-dev", e);
  assert.equal(r.ok && r.path, "/usr/local/bin/mgfls-dev");
  const rel = resolveServerPath("build/mgfls", e);
  assert.equal(rel.ok, false);
  if (!rel.ok) assert.match(rel.message, /relative/);
});

test("nothing anywhere: an error that names the setting and the build command", () => {
  const { e } = environment({});
  const r = resolveServerPath(undefined, e);
  assert.equal(r.ok, false);
  if (!r.ok) {
    assert.match(r.message, /not found/);
    assert.match(r.fix, /mgf\.server\.path/);
    assert.match(r.fix, /build\/release\/server\/mgfls/);
  }
});

test("Windows: the bundled binary and PATH entries carry .exe", () => {
  assert.equal(bundledServerPath("/ext", "win32").endsWith("mgfls.exe"), true);
  const { e } = environment({ "/tools/mgfls.exe": true }, { PATH: "/tools" });
  e.platform = "win32";
  e.env = { Path: "/tools" };
  const r = resolveServerPath(undefined, e);
  assert.equal(r.ok && r.path, "/tools/mgfls.exe");
});
