// Planners by name and from Nav2 plugin mappings; bad names and parameters give one clear error.
#include "planner/planner_factory.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "planner/grid_planners.hpp"
#include "tests/support/helpers.hpp"

namespace ob::planner {
namespace {

using test::errorOf;

TEST(PlannerFactory, EveryNameMakesAPlanner) {
  for (const auto& name : plannerNames()) {
    const auto p = createPlanner(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_EQ(p->name(), name);
  }
}

TEST(PlannerFactory, UnknownNameListsTheKnownOnes) {
  const std::string e = errorOf([] { createPlanner("astar"); });
  EXPECT_NE(e.find("expected one of smac_2d, navfn, rrtstar"), std::string::npos) << e;
  EXPECT_NE(e.find("got \"astar\""), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
}

TEST(PlannerFactory, BadParameterNamesFileLineAndKey) {
  const auto params = YamlParams::fromString("tolerance: 0.2\ncost_travel_multiplier: lots\n", "params.yaml");
  const std::string e = errorOf([&] { createPlanner("smac_2d", params); });
  EXPECT_NE(e.find("params.yaml:2: cost_travel_multiplier: expected"), std::string::npos) << e;
  EXPECT_NE(e.find("lots"), std::string::npos) << e;
}

TEST(PlannerFactory, MisspelledKeyIsRejected) {
  const auto params = YamlParams::fromString("tolerence: 0.2\n", "params.yaml");
  const std::string e = errorOf([&] { createPlanner("navfn", params); });
  EXPECT_NE(e.find("params.yaml:1: tolerence: unknown key"), std::string::npos) << e;
}

TEST(PlannerFactory, OutOfRangeIsRejected) {
  const auto params = YamlParams::fromString("smoother:\n  w_data: 3.0\n", "p.yaml");
  const std::string e = errorOf([&] { createPlanner("smac_2d", params); });
  EXPECT_NE(e.find("p.yaml:2: smoother.w_data"), std::string::npos) << e;
}

TEST(PlannerFactory, Nav2PluginMappingSelectsAndConfiguresThePlanner) {
  const auto yaml = YamlParams::fromString(R"(
planner_server:
  ros__parameters:
    planner_plugins: ["GridBased"]
    GridBased:
      plugin: "nav2_smac_planner/SmacPlanner2D"
      tolerance: 0.25
      cost_travel_multiplier: 2.0
      allow_unknown: false
      max_iterations: 5000
      smoother:
        max_iterations: 500
)",
                                           "nav2_params.yaml");
  const auto mapping = yaml.child("planner_server").child("ros__parameters").child("GridBased");
  const auto p = createPlannerFromPlugin(mapping);
  const auto* smac = dynamic_cast<const SmacPlanner2D*>(p.get());
  ASSERT_NE(smac, nullptr);
  EXPECT_DOUBLE_EQ(smac->config().tolerance, 0.25);
  EXPECT_DOUBLE_EQ(smac->config().cost_travel_multiplier, 2.0);
  EXPECT_FALSE(smac->config().allow_unknown);
  EXPECT_EQ(smac->config().max_iterations, 5000);
  EXPECT_EQ(smac->config().smoother.max_iterations, 500);

  const auto navfn = YamlParams::fromString("plugin: nav2_navfn_planner::NavfnPlanner\nuse_astar: true\n");
  const auto* n = dynamic_cast<const NavfnPlanner*>(createPlannerFromPlugin(navfn).get());
  EXPECT_NE(n, nullptr);
  const auto bad = YamlParams::fromString("plugin: nav2_theta_star_planner/ThetaStarPlanner\n", "x.yaml");
  EXPECT_NE(errorOf([&] { createPlannerFromPlugin(bad); }).find("x.yaml:1: plugin: expected"),
            std::string::npos);
}

TEST(PlannerFactory, DownsamplingIsNotSilentlyIgnored) {
  const auto params = YamlParams::fromString("downsample_costmap: true\n", "p.yaml");
  EXPECT_NE(errorOf([&] { createPlanner("smac_2d", params); }).find("downsample_costmap"), std::string::npos);
}

}  // namespace
}  // namespace ob::planner
