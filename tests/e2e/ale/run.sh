#!/usr/bin/env bash
# End-to-end: Vim + ALE against mgfls.   run.sh MGFLS EXAMPLES_DIR
# ALE starts the server through a wrapper that records the server's exit status, so the test
# also checks how the server ends when its input closes without shutdown (status 1, promptly).
set -u
. "$(dirname "$0")/../common.sh"
e2e_setup vim "$1" "$2"
[ -d /usr/share/vim-ale ] || { echo "SKIP: vim-ale is not installed"; exit 77; }
# Vim sends SIGTERM to its jobs when it quits; the wrapper ignores it (and so does the server,
# which inherits the disposition), so what ends the server is its input closing, as with an ALE
# session whose Vim just goes away.
cat >"$WORK/mgfls-wrapper" <<WRAP
#!/bin/sh
trap '' TERM HUP
"$MGFLS" "\$@"
echo \$? >"$WORK/server_status"
WRAP
chmod +x "$WORK/mgfls-wrapper"
export MGFLS_WRAPPER=$WORK/mgfls-wrapper
timeout 90 vim -N -u NONE -i NONE -n -es -S "$E2E_DIR/ale/e2e.vim" </dev/null
status=$?
cat ale_out.txt 2>/dev/null
[ $status = 0 ] || { echo "FAILED: vim exited with status $status"; exit 1; }
[ "$(tail -n1 ale_out.txt)" = PASS ] || { echo "FAILED: the Vim script did not report PASS"; exit 1; }
for _ in $(seq 50); do [ -s "$WORK/server_status" ] && break; sleep 0.1; done
server_status=$(cat "$WORK/server_status" 2>/dev/null || echo "still running")
echo "server exit status after Vim quit without shutdown: $server_status"
[ "$server_status" = 1 ] || { echo "FAILED: expected the server to exit with status 1 at end of input"; exit 1; }
