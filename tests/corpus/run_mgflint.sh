#!/usr/bin/env bash
# The whole corpus through the mgflint executable: it must finish (no crash, no hang), print
# nothing on standard error (every file readable, every include resolvable), and exit 1,
# because the corpus holds real errors (documented one by one in corpus_test.cpp).
#   usage: run_mgflint.sh MGFLINT CORPUS_DIR
set -u
mgflint=$1 corpus=$2
[ -d "$corpus" ] || { echo "corpus not found at $corpus"; exit 77; }
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$mgflint" --format=gcc "$corpus" >/dev/null 2>"$err"
status=$?
if [ -s "$err" ]; then echo "unexpected output on stderr:"; head -20 "$err"; exit 1; fi
[ $status = 1 ] || { echo "exit status $status, expected 1"; exit 1; }
echo "corpus linted: exit status 1 as expected"
