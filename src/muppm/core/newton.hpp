// Newton's method for the gradient R of a strictly convex function (the implicit flow steps):
// steps d = -J^-1 R with an exact line search on the slope R(p + a d) . d, which rises with a
// (a = 1 while it is still <= 0 there, else 16 bisections for its zero), so the iteration converges
// from any start; J is factorised again only when an iteration reduced |R| by less than half (any
// symmetric positive definite matrix gives a descent direction).
#pragma once

#include <Eigen/Dense>

namespace muppm {

struct NewtonResult {
  int iterations = 0;
  double residual = 0.0;  // |R|_inf at the end
};

// residual(q, r) sets r = R(q); factorize(q) factorises J(q); solve(r) returns J^-1 r with the last
// factorisation. p and r: the start and its residual in, the end and its residual out.
template <class Residual, class Factorize, class Solve>
NewtonResult convex_newton(Eigen::VectorXd& p, Eigen::VectorXd& r, Residual&& residual, Factorize&& factorize, Solve&& solve,
                           double tolerance, int max_iterations) {
  const Eigen::Index n = p.size();
  Eigen::VectorXd trial(n), r_trial(n), direction(n);
  auto slope = [&](double a) {
    trial = p + a * direction;
    residual(trial, r_trial);
    return r_trial.dot(direction);
  };
  bool refactor = true;
  double previous_norm = r.lpNorm<Eigen::Infinity>();
  int iteration = 0;
  for (; iteration < max_iterations && previous_norm > tolerance; ++iteration) {
    if (refactor) factorize(p);
    direction = -solve(r);
    double step = 1.0;
    if (slope(1.0) > 0.0) {
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < 16; ++k) {
        step = 0.5 * (lo + hi);
        (slope(step) > 0.0 ? hi : lo) = step;
      }
      step = lo > 0.0 ? lo : hi;
      slope(step);
    }
    p = trial;
    r = r_trial;
    const double norm = r.lpNorm<Eigen::Infinity>();
    refactor = norm > 0.5 * previous_norm;
    previous_norm = norm;
  }
  return {iteration, r.lpNorm<Eigen::Infinity>()};
}

}  // namespace muppm
