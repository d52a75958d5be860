#!/usr/bin/env bash
# Pipeline check (issue 6): `saltation reproduce --preset quick` runs end to end and writes
# non-empty figures and tables. It asserts nothing about the physics beyond what a short
# run shows: transport has started (Q_s > 0 at every u*) and more at the stronger wind; every
# sample has its profiles at every profile interval and the series of every meaning of "above
# the bed"; the figures' axes hold data (drawn pixels inside the axes); and a run of the
# quick preset's configuration takes its checkpoints at the default interval (issue 17).
#   check_quick_reproduce.sh <saltation binary> <scratch folder>
set -euo pipefail
bin=$1
out=$2
rm -rf "$out"
"$bin" reproduce --preset quick --out "$out" --threads 2 > "$out.log" 2>&1 || { tail -30 "$out.log"; exit 1; }
for f in fig1.png fig1.pdf fig2.png fig2.pdf fig_threshold.png threshold.csv summary.csv summary.md fits.json bed.h5; do
  [[ -s "$out/$f" ]] || { echo "missing or empty: $out/$f"; exit 1; }
done
/usr/bin/python3 - "$out" <<'PY'
import json, sys
fits = json.load(open(sys.argv[1] + "/fits.json"))
qs = [p["Q_s"]["value"] for p in fits["points"]]
assert len(qs) == 2, qs
assert all(q > 0 for q in qs), f"no transport: {qs}"
assert qs[1] > qs[0], f"flux should grow with u*: {qs}"
selections = {t["selection"] for t in fits["tables"]}
expected = {"solid_fraction", "wind", "geometric", "fast", "above_0d", "above_2d", "faster_0.1mps", "faster_0.5mps", "transport_base"}
assert expected <= selections, f"a table per meaning of 'above the bed': missing {expected - selections}"
thr = fits["threshold"]
assert [r["shear_velocity"] for r in thr["descent"]["steps"]][:1] == [0.5], thr["descent"]
assert all(r["samples"] == 3 for r in thr["from_rest"] + thr["descent"]["steps"])
assert set(thr["fits"]) == {"flux_quadratic", "mass_friction", "flux_cubic"}
# fits.json format 2 (issue 29): a relaxation rate's intervals say whose they are.
assert fits["format_version"] == 2, fits.get("format_version")
for table in fits["tables"]:
    for point in table["points"]:
        for q in ("M", "V", "Q") if "relaxation" in point else ():
            rate = point["relaxation"][q]["rate"]
            for old in ("low", "high", "median", "ci_low", "ci_high"):
                assert old not in rate and old not in point["relaxation"][q]["entry_time"], (q, old, rate)
            assert "fit_ci_low" in rate and "fit_ci_high" in rate, rate
            assert (rate["status"] == "ok") == ("bootstrap_low" in rate and "bootstrap_high" in rate), rate

# The step response (issue 27 §3): 1.2 m/s from the saturated states at 0.6 m/s, 2 samples,
# under both figure selections, each beside the launch from rest; and its table.
for table in fits["tables"]:
    if table["selection"] not in fits["figure_selections"]:
        assert "step_response" not in table, table["selection"]
        continue
    [step] = table["step_response"]
    assert (step["from_shear_velocity"], step["shear_velocity"], step["samples"]) == (0.6, 1.2, 2), step
    assert step["label"] == "step_ustar_1.20" and "from_rest" in step, step.keys()
    assert "alternatives" in step["saturation_fit"], step["saturation_fit"].keys()
import csv as csvmod
rows = list(csvmod.DictReader(open(sys.argv[1] + "/step_response.csv")))
assert [r["selection"] for r in rows] == fits["figure_selections"], rows

