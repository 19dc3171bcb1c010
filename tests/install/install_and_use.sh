#!/usr/bin/env bash
# `cmake --install` into a scratch prefix, then a program outside the project finds the package
# (find_package(muppm) -> muppm::muppm), builds against its headers and library and runs a shipped
# case from the installed share folder; the installed muppm runs it too and names its version.
set -u
build=$1; src=$2; out=$3; version=$4
rm -rf "$out"; mkdir -p "$out"
prefix="$out/prefix"
cmake --install "$build" --prefix "$prefix" > "$out/install.log" 2>&1 || { cat "$out/install.log"; echo "FAIL: install"; exit 1; }
for f in bin/muppm share/muppm/cases/demo-wave-2d.yaml share/muppm/tools/plot_fields.py include/muppm/solvers/run_case.hpp; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
ls "$prefix"/lib*/libmuppm.so* > /dev/null 2>&1 || ls "$prefix"/lib/*/libmuppm.so* > /dev/null 2>&1 || { echo "FAIL: no libmuppm"; exit 1; }
"$prefix/bin/muppm" --version | grep -q "^muppm $version (git " || { echo "FAIL: --version: $("$prefix/bin/muppm" --version)"; exit 1; }
# The PETSc plugin: installed in <libdir>/muppm and found there by the installed muppm (the build
# tree's is not on its search path).
if "$build/bin/muppm" --version | grep -q "; PETSc"; then
  ls "$prefix"/lib*/muppm/muppm_petsc.so > /dev/null 2>&1 || ls "$prefix"/lib/*/muppm/muppm_petsc.so > /dev/null 2>&1 ||
    { echo "FAIL: no muppm_petsc.so"; exit 1; }
  "$prefix/bin/muppm" --version | grep -q "; PETSc" || { echo "FAIL: the installed muppm does not load its PETSc plugin"; exit 1; }
fi
cmake -S "$src/tests/install" -B "$out/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$out/consumer.log" 2>&1 && cmake --build "$out/consumer" >> "$out/consumer.log" 2>&1 ||
  { tail -30 "$out/consumer.log"; echo "FAIL: a program cannot build against the installed package"; exit 1; }
case="$prefix/share/muppm/cases/demo-wave-2d.yaml"
"$out/consumer/run_installed" "$case" "$out/run-library" || { echo "FAIL: the program's run"; exit 1; }
[ -s "$out/run-library/series.csv" ] && [ -s "$out/run-library/fields.pvd" ] || { echo "FAIL: the program's run wrote no results"; exit 1; }
"$prefix/bin/muppm" run "$case" --out "$out/run-binary" --quiet --threads 1 || { echo "FAIL: the installed muppm"; exit 1; }
cmp -s "$out/run-library/series.csv" "$out/run-binary/series.csv" || { echo "FAIL: library and binary runs differ"; exit 1; }
echo "ok: installed into $prefix; a program built against muppm::muppm ran $case"
