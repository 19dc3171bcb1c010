file(GLOB_RECURSE MUPPM_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/discretization/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fields/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/solvers/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/loads/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)

add_library(muppm_lib STATIC ${MUPPM_LIB_SOURCES})
target_include_directories(muppm_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(muppm_lib PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt OpenMP::OpenMP_CXX)
target_compile_definitions(muppm_lib PUBLIC MUPPM_VERSION="${PROJECT_VERSION}")
# Registration objects (models, time functions) live in the static library; keep them linked.
set_target_properties(muppm_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(muppm app/main.cpp)
target_link_libraries(muppm PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,muppm_lib>")
set_target_properties(muppm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
