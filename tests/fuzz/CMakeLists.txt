# libFuzzer target for the case reader (MUPPM_FUZZ=ON with clang++): scripts/fuzz-case-reader.sh
# builds it and runs it for a fixed budget over a corpus made of cases/ and tests/cli/broken/.
add_executable(muppm_fuzz_case_reader case_reader_fuzz.cpp)
target_link_libraries(muppm_fuzz_case_reader PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,muppm_lib>")
target_link_options(muppm_fuzz_case_reader PRIVATE -fsanitize=fuzzer)
set_target_properties(muppm_fuzz_case_reader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
