#!/usr/bin/env bash
# Processes against threads on this machine (issue 15, docs/performance.md "Distributed runs"): the
# LAMMPS block (bench/cases/lammps-block-{dry,coupled}.yaml, 41^3 points, 100 steps) on 1 process x
# 1 thread, 1 x 2 and 2 x 1 (strong scaling: the same run), and the block doubled along z on 2 x 1
# (weak scaling: twice the points on twice the processes). Each configuration runs RUNS times
# (default 3), the configurations taking turns so that the machine's drift falls on all alike; the
# medians of run.log's time loop are printed, with the files of 2 x 1 checked against 1 x 2's
# (tests/mpi/compare_runs.sh, its snapshots joined by the build's tests/vtu_join, or VTU_JOIN).
# Usage: bench/scaling-processes.sh [path/to/muppm]   (an MPI build: muppm --version says "; MPI";
# KINDS=dry or KINDS=coupled runs one block)
set -euo pipefail
muppm=${1:-build/bin/muppm}
join=${VTU_JOIN:-$(dirname "$muppm")/../tests/vtu_join}
runs=${RUNS:-3}
here=$(cd "$(dirname "$0")" && pwd)
work=${BENCH_DIR:-out/bench-processes}
mkdir -p "$work"
"$muppm" --version | grep -q "; MPI" || { echo "scaling-processes: $muppm is built without MPI" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : 0.5 * (v[NR / 2] + v[NR / 2 + 1]) }'; }
loop_time() { sed -n 's/^time loop: [0-9]* steps in \([0-9.]*\) s.*/\1/p' "$1/run.log"; }
run() {  # case processes threads out
  if [ "$2" = 1 ]; then
    "$muppm" run "$1" --out "$4" --threads "$3" --quiet > /dev/null
  else
    mpirun -n "$2" --bind-to none "$muppm" run "$1" --out "$4" --threads "$3" --quiet > /dev/null
  fi
}
printf "%-8s %-22s %9s   %s\n" block config "loop (s)" "loop times (s)"
for kind in ${KINDS:-dry coupled}; do
  block="$here/cases/lammps-block-$kind.yaml"
  double="$work/lammps-block-$kind-double.yaml"
  sed 's/max: \[0.205, 0.205, 0.205\]/max: [0.205, 0.205, 0.41]/' "$block" > "$double"
  grep -q "0.41\]" "$double" || { echo "scaling-processes: cannot double $block" >&2; exit 1; }
  declare -A times=()
  for ((k = 0; k < runs; k++)); do
    for config in "1 1 block" "1 2 block" "2 1 block" "2 1 double"; do
      set -- $config
      out="$work/$kind-$1x$2-$3"
      run "$([ "$3" = block ] && echo "$block" || echo "$double")" "$1" "$2" "$out"
      times[$1x$2-$3]+="$(loop_time "$out") "
    done
    bash "$here/../tests/mpi/compare_runs.sh" "$join" "$work/$kind-1x2-block" "$work/$kind-2x1-block" run.log > /dev/null ||
      { echo "scaling-processes: 2 processes wrote other files than 1" >&2; exit 1; }
  done
  for config in 1x1-block 1x2-block 2x1-block 2x1-double; do
    m=$(printf "%s\n" ${times[$config]} | median)
    label="${config%-*} (${config#*-})"
    printf "%-8s %-22s %9.2f   %s\n" "$kind" "$label" "$m" "${times[$config]}"
  done
  unset times
done
