#!/usr/bin/env bash
# Nothing lost (issue 4): a run killed with SIGKILL leaves no corrupt or half-written output,
# its last checkpoint is intact, and `run --resume` then finishes bit-identically to an
# uninterrupted run (checked with `saltation diff`, exact tolerance). The checkpoint interval
# is the default (0.25 s): a default run must leave a checkpoint after its first interval
# (issue 12 §1: it left none), and the resumed run must start from that checkpoint's time
# (as it reports and as its file records, /provenance/resumed_from).
#   check_kill_and_resume.sh <saltation binary> <scratch folder>
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
source "$here/small_bed_args.sh"
run=("${small[@]}" --set wind.shear_velocity=0.8 --set time.end_time=0.4)
"$bin" prepare-bed "${small[@]}" -o bed.h5 > /dev/null 2>&1
"$bin" run "${run[@]}" --bed bed.h5 -o whole.h5 > /dev/null 2>&1

# Killed at a fixed step, whatever the machine's speed (issue 28 §3): the hidden
# `--test-signal KILL@0.3` makes the run SIGKILL itself after the step that reaches 0.3 s, with
# the first checkpoint (0.25 s) on disk and the end (0.4 s) not reached.
mkdir killed
status=0
"$bin" run "${run[@]}" --bed bed.h5 -o killed/run.h5 --test-signal KILL@0.3 > killed.log 2>&1 || status=$?
[[ $status -eq 137 ]] || { echo "exit status $status, expected 137 (SIGKILL)"; cat killed.log; exit 1; }
cd killed
[[ ! -e run.h5 ]] || { echo "a killed run left an output file"; exit 1; }
h5dump -H run.h5.checkpoint.h5 > /dev/null || { echo "the checkpoint is corrupt"; exit 1; }
checkpoint_time=$(h5dump -m '%.17g' -a /checkpoint/time run.h5.checkpoint.h5 | awk '/\(0\):/ {print $2}')
awk -v t="$checkpoint_time" 'BEGIN { exit !(t > 0.245 && t < 0.255) }' ||
  { echo "the first checkpoint is at t = $checkpoint_time s, not after the first 0.25 s interval"; exit 1; }
/usr/bin/python3 "$here/resume_checks.py" checkpoints . > ../killed.checkpoints
resumed=$("$bin" run "${run[@]}" --bed ../bed.h5 -o run.h5 --resume --json 2> /dev/null)
resumed_from=$(printf '%s\n' "$resumed" | awk -F': *' '/"resumed_from_time_s"/ {gsub(/[ ,]/, "", $2); print $2}')
awk -v a="$resumed_from" -v b="$checkpoint_time" 'BEGIN { d = a - b; exit !(a > 0 && d == 0) }' ||
  { echo "the resumed run started from t = '$resumed_from' s, not from the checkpoint's $checkpoint_time s"; exit 1; }
/usr/bin/python3 "$here/resume_checks.py" verify . ../killed.checkpoints
"$bin" diff ../whole.h5 run.h5 --brief
echo "kill and resume OK: resumed from the checkpoint at t = $checkpoint_time s, bit-identical"
