#!/usr/bin/env bash
# Regenerates the accuracy/time tables and plots of tests/bench/ACCURACY.md: runs the numerics
# benchmarks (CSV files and Markdown tables into tests/bench/data/accuracy, which git ignores),
# draws the plots with gnuplot into tests/bench/accuracy/, and splices the tables into
# ACCURACY.md between its <!-- table:NAME --> ... <!-- /table --> markers.
#   usage: tests/bench/accuracy.sh [BUILD_DIR]      (default build/release; needs gnuplot, python3)
# Takes about two minutes on the project's 2-core VM; run it when the machine is otherwise idle.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/release}
data=$root/tests/bench/data/accuracy
out=$root/tests/bench/accuracy
doc=$root/tests/bench/ACCURACY.md
if ! command -v gnuplot >/dev/null; then
  echo "accuracy.sh: gnuplot is missing (Debian: apt-get install gnuplot-nox)" >&2
  exit 1
fi
mkdir -p "$data" "$out"
for b in tessellation color predicate number transform; do
  echo "== ${b}_bench =="
  "$build/tests/bench/${b}_bench" "$data"
done
gnuplot -e "data='$data'; out='$out'" "$root/tests/bench/accuracy.gp"
python3 - "$doc" "$data" <<'PY'
import pathlib, re, sys
doc, data = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
text = doc.read_text()
def table(m):
    name = m.group(1)
    body = (data / f"{name}.md").read_text().strip()
    return f"<!-- table:{name} -->\n{body}\n<!-- /table -->"
new, n = re.subn(r"<!-- table:([\w-]+) -->.*?<!-- /table -->", table, text, flags=re.S)
doc.write_text(new)
print(f"accuracy.sh: {n} tables updated in {doc}")
PY
echo "plots in $out"
