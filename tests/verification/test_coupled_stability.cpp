// Stability of the coupled step (formulation.md §8, "Stability of the coupled step"). For a
// saturated, linear-elastic patch without loads one whole step of the code is a linear map of
// the state it carries from step to step: u, v, theta, omega of every point that is not a mirror,
// and p and the volumetric strain the fluid step remembers (V-dot is measured against it) of
// every point whose pressure is not prescribed. Its amplification matrix is assembled column by
// column from the code's own step; the step is stable when no eigenvalue lies outside the unit
// circle (the skeleton's modes lie on it: velocity Verlet is symplectic). The patch has symmetry
// layers (or free sides), a symmetry base and a drained top, as V8's column has.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>

#include "muppm/loads/symmetry.hpp"
#include "muppm/solvers/simulation.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

struct Patch {
  int width = 6, height = 8;
  std::string order = "solid_first", bulk = "explicit";
  bool symmetry_sides = true;
  double step_factor = 0.0;                      // > 0: time.step = factor x the stable limit (override); else automatic
  std::string top = "{face: top, pressure: 0}";  // the drained top face (formulation.md §7)
  std::string water = "bulk_modulus: 2.2e9";
  std::string permeability = "2.7e-13";
};

test::Block patch_block(const Patch& p) {
  test::Block b;
  b.nx = p.width;
  b.ny = p.height;
  b.dx = 0.05 / 6;
  b.mu_c = 0.0;
  b.extra = "fluid:\n  water: {density: 1000, viscosity: 1.0e-3, " + p.water + "}\n  permeability: " + p.permeability +
            "\n"
            "  retention: {model: saturated}\n  order: " +
            p.order + "\n  bulk_flow: " + p.bulk +
            "\n"
            "boundaries:\n  - {face: bottom, symmetry: true}\n  - " +
            p.top + "\n";
  if (p.symmetry_sides) b.extra += "  - {face: left, symmetry: true}\n  - {face: right, symmetry: true}\n";
  return b;
}

Case patch_case(const Patch& p) {
  test::Block b = patch_block(p);
  if (p.step_factor > 0.0) {
    const double limit = Simulation<2>(test::block_case(b)).stable_step().value();
    const double step = p.step_factor * limit;
    b.end = 1000.0 * step;  // a whole number of steps: the step is not evened
    b.time_extra = fmt::format(", step: {:.17g}, override_stable_limit: true", step);
  }
  return test::block_case(b);
}

// The state a step carries, scaled to comparable sizes (a strain of 1e-3 in every entry) so that
// the eigenvalues of the non-symmetric matrix are well computed.
class StepMap {
 public:
  explicit StepMap(const Case& c) : sim_(c) {
    const auto& cloud = sim_.cloud();
    std::vector<unsigned char> mirror(cloud.size(), 0);
    for (const auto& m : cloud.mirrors) mirror[m.point] = 1;
    for (Index i = 0; i < cloud.size(); ++i) {
      if (mirror[i]) continue;
      moving_.push_back(i);
      if (!sim_.fluid()->state().prescribed[i]) draining_.push_back(i);
    }
    const double dx = c.spacing, dt = sim_.dt(), strain = 1e-3;
    const double modulus = c.material.p_wave_modulus() + c.fluid.water.bulk_modulus / c.material.porosity;
    scale_ = {strain * dx, strain * dx / dt, strain, strain / dt, strain * modulus, strain};
  }
  int size() const { return static_cast<int>(6 * moving_.size() + 2 * draining_.size()); }
  double dt() const { return sim_.dt(); }

  Eigen::MatrixXd matrix() {
    const int n = size();
    Eigen::MatrixXd A(n, n);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < n; ++k) {
      x[k] = 1.0;
      load(x);
      x[k] = 0.0;
      sim_.step(false);
      A.col(k) = read();
    }
    return A;
  }

 private:
  // Entries: per moving point u (2), v (2), theta, omega; then per draining point p, tr eps.
  void load(const Eigen::VectorXd& x) {
    auto& s = sim_.state();
    auto& f = sim_.fluid()->state();
    for (auto* a : {&s.displacement, &s.velocity}) std::fill(a->begin(), a->end(), Vec<2>::Zero());
    for (auto* a : {&s.micro_rotation, &s.angular_velocity}) std::fill(a->begin(), a->end(), Rot<2>::Zero());
    std::fill(f.pressure.begin(), f.pressure.end(), 0.0);
    std::fill(f.volumetric_strain.begin(), f.volumetric_strain.end(), 0.0);
    int k = 0;
    for (Index i : moving_) {
      s.displacement[i] = scale_[0] * Vec<2>(x[k], x[k + 1]);
      s.velocity[i] = scale_[1] * Vec<2>(x[k + 2], x[k + 3]);
      s.micro_rotation[i][0] = scale_[2] * x[k + 4];
      s.angular_velocity[i][0] = scale_[3] * x[k + 5];
      k += 6;
    }
    for (Index i : draining_) {
      f.pressure[i] = scale_[4] * x[k];
      f.volumetric_strain[i] = scale_[5] * x[k + 1];
      k += 2;
    }
    const auto& mirrors = sim_.cloud().mirrors;
    mirror_layers<2>(mirrors, s.displacement, s.micro_rotation);
    mirror_layers<2>(mirrors, s.velocity, s.angular_velocity);
    sim_.fluid()->apply_images(sim_.time());  // every layer's pressure from the body's
    sim_.refresh(false);                      // the accelerations of this state, as the last step left them
  }
  Eigen::VectorXd read() const {
    const auto& s = sim_.state();
    const auto& f = sim_.fluid()->state();
    Eigen::VectorXd y(size());
    int k = 0;
    for (Index i : moving_) {
      y.segment<2>(k) = s.displacement[i] / scale_[0];
      y.segment<2>(k + 2) = s.velocity[i] / scale_[1];
      y[k + 4] = s.micro_rotation[i][0] / scale_[2];
      y[k + 5] = s.angular_velocity[i][0] / scale_[3];
      k += 6;
    }
    for (Index i : draining_) {
      y[k] = f.pressure[i] / scale_[4];
      y[k + 1] = f.volumetric_strain[i] / scale_[5];
      k += 2;
    }
    return y;
  }

  Simulation<2> sim_;
  std::vector<Index> moving_, draining_;
  std::array<double, 6> scale_{};
};

