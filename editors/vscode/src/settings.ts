// The extension's settings (section `mgf`) turned into what the language server receives, both as
// initializationOptions and as the answer to its workspace/configuration pull, so the two channels
// always carry the same object. Pure: no `vscode` import, so it is unit-tested under plain Node.
import * as path from "node:path";

export const SEVERITIES = ["error", "warning", "info", "hint", "off"] as const;
export type Severity = (typeof SEVERITIES)[number];

// What the server reads today (server/features/diagnostics.cpp) and what the linter's options
// will be read from: the same keys as the VS Code settings, nested.
export interface ServerSettings {
  diagnostics: {
    debounce: { minMs: number; maxMs: number };
    ruleDocumentationUrl?: string;
  };
  lint: { select?: string[]; ignore?: string[]; rules?: Record<string, Severity> };
  preload?: string[];
  includePath?: string[];
  includerContext?: boolean; // sent only when turned off (the server's default is on)
  contexts?: Record<string, string>; // absolute document path -> absolute includer path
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
  if (typeof value !== "number" || !Number.isFinite(value) || value < 0) {
    problems.push(`mgf.${key} must be a number of milliseconds, at least 0; using ${fallback}`);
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
  const settings: ServerSettings = { diagnostics: { debounce: { minMs, maxMs } }, lint: {} };

  const url = read.get("diagnostics.ruleDocumentationUrl");
  if (typeof url === "string" && url.trim() !== "")
    settings.diagnostics.ruleDocumentationUrl = url.trim();

  // An empty selection means "the defaults" (or the project's .mgflint.json), not "no rules".
  const select = stringList(read, "lint.select", problems);
  if (select.length) settings.lint.select = select;
  const ignore = stringList(read, "lint.ignore", problems);
  if (ignore.length) settings.lint.ignore = ignore;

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

  const preload = stringList(read, "preload", problems).map((p) => resolveSettingPath(p, ctx));
  if (preload.length) settings.preload = preload;
  const includePath = stringList(read, "includePath", problems).map((p) =>
    resolveSettingPath(p, ctx),
  );
  if (includePath.length) settings.includePath = includePath;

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
