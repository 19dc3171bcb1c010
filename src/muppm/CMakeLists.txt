file(GLOB_RECURSE MUPPM_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/discretization/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fields/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/solvers/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/loads/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/parallel/*.cpp)

# The sources compile once: a static library for the executable, the tests and the benchmarks,
# and a shared one (libmuppm) that `cmake --install` puts in the prefix for other programs, whose
# models and time functions register themselves when it loads.
function(muppm_usage target scope)
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>)
  target_link_libraries(${target} ${scope} Eigen3::Eigen yaml-cpp fmt::fmt)
  if(MUPPM_OPENMP)
    target_link_libraries(${target} ${scope} OpenMP::OpenMP_CXX)
  else()
    target_compile_options(${target} ${scope} -Wno-unknown-pragmas)  # the loops' pragmas, unused
  endif()
  target_compile_definitions(${target} ${scope} MUPPM_VERSION="${PROJECT_VERSION}")
  if(MUPPM_HAVE_MPI)
    target_link_libraries(${target} ${scope} MPI::MPI_CXX)
    target_compile_definitions(${target} ${scope} MUPPM_HAVE_MPI)
  endif()
  if(MUPPM_HAVE_PETSC)  # PETSc itself is in the plugin (below), loaded by the run that needs it
    target_compile_definitions(${target} ${scope} MUPPM_HAVE_PETSC)
  endif()
  target_link_libraries(${target} ${scope} ${CMAKE_DL_LIBS})
endfunction()

add_library(muppm_objects OBJECT ${MUPPM_LIB_SOURCES})
set_target_properties(muppm_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
muppm_usage(muppm_objects PUBLIC)
# Where parallel/distributed_solve.cpp looks for the PETSc plugin in an installed tree, relative
# to the executable's folder (the build tree has it in lib/muppm, beside bin/, tests/ and bench/).
include(GNUInstallDirs)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/parallel/distributed_solve.cpp PROPERTIES COMPILE_DEFINITIONS
                            "MUPPM_INSTALL_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}\"")

# The implicit bulk solve through PETSc (fluid.bulk_solver: petsc) is a module that links PETSc
# and, through it, about a hundred shared libraries (22 MB resident): only a run that uses it loads it.
if(MUPPM_HAVE_PETSC)
  add_library(muppm_petsc MODULE plugins/petsc_solve.cpp)
  target_include_directories(muppm_petsc PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(muppm_petsc PRIVATE PkgConfig::PETSC MPI::MPI_CXX)
  set_target_properties(muppm_petsc PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/muppm)
  add_dependencies(muppm_objects muppm_petsc)  # every program that may solve with it has it built
endif()

add_library(muppm_lib STATIC $<TARGET_OBJECTS:muppm_objects>)
muppm_usage(muppm_lib PUBLIC)

add_library(muppm_shared SHARED $<TARGET_OBJECTS:muppm_objects>)
muppm_usage(muppm_shared PUBLIC)
set_target_properties(muppm_shared PROPERTIES OUTPUT_NAME muppm EXPORT_NAME muppm VERSION ${PROJECT_VERSION}
                                              SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# The git commit the build is made from, for `muppm --version` (regenerated at every build).
add_custom_target(muppm_git_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/muppm_git_version.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/muppm_git_version.hpp)

add_executable(muppm app/main.cpp)
add_dependencies(muppm muppm_git_version)
target_include_directories(muppm PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(muppm PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,muppm_lib>")
set_target_properties(muppm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
