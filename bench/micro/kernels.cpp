// Google Benchmark micro-benchmarks of the per-step kernels on the 3-D block of
// bench/compare-lammps.sh (41^3 points, horizon 3.015 spacings); counter `bonds/s` = directed
// bonds processed per second. Scaling: the same kernels on 21^3, 31^3 and 41^3 blocks (the cost
// per bond should stay flat as N grows). Run: build/bench/muppm_micro [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <map>
#include <memory>

#include "muppm/io/case.hpp"
#include "muppm/kernels/fracture_kernels.hpp"
#include "muppm/kernels/solid_kernels.hpp"
#include "muppm/solvers/pore_fluid.hpp"
#include "muppm/solvers/simulation.hpp"

using namespace muppm;

namespace {

// The block of bench/cases/lammps-block-*.yaml with n points a side; pore water and fracture on
// for the fluid and fracture kernels.
std::string block_yaml(int n, bool coupled) {
  std::string text = fmt::format(R"(dimension: 3
domain: {{box: {{min: [0, 0, 0], max: [{0}, {0}, {0}]}}, spacing: 0.005}}
horizon: {{factor: 3.015}}
material: {{youngs_modulus: 5.0e9, poissons_ratio: 0.2, cosserat_shear_modulus: 1.0e9, solid_density: 2000, porosity: 0.2}}
time: {{end: 1.0e-5, step: 1.0e-7}}
output: {{every: 100000}}
)",
                                 0.005 * n);
  if (coupled)
    text +=
        "fluid: {water: {viscosity: 0.1}, hydraulic_conductivity: 1.0e-8, retention: {air_entry_pressure: 5.0e5, n: 1.8}}\n"
        "fracture: {energy_release_rate: 2600.0}\n"
        "initial: [{velocity: [0.1, 0.05, 0.02], angular_velocity: [1.0, 0.5, 0.2], pressure: -5.0e4}]\n";
  else
    text += "initial: [{velocity: [0.1, 0.05, 0.02], angular_velocity: [1.0, 0.5, 0.2]}]\n";
  return text;
}

// One simulation per size, a few steps in so that the fields are not trivial.
Simulation<3>& block(int n, bool coupled) {
  static std::map<std::pair<int, bool>, std::unique_ptr<Simulation<3>>> made;
  auto& sim = made[{n, coupled}];
  if (!sim) {
    sim = std::make_unique<Simulation<3>>(read_case_text(block_yaml(n, coupled), "bench-block.yaml"));
    for (int k = 0; k < 3; ++k) sim->step(false);
  }
  return *sim;
}

void count_bonds(benchmark::State& state, const Simulation<3>& sim) {
  const double bonds = static_cast<double>(sim.family().bonds());
  state.counters["bonds/s"] = benchmark::Counter(bonds, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["points"] = static_cast<double>(sim.cloud().size());
}

void Kinematics(benchmark::State& state) {  // epsilon, kappa, Z (17)-(18)
  auto& sim = block(static_cast<int>(state.range(0)), false);
  const auto mesh = sim.mesh();
  for (auto _ : state) compute_deformation(mesh, sim.stabilization(), sim.state());
  count_bonds(state, sim);
}

void SolidForces(benchmark::State& state) {  // stresses, then the force and moment states (8), (11)
  auto& sim = block(static_cast<int>(state.range(0)), false);
  const auto mesh = sim.mesh();
  for (auto _ : state) {
    compute_stresses(sim.model(), sim.state());
    compute_internal_forces(mesh, sim.stabilization(), sim.state(), false);
  }
  count_bonds(state, sim);
}

void Flow(benchmark::State& state) {  // one coupling step of the pore water: gradient, flow (12), pore forces
  auto& sim = block(static_cast<int>(state.range(0)), true);
  const auto mesh = sim.mesh();
  PoreFluid<3> fluid(pore_water_setup(sim.spec()), mesh);
  double t = 0.0;
  for (auto _ : state) {
    fluid.advance(t, sim.dt(), mesh, sim.state());
    fluid.pore_forces(mesh, sim.state());
    t += sim.dt();
  }
  count_bonds(state, sim);
}

void FractureUpdate(benchmark::State& state) {  // bond work test (45) and breakage, nothing breaks
  auto& sim = block(static_cast<int>(state.range(0)), true);
  BondState bonds = sim.bonds();
  for (auto _ : state) {
    Breakage result;
    break_bonds(sim.cloud(), sim.family(), bonds, sim.state(), sim.fracture_params(), result);
    benchmark::DoNotOptimize(result);
  }
  count_bonds(state, sim);
}

void WholeStep(benchmark::State& state) {  // the whole explicit step, dry or coupled
  auto& sim = block(static_cast<int>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) sim.step(false);
  count_bonds(state, sim);
}

}  // namespace

BENCHMARK(Kinematics)->Arg(21)->Arg(31)->Arg(41)->Unit(benchmark::kMillisecond);
BENCHMARK(SolidForces)->Arg(21)->Arg(31)->Arg(41)->Unit(benchmark::kMillisecond);
BENCHMARK(Flow)->Arg(21)->Arg(31)->Arg(41)->Unit(benchmark::kMillisecond);
BENCHMARK(FractureUpdate)->Arg(21)->Arg(31)->Arg(41)->Unit(benchmark::kMillisecond);
BENCHMARK(WholeStep)->Args({21, 0})->Args({31, 0})->Args({41, 0})->Args({41, 1})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