import glob, h5py, os, numpy as np
import matplotlib.image as mpimg
folder = sys.argv[1]
for point in fits["points"]:
    with h5py.File(folder + "/" + point["ensemble_file"], "r") as f:
        import tomllib
        config = tomllib.loads(f["provenance/config"][()].decode())
        end, every = config["time"]["end_time"], config["time"]["profile_interval"]
        times = f["profiles/time"][()]
        assert len(times) >= round(end / every), f"{point['ensemble_file']}: profiles at {times}, expected every {every} s to {end} s"
        assert "profiles/density" not in f and "samples" not in f, "per-sample data belongs in the companion"
        name = f.attrs["samples_file"]  # the companion, as the ensemble file names it
        name = name.decode() if isinstance(name, bytes) else name
        companion = os.path.join(os.path.dirname(folder + "/" + point["ensemble_file"]), name)
        with h5py.File(companion, "r") as c:
            assert np.any(c["profiles/density"][()] > 0), "empty density profiles"
            assert c["samples/M"].shape[0] == 3, c["samples/M"].shape
        for name in ("solid_fraction", "wind", "geometric", "fast"):
            for q in ("M", "Q", "V"):
                assert f"timeseries/{q}_{name}" in f, f"missing /timeseries/{q}_{name}"
# Each step sample starts from its own sweep sample's final state at 0.6 m/s: the same grains,
# so the same M at its t = 0 as the sweep sample's last record, bit for bit, then its own run.
for k in range(2):
    with h5py.File(f"{folder}/runs/ustar_0.60/sample_{k:02d}.h5", "r") as a, \
         h5py.File(f"{folder}/runs/step_ustar_1.20/sample_{k:02d}.h5", "r") as b:
        assert a["final_state/position"].shape == b["final_state/position"].shape
        assert not np.array_equal(a["final_state/position"][()], b["final_state/position"][()])
        ma, mb = a["timeseries/M_solid_fraction"][()], b["timeseries/M_solid_fraction"][()]
        assert mb[0] == ma[-1], (k, ma[-1], mb[0])
samples = glob.glob(folder + "/runs/*/sample_*.h5")
assert samples, "no sample files"
for path in samples:
    with h5py.File(path, "r") as f:
        assert len(f["profiles/time"][()]) > 1, f"{path}: only {len(f['profiles/time'][()])} profile(s)"
# Data on the axes: dark pixels inside the plot area once the frame (rows and columns that
# are mostly dark) is taken out. Tick labels, a legend or a note stay below 1000 (the quick
# preset's empty figure 2: 914); figure 1's three curves give over 6000. Figure 2 holds data only where an L_s fit converged (the quick
# preset's runs are usually too short: then it says so).
def data_pixels(path):
    rgb = mpimg.imread(path)[..., :3]
    h, w, _ = rgb.shape
    dark = np.all(rgb[int(0.1 * h):int(0.85 * h), int(0.1 * w):int(0.95 * w)] < 0.35, axis=-1)
    dark[dark.mean(axis=1) > 0.5, :] = False
    dark[:, dark.mean(axis=0) > 0.5] = False
    return int(dark.sum())
figures = ["fig1.png"]
if any(p["saturation_fit"].get("status") == "converged" for p in fits["points"]):
    figures.append("fig2.png")
for fig in figures:
    drawn = data_pixels(folder + "/" + fig)
    assert drawn > 1500, f"{fig}: only {drawn} dark pixels inside the axes: are they empty?"
print("quick reproduction OK: Q_s =", qs, "; profiles, definitions and figure data present")
PY
# Results of one preset are never overwritten by another without --force (issue 16): the
# refusal comes before anything is written, names what it found, and changes nothing.
before=$(sha256sum "$out/fits.json")
if "$bin" reproduce --preset full --out "$out" --analysis-only > "$out.refuse.log" 2>&1; then
  echo "--preset full was allowed to write over quick results"; exit 1
fi
grep -q "preset 'quick' (this run: 'full')" "$out.refuse.log" || { cat "$out.refuse.log"; exit 1; }
[[ $(sha256sum "$out/fits.json") == "$before" ]] || { echo "the refused run changed fits.json"; exit 1; }
echo "quick results protected from another preset"

