#!/usr/bin/env bash
# The options of `saltation reproduce` that no other test runs (issue 28 §6), end to end on
# the tests' small bed (two samples of 0.02 s per u*, no time-step check), each asserted by
# its effect on the folder and fits.json:
# - --config FILE: every file of the folder (bed, runs, ensembles) and fits.json record the
#   file's keys (a 60-grain bed, contact.restitution = 0.7, run.seed = 5, also as
#   /provenance@seed);
# - --no-descent: no descent files, and fits.json has no descent (the quick preset's starts at
#   0.6 m/s, which the sweep has);
# - --threshold-fit-max 0.75: the threshold laws are fitted to u* <= 0.75 m/s only (0.6 and
#   0.7 of 0.6, 0.7, 0.8), and run_info records it;
# - --json: stdout is fits.json and nothing else, with the figures and the movie drawn;
# - --descent-steps 0.55 0.45 --descent-step-time 0.01 --descent-samples 1: the descent runs
#   those two steps (not the preset's 0.5 and 0.4), one sample each, 0.01 s long;
# - --no-step-response (with --step-targets 0.8, which would run one): no step files, no
#   step_response in fits.json;
# - --step-targets 0.8 --step-time 0.01 --step-samples 1: one sample at 0.8 m/s from the 0.6
#   m/s sample's final state, 0.01 s long, in fits.json's step_response and step_response.csv;
#   a target the sweep lacks is refused by name before any folder exists.
#   check_reproduce_flags.sh <saltation binary> <scratch folder>
set -euo pipefail
bin=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir"
cd "$dir"
failed=0
common=(--preset quick --samples 2 --end-time 0.02 --no-dt-check --threads 2)
cat > base.toml <<'EOF'
# The tests' small bed (small_bed_args.sh) with another restitution and seed.
[run]
seed = 5
[geometry]
preset = "custom"
length_x_diameters = 8.0
length_y_diameters = 4.0
height_diameters = 200.0
bed_grains = 60
[contact]
restitution = 0.7
[launch]
grains = 3
[bed_preparation]
rain_height_diameters = 30.0
min_settle_time = 0.05
settle_kinetic_energy = 1e-3
EOF

"$bin" reproduce --config base.toml "${common[@]}" --shear-velocities 0.6 0.7 0.8 --no-descent \
    --no-step-response --step-targets 0.8 \
    --threshold-fit-max 0.75 --json --out a > a.json 2> a.log || { tail -30 a.log; exit 1; }
if /usr/bin/python3 - <<'PY'
import glob, json, sys, tomllib
import h5py
failures = []
def check(ok, message):
    if not ok:
        failures.append(message)

fits = json.load(open("a/fits.json"))
# --json (with the figures and the movie drawn)
try:
    check(json.load(open("a.json")) == fits, "--json: reproduce --json printed something else than fits.json")
except json.JSONDecodeError as e:
    failures.append(f"--json: stdout is not JSON ({e}): {open('a.json').read()[:200]!r}")
check(glob.glob("a/fig1.png") and glob.glob("a/movie.mp4"), "the figures and the movie were not drawn")

# --config
files = sorted(glob.glob("a/**/*.h5", recursive=True))
check(any("/runs/" in f for f in files) and any("/ensemble/" in f for f in files) and "a/bed.h5" in files, files)
for path in files:
    with h5py.File(path, "r") as f:
        c = tomllib.loads(f["provenance/config"][()].decode())
        seed = int(f["provenance"].attrs["seed"])
    found = (c["contact"]["restitution"], c["run"]["seed"], seed, c["geometry"]["bed_grains"])
    check(found == (0.7, 5, 5, 60), f"--config: {path} records restitution, seed, @seed, bed grains {found}")
with h5py.File("a/bed.h5", "r") as f:
    check(len(f["bed/radius"]) == 60, f"--config: the bed has {len(f['bed/radius'])} grains")
c = tomllib.loads(fits["config"])
check((c["contact"]["restitution"], c["run"]["seed"]) == (0.7, 5), f"--config: fits.json records {fits['config']}")

# --no-descent
check(not glob.glob("a/**/descent*", recursive=True), f"--no-descent: {glob.glob('a/**/descent*', recursive=True)}")
descent = fits["threshold"]["descent"]
check(descent["start_shear_velocity"] is None and descent["steps"] == [], f"--no-descent: fits.json has {descent}")

# --no-step-response
check(not glob.glob("a/**/step_*", recursive=True), f"--no-step-response: {glob.glob('a/**/step_*', recursive=True)}")
check(not any("step_response" in t for t in fits["tables"]), "--no-step-response: fits.json has a step_response")

# --threshold-fit-max 0.75
check(fits["run_info"]["threshold_fit_max_shear_velocity"] == 0.75, f"--threshold-fit-max: {fits['run_info']}")
for law, fit in fits["threshold"]["fits"].items():
    check(fit["u_range"][1] == 0.75 and fit["u_used"] == [0.6, 0.7] and fit["points"] == 2,
          f"--threshold-fit-max: {law} is fitted to {fit['points']} points, u* in {fit.get('u_used')}, range {fit['u_range']}")
for f in failures:
    print("FAIL", f)
