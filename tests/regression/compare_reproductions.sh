#!/usr/bin/env bash
# Two results folders of `saltation reproduce` hold the same results, bit for bit: the same
# HDF5 files (bed, every sample, every ensemble; `saltation diff` exact, which ignores only
# the provenance's times and host, and h5diff exact outside /provenance), fits.json apart from its run_info (wall time, threads,
# ranks, command), summary.csv, summary.md apart from its "Produced by" line, and the
# figures if both folders have them.
#   compare_reproductions.sh <saltation binary> <folder A> <reference folder B>
set -euo pipefail
bin=$1
a=$2
b=$3
list() { (cd "$1" && find . -name '*.h5' -not -name '*.checkpoint.h5' | sort); }
if ! diff <(list "$a") <(list "$b") > /dev/null; then
  echo "the folders hold different HDF5 files:"; diff <(list "$a") <(list "$b") || true; exit 1
fi
n=0
while read -r f; do
  "$bin" diff "$a/$f" "$b/$f" --brief > /dev/null || { echo "differs: $f"; "$bin" diff "$a/$f" "$b/$f" --brief; exit 1; }
  # And by a reader that is not the program's: HDF5's own h5diff, exact, outside /provenance.
  h5diff --exclude-path /provenance "$a/$f" "$b/$f" > /dev/null ||
    { echo "h5diff: differs outside /provenance: $f"; h5diff --exclude-path /provenance "$a/$f" "$b/$f" | head -40; exit 1; }
  n=$((n + 1))
done < <(list "$a")
[[ $n -gt 0 ]] || { echo "no HDF5 files in $a"; exit 1; }
if [[ -n "$(find "$a" -name '*.checkpoint.h5')" ]]; then
  echo "checkpoints left in $a:"; find "$a" -name '*.checkpoint.h5'; exit 1
fi
cmp "$a/summary.csv" "$b/summary.csv"
diff <(grep -v '^Produced by' "$a/summary.md") <(grep -v '^Produced by' "$b/summary.md")
/usr/bin/python3 - "$a/fits.json" "$b/fits.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for d in (a, b):
    d.pop("run_info", None)
assert a == b, "fits.json differs outside run_info"
PY
for fig in fig1.png fig2.png; do
  if [[ -f "$a/$fig" && -f "$b/$fig" ]]; then cmp "$a/$fig" "$b/$fig"; fi
done
echo "identical: $n HDF5 files, fits.json, summary.csv, summary.md"
