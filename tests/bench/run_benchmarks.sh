#!/usr/bin/env bash
# Generates the benchmark inputs (once; they are large and not committed) and runs every
# benchmark, printing the tables the README quotes.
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
if [ ! -s "$data/mesh_r_100mb.mgf" ]; then
  echo "generating $data/mesh_r_100mb.mgf ..."
  python3 "$gen" mesh --mb 100 --names recycle -o "$data/mesh_r_100mb.mgf"
fi
status=0
echo "== syntax layer (issue: foundation) =="
"$build/tests/bench/syntax_bench" "$data/mesh_100mb.mgf" 7 || status=1
echo "== full analysis (syntax + context model) =="
"$build/tests/bench/model_bench" "$data/mesh_100mb.mgf" "$data/mesh_r_100mb.mgf" --runs 5 || status=1
exit $status
