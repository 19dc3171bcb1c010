#include "muppm/kernels/solid_kernels.hpp"

#include <stdexcept>

#include "muppm/kernels/point_lanes.hpp"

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
    // A point beside a straight crack between two rows keeps exactly half of its initial lambda_min,
    // the limit itself, and loses its correspondence stress: the tolerance keeps round-off from
    // deciding (it kept 103 of Example 2a's 190 such points, at random, and told an octant's crack
    // plane from its quarter twin's).
    const bool ok = lmax > 0.0 && lmin > shape_rcond_min * lmax &&
                    lmin > shape_retained_min * s.shape_min_initial[i] * (1.0 + shape_limit_tolerance);
    s.shape_ok[i] = ok ? 1 : 0;
    s.shape_inv[i] = ok ? Mat<Dim>(K.inverse()) : Mat<Dim>::Zero();
  }
}

namespace {

// The deformation sums of one point, Z's and the strains' (17)-(18) from them (§4).
template <int Dim>
void finish_deformation(const Stabilization& stab, Index i, const Mat<Dim>& sum_u, const Mat<Dim>& sum_u_weighted,
                        const RotMat<Dim>& sum_w, const RotMat<Dim>& sum_w_weighted, SolidState<Dim>& s) {
  s.strain[i] = sum_u * s.shape_inv[i];   // (17)
  s.wryness[i] = sum_w * s.shape_inv[i];  // (18)
  // Z = (G/2) c sum w R (x) xi / |xi| V_j: the part of the stabilization energy's gradient that
  // flows through eps_i and kappa_i (formulation.md §4, consistency term).
  s.stab_stress[i] = (0.5 * stab.G * stab.c_u) * (sum_u_weighted - s.strain[i] * s.shape_weighted[i]);
  s.stab_couple[i] = (0.5 * stab.G * stab.c_theta) * (sum_w_weighted - s.wryness[i] * s.shape_weighted[i]);
}

// What the deformation pass reads of a neighbour, one record per point: X, V, u, theta.
template <int Dim>
struct DeformationRecord {
  static constexpr int x = 0, volume = Dim, u = 4, theta = 4 + Dim, size = Dim == 2 ? 8 : 12;
};

template <int Dim>
void fill_deformation_records(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, const std::vector<Index>* read) {
  using Rec = DeformationRecord<Dim>;
  lanes::fill_records<Rec::size>(
      s.neighbour_records, mesh.cloud.size(),
      [&](Index i, double* r) {
        std::copy_n(mesh.cloud.position[i].data(), Dim, r + Rec::x);
        std::copy_n(s.displacement[i].data(), Dim, r + Rec::u);
        std::copy_n(s.micro_rotation[i].data(), DimTraits<Dim>::rot, r + Rec::theta);
        r[Rec::volume] = mesh.cloud.volume[i];
      },
      read);
}

}  // namespace

