#include <gtest/gtest.h>

#include "muppm/io/case.hpp"
#include "support/test_cases.hpp"

using namespace muppm;

namespace {

std::vector<CaseIssue> issues_of(const std::string& yaml) {
  try {
    read_case_text(yaml, "t.yaml");
  } catch (const CaseError& e) {
    return e.issues();
  }
  return {};
}

bool names(const std::vector<CaseIssue>& issues, const std::string& key) {
  for (const auto& i : issues)
    if (i.key == key) return true;
  return false;
}

}  // namespace

TEST(CaseReader, ReadsBlockAndConvertsModuli) {
  test::Block b;
  Case c = test::block_case(b);
  EXPECT_EQ(c.dim, 2);
  EXPECT_EQ(c.points[0], 10);
  EXPECT_NEAR(c.spacing, 0.005, 1e-15);
  EXPECT_NEAR(c.horizon, 0.015, 1e-15);
  EXPECT_NEAR(c.material.shear, 5e9 / 2.4, 1e-3);
  EXPECT_NEAR(c.material.lambda, 5e9 * 0.2 / (1.2 * 0.6), 1e-3);
  EXPECT_NEAR(c.material.youngs(), 5e9, 1e-3);
  EXPECT_NEAR(c.material.poisson(), 0.2, 1e-12);
  EXPECT_EQ(c.layer_rows(), 3);
}

TEST(CaseReader, DefaultsAreWrittenIntoTheResolvedCase) {
  test::Block b;
  Case c = test::block_case(b);
  EXPECT_EQ(c.resolved["time"]["step"].as<std::string>(), "auto");
  EXPECT_DOUBLE_EQ(c.resolved["material"]["micro_inertia_length"].as<double>(), 0.015 / std::sqrt(6.0));
  EXPECT_EQ(c.resolved["output"]["series_every"].as<long>(), 10);
  // The resolved case reads back to the same case.
  YAML::Emitter out;
  out << c.resolved;
  Case again = read_case_text(out.c_str());
  EXPECT_DOUBLE_EQ(again.material.micro_inertia_length, c.material.micro_inertia_length);
  EXPECT_DOUBLE_EQ(again.horizon, c.horizon);
}

TEST(CaseReader, BulkAndShearModulusAlternative) {
  test::Block b;
  std::string yaml = test::block_yaml(b);
  auto pos = yaml.find("  youngs_modulus");
  yaml.replace(pos, yaml.find("  cosserat_shear") - pos, "  bulk_modulus: 14.2e9\n  shear_modulus: 11.3e9\n");
  Case c = read_case_text(yaml);
  EXPECT_NEAR(c.material.bulk_3d(), 14.2e9, 1.0);
  EXPECT_NEAR(c.material.shear, 11.3e9, 1.0);
}

TEST(CaseReader, PointCountsGiveTheSpacing) {
  test::Block b;
  std::string yaml = test::block_yaml(b);
  yaml.replace(yaml.find("spacing: 0.005"), 14, "points: [10, 10]");
  Case c = read_case_text(yaml);
  EXPECT_NEAR(c.spacing, 0.005, 1e-15);
}

TEST(CaseReader, ReportsEveryErrorWithLineAndKey) {
  test::Block b;
  b.rho_s = -1.0;
  b.factor = 0.5;
  b.extra = "boundaries:\n  - face: top\n    tracton: {y: 1}\n";
  std::string yaml = test::block_yaml(b);
  yaml.replace(yaml.find("poissons_ratio"), 14, "poisson_ratio");
  auto issues = issues_of(yaml);
  EXPECT_TRUE(names(issues, "material.solid_density"));
  EXPECT_TRUE(names(issues, "horizon"));
  EXPECT_TRUE(names(issues, "material.poisson_ratio"));   // unknown key (typo)
  EXPECT_TRUE(names(issues, "boundaries[0].tracton"));    // unknown key (typo)
  EXPECT_TRUE(names(issues, "material.poissons_ratio"));  // then missing
  for (const auto& i : issues) EXPECT_GT(i.line, 0) << i.key;
  // The density error points at the density line.
  for (const auto& i : issues)
    if (i.key == "material.solid_density") {
      EXPECT_EQ(i.line, 12);
    }
}

