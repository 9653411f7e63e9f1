// sim/world_budget: the size of a world counted from its config before it is built. The counts
// must be those Scene::build makes (else the bound guards something else), and a world too large
// is refused with one line naming its heaviest part (shipped scenarios: tests/runner/scenario_test).
#include "sim/world_budget.hpp"

#include <gtest/gtest.h>

#include "sim/scenario_sections.hpp"
#include "sim/scene.hpp"
#include "tests/sim/test_worlds.hpp"
#include "tests/support/helpers.hpp"

namespace ob::sim {
namespace {

WorldBudget built(const WorldConfig& w) {
  const Scene s = Scene::build(w, 7);
  WorldBudget b;
  for (const SceneObject& o : s.objects()) {
    ++b.objects;
    b.vertices += o.mesh.vertexCount();
    b.triangles += o.mesh.triangleCount();
  }
  return b;
}

TEST(WorldBudget, CountsWhatSceneBuildMakes) {
  WorldConfig w = test::emptyWorld(40, 30);
  w.rows.count = 3;
  w.rows.trees_per_row = 5;
  w.rows.jitter = 0;
  w.patches.push_back(test::grass(10, 10, 14, 13, 50, 0.4, 0.1));
  PatchConfig bush = test::grass(20, 10, 24, 14, 0.5, 0.9, 0.2);
  bush.kind = PatchKind::kBush;
  w.patches.push_back(bush);
  w.obstacles = {test::rock(30, 5, 0.4, 0.3, 0.2), test::post(31, 5, 0.05, 1.2),
                 test::crate(33, 5, 0.6, 0.4, 0.35)};
  ObstacleConfig branches = test::post(0, 0, 0.06, 1.5);
  branches.kind = ObstacleKind::kBranch;
  branches.count = 4;
  branches.region_min = {30, 20};
  branches.region_max = {35, 25};
  w.obstacles.push_back(branches);
  const WorldBudget est = estimateWorld(w), real = built(w);
  EXPECT_EQ(est.objects, real.objects);
  EXPECT_EQ(est.vertices, real.vertices);
  EXPECT_EQ(est.triangles, real.triangles);
}

TEST(WorldBudget, CountsARoughGroundsGrid) {
  WorldConfig w = test::emptyWorld(12, 8);
  w.ground.roughness.std = 0.02;
  w.ground.roughness.correlation_length = 2.0;
  w.ground.roughness.resolution = 0.25;
  const WorldBudget est = estimateWorld(w), real = built(w);
  EXPECT_EQ(est.vertices, real.vertices);
  EXPECT_EQ(est.triangles, real.triangles);
}

TEST(WorldBudget, RefusesAThousandRowsOfFourHundredTreesNamingTheRows) {
  const auto root = YamlParams::fromString(
      "world:\n  ground: {size: [1600, 1600]}\n  rows: {count: 1000, trees_per_row: 400, row_spacing: 1.5, "
      "tree_spacing: 1.0}\n",
      "big.yaml");
  const std::string e = test::errorOf([&] { readSimScenario(root); });
  EXPECT_EQ(e.rfind("big.yaml:3: world.rows: expected a world of at most 4.0 GiB (estimated before building "
                    "it), got about ",
                    0),
            0u)
      << e;
  EXPECT_NE(e.find("800001 objects"), std::string::npos) << e;
}

TEST(WorldBudget, RefusesTooManyBladesBeforeTheBuild) {
  const auto root = YamlParams::fromString(
      "world:\n  ground: {size: [100, 100]}\n  patches:\n"
      "    - {kind: grass, rectangle: {min: [1, 1], max: [99, 99]}, density: 1000}\n",
      "g.yaml");
  EXPECT_EQ(
      test::errorOf([&] { readSimScenario(root); }),
      "g.yaml:4: world.patches[0]: expected at most 5000000 blades in the world, got 9604000 (lower density "
      "or area)");
}

}  // namespace
}  // namespace ob::sim
