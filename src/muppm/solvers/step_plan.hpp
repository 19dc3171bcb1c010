// The coupled step as an ordered list of stages (formulation.md §8): the one place that says what
// a time step does, in which order, for every kind of run. The simulation runs the lists; no stage
// asks which order the case chose.
#pragma once

#include <string>
#include <vector>

namespace muppm {

enum class Stage : unsigned char {
  flow,           // the water (bulk and fracture) over the step, sub-cycled at its own stable step; its pore forces and masses
  accelerations,  // external forces at the clock's time; a = F/m
  keep_previous_step,  // the start of the step, for the work account
  first_kick,          // half-step velocities; prescribed and mirrored components set
  drift,               // positions at the step's end (the clock moves, unless the list holds it)
  skeleton_forces,     // deformation, stresses, bond forces and bond work at the new positions
  undrained_response,  // the bulk pressure's response to the step's own volume change (the flow ran first)
  follow_openings,     // the fracture water over the new openings, no time passing
  second_kick,         // velocities at the step's end
  account_work,        // the external, load and pore work of the step
  adaptive_damping,    // dynamic relaxation's damping for the next step
  breakage,            // bonds over W_cr break; families, damage and fracture spaces follow
  relaxation,          // pseudo-steps (the plan's relaxation list) until one breaks nothing
  commit_history,      // the solid model's history variables take the step's values
};

// A list of stages with the clock it runs under: a time step moves the clock by dt, a relaxation
// pseudo-step holds it (prescribed motions and moving mirror planes hold still).
struct StageList {
  enum class Clock : unsigned char { advances, held };
  Clock clock = Clock::advances;
  std::vector<Stage> stages;
  bool has(Stage s) const;
};

// What decides a run's order: its fields and the case's choices.
struct StepOptions {
  bool fluid = false;             // the body holds pore water
  bool fluid_first = false;       // fluid.fluid_first: the flow before the skeleton's step
  bool fracture = false;          // bonds may break
  bool quasi_static = false;      // time.quasi_static: relaxation after breakage
  bool adaptive_damping = false;  // time.quasi_static.damping: adaptive
  bool follows_openings = false;  // the fracture water follows new openings at a held clock
  bool history = false;           // the solid model keeps history variables
};

struct StepPlan {
  StageList step;        // one time step
  StageList relaxation;  // one relaxation pseudo-step (empty without quasi-static breakage)
};

StepPlan plan_step(const StepOptions& options);

const char* stage_name(Stage s);
// "flow, accelerations, keep_previous_step, ..." for run.log.
std::string stage_order(const StageList& list);

}  // namespace muppm
