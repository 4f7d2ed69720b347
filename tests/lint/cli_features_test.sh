#!/usr/bin/env bash
# mgflint as a process, for the features of a linter used in CI and pre-commit: exit statuses
# with --max-warnings and --quiet, --output-file, configuration discovery and its errors,
# --config and --no-config, standard input with --stdin-filename, --fix (in place and on
# standard input), --diff (applied with patch), --statistics, --jobs and --work-counters.
#   usage: cli_features_test.sh MGFLINT EXAMPLES_DIR
set -u
mgflint=$1 examples=$2
failures=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# expect STATUS DESCRIPTION COMMAND...: runs the command (stdout to out, stderr to err).
expect() {
  local want=$1 what=$2
  shift 2
  "$@" >out 2>err
  local got=$?
  if [ "$got" != "$want" ]; then
    fail "$what: exit $got, expected $want"
    sed 's/^/  stdout: /' out | head -5
    sed 's/^/  stderr: /' err | head -5
  fi
}
contains() {  # FILE TEXT DESCRIPTION
  grep -qF -- "$2" "$1" || { fail "$3: '$2' not in $1"; sed 's/^/  | /' "$1" | head -5; }
}
lacks() {  # FILE TEXT DESCRIPTION
  ! grep -qF -- "$2" "$1" || { fail "$3: '$2' in $1"; sed 's/^/  | /' "$1" | head -5; }
}

mkdir project && cd project || exit 1
printf 'v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nf a b c\n' >clean.mgf
printf 'v a =\n\tp 0 0 0\n' >two_warnings.mgf
printf 'Sph a 1\n' >>two_warnings.mgf
printf 'p 0 0\n' >error.mgf

# ---- exit status -------------------------------------------------------------------------------
expect 0 "clean" "$mgflint" clean.mgf
[ -s out ] && fail "a clean file printed something"
expect 0 "warnings only" "$mgflint" two_warnings.mgf
expect 0 "warnings within --max-warnings" "$mgflint" --max-warnings 2 two_warnings.mgf
expect 1 "warnings over --max-warnings" "$mgflint" --max-warnings=1 two_warnings.mgf
contains err "2 warnings found, more than --max-warnings 1" "--max-warnings message"
expect 1 "--quiet hides the warnings, not why the status is 1" "$mgflint" -q --max-warnings 1 two_warnings.mgf
contains err "2 warnings found, more than --max-warnings 1" "--max-warnings message under --quiet"
# --dump-model's status is that of a normal run, configuration and --max-warnings included.
expect 0 "a dump whose errors the configuration turns off" "$mgflint" --dump-model --ignore all error.mgf
expect 1 "a dump with too many warnings" "$mgflint" --dump-model --max-warnings 1 two_warnings.mgf
contains out '"schema": "mgflint-model"' "the dump is printed before the status is decided"
printf 'sph a 1\n' | "$mgflint" --dump-model - >out 2>err
[ $? = 1 ] || fail "a dump of standard input with an error: status $?"
contains out '"schema": "mgflint-model"' "a dump of standard input"
# Bytes that are not UTF-8 in names, words and paths are replaced in the dump, not fatal.
printf 'o obj\303\nxf -rz 9\377\nxf\no\ni we\377ird.mgf\n' >$'bad\377name.mgf'
"$mgflint" --dump-model $'bad\377name.mgf' >out 2>err
[ $? = 1 ] || fail "a dump of a file with bytes that are not UTF-8: status $?"
python3 -m json.tool out >/dev/null || fail "the dump of a file with bytes that are not UTF-8 is not JSON"
contains out "\"name\": \"obj"$'\357\277\275'"\"" "a name's stray byte is replaced in the dump"
contains out "\"path\": \"bad"$'\357\277\275'"name.mgf\"" "a path's stray byte is replaced in the dump"
# Past a rule's cap (1,000 listed per file), the summary finding counts what it stands for.
{
  for i in $(seq 1500); do printf 'v u%d =\n\tp 0 0 0\n' "$i"; done
  printf 'v a =\n\tp 0 0 0\nsph a 1\n'
} >many_unused.mgf
expect 1 "a capped rule counts every finding for --max-warnings" "$mgflint" --max-warnings 1200 many_unused.mgf
contains err "1500 warnings found, more than --max-warnings 1200" "--max-warnings counts the summary's"
contains out "1500 warnings in 1 file (1 input checked)" "the summary line counts the summary's"
expect 0 "within --max-warnings with the summary's" "$mgflint" --max-warnings 1500 many_unused.mgf
expect 0 "statistics count the summary's" "$mgflint" --statistics many_unused.mgf
contains out "1500  MGF205" "--statistics counts the summary's"
expect 0 "the JSON summary counts the summary's" "$mgflint" --format=json many_unused.mgf
contains out '"warnings": 1500' "JSON summary"
for i in $(seq 1500); do printf 'sph u%d 1\n' "$i"; done >many_undefined.mgf
printf 'i many_undefined.mgf\n' >includes_many.mgf
expect 1 "an include past a cap" "$mgflint" --format=gcc includes_many.mgf
contains out "included file \`many_undefined.mgf\` has 1500 errors" "an include's error count includes the summary's"
expect 1 "errors" "$mgflint" error.mgf
expect 2 "errors and an unreadable file" "$mgflint" error.mgf missing.mgf
contains err "missing.mgf: cannot open: No such file or directory" "unreadable input named"

