#!/usr/bin/env bash
# mgflint's machine-readable reports against their schemas, with ajv (tests/lint/schema, installed
# by .ci/setup with `npm ci`): --format=sarif against the official SARIF 2.1.0 JSON schema that
# @microsoft/jest-sarif ships, --format=json against lint/mgflint-report.schema.json. Also checks
# that the validator rejects a broken log, so the test can fail.
#   usage: schema_test.sh MGFLINT EXAMPLES_DIR CORPUS_DIR
set -u
mgflint=$1 examples=$2 corpus=$3
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v node >/dev/null || [ ! -d "$here/schema/node_modules/ajv" ]; then
  echo "node or the locked npm packages of tests/lint/schema are missing: run .ci/setup"
  exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
validate() {  # KIND FILE
  if ! node "$here/schema/validate.js" "$1" "$2" >"$tmp/log" 2>&1; then
    echo "FAIL: $2 is not a valid $1 document:"; head -20 "$tmp/log"; failures=$((failures + 1))
  fi
}

cd "$examples" || exit 1
# Every example (findings with related locations and fixes), an unreadable input (an invocation
# notification), --statistics; and the whole corpus (real files, non-ASCII bytes, CR LF).
"$mgflint" --no-config --format=sarif ./*.mgf lib missing.mgf >"$tmp/examples.sarif" 2>/dev/null
validate sarif "$tmp/examples.sarif"
"$mgflint" --no-config --format=sarif --statistics ./*.mgf >"$tmp/stats.sarif"
validate sarif "$tmp/stats.sarif"
"$mgflint" --no-config --format=json ./*.mgf lib missing.mgf >"$tmp/examples.json" 2>/dev/null
validate report "$tmp/examples.json"
"$mgflint" --no-config --format=json --statistics ./*.mgf >"$tmp/stats.json"
validate report "$tmp/stats.json"
if [ -d "$corpus" ]; then
  "$mgflint" --no-config --format=sarif "$corpus" >"$tmp/corpus.sarif"
  validate sarif "$tmp/corpus.sarif"
  "$mgflint" --no-config --format=json "$corpus" >"$tmp/corpus.json"
  validate report "$tmp/corpus.json"
fi

# The validators must reject what is wrong.
sed 's/"level": "warning"/"level": "fatal"/' "$tmp/examples.sarif" >"$tmp/bad.sarif"
if node "$here/schema/validate.js" sarif "$tmp/bad.sarif" >/dev/null 2>&1; then
  echo "FAIL: a SARIF log with an invalid level was accepted"; failures=$((failures + 1))
fi
sed 's/"severity": "warning"/"severity": "loud"/' "$tmp/examples.json" >"$tmp/bad.json"
if node "$here/schema/validate.js" report "$tmp/bad.json" >/dev/null 2>&1; then
  echo "FAIL: a JSON report with an invalid severity was accepted"; failures=$((failures + 1))
fi

[ $failures = 0 ] && echo "SARIF and JSON reports conform to their schemas"
exit $((failures > 0))
