find_package(benchmark REQUIRED)
add_executable(muppm_micro kernels.cpp)
target_link_libraries(muppm_micro PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,muppm_lib>" benchmark::benchmark)
set_target_properties(muppm_micro PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
