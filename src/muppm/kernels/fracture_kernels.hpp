// Fracture update after the solid step (formulation.md §6): breakage by the bond energy criterion,
// damage (47), fractured points, bond apertures (48) and crack width (49); pre-cracks at t = 0.
#pragma once

#include <vector>

#include "muppm/discretization/geometry.hpp"
#include "muppm/kernels/solid_kernels.hpp"

namespace muppm {

struct FractureParams {
  double critical_work = 0.0;     // W_cr (45)
  double critical_damage = 0.35;  // D_cr
  bool normal_opening = false;    // crack width: opening along the crack normal (49'), else (48)-(49)
};

struct Breakage {
  std::vector<Index> points;  // points that lost a bond
  long bonds = 0;             // directed bonds broken
  double released = 0.0;      // sum over the broken pairs of W_ij V_i V_j (J)
  // Per-point scratch, kept between steps so the time loop does not allocate.
  std::vector<int> lost_per_point;
  std::vector<double> released_per_point;
  std::vector<unsigned char> at_critical;  // 1: the point's own work reached W_cr on an intact bond
  void reset() {                           // nothing broken yet (the scratch stays)
    points.clear();
    bonds = 0;
    released = 0.0;
  }
};

// Breaks every intact bond whose work reached W_cr (both ends together: the larger of W_ij and
// W_ji decides, and both endpoints must be allowed to fail). Fills `result` (reusing its storage).
template <int Dim>
void break_bonds(const PointCloud<Dim>& cloud, const Family& family, BondState& bonds, const SolidState<Dim>& s,
                 const FractureParams& params, Breakage& result);
// break_bonds in its two halves (a distributed run shares what the first found before the second):
// the points whose own work reached W_cr on an intact bond (`critical`; with `points`, among those
// only, the others 0), and whether any did; then the pairs with a critical end, from the two ends'
// work (`result.at_critical` holds the critical points).
template <int Dim>
bool find_critical_points(const Family& family, const BondState& bonds, const SolidState<Dim>& s, double critical_work,
                          std::vector<unsigned char>& critical, const std::vector<Index>* points = nullptr);
template <int Dim>
void break_critical_pairs(const PointCloud<Dim>& cloud, const Family& family, BondState& bonds, const SolidState<Dim>& s,
                          const FractureParams& params, Breakage& result, const std::vector<Index>* points = nullptr);

// Breaks the bonds whose segment X_i X_j crosses a pre-crack; returns the points that lost bonds.
// Which of them are fractured follows from their damage (update_damage, D_cr), as anywhere else.
template <int Dim>
std::vector<Index> apply_precracks(const PointCloud<Dim>& cloud, const Family& family, BondState& bonds, SolidState<Dim>& s,
                                   const std::vector<Precrack>& cracks);

// Damage (47) and the fractured flag (damage >= D_cr, never cleared) of every point or, with
// `only`, of the listed points.
template <int Dim>
void update_damage(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, const FractureParams& params,
                   const std::vector<Index>* only = nullptr);

// Crack width (49) at fractured points: the mean opening max(0, U~ . xi / |xi|) (48) of the
// point's broken bonds; with `normal_opening`, the mean of max(0, U~ . n) with n the mean direction
// of the broken bonds (49', formulation.md §6): the jump of the normal displacement. Zero elsewhere.
template <int Dim>
void update_crack_width(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, bool normal_opening);

// The crack pressure's reference state (46a)-(46b) at every point from its excess pressure dp_i
// (PoreFluid::crack_excess) along its broken-bond normal (49'): sigma^r K^-1, eps^r and the change
// of eps^r since the last call (zero at the first).
template <int Dim>
void update_crack_reference(const SolidMesh<Dim>& mesh, const std::vector<double>& excess, double lambda, double mu,
                            SolidState<Dim>& s, bool first);

// The crack's normal at point i (49'): the mean direction of its broken bonds; zero when they cancel.
template <int Dim>
Vec<Dim> broken_bond_direction(const SolidMesh<Dim>& mesh, Index i);

// Contact of closed crack faces (50): adds every compressed broken bond's push to the force of
// both ends (each point sums its own bonds: no races, the same sums at any thread count) and, with
// `with_energy`, its stored energy to their energy densities.
template <int Dim>
void add_crack_contact(const SolidMesh<Dim>& mesh, double micromodulus, SolidState<Dim>& s, bool with_energy,
                       const std::vector<Index>* points = nullptr);

// The largest W_ij / W_cr over each point's intact bonds: how close the point is to breaking.
template <int Dim>
void update_work_ratio(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, double critical_work);

// Whether the segment a -> b crosses the pre-crack (2-D: segments; 3-D: a parallelogram).
template <int Dim>
bool crosses(const Vec<Dim>& a, const Vec<Dim>& b, const Precrack& crack);

}  // namespace muppm
