#include <gtest/gtest.h>

#include <numbers>

#include "muppm/loads/time_function.hpp"

using namespace muppm;

namespace {
TimeFunctionPtr read(const std::string& yaml) {
  CaseDiagnostics diag;
  NodeReader root(YAML::Load("f: " + yaml), "", diag);
  auto fn = read_time_function(root, "f");
  EXPECT_TRUE(diag.ok()) << (diag.ok() ? "" : diag.issues()[0].reason);
  return fn;
}
}  // namespace

TEST(TimeFunction, Constant) {
  auto f = read("2.5");
  EXPECT_DOUBLE_EQ(f->value(7.0), 2.5);
  EXPECT_DOUBLE_EQ(f->rate(7.0), 0.0);
}

TEST(TimeFunction, RampHoldReachesValueAndHolds) {
  auto f = read("{function: ramp_hold, value: 10, ramp_time: 2}");
  EXPECT_DOUBLE_EQ(f->value(1.0), 5.0);
  EXPECT_DOUBLE_EQ(f->value(3.0), 10.0);
  EXPECT_DOUBLE_EQ(f->rate(1.0), 5.0);
  EXPECT_DOUBLE_EQ(f->rate(3.0), 0.0);
}

TEST(TimeFunction, RampIsUnbounded) {
  auto f = read("{function: ramp, rate: 3}");
  EXPECT_DOUBLE_EQ(f->value(10.0), 30.0);
  EXPECT_DOUBLE_EQ(f->rate(10.0), 3.0);
}

TEST(TimeFunction, TableInterpolatesAndHoldsEnds) {
  auto f = read("{function: table, points: [[0, 0], [1, 4], [3, 0]]}");
  EXPECT_DOUBLE_EQ(f->value(0.5), 2.0);
  EXPECT_DOUBLE_EQ(f->value(2.0), 2.0);
  EXPECT_DOUBLE_EQ(f->value(5.0), 0.0);
  EXPECT_DOUBLE_EQ(f->rate(0.5), 4.0);
  EXPECT_DOUBLE_EQ(f->rate(2.0), -2.0);
}

TEST(TimeFunction, HalfSineRateIsDerivative) {
  auto f = read("{function: half_sine, amplitude: 2, duration: 1}");
  const double h = 1e-6;
  for (double t : {0.1, 0.4, 0.8}) EXPECT_NEAR(f->rate(t), (f->value(t + h) - f->value(t - h)) / (2 * h), 1e-6);
  EXPECT_DOUBLE_EQ(f->value(1.5), 0.0);
}

TEST(TimeFunction, BadInputsAreNamed) {
  CaseDiagnostics diag;
  NodeReader root(YAML::Load("f: {function: table, points: [[0, 1], [0, 2]]}\ng: {function: ramp_hold, value: 1}"), "", diag);
  read_time_function(root, "f");
  read_time_function(root, "g");
  ASSERT_EQ(diag.issues().size(), 2u);
  EXPECT_EQ(diag.issues()[0].key, "f.points");
  EXPECT_EQ(diag.issues()[1].key, "g.ramp_time");
}
