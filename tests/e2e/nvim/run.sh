#!/usr/bin/env bash
# End-to-end: headless Neovim's built-in LSP client against mgfls.   run.sh MGFLS EXAMPLES_DIR
set -u
. "$(dirname "$0")/../common.sh"
e2e_setup nvim "$1" "$2"
e2e_run nvim --headless -u NONE -i NONE -n -c "luafile $E2E_DIR/nvim/e2e.lua"
