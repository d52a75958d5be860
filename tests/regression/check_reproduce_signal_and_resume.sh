#!/usr/bin/env bash
# `reproduce` stopped by SIGTERM, as Slurm's `--signal=TERM` stops a job before its time limit
# (issue 28 §2), then the same command again, as resubmitting the batch script: it exits 130
# without ensemble files or fits, keeps the finished sample, resumes the other from the
# checkpoint the signal made (its file records that it started at that checkpoint's time),
# and the folder ends bit-identical to an uninterrupted run's outside /provenance
# (compare_reproductions.sh: h5diff and `saltation diff` for the HDF5 files, fits.json outside
# run_info, summary.csv, summary.md).
# Deterministic (issue 28 §3): one thread runs the two samples in order, and the second sends
# SIGTERM to its own process after the step that reaches 25 ms (the hidden
# `--test-signal TERM@0.025:2`); the program's handler takes it as it takes Slurm's. Small:
# the tests' small bed, one u*, two samples of 50 ms, periodic checkpoints every 20 ms, so
# that the signal's checkpoint (30 ms) is not a periodic one (20 and 40 ms).
#   check_reproduce_signal_and_resume.sh <saltation binary> <scratch folder>
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
source "$here/small_bed_args.sh"
opts=(--preset quick "${small[@]}" --shear-velocities 1.2 --samples 2 --end-time 0.05
      --set time.checkpoint_interval=0.02 --no-dt-check --no-descent --no-plots --threads 1)
"$bin" reproduce "${opts[@]}" --out whole > whole.log 2>&1 || { tail -30 whole.log; exit 1; }

status=0
"$bin" reproduce "${opts[@]}" --out stopped --test-signal TERM@0.025:2 > stopped-1.log 2>&1 || status=$?
[[ $status -eq 130 ]] || { echo "exit status $status, expected 130"; tail -30 stopped-1.log; exit 1; }
[[ ! -e stopped/fits.json && -z "$(ls stopped/ensemble 2> /dev/null)" ]] ||
  { echo "a stopped reproduce wrote ensemble files or fits"; exit 1; }
finished=$(find stopped/runs -name 'sample_*.h5' -not -name '*.checkpoint.h5' | sort)
[[ $finished == stopped/runs/*/sample_00.h5 ]] || { echo "finished before the stop: '$finished', expected sample_00 alone"; exit 1; }
/usr/bin/python3 "$here/resume_checks.py" checkpoints stopped > stopped.checkpoints
read -r stopped_run checkpoint_time < stopped.checkpoints
[[ $(wc -l < stopped.checkpoints) -eq 1 && $stopped_run == runs/*/sample_01.h5 ]] ||
  { echo "checkpoints after the stop:"; cat stopped.checkpoints; exit 1; }
# The signal's own checkpoint, at the first sample (5 ms) after 25 ms: not the periodic one of 20 ms.
awk -v t="$checkpoint_time" 'BEGIN { exit !(t > 0.025 && t < 0.0301) }' ||
  { echo "the checkpoint is at t = $checkpoint_time s, not at the first sample after the signal"; exit 1; }
kept=$(sha256sum "$finished")

"$bin" reproduce "${opts[@]}" --out stopped > stopped-2.log 2>&1 || { tail -30 stopped-2.log; exit 1; }
grep -q "1 samples run, 1 found finished" stopped-2.log || { tail stopped-2.log; exit 1; }
[[ $(sha256sum "$finished") == "$kept" ]] || { echo "the rerun rewrote the finished $finished"; exit 1; }
/usr/bin/python3 "$here/resume_checks.py" verify stopped stopped.checkpoints
"$here/compare_reproductions.sh" "$bin" stopped whole
echo "reproduce stopped by SIGTERM at t = $checkpoint_time s of $stopped_run and rerun: identical to the uninterrupted run"
