// The MGF extension: contributes the language (grammar, configuration and snippets come from the
// manifest) and runs the mgfls language server through vscode-languageclient. Everything that can
// be decided without VS Code lives in settings.ts, server_path.ts and restart_policy.ts.
import { execFile } from "node:child_process";
import * as fs from "node:fs";
import * as os from "node:os";
import * as vscode from "vscode";
import {
  CloseAction,
  ConfigurationParams,
  DidChangeConfigurationNotification,
  ErrorAction,
  LanguageClient,
  LanguageClientOptions,
  RevealOutputChannelOn,
  ServerOptions,
} from "vscode-languageclient/node";

import { RestartPolicy } from "./restart_policy";
import { FileSystem, Resolution, resolveServerPath } from "./server_path";
import { RESTART_SETTINGS, ServerSettings, serverSettings } from "./settings";

const SECTION = "mgf";
const LINT_WORKSPACE_LIMIT = 5000;

let client: LanguageClient | undefined;
let output: vscode.OutputChannel;
const policy = new RestartPolicy();

const realFs: FileSystem = {
  isFile: (p) => {
    try {
      return fs.statSync(p).isFile();
    } catch {
      return false;
    }
  },
  isExecutable: (p) => {
    try {
      fs.accessSync(p, fs.constants.X_OK);
      return true;
    } catch {
      return false;
    }
  },
  makeExecutable: (p) => fs.chmodSync(p, 0o755),
};

function currentSettings(): ServerSettings {
  const { settings, problems } = serverSettings(vscode.workspace.getConfiguration(SECTION), {
    home: os.homedir(),
    workspaceFolder: vscode.workspace.workspaceFolders?.[0]?.uri.fsPath,
  });
  for (const p of problems) output.appendLine(`[settings] ${p}`);
  return settings;
}

function locateServer(context: vscode.ExtensionContext): Resolution {
  const setting = vscode.workspace.getConfiguration(SECTION).get<string>("server.path");
  return resolveServerPath(setting, {
    env: process.env,
    platform: process.platform,
    home: os.homedir(),
    extensionPath: context.extensionPath,
    fs: realFs,
  });
}

// Runs `mgfls --version`, so that a binary that cannot start (wrong architecture, missing
// libraries, not mgfls at all) is reported with its own error rather than as a dead connection.
function serverVersion(path: string): Promise<string> {
  return new Promise((resolve, reject) => {
    execFile(path, ["--version"], { timeout: 10000 }, (err, stdout, stderr) => {
      if (err) reject(new Error(`${err.message}${stderr ? `: ${stderr.trim()}` : ""}`));
      else resolve(stdout.trim());
    });
  });
}

async function showStartError(message: string, fix: string): Promise<void> {
  output.appendLine(`[error] ${message} ${fix}`);
  const choice = await vscode.window.showErrorMessage(
    `${message} ${fix}`,
    "Open Settings",
    "Show Output",
  );
  if (choice === "Open Settings")
    await vscode.commands.executeCommand("workbench.action.openSettings", "mgf.server.path");
  else if (choice === "Show Output") output.show(true);
}

async function startClient(context: vscode.ExtensionContext): Promise<void> {
  const found = locateServer(context);
  if (!found.ok) return showStartError(found.message, found.fix);
  for (const note of found.notes) output.appendLine(`[server] ${note}`);
  let version: string;
  try {
    version = await serverVersion(found.path);
  } catch (err) {
    return showStartError(
      `MGF language server ${found.path} (${found.source}) failed to start: ${(err as Error).message}.`,
      "Check that it is an mgfls binary built for this machine, or set mgf.server.path to one.",
    );
  }
  output.appendLine(`[server] using ${found.path} (${found.source}): ${version}`);

  const serverOptions: ServerOptions = { command: found.path, args: [] };
  const clientOptions: LanguageClientOptions = {
    documentSelector: [
      { scheme: "file", language: "mgf" },
      { scheme: "untitled", language: "mgf" },
    ],
    // A function, so that a restart after a crash sends the settings of then, not of the start.
    initializationOptions: () => currentSettings(),
    outputChannel: output,
    revealOutputChannelOn: RevealOutputChannelOn.Never,
    middleware: {
      workspace: {
        // The server pulls section `mgf`; it gets the same normalised object as at initialize.
        configuration: async (params: ConfigurationParams, token, next) => {
          const settings = currentSettings();
          const others = params.items.some((item) => item.section !== SECTION)
            ? await next(params, token)
            : [];
          return params.items.map((item, i) =>
            item.section === SECTION ? settings : Array.isArray(others) ? others[i] : null,
          );
        },
      },
    },
    errorHandler: {
      error: () => ({ action: ErrorAction.Continue }),
      closed: () => {
        const decision = policy.crashed();
        if (decision.restart) {
          output.appendLine(`[server] stopped unexpectedly (${decision.crashes}); restarting`);
          return { action: CloseAction.Restart };
        }
        const message =
          `The MGF language server stopped ${decision.crashes} times in ` +
          `${policy.windowMs / 60000} minutes and will not be restarted. ` +
          "See 'MGF: Show Server Output', then run 'MGF: Restart Server'.";
        void vscode.window.showErrorMessage(message, "Show Output").then((c) => {
          if (c) output.show(true);
        });
        // The client stays, stopped, for 'MGF: Restart Server' to dispose of; settings changes
        // and Lint Workspace look at isRunning().
        return { action: CloseAction.DoNotRestart, message, handled: true };
      },
    },
  };
  client = new LanguageClient(SECTION, "MGF Language Server", serverOptions, clientOptions);
  try {
    await client.start();
  } catch (err) {
    client = undefined;
    return showStartError(
      `MGF language server ${found.path} did not complete initialisation: ${(err as Error).message}.`,
      "See 'MGF: Show Server Output' for its log.",
    );
  }
}

