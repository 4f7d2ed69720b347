// Which mgfls binary to run. Order: the MGF_SERVER_PATH environment variable (for debugging the
// extension against a fresh build), the `mgf.server.path` setting, the binary bundled in the
// platform-specific .vsix (`server/mgfls`), then `mgfls` on PATH. An explicit choice that does not
// work is an error, never a silent fallback to another binary. Pure apart from the injected file
// system, so it is unit-tested under plain Node.
import * as path from "node:path";

export interface FileSystem {
  isFile(p: string): boolean;
  isExecutable(p: string): boolean;
  makeExecutable(p: string): void; // may throw
}

export interface PathEnvironment {
  env: Record<string, string | undefined>;
  platform: string; // process.platform
  home: string;
  extensionPath: string;
  fs: FileSystem;
}

export type ServerSource = "environment" | "setting" | "bundled" | "PATH";

export type Resolution =
  | { ok: true; path: string; source: ServerSource; notes: string[] }
  | { ok: false; message: string; fix: string };

export const SERVER_NAME = "mgfls";

function executableName(platform: string): string {
  return platform === "win32" ? `${SERVER_NAME}.exe` : SERVER_NAME;
}

export function bundledServerPath(extensionPath: string, platform: string): string {
  return path.join(extensionPath, "server", executableName(platform));
}

function expandHome(p: string, home: string): string {
  if (p === "~") return home;
  if (p.startsWith("~/") || p.startsWith("~\\")) return path.join(home, p.slice(2));
  return p;
}

function searchPath(name: string, e: PathEnvironment): string | undefined {
  const separator = e.platform === "win32" ? ";" : ":";
  const dirs = (e.env.PATH ?? e.env.Path ?? "").split(separator).filter((d) => d !== "");
  const names =
    e.platform === "win32" && !name.toLowerCase().endsWith(".exe") ? [`${name}.exe`, name] : [name];
  for (const dir of dirs)
    for (const n of names) {
      const candidate = path.join(dir, n);
      if (e.fs.isFile(candidate) && e.fs.isExecutable(candidate)) return candidate;
    }
  return undefined;
}

const BUILD_HINT =
  "build it with `cmake --preset release && cmake --build --preset release --target mgfls` " +
  "(it is then build/release/server/mgfls)";

function explicit(value: string, source: ServerSource, e: PathEnvironment): Resolution {
  const what = source === "environment" ? "MGF_SERVER_PATH" : "the setting mgf.server.path";
  const p = expandHome(value.trim(), e.home);
  // A bare name is looked up on PATH, as a shell would.
  if (!p.includes("/") && !p.includes("\\")) {
    const found = searchPath(p, e);
    if (found) return { ok: true, path: found, source, notes: [`${what}: ${p} found at ${found}`] };
    return {
      ok: false,
      message: `MGF language server: ${what} names "${p}", which is not on PATH.`,
      fix: `Set ${what} to the absolute path of mgfls, or clear it to use the bundled server.`,
    };
  }
  if (!path.isAbsolute(p))
    return {
      ok: false,
      message: `MGF language server: ${what} is "${value}", a relative path.`,
      fix: `Set ${what} to an absolute path (\`~/\` is expanded).`,
    };
  if (!e.fs.isFile(p))
    return {
      ok: false,
      message: `MGF language server: ${what} names ${p}, which does not exist.`,
      fix: `Correct ${what}, or ${BUILD_HINT}.`,
    };
  if (!e.fs.isExecutable(p))
    return {
      ok: false,
      message: `MGF language server: ${p} (from ${what}) is not executable.`,
      fix: `Run \`chmod +x ${p}\`.`,
    };
  return { ok: true, path: p, source, notes: [] };
}

export function resolveServerPath(setting: string | undefined, e: PathEnvironment): Resolution {
  const fromEnv = e.env.MGF_SERVER_PATH;
  if (fromEnv && fromEnv.trim() !== "") return explicit(fromEnv, "environment", e);
  if (setting && setting.trim() !== "") return explicit(setting, "setting", e);

  const bundled = bundledServerPath(e.extensionPath, e.platform);
  if (e.fs.isFile(bundled)) {
    const notes: string[] = [];
    // Some unpackers drop the executable bit; restore it rather than fail.
    if (!e.fs.isExecutable(bundled)) {
      try {
        e.fs.makeExecutable(bundled);
        notes.push(`restored the executable bit of ${bundled}`);
      } catch (err) {
        return {
          ok: false,
          message: `MGF language server: the bundled ${bundled} is not executable (${String(err)}).`,
          fix: "Reinstall the extension, or set mgf.server.path to an mgfls binary.",
        };
      }
    }
    return { ok: true, path: bundled, source: "bundled", notes };
  }

  const onPath = searchPath(SERVER_NAME, e);
  if (onPath) return { ok: true, path: onPath, source: "PATH", notes: [] };

  return {
    ok: false,
    message:
      "MGF language server not found: this installation of the extension has no bundled mgfls " +
      "(it is not a platform-specific .vsix for this machine) and there is none on PATH.",
    fix: `Set mgf.server.path to an mgfls binary, or ${BUILD_HINT}, or install the .vsix built for this platform.`,
  };
}
