// The extension's settings (section `mgf`) turned into what the language server receives, both as
// initializationOptions and as the answer to its workspace/configuration pull, so the two channels
// always carry the same object. Pure: no `vscode` import, so it is unit-tested under plain Node.
import * as path from "node:path";

export const SEVERITIES = ["error", "warning", "info", "hint", "off"] as const;
export type Severity = (typeof SEVERITIES)[number];

// What the server reads (server/features/diagnostics.cpp, server/analysis/analysis.cpp): the
// same keys as the VS Code settings, nested. Every key is always sent, null where the setting is
// unset (the server's default, or the project's .mgflint.json): the server layers what it is
// sent at initialize, in notifications and in answers to its pulls, newer over older key by key,
// so a key left out would keep the value of an older message, and a setting cleared by the user
// would stay in force. (An empty list is sent as null too: an empty selection is "the defaults",
// not "no rules".)
export interface ServerSettings {
  diagnostics: {
    debounce: { minMs: number; maxMs: number };
    ruleDocumentationUrl: string | null;
  };
  lint: {
    select: string[] | null;
    extendSelect: string[] | null;
    ignore: string[] | null;
    rules: Record<string, Severity> | null;
  };
  preload: string[] | null;
  includePath: string[] | null;
  includerContext: boolean;
  contexts: Record<string, string> | null; // absolute document path -> absolute includer path
}

// The subset of vscode.WorkspaceConfiguration used here (dotted keys below `mgf`).
export interface SettingsReader {
  get(key: string): unknown;
}

export interface PathContext {
  home: string;
  workspaceFolder?: string; // the first workspace folder, base of relative paths
}

export interface SettingsResult {
  settings: ServerSettings;
  problems: string[]; // settings that were ignored or corrected, for the output channel
}

export const DEFAULT_DEBOUNCE = { minMs: 30, maxMs: 300 } as const;

function stringList(read: SettingsReader, key: string, problems: string[]): string[] {
  const value = read.get(key);
  if (value === undefined || value === null) return [];
  if (!Array.isArray(value)) {
    problems.push(`mgf.${key} must be a list of strings; ignored`);
    return [];
  }
  const out: string[] = [];
  for (const item of value) {
    if (typeof item === "string" && item.trim() !== "") out.push(item.trim());
    else problems.push(`mgf.${key}: ${JSON.stringify(item)} is not a non-empty string; ignored`);
  }
  return out;
}

function milliseconds(read: SettingsReader, key: string, fallback: number, problems: string[]) {
  const value = read.get(key);
  if (value === undefined || value === null) return fallback;
  // (The server takes anything above a minute for its default, too.)
  if (typeof value !== "number" || !Number.isFinite(value) || value < 0 || value > 60000) {
    problems.push(`mgf.${key} must be a number of milliseconds from 0 to 60000; using ${fallback}`);
    return fallback;
  }
  return Math.round(value);
}

// `~` and `${workspaceFolder}` are expanded; a relative path is taken from the workspace folder
// (the server's working directory is not something the user chose).
export function resolveSettingPath(p: string, ctx: PathContext): string {
  let out = p;
  if (out === "~" || out.startsWith("~/")) out = path.join(ctx.home, out.slice(1));
  if (ctx.workspaceFolder) out = out.split("${workspaceFolder}").join(ctx.workspaceFolder);
  if (!path.isAbsolute(out) && ctx.workspaceFolder) out = path.join(ctx.workspaceFolder, out);
  return out;
}

export function serverSettings(read: SettingsReader, ctx: PathContext): SettingsResult {
  const problems: string[] = [];
  let minMs = milliseconds(read, "diagnostics.debounce.minMs", DEFAULT_DEBOUNCE.minMs, problems);
  let maxMs = milliseconds(read, "diagnostics.debounce.maxMs", DEFAULT_DEBOUNCE.maxMs, problems);
  if (minMs > maxMs) {
    problems.push(
      `mgf.diagnostics.debounce.minMs (${minMs}) is above maxMs (${maxMs}); using ${minMs} for both`,
    );
    maxMs = minMs;
  }
  const settings: ServerSettings = {
    diagnostics: { debounce: { minMs, maxMs }, ruleDocumentationUrl: null },
    lint: { select: null, extendSelect: null, ignore: null, rules: null },
    preload: null,
    includePath: null,
    includerContext: true,
    contexts: null,
  };
  const orNull = <T>(list: T[]) => (list.length ? list : null);

  const url = read.get("diagnostics.ruleDocumentationUrl");
  if (typeof url === "string" && url.trim() !== "")
    settings.diagnostics.ruleDocumentationUrl = url.trim();

  // An empty selection means "the defaults" (or the project's .mgflint.json), not "no rules".
  settings.lint.select = orNull(stringList(read, "lint.select", problems));
  settings.lint.extendSelect = orNull(stringList(read, "lint.extendSelect", problems));
  settings.lint.ignore = orNull(stringList(read, "lint.ignore", problems));

  const rules = read.get("lint.rules");
  if (rules !== undefined && rules !== null) {
    if (typeof rules !== "object" || Array.isArray(rules)) {
      problems.push("mgf.lint.rules must map rule codes or names to a severity; ignored");
    } else {
      const out: Record<string, Severity> = {};
      for (const [rule, severity] of Object.entries(rules as Record<string, unknown>)) {
        if (typeof severity === "string" && (SEVERITIES as readonly string[]).includes(severity))
          out[rule] = severity as Severity;
        else
          problems.push(
            `mgf.lint.rules.${rule}: ${JSON.stringify(severity)} is not one of ${SEVERITIES.join(", ")}; ignored`,
          );
      }
      if (Object.keys(out).length) settings.lint.rules = out;
    }
  }

  settings.preload = orNull(
    stringList(read, "preload", problems).map((p) => resolveSettingPath(p, ctx)),
  );
  settings.includePath = orNull(
    stringList(read, "includePath", problems).map((p) => resolveSettingPath(p, ctx)),
  );

  const includerContext = read.get("includerContext");
  if (includerContext === false) settings.includerContext = false;
  else if (includerContext !== undefined && includerContext !== null && includerContext !== true)
    problems.push("mgf.includerContext must be true or false; using true");
  const contexts = read.get("contexts");
  if (contexts !== undefined && contexts !== null) {
    if (typeof contexts !== "object" || Array.isArray(contexts)) {
      problems.push("mgf.contexts must map document paths to includer paths; ignored");
    } else {
      const out: Record<string, string> = {};
      for (const [doc, includer] of Object.entries(contexts as Record<string, unknown>)) {
        if (typeof includer === "string" && includer.trim() !== "")
          out[resolveSettingPath(doc, ctx)] = resolveSettingPath(includer.trim(), ctx);
        else problems.push(`mgf.contexts.${doc}: ${JSON.stringify(includer)} is not a path; ignored`);
      }
      if (Object.keys(out).length) settings.contexts = out;
    }
  }
  return { settings, problems };
}

// Settings whose change needs a new server process rather than a configuration notification.
export const RESTART_SETTINGS = ["mgf.server.path"] as const;
