#!/usr/bin/env bash
# Golden test: mgflint's output on the bundled example scenes, compared byte for byte with the
# reviewed files tests/examples/expected.FORMAT. After a deliberate change, regenerate with
# UPDATE_GOLDEN=1 and review the diff before committing.
#   usage: golden_test.sh MGFLINT EXAMPLES_DIR FORMAT
set -u
mgflint=$1 dir=$2 format=$3
cd "$dir" || exit 1
expected=expected.$format
actual=$(mktemp)
trap 'rm -f "$actual"' EXIT
"$mgflint" --format="$format" --color=never ./*.mgf >"$actual"
status=$?
echo "exit status: $status" >>"$actual"
if [ "${UPDATE_GOLDEN:-0}" = 1 ]; then
  cp "$actual" "$expected"
  echo "updated $dir/$expected"
  exit 0
fi
if ! diff -u "$expected" "$actual"; then
  echo "mgflint --format=$format output differs from $dir/$expected (UPDATE_GOLDEN=1 to accept)"
  exit 1
fi
