// Solid models with history (physics/solid_model.hpp): a law declares per-point history variables,
// the solver stores them, commits them at each step's end and checkpoints them. The model here,
// registered by this test as a new law would be, remembers the largest volumetric strain each point
// has seen and softens by it: sigma = (1 - 0.5 min(1, h / h_ref)) sigma_elastic, h = max |tr eps|.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "muppm/core/archive.hpp"
#include "muppm/io/node_reader.hpp"
#include "muppm/io/snapshot.hpp"
#include "muppm/solvers/simulation.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

template <int Dim>
class RememberingModel final : public SolidModel<Dim> {
 public:
  explicit RememberingModel(const MaterialSpec& s)
      : elastic_(make_solid_model<Dim>(elastic_spec(s))), reference_(s.parameters.at("reference_strain")) {}
  void stress(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0, Mat<Dim>& sigma,
              RotMat<Dim>& couple) const override {
    elastic_->stress(eps, kappa, sigma0, sigma, couple);
  }
  double energy_density(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0) const override {
    return elastic_->energy_density(eps, kappa, sigma0);
  }
  double out_of_plane_stress(const Mat<Dim>& eps, double sigma0_zz) const override {
    return elastic_->out_of_plane_stress(eps, sigma0_zz);
  }
  int history_count() const override { return 1; }
  void stress_with_history(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0, const double* history,
                           double* updated, Mat<Dim>& sigma, RotMat<Dim>& couple) const override {
    updated[0] = std::max(history[0], std::abs(eps.trace()));
    stress(eps, kappa, sigma0, sigma, couple);
    sigma *= 1.0 - 0.5 * std::min(1.0, updated[0] / reference_);
  }

 private:
  static MaterialSpec elastic_spec(MaterialSpec s) {
    s.model = "micropolar_elastic";
    return s;
  }
  std::unique_ptr<SolidModel<Dim>> elastic_;  // the law it softens
  double reference_;
};

const bool registered = register_solid_model(
    "test_remembering",
    SolidModelEntry{[](NodeReader& r, MaterialSpec& m) { m.parameters["reference_strain"] = r.number("reference_strain", 1e-4); },
                    [](const MaterialSpec& s) { return std::make_unique<RememberingModel<2>>(s); },
                    [](const MaterialSpec& s) { return std::make_unique<RememberingModel<3>>(s); }});

// A plate pulled up to 2 MPa at 20 us and let go by 40 us (the bottom held), 80 us in all.
test::Block pulled_plate(const std::string& model) {
  test::Block b;
  b.nx = 20;
  b.ny = 10;
  b.end = 8e-5;
  b.material_extra = "  model: " + model + "\n" + (model == "test_remembering" ? "  reference_strain: 1.0e-4\n" : "");
  b.extra =
      "boundaries:\n  - {face: top, traction: {y: {function: table, points: [[0, 0], [2.0e-5, 2.0e6], [4.0e-5, 0]]}}}\n"
      "  - {face: bottom, displacement: {x: 0, y: 0}}\n";
  return b;
}

}  // namespace

TEST(SolidHistory, TheElasticModelKeepsNone) {
  Simulation<2> sim(test::block_case(pulled_plate("micropolar_elastic")));
  EXPECT_EQ(sim.model().history_count(), 0);
  EXPECT_TRUE(sim.state().history.empty());
}

