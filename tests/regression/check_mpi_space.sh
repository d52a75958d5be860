#!/usr/bin/env bash
# `mpirun -np 2 saltation space` (issue 29): space takes ensemble::world() and shares its
# samples among the ranks; its folder is bit-identical outside /provenance to a single
# process's (every HDF5 file, space.csv, space.json). A command that does not share its work
# is still refused under mpirun. Seconds: a 16 d long box of the tests' small bed, 2 samples
# of 0.05 s (too short for a fit: what is compared is the bytes, not L_s).
#   check_mpi_space.sh <saltation binary> <mpiexec> <scratch folder>
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
mpiexec=$2
dir=$3
rm -rf "$dir" && mkdir -p "$dir"
cd "$dir"
# shellcheck source=small_bed_args.sh
source "$here/small_bed_args.sh"
args=("${small[@]}" --box-length 16 --slab-length 4 --step 0.8:1.2 --end-time 0.05 --window-begin 0.025
      --replicates 100 --samples 2 --threads 1 --no-plots)
"$bin" space --out one "${args[@]}" > one.log 2>&1 || { cat one.log; exit 1; }
"$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$bin" space --out two "${args[@]}" > two.log 2>&1 ||
  { cat two.log; exit 1; }
files=$(cd one && find . -name '*.h5' | LC_ALL=C sort)
[[ $(echo "$files" | wc -l) -eq 5 ]] || { echo "expected bed, 2 samples and their 2 reduced files: $files"; exit 1; }
for f in $files; do
  [[ -f two/$f ]] || { echo "missing under np 2: $f"; exit 1; }
  h5diff --exclude-path /provenance "one/$f" "two/$f" > /dev/null || { echo "$f differs under np 2"; exit 1; }
done
cmp one/space.csv two/space.csv
/usr/bin/python3 -c 'import json, sys; assert json.load(open(sys.argv[1])) == json.load(open(sys.argv[2])), "space.json differs"' \
  one/space.json two/space.json

status=0
"$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$bin" config --defaults > refused.log 2>&1 || status=$?
[[ $status -eq 1 ]] || { echo "config under np 2: exit status $status, expected 1"; cat refused.log; exit 1; }
grep -q "share their work among ranks" refused.log || { cat refused.log; exit 1; }
echo "space under np 2 OK: the folder bit-identical to one process's; other commands refused"
