#!/usr/bin/env bash
# Runs one of the VS Code extension's tests with Node, or skips it (exit 77) when Node or the
# extension's locked npm packages are missing (`.ci/setup --e2e` installs both).
#   run.sh SCRIPT [ARGS...]
set -u
ext=$(cd "$(dirname "$0")/../../editors/vscode" && pwd)
if ! command -v node >/dev/null 2>&1; then
  echo "SKIP: node is not installed (.ci/setup --e2e installs it)"
  exit 77
fi
if [ ! -d "$ext/node_modules/vscode-tmgrammar-test" ] || [ ! -d "$ext/node_modules/esbuild" ]; then
  echo "SKIP: run 'npm ci' in editors/vscode (.ci/setup --e2e does)"
  exit 77
fi
exec node "$@"
