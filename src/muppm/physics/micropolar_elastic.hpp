// Linear micropolar elasticity (formulation.md §3, equations (22)-(23)) with initial stress.
#pragma once

#include "muppm/core/types.hpp"

namespace muppm {

struct MicropolarElastic {
  double lambda, mu, mu_c, length;

  // (22): sigma_bar = sigma0 + lambda tr(eps) 1 + (mu + mu_c) eps + (mu - mu_c) eps^T
  template <int Dim>
  Mat<Dim> stress(const Mat<Dim>& eps, const Mat<Dim>& sigma0) const {
    return sigma0 + lambda * eps.trace() * Mat<Dim>::Identity() + (mu + mu_c) * eps + (mu - mu_c) * eps.transpose();
  }
  // (23): m = 1/2 mu l^2 kappa
  template <int Dim>
  RotMat<Dim> couple(const RotMat<Dim>& kappa) const {
    return 0.5 * mu * length * length * kappa;
  }
  // W = sigma0:eps + lambda/2 tr(eps)^2 + (mu+mu_c)/2 eps:eps + (mu-mu_c)/2 eps:eps^T + 1/4 mu l^2 kappa:kappa
  template <int Dim>
  double energy(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0) const {
    const double tr = eps.trace();
    return (sigma0.array() * eps.array()).sum() + 0.5 * lambda * tr * tr + 0.5 * (mu + mu_c) * eps.squaredNorm() +
           0.5 * (mu - mu_c) * (eps.array() * eps.transpose().array()).sum() + 0.25 * mu * length * length * kappa.squaredNorm();
  }
};

}  // namespace muppm
