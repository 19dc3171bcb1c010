#include "muppm/kernels/fracture_kernels.hpp"

#include "muppm/kernels/point_lanes.hpp"
#include "muppm/physics/crack_contact.hpp"
#include "muppm/physics/crack_reference.hpp"

namespace muppm {

// critical[i] = 1 where a point that may fail has an intact bond whose own W reached W_cr (46);
// whether any point has.
template <int Dim>
bool find_critical_points(const Family& fam, const BondState& bonds, const SolidState<Dim>& s, double critical_work,
                          std::vector<unsigned char>& critical, const std::vector<Index>* points) {
  critical.assign(fam.points(), 0);
  const lanes::PointList walked{points, fam.points()};
  const Index count = walked.size();
  bool any = false;
#pragma omp parallel for schedule(static) reduction(|| : any)
  for (Index k = 0; k < count; ++k) {
    const Index i = walked[k];
    if (!s.can_fail[i]) continue;
    unsigned char reached = 0;  // no early exit: the loop runs branch-free over the bonds
    for (Index b = fam.begin(i); b < fam.end(i); ++b)
      reached |= static_cast<unsigned char>(bonds.intact[b] != 0 && bonds.work[b] >= critical_work);
    critical[i] = reached;
    any = any || reached != 0;
  }
  return any;
}

// A pair breaks only where one of its ends' own W reached W_cr: a first pass in bond order finds
// those points, and the pass over the pairs (which reads the reverse bond's W, far away) looks
// only at their bonds; most steps it has none to look at.
template <int Dim>
void break_bonds(const PointCloud<Dim>& cloud, const Family& fam, BondState& bonds, const SolidState<Dim>& s,
                 const FractureParams& params, Breakage& result) {
  result.reset();
  if (find_critical_points(fam, bonds, s, params.critical_work, result.at_critical))
    break_critical_pairs(cloud, fam, bonds, s, params, result);
}

template <int Dim>
void break_critical_pairs(const PointCloud<Dim>& cloud, const Family& fam, BondState& bonds, const SolidState<Dim>& s,
                          const FractureParams& params, Breakage& result, const std::vector<Index>* points) {
  const Index n = fam.points();
  result.reset();
  const auto& critical = result.at_critical;
  auto& lost = result.lost_per_point;
  auto& released = result.released_per_point;
  lost.assign(n, 0);
  released.assign(n, 0.0);
  const lanes::PointList walked{points, n};
  const Index count = walked.size();
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < count; ++k) {
    const Index i = walked[k];
    if (!s.can_fail[i]) continue;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      if (!critical[i] && !critical[j]) continue;
      if (!bonds.intact[b] || !s.can_fail[j]) continue;
      const double w = std::max(bonds.work[b], bonds.work[fam.reverse[b]]);
      if (w >= params.critical_work) {  // (46)
        bonds.intact[b] = 0;
        ++lost[i];
        released[i] += 0.5 * w * cloud.volume[i] * cloud.volume[j];  // half of the pair from each end
      }
    }
  }
  for (Index i = 0; i < n; ++i)
    if (lost[i]) {
      result.points.push_back(i);
      result.bonds += lost[i];
      result.released += released[i];
    }
}

template <>
bool crosses<2>(const Vec<2>& a, const Vec<2>& b, const Precrack& c) {
  const Vec<2> p(c.origin[0], c.origin[1]);
  const Vec<2> r(c.edge_a[0], c.edge_a[1]);
  const Vec<2> d = b - a;
  const double denom = d[0] * r[1] - d[1] * r[0];
  if (denom == 0.0) return false;  // parallel
  const Vec<2> ap = p - a;
  const double t = (ap[0] * r[1] - ap[1] * r[0]) / denom;  // along the bond
  const double u = (ap[0] * d[1] - ap[1] * d[0]) / denom;  // along the crack
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}

namespace {

// A bond from a to b crosses the disk pre-crack when it passes through its plane within its radius.
bool crosses_disk(const Vec<3>& a, const Vec<3>& b, const Precrack& c) {
  const Vec<3> centre(c.origin[0], c.origin[1], c.origin[2]);
  const Vec<3> normal(c.normal[0], c.normal[1], c.normal[2]);
  const Vec<3> d = b - a;
  const double denom = normal.dot(d);
  if (denom == 0.0) return false;
  const double t = normal.dot(centre - a) / denom;
  if (t < 0.0 || t > 1.0) return false;
  return (a + t * d - centre).squaredNorm() <= c.radius * c.radius;
}

}  // namespace