# ---- --quiet, --output-file, --statistics --------------------------------------------------------
expect 1 "quiet" "$mgflint" --quiet two_warnings.mgf error.mgf
lacks out "warning" "--quiet hides warnings"
lacks out "checked" "--quiet has no summary"
contains out "error.mgf:1:1: error:" "--quiet keeps errors"
expect 0 "quiet with warnings only" "$mgflint" -q two_warnings.mgf
[ -s out ] && fail "--quiet printed something without errors"
expect 1 "output file" "$mgflint" --format=gcc --output-file report.txt error.mgf
[ -s out ] && fail "--output-file still printed to standard output"
contains report.txt "error.mgf:1:1: error:" "--output-file content"
expect 2 "output file in a missing folder" "$mgflint" -o nowhere/report.txt error.mgf
contains err "nowhere/report.txt: cannot write the report" "unwritable report named"
expect 0 "statistics" "$mgflint" --statistics two_warnings.mgf
contains out "Findings per rule:" "statistics heading"
contains out "      1  MGF101  unknown-entity" "statistics line"

# ---- configuration ---------------------------------------------------------------------------
mkdir -p cfg/sub && printf 'Sph a 1\np 0 0\n' >cfg/sub/s.mgf
printf '{\n  // warnings are errors here\n  "rules": {"unknown-entity": "error", "MGF102": "off"}\n}\n' \
  >cfg/.mgflint.json
expect 1 "configuration found by walking up" "$mgflint" --format=gcc cfg/sub/s.mgf
contains out "s.mgf:1:1: error: unknown entity" "configured severity"
lacks out "MGF102" "rule turned off"
expect 1 "--no-config ignores the file" "$mgflint" --format=gcc --no-config cfg/sub/s.mgf
contains out "[MGF102]" "--no-config restores defaults"
printf '{"ignore": ["MGF101", "MGF102"]}' >other.json
expect 0 "--config names the file" "$mgflint" --config other.json cfg/sub/s.mgf
expect 1 "the command line overrides the file" "$mgflint" --config other.json --rule MGF102=error \
  --format=gcc cfg/sub/s.mgf
contains out "[MGF102]" "--rule overrides ignore"
expect 0 "--ignore on the command line" "$mgflint" --ignore MGF101 cfg/sub/s.mgf
printf '{\n  "rules": {"MGF102": "of"}\n}\n' >cfg/.mgflint.json
expect 2 "invalid configuration" "$mgflint" cfg/sub/s.mgf
contains err "invalid configuration: $PWD/cfg/.mgflint.json:2:23: the severity of \"MGF102\"" \
  "configuration error located"
printf '{"rules": {' >cfg/.mgflint.json
expect 2 "configuration with a syntax error" "$mgflint" cfg/sub/s.mgf
contains err ".mgflint.json:1:12: syntax error" "syntax error located"
expect 2 "missing --config" "$mgflint" --config nope.json clean.mgf
contains err "nope.json: cannot open: No such file or directory" "missing --config named"
rm cfg/.mgflint.json

# Preload and include search from the configuration, relative to it.
mkdir -p lib scenes && printf 'v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\n' >lib/verts.mgf
printf 'f a b c\n' >scenes/face.mgf
printf 'i verts.mgf\nf a b c\n' >scenes/uses_include.mgf
expect 1 "fragment without its library" "$mgflint" scenes/face.mgf
printf '{"preload": ["lib/verts.mgf"], "include-path": ["lib"]}' >.mgflint.json
expect 0 "preload and include path from the configuration" "$mgflint" scenes/face.mgf \
  scenes/uses_include.mgf
# A file found through the configuration's include path is named as through `-I lib`: relative
# to the working directory it lies in, in every format (SARIF URIs relative to %SRCROOT%).
printf 'Sph a 1\n' >lib/odd.mgf
printf 'i odd.mgf\n' >scenes/uses_odd.mgf
expect 0 "a finding in a file of the configuration's include path" "$mgflint" --format=gcc \
  scenes/uses_odd.mgf
