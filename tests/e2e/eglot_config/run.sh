#!/usr/bin/env bash
# End-to-end: Emacs 28 + Eglot with the shipped editors/emacs/mgf-eglot.el.   run.sh MGFLS EXAMPLES_DIR
set -u
. "$(dirname "$0")/../common.sh"
e2e_setup emacs "$1" "$2"
e2e_project
cd "$WORK/proj/parts"
# No -Q: Debian's site start-up is what activates the elpa-eglot package.
HOME=$WORK e2e_run emacs --batch -l "$E2E_DIR/eglot_config/e2e.el"
