#!/usr/bin/env bash
# The implicit bulk step solved by PETSc's KSP over the processes (fluid.bulk_solver: petsc,
# issue 15): V8's Terzaghi column (6 points wide, 20 rows, T_v = 0.2) by one process and with
# mpirun -n 2 and -n 4 meets the series solution's bound, and every point's pore pressure is the
# one-process run's within 1e-9 of the load (KSP's sums, and so the last bits, follow the rows'
# split over the processes: KSP stops at 1e-12 of the right-hand side); on one process, 2 threads
# write the files of 1.
# Usage: petsc_bulk.sh MUPPM MPIRUN PY DIR OUT  (DIR: tests/verification)
set -u
muppm=$1; mpirun=$2; py=$3; here=$4; out=$5
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$out"; mkdir -p "$out"
for r in 1 2 4; do
  launcher="$out/muppm-$r"
  if [ $r = 1 ]; then
    printf '#!/bin/sh\nexec "%s" "$@"\n' "$muppm" > "$launcher"
  else
    printf '#!/bin/sh\nexec "%s" -n %s --bind-to none "%s" "$@"\n' "$mpirun" "$r" "$muppm" > "$launcher"
  fi
  chmod +x "$launcher"
  bash "$here/terzaghi_matrix.sh" "$launcher" "$py" "$here" "$out/$r" 6 20 solid_first petsc symmetry single 0.2 ||
    { echo "FAIL: the column with $r process(es)"; exit 1; }
  grep -q "PETSc's KSP" "$out/$r/run/run.log" || { echo "FAIL: run.log does not name PETSc ($r processes)"; exit 1; }
  [ $r = 1 ] || grep -q "^processes $r (MPI)" "$out/$r/run/run.log" || { echo "FAIL: run.log does not say $r processes"; exit 1; }
done
# KSP runs on one thread: the one-process run on 2 threads writes the same files.
"$muppm" run "$out/1/case.yaml" --out "$out/1-threads-2" --threads 2 --quiet > /dev/null || { echo "FAIL: 2 threads"; exit 1; }
diff -r -q -x run.log "$out/1/run" "$out/1-threads-2" || { echo "FAIL: 2 threads wrote other files than 1"; exit 1; }
echo "1 process: the files of 1 and 2 threads identical"
"$py" - "$out" <<'PY'
import glob, sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
def pressures(run):  # the last snapshot's pore pressure, by point id
    name = sorted(glob.glob(f"{run}/fields/step_*.pvtu") or glob.glob(f"{run}/fields/step_*.vtu"))[-1]
    reader = vtk.vtkXMLGenericDataObjectReader(); reader.SetFileName(name); reader.Update()
    data = reader.GetOutput().GetPointData()
    ids, p = vtk_to_numpy(data.GetArray("point_id")), vtk_to_numpy(data.GetArray("pore_pressure"))
    by_id = np.empty_like(p); by_id[ids] = p
    return by_id
out = sys.argv[1]
one, load = pressures(f"{out}/1/run"), 1.0e6
ok = True
for r in (2, 4):
    d = np.max(np.abs(pressures(f"{out}/{r}/run") - one)) / load
    print(f"{r} processes: largest |p - p(1 process)| / load = {d:.3g} (bound 1e-9)")
    ok &= d <= 1e-9
sys.exit(0 if ok else 1)
PY