double spectral_radius(const Patch& p) {
  StepMap map(patch_case(p));
  Eigen::EigenSolver<Eigen::MatrixXd> eig(map.matrix(), false);
  return eig.eigenvalues().cwiseAbs().maxCoeff();
}

constexpr double unit_circle = 1.0 + 1e-7;  // round-off of the eigenvalues of the symplectic modes

// The largest stable step as a multiple of the skeleton's stable limit (bisection on the
// spectral radius), to set against the automatic step (time.safety x the limit).
double critical_step_factor(Patch p) {
  double stable = 0.5, unstable = 4.0;
  for (int k = 0; k < 9; ++k) {
    p.step_factor = 0.5 * (stable + unstable);
    (spectral_radius(p) <= unit_circle ? stable : unstable) = p.step_factor;
  }
  return stable;
}

std::string describe(const Patch& p) {
  return fmt::format("{} x {}, {}, {} bulk, {} sides, top {}", p.width, p.height, p.order, p.bulk,
                     p.symmetry_sides ? "symmetry" : "free", p.top);
}

void expect_stable_at_the_automatic_step(const Patch& p) {
  const double radius = spectral_radius(p);
  std::printf("%s: spectral radius %.12f at the automatic step\n", describe(p).c_str(), radius);
  EXPECT_LE(radius, unit_circle) << describe(p);
}

}  // namespace

TEST(CoupledStability, SolidFirstIsStableWithSymmetrySides) {
  for (int width : {3, 6})
    for (const char* bulk : {"explicit", "implicit"}) expect_stable_at_the_automatic_step({width, 8, "solid_first", bulk, true});
}

TEST(CoupledStability, FluidFirstIsStableWithSymmetrySides) {
  for (int width : {3, 6})
    for (const char* bulk : {"explicit", "implicit"}) expect_stable_at_the_automatic_step({width, 8, "fluid_first", bulk, true});
}

TEST(CoupledStability, BothOrdersAreStableWithFreeSides) {
  for (const char* order : {"solid_first", "fluid_first"})
    for (const char* bulk : {"explicit", "implicit"}) expect_stable_at_the_automatic_step({6, 8, order, bulk, false});
}

// The automatic step (safety 0.8 of the skeleton's limit with the undrained modulus) is below the
// coupled step's true limit, with the margin the solid's bound has (StableStep.*: 0.48-0.58).
TEST(CoupledStability, AutomaticStepIsBelowTheTrueLimit) {
  for (const char* order : {"solid_first", "fluid_first"}) {
    Patch p{6, 8, order, "explicit", true};
    const double critical = critical_step_factor(p);
    std::printf("%s: largest stable step %.3f x the skeleton's stable limit (automatic: 0.8)\n", describe(p).c_str(), critical);
    EXPECT_GT(critical, 0.8) << describe(p);
  }
}

// Every kind of face (formulation.md §7): drained and free of load (its layer has no skeleton),
// drained and loaded (a skeleton layer whose pore force is the face's value), impermeable and
// loaded (its layer mirrors the water and has no pore force), a drained reflected roller (a
// moving mirror for the skeleton, the pressure reflected odd), an impermeable reflected roller (a
// mirror for skeleton and water), and the layer method for the drained faces. A pore force that followed the reflected pressure
// of a loaded drained face made V8 blow up at 0.04 s; a drained reflected roller whose layer pushed with the face's pressure
// while its skeleton mirrored the body's, 1 + 9e-6 (it pushes with its image's).
TEST(CoupledStability, EveryFaceKindIsStable) {
  for (const char* top :
       {"{face: top, pressure: 0}", "{face: top, traction: {y: 0}, pressure: 0}", "{face: top, traction: {y: 0}}",
        "{face: top, displacement: {y: 0}, pressure: 0}", "{face: top, displacement: {y: 0}}",
        "{face: top, pressure: 0, method: layer}", "{face: top, traction: {y: 0}, pressure: 0, method: layer}"})
    for (const char* order : {"solid_first", "fluid_first"})
      for (const char* bulk : {"explicit", "implicit"}) {
        Patch p{6, 8, order, bulk, true};
        p.top = top;
        expect_stable_at_the_automatic_step(p);
      }
}