TEST(CaseReader, MissingModulusAndSections) {
  auto issues = issues_of("dimension: 2\nhorizon: 0.1\n");
  EXPECT_TRUE(names(issues, "material"));
  EXPECT_TRUE(names(issues, "time"));
  EXPECT_TRUE(names(issues, "domain.box"));
}

TEST(CaseReader, MalformedYamlIsAnError) {
  auto issues = issues_of("dimension: 2\ndomain: {box: [1, 2\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "(syntax)");
  EXPECT_GT(issues[0].line, 0);
}

TEST(CaseReader, SpacingMustDivideTheBox) {
  test::Block b;
  std::string yaml = test::block_yaml(b);
  yaml.replace(yaml.find("spacing: 0.005"), 14, "spacing: 0.007");
  EXPECT_TRUE(names(issues_of(yaml), "domain.spacing"));
}

TEST(CaseReader, BoundaryLoadsAndTimeFunctions) {
  test::Block b;
  b.extra = R"(boundaries:
  - face: top
    traction: {y: {function: ramp_hold, value: 1.0e6, ramp_time: 1.0e-4}}
  - face: left
    displacement: {x: 0.0}
    velocity: {y: {function: table, points: [[0, 0], [1, 2]]}}
)";
  Case c = test::block_case(b);
  ASSERT_EQ(c.boundaries.size(), 2u);
  EXPECT_EQ(c.boundaries[0].face.axis, 1);
  EXPECT_EQ(c.boundaries[0].face.side, 1);
  EXPECT_DOUBLE_EQ(c.boundaries[0].loads[0].function->value(5e-5), 5e5);
  EXPECT_EQ(c.boundaries[1].loads.size(), 2u);
  EXPECT_DOUBLE_EQ(c.boundaries[1].loads[1].function->value(0.25), 0.5);
}

TEST(CaseReader, DuplicateFaceAndDoubleComponentAreErrors) {
  test::Block b;
  b.extra = R"(boundaries:
  - face: top
    traction: {y: 1}
    displacement: {y: 0}
  - face: top
    traction: {x: 1}
  - face: up
    traction: {x: 1}
)";
  std::string yaml = test::block_yaml(b);
  auto issues = issues_of(yaml);
  EXPECT_TRUE(names(issues, "boundaries[0].displacement.y"));
  EXPECT_TRUE(names(issues, "boundaries[1].face"));
  EXPECT_TRUE(names(issues, "boundaries[2].face"));
}

TEST(CaseReader, UnknownTimeFunctionAndOutputField) {
  test::Block b;
  b.extra = "boundaries:\n  - face: top\n    traction: {y: {function: wiggle}}\n";
  std::string yaml = test::block_yaml(b);
  yaml.replace(yaml.find("output: {every: 1000000}"), 24, "output: {every: 10, fields: [displacment]}");
  auto issues = issues_of(yaml);
  EXPECT_TRUE(names(issues, "boundaries[0].traction.y.function"));
  EXPECT_TRUE(names(issues, "output.fields"));
}

namespace {

std::string reason_for(const std::vector<CaseIssue>& issues, const std::string& key) {
  for (const auto& i : issues)
    if (i.key == key) return i.reason;
  return "";
}

}  // namespace

TEST(CaseReader, UnknownMaterialModelListsTheModels) {
  test::Block b;
  b.material_extra = "  model: micropolar_elastc";
  const std::string reason = reason_for(issues_of(test::block_yaml(b)), "material.model");
  EXPECT_NE(reason.find("unknown material model 'micropolar_elastc'"), std::string::npos) << reason;
  EXPECT_NE(reason.find("micropolar_elastic"), std::string::npos) << "the known models are not listed: " << reason;
}

TEST(CaseReader, AFractionGetsItsDecimalValue) {
  test::Block b;
  b.material_extra = "  micro_inertia_length: 1/3";
  const std::string reason = reason_for(issues_of(test::block_yaml(b)), "material.micro_inertia_length");
  EXPECT_NE(reason.find("fraction '1/3'"), std::string::npos) << reason;
  EXPECT_NE(reason.find("0.3333333333"), std::string::npos) << reason;
  b.material_extra = "  micro_inertia_length: 5 mm";
  EXPECT_NE(reason_for(issues_of(test::block_yaml(b)), "material.micro_inertia_length").find("SI units"), std::string::npos);
}
