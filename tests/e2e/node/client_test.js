// Microsoft's own LSP client libraries (vscode-jsonrpc + vscode-languageserver-protocol, the
// protocol layer of VS Code's language client) driving mgfls over stdio. Covers what the headless
// editors cannot: both position encodings, several changes per didChange, JSON-RPC error codes,
// cancellation, the configuration pull, dynamic registration and watched-file events, related
// information and codeDescription, completion, signature help, code actions, rename, and the
// exit status.
//   usage: node client_test.js MGFLS FIXTURE_DIR
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const path = require('path');
const p = require('vscode-languageserver-protocol/node');

const [mgfls, fixtures] = process.argv.slice(2);
let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
}

// Resolves with the first publishDiagnostics for `uri` that satisfies `pred`.
function diagnosticsWaiter(conn) {
  const seen = [];
  const waiting = [];
  conn.onNotification(p.PublishDiagnosticsNotification.type, (params) => {
    seen.push(params);
    for (const w of waiting.splice(0)) if (!w(params)) waiting.push(w);
  });
  return (uri, pred, ms = 10000) =>
    new Promise((resolve, reject) => {
      for (const s of seen) if (s.uri === uri && pred(s)) return resolve(s);
      const timer = setTimeout(() => reject(new Error(`no matching diagnostics for ${uri}`)), ms);
      waiting.push((s) => {
        if (s.uri !== uri || !pred(s)) return false;
        clearTimeout(timer);
        resolve(s);
        return true;
      });
    });
}

async function errorCode(promise) {
  try {
    await promise;
    return 0;
  } catch (e) {
    return e.code;
  }
}

