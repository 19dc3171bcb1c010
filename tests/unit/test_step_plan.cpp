#include <gtest/gtest.h>

#include <algorithm>

#include "muppm/solvers/step_plan.hpp"

using namespace muppm;

namespace {

long position(const StageList& list, Stage s) {
  const auto it = std::find(list.stages.begin(), list.stages.end(), s);
  return it == list.stages.end() ? -1 : static_cast<long>(it - list.stages.begin());
}

// The Verlet step's own stages, in their order, in every list that moves the skeleton.
void expect_verlet_order(const StageList& list) {
  const long keep = position(list, Stage::keep_previous_step), kick = position(list, Stage::first_kick),
             drift = position(list, Stage::drift), forces = position(list, Stage::skeleton_forces),
             second = position(list, Stage::second_kick), work = position(list, Stage::account_work);
  ASSERT_GE(keep, 0);
  EXPECT_EQ(kick, keep + 1);
  EXPECT_EQ(drift, kick + 1);
  EXPECT_EQ(forces, drift + 1);
  EXPECT_GT(second, forces);
  EXPECT_EQ(work, second + 1);
  // The accelerations the second kick takes are those of the step's end.
  EXPECT_EQ(list.stages[second - 1], Stage::accelerations);
}

}  // namespace

TEST(StepPlan, DryDynamicStepIsVerletAlone) {
  const StepPlan plan = plan_step({});
  EXPECT_EQ(stage_order(plan.step),
            "keep_previous_step, first_kick, drift, skeleton_forces, accelerations, second_kick, account_work");
  EXPECT_EQ(plan.step.clock, StageList::Clock::advances);
  EXPECT_TRUE(plan.relaxation.stages.empty());
}

TEST(StepPlan, SolidFirstFlowsAfterTheSkeletonsStep) {
  const StepPlan plan = plan_step({.fluid = true, .fracture = true});
  expect_verlet_order(plan.step);
  // The water over the step with its volume change, before the end-of-step accelerations.
  EXPECT_EQ(position(plan.step, Stage::flow), position(plan.step, Stage::skeleton_forces) + 1);
  EXPECT_EQ(position(plan.step, Stage::undrained_response), -1);
  EXPECT_EQ(plan.step.stages.back(), Stage::breakage);
  EXPECT_FALSE(plan.step.has(Stage::relaxation));
}

TEST(StepPlan, FluidFirstFlowsBeforeAndAnswersUndrained) {
  const StepPlan plan = plan_step({.fluid = true, .fluid_first = true});
  EXPECT_EQ(plan.step.stages[0], Stage::flow);
  EXPECT_EQ(plan.step.stages[1], Stage::accelerations);  // the first kick with the flow's pore forces
  expect_verlet_order(plan.step);
  EXPECT_EQ(std::count(plan.step.stages.begin(), plan.step.stages.end(), Stage::flow), 1);
  EXPECT_EQ(position(plan.step, Stage::undrained_response), position(plan.step, Stage::skeleton_forces) + 1);
}

TEST(StepPlan, QuasiStaticBreakageRelaxesAtTheHeldClock) {
  const StepOptions o{.fluid = true, .fracture = true, .quasi_static = true, .adaptive_damping = true, .follows_openings = true};
  const StepPlan plan = plan_step(o);
  EXPECT_EQ(position(plan.step, Stage::relaxation), position(plan.step, Stage::breakage) + 1);
  EXPECT_EQ(plan.relaxation.clock, StageList::Clock::held);
  expect_verlet_order(plan.relaxation);
  EXPECT_FALSE(plan.relaxation.has(Stage::flow));  // no time passes: no flow, no injection
  EXPECT_TRUE(plan.relaxation.has(Stage::follow_openings));
  EXPECT_TRUE(plan.relaxation.has(Stage::adaptive_damping));
  EXPECT_EQ(plan.relaxation.stages.back(), Stage::breakage);  // the loop's test: did this one break bonds
  EXPECT_FALSE(plan.relaxation.has(Stage::relaxation));

  StepOptions fixed_water = o;
  fixed_water.follows_openings = false;
  EXPECT_FALSE(plan_step(fixed_water).relaxation.has(Stage::follow_openings));
  StepOptions dynamic = o;
  dynamic.quasi_static = dynamic.adaptive_damping = false;
  EXPECT_TRUE(plan_step(dynamic).relaxation.stages.empty());
}

TEST(StepPlan, HistoryIsCommittedLast) {
  const StepPlan plan = plan_step({.fracture = true, .quasi_static = true, .history = true});
  EXPECT_EQ(plan.step.stages.back(), Stage::commit_history);
  EXPECT_FALSE(plan.relaxation.has(Stage::commit_history));  // a pseudo-step's history is the step's, committed once
  EXPECT_FALSE(plan_step({}).step.has(Stage::commit_history));
}
