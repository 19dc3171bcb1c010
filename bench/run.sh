#!/usr/bin/env bash
# Whole-run benchmarks of the explicit step: a 2-D 200 x 100 block, dry and with pore water (the
# fluid's cost on the same grid), and a dry 3-D 40^3 block,
# horizon 3 spacings, 1 and 2 threads. Reports bond-steps per second (directed bonds x steps /
# wall time of the time loop), the loop's wall time and the peak memory per directed bond (the
# process's resident peak over its bonds: points and output included), as muppm's run.log measures them.
set -euo pipefail
muppm=${1:-build/bin/muppm}
work=${BENCH_DIR:-out/bench}
mkdir -p "$work"
here=$(cd "$(dirname "$0")" && pwd)
printf "%-22s %8s %10s %8s %12s %16s %10s\n" case threads bonds steps "loop (s)" "bond-steps/s" "B/bond"
for c in dry-2d-200x100 fluid-2d-200x100 dry-3d-40cube; do
  for t in 1 2; do
    out="$work/$c-t$t"
    "$muppm" run "$here/cases/$c.yaml" --out "$out" --threads "$t" --quiet >/dev/null
    loop=$(sed -n 's/^time loop: \([0-9]*\) steps in \([0-9.]*\) s.*/\1 \2/p' "$out/run.log")
    rate=$(sed -n 's/^bond-steps per second: \([0-9.e+]*\) (\([0-9]*\) directed bonds)/\1 \2/p' "$out/run.log")
    memory=$(sed -n 's/^peak memory: .* (\([0-9.]*\) B per directed bond.*/\1/p' "$out/run.log")
    set -- $loop $rate $memory
    printf "%-22s %8s %10s %8s %12s %16s %10s\n" "$c" "$t" "$4" "$1" "$2" "$3" "$5"
  done
done

# The implicit bulk step (issue 17): a 400-point confined unsaturated column whose operator is
# re-assembled and re-factorised every step (the pattern and its symbolic analysis kept); the
# time per step of the loop, 1 thread.
out="$work/implicit-column"
"$muppm" run "$here/cases/implicit-column.yaml" --out "$out" --threads 1 --quiet >/dev/null
loop=$(sed -n 's/^time loop: \([0-9]*\) steps in \([0-9.]*\) s.*/\1 \2/p' "$out/run.log")
set -- $loop
printf "\n%-22s %8s %8s %12s %14s\n" case threads steps "loop (s)" "ms per step"
printf "%-22s %8s %8s %12s %14s\n" implicit-column 1 "$1" "$2" "$(awk -v n="$1" -v t="$2" 'BEGIN { printf "%.2f", 1000 * t / n }')"

# Whole cases at full resolution (WHOLE=1, or `make bench-cases`): Example 2a grid 2 and Example 4
# base, 2 threads, wall time of the run and its time loop's bond-steps per second.
if [ "${WHOLE:-0}" = 1 ]; then
  printf "\n%-22s %8s %12s %16s\n" case threads "wall (s)" "bond-steps/s"
  for c in ex2a-grid2 ex4-base; do
    out="$work/$c"
    start=$(date +%s.%N)
    "$muppm" run "$here/../cases/$c.yaml" --out "$out" --threads 2 --quiet >/dev/null
    wall=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }')
    rate=$(sed -n 's/^bond-steps per second: \([0-9.e+]*\) .*/\1/p' "$out/run.log")
    printf "%-22s %8s %12s %16s\n" "$c" 2 "$wall" "$rate"
  done
  # The implicit bulk step in 3-D: sparse LU against BiCGSTAB with an incomplete LU (the 3-D
  # default) and, where the build has it, PETSc's KSP; 6 000 points, 5 steps, 2 threads.
  printf "\n%-22s %10s %8s %12s %14s\n" case solver steps "loop (s)" "s per step"
  solvers="direct iterative"
  "$muppm" --version | grep -q PETSc && solvers="$solvers petsc"
  for solver in $solvers; do
    out="$work/implicit-column-3d-$solver"
    mkdir -p "$out"
    sed "s/^  bulk_solver: .*/  bulk_solver: $solver/" "$here/cases/implicit-column-3d.yaml" >"$out.yaml"
    "$muppm" run "$out.yaml" --out "$out" --threads 2 --quiet >/dev/null
    loop=$(sed -n 's/^time loop: \([0-9]*\) steps in \([0-9.]*\) s.*/\1 \2/p' "$out/run.log")
    set -- $loop
    printf "%-22s %10s %8s %12s %14s\n" implicit-column-3d "$solver" "$1" "$2" "$(awk -v n="$1" -v t="$2" 'BEGIN { printf "%.2f", t / n }')"
  done
fi