print(f"--config, --no-descent, --no-step-response, --threshold-fit-max, --json: {len(failures)} failures ({len(files)} files)")
sys.exit(1 if failures else 0)
PY
then :; else failed=1; fi

"$bin" reproduce --config base.toml "${common[@]}" --shear-velocities 0.6 --no-plots \
    --descent-steps 0.55 0.45 --descent-step-time 0.01 --descent-samples 1 --out b > b.log 2>&1 || { tail -30 b.log; exit 1; }
if /usr/bin/python3 - <<'PY'
import glob, json, os, sys, tomllib
import h5py
failures = []
folders = sorted(os.path.basename(p) for p in glob.glob("b/runs/descent_*"))
if folders != ["descent_ustar_0.45", "descent_ustar_0.55"]:
    failures.append(f"--descent-steps: the steps run are {folders}")
for u in (0.55, 0.45):
    runs = sorted(glob.glob(f"b/runs/descent_ustar_{u:.2f}/*.h5"))
    if [os.path.basename(r) for r in runs] != ["sample_00.h5"]:
        failures.append(f"--descent-samples: u* = {u} has {runs}")
    if not runs:
        continue
    with h5py.File(runs[0], "r") as f:
        c = tomllib.loads(f["provenance/config"][()].decode())
        end = f["timeseries/time"][-1]
    if c["wind"]["shear_velocity"] != u:
        failures.append(f"--descent-steps: {runs[0]} ran at u* = {c['wind']['shear_velocity']}")
    # The run stops at the step nearest its end time (dt = 4.6 us).
    if not (c["time"]["end_time"] == 0.01 and abs(end - 0.01) < 1e-5):
        failures.append(f"--descent-step-time: {runs[0]} has time.end_time = {c['time']['end_time']}, ends at {end} s")
descent = json.load(open("b/fits.json"))["threshold"]["descent"]
steps = [(s["shear_velocity"], s["samples"]) for s in descent["steps"]]
if descent["start_shear_velocity"] != 0.6 or steps != [(0.55, 1), (0.45, 1)]:
    failures.append(f"fits.json's descent starts at {descent['start_shear_velocity']} with (u*, samples) {steps}")
for f in failures:
    print("FAIL", f)
print(f"--descent-steps, --descent-step-time, --descent-samples: {len(failures)} failures")
sys.exit(1 if failures else 0)
PY
then :; else failed=1; fi
if "$bin" reproduce --config base.toml "${common[@]}" --shear-velocities 0.6 0.8 --step-targets 0.9 --out bad > bad.log 2>&1; then
  echo "FAIL --step-targets 0.9 (not in the sweep) was accepted"; failed=1
fi
grep -q "u\* = 0.9 m/s is not in the sweep" bad.log || { echo "FAIL --step-targets: the refusal does not name the target:"; cat bad.log; failed=1; }
[[ ! -e bad ]] || { echo "FAIL --step-targets: the refused run made its folder"; failed=1; }
"$bin" reproduce --config base.toml "${common[@]}" --shear-velocities 0.6 0.8 --no-descent --no-plots \
    --step-targets 0.8 --step-time 0.01 --step-samples 1 --out c > c.log 2>&1 || { tail -30 c.log; exit 1; }
if /usr/bin/python3 - <<'PY'
import csv, glob, json, os, sys, tomllib
import h5py
import numpy as np
failures = []
runs = sorted(glob.glob("c/runs/step_*/*.h5"))
if runs != ["c/runs/step_ustar_0.80/sample_00.h5"]:
    failures.append(f"--step-targets/--step-samples: the step runs are {runs}")
else:
    with h5py.File(runs[0], "r") as f, h5py.File("c/runs/ustar_0.60/sample_00.h5", "r") as start:
        c = tomllib.loads(f["provenance/config"][()].decode())
        end = f["timeseries/time"][-1]
        if c["wind"]["shear_velocity"] != 0.8:
            failures.append(f"--step-targets: {runs[0]} ran at u* = {c['wind']['shear_velocity']}")
        if not (c["time"]["end_time"] == 0.01 and abs(end - 0.01) < 1e-5):
            failures.append(f"--step-time: {runs[0]} has time.end_time = {c['time']['end_time']}, ends at {end} s")
        if f["timeseries/M"][0] != start["timeseries/M"][-1]:
            failures.append("the step does not start from the 0.6 m/s sample's final state")
fits = json.load(open("c/fits.json"))
steps = [(p["from_shear_velocity"], p["shear_velocity"], p["samples"]) for p in fits.get("step_response", [])]
if steps != [(0.6, 0.8, 1)]:
    failures.append(f"fits.json's step_response is {steps}")
rows = list(csv.DictReader(open("c/step_response.csv")))
if [(r["from_shear_velocity"], r["shear_velocity"]) for r in rows][:1] != [("0.6", "0.8")]:
    failures.append(f"step_response.csv: {rows}")
for f in failures:
    print("FAIL", f)
print(f"--step-targets, --step-time, --step-samples: {len(failures)} failures")
sys.exit(1 if failures else 0)
PY
then :; else failed=1; fi
[[ $failed -eq 0 ]] && echo "reproduce flags OK"
exit $failed
