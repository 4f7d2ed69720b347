#!/usr/bin/env bash
# Golden test: mgflint's output on the bundled example scenes, compared byte for byte with the
# reviewed files tests/examples/expected.MODE. After a deliberate change, regenerate with
# UPDATE_GOLDEN=1 and review the diff before committing.
#   usage: golden_test.sh MGFLINT EXAMPLES_DIR MODE
# MODE is an output format (text, gcc, json, sarif, github), or diff (the --diff of the fixes),
# or statistics (--statistics with the gcc format).
set -u
mgflint=$1 dir=$2 mode=$3
cd "$dir" || exit 1
expected=expected.$mode
actual=$(mktemp)
trap 'rm -f "$actual"' EXIT
case $mode in
  diff) args=(--diff) ;;
  statistics) args=(--format=gcc --statistics) ;;
  *) args=(--format="$mode") ;;
esac
# No configuration file above the examples may change what they show; one job, for the record
# (the output is the same for any number).
"$mgflint" "${args[@]}" --no-config --color=never --jobs=1 ./*.mgf >"$actual"
status=$?
if [ "$mode" = sarif ]; then
  # The SARIF log names the absolute working directory (the base of its relative URIs), which
  # differs between checkouts; and it embeds the whole rule catalog, which the catalog's own test
  # and the schema test cover. Keep the golden file about the results.
  sed -i -e "s|\"file://$(pwd)/\"|\"file://EXAMPLES/\"|" \
         -e '/^          "rules": \[$/,/^          \]$/c\          "rules": "(the rule catalog)"' "$actual"
fi
echo "exit status: $status" >>"$actual"
if [ "${UPDATE_GOLDEN:-0}" = 1 ]; then
  cp "$actual" "$expected"
  echo "updated $dir/$expected"
  exit 0
fi
if ! diff -u "$expected" "$actual"; then
  echo "mgflint ${args[*]} output differs from $dir/$expected (UPDATE_GOLDEN=1 to accept)"
  exit 1
fi
