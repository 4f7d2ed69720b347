// Settings → what the server receives (initializationOptions and the workspace/configuration
// answer), with the server's own defaults and the normalisations the extension promises.
import assert from "node:assert/strict";
import { test } from "node:test";

import { DEFAULT_DEBOUNCE, resolveSettingPath, serverSettings, SettingsReader } from "../settings";

function reader(values: Record<string, unknown>): SettingsReader {
  return { get: (key) => values[key] };
}
const ctx = { home: "/home/u", workspaceFolder: "/ws" };

// What an unset or cleared setting is sent as: every key, null where unset, so that it replaces
// what an older message said (the server layers messages key by key).
const UNSET = {
  diagnostics: { debounce: { ...DEFAULT_DEBOUNCE }, ruleDocumentationUrl: null },
  lint: { select: null, extendSelect: null, ignore: null, rules: null },
  preload: null,
  includePath: null,
  includerContext: true,
  contexts: null,
};

test("defaults: the server's own debounce bounds, every other key present and null", () => {
  const { settings, problems } = serverSettings(reader({}), ctx);
  assert.deepEqual(settings, UNSET);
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
      "lint.extendSelect": ["MGF6"],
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
      extendSelect: ["MGF6"],
      ignore: ["MGF205"],
      rules: { MGF407: "off", "unused-definition": "hint" },
    },
    preload: ["/ws/lib/materials.mgf", "/home/u/mgf/colours.mgf", "/abs/v.mgf"],
    includePath: ["/ws/shared", "/common"],
    includerContext: false,
    contexts: { "/ws/parts/room.mgf": "/ws/scene.mgf", "/abs/lib.mgf": "/home/u/scenes/a.mgf" },
  });
});

test("cleared settings are sent as null: empty lists and tables mean the defaults", () => {
  const { settings } = serverSettings(
    reader({
      "lint.select": [],
      "lint.extendSelect": [],
      "lint.ignore": [],
      preload: [],
      includePath: [],
      "lint.rules": {},
      contexts: {},
      includerContext: true,
      "diagnostics.ruleDocumentationUrl": " ",
    }),
    ctx,
  );
  assert.deepEqual(settings, UNSET);
  // JSON keeps the nulls (undefined members would be dropped on the wire).
  assert.deepEqual(JSON.parse(JSON.stringify(settings)), UNSET);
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
  assert.equal(settings.lint.select, null);
  assert.deepEqual(settings.lint.ignore, ["MGF2"]);
  assert.deepEqual(settings.lint.rules, { MGF102: "error" });
  assert.equal(problems.length, 6, problems.join("\n"));
  assert.ok(problems.some((p) => p.includes("mgf.lint.rules.MGF101")));
});

test("delays above a minute are refused, as the server refuses them", () => {
  const { settings, problems } = serverSettings(
    reader({ "diagnostics.debounce.minMs": 60000, "diagnostics.debounce.maxMs": 60001 }),
    ctx,
  );
  assert.deepEqual(settings.diagnostics.debounce, { minMs: 60000, maxMs: 60000 });
  assert.ok(problems.some((p) => p.includes("mgf.diagnostics.debounce.maxMs")), problems.join("\n"));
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
