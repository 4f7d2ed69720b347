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

# A project for the editors' shipped configurations (editors/): a Git checkout whose scene
# defines a material and includes two parts from a subfolder, each of which uses the material
# and has one misspelt keyword. Opened in a part, a client whose server sees the project finds
# the scene and reports the keyword alone; one rooted in the part's folder also reports the
# material as undefined (MGF203). Puts the server first on PATH as `mgfls`, which is what the
# configs run.
e2e_project() {
  mkdir -p "$WORK/proj/parts"
  git -C "$WORK/proj" init -q
  printf '# the scene\nm wall =\n\tc\n\trd .5\ni parts/room.mgf\ni parts/desk.mgf\n' \
    >"$WORK/proj/scene.mgf"
  for part in room desk; do
    printf '# a part\nm wall\nv a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nf a b c\nSph a 1\n' \
      >"$WORK/proj/parts/$part.mgf"
  done
  mkdir -p "$WORK/bin"
  ln -s "$MGFLS" "$WORK/bin/mgfls"
  PATH=$WORK/bin:$PATH
  export PATH
  EDITORS_DIR=$(cd "$E2E_DIR/../../editors" && pwd)
  export EDITORS_DIR
}
