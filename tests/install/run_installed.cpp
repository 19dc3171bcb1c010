// Ten lines against the installed library: read a case, run it, report its steps.
#include <cstdio>
#include <muppm/io/case.hpp>
#include <muppm/solvers/run_case.hpp>

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const muppm::Case c = muppm::read_case_file(argv[1]);
  const muppm::RunSummary s = muppm::run_case(c, muppm::RunOptions{argv[2], 1, false});
  std::printf("run_installed: %ld steps of %s\n", s.steps, argv[1]);
  return s.steps > 0 ? 0 : 1;
}
