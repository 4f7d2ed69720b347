#!/usr/bin/env bash
# End-to-end: headless Neovim with the shipped editors/nvim/mgfls.lua.   run.sh MGFLS EXAMPLES_DIR
set -u
. "$(dirname "$0")/../common.sh"
e2e_setup nvim "$1" "$2"
e2e_project
cd "$WORK/proj/parts"
e2e_run nvim --headless -u NONE -i NONE -n -c "luafile $EDITORS_DIR/nvim/mgfls.lua" \
  -c "luafile $E2E_DIR/nvim_config/e2e.lua"
