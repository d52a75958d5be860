#!/usr/bin/env bash
# What the real program records under /provenance (issue 28 §4, docs/output-format.md), for
# `prepare-bed` and `run` on the tests' small bed: the commit and version that
# `saltation version --json` reports, the seed given with --set run.seed (an integer
# attribute, equal to the configuration's), this machine's host name, and a wall time and
# start/end times that lie within what this script measured around the command. Then
# `saltation diff` of two identical runs ignores what differs from run to run (host, times).
#   check_provenance.sh <saltation binary> <scratch folder>
set -euo pipefail
bin=$1
dir=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=small_bed_args.sh
source "$here/small_bed_args.sh"
rm -rf "$dir" && mkdir -p "$dir"
cd "$dir"
seed=987654321  # not the default (1)

"$bin" version --json > version.json
# timed <name> <command...>: runs it, recording the UTC second before and the wall seconds it took.
timed() {
  local name=$1
  shift
  date -u +%Y-%m-%dT%H:%M:%SZ > "$name.before"
  local t0=$EPOCHREALTIME
  "$@" > "$name.log" 2>&1 || { tail -20 "$name.log"; exit 1; }
  echo "$t0 $EPOCHREALTIME" > "$name.seconds"
  date -u +%Y-%m-%dT%H:%M:%SZ > "$name.after"
}
timed bed "$bin" prepare-bed "${small[@]}" --set run.seed=$seed -o bed.h5
timed run "$bin" run "${small[@]}" --set run.seed=$seed --set time.end_time=0.02 --bed bed.h5 -o run.h5

/usr/bin/python3 - "$seed" <<'PY'
import json, math, re, socket, sys, tomllib
import h5py
seed = int(sys.argv[1])
version = json.load(open("version.json"))
iso = re.compile(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$")
for name in ("bed", "run"):
    with h5py.File(f"{name}.h5", "r") as f:
        a = f["provenance"].attrs
        text = lambda key: a[key].decode() if isinstance(a[key], bytes) else str(a[key])
        config = tomllib.loads(f["provenance/config"][()].decode())
        assert text("git_commit") == version["git_commit"], f"{name}: git_commit {text('git_commit')}, version --json says {version['git_commit']}"
        assert text("version") == version["version"], f"{name}: version {text('version')}, version --json says {version['version']}"
        assert a["seed"].dtype.kind == "i", f"{name}: seed is stored as {a['seed'].dtype}, not an integer"
        assert int(a["seed"]) == seed, f"{name}: /provenance@seed = {a['seed']}, --set run.seed={seed}"
        assert config["run"]["seed"] == seed, f"{name}: the configuration records run.seed = {config['run']['seed']}"
        assert text("hostname") == socket.gethostname() != "", f"{name}: hostname '{text('hostname')}', this machine is '{socket.gethostname()}'"
        # Within this script's clock readings around the command (one second of rounding each side).
        before, after = open(f"{name}.before").read().strip(), open(f"{name}.after").read().strip()
        start, end = text("start_time"), text("end_time")
        assert iso.match(start) and iso.match(end), f"{name}: start_time '{start}', end_time '{end}' are not ISO 8601 UTC"
        assert before <= start <= end <= after, f"{name}: start {start} .. end {end} not within {before} .. {after}"
        t0, t1 = map(float, open(f"{name}.seconds").read().split())
        wall, took = float(a["wall_time"]), t1 - t0
        assert math.isfinite(wall) and 0.0 < wall <= took, f"{name}: wall_time = {wall} s, the command took {took} s"
        print(f"{name}.h5: commit {text('git_commit')}, seed {int(a['seed'])}, host {text('hostname')}, "
              f"{start} .. {end}, wall {wall:.3f} s of the command's {took:.3f} s")
PY

# A second identical run: diff passes, and what differs from run to run is ignored by default...
"$bin" run "${small[@]}" --set run.seed=$seed --set time.end_time=0.02 --bed bed.h5 -o run2.h5 > run2.log 2>&1 \
  || { tail -20 run2.log; exit 1; }
"$bin" diff run2.h5 run.h5 --json > diff.json || { echo "diff of two identical runs failed"; cat diff.json; exit 1; }
/usr/bin/python3 - <<'PY'
import json
r = json.load(open("diff.json"))
want = {"/provenance@start_time", "/provenance@end_time", "/provenance@hostname", "/provenance@wall_time"}
assert want <= set(r["ignored"]), f"diff ignores {r['ignored']}, not all of {sorted(want)}"
assert {"/provenance@seed", "/provenance@git_commit"} <= {e["path"] for e in r["entries"]}, "diff does not show the seed and commit"
PY
# ...and compared (shown, never failing) without the defaults: the wall times differ.
"$bin" diff run2.h5 run.h5 --no-default-ignores --json > diff_all.json || { echo "diff --no-default-ignores failed"; exit 1; }
/usr/bin/python3 -c '
import json
e = {e["path"]: e for e in json.load(open("diff_all.json"))["entries"]}
assert "/provenance@wall_time" in e and "/provenance@hostname" in e, "not compared without the default ignores"
assert e["/provenance@wall_time"]["status"] != "equal", "two runs took exactly the same wall time?"
'
# In a sweep each sample's times are its own run's, not the sweep's: one thread runs the
# samples one after the other, so a sample's wall time is at most the time between the
# previous sample's file and its own (a wall time measured from when the sweep was planned
# would also hold the previous samples' runs).
"$bin" reproduce "${small[@]}" --preset quick --shear-velocities 0.6 --samples 3 --end-time 0.05 --no-dt-check \
    --set geometry.height_diameters=400.0 --no-descent --no-plots --threads 1 --out sweep > sweep.log 2>&1 || { tail -20 sweep.log; exit 1; }
/usr/bin/python3 - <<'PY'
import glob, os
import h5py
runs = sorted(glob.glob("sweep/runs/ustar_0.60/*.h5"), key=os.path.getmtime)
assert len(runs) == 3, runs
for previous, run in zip(runs, runs[1:]):
    with h5py.File(run, "r") as f:
        wall = float(f["provenance"].attrs["wall_time"])
    between = os.path.getmtime(run) - os.path.getmtime(previous)
    assert 0.0 < wall <= between, f"{run}: wall_time {wall:.3f} s, but it was written {between:.3f} s after {previous}"
print("sweep: each sample's wall time is its own run's")
PY
echo "provenance OK"
