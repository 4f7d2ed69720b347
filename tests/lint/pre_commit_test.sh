#!/usr/bin/env bash
# The repository's .pre-commit-hooks.yaml, end to end with the real pre-commit (Debian's
# package): a temporary repository of hooks holding exactly our file, and a temporary project
# that uses it. Checks that `pre-commit run` passes only *.mgf files, fails on findings with
# errors and shows them, that the installed git hook blocks a bad commit and lets a good one
# through, and that the fixing hook rewrites files.
#   usage: pre_commit_test.sh MGFLINT SOURCE_DIR
set -u
mgflint=$1 source_dir=$2
command -v pre-commit >/dev/null || { echo "pre-commit is not installed: run .ci/setup"; exit 1; }
command -v git >/dev/null || { echo "git is not installed: run .ci/setup"; exit 1; }
tmp=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Isolation: pre-commit's cache, git's identity and configuration, and mgflint on PATH.
export PRE_COMMIT_HOME=$tmp/cache HOME=$tmp/home GIT_CONFIG_NOSYSTEM=1
mkdir -p "$HOME" "$tmp/bin"
ln -s "$mgflint" "$tmp/bin/mgflint"
export PATH=$tmp/bin:$PATH
git config --global user.name "pre-commit test"
git config --global user.email "test@example.invalid"
git config --global init.defaultBranch main

# The hooks repository: our .pre-commit-hooks.yaml as it is in the work tree.
mkdir "$tmp/hooks" && cd "$tmp/hooks" || exit 1
git init -q . && cp "$source_dir/.pre-commit-hooks.yaml" . && git add . && git commit -qm hooks
rev=$(git rev-parse HEAD)

mkdir "$tmp/project" && cd "$tmp/project" || exit 1
git init -q .
# Writes the project's pre-commit configuration: hook $1 of the hooks repository, and $2, a line
# of its settings (args), if given.
configure() {
  cat >.pre-commit-config.yaml <<YAML
repos:
  - repo: $tmp/hooks
    rev: $rev
    hooks:
      - id: $1
        ${2:-}
YAML
}
configure mgflint
printf 'v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nf a b c\n' >good.mgf
printf 'p 0 0\n' >bad.mgf
printf 'p 0 0\n' >notes.txt  # not MGF: never passed to mgflint
git add . && git commit -qm "start" --no-verify

pre-commit run --all-files >"$tmp/run.log" 2>&1
status=$?
[ $status = 1 ] || { fail "pre-commit run exit $status, expected 1"; cat "$tmp/run.log"; }
grep -q "bad.mgf:1:1: error: \`p\` takes 3 arguments" "$tmp/run.log" || { fail "finding not shown"; cat "$tmp/run.log"; }
grep -q "notes.txt" "$tmp/run.log" && fail "notes.txt was passed to mgflint"

pre-commit install >/dev/null 2>&1 || fail "pre-commit install"
printf 'p 0 0\nsph a\n' >bad.mgf
git add bad.mgf
if git commit -qm "bad" >"$tmp/commit.log" 2>&1; then fail "a commit with an MGF error went through"; fi
grep -q "bad.mgf" "$tmp/commit.log" || { fail "the blocked commit does not say why"; cat "$tmp/commit.log"; }
printf 'v a =\n\tp 0 0 0\nsph a 1\n' >bad.mgf
git add bad.mgf
git commit -qm "fixed" >"$tmp/commit.log" 2>&1 || { fail "a clean commit was blocked"; cat "$tmp/commit.log"; }

# .mgflint.json excludes apply to the files pre-commit names.
printf '{"exclude": ["vendor"]}' >.mgflint.json
mkdir vendor && printf 'p 0 0\n' >vendor/theirs.mgf
git add . && git commit -qm vendor --no-verify
pre-commit run --all-files >"$tmp/run.log" 2>&1 || { fail "an excluded file failed the hook"; cat "$tmp/run.log"; }

# One mgflint process sees every file (require_serial): run in batches, --max-warnings counted
# per batch, and a shared include's findings were printed once per batch (found by review).
# TRAVIS makes pre-commit split the files for two processes, whatever the machine's processors.
python3 -c '
import sys, yaml
hooks = yaml.safe_load(open(sys.argv[1]))
sys.exit(0 if all(h.get("require_serial") is True for h in hooks) else 1)' \
  "$source_dir/.pre-commit-hooks.yaml" || fail "a hook without require_serial: true"
mkdir warn && for i in 1 2 3 4 5 6 7 8; do printf 'Sph a 1\n' >warn/w$i.mgf; done
git add warn && git commit -qm warnings --no-verify
configure mgflint "args: [--max-warnings=5]"
TRAVIS=1 pre-commit run --all-files >"$tmp/run.log" 2>&1 &&
  { fail "8 warnings passed --max-warnings=5 (counted per batch)"; cat "$tmp/run.log"; }
grep -q "8 warnings found, more than --max-warnings 5" "$tmp/run.log" ||
  { fail "the warnings are not counted in one run"; cat "$tmp/run.log"; }
git rm -rq warn && git commit -qm "no warnings" --no-verify

# The fixing hook: rewrites the file (and so fails, as pre-commit hooks that modify files do).
configure mgflint-fix
printf '#comment  \nv a =\n\tp 0 0 0\nsph a 1\n' >style.mgf
git add . && git commit -qm style --no-verify
pre-commit run --all-files >"$tmp/run.log" 2>&1
status=$?
[ $status = 1 ] || { fail "the fixing hook exit $status, expected 1 (files were modified)"; cat "$tmp/run.log"; }
[ "$(head -1 style.mgf)" = "# comment" ] || { fail "the fixing hook did not fix"; cat style.mgf; }
pre-commit run --all-files >"$tmp/run.log" 2>&1 || { fail "the fixing hook fails on fixed files"; cat "$tmp/run.log"; }

# A file whose name starts with '-' is a file, not an option (pre-commit passes names without
# "./"): the hooks' default args end the options with `--`, as a project's own args must.
printf 'p 0 0\n' >-dash.mgf
git add -- -dash.mgf && git commit -qm dash --no-verify
for args in "" "args: [--max-warnings=0, --]"; do
  configure mgflint "$args"
  pre-commit run --all-files >"$tmp/run.log" 2>&1
  grep -q -- "-dash.mgf:1:1: error: \`p\` takes 3 arguments" "$tmp/run.log" ||
    { fail "a file named -dash.mgf, ${args:-default args}"; cat "$tmp/run.log"; }
done

[ $failures = 0 ] && echo "pre-commit hooks work end to end"
exit $((failures > 0))