contains out "lib/odd.mgf:1:1: warning: unknown entity" "named relative to the working directory"
lacks out "$PWD" "no absolute path"
expect 0 "the same in SARIF" "$mgflint" --format=sarif scenes/uses_odd.mgf
contains out '"uri": "lib/odd.mgf"' "a relative SARIF URI"
lacks out "file://$PWD/lib" "no absolute SARIF URI"
(cd scenes && "$mgflint" --format=gcc uses_odd.mgf >../out 2>../err)
contains out "$PWD/lib/odd.mgf:1:1:" "outside the working directory it stays absolute"
rm .mgflint.json lib/odd.mgf scenes/uses_odd.mgf

# ---- standard input -------------------------------------------------------------------------
printf '{"rules": {"MGF101": "error"}}' >cfg/.mgflint.json
expect 1 "stdin finds the configuration of --stdin-filename" sh -c \
  "printf 'Sph a 1\n' | '$mgflint' --format=gcc --stdin-filename cfg/sub/typed.mgf -"
contains out "cfg/sub/typed.mgf:1:1: error:" "stdin named and configured"
printf 'i ../../lib/verts.mgf\nf a b c\n' >stdin.txt
expect 0 "stdin includes resolve from --stdin-filename" sh -c \
  "'$mgflint' --stdin-filename cfg/sub/x.mgf - <stdin.txt"
# An array seeks back in its file: standard input cannot (MGF513), but standard input named by
# --stdin-filename is that file's buffer, and the body's second definition of `a` is then read
# by the second instance (no MGF205 either), as when the file is named.
printf 'v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nxf -a 2 -t 1 0 0\nf a b c\nv a =\n\tp 0 0 1\nxf\n' >array.txt
expect 0 "an array on standard input" sh -c "'$mgflint' --format=gcc - <array.txt"
contains out "<stdin>:7:1: warning: arrays need a seekable file" "an array on unnamed standard input"
expect 0 "an array on named standard input" sh -c \
  "'$mgflint' --format=gcc --max-warnings 0 --stdin-filename cfg/arr.mgf - <array.txt"
[ -s out ] && fail "named standard input with an array has findings: $(head -3 out)"
expect 0 "an array in a dump of named standard input" sh -c \
  "'$mgflint' --dump-model --max-warnings 0 --stdin-filename cfg/arr.mgf - <array.txt"
# ... and an include of that file from it is the cycle it is on disk.
printf 'i self.mgf\n' >cfg/self.mgf
expect 1 "a named standard input that includes itself" sh -c \
  "'$mgflint' --format=gcc --stdin-filename cfg/self.mgf - <cfg/self.mgf"
contains out "MGF306" "the cycle is found"
lacks out "MGF308" "the file is not read again as another"
rm cfg/.mgflint.json cfg/self.mgf
# Standard input standing for an excluded file (--force-exclude): --fix prints it unchanged, as
# an editor replaces its buffer with the output (found by review: it printed nothing); the other
# modes check nothing.
mkdir -p exin && printf '{"exclude": ["vendor"]}\n' >exin/.mgflint.json && printf '#c  \nsph x 1\n' >exin/in.txt
expect 0 "--fix of excluded standard input" \
  sh -c 'cd exin && "$0" --fix --force-exclude - --stdin-filename vendor/x.mgf <in.txt' "$mgflint"
cmp -s out exin/in.txt || { fail "--fix of excluded standard input does not print it unchanged"; od -c out | head -3; }
expect 0 "--fix of excluded standard input, with a report file" \
  sh -c 'cd exin && "$0" --fix --force-exclude -o ../exin.report - --stdin-filename vendor/x.mgf <in.txt' "$mgflint"
cmp -s out exin/in.txt || fail "--fix -o of excluded standard input does not print it unchanged"
expect 0 "--diff of excluded standard input" \
  sh -c 'cd exin && "$0" --diff --force-exclude - --stdin-filename vendor/x.mgf <in.txt' "$mgflint"
[ -s out ] && fail "--diff of excluded standard input printed a diff"
expect 0 "excluded standard input" \
  sh -c 'cd exin && "$0" --force-exclude - --stdin-filename vendor/x.mgf <in.txt' "$mgflint"
[ -s out ] && fail "excluded standard input was reported"
expect 2 "--dump-model of excluded standard input" \
  sh -c 'cd exin && "$0" --dump-model --force-exclude - --stdin-filename vendor/x.mgf <in.txt' "$mgflint"
contains err "--dump-model: vendor/x.mgf is excluded (--force-exclude)" "--dump-model of an excluded input"

