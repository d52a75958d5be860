#!/usr/bin/env bash
# A results folder holds one configuration (issue 28), through the real CLI, on the tests'
# small bed (one u*, two samples of 0.02 s, a one-step descent, no time-step check):
# - a changed configuration without --force is refused (exit 1), naming the files, and
#   nothing is written;
# - --force with another --set moves the old folder aside whole (nothing lost), and every
#   file of the new folder (bed, runs, ensembles, companions, descent) records the new
#   configuration; nothing of the old run is left in it; --force with nothing to replace
#   moves nothing;
# - a folder whose fits.json matches but which holds one sample, checkpoint or companion of
#   another configuration is refused naming that file, with and without --analysis-only;
# - time.end_time from --set or --config that reproduce would replace is refused naming
#   --end-time, and accepted when it is what runs anyway; wind.shear_velocity alike, naming
#   --shear-velocities.
#   check_reproduce_force.sh <saltation binary> <scratch folder>
set -euo pipefail
bin=$1
dir=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=small_bed_args.sh
source "$here/small_bed_args.sh"
rm -rf "$dir" && mkdir -p "$dir"
cd "$dir"
opts=("${small[@]}" --preset quick --shear-velocities 0.6 --samples 2 --end-time 0.02 --no-dt-check --no-plots
      --threads 2 --descent-steps 0.5 --descent-step-time 0.01 --descent-samples 2)
other=(--set contact.restitution=0.8)

# Every entry of a folder (type and name) and every file's bytes.
snapshot() { (cd "$1" && find . -printf '%y %p\n' | LC_ALL=C sort && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum); }
# Runs reproduce, which must exit exactly 1 and print every further argument of expect=().
refused() {
  local log=$1; shift
  local status=0
  "$bin" reproduce "$@" > "$log" 2>&1 || status=$?
  [[ $status -eq 1 ]] || { echo "exit status $status, expected 1: reproduce $*"; cat "$log"; exit 1; }
  for text in "${expect[@]}"; do
    grep -qF -- "$text" "$log" || { echo "the refusal does not say: $text"; cat "$log"; exit 1; }
  done
}
# Asserts that every HDF5 file under $1 (and fits.json) records contact.restitution = $2.
all_made_with() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import glob, json, sys, tomllib, h5py
folder, wanted = sys.argv[1], float(sys.argv[2])
files = sorted(glob.glob(folder + "/**/*.h5", recursive=True))
kinds = {"bed.h5": 0, "/runs/ustar_": 0, "/runs/descent_": 0, ".samples.h5": 0, "/ensemble/descent_": 0}
for path in files:
    with h5py.File(path, "r") as f:
        e = tomllib.loads(f["provenance/config"][()].decode())["contact"]["restitution"]
    assert e == wanted, f"{path} records contact.restitution = {e}, expected {wanted}"
    for k in kinds:
        kinds[k] += k in path
assert all(kinds.values()), f"not every kind of file is there to check: {kinds} in {files}"
e = tomllib.loads(json.load(open(folder + "/fits.json"))["config"])["contact"]["restitution"]
assert e == wanted, f"fits.json records contact.restitution = {e}"
print(f"{folder}: {len(files)} files, all made with contact.restitution = {wanted}")
PY
}

"$bin" reproduce "${opts[@]}" --out q1 > q1.log 2>&1 || { tail -30 q1.log; exit 1; }
all_made_with q1 0.65
snapshot q1 > q1.before

# 1. Another configuration without --force: refused by name, nothing written.
expect=("refusing to write over q1" "q1/bed.h5: made with contact.restitution = 0.65 (this run: 0.8)"
        "q1/runs/ustar_0.60/sample_01.h5: made with contact.restitution = 0.65 (this run: 0.8)"
        "q1/ensemble/ustar_0.60.samples.h5: made with" "q1/ensemble/descent_ustar_0.50.h5: made with" "--force")
refused refuse.log "${opts[@]}" "${other[@]}" --out q1
cmp -s <(snapshot q1) q1.before || { echo "the refused run changed q1"; diff <(snapshot q1) q1.before; exit 1; }
echo "another configuration without --force: refused, q1 unchanged"

