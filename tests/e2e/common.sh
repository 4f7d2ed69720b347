# Shared set-up of the real-client end-to-end tests, sourced by each run.sh:
#   run.sh MGFLS EXAMPLES_DIR
# Skips (exit 77) when the client is not installed, makes a scratch copy of the scenes (the
# clients edit and may save them), and exports MGFLS and the scratch directory.
e2e_setup() {
  local client=$1
  if ! command -v "$client" >/dev/null 2>&1; then
    echo "SKIP: $client is not installed (.ci/setup --e2e installs it)"
    exit 77
  fi
  MGFLS=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
  export MGFLS
  E2E_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
  WORK=$(mktemp -d)
  trap 'rm -rf "$WORK"' EXIT
  cp "$3/typos.mgf" "$E2E_DIR"/fixtures/*.mgf "$WORK/"
  cd "$WORK"
}

# Runs the client command under a timeout, shows its output, and passes when it exited 0 and
# printed PASS as its last line.
e2e_run() {
  local out status
  out=$(timeout 90 "$@" 2>&1 </dev/null)
  status=$?
  printf '%s\n' "$out"
  if [ $status -ne 0 ]; then
    [ $status = 124 ] && echo "FAILED: the client timed out" || echo "FAILED: client exited with status $status"
    exit 1
  fi
  if [ "$(printf '%s\n' "$out" | grep -v '^$' | tail -n1)" != PASS ]; then
    echo "FAILED: the client script did not report PASS"
    exit 1
  fi
}