# ---- fixes ----------------------------------------------------------------------------------
printf '#note  \nv a =\r\n\tp 0 0 \\\r\n 0\r\nSph a 1\n' >fixme.mgf
chmod 640 fixme.mgf
cp fixme.mgf before.mgf
expect 1 "--diff shows the fixes" "$mgflint" --diff fixme.mgf
cmp -s fixme.mgf before.mgf || fail "--diff changed the file"
contains out "+++ fixme.mgf" "diff header"
cp out fixes.patch
patch -s -p0 -o patched.mgf fixme.mgf <fixes.patch || fail "patch could not apply the --diff output"
expect 0 "--fix" "$mgflint" --format=gcc --fix fixme.mgf
cmp -s patched.mgf fixme.mgf || fail "--fix and --diff + patch disagree"
printf '# note\nv a =\r\n\tp 0 0 \\\n 0\r\nSph a 1\n' >want.mgf
cmp -s want.mgf fixme.mgf || { fail "--fix result"; od -c fixme.mgf | head; }
contains out "fixme.mgf:5:1: warning: unknown entity" "--fix reports what remains"
[ "$(stat -c %a fixme.mgf)" = 640 ] || fail "--fix changed the permissions"
expect 0 "--diff after --fix" "$mgflint" --diff fixme.mgf
[ -s out ] && fail "--diff after --fix still shows changes"
# A name with a blank is applied by patch in place (the header has a tab after the name), and a
# file named twice, or through a link, gets one diff.
printf '#x\n' >'sp ace.mgf'
cp 'sp ace.mgf' sp_before.mgf
expect 1 "--diff of a name with a blank" "$mgflint" --diff 'sp ace.mgf'
patch -s -p0 <out >/dev/null 2>&1 || fail "patch -p0 could not apply a diff of 'sp ace.mgf'"
[ "$(cat 'sp ace.mgf')" = '# x' ] || fail "patch -p0 did not fix 'sp ace.mgf'"
cp sp_before.mgf twice.mgf && ln -sf twice.mgf twice_link.mgf
expect 1 "--diff of one file named twice" "$mgflint" --diff twice.mgf ./twice.mgf twice_link.mgf
[ "$(grep -c '^+++ ' out)" = 1 ] || fail "--diff of one file named three ways: $(grep -c '^+++ ' out) diffs"
expect 0 "--fix on standard input" sh -c "printf '#x \nSph a 1\n' | '$mgflint' --fix --format=gcc -"
[ "$(cat out)" = "$(printf '# x\nSph a 1')" ] || { fail "--fix - output"; cat out; }
contains err "<stdin>:2:1: warning: unknown entity" "--fix - reports on standard error"
printf 'p 0 0 0  \r\n' >ends.mgf
expect 0 "--line-ends with --fix" "$mgflint" --fix --line-ends=lf ends.mgf
[ "$(od -An -c ends.mgf | tr -d ' ')" = 'p000\n' ] || { fail "--line-ends=lf fix"; od -c ends.mgf; }