template <>
bool crosses<3>(const Vec<3>& a, const Vec<3>& b, const Precrack& c) {
  if (c.disk()) return crosses_disk(a, b, c);
  const Vec<3> p(c.origin[0], c.origin[1], c.origin[2]);
  const Vec<3> ea(c.edge_a[0], c.edge_a[1], c.edge_a[2]);
  const Vec<3> eb(c.edge_b[0], c.edge_b[1], c.edge_b[2]);
  const Vec<3> normal = ea.cross(eb);
  const Vec<3> d = b - a;
  const double denom = normal.dot(d);
  if (denom == 0.0) return false;
  const double t = normal.dot(p - a) / denom;
  if (t < 0.0 || t > 1.0) return false;
  const Vec<3> hit = a + t * d - p;
  // Coordinates of the hit in the (ea, eb) basis.
  const double aa = ea.dot(ea), ab = ea.dot(eb), bb = eb.dot(eb);
  const double ha = hit.dot(ea), hb = hit.dot(eb);
  const double det = aa * bb - ab * ab;
  const double s = (ha * bb - hb * ab) / det;
  const double q = (hb * aa - ha * ab) / det;
  return s >= 0.0 && s <= 1.0 && q >= 0.0 && q <= 1.0;
}

template <int Dim>
std::vector<Index> apply_precracks(const PointCloud<Dim>& cloud, const Family& fam, BondState& bonds, SolidState<Dim>&,
                                   const std::vector<Precrack>& cracks) {
  std::vector<Index> touched;
  if (cracks.empty()) return touched;
  for (Index i = 0; i < cloud.size(); ++i) {
    bool cut = false;
    for (Index b = fam.begin(i); b < fam.end(i); ++b)
      for (const auto& c : cracks)
        if (bonds.intact[b] && crosses<Dim>(cloud.position[i], cloud.position[fam.neighbor[b]], c)) {
          bonds.intact[b] = 0;
          cut = true;
        }
    if (cut) touched.push_back(i);  // fractured by the damage rule (update_damage), like any point
  }
  return touched;
}

template <int Dim>
void update_damage(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, const FractureParams& params, const std::vector<Index>* only) {
  const Family& fam = mesh.family;
  const auto& V = mesh.cloud.volume;
  const Index n = only ? static_cast<Index>(only->size()) : mesh.cloud.size();
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < n; ++k) {
    const Index i = only ? (*only)[k] : k;
    double all = 0.0, intact = 0.0;  // over the skeleton's bonds (a traction-free layer is no damage)
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      if (!mesh.bonds.solid[b]) continue;
      const double wv = fam.influence(b) * V[fam.neighbor[b]];
      all += wv;
      intact += mesh.bonds.intact[b] ? wv : 0.0;
    }
    s.damage[i] = all > 0.0 ? 1.0 - intact / all : 0.0;  // (47)
    if (s.damage[i] >= params.critical_damage) s.fractured[i] = 1;
  }
}

// The crack's normal at point i (49'): the mean direction of its broken bonds, which cross the
// crack; zero when they cancel (a point cut on opposite sides).
template <int Dim>
Vec<Dim> broken_bond_direction(const SolidMesh<Dim>& mesh, Index i) {
  const Family& fam = mesh.family;
  const auto& X = mesh.cloud.position;
  Vec<Dim> sum = Vec<Dim>::Zero();
  int broken = 0;
  for (Index b = fam.begin(i); b < fam.end(i); ++b) {
    if (!mesh.bonds.broken(b)) continue;
    sum += (X[fam.neighbor[b]] - X[i]).normalized();
    ++broken;
  }
  const double norm = sum.norm();
  return norm > 1e-6 * broken ? Vec<Dim>(sum / norm) : Vec<Dim>::Zero();
}

template <int Dim>
void update_crack_width(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, bool normal_opening) {
  const Family& fam = mesh.family;
  const auto& X = mesh.cloud.position;
  const Index n = mesh.cloud.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    double sum = 0.0;
    int broken = 0;
    if (s.fractured[i]) {
      const Vec<Dim> normal = normal_opening ? broken_bond_direction(mesh, i) : Vec<Dim>::Zero();
      const bool along_normal = normal.squaredNorm() > 0.0;
      for (Index b = fam.begin(i); b < fam.end(i); ++b) {
        if (!mesh.bonds.broken(b)) continue;
        const Index j = fam.neighbor[b];
        const Vec<Dim> xi = X[j] - X[i];
        const Rot<Dim> mean_rot = 0.5 * (s.micro_rotation[i] + s.micro_rotation[j]);
        const Vec<Dim> composite = (s.displacement[j] - s.displacement[i]) - cross(mean_rot, xi);
        // (48) projects the opening on the bond, which takes its cosine to the crack normal;
        // (49') projects it on the normal.
        sum += std::max(0.0, along_normal ? composite.dot(normal) : composite.dot(xi) / xi.norm());
        ++broken;
      }
    }
    s.crack_width[i] = broken > 0 ? sum / broken : 0.0;  // (49), (49')
  }
}

