#!/usr/bin/env bash
# Generates the benchmark inputs (once; they are large and not committed) and runs every
# benchmark, printing the tables the README quotes (syntax layer, full analysis, mgflint's
# parallel speedup, the language server).
#   usage: tests/bench/run_benchmarks.sh [BUILD_DIR [syntax|lsp|all]]   (default build/release all)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/release}
which=${2:-all}
data=$root/tests/bench/data
gen=$root/../shared/tools/gen_big.py
mkdir -p "$data"
if [ ! -s "$data/mesh_100mb.mgf" ]; then
  echo "generating $data/mesh_100mb.mgf ..."
  python3 "$gen" mesh --mb 100 -o "$data/mesh_100mb.mgf"
fi
if [ ! -s "$data/mesh_r_100mb.mgf" ]; then
  echo "generating $data/mesh_r_100mb.mgf ..."
  python3 "$gen" mesh --mb 100 --names recycle -o "$data/mesh_r_100mb.mgf"
fi
status=0
if [ "$which" != lsp ]; then
  echo "== syntax layer (issue: foundation) =="
  "$build/tests/bench/syntax_bench" "$data/mesh_100mb.mgf" 7 || status=1
  echo "== full analysis (syntax + context model) =="
  "$build/tests/bench/model_bench" "$data/mesh_100mb.mgf" "$data/mesh_r_100mb.mgf" --runs 5 || status=1
  echo "== deep nests: the cost of a scope does not grow with the depth =="
  "$build/tests/bench/model_bench" --nesting --runs 3 || status=1
  echo "== the same analysis as the language server runs it (every use kept) =="
  "$build/tests/bench/model_bench" "$data/mesh_100mb.mgf" --runs 5 --references
  echo "== mgflint --jobs 2 against --jobs 1 over the corpus (target 1.7x, identical output) =="
  "$build/tests/bench/lint_bench" "$root/../shared/corpus" 15 || status=1
fi
if [ "$which" != syntax ]; then
  echo "== language server (as an editor drives it) =="
  # The 1M-line file is the size the issue's edit-latency target names.
  if [ ! -s "$data/mesh_31mb.mgf" ]; then
    echo "generating $data/mesh_31mb.mgf ..."
    python3 "$gen" mesh --mb 31 -o "$data/mesh_31mb.mgf"
  fi
  for f in mesh_100mb mesh_31mb; do
    "$build/tests/bench/lsp_bench" "$build/server/mgfls" "$data/$f.mgf" "${MGF_LSP_BENCH_EDITS:-1000}" 200 || status=1
  done
fi
exit $status
