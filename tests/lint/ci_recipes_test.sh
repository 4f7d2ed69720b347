#!/usr/bin/env bash
# The CI recipes in lint/ci: the problem matcher's regular expression applied (with node's
# regex engine, the ECMAScript syntax GitHub's matchers use) to real gcc-format output, and the
# example workflow parsed as YAML, with every mgflint command line in it accepted by mgflint.
#   usage: ci_recipes_test.sh MGFLINT SOURCE_DIR
set -u
mgflint=$1 source_dir=$2
command -v node >/dev/null || { echo "node is not installed: run .ci/setup"; exit 1; }
command -v python3 >/dev/null || { echo "python3 is not installed: run .ci/setup"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

cd "$source_dir/tests/examples" || exit 1
"$mgflint" --no-config --format=gcc ./*.mgf >"$tmp/gcc.txt"
node - "$source_dir/lint/ci/mgflint-problem-matcher.json" "$tmp/gcc.txt" <<'JS' || fail "problem matcher"
const fs = require('fs');
const [matcherFile, logFile] = process.argv.slice(2);
const p = JSON.parse(fs.readFileSync(matcherFile, 'utf8')).problemMatcher[0].pattern[0];
const re = new RegExp(p.regexp);
let bad = 0, matched = 0;
for (const line of fs.readFileSync(logFile, 'utf8').split('\n').filter(Boolean)) {
  // What mgflint printed: file:line:col: severity: message [CODE]
  const [, file, ln, col, sev, msg, code] = line.match(/^(.+?):(\d+):(\d+): (\w+): (.*) \[(MGF\d+)\]$/);
  const m = line.match(re);
  if (sev === 'note') {
    if (m) { console.log('a note matched: ' + line); bad++; }
    continue;
  }
  if (!m) { console.log('not matched: ' + line); bad++; continue; }
  const got = [m[p.file], m[p.line], m[p.column], m[p.severity], m[p.message], m[p.code]];
  if (got.join('\u0001') !== [file, ln, col, sev, msg, code].join('\u0001')) {
    console.log('wrong groups: ' + line + ' -> ' + JSON.stringify(got)); bad++;
  }
  matched++;
}
if (matched < 20) { console.log('too few lines matched: ' + matched); bad++; }
process.exit(bad ? 1 : 0);
JS

# Every mgflint invocation of the example workflow must be a valid command line.
python3 - "$source_dir/lint/ci/github-workflow.yml" >"$tmp/commands" <<'PY' || fail "workflow YAML"
import shlex, sys, yaml
workflow = yaml.safe_load(open(sys.argv[1]))
steps = workflow["jobs"]["mgflint"]["steps"]
for step in steps:
    for line in step.get("run", "").splitlines():
        words = shlex.split(line)
        if words and words[0] == "mgflint":
            print("\t".join(w for w in words if w not in ("||", "true")))
PY
[ "$(wc -l <"$tmp/commands")" -ge 3 ] || fail "the workflow runs mgflint fewer than 3 times"
grep -q 'lint/ci/mgflint-problem-matcher.json' "$source_dir/lint/ci/github-workflow.yml" ||
  fail "the workflow does not register the problem matcher"
mkdir "$tmp/scenes" && printf 'v a =\n\tp 0 0 0\n' >"$tmp/scenes/s.mgf"
cd "$tmp" || exit 1
while IFS=$'\t' read -r -a words; do
  "$mgflint" "${words[@]:1}" >/dev/null 2>"$tmp/err"
  status=$?
  [ $status -le 1 ] || { fail "workflow command '${words[*]}' exit $status"; cat "$tmp/err"; }
done <"$tmp/commands"

[ $failures = 0 ] && echo "CI recipes work"
exit $((failures > 0))
