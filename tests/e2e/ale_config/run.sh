#!/usr/bin/env bash
# End-to-end: Vim + ALE with the shipped editors/vim/mgfls.vim.   run.sh MGFLS EXAMPLES_DIR
set -u
. "$(dirname "$0")/../common.sh"
e2e_setup vim "$1" "$2"
[ -d /usr/share/vim-ale ] || { echo "SKIP: vim-ale is not installed"; exit 77; }
e2e_project
cd "$WORK/proj/parts"
timeout 90 vim -N -u NONE -i NONE -n -es -c 'packadd ale' -c 'filetype plugin on' \
  -S "$EDITORS_DIR/vim/mgfls.vim" -S "$E2E_DIR/ale_config/e2e.vim" </dev/null
status=$?
cat ale_out.txt 2>/dev/null
[ $status = 0 ] || { echo "FAILED: vim exited with status $status"; exit 1; }
[ "$(tail -n1 ale_out.txt)" = PASS ] || { echo "FAILED: the Vim script did not report PASS"; exit 1; }
