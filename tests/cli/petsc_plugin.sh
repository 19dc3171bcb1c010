#!/usr/bin/env bash
# The PETSc plugin (muppm_petsc.so, docs/architecture.md "Distributed runs") is loaded only by a
# run that solves with fluid.bulk_solver: petsc: a case without it maps none of PETSc's libraries.
# A muppm that cannot find the plugin (a copy outside its tree) says so, naming the key, and
# MUPPM_PLUGIN_DIR points it to the plugin's folder.
set -u
muppm=$1; plugin_dir=$2; case_file=$3; out=$4
rm -rf "$out"; mkdir -p "$out/bin"
fail=0
sed 's/^  bulk_flow: implicit$/  bulk_flow: implicit\n  bulk_solver: petsc/' "$case_file" > "$out/petsc.yaml"
grep -q "bulk_solver: petsc" "$out/petsc.yaml" || { echo "FAIL: no petsc case made from $case_file"; exit 1; }
if ! "$muppm" --version | grep -q "; PETSc"; then
  "$muppm" check "$out/petsc.yaml" > "$out/check.txt" 2>&1 && { echo "FAIL: a build without PETSc accepts bulk_solver: petsc"; exit 1; }
  grep -q "fluid.bulk_solver: petsc: this muppm was built without PETSc" "$out/check.txt" || { cat "$out/check.txt"; echo "FAIL: message"; exit 1; }
  echo "ok: no PETSc in this build, and the case reader says so"; exit 0
fi
loads() {  # command...: how many times the dynamic loader opens a PETSc library or the plugin
  LD_DEBUG=files "$@" 2>&1 >/dev/null | grep -cE "file=.*(libpetsc|muppm_petsc)"
}
n=$(loads "$muppm" run "$case_file" --out "$out/plain" --quiet --threads 1)
[ "$n" -eq 0 ] || { echo "FAIL: a run without bulk_solver: petsc opened PETSc ($n files)"; fail=1; }
n=$(loads "$muppm" check "$out/petsc.yaml")
[ "$n" -gt 0 ] || { echo "FAIL: the petsc case's check did not load the plugin"; fail=1; }
cp "$muppm" "$out/bin/muppm"
"$out/bin/muppm" --version | grep -q "; PETSc" && { echo "FAIL: a muppm without its plugin says PETSc"; fail=1; }
if "$out/bin/muppm" check "$out/petsc.yaml" > "$out/check.txt" 2>&1; then
  echo "FAIL: a muppm without its plugin accepts bulk_solver: petsc"; fail=1
else
  grep -q "fluid.bulk_solver: petsc: its plugin muppm_petsc.so was not found" "$out/check.txt" || { cat "$out/check.txt"; echo "FAIL: message"; fail=1; }
fi
MUPPM_PLUGIN_DIR=$plugin_dir "$out/bin/muppm" check "$out/petsc.yaml" > /dev/null ||
  { echo "FAIL: MUPPM_PLUGIN_DIR=$plugin_dir did not give the copy its plugin"; fail=1; }
[ $fail = 0 ] && echo "ok: the plugin loads on demand, and a muppm without it says so"
exit $fail
