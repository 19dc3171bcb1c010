#!/usr/bin/env bash
# A bad decomposition request (issue 15): a run on more processes than the case has points is
# refused before its first step, by every process alike, with exit status 2 and a message that
# names the process count; it writes no run directory. Two processes on the same case run.
# Usage: too_many_processes.sh MUPPM MPIRUN CASE OUT
set -u
muppm=$1; mpirun=$2; case_file=$3; out=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$out"; mkdir -p "$out"
"$mpirun" -n 3 --bind-to none "$muppm" run "$case_file" --out "$out/three" --quiet > "$out/three.log" 2>&1
rc=$?
echo "3 processes: exit status $rc: $(cat "$out/three.log")"
[ $rc -eq 2 ] || { echo "FAIL: exit status $rc, expected 2"; exit 1; }
grep -q "mpirun -n 3: more ranks than the case's 2 points" "$out/three.log" || { echo "FAIL: the message does not say why"; exit 1; }
[ "$(grep -c "more ranks" "$out/three.log")" -eq 1 ] || { echo "FAIL: the message is not printed once (by the first process)"; exit 1; }
if grep -q "MPI_ABORT" "$out/three.log"; then echo "FAIL: the processes were aborted, not ended"; exit 1; fi
[ ! -e "$out/three" ] || { echo "FAIL: the refused run wrote $out/three"; exit 1; }
"$mpirun" -n 2 --bind-to none "$muppm" run "$case_file" --out "$out/two" --quiet > "$out/two.log" 2>&1 ||
  { echo "FAIL: 2 processes on 2 points"; cat "$out/two.log"; exit 1; }
grep -q "^processes 2 (MPI)" "$out/two/run.log" || { echo "FAIL: run.log does not say 2 processes"; exit 1; }
echo "ok"
