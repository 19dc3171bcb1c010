cmake_minimum_required(VERSION 3.24)
project(muppm VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MUPPM_WERROR "Treat warnings as errors" OFF)
option(MUPPM_TESTS "Build tests" ON)
option(MUPPM_BENCH "Build benchmarks" ON)
# Code for this machine's vector units (AVX2 on the x86 machines we run on): the dry 3-D
# step ran 17 % faster (bench/compare-lammps.sh, docs/performance.md). Off for a portable binary.
option(MUPPM_NATIVE "Compile with -march=native" ON)

# AddressSanitizer + UndefinedBehaviorSanitizer on everything (.ci/run builds it into build-asan and
# runs the unit and verification tests there; any report fails the test).
option(MUPPM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The case reader's libFuzzer target (needs clang: CMAKE_CXX_COMPILER=clang++; make validate runs it).
option(MUPPM_FUZZ "Build the case reader's fuzz target (clang, libFuzzer)" OFF)
# OpenMP threads in the loops over points (off: one thread; Spack's ~openmp).
option(MUPPM_OPENMP "Use OpenMP threads" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
if(MUPPM_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
find_package(CLI11 CONFIG QUIET)
# Distributed runs (mpirun -n R muppm run CASE; docs/architecture.md): AUTO uses MPI where CMake
# finds it (Debian's libopenmpi-dev, which scripts/install-deps.sh installs), OFF builds the
# one-process program, ON requires MPI. Without mpirun the MPI build runs as one process.
set(MUPPM_MPI AUTO CACHE STRING "Build with MPI for distributed runs (AUTO, ON, OFF)")
set_property(CACHE MUPPM_MPI PROPERTY STRINGS AUTO ON OFF)
set(MUPPM_HAVE_MPI OFF)
if(MUPPM_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(MUPPM_HAVE_MPI ON)
elseif(MUPPM_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
  set(MUPPM_HAVE_MPI ${MPI_CXX_FOUND})
endif()
message(STATUS "muppm: MPI ${MUPPM_HAVE_MPI}")
# The implicit bulk step's solve over the processes (fluid.bulk_solver: petsc): PETSc's KSP, from
# Debian's libpetsc-real-dev (built with OpenMPI; needs the MPI build). AUTO uses it where
# pkg-config finds it, ON requires it.
set(MUPPM_PETSC AUTO CACHE STRING "Build with PETSc for the distributed implicit bulk solve (AUTO, ON, OFF)")
set_property(CACHE MUPPM_PETSC PROPERTY STRINGS AUTO ON OFF)
set(MUPPM_HAVE_PETSC OFF)
if(MUPPM_HAVE_MPI AND NOT MUPPM_PETSC STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(PETSC QUIET IMPORTED_TARGET PETSc)
  endif()
  set(MUPPM_HAVE_PETSC ${PETSC_FOUND})
endif()
if(MUPPM_PETSC STREQUAL "ON" AND NOT MUPPM_HAVE_PETSC)
  message(FATAL_ERROR "MUPPM_PETSC=ON: PETSc not found by pkg-config (libpetsc-real-dev), or the build has no MPI")
endif()
message(STATUS "muppm: PETSc ${MUPPM_HAVE_PETSC}")

add_compile_options(-Wall -Wextra)
# No implicit fused multiply-adds: the bits of a result follow from the source's arithmetic, not
# from which loops the compiler chose to inline, so that a restructured kernel can be checked
# byte for byte against the one it replaces (docs/performance.md). It costs nothing measurable.
add_compile_options(-ffp-contract=off)
if(MUPPM_NATIVE)
  # AVX-512 off: GCC 12 warns (maybe-uninitialized) inside its own avx512fintrin.h for Eigen's
  # packets, which fails the -Werror build; AVX2 + FMA units are used.
  add_compile_options(-march=native -mno-avx512f)
endif()
if(MUPPM_SANITIZE OR MUPPM_FUZZ)
  set(muppm_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(MUPPM_FUZZ)
    list(APPEND muppm_sanitizers -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${muppm_sanitizers})
  add_link_options(-fsanitize=address,undefined)
endif()
if(MUPPM_WERROR)
  add_compile_options(-Werror)
endif()

add_subdirectory(src/muppm)

if(MUPPM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(MUPPM_BENCH)
  add_subdirectory(bench/micro)
endif()

if(MUPPM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/install.cmake)
