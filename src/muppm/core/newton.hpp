// Newton's method for the gradient R of a strictly convex function (the implicit flow steps):
// steps d = -J^-1 R with an exact line search on the slope g(a) = R(p + a d) . d, which rises with
// a from g(0) < 0: a = 1 while g(1) <= 0, else the root of g on [0, 1] (line_search_step), so the
// iteration converges from any start; J is factorised again only when an iteration reduced the
// residual by less than half (any symmetric positive definite matrix gives a descent direction).
#pragma once

#include <Eigen/Dense>
#include <cmath>

namespace muppm {

struct NewtonResult {
  int iterations = 0;
  int evaluations = 0;    // of the residual, the line searches' included
  double residual = 0.0;  // |R|_inf at the end
};

// The line search's step on [0, 1] for a slope g that rises from g0 < 0 to g1 > 0: the root of g,
// by Illinois' regula falsi on the bracket (when the same end moved twice in a row the other
// end's g is halved), bisecting instead when it moved three times in a row (a steep g, as a
// saturating space gives, leaves regula falsi creeping along the other end). Returns the first a
// with |g(a)| <= 1e-6 |g0|, else, once the bracket is 2^-16 wide, its lower end when that is above
// 0 (the function fell all the way to it) or else its upper end: the exact line search of a
// bisection to 2^-16, in a few evaluations where g is smooth. `slope(a)` evaluates g and leaves
// its point as the trial.
template <class Slope>
double line_search_step(Slope&& slope, double g0, double g1, int& evaluations) {
  constexpr double relative_slope = 1e-6, width = 1.0 / 65536.0;
  double lo = 0.0, g_lo = g0, hi = 1.0, g_hi = g1, last = 1.0;
  int side = 0, repeats = 0;  // the end the last estimate moved (1: hi), and how often in a row
  while (hi - lo > width) {
    if (repeats == 1) (side == 1 ? g_lo : g_hi) *= 0.5;
    double a = repeats >= 2 ? 0.5 * (lo + hi) : (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    if (!(a > lo && a < hi)) a = 0.5 * (lo + hi);
    const double g = slope(a);
    ++evaluations;
    last = a;
    if (std::abs(g) <= -relative_slope * g0) return a;
    const int moved = g > 0.0 ? 1 : -1;
    (moved == 1 ? hi : lo) = a;
    (moved == 1 ? g_hi : g_lo) = g;
    repeats = moved == side ? repeats + 1 : 0;
    side = moved;
  }
  const double step = lo > 0.0 ? lo : hi;
  if (step != last) {
    slope(step);
    ++evaluations;
  }
  return step;
}

// residual(q, r) sets r = R(q); factorize(q) factorises J(q); solve(r) returns J^-1 r with the last
// factorisation. p and r: the start and its residual in, the end and its residual out. Converged
// when max_i |R_i| / scale_i <= tolerance (NewtonResult::residual is that measure).
template <class Residual, class Factorize, class Solve>
NewtonResult convex_newton(Eigen::VectorXd& p, Eigen::VectorXd& r, Residual&& residual, Factorize&& factorize, Solve&& solve,
                           const Eigen::VectorXd& scale, double tolerance, int max_iterations) {
  const Eigen::Index n = p.size();
  Eigen::VectorXd trial(n), r_trial(n), direction(n);
  auto slope = [&](double a) {
    trial = p + a * direction;
    residual(trial, r_trial);
    return r_trial.dot(direction);
  };
  const auto measure = [&scale](const Eigen::VectorXd& v) { return v.cwiseQuotient(scale).lpNorm<Eigen::Infinity>(); };
  NewtonResult result;
  bool refactor = true;
  double previous_norm = measure(r);
  for (; result.iterations < max_iterations && previous_norm > tolerance; ++result.iterations) {
    if (refactor) factorize(p);
    direction = -solve(r);
    ++result.evaluations;
    const double g1 = slope(1.0);
    if (g1 > 0.0) line_search_step(slope, r.dot(direction), g1, result.evaluations);
    p = trial;
    r = r_trial;
    const double norm = measure(r);
    refactor = norm > 0.5 * previous_norm;
    previous_norm = norm;
  }
  result.residual = previous_norm;
  return result;
}

}  // namespace muppm