# ---- on/off options, the report file, and summaries -------------------------------------------
printf '#x\n' >onoff.mgf
cp onoff.mgf onoff.before
expect 2 "--fix=no is a usage error" "$mgflint" --fix=no onoff.mgf
contains err "option --fix takes no value (found '--fix=no')" "on/off option with a value"
cmp -s onoff.mgf onoff.before || fail "--fix=no rewrote the file"
expect 2 "--statistics=yes" "$mgflint" --statistics=yes onoff.mgf
expect 2 "--output-file naming an input" "$mgflint" -o ./onoff.mgf onoff.mgf
contains err "--output-file ./onoff.mgf is one of the inputs" "report over an input"
cmp -s onoff.mgf onoff.before || fail "the report overwrote the input"
# ... nor over the file standard input stands for, nor over an input --force-exclude skipped.
expect 2 "--output-file naming --stdin-filename" sh -c '"$0" - --stdin-filename onoff.mgf -o ./onoff.mgf <onoff.mgf' "$mgflint"
contains err "--output-file ./onoff.mgf is the file standard input stands for (--stdin-filename)" "report over --stdin-filename"
cmp -s onoff.mgf onoff.before || fail "the report overwrote the file standard input stands for"
expect 2 "--output-file naming an excluded input" "$mgflint" --exclude onoff.mgf --force-exclude -o onoff.mgf onoff.mgf
cmp -s onoff.mgf onoff.before || fail "the report overwrote an excluded input"
# ... nor over a file the run reads: an include, a preload (whatever the spelling).
mkdir -p rd && printf 'c red =\n\tcxy .3 .3\n' >rd/shared.mgf && cp rd/shared.mgf rd/shared.before
printf 'i shared.mgf\nv a =\n\tp 0 0 0\nsph a 1\n' >rd/scene.mgf
printf 'v a =\n\tp 0 0 0\n' >rd/lib.mgf && printf 'sph a 1\n' >rd/face.mgf && cp rd/lib.mgf rd/lib.before
expect 2 "--output-file naming an include" "$mgflint" --no-config -o rd/../rd/shared.mgf rd/scene.mgf
contains err "--output-file rd/../rd/shared.mgf is a file this run reads" "report over an include"
expect 2 "--output-file naming an include, with --fix" "$mgflint" --no-config --fix -o rd/shared.mgf rd/scene.mgf
expect 2 "--output-file naming an include, with --dump-model" "$mgflint" --no-config --dump-model -o rd/shared.mgf rd/scene.mgf
cmp -s rd/shared.mgf rd/shared.before || fail "the report overwrote an include"
expect 2 "--output-file naming a preload" "$mgflint" --no-config --preload rd/lib.mgf -o rd/lib.mgf rd/face.mgf
cmp -s rd/lib.mgf rd/lib.before || fail "the report overwrote a preload"
mkdir -p cfgout && printf '{}\n' >cfgout/.mgflint.json && printf 'sph a 1\n' >cfgout/a.mgf
expect 2 "--output-file naming the configuration" "$mgflint" -o cfgout/.mgflint.json cfgout/a.mgf
contains err "is a configuration file this run reads" "report over the configuration"
[ "$(cat cfgout/.mgflint.json)" = '{}' ] || fail "the report overwrote the configuration"
mkdir -p cfgall/skip && printf '{"exclude": ["skip"]}\n' >cfgall/.mgflint.json && printf 'sph a 1\n' >cfgall/skip/a.mgf
expect 2 "--output-file naming a configuration that excluded every file" "$mgflint" -o cfgall/.mgflint.json cfgall
grep -q exclude cfgall/.mgflint.json || fail "the report overwrote a configuration with no input left"
printf '{"exclude": ["skip"]}\n' >explicit.json
expect 2 "--output-file naming --config, every input excluded" "$mgflint" --config explicit.json -o explicit.json cfgall
contains err "is a configuration file this run reads" "report over --config"
grep -q exclude explicit.json || fail "the report overwrote --config"
# Objects nested 20,000 deep: the dump is made without recursion, and stays of the file's order
# of size (a pretty-printed tree would be indented quadratically: 12 GB).
python3 -c "print('o a\n' * 20000 + 'o\n' * 20000, end='')" >deep_objects.mgf
"$mgflint" --dump-model deep_objects.mgf >out 2>err
[ $? = 0 ] || fail "--dump-model of 20,000 nested objects: status $?"
[ "$(stat -c %s out)" -lt 100000000 ] || fail "the dump of 20,000 nested objects is $(stat -c %s out) bytes"
python3 -c "
import json
d = json.load(open('out'))
o = d['objects']
assert len(o) == 20000 and o[0]['parent'] is None and o[19999]['parent'] == 19998, 'flat list'
assert o[0]['children'] == [1] and o[19999]['children'] == [], 'children'
" || fail "the dump of 20,000 nested objects is not the flat list"
# Standard output that cannot be written is an I/O error (status 2, with a message).
if [ -w /dev/full ]; then
  "$mgflint" --format=json onoff.mgf >/dev/full 2>err
  [ $? = 2 ] || fail "a report to a full standard output: status not 2"
  contains err "cannot write to standard output" "a full standard output is said"
  printf '#x\n' | "$mgflint" --fix - >/dev/full 2>err
  [ $? = 2 ] || fail "fixed text to a full standard output: status not 2"
  "$mgflint" --help >/dev/full 2>err
  [ $? = 2 ] || fail "--help to a full standard output: status not 2"
  expect 2 "a report to a full --output-file" "$mgflint" -o /dev/full onoff.mgf
  contains err "/dev/full: cannot write the report: No space left on device" "a full report file says why"
