# A program outside the project built against the installed package (tests/install/install_and_use.sh).
cmake_minimum_required(VERSION 3.24)
project(muppm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(muppm 0.2 REQUIRED)
add_executable(run_installed run_installed.cpp)
target_link_libraries(run_installed PRIVATE muppm::muppm)
