#!/usr/bin/env bash
# Our VTU/PVD output read back by VTK's own XML reader (a real client, not our parser).
set -u
muppm=$1; py=$2; dir=$3; out=$4
rm -rf "$out"
"$muppm" run "$dir/vtk_case.yaml" --out "$out" --quiet >/dev/null || { echo "FAIL: run"; exit 1; }
"$py" "$dir/read_with_vtk.py" "$out" 1600.0