# The analysis alone refits what is on disk, and needs the git-ignored companions: without
# one it stops before fitting and names it.
# It reproduces the run's summaries byte for byte: the CSVs, and fits.json outside run_info.
mkdir -p "$out.before-refit"
cp "$out"/fits.json "$out"/summary.csv "$out"/threshold.csv "$out"/transport_base.csv "$out"/step_response.csv "$out.before-refit/"
"$bin" reproduce --preset quick --out "$out" --analysis-only > "$out.refit.log" 2>&1 || { tail -20 "$out.refit.log"; exit 1; }
for f in summary.csv threshold.csv transport_base.csv step_response.csv; do
  cmp -s "$out/$f" "$out.before-refit/$f" || { echo "--analysis-only changed $f"; diff "$out.before-refit/$f" "$out/$f" | head; exit 1; }
done
/usr/bin/python3 - "$out/fits.json" "$out.before-refit/fits.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["run_info"]["analysis_only"] is True and b["run_info"]["analysis_only"] is False
a.pop("run_info"); b.pop("run_info")
assert a == b, "--analysis-only changed fits.json outside run_info"
PY
rm -rf "$out.before-refit"
companion=$(ls "$out"/ensemble/ustar_*.samples.h5 | head -1)  # a sweep point: the analysis resamples it
mv "$companion" "$companion.away"
if "$bin" reproduce --preset quick --out "$out" --analysis-only > "$out.nocompanion.log" 2>&1; then
  echo "--analysis-only ran without $companion"; exit 1
fi
grep -q "$(basename "$companion")" "$out.nocompanion.log" || { cat "$out.nocompanion.log"; exit 1; }
mv "$companion.away" "$companion"
echo "analysis alone: refits the same summaries from the ensemble files, and names a missing companion"

# Checkpoints: a run of a sample's own configuration, longer than one checkpoint interval,
# must leave a checkpoint beside its output while it runs, at that interval. It is killed at a
# fixed step, 1.5 intervals in, whatever the machine's speed (issue 28 §3: the hidden
# `--test-signal KILL@T` makes it SIGKILL itself after the step that reaches T), so the
# checkpoint found is the periodic one: nothing else writes one under SIGKILL.
sample=$(ls "$out"/runs/*/sample_*.h5 | head -1)
/usr/bin/python3 -c 'import h5py,sys; print(h5py.File(sys.argv[1],"r")["provenance/config"][()].decode())' "$sample" > "$out/sample.toml"
read -r interval every < <(/usr/bin/python3 -c 'import tomllib,sys; t=tomllib.load(open(sys.argv[1],"rb"))["time"]; print(t["checkpoint_interval"], t["sample_interval"])' "$out/sample.toml")
end=$(/usr/bin/python3 -c "print(2.5 * $interval)")
kill_at=$(/usr/bin/python3 -c "print(1.5 * $interval)")
rm -rf "$out/checkpointed" && mkdir "$out/checkpointed"
status=0
"$bin" run "$out/sample.toml" --set "time.end_time=$end" --bed "$out/bed.h5" -o "$out/checkpointed/run.h5" \
  --test-signal "KILL@$kill_at" > "$out/checkpointed.log" 2>&1 || status=$?
[[ $status -eq 137 ]] || { echo "the run was not killed at t = $kill_at s (exit status $status)"; cat "$out/checkpointed.log"; exit 1; }
/usr/bin/python3 "$(dirname "$0")/resume_checks.py" checkpoints "$out/checkpointed" > "$out/checkpointed.list"
[[ $(wc -l < "$out/checkpointed.list") -eq 1 ]] ||
  { echo "no checkpoint in a run of $end s with checkpoint_interval = $interval s, killed at $kill_at s"; exit 1; }
at=$(awk '{print $2}' "$out/checkpointed.list")
# Checkpoints are taken at sample steps nearest the interval: within half a sample of it.
awk -v t="$at" -v i="$interval" -v s="$every" 'BEGIN { d = t - i; exit !(d <= s / 2 && -d <= s / 2) }' ||
  { echo "the checkpoint is at t = $at s, not at the interval $interval s"; exit 1; }
echo "checkpoint taken at t = $at s in a run of $end s (interval $interval s)"
