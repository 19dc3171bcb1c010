#include "muppm/kernels/solid_kernels.hpp"

#include <stdexcept>

namespace muppm {

template <int Dim>
void compute_shape_tensors(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, const std::vector<Index>* only) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = only ? static_cast<Index>(only->size()) : mesh.cloud.size();
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < n; ++k) {
    const Index i = only ? (*only)[k] : k;
    Mat<Dim> K = Mat<Dim>::Zero();
    Mat<Dim> K_weighted = Mat<Dim>::Zero();
    Vec<Dim> moment = Vec<Dim>::Zero(), moment_weighted = Vec<Dim>::Zero();
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      if (!mesh.bonds.intact[b]) continue;
      const Index j = fam.neighbor[b];
      const Vec<Dim> xi = X[j] - X[i];
      const double wv = fam.influence(b) * V[j];
      const Mat<Dim> outer = wv * xi * xi.transpose();
      K += outer;  // K_i = sum rho w xi(x)xi V_j (§2)
      K_weighted += outer / xi.norm();
      moment += wv * xi;
      moment_weighted += (wv * fam.inverse_length[b]) * xi;
    }
    s.shape[i] = K;
    s.shape_weighted[i] = K_weighted;
    s.first_moment[i] = moment;
    s.first_moment_weighted[i] = moment_weighted;
    Eigen::SelfAdjointEigenSolver<Mat<Dim>> eig;
    eig.computeDirect(K, Eigen::EigenvaluesOnly);
    const double lmax = eig.eigenvalues().maxCoeff();
    const double lmin = eig.eigenvalues().minCoeff();
    if (s.shape_min_initial[i] == 0.0) s.shape_min_initial[i] = lmin;  // first call: the intact family
    const bool ok = lmax > 0.0 && lmin > shape_rcond_min * lmax && lmin >= shape_retained_min * s.shape_min_initial[i];
    s.shape_ok[i] = ok ? 1 : 0;
    s.shape_inv[i] = ok ? Mat<Dim>(K.inverse()) : Mat<Dim>::Zero();
  }
}

template <int Dim>
void compute_deformation(const SolidMesh<Dim>& mesh, const Stabilization& stab, SolidState<Dim>& s) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!s.shape_ok[i]) {
      s.strain[i].setZero();
      s.wryness[i].setZero();
      s.stab_stress[i].setZero();
      s.stab_couple[i].setZero();
      continue;
    }
    Mat<Dim> sum_u = Mat<Dim>::Zero(), sum_u_weighted = Mat<Dim>::Zero();
    RotMat<Dim> sum_w = RotMat<Dim>::Zero(), sum_w_weighted = RotMat<Dim>::Zero();
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      if (!mesh.bonds.intact[b]) continue;
      const Index j = fam.neighbor[b];
      const Vec<Dim> xi = X[j] - X[i];
      const double wv = fam.influence(b) * V[j];
      const Rot<Dim> mean_rot = 0.5 * (s.micro_rotation[i] + s.micro_rotation[j]);               // (6)
      const Vec<Dim> composite = (s.displacement[j] - s.displacement[i]) - cross(mean_rot, xi);  // (3), (5)
      const Rot<Dim> rel_rot = s.micro_rotation[j] - s.micro_rotation[i];                        // (4)
      const Vec<Dim> u_scaled = wv * composite;
      const Rot<Dim> w_scaled = wv * rel_rot;
      const double inv_len = fam.inverse_length[b];
      // The outer products wv U~ (x) xi and wv R (x) xi added a column at a time: a whole 2 x 2
      // product made first went through the stack in two halves and was read back in one
      // (a failed store forward, 59 % of this pass's time in 2-D). The same products and sums.
      for (int c = 0; c < Dim; ++c) {
        const Vec<Dim> du = u_scaled * xi[c];
        const Rot<Dim> dw = w_scaled * xi[c];
        sum_u.col(c) += du;
        sum_w.col(c) += dw;
        sum_u_weighted.col(c) += inv_len * du;
        sum_w_weighted.col(c) += inv_len * dw;
      }
    }
    s.strain[i] = sum_u * s.shape_inv[i];   // (17)
    s.wryness[i] = sum_w * s.shape_inv[i];  // (18)
    // Z = (G/2) c sum w R (x) xi / |xi| V_j: the part of the stabilization energy's gradient that
    // flows through eps_i and kappa_i (formulation.md §4, consistency term).
    s.stab_stress[i] = (0.5 * stab.G * stab.c_u) * (sum_u_weighted - s.strain[i] * s.shape_weighted[i]);
    s.stab_couple[i] = (0.5 * stab.G * stab.c_theta) * (sum_w_weighted - s.wryness[i] * s.shape_weighted[i]);
  }
}