fi
expect 0 "-o - is standard output" "$mgflint" --format=gcc -o - onoff.mgf
contains out "onoff.mgf:1:1: warning:" "-o - writes to standard output"
[ -e ./- ] && fail "-o - made a file named -"
expect 0 "--fix - with --output-file" sh -c "printf '#x \nSph a 1\n' | '$mgflint' --fix --format=gcc -o fixrep.txt -"
contains fixrep.txt "<stdin>:2:1: warning: unknown entity" "--fix - -o writes the findings to the file"
[ -s err ] && { fail "--fix - -o printed findings on standard error"; head -3 err; }
expect 2 "--stdin-filename without -" "$mgflint" --stdin-filename x.mgf onoff.mgf
contains err "--stdin-filename names standard input, but - is not among the inputs" "stdin-filename"
expect 0 "-I naming no folder" "$mgflint" -I nothere onoff.mgf
contains err "warning: include directory nothere is not a folder" "-I warns about a missing folder"
mkdir -p cfgdir/.mgflint.json && printf 'p 0 0 0\n' >cfgdir/a.mgf
expect 2 "a configuration that is a folder" "$mgflint" cfgdir/a.mgf
contains err ".mgflint.json: is a directory" "configuration folder"
expect 0 "--list-rules -o" "$mgflint" --list-rules=markdown -o rules.md
[ -s out ] && fail "--list-rules -o printed on standard output"
contains rules.md "# mgflint rules" "--list-rules -o writes the file"
expect 0 "--explain -o" "$mgflint" --explain MGF101 -o explain.txt
contains explain.txt "MGF101" "--explain -o writes the file"
expect 2 "--list-rules --format" "$mgflint" --list-rules --format=json
contains err "--format does not apply to --list-rules" "--format with --list-rules refused"
expect 2 "--fix of a file that is not there" "$mgflint" --fix nothere.mgf
[ "$(grep -c "nothere.mgf: cannot open" err)" = 1 ] || { fail "--fix reports an unreadable input once"; cat err; }
expect 2 "--diff of a file that is not there" "$mgflint" --diff nothere.mgf
[ "$(grep -c "nothere.mgf: cannot open" err)" = 1 ] || { fail "--diff reports an unreadable input once"; cat err; }
mkdir -p cfglink && ln -s ../missing/cfg.json cfglink/.mgflint.json && printf 'p 0 0 0\n' >cfglink/a.mgf
expect 2 "a configuration that is a dangling link" "$mgflint" cfglink/a.mgf
contains err "cfglink/.mgflint.json" "dangling configuration link named"
mkdir -p dupkey && printf '{"select": ["MGF101"],\n "select": ["all"]}\n' >dupkey/.mgflint.json
printf 'p 0 0 0\n' >dupkey/a.mgf
expect 2 "a configuration with a key twice" "$mgflint" dupkey/a.mgf
contains err '.mgflint.json:2:2: duplicate key "select"' "duplicate key"
# An included file whose findings differ between two inputs is listed under each, and counted once.
printf 'f a b c\n' >lib2.inc && printf 'i lib2.inc\n' >x2.mgf
printf 'v a =\n\tp 0 0 0\ni lib2.inc\n' >y2.mgf
expect 1 "one include, two inputs" "$mgflint" y2.mgf x2.mgf
contains out "in 3 files (2 inputs checked)" "the summary counts different files"
expect 1 "one include, two inputs (json)" "$mgflint" --format=json y2.mgf x2.mgf
contains out '"files_with_findings": 3' "files_with_findings counts different files"
expect 1 "--quiet json summary" "$mgflint" -q --format=json --max-warnings 0 two_warnings.mgf
python3 -c 'import json, sys
s = json.load(open("out"))["summary"]
sys.exit(0 if s["warnings"] == 0 and s["left_out_by_quiet"] == {"warnings": 2, "infos": 0, "hints": 0} else 1)' ||
  { fail "--quiet: the summary lists no warning and says it left 2 out"; head -40 out | tail -12; }

# ---- directories and jobs --------------------------------------------------------------------
mkdir -p tree/.git tree/build tree/sub && printf 'Sph\n' >tree/.git/x.mgf && printf 'Sph\n' >tree/build/y.mgf
printf 'Sph\n' >tree/sub/z.mgf && printf 'Sph\n' >tree/a.inc && printf 'Sph\n' >tree/a.mgf
expect 0 "globs and excludes" "$mgflint" --format=gcc --glob '*.mgf' --glob '*.inc' --exclude build tree
[ "$(cut -d: -f1 out | tr '\n' ' ')" = "tree/a.inc tree/a.mgf tree/sub/z.mgf " ] ||
  { fail "walk order and filtering"; cat out; }
