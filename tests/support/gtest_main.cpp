// The tests' main: Google Test's, inside muppm's processes (parallel/processes.hpp), so that a test
// binary started by mpirun runs each test distributed (the verification cases with 2 processes,
// docs/validation.md) and by itself as one process.
#include <gtest/gtest.h>

#include "muppm/parallel/processes.hpp"

int main(int argc, char** argv) {
  muppm::processes::start(argc, argv);
  testing::InitGoogleTest(&argc, argv);
  const int status = RUN_ALL_TESTS();
  // A test that failed on any process fails the run on all.
  const int worst = muppm::processes::largest(status);
  muppm::processes::finish();
  return worst;
}
