#!/usr/bin/env bash
# mgflint as a process: exit statuses, standard input, directories, usage and I/O errors.
#   usage: cli_test.sh MGFLINT EXAMPLES_DIR
set -u
mgflint=$1 examples=$2
failures=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# expect STATUS DESCRIPTION COMMAND...: runs the command, checks its exit status.
expect() {
  local want=$1 what=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"
    sed 's/^/  stdout: /' "$tmp/out" | head -5
    sed 's/^/  stderr: /' "$tmp/err" | head -5
    failures=$((failures + 1))
  fi
}
# contains FILE TEXT DESCRIPTION
contains() {
  if ! grep -qF -- "$2" "$1"; then
    echo "FAIL: $3: '$2' not in $(basename "$1")"
    sed 's/^/  | /' "$1" | head -5
    failures=$((failures + 1))
  fi
}

expect 0 "clean file" "$mgflint" "$examples/cube_room.mgf"
[ -s "$tmp/out" ] && { echo "FAIL: clean file printed something"; failures=$((failures + 1)); }
expect 0 "warnings only" "$mgflint" "$examples/windows_crlf.mgf"
expect 1 "errors" "$mgflint" "$examples/arguments.mgf"
expect 1 "directory with errors" "$mgflint" "$examples"
contains "$tmp/out" "typos.mgf" "directories are searched"

expect 0 "dump of a clean scene" "$mgflint" --dump-model "$examples/cube_room.mgf"
contains "$tmp/out" '"schema": "mgflint-model"' "the dump is JSON with its schema"
# Mixtures of mixtures: the values mixtures mix are listed once, by id, and parts name them by
# id, so the dump stays the size of the model whatever the order of the names (found by review:
# a tree of 12 levels, 300 bytes, printed 35 MB; a chain defined in reverse order nested 800 deep).
python3 - "$tmp/tree.mgf" "$tmp/chain.mgf" <<'PY'
import sys
lines = ["c c0 =", "\tcxy .3 .3"]
for i in range(1, 13):
    lines += [f"c c{i} =", f"\tcmix 1 c{i - 1} 1 c{i - 1}"]
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
lines = []
for i in range(800, -1, -1):
    lines += [f"c c{i} =", "\tcxy .3 .3"]
for i in range(1, 801):
    lines += [f"c c{i} =", f"\tcmix 1 c{i - 1} 1 c0"]
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
PY
for scene in tree chain; do
  expect 0 "dump of a $scene of mixtures" "$mgflint" --no-config --dump-model "$tmp/$scene.mgf"
  python3 - "$tmp/out" "$scene" <<'PY' || failures=$((failures + 1))
import json, sys
text = open(sys.argv[1]).read()
d = json.loads(text)
mixed = d["mixed_colors"]
ids = [m["id"] for m in mixed]
parts = [p["color"] for m in mixed for p in m.get("parts", [])]
for c in d["colors"]:
    for v in c["versions"]:
        parts += [p["color"] for p in v["value"].get("parts", [])]
if ids != list(range(len(mixed))) or not all(0 <= p < len(mixed) for p in parts):
    sys.exit(f"FAIL: {sys.argv[2]}: mixed_colors ids or part references are wrong")
if len(text) > 2_000_000:
    sys.exit(f"FAIL: the dump of a {sys.argv[2]} of mixtures is {len(text)} bytes")
PY
done

# Standard input is named as the reports name it (found by review: "path": "").
expect 0 "dump of standard input" sh -c "printf 'v a =\n' | '$mgflint' --no-config --dump-model -"
contains "$tmp/out" '"path": "<stdin>"' "the dump names standard input"
expect 1 "dump of a scene with errors still says so" "$mgflint" --dump-model "$examples/arguments.mgf"
contains "$tmp/out" '"schema": "mgflint-model"' "a scene with errors is still dumped"

printf 'p 0 0\n' | "$mgflint" --format=gcc - >"$tmp/out"
[ $? = 1 ] || { echo "FAIL: stdin exit status"; failures=$((failures + 1)); }
contains "$tmp/out" "<stdin>:1:1: error:" "stdin findings are named <stdin>"

