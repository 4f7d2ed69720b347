#!/usr/bin/env bash
# Generates the benchmark inputs (once; they are large and not committed) and runs every
# benchmark, printing the tables the README quotes (the syntax layer's throughput, then the
# parallel speedup of mgflint over the corpus).
#   usage: tests/bench/run_benchmarks.sh [BUILD_DIR]      (default build/release)
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/release}
data=$root/tests/bench/data
gen=$root/../shared/tools/gen_big.py
mkdir -p "$data"
if [ ! -s "$data/mesh_100mb.mgf" ]; then
  echo "generating $data/mesh_100mb.mgf ..."
  python3 "$gen" mesh --mb 100 -o "$data/mesh_100mb.mgf"
fi
"$build/tests/bench/syntax_bench" "$data/mesh_100mb.mgf" 7
echo
# mgflint --jobs 2 against --jobs 1 over the whole corpus (target: 1.7x, identical output).
"$build/tests/bench/lint_bench" "$root/../shared/corpus" 15
