#!/usr/bin/env bash
# The real Ctrl-C / SIGTERM path (issue 17): a run sent SIGINT or SIGTERM exits with status
# 130, writes no output, leaves a checkpoint at its next sample, and `run --resume` then
# starts from that checkpoint's time and finishes bit-identically to an uninterrupted run
# (`saltation diff`, exact). The periodic checkpoints are set beyond the end of the run, so
# the checkpoint found can only be the one the signal made.
# The signal comes at a fixed step, whatever the machine's speed (issue 28 §3): the hidden
# `--test-signal SIG@T` makes the run send it to itself after the step that reaches T, and
# the program's own handler takes it as it takes a signal from outside.
#   check_signal_and_resume.sh <saltation binary> <scratch folder>
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
source "$here/small_bed_args.sh"
# Samples every 5 ms: the signal after t = 42.5 ms stops the run at its sample of 45 ms.
signal_time=0.0425
run=("${small[@]}" --set wind.shear_velocity=0.8 --set time.end_time=0.08 --set time.checkpoint_interval=100.0)
"$bin" prepare-bed "${small[@]}" -o bed.h5 > /dev/null 2>&1
"$bin" run "${run[@]}" --bed bed.h5 -o whole.h5 > /dev/null 2>&1

for sig in INT TERM; do
  rm -rf "$sig" && mkdir "$sig"
  out=$sig/run.h5
  status=0
  "$bin" run "${run[@]}" --bed bed.h5 -o "$out" --test-signal "$sig@$signal_time" > "$sig.log" 2>&1 || status=$?
  [[ $status -eq 130 ]] || { echo "SIG$sig: exit status $status, expected 130"; cat "$sig.log"; exit 1; }
  [[ ! -e $out ]] || { echo "SIG$sig: an interrupted run wrote its output"; exit 1; }
  [[ -f $out.checkpoint.h5 ]] || { echo "SIG$sig: no checkpoint was left"; exit 1; }
  h5dump -H "$out.checkpoint.h5" > /dev/null || { echo "SIG$sig: the checkpoint is corrupt"; exit 1; }
  /usr/bin/python3 "$here/resume_checks.py" checkpoints "$sig" > "$sig.checkpoints"
  checkpoint_time=$(awk '{print $2}' "$sig.checkpoints")
  # The first sample after the signal: within one sample (5 ms, rounded to whole steps) of it.
  awk -v t="$checkpoint_time" -v s="$signal_time" 'BEGIN { exit !(t > s && t < s + 0.0051) }' ||
    { echo "SIG$sig: the checkpoint is at t = $checkpoint_time s, not at the first sample after $signal_time s"; exit 1; }
  "$bin" run "${run[@]}" --bed bed.h5 -o "$out" --resume > "$sig.resume.log" 2>&1 || { cat "$sig.resume.log"; exit 1; }
  /usr/bin/python3 "$here/resume_checks.py" verify "$sig" "$sig.checkpoints"
  "$bin" diff whole.h5 "$out" --brief > /dev/null || { "$bin" diff whole.h5 "$out" --brief; exit 1; }
  echo "SIG$sig: exit 130, checkpoint left at t = $checkpoint_time s, resumed from it bit-identically"
done