template <int Dim>
void compute_stresses(const SolidModel<Dim>& model, SolidState<Dim>& s) {
  const Index n = static_cast<Index>(s.strain.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!s.shape_ok[i]) {
      s.stress[i].setZero();
      s.couple_stress[i].setZero();
      s.stress_shape[i].setZero();
      s.couple_shape[i].setZero();
      continue;
    }
    if (s.history_count == 0) {
      model.stress(s.strain[i], s.wryness[i], s.initial_stress[i], s.stress[i], s.couple_stress[i]);  // (22)-(23)
    } else {
      const std::size_t at = static_cast<std::size_t>(s.history_count) * i;
      model.stress_with_history(s.strain[i], s.wryness[i], s.initial_stress[i], &s.history[at], &s.history_updated[at],
                                s.stress[i], s.couple_stress[i]);
    }
    s.stress_shape[i] = (s.stress[i] - s.stab_stress[i]) * s.shape_inv[i];
    s.couple_shape[i] = (s.couple_stress[i] - s.stab_couple[i]) * s.shape_inv[i];
  }
}

namespace {

// The stabilization's stored energy of bond b = (i, j) (32)-(33), its half at i, times V_j.
template <int Dim>
inline double stabilization_energy(const Stabilization& stab, const SolidState<Dim>& s, Index i, double g_i, double w,
                                   double inv_len, double v_j, const Vec<Dim>& xi, const Vec<Dim>& composite,
                                   const Rot<Dim>& rel_rot) {
  const Vec<Dim> r1 = composite - s.strain[i] * xi;  // (32)
  const Rot<Dim> r2 = rel_rot - s.wryness[i] * xi;   // (33)
  return 0.25 * g_i * w * inv_len * v_j * (stab.c_u * r1.squaredNorm() + stab.c_theta * r2.squaredNorm());
}

// sum_j xi_j x (B xi_j) from M = B sum_j xi_j (x) xi_j: component a is e_abc M_cb.
inline Rot<2> cross_sum(const Mat<2>& M) { return Rot<2>(M(1, 0) - M(0, 1)); }
inline Rot<3> cross_sum(const Mat<3>& M) { return Rot<3>(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1)); }

