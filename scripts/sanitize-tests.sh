#!/usr/bin/env bash
# The unit and verification tests again, built with AddressSanitizer + UndefinedBehaviorSanitizer
# (build-asan/, gcc's runtimes); any report fails its test. .ci/run calls it after `make test`.
# It is also the one-process build's test (MUPPM_MPI=OFF: no MPI compiled in; make test's build
# has it where MPI is installed).
# Under the sanitizers the 3-D energy, Cosserat, fracture-energy, wave and stable-step tests take
# 1.5-8 minutes each (their 2-D twins run in seconds and cover the same code), and the coupled
# step's bisection repeats the 6 x 8 patch's matrix 18 times (the other CoupledStability tests
# build the same matrices): they are left out here so that CI fits its time; `SANITIZE_ALL=1`
# runs every one.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMUPPM_SANITIZE=ON -DMUPPM_BENCH=OFF -DMUPPM_MPI=OFF ${CMAKE_FLAGS:-}
cmake --build "$build" -j "$(nproc)"
exclude='3D$|CoupledStability.AutomaticStepIsBelowTheTrueLimit'
[ "${SANITIZE_ALL:-0}" = 1 ] && exclude='^$'
cd "$build"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest -L 'unit|verification' -E "$exclude" -j "$(nproc)" --output-on-failure