template <int Dim>
void update_crack_reference(const SolidMesh<Dim>& mesh, const std::vector<double>& excess, double lambda, double mu,
                            SolidState<Dim>& s, bool first) {
  const Index n = mesh.cloud.size();
  for (auto* a : {&s.reference_shape, &s.reference_strain, &s.reference_strain_change})
    if (a->size() != static_cast<std::size_t>(n)) a->assign(n, Mat<Dim>::Zero());  // only runs that count from it hold it
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Mat<Dim> strain = Mat<Dim>::Zero();
    s.reference_shape[i].setZero();
    if (excess[i] > 0.0) {
      const Mat<Dim> sigma = crack_reference_stress<Dim>(excess[i], broken_bond_direction(mesh, i));  // (46a)
      strain = isotropic_elastic_strain<Dim>(sigma, lambda, mu);                                      // (46b)
      if (s.shape_ok[i]) s.reference_shape[i] = sigma * s.shape_inv[i];
    }
    s.reference_strain_change[i] = first ? Mat<Dim>::Zero() : Mat<Dim>(strain - s.reference_strain[i]);
    s.reference_strain[i] = strain;
  }
}

template void update_crack_reference<2>(const SolidMesh<2>&, const std::vector<double>&, double, double, SolidState<2>&, bool);
template void update_crack_reference<3>(const SolidMesh<3>&, const std::vector<double>&, double, double, SolidState<3>&, bool);
template Vec<2> broken_bond_direction<2>(const SolidMesh<2>&, Index);
template Vec<3> broken_bond_direction<3>(const SolidMesh<3>&, Index);

template void break_bonds<2>(const PointCloud<2>&, const Family&, BondState&, const SolidState<2>&, const FractureParams&,
                             Breakage&);
template void break_bonds<3>(const PointCloud<3>&, const Family&, BondState&, const SolidState<3>&, const FractureParams&,
                             Breakage&);
template bool find_critical_points<2>(const Family&, const BondState&, const SolidState<2>&, double, std::vector<unsigned char>&,
                                      const std::vector<Index>*);
template bool find_critical_points<3>(const Family&, const BondState&, const SolidState<3>&, double, std::vector<unsigned char>&,
                                      const std::vector<Index>*);
template void break_critical_pairs<2>(const PointCloud<2>&, const Family&, BondState&, const SolidState<2>&,
                                      const FractureParams&, Breakage&, const std::vector<Index>*);
template void break_critical_pairs<3>(const PointCloud<3>&, const Family&, BondState&, const SolidState<3>&,
                                      const FractureParams&, Breakage&, const std::vector<Index>*);
template <int Dim>
void add_crack_contact(const SolidMesh<Dim>& mesh, double micromodulus, SolidState<Dim>& s, bool with_energy,
                       const std::vector<Index>* points) {
  const Family& fam = mesh.family;
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const lanes::PointList walked{points, mesh.cloud.size()};
  const Index count = walked.size();
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < count; ++k) {
    const Index i = walked[k];
    Vec<Dim> push = Vec<Dim>::Zero();
    double energy = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      if (!mesh.bonds.broken(b)) continue;
      const Index j = fam.neighbor[b];
      const Vec<Dim> y = X[j] - X[i] + s.displacement[j] - s.displacement[i];
      const double length = 1.0 / fam.inverse_length[b], stretch = (y.norm() - length) * fam.inverse_length[b];
      if (stretch >= 0.0) continue;
      push += V[j] * contact_force_density<Dim>(micromodulus, stretch, y);  // (50)
      energy += 0.5 * V[j] * contact_energy_density(micromodulus, stretch, length);
    }
    s.force[i] += V[i] * push;
    if (with_energy) s.energy_density[i] += energy;
  }
}

template void add_crack_contact<2>(const SolidMesh<2>&, double, SolidState<2>&, bool, const std::vector<Index>*);
template void add_crack_contact<3>(const SolidMesh<3>&, double, SolidState<3>&, bool, const std::vector<Index>*);

template <int Dim>
void update_work_ratio(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, double critical_work) {
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    double most = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b)
      if (mesh.bonds.intact[b]) most = std::max(most, mesh.bonds.work[b]);
    s.work_ratio[i] = most / critical_work;
  }
}

template void update_work_ratio<2>(const SolidMesh<2>&, SolidState<2>&, double);
template void update_work_ratio<3>(const SolidMesh<3>&, SolidState<3>&, double);
template std::vector<Index> apply_precracks<2>(const PointCloud<2>&, const Family&, BondState&, SolidState<2>&,
                                               const std::vector<Precrack>&);
template std::vector<Index> apply_precracks<3>(const PointCloud<3>&, const Family&, BondState&, SolidState<3>&,
                                               const std::vector<Precrack>&);
template void update_damage<2>(const SolidMesh<2>&, SolidState<2>&, const FractureParams&, const std::vector<Index>*);
template void update_damage<3>(const SolidMesh<3>&, SolidState<3>&, const FractureParams&, const std::vector<Index>*);
template void update_crack_width<2>(const SolidMesh<2>&, SolidState<2>&, bool);
template void update_crack_width<3>(const SolidMesh<3>&, SolidState<3>&, bool);

}  // namespace muppm