async function stopClient(): Promise<void> {
  const running = client;
  client = undefined;
  if (running) await running.stop().catch(() => undefined);
}

async function restart(context: vscode.ExtensionContext): Promise<void> {
  policy.reset();
  await stopClient();
  await startClient(context);
}

// Opens every .mgf file of the workspace in the background: the client then sends each to the
// server, which publishes its diagnostics to the Problems view.
async function lintWorkspace(): Promise<void> {
  if (!client?.isRunning()) {
    void vscode.window.showWarningMessage("The MGF language server is not running.");
    return;
  }
  await vscode.window.withProgress(
    {
      location: vscode.ProgressLocation.Notification,
      title: "MGF: linting the workspace",
      cancellable: true,
    },
    async (progress, token) => {
      const uris = await vscode.workspace.findFiles(
        "**/*.mgf",
        undefined,
        LINT_WORKSPACE_LIMIT + 1,
        token,
      );
      if (uris.length > LINT_WORKSPACE_LIMIT)
        void vscode.window.showWarningMessage(
          `MGF: more than ${LINT_WORKSPACE_LIMIT} .mgf files; only the first ${LINT_WORKSPACE_LIMIT} are linted.`,
        );
      const files = uris.slice(0, LINT_WORKSPACE_LIMIT);
      let done = 0;
      for (const uri of files) {
        if (token.isCancellationRequested) break;
        await vscode.workspace.openTextDocument(uri);
        ++done;
        progress.report({ message: `${done}/${files.length}`, increment: 100 / files.length });
      }
      // VS Code lets go of documents no editor shows (after about three minutes, and beyond about
      // fifty), and the server clears the diagnostics of a document closed.
      output.appendLine(
        `[lint workspace] opened ${done} of ${files.length} .mgf files; VS Code closes unshown ` +
          "documents after a while (and beyond about 50), which clears their diagnostics: " +
          "mgflint lists a whole workspace's findings",
      );
    },
  );
}

export async function activate(context: vscode.ExtensionContext): Promise<void> {
  output = vscode.window.createOutputChannel("MGF Language Server");
  context.subscriptions.push(
    output,
    vscode.commands.registerCommand("mgf.restartServer", () => restart(context)),
    vscode.commands.registerCommand("mgf.showServerOutput", () => output.show(true)),
    vscode.commands.registerCommand("mgf.lintWorkspace", lintWorkspace),
    vscode.workspace.onDidChangeConfiguration(async (e) => {
      if (!e.affectsConfiguration(SECTION)) return;
      if (RESTART_SETTINGS.some((s) => e.affectsConfiguration(s))) return restart(context);
      // Pushed in the VS Code shape ({"mgf": {...}}); the server also pulls in answer. A client
      // still starting or stopping gets the settings at its next initialize instead.
      if (!client?.isRunning()) return;
      await client
        .sendNotification(DidChangeConfigurationNotification.type, {
          settings: { [SECTION]: currentSettings() },
        })
        .catch((err: Error) => output.appendLine(`[settings] not sent: ${err.message}`));
    }),
    // Restricted settings (server path, preload, include path, contexts) take their workspace values only
    // once the workspace is trusted.
    vscode.workspace.onDidGrantWorkspaceTrust(() => restart(context)),
  );
  await startClient(context);
}

export function deactivate(): Promise<void> {
  return stopClient();
}