async function session(encoding) {
  const label = `[${encoding}]`;
  const child = spawn(mgfls, [], { stdio: ['pipe', 'pipe', 'ignore'] });
  const exited = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
  const conn = p.createProtocolConnection(new p.StreamMessageReader(child.stdout),
                                          new p.StreamMessageWriter(child.stdin));
  const waitDiagnostics = diagnosticsWaiter(conn);
  const registrations = [];
  let registered;
  const registration = new Promise((resolve) => (registered = resolve));
  conn.onRequest(p.RegistrationRequest.type, (params) => {
    registrations.push(...params.registrations);
    registered();
    return null;
  });
  conn.onRequest(p.ConfigurationRequest.type, (params) =>
    params.items.map((item) => (item.section === 'mgf' ? { lint: { fromNode: true } } : null)));
  conn.listen();

  check(await errorCode(conn.sendRequest('textDocument/hover', {
          textDocument: { uri: 'file:///x.mgf' }, position: { line: 0, character: 0 } })) === -32002,
        `${label} a request before initialize gets ServerNotInitialized`);

  const init = await conn.sendRequest(p.InitializeRequest.type, {
    processId: process.pid, rootUri: 'file://' + fixtures, workspaceFolders: null,
    initializationOptions: { diagnostics: { ruleDocumentationUrl: 'https://example.invalid/RULES.md#{code}' } },
    capabilities: {
      general: encoding === 'utf-8' ? { positionEncodings: ['utf-8', 'utf-16'] } : {},
      textDocument: {
        publishDiagnostics: { relatedInformation: true, versionSupport: true, codeDescriptionSupport: true },
        hover: { contentFormat: ['markdown', 'plaintext'] },
        // One session gets the outline as a tree, the other as a flat list.
        documentSymbol: { hierarchicalDocumentSymbolSupport: encoding === 'utf-8' },
        synchronization: { dynamicRegistration: false },
        codeAction: { codeActionLiteralSupport: { codeActionKind: { valueSet: ['quickfix', 'source.fixAll'] } } },
      },
      workspace: { configuration: true, didChangeWatchedFiles: { dynamicRegistration: true } },
    },
  });
  check(init.capabilities.positionEncoding === encoding, `${label} negotiated ${init.capabilities.positionEncoding}`);
  check(init.capabilities.textDocumentSync.change === p.TextDocumentSyncKind.Incremental &&
        init.capabilities.hoverProvider === true, `${label} incremental sync and hover advertised`);
  check(init.serverInfo.name === 'mgfls', `${label} serverInfo`);
  await conn.sendNotification(p.InitializedNotification.type, {});

  // Diagnostics after non-ASCII text: `sph é😀 1 2` has a surplus argument `2` at byte 13, which
  // is UTF-16 column 10.
  const file = path.join(fixtures, 'unicode.mgf');
  const uri = 'file://' + file;
  await conn.sendNotification(p.DidOpenTextDocumentNotification.type, {
    textDocument: { uri, languageId: 'mgf', version: 1, text: fs.readFileSync(file, 'utf8') } });
  const d1 = await waitDiagnostics(uri, (d) => d.version === 1);
  const surplus = d1.diagnostics.find((d) => d.code === 'MGF102');
  const col2 = encoding === 'utf-8' ? 13 : 10;
  check(surplus && surplus.range.start.line === 3 && surplus.range.start.character === col2 &&
        surplus.range.end.character === col2 + 1, `${label} MGF102 at 3:${col2}`);
  check(surplus && surplus.severity === p.DiagnosticSeverity.Error && surplus.source === 'mgf',
        `${label} severity and source`);
  check(surplus && surplus.codeDescription &&
        surplus.codeDescription.href === 'https://example.invalid/RULES.md#MGF102',
        `${label} codeDescription from initializationOptions`);
  const nonAscii = d1.diagnostics.find((d) => d.code === 'MGF504');
  check(nonAscii && nonAscii.severity === p.DiagnosticSeverity.Information &&
        nonAscii.range.start.character === 5, `${label} MGF504 is information at 0:5`);

  // Hover on the radius `1` (UTF-16 column 8, byte 11).
  const col1 = encoding === 'utf-8' ? 11 : 8;
  const hover = await conn.sendRequest(p.HoverRequest.type, { textDocument: { uri }, position: { line: 3, character: col1 } });
  check(hover && hover.contents.kind === 'markdown' &&
        hover.contents.value.startsWith('`sph` vc **radius**\n\n**radius**: radius (m)'), `${label} hover on the radius`);
  check(hover && hover.range.start.character === col1 && hover.range.end.character === col1 + 1,
        `${label} hover range in ${encoding}`);

  // Two changes in one notification, in the negotiated encoding: delete " 2", then add a line.
  await conn.sendNotification(p.DidChangeTextDocumentNotification.type, {
    textDocument: { uri, version: 2 },
    contentChanges: [
      { range: { start: { line: 3, character: col1 + 1 }, end: { line: 3, character: col1 + 3 } }, text: '' },
      { range: { start: { line: 4, character: 0 }, end: { line: 4, character: 0 } }, text: 'Sph x 1\n' },
    ],
  });
  const d2 = await waitDiagnostics(uri, (d) => d.version === 2);
  check(!d2.diagnostics.some((d) => d.code === 'MGF102') &&
        d2.diagnostics.some((d) => d.code === 'MGF101' && d.range.start.line === 4),
        `${label} diagnostics after two incremental changes`);

  // A layout edit (two blanks before the new line's keyword): the server reuses its model, and
  // the finding moves with the word.
  await conn.sendNotification(p.DidChangeTextDocumentNotification.type, {
    textDocument: { uri, version: 3 },
    contentChanges: [{ range: { start: { line: 4, character: 0 }, end: { line: 4, character: 0 } }, text: '  ' }],
  });
  const d3 = await waitDiagnostics(uri, (d) => d.version === 3);
  check(d3.diagnostics.some((d) => d.code === 'MGF101' && d.range.start.line === 4 &&
                                   d.range.start.character === 2) &&
        d3.diagnostics.length === d2.diagnostics.length, `${label} diagnostics follow a layout edit`);
  const reuse = await conn.sendRequest('mgf/serverStatus', {});
  check(reuse.diagnostics.layoutReuses >= 1 && reuse.diagnostics.documents[uri].lastAnalysis === 'layout',
        `${label} the layout edit reused the model (serverStatus)`);

  // JSON-RPC errors; the session goes on after each.
  check(await errorCode(conn.sendRequest('textDocument/hover', { textDocument: { uri }, position: { line: 'x', character: 0 } })) === -32602,
        `${label} wrong parameter type gets InvalidParams`);
  check(await errorCode(conn.sendRequest('mgf/noSuchMethod', {})) === -32601, `${label} unknown method gets MethodNotFound`);
  check(await errorCode(conn.sendRequest(p.InitializeRequest.type, { processId: null, rootUri: null, capabilities: {} })) === -32600,
        `${label} a second initialize gets InvalidRequest`);

  // Cancellation: a hover queued behind the analysis of a large document, cancelled at once.
  const bigUri = 'file:///tmp/mgfls-e2e-big.mgf';
  const big = 'v a =\n\tp 0 0 0\n' + 'sph a 1\n'.repeat(1500000);
  await conn.sendNotification(p.DidOpenTextDocumentNotification.type, {
    textDocument: { uri: bigUri, languageId: 'mgf', version: 1, text: big } });
  const source = new p.CancellationTokenSource();
  const pending = conn.sendRequest(p.HoverRequest.type, { textDocument: { uri: bigUri }, position: { line: 2, character: 0 } }, source.token);
  source.cancel();
  let outcome;
  try {
    outcome = (await pending) ? 'answered' : 'null';
  } catch (e) {
    outcome = e.code === -32800 ? 'cancelled' : `error ${e.code}`;
  }
  console.log(`     ${label} hover cancelled immediately after sending: ${outcome}`);
  check(outcome === 'cancelled' || outcome === 'answered', `${label} cancellation answered with RequestCancelled or a result`);
  await waitDiagnostics(bigUri, (d) => d.version === 1, 30000);
  await conn.sendNotification(p.DidCloseTextDocumentNotification.type, { textDocument: { uri: bigUri } });

  // Dynamic registration, then watched-file events.
  await Promise.race([registration, new Promise((r) => setTimeout(r, 5000))]);
  const watch = registrations.find((r) => r.method === 'workspace/didChangeWatchedFiles');
  check(watch && watch.registerOptions.watchers.some((w) => w.globPattern === '**/*.mgf'),
        `${label} file watchers registered for **/*.mgf`);
  await conn.sendNotification(p.DidChangeWatchedFilesNotification.type, {
    changes: [{ uri: 'file://' + path.join(fixtures, 'lib.mgf'), type: p.FileChangeType.Changed }] });

  const status = await conn.sendRequest('mgf/serverStatus', {});
  check(status.settings.pulled && status.settings.pulled.lint.fromNode === true, `${label} configuration pulled`);
  check(status.settings.initializationOptions.diagnostics.ruleDocumentationUrl.startsWith('https://'),
        `${label} initializationOptions stored`);
  check(status.watchedFiles.registered === true && status.watchedFiles.events === 1,
        `${label} watched-file event received`);
  check(status.documents.length === 1 && status.documents[0].version === 3, `${label} one open document, version 3`);
  // The watched-file event re-analyses the open document.
  await waitDiagnostics(uri, (d) => d.version === 3 && d !== d3);

  await conn.sendNotification(p.DidCloseTextDocumentNotification.type, { textDocument: { uri } });
  const cleared = await waitDiagnostics(uri, (d) => d.diagnostics.length === 0 && d.version === undefined);
  check(cleared.diagnostics.length === 0, `${label} diagnostics cleared on close`);

  // Navigation across an include (nav_scene.mgf includes nav_lib.mgf).
  const scene = path.join(fixtures, 'nav_scene.mgf');
  const sceneUri = 'file://' + scene, libUri = 'file://' + path.join(fixtures, 'nav_lib.mgf');
  await conn.sendNotification(p.DidOpenTextDocumentNotification.type, {
    textDocument: { uri: sceneUri, languageId: 'mgf', version: 1, text: fs.readFileSync(scene, 'utf8') } });
  const clean = await waitDiagnostics(sceneUri, (d) => d.version === 1);
  check(clean.diagnostics.length === 0, `${label} nav_scene.mgf is clean`);
  const at = (line, character) => ({ textDocument: { uri: sceneUri }, position: { line, character } });
  const where = (l) => l ? `${path.basename(l.uri)}@${l.range.start.line}:${l.range.start.character}-` +
                           `${l.range.end.line}:${l.range.end.character}` : 'none';
  let loc = await conn.sendRequest(p.DefinitionRequest.type, at(7, 4));
  check(where(loc) === 'nav_lib.mgf@3:2-3:4', `${label} definition of p0 in the included file: ${where(loc)}`);
  loc = await conn.sendRequest(p.DeclarationRequest.type, at(3, 3));
  check(where(loc) === 'nav_lib.mgf@1:2-1:6', `${label} declaration of the colour warm: ${where(loc)}`);
  loc = await conn.sendRequest(p.DefinitionRequest.type, at(1, 4));
  check(loc && loc.uri === libUri && where(loc) === 'nav_lib.mgf@0:0-0:0', `${label} definition of an include path is the file`);
  loc = await conn.sendRequest(p.DefinitionRequest.type, at(8, 1));
  check(where(loc) === 'nav_scene.mgf@5:0-5:2', `${label} definition of a closing xf: ${where(loc)}`);
  const refs = await conn.sendRequest(p.ReferencesRequest.type, { ...at(6, 3), context: { includeDeclaration: true } });
  check(refs.map(where).join(' ') === 'nav_scene.mgf@2:2-2:6 nav_scene.mgf@6:3-6:7',
        `${label} references of wall with its declaration: ${refs.map(where).join(' ')}`);
  const uses = await conn.sendRequest(p.ReferencesRequest.type, { ...at(7, 7), context: { includeDeclaration: false } });
  check(uses.map(where).join(' ') === 'nav_scene.mgf@7:6-7:8', `${label} references of p1 without its declaration`);
  const marks = await conn.sendRequest(p.DocumentHighlightRequest.type, at(2, 3));
  check(marks.map((h) => `${h.range.start.line}:${h.kind}`).join(' ') === '2:3 6:2', `${label} highlight: write, then read`);
  const links = await conn.sendRequest(p.DocumentLinkRequest.type, { textDocument: { uri: sceneUri } });
  check(links.length === 1 && links[0].target === libUri && links[0].range.start.character === 2,
        `${label} a document link on the include path`);
  const symbols = await conn.sendRequest(p.DocumentSymbolRequest.type, { textDocument: { uri: sceneUri } });
  const names = encoding === 'utf-8'
    ? symbols.map((s) => s.name + (s.children ? `[${s.children.map((c) => c.name).join(',')}]` : '')).join(' ')
    : symbols.map((s) => s.name + (s.containerName ? `<${s.containerName}` : '')).join(' ');
  check(names === 'nav_lib.mgf wall xf -t 0 0 2', `${label} document symbols: ${names}`);
  // Folding: the material's field lines, and the transform block up to its close.
  const folds = (await conn.sendRequest(p.FoldingRangeRequest.type, { textDocument: { uri: sceneUri } }))
    .map((f) => `${f.startLine}-${f.endLine}${f.kind ? ' ' + f.kind : ''}`).join(' ');
  check(folds === '2-4 5-7 region', `${label} folding ranges: ${folds}`);
  const named = await conn.sendRequest(p.HoverRequest.type, at(7, 7));
  check(named && named.contents.value === '**`p1`** — vertex, defined at nav_lib.mgf:6\n\np (1, 0, 0)\n\n' +
        'in world space (under `-t 0 0 2`): p (1, 0, 2)', `${label} hover on a face vertex`);
  // Workspace symbols: what the fixtures define, found across the workspace folder.
  const found = await conn.sendRequest(p.WorkspaceSymbolRequest.type, { query: 'p1' });
  check(found.length >= 1 && found[0].name === 'p1' && found[0].kind === p.SymbolKind.Variable &&
        path.basename(found[0].location.uri) === 'nav_lib.mgf' && found[0].location.range.start.line === 5,
        `${label} workspace symbol p1: ${found.map((s) => s.name).join(' ')}`);
  // Completion, signature help and rename on the same scene.
  // The cursor ends the word `p2`: the name typed in full first, then the library's by name.
  const completion = await conn.sendRequest(p.CompletionRequest.type, at(7, 11));
  const vertices = completion.items.map((i) => i.label).join(' ');
  check(completion.isIncomplete === false && vertices === 'p2 p0 p1' &&
        completion.items.every((i) => i.kind === p.CompletionItemKind.Variable &&
                                      i.detail.startsWith('vertex p ')),
        `${label} completion of a face vertex: ${vertices}`);
  const materials = await conn.sendRequest(p.CompletionRequest.type, at(6, 3));
  check(materials.items.map((i) => i.label).join(' ') === 'wall', `${label} completion of a material`);
  const keywords = await conn.sendRequest(p.CompletionRequest.type, at(8, 0));
  check(keywords.items.length === 28 && keywords.items.some((i) => i.label === 'torus'),
        `${label} keywords at the start of a line`);
  const signature = await conn.sendRequest(p.SignatureHelpRequest.type, at(7, 7));
  check(signature && signature.signatures[0].label === 'f v1 v2 v3' && signature.activeParameter === 1,
        `${label} signature help in a face`);
  const prepared = await conn.sendRequest(p.PrepareRenameRequest.type, at(7, 7));
  check(prepared && prepared.placeholder === 'p1', `${label} prepareRename on p1`);
  const edit = await conn.sendRequest(p.RenameRequest.type, { ...at(7, 7), newName: 'q1' });
  const renamed = Object.entries(edit.changes)
    .map(([u, es]) => `${path.basename(u)}:` + es.map((e) => `${e.range.start.line}:${e.range.start.character}=${e.newText}`).join(','))
    .sort().join(' ');
  check(renamed === 'nav_lib.mgf:5:2=q1 nav_scene.mgf:7:6=q1', `${label} rename across the include: ${renamed}`);
  check(await errorCode(conn.sendRequest(p.RenameRequest.type, { ...at(7, 7), newName: 'p2' })) === -32803,
        `${label} renaming onto a taken name is refused`);
  // Opening the included file with an unsaved buffer (p0 renamed) re-analyses the open scene,
  // which reads the buffer from then on; closing it goes back to the disk's copy.
  const libText = fs.readFileSync(path.join(fixtures, 'nav_lib.mgf'), 'utf8');
  await conn.sendNotification(p.DidOpenTextDocumentNotification.type, {
    textDocument: { uri: libUri, languageId: 'mgf', version: 1, text: libText.replace('v p0 =', 'v q0 =') } });
  const broken = await waitDiagnostics(sceneUri, (d) => d.diagnostics.some((x) => x.code === 'MGF201'));
  check(broken.diagnostics.some((x) => x.code === 'MGF201' && x.message.includes('p0')),
        `${label} the scene reads the included file's unsaved buffer once it is opened`);
  await conn.sendNotification(p.DidCloseTextDocumentNotification.type, { textDocument: { uri: libUri } });
  const again = await waitDiagnostics(sceneUri, (d) => d.diagnostics.length === 0 && d !== broken);
  check(again.diagnostics.length === 0, `${label} and the disk's copy once the buffer is closed`);
  await conn.sendNotification(p.DidCloseTextDocumentNotification.type, { textDocument: { uri: sceneUri } });

  // Code actions: the linter's fix as a quick fix, a suppression, and fix-all.
  const fixUri = 'file:///tmp/mgfls-e2e-fix.mgf';
  await conn.sendNotification(p.DidOpenTextDocumentNotification.type, {
    textDocument: { uri: fixUri, languageId: 'mgf', version: 1, text: '#note\nv a = \n\tp 0 0 0\nsph a 1\n' } });
  await waitDiagnostics(fixUri, (d) => d.version === 1);
  const zero = { start: { line: 0, character: 0 }, end: { line: 0, character: 0 } };
  const actions = await conn.sendRequest(p.CodeActionRequest.type,
    { textDocument: { uri: fixUri }, range: zero, context: { diagnostics: [] } });
  const fix = actions.find((a) => a.title === 'Insert a blank after `#`');
  check(fix && fix.kind === p.CodeActionKind.QuickFix && fix.isPreferred === true &&
        fix.diagnostics[0].code === 'MGF114' && fix.edit.changes[fixUri][0].newText === ' ',
        `${label} quick fix for \`#note\``);
  check(actions.some((a) => a.title === 'Disable comment-needs-space (MGF114) for this line'),
        `${label} suppression offered`);
  const fixAll = await conn.sendRequest(p.CodeActionRequest.type,
    { textDocument: { uri: fixUri }, range: zero, context: { diagnostics: [], only: [p.CodeActionKind.SourceFixAll] } });
  check(fixAll.length === 1 && fixAll[0].kind === 'source.fixAll.mgf' && fixAll[0].edit.changes[fixUri].length === 2,
        `${label} source.fixAll with both fixes`);
  await conn.sendNotification(p.DidCloseTextDocumentNotification.type, { textDocument: { uri: fixUri } });

  await conn.sendRequest(p.ShutdownRequest.type);
  await conn.sendNotification(p.ExitNotification.type);
  const code = await Promise.race([exited, new Promise((r) => setTimeout(() => r('timeout'), 5000))]);
  check(code === 0, `${label} exit status after shutdown + exit: ${code}`);
  conn.dispose();
}

(async () => {
  const timer = setTimeout(() => { console.log('FAIL timeout'); process.exit(1); }, 80000);
  try {
    await session('utf-16');
    await session('utf-8');
  } catch (e) {
    check(false, `script error: ${e.stack || e}`);
  }
  clearTimeout(timer);
  if (failures === 0) console.log('PASS');
  process.exit(failures === 0 ? 0 : 1);
})();