expect 0 "--force-exclude" "$mgflint" --exclude build --force-exclude tree/build/y.mgf
[ -s out ] && fail "--force-exclude linted an excluded file"
# A folder named on the command line is walked though the configuration excludes it (what it
# holds is still subject to the patterns), unless --force-exclude is given (found by review:
# `mgflint build` said "no files to check").
mkdir -p named/build/gen && printf '{"exclude": ["build", "gen"]}\n' >named/.mgflint.json
printf 'p 0 0\n' >named/build/x.mgf && printf 'p 0 0\n' >named/build/gen/y.mgf
expect 1 "an excluded folder named on the command line" "$mgflint" --format=gcc named/build
[ "$(cut -d: -f1 out | tr '\n' ' ')" = "named/build/x.mgf " ] || { fail "the named folder's walk"; cat out; }
expect 1 "an excluded folder named as the working directory" sh -c 'cd named/build && "$0" .' "$mgflint"
expect 0 "the folder above it" "$mgflint" named
expect 0 "an excluded folder named with --force-exclude" "$mgflint" --force-exclude named/build
expect 0 "... with a trailing slash" "$mgflint" --force-exclude named/build/
# --force-exclude skips a named file where the walk skips it: each folder on the way is decided
# by its own configuration, so a sub-project's .mgflint.json does not hide the `exclude` of the
# configuration above (found by review: `mgflint .` skipped third_party/lib/x.mgf, which
# `mgflint --force-exclude third_party/lib/x.mgf` reported).
mkdir -p nested/third_party/lib nested/other/lib && printf '{"exclude": ["third_party"]}\n' >nested/.mgflint.json
for d in third_party/lib other/lib; do printf '{}\n' >nested/$d/.mgflint.json && printf 'p 0 0\n' >nested/$d/x.mgf; done
expect 1 "the walk over a sub-project" sh -c 'cd nested && "$0" --format=gcc .' "$mgflint"
[ "$(cut -d: -f1 out | tr '\n' ' ')" = "other/lib/x.mgf " ] || { fail "the walk over sub-projects"; cat out; }
expect 0 "--force-exclude in an excluded sub-project" sh -c 'cd nested && "$0" --force-exclude third_party/lib/x.mgf' "$mgflint"
expect 0 "--force-exclude in an excluded sub-project, from inside" \
  sh -c 'cd nested/third_party && "$0" --force-exclude lib/x.mgf' "$mgflint"
expect 0 "--force-exclude of standard input in an excluded sub-project" \
  sh -c 'cd nested && "$0" --force-exclude --stdin-filename third_party/lib/x.mgf - <other/lib/x.mgf' "$mgflint"
expect 0 "--force-exclude of a folder in an excluded sub-project" \
  sh -c 'cd nested && "$0" --force-exclude third_party/lib' "$mgflint"
expect 1 "--force-exclude in a sub-project that is not excluded" \
  sh -c 'cd nested && "$0" --force-exclude other/lib/x.mgf' "$mgflint"
# ... and hidden entries and version-control folders, which the walk always skips, but only below
# where the walk would start: the working directory, or for a file outside it its
# configuration's folder (found by review: --force-exclude .fixtures/broken.mgf linted it).
mkdir -p hid/.fixtures hid/sub/.git hid/CVS ../.cache/proj
for f in hid/.fixtures/broken.mgf hid/sub/.git/x.mgf hid/CVS/x.mgf hid/.hidden.mgf ../.cache/proj/x.mgf; do
  printf 'p 0 0\n' >$f
done
expect 0 "the walk skips hidden entries and version control" "$mgflint" hid
for f in .fixtures/broken.mgf sub/.git/x.mgf CVS/x.mgf .hidden.mgf; do
  expect 0 "--force-exclude $f" sh -c 'cd hid && "$0" --force-exclude "$1"' "$mgflint" "$f"
done
expect 0 "--force-exclude of a hidden folder" sh -c 'cd hid && "$0" --force-exclude .fixtures' "$mgflint"
expect 1 "--force-exclude below a hidden working directory" \
  sh -c 'cd hid/.fixtures && "$0" --force-exclude broken.mgf' "$mgflint"
printf '{}\n' >../.cache/proj/.mgflint.json
expect 1 "--force-exclude in a project inside a hidden folder" "$mgflint" --force-exclude ../.cache/proj/x.mgf
# A configuration's anchored pattern names a place in its own folder: another project's `lib` is
# linted, however the folder is named (found by review: `.` and an absolute path skipped it).
mkdir -p anchor/conf anchor/proj/lib && printf '{"exclude": ["lib/*.mgf"]}\n' >anchor/conf/c.json
printf 'Sph\n' >anchor/proj/lib/a.mgf
for named in . "$PWD/anchor/proj" lib; do
  (cd anchor/proj && "$mgflint" --format=gcc --config ../conf/c.json "$named" >../../out 2>&1)
  contains out "lib/a.mgf:1:1" "an anchored exclude of another folder's configuration, input $named"
done
# A name pattern of the configuration still matches anywhere.
printf '{"exclude": ["lib"]}\n' >anchor/conf/names.json
expect 0 "a configuration's name pattern outside its folder" \
  sh -c 'cd anchor/proj && "$0" --config ../conf/names.json .' "$mgflint"
