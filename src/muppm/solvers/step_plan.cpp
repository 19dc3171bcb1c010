#include "muppm/solvers/step_plan.hpp"

#include <algorithm>

namespace muppm {

bool StageList::has(Stage s) const { return std::find(stages.begin(), stages.end(), s) != stages.end(); }

// formulation.md §8. solid_first: the skeleton steps, then the water over the same step with its
// volume change. fluid_first: the water steps with the last step's volume change, the skeleton
// follows and the bulk pressure answers the skeleton's step undrained, so that the pore forces
// the step ends with are those of its own strain. A relaxation pseudo-step is the Verlet step at
// the held clock, with the fracture water following the openings where it is coupled to them.
StepPlan plan_step(const StepOptions& o) {
  using S = Stage;
  StepPlan plan;
  auto& step = plan.step.stages;
  const auto add = [](std::vector<Stage>& list, bool when, Stage s) {
    if (when) list.push_back(s);
  };
  add(step, o.fluid && o.fluid_first, S::flow);
  add(step, o.fluid && o.fluid_first, S::accelerations);
  step.insert(step.end(), {S::keep_previous_step, S::first_kick, S::drift, S::skeleton_forces});
  add(step, o.fluid && !o.fluid_first, S::flow);
  add(step, o.fluid && o.fluid_first, S::undrained_response);
  step.insert(step.end(), {S::accelerations, S::second_kick, S::account_work});
  add(step, o.adaptive_damping, S::adaptive_damping);
  add(step, o.fracture, S::breakage);
  const bool relaxes = o.fracture && o.quasi_static;
  add(step, relaxes, S::relaxation);
  add(step, o.history, S::commit_history);

  plan.relaxation.clock = StageList::Clock::held;
  if (!relaxes) return plan;
  auto& pseudo = plan.relaxation.stages;
  pseudo = {S::keep_previous_step, S::first_kick, S::drift, S::skeleton_forces};
  add(pseudo, o.fluid && o.follows_openings, S::follow_openings);
  pseudo.insert(pseudo.end(), {S::accelerations, S::second_kick, S::account_work});
  add(pseudo, o.adaptive_damping, S::adaptive_damping);
  pseudo.push_back(S::breakage);
  return plan;
}

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::flow:
      return "flow";
    case Stage::accelerations:
      return "accelerations";
    case Stage::keep_previous_step:
      return "keep_previous_step";
    case Stage::first_kick:
      return "first_kick";
    case Stage::drift:
      return "drift";
    case Stage::skeleton_forces:
      return "skeleton_forces";
    case Stage::undrained_response:
      return "undrained_response";
    case Stage::follow_openings:
      return "follow_openings";
    case Stage::second_kick:
      return "second_kick";
    case Stage::account_work:
      return "account_work";
    case Stage::adaptive_damping:
      return "adaptive_damping";
    case Stage::breakage:
      return "breakage";
    case Stage::relaxation:
      return "relaxation";
    case Stage::commit_history:
      return "commit_history";
  }
  return "?";
}

std::string stage_order(const StageList& list) {
  std::string text;
  for (Stage s : list.stages) text += (text.empty() ? "" : ", ") + std::string(stage_name(s));
  return text;
}

}  // namespace muppm
