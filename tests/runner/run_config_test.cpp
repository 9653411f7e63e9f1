#include "runner/run_config.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "pipeline/costmap/traversability_layer.hpp"
#include "records/results.hpp"

namespace ob::runner {
namespace {

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

// yaml-cpp handles share their nodes: assigning through one changes the document it came from.
// Building a run's configuration must leave the scenario as it was, so that the next variant of
// the same Scenario (one `run` without --variant) gets the configuration a fresh load would give.
TEST(RunConfig, BuildingARunLeavesTheScenarioAsItWas) {
  const std::string file = "scenarios/default/low_sun_shadows.yaml";  // pipeline: with a model
  const Scenario s = Scenario::load(file);
  ASSERT_EQ(s.variants().size(), 2U);
  const std::string before = s.resolvedYaml(0, s.variants()[1]);
  const std::string hash = s.hash();
  const RunConfig first = buildRunConfig(s, 0, s.variants()[0]);
  const RunConfig second = buildRunConfig(s, 0, s.variants()[1]);
  EXPECT_EQ(s.resolvedYaml(0, s.variants()[1]), before);
  EXPECT_EQ(s.hash(), hash);
  const Scenario fresh_scenario = Scenario::load(file);
  const RunConfig fresh = buildRunConfig(fresh_scenario, 0, fresh_scenario.variants()[1]);
  EXPECT_EQ(emit(second.nav2.doc), emit(fresh.nav2.doc));
  EXPECT_EQ(emit(second.resolved), emit(fresh.resolved));
  // The scenario's pipeline section lands in the perception parameters, its model made absolute
  // against the scenario file (not the params file).
  const YAML::Node perception = second.nav2.doc["perception"]["ros__parameters"];
  EXPECT_EQ(perception["segmenter"].as<std::string>(), "forest");
  const std::filesystem::path model(perception["model"].as<std::string>());
  EXPECT_TRUE(model.is_absolute()) << model;
  EXPECT_EQ(model, std::filesystem::absolute("assets/models/forest_orchard.yml").lexically_normal());
  EXPECT_FALSE(second.resolved["pipeline"]["ros__parameters"]) << emit(second.resolved["pipeline"]);
}

// A variant's clearing_policy (records::ClearingPolicy) is written into the Nav2 params and read
// by the layer (costmap::ClearingPolicy): the two enums must name the same policies.
TEST(RunConfig, TheRecordsAndTheLayerKnowTheSameClearingPolicies) {
  std::vector<std::string> layer;
  for (const auto p : costmap::kClearingPolicies) layer.emplace_back(costmap::toString(p));
  EXPECT_EQ(records::clearingPolicyNames(), layer);
}

}  // namespace
}  // namespace ob::runner
