// Settings → what the server receives (initializationOptions and the workspace/configuration
// answer), with the server's own defaults and the normalisations the extension promises.
import assert from "node:assert/strict";
import { test } from "node:test";

import { DEFAULT_DEBOUNCE, resolveSettingPath, serverSettings, SettingsReader } from "../settings";

function reader(values: Record<string, unknown>): SettingsReader {
  return { get: (key) => values[key] };
}
const ctx = { home: "/home/u", workspaceFolder: "/ws" };

test("defaults: the server's own debounce bounds and nothing else", () => {
  const { settings, problems } = serverSettings(reader({}), ctx);
  assert.deepEqual(settings, { diagnostics: { debounce: { ...DEFAULT_DEBOUNCE } }, lint: {} });
  assert.deepEqual(problems, []);
  // The defaults match server/features/diagnostics.cpp (30 and 300 ms).
  assert.deepEqual(DEFAULT_DEBOUNCE, { minMs: 30, maxMs: 300 });
});

test("every setting lands under the key the server reads", () => {
  const { settings, problems } = serverSettings(
    reader({
      "diagnostics.debounce.minMs": 10,
      "diagnostics.debounce.maxMs": 120.4,
      "diagnostics.ruleDocumentationUrl": " https://example.org/rules#{code} ",
      "lint.select": ["MGF1", "references"],
      "lint.ignore": ["MGF205"],
      "lint.rules": { MGF407: "off", "unused-definition": "hint" },
      preload: ["lib/materials.mgf", "~/mgf/colours.mgf", "/abs/v.mgf"],
      includePath: ["${workspaceFolder}/shared", "../common"],
      includerContext: false,
      contexts: { "parts/room.mgf": "scene.mgf", "/abs/lib.mgf": "~/scenes/a.mgf" },
    }),
    ctx,
  );
  assert.deepEqual(problems, []);
  assert.deepEqual(settings, {
    diagnostics: {
      debounce: { minMs: 10, maxMs: 120 },
      ruleDocumentationUrl: "https://example.org/rules#{code}",
    },
    lint: {
      select: ["MGF1", "references"],
      ignore: ["MGF205"],
      rules: { MGF407: "off", "unused-definition": "hint" },
    },
    preload: ["/ws/lib/materials.mgf", "/home/u/mgf/colours.mgf", "/abs/v.mgf"],
    includePath: ["/ws/shared", "/common"],
    includerContext: false,
    contexts: { "/ws/parts/room.mgf": "/ws/scene.mgf", "/abs/lib.mgf": "/home/u/scenes/a.mgf" },
  });
});

test("empty lists mean the defaults, so they are not sent", () => {
  const { settings } = serverSettings(
    reader({ "lint.select": [], "lint.ignore": [], preload: [], includePath: [], "lint.rules": {} }),
    ctx,
  );
  assert.equal(settings.lint.select, undefined);
  assert.equal(settings.lint.rules, undefined);
  assert.equal(settings.preload, undefined);
  assert.equal(settings.includePath, undefined);
});

test("bad values are dropped and reported, never sent", () => {
  const { settings, problems } = serverSettings(
    reader({
      "diagnostics.debounce.minMs": -5,
      "diagnostics.debounce.maxMs": "fast",
      "lint.select": "MGF1",
      "lint.ignore": ["MGF2", 7, ""],
      "lint.rules": { MGF101: "fatal", MGF102: "error" },
    }),
    ctx,
  );
  assert.deepEqual(settings.diagnostics.debounce, DEFAULT_DEBOUNCE);
  assert.equal(settings.lint.select, undefined);
  assert.deepEqual(settings.lint.ignore, ["MGF2"]);
  assert.deepEqual(settings.lint.rules, { MGF102: "error" });
  assert.equal(problems.length, 6, problems.join("\n"));
  assert.ok(problems.some((p) => p.includes("mgf.lint.rules.MGF101")));
});

test("a minimum above the maximum is corrected, and said so", () => {
  const { settings, problems } = serverSettings(
    reader({ "diagnostics.debounce.minMs": 500, "diagnostics.debounce.maxMs": 100 }),
    ctx,
  );
  assert.deepEqual(settings.diagnostics.debounce, { minMs: 500, maxMs: 500 });
  assert.equal(problems.length, 1);
});

test("paths: relative ones need a workspace folder to be resolved", () => {
  assert.equal(resolveSettingPath("a.mgf", { home: "/h" }), "a.mgf");
  assert.equal(resolveSettingPath("~", { home: "/h" }), "/h");
  assert.equal(resolveSettingPath("${workspaceFolder}/x", { home: "/h", workspaceFolder: "/w" }), "/w/x");
});