// The loop of compute_internal_forces, compiled once per choice of the optional outputs so that
// the common one (no energy, no bond work) carries none of their code. Flattened: without it GCC
// leaves Eigen's assignment of t_net out of line and the loop runs 1.9x slower.
template <int Dim, bool with_energy, bool with_work, bool split>
[[gnu::flatten]] void internal_forces_loop(const SolidMesh<Dim>& mesh, const Stabilization& stab, SolidState<Dim>& s,
                                           const BondWorkStep<Dim>* work_step) {
  static_assert(!(with_work && split), "the bond work needs each bond's whole traction");
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
  // T^s_ij - T^s_ji = (c w / 2|xi|) (G_i R1_ij - G_j R1_ji) with R1_ji = -U~_ij + eps_j xi (32)-(33),
  // G_i = G, or the spring-only factor at points without correspondence stress (§4).
  const double half_cu = 0.5 * stab.c_u;
  const double half_ct = 0.5 * stab.c_theta;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Vec<Dim> force = Vec<Dim>::Zero();
    Rot<Dim> moment = Rot<Dim>::Zero();
    double stab_energy = 0.0;
    const double g_i = stab.factor(s.shape_ok[i]);
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      if (!mesh.bonds.intact[b]) continue;
      const Index j = fam.neighbor[b];
      const double w = fam.influence(b);
      const Vec<Dim> xi = X[j] - X[i];
      const double inv_len = fam.inverse_length[b];
      const Rot<Dim> mean_rot = 0.5 * (s.micro_rotation[i] + s.micro_rotation[j]);
      const Vec<Dim> composite = (s.displacement[j] - s.displacement[i]) - cross(mean_rot, xi);
      const Rot<Dim> rel_rot = s.micro_rotation[j] - s.micro_rotation[i];
      const double g_j = stab.factor(s.shape_ok[j]);
      // T_ij - T_ji from (29): w ((sigma-Z)_i K_i^-1 + (sigma-Z)_j K_j^-1) xi + stabilization, and
      // M_ij - M_ji from (30). Split: less the terms that carry i's factors alone,
      // w (sigma-Z)_i K_i^-1 xi and (c w / 2|xi|) G_i eps_i xi, summed after the loop.
      Vec<Dim> t_net;
      Rot<Dim> m_net;
      if constexpr (split) {
        const double g_sum = g_i + g_j;
        t_net = w * (s.stress_shape[j] * xi) + (half_cu * w * inv_len) * (g_sum * composite - g_j * (s.strain[j] * xi));
        m_net = w * (s.couple_shape[j] * xi) + (half_ct * w * inv_len) * (g_sum * rel_rot - g_j * (s.wryness[j] * xi));
      } else {
        t_net = w * ((s.stress_shape[i] + s.stress_shape[j]) * xi) +
                (half_cu * w * inv_len) * (g_i * (composite - s.strain[i] * xi) + g_j * (composite - s.strain[j] * xi));
        m_net = w * ((s.couple_shape[i] + s.couple_shape[j]) * xi) +
                (half_ct * w * inv_len) * (g_i * (rel_rot - s.wryness[i] * xi) + g_j * (rel_rot - s.wryness[j] * xi));
      }
      // (11) with the reference bond xi in place of Y = xi + U: the states are small-deformation
      // ones, and only xi makes the moment the exact derivative of the stored energy
      // (docs/formulation.md §5; V5 fails with Y).
      force += V[j] * t_net;                              // (8)
      moment += V[j] * (m_net + 0.5 * cross(xi, t_net));  // (11)
      if constexpr (with_work) {
        const bool reference = work_step->from_crack_reference;  // (46c): less the crack pressure's own state
        Vec<Dim> opening = composite;
        if (reference) opening -= 0.5 * ((s.reference_strain[i] + s.reference_strain[j]) * xi);
        if (opening.dot(xi) > 0.0) {  // (44), while the bond opens: a closing bond's work is not made
          const auto& vh = work_step->half_velocity;
          const auto& wh = work_step->half_angular_velocity;
          Vec<Dim> d_composite = work_step->dt * ((vh[j] - vh[i]) - cross(Rot<Dim>(0.5 * (wh[i] + wh[j])), xi));
          const Rot<Dim> d_rel_rot = work_step->dt * (wh[j] - wh[i]);
          Vec<Dim> t_work = t_net;
          if (reference) {
            t_work -= w * ((s.reference_shape[i] + s.reference_shape[j]) * xi);
            d_composite -= 0.5 * ((s.reference_strain_change[i] + s.reference_strain_change[j]) * xi);
          }
          work_step->work[b] += t_work.dot(d_composite) + m_net.dot(d_rel_rot);
        }
      }
      if constexpr (with_energy) stab_energy += stabilization_energy(stab, s, i, g_i, w, inv_len, V[j], xi, composite, rel_rot);
    }
    if constexpr (split) {  // i's own terms over the family: B_i sum w V_j xi, and their moment sum xi x (B_i xi)
      const Mat<Dim> strain_part = (half_cu * g_i) * s.strain[i];
      const RotMat<Dim> wryness_part = (half_ct * g_i) * s.wryness[i];
      force += s.stress_shape[i] * s.first_moment[i] - strain_part * s.first_moment_weighted[i];
      moment += s.couple_shape[i] * s.first_moment[i] - wryness_part * s.first_moment_weighted[i] +
                0.5 * cross_sum(Mat<Dim>(s.stress_shape[i] * s.shape[i] - strain_part * s.shape_weighted[i]));
    }
    s.force[i] = V[i] * force;
    s.moment[i] = V[i] * moment;
    if constexpr (with_energy) s.energy_density[i] = stab_energy;
  }
}

}  // namespace

template <int Dim>
void compute_internal_forces(const SolidMesh<Dim>& mesh, const Stabilization& stab, SolidState<Dim>& s, bool with_energy,
                             const BondWorkStep<Dim>* work_step, ForceSums sums) {
  if (sums == ForceSums::split) {
    if (work_step) throw std::logic_error("compute_internal_forces: the bond work needs ForceSums::per_bond");
    return with_energy ? internal_forces_loop<Dim, true, false, true>(mesh, stab, s, work_step)
                       : internal_forces_loop<Dim, false, false, true>(mesh, stab, s, work_step);
  }
  if (with_energy)
    work_step ? internal_forces_loop<Dim, true, true, false>(mesh, stab, s, work_step)
              : internal_forces_loop<Dim, true, false, false>(mesh, stab, s, work_step);
  else
    work_step ? internal_forces_loop<Dim, false, true, false>(mesh, stab, s, work_step)
              : internal_forces_loop<Dim, false, false, false>(mesh, stab, s, work_step);
}

template void compute_shape_tensors<2>(const SolidMesh<2>&, SolidState<2>&, const std::vector<Index>*);
template void compute_shape_tensors<3>(const SolidMesh<3>&, SolidState<3>&, const std::vector<Index>*);
template void compute_deformation<2>(const SolidMesh<2>&, const Stabilization&, SolidState<2>&);
template void compute_deformation<3>(const SolidMesh<3>&, const Stabilization&, SolidState<3>&);
template void compute_stresses<2>(const SolidModel<2>&, SolidState<2>&);
template void compute_stresses<3>(const SolidModel<3>&, SolidState<3>&);
template void compute_internal_forces<2>(const SolidMesh<2>&, const Stabilization&, SolidState<2>&, bool, const BondWorkStep<2>*,
                                         ForceSums);
template void compute_internal_forces<3>(const SolidMesh<3>&, const Stabilization&, SolidState<3>&, bool, const BondWorkStep<3>*,
                                         ForceSums);

}  // namespace muppm
