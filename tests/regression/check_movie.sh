#!/usr/bin/env bash
# The movie (issue 16): `saltation movie` renders a short run's snapshots into an MP4 with
# one frame per snapshot, read back with ffprobe, and a still frame as PNG; the frames show
# grains that move; --fps, --still-time and --json do what they say.
#   check_movie.sh <saltation binary> <scratch folder>
set -euo pipefail
bin=$1
dir=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
source "$here/small_snapshot_run.sh"
# Snapshots at t = 0, 0.01, ..., 0.06: 7; --until 0.05 keeps 6 of them.
small_snapshot_run "$bin" 0.06 0.01 run.h5
snapshots=$(/usr/bin/python3 -c 'import h5py; print(len(h5py.File("run.h5", "r")["snapshots"]))')
[[ $snapshots == 7 ]] || { echo "expected 7 snapshots, found $snapshots"; exit 1; }
"$bin" movie run.h5 -o all.mp4 --still still.png > movie.log 2>&1 || { cat movie.log; exit 1; }
"$bin" movie run.h5 -o part.mp4 --until 0.05 > movie.log 2>&1 || { cat movie.log; exit 1; }
frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
[[ $(frames all.mp4) == 7 ]] || { echo "all.mp4: $(frames all.mp4) frames, expected 7"; exit 1; }
[[ $(frames part.mp4) == 6 ]] || { echo "part.mp4: $(frames part.mp4) frames, expected 6"; exit 1; }
[[ -s still.png ]] || { echo "no still frame"; exit 1; }
# --fps sets the frame rate (7 frames at 5 per second), --json says what was written,
# --still-time picks the frame of the still.
"$bin" movie run.h5 -o slow.mp4 --fps 5 --still still_003.png --still-time 0.03 --json > slow.json 2> movie.log \
  || { cat movie.log; exit 1; }
rate=$(ffprobe -v error -select_streams v:0 -show_entries stream=avg_frame_rate -of csv=p=0 slow.mp4)
[[ $rate == 5/1 && $(frames slow.mp4) == 7 ]] || { echo "slow.mp4: rate $rate, $(frames slow.mp4) frames; expected 5/1, 7"; exit 1; }
/usr/bin/python3 -c '
import json
j = json.load(open("slow.json"))
assert j == {"movie": "slow.mp4", "still": "still_003.png"}, j
' || { cat slow.json; exit 1; }
# What the frames show: every frame has grains (coloured pixels in the panels, outside the title,
# the colour bar and the red bed line), consecutive frames differ (the launched grains fly), and
# each still is the frame it should be (the nearest in the movie, which is lossy): the last
# shown by default, t = 0.03 s with --still-time 0.03.
/usr/bin/python3 - <<'PY'
import subprocess
import numpy as np

def pictures(path):
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True, check=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(-1, 1080, 1080, 3).astype(int)[:, 60:, :880]  # the panels

def grain_pixels(p):
    crimson = (p[..., 0] > 150) & (p[..., 1] < 100) & (p[..., 2] < 120)
    return int(((p.max(axis=2) - p.min(axis=2) > 40) & ~crimson).sum())

def differing(a, b):
    return int((np.abs(a - b).max(axis=2) > 60).sum())

movie = pictures("all.mp4")
counts = [grain_pixels(f) for f in movie]
assert min(counts) > 1000, f"frames with few or no grains drawn: coloured pixels {counts}"
moved = [differing(a, b) for a, b in zip(movie, movie[1:])]
assert min(moved) > 50, f"consecutive frames hardly differ (pixels differing: {moved})"
for png, want in (("still.png", 6), ("still_003.png", 3)):
    near = [differing(pictures(png)[0], f) for f in movie]
    assert int(np.argmin(near)) == want, f"{png} is frame {int(np.argmin(near))} of the movie, expected {want} ({near})"
print(f"frames: {min(counts)}+ coloured pixels each, {min(moved)}+ differing from the next; stills OK")
PY
# A run without snapshots is refused, naming the file and the key to set.
small_snapshot_run "$bin" 0.02 0 plain.h5
if "$bin" movie plain.h5 -o none.mp4 > refuse.log 2>&1; then echo "a run without snapshots made a movie"; exit 1; fi
grep -q "plain.h5: no particle snapshots" refuse.log && grep -q "time.snapshot_interval" refuse.log \
  || { cat refuse.log; exit 1; }
# `reproduce` renders sample 0 at u* = 0.8 m/s, and only that sample has snapshots (the
# box is raised to 400 d so that the launched grains stay inside at these shear velocities).
"$bin" reproduce --out rep --shear-velocities 0.6 0.8 --samples 2 --end-time 0.05 --no-dt-check --threads 2 \
    "${small[@]}" --set geometry.height_diameters=400.0 > rep.log 2>&1 || { tail -20 rep.log; exit 1; }
[[ $(frames rep/movie.mp4) == 11 ]] || { echo "rep/movie.mp4: $(frames rep/movie.mp4) frames, expected 11"; exit 1; }
[[ -s rep/movie_still.png ]] || { echo "reproduce wrote no still frame"; exit 1; }
with=$(/usr/bin/python3 -c 'import glob, h5py; print(" ".join(sorted(f for f in glob.glob("rep/runs/*/*.h5") if "snapshots" in h5py.File(f, "r"))))')
[[ $with == "rep/runs/ustar_0.80/sample_00.h5" ]] || { echo "samples with snapshots: '$with'"; exit 1; }
echo "movie OK: 7 and 6 frames; reproduce: 11 frames from its one sample with snapshots"
