find_package(GTest REQUIRED)
include(GoogleTest)

function(muppm_gtest name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_executable(muppm_${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/gtest_main.cpp)
  target_include_directories(muppm_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(muppm_${name} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,muppm_lib>" GTest::gtest)
  gtest_discover_tests(muppm_${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${name} ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

muppm_gtest(unit)
muppm_gtest(verification)

set(MUPPM_BIN $<TARGET_FILE:muppm>)
set(PY /usr/bin/python3)

add_test(NAME cli.check_broken_cases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_broken_cases.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/cli/broken)
add_test(NAME cli.input_keys_documented
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_keys_documented.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli.layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_layering.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}/src)
add_test(NAME cli.check_good_cases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_good_cases.sh ${MUPPM_BIN} ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli.check_ranks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_ranks.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/cli
                                        ${PROJECT_SOURCE_DIR}/bench/cases)
add_test(NAME cli.unstable_run_stops
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/unstable_run_stops.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_BINARY_DIR}/cli-unstable)
add_test(NAME packaging.install_and_use
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_use.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install-and-use ${PROJECT_VERSION})
set_tests_properties(packaging.install_and_use PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME packaging.citation
         COMMAND ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_citation.py ${PROJECT_SOURCE_DIR}/CITATION.cff ${PROJECT_VERSION})
add_test(NAME cli.petsc_plugin_on_demand
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/petsc_plugin.sh ${MUPPM_BIN} ${PROJECT_BINARY_DIR}/lib/muppm
                 ${PROJECT_SOURCE_DIR}/bench/cases/implicit-column.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli-petsc-plugin)
set_tests_properties(cli.petsc_plugin_on_demand PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME cli.run_log_fluid_steps
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_log_fluid_steps.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_BINARY_DIR}/cli-run-log)
add_test(NAME cli.interrupt_stops
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_stops.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/cli ${CMAKE_CURRENT_BINARY_DIR}/cli-interrupt)
# V13: checkpoint and restart (docs/restart.md). Interrupted halfway by SIGINT and restarted, a dry
# dynamic crack (Example 2a's smoke, to 0.65 ms), a coupled one (Example 3's, to 0.5 ms) and a
# fluid-driven one (V12's hydraulic case: quasi-static, implicit fracture step) write the files of
# the uninterrupted run.
add_test(NAME verification.V13_restart_dry_fracture
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.sh ${MUPPM_BIN} ${PROJECT_SOURCE_DIR}/cases/ex2a-smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/v13-dry 120 "s/^  end: 1.0e-3/  end: 6.5e-4/")
add_test(NAME verification.V13_restart_coupled
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.sh ${MUPPM_BIN} ${PROJECT_SOURCE_DIR}/cases/ex3-smoke.yaml ${CMAKE_CURRENT_BINARY_DIR}/v13-coupled 200 "s/^  end: 1.5e-3/  end: 5.0e-4/")
add_test(NAME verification.V13_restart_hydraulic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/verification/determinism_hydraulic.yaml ${CMAKE_CURRENT_BINARY_DIR}/v13-hydraulic 500)
# The implicit bulk step with BiCGSTAB (the 3-D default): its incomplete LU is made from every
# step's matrix and its iterations start from the state's pressures, so a restart is exact.
add_test(NAME verification.V13_restart_iterative_bulk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.sh ${MUPPM_BIN} ${PROJECT_SOURCE_DIR}/bench/cases/implicit-column-3d.yaml ${CMAKE_CURRENT_BINARY_DIR}/v13-iterative-bulk 5
                 "s/points: \\[10, 10, 60\\]/points: [5, 5, 24]/; s/max: \\[0.1, 0.1, 0.6\\]/max: [0.05, 0.05, 0.24]/; s/end: 0.5/end: 1.0/; s/series_every: 1/series_every: 1, every: 2/")
add_test(NAME verification.V13_restart_periodic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart_periodic.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/verification/determinism_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/v13-periodic)
add_test(NAME cli.bad_checkpoint_refused
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_checkpoint.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/verification/determinism_2d.yaml ${CMAKE_CURRENT_BINARY_DIR}/bad-checkpoint)
add_test(NAME verification.V12_thread_determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/thread_determinism.sh ${MUPPM_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/v12)
add_test(NAME io.vtk_reader_reads_output
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/io/vtk_reader.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/io ${CMAKE_CURRENT_BINARY_DIR}/vtk-read)
add_test(NAME regression.demo_wave_2d
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/demo_wave_2d.sh ${MUPPM_BIN} ${PY} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/demo-smoke)
add_test(NAME regression.ex2a_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/crack_smoke.sh ${MUPPM_BIN} ${PY} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ex2a-smoke ex2a-smoke tip_x)
add_test(NAME regression.ex2b_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/crack_smoke.sh ${MUPPM_BIN} ${PY} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ex2b-smoke ex2b-smoke tip_speed)
add_test(NAME verification.V8_terzaghi
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/terzaghi.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/v8)
add_test(NAME verification.kgd_toughness
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/kgd_toughness.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/kgd-toughness kgd_toughness.yaml 0.20 0.25 0.50)
add_test(NAME verification.penny_symmetry
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/penny_symmetry.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/penny-symmetry)
add_test(NAME verification.confined_crack_stays_on_its_line
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/confined_crack.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/confined-crack)
add_test(NAME verification.griffith_breakdown
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/griffith_breakdown.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/griffith-breakdown 0.45 1.0e+6 17.0)
add_test(NAME verification.griffith_sneddon
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/griffith_sneddon.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/griffith-sneddon)
add_test(NAME verification.injection_budget
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/injection_budget.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/injection-budget)
add_test(NAME verification.quasi_static
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/quasi_static.sh ${MUPPM_BIN} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/quasi-static)
add_test(NAME regression.ex3_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/crack_smoke.sh ${MUPPM_BIN} ${PY} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ex3-smoke ex3-smoke crack_suction)
add_test(NAME regression.ex4_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/crack_smoke.sh ${MUPPM_BIN} ${PY} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ex4-smoke ex4-smoke tip_speed)
add_test(NAME regression.ex1_low_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/crack_smoke.sh ${MUPPM_BIN} ${PY} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ex1-low-smoke ex1-low-smoke leak_off)
add_test(NAME regression.ex1_high_smoke
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/crack_smoke.sh ${MUPPM_BIN} ${PY} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ex1-high-smoke ex1-high-smoke sneddon_length)

# V8 loaded through an impermeable plate on top and drained through a reflected roller base: within
# 2 % of the series at T_v = 0.05, 0.2, 0.5 (60 rows; the faces act where they are, formulation.md §7).
add_test(NAME verification.V8_impermeable_load
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/terzaghi_matrix.sh ${MUPPM_BIN} ${PY}
                 ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/v8-impermeable-load
                 3 60 solid_first explicit symmetry base "0.05 0.2 0.5" 0.02)
set_tests_properties(verification.V8_impermeable_load PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)

# V8's neighbours (docs/validation.md, "V8 matrix"): widths 3, 6, 12 x both orders x both bulk
# solvers x symmetry or free sides x drained top or both, short runs (20 rows, checked at T_v =
# 0.2, one thread each); scripts/validate-v8-matrix.sh runs them on 60 rows at T_v = 0.05, 0.2, 0.5.
foreach(width 3 6 12)
  foreach(order solid_first fluid_first)
    foreach(bulk explicit implicit)
      foreach(sides symmetry free)
        foreach(drainage single double)
          set(name verification.V8_matrix.${width}.${order}.${bulk}.${sides}.${drainage})
          add_test(NAME ${name}
                   COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/terzaghi_matrix.sh ${MUPPM_BIN} ${PY}
                           ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/v8-matrix/${width}-${order}-${bulk}-${sides}-${drainage}
                           ${width} 20 ${order} ${bulk} ${sides} ${drainage} 0.2)
          set_tests_properties(${name} PROPERTIES LABELS v8_matrix ENVIRONMENT OMP_NUM_THREADS=1)
        endforeach()
      endforeach()
    endforeach()
  endforeach()
endforeach()

# The PETSc bulk solver (where the build has it) on V8's neighbours: every width, and the other
# order, free sides and double drainage at width 6.
if(MUPPM_HAVE_PETSC)
  foreach(variant "3 solid_first symmetry single" "6 solid_first symmetry single" "12 solid_first symmetry single"
                  "6 fluid_first free double")
    string(REPLACE " " ";" v "${variant}")
    list(GET v 0 width)
    list(GET v 1 order)
    list(GET v 2 sides)
    list(GET v 3 drainage)
    set(name verification.V8_matrix.${width}.${order}.petsc.${sides}.${drainage})
    add_test(NAME ${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/terzaghi_matrix.sh ${MUPPM_BIN} ${PY}
                     ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/v8-matrix/${width}-${order}-petsc-${sides}-${drainage}
                     ${width} 20 ${order} petsc ${sides} ${drainage} 0.2)
    set_tests_properties(${name} PROPERTIES LABELS v8_matrix ENVIRONMENT OMP_NUM_THREADS=1)
  endforeach()
endif()

# Issue 15, distributed runs (where the build has MPI): a dry 3-D crack, dry elastic cases (the
# split force sums, with and without mirrors), a coupled 2-D case with a pre-crack and a
# fluid-driven crack write the one-process run's files byte for byte with mpirun -n 2 and -n 4; a run interrupted with R processes restarts with R' and writes the whole run's files.
if(MUPPM_HAVE_MPI)
  # vtu_join: a snapshot (.vtu, or .pvtu and its pieces) as one .vtu in point_id order.
  add_executable(vtu_join ${CMAKE_CURRENT_SOURCE_DIR}/support/vtu_join.cpp)
  target_link_libraries(vtu_join PRIVATE muppm_lib)
  set(muppm_mpi_identity ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_identity.sh ${MUPPM_BIN} ${MPIEXEC_EXECUTABLE}
                         $<TARGET_FILE:vtu_join> ${PY} ${CMAKE_CURRENT_BINARY_DIR}/mpi-identity)
  add_test(NAME mpi.rank_identity_dry_fracture_3d COMMAND bash ${muppm_mpi_identity} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/fracture_3d.yaml
                                                              ${CMAKE_CURRENT_SOURCE_DIR}/mpi/fracture_3d_free.yaml)
  add_test(NAME mpi.rank_identity_dry_elastic
           COMMAND bash ${muppm_mpi_identity} ${CMAKE_CURRENT_SOURCE_DIR}/mpi/elastic_symmetric_3d.yaml
                   ${CMAKE_CURRENT_SOURCE_DIR}/verification/determinism_2d.yaml ${CMAKE_CURRENT_SOURCE_DIR}/verification/determinism_3d.yaml
                   ${CMAKE_CURRENT_SOURCE_DIR}/verification/quasi_static.yaml)
  add_test(NAME mpi.rank_identity_coupled
           COMMAND bash ${muppm_mpi_identity} ${CMAKE_CURRENT_SOURCE_DIR}/verification/determinism_fluid.yaml)
  add_test(NAME mpi.rank_identity_hydraulic
           COMMAND bash ${muppm_mpi_identity} ${CMAKE_CURRENT_SOURCE_DIR}/verification/determinism_hydraulic.yaml)
  add_test(NAME mpi.restart_at_another_process_count
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/restart_ranks.sh ${MUPPM_BIN} ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:vtu_join>
                   ${CMAKE_CURRENT_SOURCE_DIR}/verification/determinism_fluid.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi-restart 100)
  # A dry run interrupted between series rows: its processes held only their ghosts' deformation.
  add_test(NAME mpi.restart_dry_at_another_process_count
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/restart_ranks.sh ${MUPPM_BIN} ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:vtu_join>
                   ${CMAKE_CURRENT_SOURCE_DIR}/mpi/fracture_3d_free.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi-restart-dry 50)
  # Without fracture (no bond work kept) and with a symmetry face's mirrors: the checkpoint's
  # bonds are gathered from processes that hold their own points' and ghosts' families only.
  add_test(NAME mpi.restart_dry_elastic_at_another_process_count
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/restart_ranks.sh ${MUPPM_BIN} ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:vtu_join>
                   ${CMAKE_CURRENT_SOURCE_DIR}/mpi/elastic_symmetric_3d.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi-restart-elastic 57)
  if(MUPPM_HAVE_PETSC)
    add_test(NAME mpi.petsc_bulk_processes
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/petsc_bulk.sh ${MUPPM_BIN} ${MPIEXEC_EXECUTABLE} ${PY}
                     ${CMAKE_CURRENT_SOURCE_DIR}/verification ${CMAKE_CURRENT_BINARY_DIR}/mpi-petsc)
    set_tests_properties(mpi.petsc_bulk_processes PROPERTIES LABELS mpi PROCESSORS 2 ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
  add_test(NAME mpi.too_many_processes_refused
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/too_many_processes.sh ${MUPPM_BIN} ${MPIEXEC_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/mpi/two_points.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi-too-many)
  set_tests_properties(mpi.rank_identity_dry_fracture_3d mpi.rank_identity_dry_elastic mpi.rank_identity_coupled mpi.rank_identity_hydraulic
                       mpi.restart_at_another_process_count mpi.restart_dry_at_another_process_count
                       mpi.restart_dry_elastic_at_another_process_count mpi.too_many_processes_refused
                       PROPERTIES LABELS mpi PROCESSORS 2 ENVIRONMENT OMP_NUM_THREADS=1)
  # V4, V7, V8 and V11 with 2 processes, against their own tolerances (make validate: ctest -L
  # mpi_validate; make test leaves them out, they take 4 minutes). muppm-2-processes is muppm
  # under mpirun -n 2, for the scripts that take a muppm to run.
  set(muppm_2_processes ${CMAKE_CURRENT_BINARY_DIR}/muppm-2-processes)
  file(GENERATE OUTPUT ${muppm_2_processes}
       CONTENT "#!/bin/sh\n# muppm on 2 processes (tests/CMakeLists.txt)\nexport OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader\nexec ${MPIEXEC_EXECUTABLE} -n 2 --bind-to none $<TARGET_FILE:muppm> \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE)
  set(muppm_verification_2_processes ${MPIEXEC_EXECUTABLE} -n 2 --bind-to none $<TARGET_FILE:muppm_verification>)
  add_test(NAME mpi_validate.V4_waves_2_processes COMMAND ${muppm_verification_2_processes} --gtest_filter=V4ElasticWaves.*)
  add_test(NAME mpi_validate.V7_fracture_energy_2_processes
           COMMAND ${muppm_verification_2_processes} --gtest_filter=V7FractureEnergy.*)
  add_test(NAME mpi_validate.V8_terzaghi_2_processes
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/terzaghi.sh ${muppm_2_processes} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification
                   ${CMAKE_CURRENT_BINARY_DIR}/v8-2-processes)
  add_test(NAME mpi_validate.V11_kgd_toughness_2_processes
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verification/kgd_toughness.sh ${muppm_2_processes} ${PY} ${CMAKE_CURRENT_SOURCE_DIR}/verification
                   ${CMAKE_CURRENT_BINARY_DIR}/kgd-toughness-2-processes kgd_toughness.yaml 0.20 0.25 0.50)
  set_tests_properties(mpi_validate.V4_waves_2_processes mpi_validate.V7_fracture_energy_2_processes
                       mpi_validate.V8_terzaghi_2_processes mpi_validate.V11_kgd_toughness_2_processes
                       PROPERTIES LABELS mpi_validate PROCESSORS 2 ENVIRONMENT
                       "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl=self,vader")
endif()

# The case-level tests run one muppm thread each, two tests at a time under `ctest -j 2`: on this
# machine's 2-D cases a second thread gives 1.3-1.5 x (a barrier per pass on ~10^5 bonds), two
# single-threaded tests side by side give 2 x. The tests that compare thread counts (V12, the
# restarts with another thread count) run with 2 threads and declare both processors, so that
# `ctest -j N` never puts more threads on the cores than there are.
set(muppm_single_thread_tests
    io.vtk_reader_reads_output regression.demo_wave_2d regression.ex2a_smoke regression.ex2b_smoke verification.V8_terzaghi
    verification.kgd_toughness verification.penny_symmetry verification.confined_crack_stays_on_its_line verification.griffith_breakdown verification.griffith_sneddon verification.injection_budget
    verification.quasi_static regression.ex3_smoke regression.ex4_smoke regression.ex1_low_smoke regression.ex1_high_smoke)
set_tests_properties(${muppm_single_thread_tests} PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1)
set(muppm_threaded_tests
    verification.V12_thread_determinism verification.V13_restart_dry_fracture verification.V13_restart_coupled
    verification.V13_restart_hydraulic verification.V13_restart_periodic verification.V13_restart_iterative_bulk)
set_tests_properties(${muppm_threaded_tests} PROPERTIES PROCESSORS 2 ENVIRONMENT OMP_NUM_THREADS=2)

# Start the long tests first (seconds on this machine, one thread): without ctest's cost data (a
# fresh clone) tests start in the order above, and a minute-long test started last holds one core
# alone at the end of `ctest -j 2`.
foreach(entry verification.confined_crack_stays_on_its_line:70 verification.griffith_breakdown:60 verification.kgd_toughness:60
              regression.ex1_low_smoke:47
              regression.ex1_high_smoke:39 verification.V8_terzaghi:34 verification.V8_impermeable_load:34
              regression.ex4_smoke:21 verification.griffith_sneddon:10 regression.ex3_smoke:10
              verification.penny_symmetry:10)
  string(REPLACE ":" ";" pair ${entry})
  list(GET pair 0 name)
  list(GET pair 1 seconds)
  set_tests_properties(${name} PROPERTIES COST ${seconds})
endforeach()