# 2. time.end_time that reproduce would replace: refused naming --end-time, nothing written.
expect=("time.end_time = 0.05 s from --set" "--end-time")
refused endtime-set.log "${opts[@]}" --set time.end_time=0.05 --out q-end
printf '[time]\nend_time = 0.05\n' > end.toml
expect=("time.end_time = 0.05 s from --config end.toml" "--end-time")
refused endtime-config.log "${opts[@]}" --config end.toml --out q-end
[[ ! -e q-end ]] || { echo "a refused end time wrote q-end"; exit 1; }
echo "time.end_time replaced by reproduce: refused naming --end-time"
# ... and wind.shear_velocity, which the sweep sets per point: refused naming --shear-velocities.
expect=("wind.shear_velocity = 0.9 m/s from --set" "--shear-velocities 0.9")
refused ustar-set.log "${opts[@]}" --set wind.shear_velocity=0.9 --out q-ustar
printf '[wind]\nshear_velocity = 0.9\n' > ustar.toml
expect=("wind.shear_velocity = 0.9 m/s from --config ustar.toml" "--shear-velocities 0.9")
refused ustar-config.log "${opts[@]}" --config ustar.toml --out q-ustar
[[ ! -e q-ustar ]] || { echo "a refused u* wrote q-ustar"; exit 1; }
echo "wind.shear_velocity replaced by reproduce: refused naming --shear-velocities"

# 3. --force with another --set (and the end time that runs anyway, accepted): the old folder
# is moved aside whole, and the new one holds only the new configuration.
touch marker
sleep 1  # whole seconds of modification time between the old files and the marker
"$bin" reproduce "${opts[@]}" "${other[@]}" --set time.end_time=0.02 --out q1 --force > force.log 2>&1 ||
  { tail -30 force.log; exit 1; }
moved=(q1.replaced-*)
[[ ${#moved[@]} -eq 1 && -d ${moved[0]} ]] || { echo "no folder moved aside: ${moved[*]}"; cat force.log; exit 1; }
grep -qF "moved q1 aside to ${moved[0]}" force.log || { echo "--force does not say where it moved q1"; cat force.log; exit 1; }
cmp -s <(snapshot "${moved[0]}") q1.before || { echo "the moved folder is not the old one, whole"; exit 1; }
grep -q "reproduce: 2 samples run, 0 found finished" force.log || { echo "old samples were reused"; cat force.log; exit 1; }
all_made_with q1 0.8
old=$(find q1 ! -newer marker | head -5)
[[ -z $old ]] || { echo "left from the old run: $old"; exit 1; }
cmp -s <(cd q1 && find . | LC_ALL=C sort) <(cd "${moved[0]}" && find . | LC_ALL=C sort) ||
  { echo "the new folder holds other files than a run writes"; exit 1; }
echo "--force: old folder moved whole to ${moved[0]}, every file of q1 made with the new configuration"

# Nothing to replace: --force moves nothing and reuses the finished samples.
"$bin" reproduce "${opts[@]}" "${other[@]}" --out q1 --force > force-again.log 2>&1 || { tail -30 force-again.log; exit 1; }
[[ $(find . -maxdepth 1 -name 'q1.replaced-*' | wc -l) -eq 1 ]] || { echo "--force moved a folder of this configuration"; exit 1; }
grep -q "reproduce: 0 samples run, 2 found finished" force-again.log || { cat force-again.log; exit 1; }

# 4. A folder whose fits.json matches, holding one file of another configuration.
mixed() {  # <name> <file under the folder>: the old folder with that one file from q1
  cp -a "${moved[0]}" "$1"
  cp "q1/$2" "$1/${3:-$2}"
  [[ -z ${3:-} ]] || rm "$1/$2"
  snapshot "$1" > "$1.before"
}
unchanged() { cmp -s <(snapshot "$1") "$1.before" || { echo "the refused run changed $1"; exit 1; }; }
mixed m-sample runs/ustar_0.60/sample_01.h5
expect=("m-sample/runs/ustar_0.60/sample_01.h5: made with contact.restitution = 0.8 (this run: 0.65)" "1 file(s)")
refused m-sample.log "${opts[@]}" --out m-sample
unchanged m-sample
refused m-sample-analysis.log "${opts[@]}" --out m-sample --analysis-only
unchanged m-sample
mixed m-checkpoint runs/ustar_0.60/sample_01.h5 runs/ustar_0.60/sample_01.h5.checkpoint.h5
expect=("m-checkpoint/runs/ustar_0.60/sample_01.h5.checkpoint.h5: made with contact.restitution = 0.8 (this run: 0.65)")
refused m-checkpoint.log "${opts[@]}" --out m-checkpoint
unchanged m-checkpoint
mixed m-companion ensemble/ustar_0.60.samples.h5
expect=("m-companion/ensemble/ustar_0.60.samples.h5: made with contact.restitution = 0.8 (this run: 0.65)" "1 file(s)")
refused m-companion-analysis.log "${opts[@]}" --out m-companion --analysis-only
unchanged m-companion
echo "one sample, checkpoint or companion of another configuration: refused by name, with and without --analysis-only"