// Four points at a time, one per lane (point_lanes.hpp): the same sums, bit for bit, as one
// point at a time, with a quarter of the arithmetic instructions.
template <int Dim>
void compute_deformation(const SolidMesh<Dim>& mesh, const Stabilization& stab, SolidState<Dim>& s,
                         const std::vector<Index>* points, const std::vector<Index>* read) {
  using lanes::Pack;
  using Rec = DeformationRecord<Dim>;
  constexpr int R = DimTraits<Dim>::rot;
  constexpr int W = lanes::width;
  const Family& fam = mesh.family;
  const lanes::PointList walked{points, mesh.cloud.size()};
  const Index n = walked.size();
  const Index groups = (n + W - 1) / W;
  fill_deformation_records(mesh, s, read);
#pragma omp parallel for schedule(static)
  for (Index g = 0; g < groups; ++g) {
    const lanes::Group lane = lanes::group_of(fam, walked, g * W, [&](Index i) { return s.shape_ok[i] != 0; });
    Pack own[Rec::size];
    lanes::gather_records(s.neighbour_records, lane.point, own);
    Pack sum_u[Dim][Dim] = {}, sum_u_weighted[Dim][Dim] = {}, sum_w[R][Dim] = {}, sum_w_weighted[R][Dim] = {};
    for (Index t = 0; t < lane.longest; ++t) {
      const lanes::Step step = lanes::step_at(lane, fam, t, [&](Index, Index b) { return mesh.bonds.intact[b] != 0; });
      Pack other[Rec::size];
      lanes::gather_records(s.neighbour_records, step.neighbour, other);
      const Pack wv = step.w() * other[Rec::volume];
      const Pack inv_len = step.inv_len();
      Pack xi[Dim], mean_rot[R], rel_rot[R], rot_xi[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = other[Rec::x + d] - own[Rec::x + d];
      for (int r = 0; r < R; ++r) {
        mean_rot[r] = 0.5 * (own[Rec::theta + r] + other[Rec::theta + r]);  // (6)
        rel_rot[r] = other[Rec::theta + r] - own[Rec::theta + r];           // (4)
      }
      lanes::cross(mean_rot, xi, rot_xi);
      Pack u_scaled[Dim], w_scaled[R];
      for (int d = 0; d < Dim; ++d) u_scaled[d] = wv * ((other[Rec::u + d] - own[Rec::u + d]) - rot_xi[d]);  // (3), (5)
      for (int r = 0; r < R; ++r) w_scaled[r] = wv * rel_rot[r];
      for (int c = 0; c < Dim; ++c) {
        for (int a = 0; a < Dim; ++a) {
          const Pack du = u_scaled[a] * xi[c];
          sum_u[a][c] += du;
          sum_u_weighted[a][c] += inv_len * du;
        }
        for (int r = 0; r < R; ++r) {
          const Pack dw = w_scaled[r] * xi[c];
          sum_w[r][c] += dw;
          sum_w_weighted[r][c] += inv_len * dw;
        }
      }
    }
    for (int k = 0; k < W && g * W + k < n; ++k) {
      const Index i = lane.point[k];
      if (!s.shape_ok[i]) {
        s.strain[i].setZero();
        s.wryness[i].setZero();
        s.stab_stress[i].setZero();
        s.stab_couple[i].setZero();
        continue;
      }
      Mat<Dim> su, suw;
      RotMat<Dim> sw, sww;
      for (int c = 0; c < Dim; ++c) {
        for (int a = 0; a < Dim; ++a) su(a, c) = sum_u[a][c][k], suw(a, c) = sum_u_weighted[a][c][k];
        for (int r = 0; r < R; ++r) sw(r, c) = sum_w[r][c][k], sww(r, c) = sum_w_weighted[r][c][k];
      }
      finish_deformation<Dim>(stab, i, su, suw, sw, sww, s);
    }
  }
}

template <int Dim>
void compute_stresses(const SolidModel<Dim>& model, SolidState<Dim>& s, const std::vector<Index>* points) {
  const lanes::PointList made{points, static_cast<Index>(s.strain.size())};
  const Index n = made.size();
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < n; ++k) {
    const Index i = made[k];
    if (!s.shape_ok[i]) {
      s.stress[i].setZero();
      s.couple_stress[i].setZero();
      s.stress_shape[i].setZero();
      s.couple_shape[i].setZero();
      continue;
    }
    if (s.history_count == 0) {
      model.stress(s.strain[i], s.wryness[i], s.initial_stress_at(i), s.stress[i], s.couple_stress[i]);  // (22)-(23)
    } else {
      const std::size_t at = static_cast<std::size_t>(s.history_count) * i;
      model.stress_with_history(s.strain[i], s.wryness[i], s.initial_stress_at(i), &s.history[at], &s.history_updated[at],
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

// Whether point i holds a crack reference state (46a)-(46b): a bond between two points without
// one has the plain work (44), which the lanes make. Its stress factor sigma^r K^-1 is non-zero
// only with its strain eps^r, so the strain and the strain's change say it.
template <int Dim>
bool has_crack_reference(const SolidState<Dim>& s, Index i) {
  const auto i_ = static_cast<std::size_t>(i);
  if (i_ >= s.reference_strain.size()) return false;  // not yet made (update_crack_reference)
  return !(s.reference_strain[i_].isZero(0.0) && s.reference_strain_change[i_].isZero(0.0));
}

// What the force pass reads of a neighbour, one record per point: X, u, theta, V, the
// stabilization factor G_j, and the force factors (sigma - Z) K^-1, (m - Z) K^-1 and eps, kappa
// (column-major, as Eigen keeps them).
// With the bond work, also the half-step velocities v and omega that moved the point, and 1 where
// the point holds a crack reference state (46a)-(46b) that the work is counted from, else 0.
template <int Dim, bool with_work>
struct ForceRecord {
  static constexpr int R = DimTraits<Dim>::rot;
  static constexpr int x = 0, u = Dim, theta = 2 * Dim, volume = 2 * Dim + R, factor = volume + 1;
  static constexpr int stress_shape = factor + 1, couple_shape = stress_shape + Dim * Dim;
  static constexpr int strain = couple_shape + R * Dim, wryness = strain + Dim * Dim;
  static constexpr int velocity = wryness + R * Dim, angular_velocity = velocity + Dim;
  static constexpr int reference = angular_velocity + R;
  static constexpr int used = with_work ? reference + 1 : velocity;
  static constexpr int size = (used + lanes::width - 1) / lanes::width * lanes::width;
};

template <int Dim, bool with_work>
void fill_force_records(const SolidMesh<Dim>& mesh, const Stabilization& stab, const BondWorkStep<Dim>* work_step,
                        SolidState<Dim>& s, const std::vector<Index>* read) {
  using Rec = ForceRecord<Dim, with_work>;
  const auto fill = [&](Index i, double* r) {
    std::copy_n(mesh.cloud.position[i].data(), Dim, r + Rec::x);
    std::copy_n(s.displacement[i].data(), Dim, r + Rec::u);
    std::copy_n(s.micro_rotation[i].data(), Rec::R, r + Rec::theta);
    r[Rec::volume] = mesh.cloud.volume[i];
    r[Rec::factor] = stab.factor(s.shape_ok[i]);
    std::copy_n(s.stress_shape[i].data(), Dim * Dim, r + Rec::stress_shape);
    std::copy_n(s.couple_shape[i].data(), Rec::R * Dim, r + Rec::couple_shape);
    std::copy_n(s.strain[i].data(), Dim * Dim, r + Rec::strain);
    std::copy_n(s.wryness[i].data(), Rec::R * Dim, r + Rec::wryness);
    if constexpr (with_work) {
      std::copy_n(work_step->half_velocity[i].data(), Dim, r + Rec::velocity);
      std::copy_n(work_step->half_angular_velocity[i].data(), Rec::R, r + Rec::angular_velocity);
      r[Rec::reference] = work_step->from_crack_reference && has_crack_reference(s, i) ? 1.0 : 0.0;
    }
  };
  lanes::fill_records<Rec::size>(s.neighbour_records, mesh.cloud.size(), fill, read);
}

// out = M xi, lane by lane, M a rows x Dim column-major block of a record (entry (a, c) at
// m[a + rows c]); the sums left to right.
template <int rows, int Dim>
void times_lanes(const lanes::Pack* m, const lanes::Pack (&xi)[Dim], lanes::Pack (&out)[rows]) {
  for (int a = 0; a < rows; ++a) {
    out[a] = m[a] * xi[0];
    for (int c = 1; c < Dim; ++c) out[a] += m[a + rows * c] * xi[c];
  }
}

// Lane k of the packs as an Eigen vector.
template <int n>
Eigen::Matrix<double, n, 1> lane_of(const lanes::Pack (&v)[n], int k) {
  Eigen::Matrix<double, n, 1> out;
  for (int c = 0; c < n; ++c) out[c] = v[c][k];
  return out;
}

// The bond work (44) of bond b = (i, j) in the step, while it opens; the bond's net traction
// t_net and moment m_net from the force pass.
template <int Dim>
void add_bond_work(const BondWorkStep<Dim>& step, const SolidState<Dim>& s, Index i, Index j, Index b, double w,
                   const Vec<Dim>& xi, const Vec<Dim>& composite, const Vec<Dim>& t_net, const Rot<Dim>& m_net) {
  const bool reference = step.from_crack_reference;  // (46c): less the crack pressure's own state
  Vec<Dim> opening = composite;
  if (reference) opening -= 0.5 * ((s.reference_strain[i] + s.reference_strain[j]) * xi);
  if (opening.dot(xi) <= 0.0) return;  // a closing bond's work is not made
  const auto& vh = step.half_velocity;
  const auto& wh = step.half_angular_velocity;
  Vec<Dim> d_composite = step.dt * ((vh[j] - vh[i]) - cross(Rot<Dim>(0.5 * (wh[i] + wh[j])), xi));
  const Rot<Dim> d_rel_rot = step.dt * (wh[j] - wh[i]);
  Vec<Dim> t_work = t_net;
  if (reference) {
    t_work -= w * ((s.reference_shape[i] + s.reference_shape[j]) * xi);
    d_composite -= 0.5 * ((s.reference_strain_change[i] + s.reference_strain_change[j]) * xi);
  }
  step.work[b] += t_work.dot(d_composite) + m_net.dot(d_rel_rot);
}

// The bond work (44) of the lanes' bonds (without the crack pressure's reference state), made
// where a bond opens: dU~ = dt (v_j - v_i - mean(omega) x xi), dOmega = dt (omega_j - omega_i)
// from the records' half-step velocities. A lane without a bond has zero weight and no work.
template <int Dim, class Rec>
void add_bond_work_lanes(const BondWorkStep<Dim>& step, const lanes::Pack (&xi)[Dim], const lanes::Pack (&composite)[Dim],
                         const lanes::Pack (&t_net)[Dim], const lanes::Pack (&m_net)[Rec::R], const lanes::Pack* own,
                         const lanes::Pack* other, const lanes::Pack& w, const Index (&bond)[lanes::width]) {
  using lanes::Pack;
  constexpr int R = Rec::R;
  Pack opening = composite[0] * xi[0];
  for (int d = 1; d < Dim; ++d) opening += composite[d] * xi[d];
  bool any = false;
  for (int k = 0; k < lanes::width; ++k) any = any || (w[k] != 0.0 && opening[k] > 0.0);
  if (!any) return;  // a closing bond's work is not made
  Pack mean_omega[R], rot_xi[Dim], d_rel_rot[R];
  for (int r = 0; r < R; ++r) {
    mean_omega[r] = 0.5 * (own[Rec::angular_velocity + r] + other[Rec::angular_velocity + r]);
    d_rel_rot[r] = step.dt * (other[Rec::angular_velocity + r] - own[Rec::angular_velocity + r]);
  }
  lanes::cross(mean_omega, xi, rot_xi);
  Pack work = m_net[0] * d_rel_rot[0];
  for (int r = 1; r < R; ++r) work += m_net[r] * d_rel_rot[r];
  Pack power = t_net[0] * (step.dt * ((other[Rec::velocity] - own[Rec::velocity]) - rot_xi[0]));
  for (int d = 1; d < Dim; ++d) power += t_net[d] * (step.dt * ((other[Rec::velocity + d] - own[Rec::velocity + d]) - rot_xi[d]));
  work = power + work;
  for (int k = 0; k < lanes::width; ++k)
    if (w[k] != 0.0 && opening[k] > 0.0) step.work[bond[k]] += work[k];
}

// Every point's force and moment (and energy density) zero, for a pass over some of them.
template <int Dim, bool with_energy>
void zero_forces(SolidState<Dim>& s) {
  const Index n = static_cast<Index>(s.force.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    s.force[i].setZero();
    s.moment[i].setZero();
    if constexpr (with_energy) s.energy_density[i] = 0.0;
  }
}

// The loop of compute_internal_forces, four points at a time (one per lane, point_lanes.hpp),
// compiled once per choice of the optional outputs so that the common one (no energy, no bond
// work) carries none of their code; the energy and the work are made lane by lane.
template <int Dim, bool with_energy, bool with_work, bool split>
void internal_forces_loop(const SolidMesh<Dim>& mesh, const Stabilization& stab, SolidState<Dim>& s,
                          const BondWorkStep<Dim>* work_step, const std::vector<Index>* points, const std::vector<Index>* read) {
  static_assert(!(with_work && split), "the bond work needs each bond's whole traction");
  using lanes::Pack;
  using Rec = ForceRecord<Dim, with_work>;
  constexpr int R = DimTraits<Dim>::rot;
  constexpr int W = lanes::width;
  const Family& fam = mesh.family;
  const lanes::PointList walked{points, mesh.cloud.size()};
  const Index n = walked.size();
  const Index groups = (n + W - 1) / W;
  // T^s_ij - T^s_ji = (c w / 2|xi|) (G_i R1_ij - G_j R1_ji) with R1_ji = -U~_ij + eps_j xi (32)-(33),
  // G_i = G, or the spring-only factor at points without correspondence stress (§4).
  const double half_cu = 0.5 * stab.c_u;
  const double half_ct = 0.5 * stab.c_theta;
  fill_force_records<Dim, with_work>(mesh, stab, work_step, s, read);
  if (points) zero_forces<Dim, with_energy>(s);
  const bool work_from_reference = with_work && work_step->from_crack_reference;
#pragma omp parallel for schedule(static)
  for (Index g = 0; g < groups; ++g) {
    const lanes::Group lane = lanes::group_of(fam, walked, g * W, [](Index) { return true; });
    Pack own[Rec::size];
    lanes::gather_records(s.neighbour_records, lane.point, own);
    const Pack g_i = own[Rec::factor];
    Pack force[Dim] = {}, moment[R] = {};
    double stab_energy[W] = {};
    for (Index t = 0; t < lane.longest; ++t) {
      const lanes::Step step = lanes::step_at(lane, fam, t, [&](Index, Index b) { return mesh.bonds.intact[b] != 0; });
      Pack other[Rec::size];
      lanes::gather_records(s.neighbour_records, step.neighbour, other);
      const Pack w = step.w(), inv_len = step.inv_len();
      const Pack v_j = other[Rec::volume], g_j = other[Rec::factor];
      Pack xi[Dim], mean_rot[R], rel_rot[R], rot_xi[Dim], composite[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = other[Rec::x + d] - own[Rec::x + d];
      for (int r = 0; r < R; ++r) {
        mean_rot[r] = 0.5 * (own[Rec::theta + r] + other[Rec::theta + r]);
        rel_rot[r] = other[Rec::theta + r] - own[Rec::theta + r];
      }
      lanes::cross(mean_rot, xi, rot_xi);
      for (int d = 0; d < Dim; ++d) composite[d] = (other[Rec::u + d] - own[Rec::u + d]) - rot_xi[d];
      // T_ij - T_ji from (29): w ((sigma-Z)_i K_i^-1 + (sigma-Z)_j K_j^-1) xi + stabilization, and
      // M_ij - M_ji from (30). Split: less the terms that carry i's factors alone,
      // w (sigma-Z)_i K_i^-1 xi and (c w / 2|xi|) G_i eps_i xi, summed after the loop.
      Pack t_net[Dim], m_net[R], b_xi[Dim], bm_xi[R], strain_j_xi[Dim], wryness_j_xi[R];
      times_lanes<Dim>(other + Rec::strain, xi, strain_j_xi);
      times_lanes<R>(other + Rec::wryness, xi, wryness_j_xi);
      const Pack u_factor = half_cu * w * inv_len, w_factor = half_ct * w * inv_len;
      if constexpr (split) {
        times_lanes<Dim>(other + Rec::stress_shape, xi, b_xi);
        times_lanes<R>(other + Rec::couple_shape, xi, bm_xi);
        const Pack g_sum = g_i + g_j;
        for (int d = 0; d < Dim; ++d) t_net[d] = w * b_xi[d] + u_factor * (g_sum * composite[d] - g_j * strain_j_xi[d]);
        for (int r = 0; r < R; ++r) m_net[r] = w * bm_xi[r] + w_factor * (g_sum * rel_rot[r] - g_j * wryness_j_xi[r]);
      } else {
        Pack b_sum[Dim * Dim], bm_sum[R * Dim], strain_i_xi[Dim], wryness_i_xi[R];
        for (int c = 0; c < Dim * Dim; ++c) b_sum[c] = own[Rec::stress_shape + c] + other[Rec::stress_shape + c];
        for (int c = 0; c < R * Dim; ++c) bm_sum[c] = own[Rec::couple_shape + c] + other[Rec::couple_shape + c];
        times_lanes<Dim>(b_sum, xi, b_xi);
        times_lanes<R>(bm_sum, xi, bm_xi);
        times_lanes<Dim>(own + Rec::strain, xi, strain_i_xi);
        times_lanes<R>(own + Rec::wryness, xi, wryness_i_xi);
        for (int d = 0; d < Dim; ++d)
          t_net[d] = w * b_xi[d] + u_factor * (g_i * (composite[d] - strain_i_xi[d]) + g_j * (composite[d] - strain_j_xi[d]));
        for (int r = 0; r < R; ++r)
          m_net[r] = w * bm_xi[r] + w_factor * (g_i * (rel_rot[r] - wryness_i_xi[r]) + g_j * (rel_rot[r] - wryness_j_xi[r]));
      }
      // (11) with the reference bond xi in place of Y = xi + U: the states are small-deformation
      // ones, and only xi makes the moment the exact derivative of the stored energy
      // (docs/formulation.md §5; V5 fails with Y).
      Pack lever[R];
      lanes::cross(xi, t_net, lever);
      for (int d = 0; d < Dim; ++d) force[d] += v_j * t_net[d];                    // (8)
      for (int r = 0; r < R; ++r) moment[r] += v_j * (m_net[r] + 0.5 * lever[r]);  // (11)
      // Counted from the crack reference state, only the bonds with an end that holds one need
      // the scalar (46c); the others (most) take the plain work in the lanes.
      Pack referenced = {};
      if constexpr (with_work) {
        if (work_from_reference) referenced = own[Rec::reference] + other[Rec::reference];
        const Pack plain_w = referenced == 0.0 ? w : Pack{};
        add_bond_work_lanes<Dim, Rec>(*work_step, xi, composite, t_net, m_net, own, other, plain_w, step.bond);
      }
      if constexpr (with_work || with_energy) {
        for (int k = 0; k < W && (with_energy || work_from_reference); ++k) {
          if (step.weight[k] == 0.0 || (!with_energy && referenced[k] == 0.0)) continue;
          const Index i = lane.point[k];
          const Vec<Dim> xi_k = lane_of(xi, k), composite_k = lane_of(composite, k);
          if constexpr (with_work)
            if (referenced[k] != 0.0)
              add_bond_work(*work_step, s, i, step.neighbour[k], step.bond[k], step.weight[k], xi_k, composite_k,
                            lane_of(t_net, k), lane_of(m_net, k));
          if constexpr (with_energy)
            stab_energy[k] += stabilization_energy(stab, s, i, g_i[k], step.weight[k], step.inverse_length[k], v_j[k], xi_k,
                                                   composite_k, Rot<Dim>(lane_of(rel_rot, k)));
        }
      }
    }
    for (int k = 0; k < W && g * W + k < n; ++k) {
      const Index i = lane.point[k];
      Vec<Dim> f = lane_of(force, k);
      Rot<Dim> m = lane_of(moment, k);
      if constexpr (split) {  // i's own terms over the family: B_i sum w V_j xi, and their moment sum xi x (B_i xi)
        const Mat<Dim> strain_part = (half_cu * g_i[k]) * s.strain[i];
        const RotMat<Dim> wryness_part = (half_ct * g_i[k]) * s.wryness[i];
        f += s.stress_shape[i] * s.first_moment[i] - strain_part * s.first_moment_weighted[i];
        m += s.couple_shape[i] * s.first_moment[i] - wryness_part * s.first_moment_weighted[i] +
             0.5 * cross_sum(Mat<Dim>(s.stress_shape[i] * s.shape[i] - strain_part * s.shape_weighted[i]));
      }
      s.force[i] = mesh.cloud.volume[i] * f;
      s.moment[i] = mesh.cloud.volume[i] * m;
      if constexpr (with_energy) s.energy_density[i] = stab_energy[k];
    }
  }
}

}  // namespace

template <int Dim>
void compute_internal_forces(const SolidMesh<Dim>& mesh, const Stabilization& stab, SolidState<Dim>& s, bool with_energy,
                             const BondWorkStep<Dim>* work_step, ForceSums sums, const std::vector<Index>* points,
                             const std::vector<Index>* read) {
  if (sums == ForceSums::split) {
    if (work_step) throw std::logic_error("compute_internal_forces: the bond work needs ForceSums::per_bond");
    return with_energy ? internal_forces_loop<Dim, true, false, true>(mesh, stab, s, work_step, points, read)
                       : internal_forces_loop<Dim, false, false, true>(mesh, stab, s, work_step, points, read);
  }
  if (with_energy)
    work_step ? internal_forces_loop<Dim, true, true, false>(mesh, stab, s, work_step, points, read)
              : internal_forces_loop<Dim, true, false, false>(mesh, stab, s, work_step, points, read);
  else
    work_step ? internal_forces_loop<Dim, false, true, false>(mesh, stab, s, work_step, points, read)
              : internal_forces_loop<Dim, false, false, false>(mesh, stab, s, work_step, points, read);
}

template void compute_shape_tensors<2>(const SolidMesh<2>&, SolidState<2>&, const std::vector<Index>*);
template void compute_shape_tensors<3>(const SolidMesh<3>&, SolidState<3>&, const std::vector<Index>*);
template void compute_deformation<2>(const SolidMesh<2>&, const Stabilization&, SolidState<2>&, const std::vector<Index>*,
                                     const std::vector<Index>*);
template void compute_deformation<3>(const SolidMesh<3>&, const Stabilization&, SolidState<3>&, const std::vector<Index>*,
                                     const std::vector<Index>*);
template void compute_stresses<2>(const SolidModel<2>&, SolidState<2>&, const std::vector<Index>*);
template void compute_stresses<3>(const SolidModel<3>&, SolidState<3>&, const std::vector<Index>*);
template void compute_internal_forces<2>(const SolidMesh<2>&, const Stabilization&, SolidState<2>&, bool, const BondWorkStep<2>*,
                                         ForceSums, const std::vector<Index>*, const std::vector<Index>*);
template void compute_internal_forces<3>(const SolidMesh<3>&, const Stabilization&, SolidState<3>&, bool, const BondWorkStep<3>*,
                                         ForceSums, const std::vector<Index>*, const std::vector<Index>*);

}  // namespace muppm
