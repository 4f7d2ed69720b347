# pre-commit hooks for MGF files (https://pre-commit.com). mgflint is a C++ program, which
# pre-commit cannot build, so the hooks run the mgflint found on PATH (language: system): build
# and install it first (README, "pre-commit"). --force-exclude makes the `exclude` patterns of
# .mgflint.json apply to the file names pre-commit passes. require_serial: one mgflint process gets
# every file (it lints them in parallel itself, --jobs): split into batches for several
# processes, --max-warnings would count each batch's warnings alone, and the findings of a file
# that inputs of several batches include would be printed once per batch. args ends the options
# with `--`, since pre-commit passes file names as they are (`-x.mgf`, not `./-x.mgf`), after the
# args: a project that sets its own args replaces these, and must end them with `--` too. The
# end-to-end test is tests/lint/pre_commit_test.sh.
- id: mgflint
  name: mgflint
  description: Check MGF (Materials and Geometry Format) scene files
  entry: mgflint --force-exclude
  language: system
  files: \.mgf$
  args: [--]
  require_serial: true
- id: mgflint-fix
  name: mgflint (apply safe fixes)
  description: Apply mgflint's safe fixes to MGF files, then check them
  entry: mgflint --force-exclude --fix
  language: system
  files: \.mgf$
  args: [--]
  require_serial: true
