#!/usr/bin/env bash
# End-to-end: a Node client on vscode-jsonrpc + vscode-languageserver-protocol (locked in
# package-lock.json; `npm ci` in this directory installs them) against mgfls.
#   run.sh MGFLS EXAMPLES_DIR
set -u
. "$(dirname "$0")/../common.sh"
e2e_setup node "$1" "$2"
if [ ! -d "$E2E_DIR/node/node_modules/vscode-languageserver-protocol" ]; then
  echo "SKIP: run 'npm ci' in tests/e2e/node (.ci/setup --e2e does)"
  exit 77
fi
e2e_run node "$E2E_DIR/node/client_test.js" "$MGFLS" "$WORK"
