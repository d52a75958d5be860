#!/usr/bin/env bash
# Nothing lost across ranks (issue 15): an MPI job whose ranks are killed with SIGKILL in
# the middle of the sweep (a node lost, or a time limit's hard kill) is finished by
# rerunning the same command: the finished samples are kept, the unfinished ones continue
# from their checkpoints (each records that it resumed from its checkpoint's time), and the
# results are bit-identical to a single-process run.
# A shortened quick preset (2 samples of 0.1 s) keeps it to about a minute. Checkpoints at every sample (time.checkpoint_interval = sample_interval
# = 5 ms), so that every running sample has one soon after it starts, whatever its step.
#   check_mpi_kill_and_resume.sh <saltation binary> <mpiexec> <scratch folder>
set -euo pipefail
bin=$1
mpiexec=$2
dir=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir" && mkdir -p "$dir/single" "$dir/killed"
opts=(--preset quick --samples 2 --end-time 0.1 --set time.checkpoint_interval=0.005 --no-plots)
"$bin" reproduce "${opts[@]}" --out "$dir/single" --threads 2 > "$dir/single.log" 2>&1 ||
  { tail -30 "$dir/single.log"; exit 1; }

mpi=("$mpiexec" --allow-run-as-root --oversubscribe -np 3 "$bin" reproduce "${opts[@]}" --out "$dir/killed" --threads 1)
samples() { find "$dir/killed/runs" -name 'sample_*.h5' -not -name '*.checkpoint.h5' 2> /dev/null | wc -l; }
checkpoints() { find "$dir/killed/runs" -name '*.checkpoint.h5' 2> /dev/null | wc -l; }
# Killed at a fixed step, whatever the machine's speed (issue 28 §3): with the hidden
# `--test-signal KILL@0.05:2` the second sample each rank runs SIGKILLs its rank after the
# step that reaches 0.05 s (of 0.1 s), so the first rank there has one sample finished and
# checkpoints of the second on disk; mpirun then ends the other ranks (SIGTERM: they
# checkpoint and stop), wherever they are. So at least one sample is finished, one is not,
# and one checkpoint is left, on any machine.
status=0
"${mpi[@]}" --test-signal KILL@0.05:2 > "$dir/killed-1.log" 2>&1 || status=$?
[[ $status -ne 0 ]] || { echo "mpirun exited 0 although a rank was killed"; exit 1; }
done_at_kill=$(samples)
left=$(checkpoints)
echo "killed with $done_at_kill of 6 samples finished and $left checkpoints"
[[ $done_at_kill -ge 1 && $done_at_kill -lt 6 && $left -ge 1 ]] || { echo "the kill was not mid-sweep"; tail "$dir/killed-1.log"; exit 1; }
[[ ! -e "$dir/killed/fits.json" ]] || { echo "a killed job wrote fits.json"; exit 1; }
/usr/bin/python3 "$here/resume_checks.py" checkpoints "$dir/killed" > "$dir/killed.checkpoints"

"${mpi[@]}" > "$dir/killed-2.log" 2>&1 || { tail -30 "$dir/killed-2.log"; exit 1; }
grep -q "found finished on 3 ranks" "$dir/killed-2.log" || { tail "$dir/killed-2.log"; exit 1; }
found=$(sed -n 's/.* \([0-9]*\) found finished on 3 ranks.*/\1/p' "$dir/killed-2.log")
[[ "$found" == "$done_at_kill" ]] || { echo "the rerun found $found finished samples, $done_at_kill were"; exit 1; }
/usr/bin/python3 "$here/resume_checks.py" verify "$dir/killed" "$dir/killed.checkpoints"
"$here/compare_reproductions.sh" "$bin" "$dir/killed" "$dir/single"
echo "MPI kill and resume OK: $done_at_kill samples kept, $left resumed from checkpoints, bit-identical"