expect 2 "missing file" "$mgflint" "$tmp/does-not-exist.mgf"
contains "$tmp/err" "does-not-exist.mgf: cannot open: No such file or directory" "missing file message"
expect 2 "missing file among good ones" "$mgflint" "$examples/cube_room.mgf" "$tmp/nope.mgf"
expect 2 "unknown option" "$mgflint" --frobnicate x.mgf
contains "$tmp/err" "unknown option '--frobnicate'" "usage error message"
expect 2 "no inputs" "$mgflint"
expect 2 "unknown rule" "$mgflint" --explain MGF999
expect 0 "explain" "$mgflint" --explain unknown-entity
contains "$tmp/out" "MGF101 unknown-entity" "explain output"
expect 0 "help" "$mgflint" --help
contains "$tmp/out" "Usage:" "help output"
expect 0 "version" "$mgflint" --version
contains "$tmp/out" "mgflint " "version output"
expect 0 "list rules" "$mgflint" --list-rules
contains "$tmp/out" "MGF502" "rule table"

# Hidden directories are skipped, *.mgf only, sorted.
mkdir -p "$tmp/tree/.git" "$tmp/tree/sub"
printf 'p 0 0\n' >"$tmp/tree/.git/bad.mgf"
printf 'p 0 0\n' >"$tmp/tree/notes.txt"
printf 'p 0 0\n' >"$tmp/tree/sub/b.mgf"
printf 'p 0 0\n' >"$tmp/tree/a.mgf"
"$mgflint" --format=gcc "$tmp/tree" >"$tmp/out"
if [ "$(cut -d: -f1 "$tmp/out" | xargs -n1 basename | tr '\n' ' ')" != "a.mgf b.mgf " ]; then
  echo "FAIL: directory walk order or filtering:"; cat "$tmp/out"; failures=$((failures + 1))
fi

# Nothing to check is not an error, but it is said.
mkdir -p "$tmp/empty"
expect 0 "an empty folder" "$mgflint" "$tmp/empty"
contains "$tmp/err" "warning: no files to check" "an empty folder is said"

# Devices and pipes: a device named as an input is refused, and an included or preloaded file
# must be a regular file (opening a named pipe waits for a writer; /dev/zero never ends).
expect 2 "a device as an input" timeout 20 "$mgflint" /dev/zero
contains "$tmp/err" "/dev/zero: is a device, not a file" "device input message"
# The size limit is the language server's: a (sparse) file of 2^32 - 1 bytes is refused before
# anything is read, one byte less would be read.
truncate -s 4294967295 "$tmp/huge.mgf"
expect 2 "a file of 2^32 - 1 bytes" timeout 20 "$mgflint" "$tmp/huge.mgf"
contains "$tmp/err" "file is too large (4294967295 bytes; the limit is 4294967294 bytes" "size limit message"
rm -f "$tmp/huge.mgf"
mkfifo "$tmp/fifo"
printf 'i fifo\n' >"$tmp/include_fifo.mgf"
expect 1 "an include of a named pipe" timeout 20 "$mgflint" "$tmp/include_fifo.mgf"
contains "$tmp/out" "/fifo\`): is not a regular file (a device, pipe or socket)" "include of a pipe message"
printf 'i /dev/zero\n' >"$tmp/include_device.mgf"
expect 1 "an include of a device" timeout 20 "$mgflint" "$tmp/include_device.mgf"
contains "$tmp/out" "is not a regular file" "include of a device message"
expect 2 "a preloaded device" timeout 20 "$mgflint" --preload /dev/zero "$examples/cube_room.mgf"
contains "$tmp/err" "cannot read preload file: is not a regular file" "preload of a device message"

# A folder that cannot be listed is an error, not a silent skip (root reads any folder, so as
# root the run is made as an unprivileged user).
mkdir -p "$tmp/locked_tree/locked"
printf 'sph a 1\n' >"$tmp/locked_tree/locked/x.mgf"
chmod 755 "$tmp" "$tmp/locked_tree"
chmod 000 "$tmp/locked_tree/locked"
if [ "$(id -u)" = 0 ]; then
  expect 2 "a folder that cannot be listed" \
    setpriv --reuid=nobody --regid=nogroup --clear-groups "$mgflint" "$tmp/locked_tree"