# The command line's patterns are relative to the working directory, whatever configuration
# lies above (found by review: an empty `{}` two folders up re-anchored them).
mkdir -p cli/proj/src/lib && printf 'Sph\n' >cli/proj/src/lib/c.mgf && printf 'Sph\n' >cli/proj/src/top.mgf
for config in none '{}'; do
  [ "$config" = none ] || printf '%s\n' "$config" >cli/proj/.mgflint.json
  (cd cli/proj/src && "$mgflint" --format=gcc --exclude 'lib/*.mgf' . >../../../out 2>&1)
  [ "$(cut -d: -f1 out | sort -u | tr '\n' ' ')" = "top.mgf " ] ||
    { fail "--exclude lib/*.mgf with configuration $config"; cat out; }
  (cd cli/proj/src && "$mgflint" --format=gcc --glob 'lib/*.mgf' . >../../../out 2>&1)
  [ "$(cut -d: -f1 out | sort -u | tr '\n' ' ')" = "lib/c.mgf " ] ||
    { fail "--glob lib/*.mgf with configuration $config"; cat out; }
done
"$mgflint" --no-config --format=json --jobs 1 "$examples" >jobs1.json 2>/dev/null
for j in 2 3 8; do
  "$mgflint" --no-config --format=json --jobs $j "$examples" >jobs$j.json 2>/dev/null
  cmp -s jobs1.json jobs$j.json || fail "--jobs $j output differs from --jobs 1"
done

# ---- a fixable rule past its cap ---------------------------------------------------------------
# 1500 `#x` lines: 1000 listed, one summary for the other 500 that fixes them all. The text report
# needs none of those 500 edits (it counts them fixable all the same); JSON and --fix need them.
awk 'BEGIN { for (i = 0; i < 1500; i++) print "#x" }' >hashes.mgf
expect 0 "statistics past the cap" "$mgflint" --no-config --statistics hashes.mgf
contains out "1500  MGF114" "every finding counted"
contains out "1500 fixable" "every finding fixable"
expect 0 "JSON past the cap" "$mgflint" --no-config --format=json hashes.mgf
[ "$(python3 -c 'import json,sys; d=json.load(open("out"))["diagnostics"]; print(len(d), len(d[-1]["fix"]["edits"]))')" = "1001 500" ] ||
  fail "the summary's JSON fix lists an edit for each of the 500 it counts"
cp hashes.mgf fixed.mgf
expect 0 "--fix past the cap" "$mgflint" --no-config --fix fixed.mgf
[ "$(grep -c '^# x$' fixed.mgf)" = 1500 ] || fail "--fix fixes every line past the cap"

# ---- --work-counters -----------------------------------------------------------------------------
# Only the work a scene calls for: faces alone convert no colour, build no transform, tessellate
# nothing (numerics.md T-lazy-1); a colour is converted only when a check needs its value. The
# counters are summed over the run's threads.
counter() {  # FILE NAME: the value of one counter in a --work-counters listing
  awk -v n="$2" '$1 == n { print $2 }' "$1"
}
awk 'BEGIN { print "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 1 1 0\nv d =\n\tp 0 1 0";
             for (i = 0; i < 20; i++) print "f a b c d" }' >faces.mgf
expect 0 "work counters of faces" "$mgflint" --no-config --work-counters faces.mgf
contains err "work counters (every analysis of the run):" "--work-counters heading"
for c in color_evaluations spectral_samples transform_builds matrix_products tessellations; do
  [ "$(counter err $c)" = 0 ] || fail "faces alone: $c is $(counter err $c), not 0"
done
[ "$(counter err faces_cleared)" = 20 ] || fail "faces alone: every face looked at once"
[ -s out ] && fail "--work-counters keeps standard output for the report"
cp faces.mgf faces2.mgf
expect 0 "work counters of two files" "$mgflint" --no-config --work-counters --jobs 2 faces.mgf faces2.mgf
[ "$(counter err faces_cleared)" = 40 ] || fail "two inputs on two threads: both counted"
printf 'c warm =\n\tcct 2700\nm lamp =\n\tc warm\n\ted 10\n' >colour.mgf
expect 0 "work counters of a colour" "$mgflint" --no-config --work-counters colour.mgf
[ "$(counter err color_evaluations)" = 0 ] || fail "a temperature no check needs is not converted"
printf 'c a =\n\tcxy .3 .3\nc b =\n\tcxy .4 .4\nc mix =\n\tcmix -1 a 2 b\nm x =\n\tc mix\n\trd .5\n' >negmix.mgf
expect 0 "work counters of a negative mixture" "$mgflint" --no-config --work-counters negmix.mgf
[ "$(counter err color_evaluations)" -gt 0 ] || fail "a negative weight's mixture is evaluated"

[ $failures = 0 ] && echo "all mgflint feature checks passed"
exit $((failures > 0))
