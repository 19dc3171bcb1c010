// The implicit flow steps' Newton iteration (core/newton.hpp): its line search finds the root of
// the slope as a bisection would, in fewer evaluations, and keeps the falling end where there is
// no root; the iteration converges from far away on a problem where full Newton steps overshoot,
// to each unknown's own tolerance.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "muppm/core/newton.hpp"

using namespace muppm;

namespace {

// R_i(p) = exp(p_i) - c_i + k (2 p_i - p_{i-1} - p_{i+1}) (ends held at 0): the gradient of a
// strictly convex function whose curvature grows with p, so that a Newton step from below
// overshoots (as the water content of a drying crack does).
struct ExpChain {
  Eigen::VectorXd c;
  double k = 0.5;
  void residual(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
    const Eigen::Index n = p.size();
    r.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double left = i > 0 ? p[i - 1] : 0.0, right = i + 1 < n ? p[i + 1] : 0.0;
      r[i] = std::exp(p[i]) - c[i] + k * (2.0 * p[i] - left - right);
    }
  }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& p) const {
    const Eigen::Index n = p.size();
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      j(i, i) = std::exp(p[i]) + 2.0 * k;
      if (i > 0) j(i, i - 1) = -k;
      if (i + 1 < n) j(i, i + 1) = -k;
    }
    return j;
  }
};

}  // namespace

TEST(Newton, LineSearchFindsTheSlopesRootInFewEvaluations) {
  // g(a) = (a - 0.3)^3 + 0.01 (a - 0.3) rises from g(0) < 0 to g(1) > 0; its root is 0.3. The
  // search must end on it as a bisection to 2^-16 would (17 evaluations), in fewer.
  const auto g = [](double a) { return std::pow(a - 0.3, 3) + 0.01 * (a - 0.3); };
  int evaluations = 0, calls = 0;
  double last = -1.0;
  const double a = line_search_step(
      [&](double x) {
        ++calls;
        last = x;
        return g(x);
      },
      g(0.0), g(1.0), evaluations);
  EXPECT_EQ(evaluations, calls);
  EXPECT_EQ(last, a);  // the trial point the caller keeps is the step returned
  EXPECT_LE(std::abs(g(a)), 1e-6 * std::abs(g(0.0)));
  EXPECT_NEAR(a, 0.3, 1.0 / 65536.0);
  EXPECT_LT(evaluations, 17);
}

TEST(Newton, LineSearchWithoutARootKeepsTheFallingEndOfTheBracket) {
  // A slope that jumps from -1 to +1 at a = 0.6: no a has |g| small; the search must return a
  // point below 0.6 (the function fell all the way to it) within 2^-16 of it.
  const auto g = [](double a) { return a < 0.6 ? -1.0 : 1.0; };
  int evaluations = 0;
  double last = -1.0;
  const double a = line_search_step(
      [&](double x) {
        last = x;
        return g(x);
      },
      g(0.0), g(1.0), evaluations);
  EXPECT_LT(a, 0.6);
  EXPECT_GT(a, 0.6 - 1.0 / 65536.0);
  EXPECT_EQ(last, a);
  EXPECT_LE(evaluations, 3 * 16 + 1);  // the bracket halves at least every third evaluation
}

TEST(Newton, ConvergesFromFarAndMeetsEachUnknownsOwnTolerance) {
  ExpChain chain;
  const int n = 8;
  chain.c = Eigen::VectorXd::LinSpaced(n, 1e-3, 50.0);  // solutions from about -7 to +4
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n), r;
  chain.residual(p, r);
  // Unknown 0's scale is 1e-4 of the others': a single tolerance on max |R| could stop while its
  // relative error is 1e4 times larger.
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(n);
  scale[0] = 1e-4;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  int factorizations = 0;
  const NewtonResult result = convex_newton(
      p, r, [&](const Eigen::VectorXd& q, Eigen::VectorXd& out) { chain.residual(q, out); },
      [&](const Eigen::VectorXd& q) {
        ldlt.compute(chain.jacobian(q));
        ++factorizations;
      },
      [&](const Eigen::VectorXd& rhs) -> Eigen::VectorXd { return ldlt.solve(rhs); }, scale, 1e-10, 100);
  Eigen::VectorXd check;
  chain.residual(p, check);
  EXPECT_LT(result.iterations, 100);
  EXPECT_LE(result.residual, 1e-10);
  for (int i = 0; i < n; ++i) EXPECT_LE(std::abs(check[i]) / scale[i], 1e-10) << "unknown " << i;
  EXPECT_GE(result.evaluations, result.iterations);  // at least the full step's residual each iteration
  EXPECT_LE(factorizations, result.iterations);
  // From 0 the full Newton step of the large c_i overshoots (exp grows faster than its tangent,
  // e^49 after the first): the line search must have acted, and the iteration still converged.
  EXPECT_GT(result.evaluations, result.iterations);
}
