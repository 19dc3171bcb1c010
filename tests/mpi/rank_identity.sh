#!/usr/bin/env bash
# A distributed run writes the files of the one-process run, byte for byte (issue 15): each case
# run by itself (no mpirun) and with mpirun -n 2 and -n 4 (4 oversubscribes a 2-core machine), one
# thread a process. Its snapshots are .pvtu files with a piece a process: joined, they are the
# one-process .vtu (compare_runs.sh), and VTK's own reader (ParaView's) opens the last one whole.
# run.log holds timings and the process count: it is the one
# file left out, and it must say how many processes ran.
# Usage: rank_identity.sh MUPPM MPIRUN VTU_JOIN PYTHON OUT CASE...
set -u
muppm=$1; mpirun=$2; join=$3; py=$4; out=$5; shift 5
# As root (CI), OpenMPI wants to be told; shared memory and self only (the machine may have no network).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
fail=0
for case_file in "$@"; do
  c=$(basename "$case_file" .yaml)
  rm -rf "$out/$c-1"
  "$muppm" run "$case_file" --out "$out/$c-1" --threads 1 --quiet >/dev/null || { echo "FAIL: $c by itself"; exit 1; }
  for r in 2 4; do
    rm -rf "$out/$c-$r"
    if ! log=$("$mpirun" -n $r --bind-to none "$muppm" run "$case_file" --out "$out/$c-$r" --threads 1 --quiet 2>&1); then
      echo "FAIL: $c with $r processes:"; echo "$log"; fail=1; continue
    fi
    grep -q "^processes $r (MPI)" "$out/$c-$r/run.log" || { echo "FAIL: $c: run.log does not say $r processes ran"; fail=1; }
    # A dry run's processes hold their own points' and ghosts' bonds only: the first, fewer than the body's.
    if ! grep -q "^fluid:" "$case_file"; then
      held=$(sed -n 's/^bonds held by the first process: \([0-9]*\) of the body.s \([0-9]*\)$/\1 \2/p' "$out/$c-$r/run.log")
      read -r mine body <<<"$held"
      if [ -z "$held" ] || [ "$mine" -ge "$body" ]; then echo "FAIL: $c: the first of $r processes holds ${mine:-?} of ${body:-?} bonds"; fail=1; fi
      echo "$c, $r processes: the first holds $mine of $body bonds"
    fi
    pieces=$(find "$out/$c-$r/fields" -name "step_*.p$((r - 1)).vtu" | wc -l)
    [ "$pieces" -gt 0 ] || { echo "FAIL: $c: no snapshot has a piece of process $((r - 1))"; fail=1; }
    result=$(bash "$(dirname "$0")/compare_runs.sh" "$join" "$out/$c-1" "$out/$c-$r" run.log) || fail=1
    echo "$c, 1 and $r processes: $result"
    last=$(ls "$out/$c-$r"/fields/step_*.pvtu | tail -1)
    "$py" - "$last" "$out/$c-1/fields/$(basename "${last%.pvtu}").vtu" <<'PY' || fail=1
import sys, vtk
def points(path, reader):
    reader.SetFileName(path); reader.Update()
    ids = reader.GetOutput().GetPointData().GetArray("point_id")
    return sorted(int(ids.GetValue(k)) for k in range(ids.GetNumberOfTuples()))
joined = points(sys.argv[1], vtk.vtkXMLPUnstructuredGridReader())
if joined != points(sys.argv[2], vtk.vtkXMLUnstructuredGridReader()):
    sys.exit(f"FAIL: VTK reads {sys.argv[1]} with {len(joined)} points, not the one-process run's")
print(f"VTK reads {sys.argv[1].split('/')[-1]}: {len(joined)} points, each once")
PY
  done
done
exit $fail