// The history is the largest |tr eps| the point has seen at the end of a step: at least today's,
// and after the plate is let go well above it; and it changes the response (the plate softens).
TEST(SolidHistory, IsStoredCommittedAndActs) {
  ASSERT_TRUE(registered);
  Simulation<2> sim(test::block_case(pulled_plate("test_remembering")));
  Simulation<2> elastic(test::block_case(pulled_plate("micropolar_elastic")));
  ASSERT_EQ(sim.state().history.size(), static_cast<std::size_t>(sim.cloud().size()));
  std::vector<double> largest(sim.cloud().size(), 0.0);
  for (long k = 0; k < sim.total_steps(); ++k) {
    sim.step(false), elastic.step(false);
    for (Index i = 0; i < sim.cloud().size(); ++i)
      if (sim.state().shape_ok[i]) largest[i] = std::max(largest[i], std::abs(sim.state().strain[i].trace()));
  }
  double most = 0.0, now = 0.0, difference = 0.0, moved = 0.0;
  for (Index i = 0; i < sim.cloud().size(); ++i) {
    if (!sim.cloud().in_body(i)) continue;
    EXPECT_DOUBLE_EQ(sim.state().history[i], largest[i]) << "point " << i;
    most = std::max(most, sim.state().history[i]);
    now = std::max(now, std::abs(sim.state().strain[i].trace()));
    difference = std::max(difference, (sim.state().displacement[i] - elastic.state().displacement[i]).norm());
    moved = std::max(moved, elastic.state().displacement[i].norm());
  }
  std::printf("largest |tr eps| seen %.3g, now %.3g; displacement differs from the elastic plate's by %.3g of its %.3g m\n", most,
              now, difference / moved, moved);
  EXPECT_GT(most, 1e-5);
  EXPECT_GT(difference, 0.05 * moved);  // the softened plate moves otherwise
}

// A run checkpointed halfway (the archive of Simulation) and restored into a new solver goes
// on exactly as the uninterrupted one: the history is part of the state.
TEST(SolidHistory, RestartsExactly) {
  const Case c = test::block_case(pulled_plate("test_remembering"));
  Simulation<2> whole(c), first(c), second(c);
  const long half = whole.total_steps() / 2;
  for (long k = 0; k < whole.total_steps(); ++k) whole.step(false);
  for (long k = 0; k < half; ++k) first.step(false);
  ArchiveWriter w;
  first.checkpoint(w);
  ArchiveReader r(w.bytes(), "test");
  second.checkpoint(r);
  EXPECT_TRUE(r.done());
  for (long k = half; k < whole.total_steps(); ++k) second.step(false);
  EXPECT_EQ(second.state().history, whole.state().history);
  for (Index i = 0; i < whole.cloud().size(); ++i) EXPECT_EQ(second.state().displacement[i], whole.state().displacement[i]);
}

// The history is a snapshot field of a law that keeps it (its count of components per point), and
// an error naming output.fields for a law that keeps none.
TEST(SolidHistory, IsASnapshotFieldOfALawThatKeepsIt) {
  ASSERT_TRUE(registered);
  const auto asking_for_history = [](const std::string& model) {
    std::string text = test::block_yaml(pulled_plate(model));
    const std::string plain = "output: {every: 1000000}";
    text.replace(text.find(plain), plain.size(), "output: {every: 1000000, fields: [history]}");
    return text;
  };
  Simulation<2> sim(read_case_text(asking_for_history("test_remembering"), "remembering.yaml"));
  EXPECT_EQ(sim.spec().output.fields, std::vector<std::string>{"history"});
  for (long k = 0; k < sim.total_steps() / 2; ++k) sim.step(false);
  const std::string vtu = vtu_document(snapshot_points(sim.cloud(), sim.state(), sim.model(), sim.spec().output.fields));
  EXPECT_NE(vtu.find("Name=\"history\" NumberOfComponents=\"1\""), std::string::npos);
  // A distributed run's piece: the listed points' rows of the whole snapshot.
  std::vector<Index> some;
  for (Index i = 1; i < sim.cloud().size(); i += 3) some.push_back(i);
  const PointData whole = snapshot_points(sim.cloud(), sim.state(), sim.model(), sim.spec().output.fields);
  EXPECT_EQ(vtu_document(snapshot_points<2>(sim.cloud(), sim.state(), sim.model(), sim.spec().output.fields, nullptr, &some)),
            vtu_document(whole.rows(some)));
  try {
    read_case_text(asking_for_history("micropolar_elastic"), "elastic.yaml");
    FAIL() << "an elastic case asking for history was accepted";
  } catch (const CaseError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_EQ(e.issues()[0].key, "output.fields");
    EXPECT_NE(e.issues()[0].reason.find("keeps none"), std::string::npos) << e.issues()[0].reason;
  }
}
