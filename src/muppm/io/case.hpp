// A case as the solver sees it: every key of docs/case-format.md resolved, defaults filled.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "muppm/discretization/geometry.hpp"
#include "muppm/discretization/point_cloud.hpp"
#include "muppm/loads/load_spec.hpp"
#include "muppm/loads/time_function.hpp"
#include "muppm/physics/material.hpp"
#include "muppm/physics/pore_water.hpp"
#include "muppm/solvers/fluid_numerics.hpp"

namespace muppm {

struct FractureSpec {
  bool enabled = false;
  double energy_release_rate = 0.0;  // G_cr (J/m^2)
  double critical_damage = 0.35;     // D_cr
  bool grid_calibrated = false;      // W_cr from the grid's crossing pairs, else the continuum (45)
  bool normal_opening = false;       // crack width (49) from the opening normal to the crack, else (48)
  // With pore water: the bond work counted from the crack pressure's own state (46c), else from zero
  // (44). Default: on with the quasi-static solid, off in dynamic runs.
  bool crack_pressure_reference = false;
  // The compression normal to the crack plane that the body carries before a crack pressure acts
  // (Pa, >= 0): the reference state (46a) is the crack pressure's in excess of it.
  double confining_stress = 0.0;
  bool contact = false;  // closed crack faces push each other apart (50), else pass through (the paper)
  std::vector<Precrack> precracks;
};

// A named point whose pressures go to series.csv (the nearest body point).
struct Probe {
  std::string name;
  Triple position{0, 0, 0};
};

struct TimeSpec {
  double end = 0.0;
  std::optional<double> step;  // nullopt: automatic, safety x stable limit
  double safety = 0.8;
  bool override_stable_limit = false;  // expert: accept a step above the computed limit
  bool stop_at_breakage = false;       // end the run after the step that first breaks a bond (a breakdown check)
  // Quasi-static solid (formulation.md §8, docs/hydraulic-fracture.md): mass scaling so that the
  // given step is stable, with viscous damping; 0 / negative: automatic.
  bool quasi_static = false;
  double mass_scaling = 0.0;  // factor on masses and micro-inertias (0: the smallest stable one)
  double damping = -1.0;      // mass-proportional damping (1/s; < 0: adaptive, Kilic-Madenci)
};

// Read (and validated) for tools/plot_fields.py, which takes it from the resolved case.yaml.
struct PlotSpec {
  std::string field = "displacement";
  std::string component = "magnitude";
  double magnification = 1.0;
};

// When a run writes its checkpoint (docs/restart.md), besides on SIGINT / SIGTERM.
struct CheckpointSpec {
  long every = 0;        // every N steps (0: not by count)
  double minutes = 0.0;  // every M minutes of wall time (0: not by time)
};

struct OutputSpec {
  long every = 0;             // snapshot every N steps (0: only at `times`, first and last)
  std::vector<double> times;  // snapshot at the first step reaching each time
  std::vector<std::string> fields;
  long series_every = 10;  // series.csv row every N steps
  std::vector<Probe> probes;
  PlotSpec plot;
  CheckpointSpec checkpoint;
};

struct Case {
  std::string file;
  std::string name;
  int dim = 2;
  double spacing = 0.0;
  std::array<long, 3> points{1, 1, 1};
  Box box;
  double thickness = 1.0;
  double horizon = 0.0;
  MaterialSpec material;
  Triple gravity{0, 0, 0};
  std::vector<Region> regions;
  std::vector<BoundarySpec> boundaries;
  std::vector<RegionLoadSpec> region_loads;
  std::vector<InitialSpec> initial;
  FractureSpec fracture;
  FluidSpec fluid;
  FluidNumerics fluid_numerics;            // fluid.order, fracture_flow, bulk_flow, safety
  std::optional<InjectionSpec> injection;  // in the fluid section
  // fluid.crack_pressure: every fracture space's pressure prescribed as a function of time (Pa), no
  // fracture flow (static checks of a pressurised crack); null: the fracture flow (13).
  TimeFunctionPtr crack_pressure;
  TimeSpec time;
  OutputSpec output;
  YAML::Node resolved;  // the case tree with every default written in

  const Region* find_region(const std::string& region_name) const { return muppm::find_region(regions, region_name); }
  const Region* region_or_all(const std::string& region_name) const { return muppm::region_or_all(regions, region_name); }
  long layer_rows() const;  // rows of boundary-layer points: ceil(horizon / spacing)
  // What the point cloud is generated from (discretization/point_cloud.hpp).
  GridSpec grid() const;
};

// Reads and validates a case. Throws CaseError listing every problem found.
Case read_case_file(const std::string& path);
Case read_case_text(const std::string& text, const std::string& name = "<text>");

}  // namespace muppm
