#!/usr/bin/env bash
# Golden test of `mgflint --dump-model`: for each scene listed, the JSON is compared byte for
# byte with the reviewed file in tests/lint/dump/. Regenerate with UPDATE_GOLDEN=1 and review.
#   usage: dump_test.sh MGFLINT EXAMPLES_DIR
set -u
mgflint=$1 examples=$2
here=$(cd "$(dirname "$0")" && pwd)
failures=0
cd "$examples" || exit 1
for scene in cube_room.mgf lamp.mgf transforms.mgf; do
  expected="$here/dump/${scene%.mgf}.json"
  actual=$(mktemp)
  "$mgflint" --dump-model "$scene" >"$actual"
  if [ "${UPDATE_GOLDEN:-0}" = 1 ]; then
    cp "$actual" "$expected"
    echo "updated $expected"
  elif ! diff -u "$expected" "$actual"; then
    echo "dump of $scene differs from $expected (UPDATE_GOLDEN=1 to accept)"
    failures=$((failures + 1))
  fi
  rm -f "$actual"
done
exit $((failures > 0))
