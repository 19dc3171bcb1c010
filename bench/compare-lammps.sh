#!/usr/bin/env bash
# Side-by-side benchmark against LAMMPS peridynamics (issue 6): the same 3-D block of 41^3 points
# on a simple cubic grid, horizon 3.015 spacings, 100 steps, run by LAMMPS (pair_style peri/lps,
# MPI) and by muppm (dry micropolar, no fracture; then with pore water and fracture on), 1 thread
# vs 1 MPI rank and 2 threads vs 2 ranks. Each configuration runs RUNS times (default 3); the
# medians of the time loop's wall time give bond-steps per second = directed bonds x steps / loop
# time (LAMMPS: its "Loop time"; muppm: run.log's time loop). Installs Debian's lammps if missing.
# Usage: bench/compare-lammps.sh [path/to/muppm]
set -euo pipefail
muppm=${1:-build/bin/muppm}
runs=${RUNS:-3}
here=$(cd "$(dirname "$0")" && pwd)
work=${BENCH_DIR:-out/bench-lammps}
mkdir -p "$work"

if ! command -v lmp >/dev/null 2>&1; then
  echo "compare-lammps: installing Debian's lammps"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq lammps >/dev/null
fi
mpi=(mpirun -np)
[ "$(id -u)" -eq 0 ] && mpi=(mpirun --allow-run-as-root -np)

# Directed bonds of the block: offsets n with |n|^2 <= 9 (3.015^2 = 9.09), each (41-|a|)(41-|b|)(41-|c|) times.
bonds=$(awk 'BEGIN { n = 41; s = 0; for (a = -3; a <= 3; a++) for (b = -3; b <= 3; b++) for (c = -3; c <= 3; c++) {
  r = a*a + b*b + c*c; if (r == 0 || r > 9) continue; s += (n - (a<0?-a:a)) * (n - (b<0?-b:b)) * (n - (c<0?-c:c)) } print s }')
steps=100

calc() { awk "BEGIN { printf \"%.10g\", $* }"; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]) }'; }

lammps_loop() {  # ranks -> loop seconds
  local log="$work/lammps-np$1.log"
  OMP_NUM_THREADS=1 "${mpi[@]}" "$1" lmp -in "$here/lammps/in.block.lps" -log none -screen "$log" >/dev/null
  sed -n 's/^Loop time of \([0-9.e+-]*\) on .*/\1/p' "$log"
}

muppm_loop() {  # case threads -> loop seconds (and checks the bond count)
  local out="$work/$1-t$2"
  "$muppm" run "$here/cases/$1.yaml" --out "$out" --threads "$2" --quiet >/dev/null
  local counted
  counted=$(sed -n 's/^bond-steps per second: .* (\([0-9]*\) directed bonds)/\1/p' "$out/run.log")
  if [ "$counted" != "$bonds" ]; then echo "compare-lammps: muppm has $counted bonds, the block $bonds" >&2; exit 1; fi
  sed -n 's/^time loop: [0-9]* steps in \([0-9.]*\) s.*/\1/p' "$out/run.log"
}

declare -A rate
printf "block: 41^3 points, %d directed bonds (%.1f per point), %d steps, %d runs each\n" "$bonds" "$(calc "$bonds / 68921")" "$steps" "$runs"
printf "%-8s %-10s %9s %16s   %s\n" code config "loop (s)" "bond-steps/s" "loop times (s)"
for p in 1 2; do
  for code in lammps dry coupled; do
    times=()
    for ((k = 0; k < runs; k++)); do
      case $code in
        lammps) times+=("$(lammps_loop "$p")") ;;
        dry) times+=("$(muppm_loop lammps-block-dry "$p")") ;;
        coupled) times+=("$(muppm_loop lammps-block-coupled "$p")") ;;
      esac
    done
    m=$(printf "%s\n" "${times[@]}" | median)
    rate[$code$p]=$(calc "$bonds * $steps / $m")
    label=$([ "$code" = lammps ] && echo "$p rank" || echo "$p thread")
    printf "%-8s %-10s %9.3f %16.4e   %s\n" "$code" "$label" "$m" "${rate[$code$p]}" "${times[*]}"
  done
done
for kind in dry coupled; do
  for p in 1 2; do printf "ratio %s %dt: %.2f\n" "$kind" "$p" "$(calc "${rate[$kind$p]} / ${rate[lammps$p]}")"; done
done
printf "muppm 2 threads / 1 thread (dry): %.2f\n" "$(calc "${rate[dry2]} / ${rate[dry1]}")"
