#!/usr/bin/env bash
# Side-by-side speed of LAMMPS's granular package and `saltation bench` on the same state
# (../shared/bench/lammps/bench.data, same contacts, dt, skin and steps), run interleaved
# so both see the same machine load. Prints both figures per repetition, the medians and
# the ratio; also the ratio per CPU-second (LAMMPS's "CPU use" line, our thread CPU
# time), which is steadier on a shared machine.
#   bash ci/bench-vs-lammps.sh                       # REPS=3 NSTEPS=20000
#   REPS=5 NSTEPS=100000 SALTATION=build/h-me/saltation bash ci/bench-vs-lammps.sh
# Needs: lmp (WITH_LAMMPS=1 bash ci/install-deps.sh) and a release build of saltation.
set -euo pipefail
cd "$(dirname "$0")/.."
REPS=${REPS:-3}
NSTEPS=${NSTEPS:-20000}
LAMMPS_DIR=${LAMMPS_DIR:-$(pwd)/../shared/bench/lammps}
SALTATION=${SALTATION:-build/release/apps/saltation}
THREADS=${THREADS:-$(nproc)}
[[ -x "$SALTATION" ]] || { echo "no $SALTATION: bash ci/build.sh release (or set SALTATION=...)" >&2; exit 1; }
[[ -x "$LAMMPS_DIR/run.sh" ]] || { echo "no $LAMMPS_DIR/run.sh (set LAMMPS_DIR=...)" >&2; exit 1; }
command -v lmp >/dev/null || { echo "no lmp: WITH_LAMMPS=1 bash ci/install-deps.sh" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END{ if (NR%2) printf "%.6g\n", a[(NR+1)/2]; else printf "%.6g\n", (a[NR/2]+a[NR/2+1])/2 }'; }
json_field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }

echo "# $(date -u +%Y-%m-%dT%H:%M:%SZ) host cores: $(nproc --all) load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# state: $LAMMPS_DIR/bench.data, $NSTEPS steps, $REPS interleaved repetitions; saltation: $SALTATION"
: >"$tmp/lmp" >"$tmp/lmp_cpu" >"$tmp/slt" >"$tmp/slt_cpu" >"$tmp/slt_all"
for r in $(seq 1 "$REPS"); do
  NPS=1 REPS=1 NSTEPS="$NSTEPS" LOGDIR="$tmp/lmp_r$r" "$LAMMPS_DIR/run.sh" >"$tmp/lmp_r$r.out"
  lmp_rate=$(sed -n 's/^lammps_particle_steps_per_s=//p' "$tmp/lmp_r$r.out")
  lmp_cpu_pct=$(awk '/CPU use with/ {sub("%","",$1); print $1}' "$tmp/lmp_r$r/bench_np1_r1.log" | tail -1)
  lmp_per_cpu=$(awk -v a="$lmp_rate" -v p="$lmp_cpu_pct" 'BEGIN{printf "%.6g", a*100/p}')
  "$SALTATION" bench --lammps-data "$LAMMPS_DIR/bench.data" --steps "$NSTEPS" --threads "$THREADS" --json >"$tmp/slt_r$r.json"
  slt_rate=$(json_field "$tmp/slt_r$r.json" particle_steps_per_s_one_thread)
  slt_per_cpu=$(json_field "$tmp/slt_r$r.json" particle_steps_per_cpu_s_one_thread)
  slt_all=$(json_field "$tmp/slt_r$r.json" particle_steps_per_s_all_cores)
  # Same physics? LAMMPS's thermo KE at the last step (column c_ke) against ours.
  lmp_ke=$(awk -v n="$NSTEPS" '$1==n && NF>=4 {ke=$4} END{print ke}' "$tmp/lmp_r$r/bench_np1_r1.log")
  slt_ke=$(json_field "$tmp/slt_r$r.json" final_kinetic_energy_J)
  echo "rep=$r lammps_1rank=$lmp_rate (cpu use ${lmp_cpu_pct}%, per cpu-s $lmp_per_cpu)" \
       "saltation_1thread=$(printf %.6g "$slt_rate") (per cpu-s $(printf %.6g "$slt_per_cpu"))" \
       "saltation_all_cores=$(printf %.6g "$slt_all") [$THREADS copies]" \
       "ratio=$(awk -v a="$slt_rate" -v b="$lmp_rate" 'BEGIN{printf "%.3f", a/b}')"
  echo "rep=$r kinetic energy after $NSTEPS steps: lammps=$lmp_ke J saltation=$(printf %.8g "$slt_ke") J" \
       "(relative difference $(awk -v a="$slt_ke" -v b="$lmp_ke" 'BEGIN{printf "%.2g", (a-b)/b}'); the" \
       "trajectories part slowly, as any two codes' do: rounding differs)"
  echo "$lmp_rate" >>"$tmp/lmp"; echo "$lmp_per_cpu" >>"$tmp/lmp_cpu"
  echo "$slt_rate" >>"$tmp/slt"; echo "$slt_per_cpu" >>"$tmp/slt_cpu"; echo "$slt_all" >>"$tmp/slt_all"
done
L=$(median <"$tmp/lmp"); S=$(median <"$tmp/slt"); LC=$(median <"$tmp/lmp_cpu"); SC=$(median <"$tmp/slt_cpu")
echo "summary: lammps_1rank_median=$L saltation_1thread_median=$S saltation_all_cores_median=$(median <"$tmp/slt_all") [particle-steps/s]"
echo "summary per cpu-second: lammps=$LC saltation=$SC ratio=$(awk -v a="$SC" -v b="$LC" 'BEGIN{printf "%.3f", a/b}')"
echo "ratio_saltation_over_lammps=$(awk -v a="$S" -v b="$L" 'BEGIN{printf "%.3f", a/b}')"