else
  expect 2 "a folder that cannot be listed" "$mgflint" "$tmp/locked_tree"
fi
contains "$tmp/err" "locked: cannot list directory: Permission denied" "unlistable folder message"
chmod 755 "$tmp/locked_tree/locked"

# A link to nothing (or into a loop) that the patterns take is an unreadable input, named with its
# target; the other files of the folder are still linted, and links to folders or to files the
# patterns do not take are not reported.
mkdir -p "$tmp/links/sub"
printf 'sph a 1\n' >"$tmp/links/real.mgf"
ln -s moved_away.mgf "$tmp/links/dangling.mgf"
ln -s loop_b.mgf "$tmp/links/loop_a.mgf"
ln -s loop_a.mgf "$tmp/links/loop_b.mgf"
ln -s nowhere.txt "$tmp/links/notes.txt"
ln -s sub "$tmp/links/folder.mgf"
expect 2 "a broken link in a walked folder" "$mgflint" "$tmp/links"
contains "$tmp/err" "dangling.mgf: broken symbolic link to 'moved_away.mgf'" "broken link named"
contains "$tmp/err" "loop_a.mgf: broken symbolic link to 'loop_b.mgf': Too many levels" "link loop"
contains "$tmp/out" "real.mgf:1:5: error" "the folder's other files still linted"
[ "$(wc -l <"$tmp/err")" = 3 ] || {
  echo "FAIL: only the broken .mgf links are reported"; sed 's/^/  | /' "$tmp/err"
  failures=$((failures + 1))
}
expect 1 "a broken link that is excluded" "$mgflint" --exclude 'dangling.mgf' --exclude 'loop_*' \
  "$tmp/links"
# The machine reports list them as the exit status counts them (found by review: exit 2 with
# "errors": [] and a successful SARIF invocation).
expect 2 "a broken link, JSON" "$mgflint" --format=json "$tmp/links"
python3 - "$tmp/out" <<'PY' || failures=$((failures + 1))
import json, sys
errors = json.load(open(sys.argv[1]))["errors"]
if len(errors) != 3 or not any("dangling.mgf: broken symbolic link" in e for e in errors):
    sys.exit(f"FAIL: JSON errors of a walk with broken links: {errors}")
PY
expect 2 "a broken link, SARIF" "$mgflint" --format=sarif "$tmp/links"
python3 - "$tmp/out" <<'PY' || failures=$((failures + 1))
import json, sys
inv = json.load(open(sys.argv[1]))["runs"][0]["invocations"][0]
if inv["executionSuccessful"] or len(inv["toolExecutionNotifications"]) != 3:
    sys.exit(f"FAIL: SARIF invocation of a walk with broken links: {inv}")
PY

# A file the fixes cannot be written to is in the report's errors too (where `chattr` can make
# a folder immutable: root ignores permissions).
mkdir -p "$tmp/frozen"
printf 'sph a 1 \n' >"$tmp/frozen/a.mgf"
if chattr +i "$tmp/frozen" 2>/dev/null; then
  expect 2 "fixes that cannot be written" "$mgflint" --fix --format=json "$tmp/frozen/a.mgf"
  chattr -i "$tmp/frozen"
  contains "$tmp/out" "a.mgf: cannot apply the fixes" "the JSON report lists the file"
fi

# Colour: never on a pipe by default, always when asked, never with NO_COLOR... unless forced.
"$mgflint" "$examples/arguments.mgf" >"$tmp/out"
grep -q $'\033' "$tmp/out" && { echo "FAIL: colour on a pipe"; failures=$((failures + 1)); }
"$mgflint" --color=always "$examples/arguments.mgf" >"$tmp/out"
grep -q $'\033' "$tmp/out" || { echo "FAIL: --color=always has no colour"; failures=$((failures + 1)); }

[ $failures = 0 ] && echo "all mgflint process checks passed"
exit $((failures > 0))
