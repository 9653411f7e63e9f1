#include "runner/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "runner/suite.hpp"
#include "sim/scenario_sections.hpp"
#include "sim/world_budget.hpp"
#include "tests/support/helpers.hpp"

namespace ob::runner {
namespace {
namespace fs = std::filesystem;

const std::string kDir = "tests/runner/fixtures/";

using test::errorOf;

TEST(Scenario, IncludeMergesMapsAndReplacesScalars) {
  const auto s = Scenario::load(kDir + "suite_a/crossing.yaml");
  EXPECT_EQ(s.name(), "crossing");
  EXPECT_EQ(s.mode(), Mode::kClosedLoop);
  EXPECT_EQ(s.seeds(), (std::vector<std::uint64_t>{0, 1}));  // from the base
  const auto p = s.params();
  EXPECT_EQ(p.child("world").child("rows").get<int>("count", 0), 3);                // overridden
  EXPECT_DOUBLE_EQ(p.child("world").child("rows").get<double>("spacing", 0), 5.0);  // kept from base
  EXPECT_DOUBLE_EQ(p.child("planner").get<double>("tolerance", 0), 0.25);
  EXPECT_EQ(p.child("planner").get<std::string>("name", ""), "smac2d");
  EXPECT_FALSE(p.has("include"));
}

TEST(Scenario, KeysAreAttributedToTheFileThatSetThem) {
  const auto s = Scenario::load(kDir + "suite_a/crossing.yaml");
  const auto p = s.params();
  EXPECT_EQ(p.fileOf("world.rows.count"), kDir + "suite_a/crossing.yaml");
  EXPECT_EQ(p.fileOf("world.rows.spacing"), kDir + "suite_a/_base.yaml");
  EXPECT_EQ(p.fileOf("costmap"), kDir + "suite_a/_base.yaml");
  // Relative paths resolve against the file that declared them.
  EXPECT_EQ(s.resolvePath("costmap", "../params/base_params.yaml"), kDir + "params/base_params.yaml");
  EXPECT_EQ(errorOf([&] { p.child("world").child("rows").get<int>("spacing", 0); }),
            kDir + "suite_a/_base.yaml:6: world.rows.spacing: expected an integer, got \"5.0\"");
}

TEST(Scenario, VariantsAndResolvedDocument) {
  const auto s = Scenario::load(kDir + "suite_a/crossing.yaml");
  ASSERT_EQ(s.variants().size(), 3U);
  EXPECT_FALSE(s.variants()[0].layer);
  EXPECT_TRUE(s.variants()[1].layer);
  const auto& respect = s.variant("respect");
  EXPECT_EQ(respect.clearing_policy, records::ClearingPolicy::kRespectObstacles);
  const auto resolved = s.resolve(5, respect);
  ASSERT_EQ(resolved["seeds"].size(), 1U);
  EXPECT_EQ(resolved["seeds"][0].as<int>(), 5);
  ASSERT_EQ(resolved["variants"].size(), 1U);
  EXPECT_EQ(resolved["variants"][0]["name"].as<std::string>(), "respect");
  EXPECT_EQ(resolved["variants"][0]["clearing_policy"].as<std::string>(), "respect_obstacles");
  EXPECT_FALSE(resolved["variants"][0]["set"]);  // already merged in
  EXPECT_EQ(resolved["planner"]["name"].as<std::string>(), "navfn");
  EXPECT_DOUBLE_EQ(resolved["planner"]["tolerance"].as<double>(), 0.25);
  // The override is attributed to the file that defines the variant, the rest as before.
  const auto rp = s.paramsOf(resolved, respect);
  EXPECT_EQ(rp.fileOf("planner.name"), kDir + "suite_a/crossing.yaml");
  EXPECT_EQ(rp.fileOf("costmap"), kDir + "suite_a/_base.yaml");
  // The variant's override does not leak into the scenario itself.
  EXPECT_EQ(s.params().child("planner").get<std::string>("name", ""), "smac2d");
  EXPECT_NE(s.resolvedYaml(5, respect), s.resolvedYaml(6, respect));
  EXPECT_EQ(
      errorOf([&] { s.variant("nope"); }),
      kDir +
          "suite_a/crossing.yaml: variant \"nope\" not found (scenario has: layer_off, layer_on, respect)");
}

TEST(Scenario, VariantWithoutSetKeepsTheWholeDocument) {
  const auto s = Scenario::load(kDir + "suite_a/crossing.yaml");
  const auto resolved = s.resolve(0, s.variant("layer_off"));
  EXPECT_EQ(resolved["planner"]["name"].as<std::string>(), "smac2d");
  EXPECT_EQ(resolved["world"]["rows"]["count"].as<int>(), 3);
  EXPECT_FALSE(resolved["variants"][0]["layer"].as<bool>());
}

TEST(Scenario, TheResolvedScenarioRunsAgainFromAnywhere) {
  const auto s = Scenario::load(kDir + "suite_a/crossing.yaml");
  const auto& respect = s.variant("respect");
  const std::string text = s.resolvedYaml(5, respect);
  const auto resolved = YAML::Load(text);
  const std::filesystem::path costmap(resolved["costmap"].as<std::string>());
  EXPECT_TRUE(costmap.is_absolute());
  EXPECT_EQ(costmap, std::filesystem::absolute(kDir + "params/base_params.yaml").lexically_normal());

  const auto dir = std::filesystem::temp_directory_path() / "ob_resolved_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "scenario.yaml").string();
  { std::ofstream(file) << text; }
  // Resolving changes nothing in the scenario itself (yaml-cpp nodes share their data).
  EXPECT_EQ(s.params().get<std::string>("costmap", ""), "../params/base_params.yaml");
  EXPECT_EQ(s.hash(), Scenario::load(kDir + "suite_a/crossing.yaml").hash());
  const auto again = Scenario::load(file);
  EXPECT_EQ(again.seeds(), (std::vector<std::uint64_t>{5}));
  ASSERT_EQ(again.variants().size(), 1U);
  EXPECT_EQ(again.resolvedYaml(5, again.variant("respect")), text);  // a fixed point
  std::filesystem::remove_all(dir);
}

TEST(Scenario, DefaultVariantsAreLayerOffAndOn) {
  const auto s = Scenario::load(kDir + "suite_a/weeds.yaml");
  ASSERT_EQ(s.variants().size(), 2U);
  EXPECT_EQ(s.variants()[0].name, "layer_off");
  EXPECT_FALSE(s.variants()[0].layer);
  EXPECT_EQ(s.variants()[1].name, "layer_on");
  EXPECT_EQ(s.seeds(), (std::vector<std::uint64_t>{7, 9, 11}));
}

TEST(Scenario, HashFollowsContent) {
  const auto a = Scenario::load(kDir + "suite_a/crossing.yaml");
  const auto b = Scenario::load(kDir + "suite_a/crossing.yaml");
  const auto c = Scenario::load(kDir + "suite_a/weeds.yaml");
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_NE(a.hash(), c.hash());
  EXPECT_EQ(a.hash().size(), 16U);
}

TEST(Scenario, HashFollowsTheParamsFileItNames) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ob_hash_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "suite_a");
  fs::copy(kDir + "suite_a", dir / "suite_a", fs::copy_options::recursive);
  fs::create_directories(dir / "params");
  { std::ofstream(dir / "params/base_params.yaml") << "local_costmap: {}\n"; }
  const std::string before = Scenario::load((dir / "suite_a/crossing.yaml").string()).hash();
  { std::ofstream(dir / "params/base_params.yaml", std::ios::app) << "# edited\n"; }
  EXPECT_NE(Scenario::load((dir / "suite_a/crossing.yaml").string()).hash(), before)
      << "an edited Nav2 params file is a different suite for --resume";
  fs::remove_all(dir);
}

TEST(Scenario, BadFilesGiveOneLineNamingFileLineAndKey) {
  struct Case {
    const char* file;
    std::string expected;
  } cases[] = {
      {"unknown_section.yaml",
       kDir + "bad/unknown_section.yaml:2: wrold: unknown scenario section (expected one of: include, name, "
              "description, mode, seeds, world, sensors, localisation, pipeline, costmap, planner, "
              "navigator, goals, "
              "variants, "
              "static, limits, map)"},
      {"bad_in_base.yaml",
       kDir + "bad/_bad_base.yaml:2: seeds: expected an integer in [1, 100000], got \"-3\""},
      {"dup_variant.yaml",
       kDir + "bad/dup_variant.yaml:4: variants[1].name: expected a name not used by another "
              "variant, got \"a\""},
      {"bad_policy.yaml", kDir +
                              "bad/bad_policy.yaml:3: variants[0].clearing_policy: expected one of: clear, "
                              "reduce, respect_obstacles, decay, got \"wipe\""},
      {"no_world.yaml", kDir + "bad/no_world.yaml:1: world: missing key (expected the world description, see "
                               "scenarios/README.md)"},
      {"bad_mode.yaml",
       kDir + "bad/bad_mode.yaml:2: mode: expected one of: closed_loop, static, got \"open_loop\""},
      {"set_unknown.yaml",
       kDir + "bad/set_unknown.yaml:4: variants[0].set.wolrd: expected a scenario section to override "
              "(world, sensors, localisation, pipeline, costmap, planner, navigator, "
              "goals, static, limits, map, description); a variant cannot change name, mode, include, "
              "seeds or variants, got a mapping"},
      {"set_mode.yaml",
       kDir + "bad/set_mode.yaml:6: variants[1].set.mode: expected a scenario section to override (world, "
              "sensors, localisation, pipeline, costmap, planner, navigator, "
              "goals, static, limits, map, description); a variant cannot change name, mode, include, "
              "seeds or variants, got \"static\""},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(errorOf([&] { Scenario::load(kDir + "bad/" + c.file); }), c.expected) << c.file;
  }
  EXPECT_NE(errorOf([&] { Scenario::load(kDir + "bad/cycle_a.yaml"); }).find("include cycle"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { Scenario::load(kDir + "bad/missing_include.yaml"); }).find("include: no such file"),
            std::string::npos);
  EXPECT_EQ(errorOf([&] { Scenario::load(kDir + "bad/absent.yaml"); }),
            kDir + "bad/absent.yaml: cannot open file");
}

TEST(Suite, LoadsScenarioFilesSkippingBasesAndEnumeratesPairs) {
  const auto suite = loadSuite(kDir + "suite_a");
  ASSERT_EQ(suite.size(), 2U);
  EXPECT_EQ(suite[0].name(), "crossing");
  EXPECT_EQ(suite[1].name(), "weeds");
  const auto all = enumerateRuns(suite);
  ASSERT_EQ(all.size(), 2U * 3U + 3U * 2U);
  EXPECT_EQ(all[0].id(), "crossing/seed_0/layer_off");
  EXPECT_EQ(all.back().id(), "weeds/seed_11/layer_on");
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].index, i);
}

TEST(Suite, EnumeratedRunsCarryTheirVariantsLayerForTheRecordsTheSuiteWrites) {
  const auto suite = loadSuite("scenarios/ci");
  for (const RunSpec& r : enumerateRuns(suite)) {
    const Scenario* s = nullptr;
    for (const auto& sc : suite) s = sc.name() == r.scenario_name ? &sc : s;
    ASSERT_NE(s, nullptr) << r.scenario_name;
    EXPECT_EQ(r.layer, s->variant(r.variant).layer) << r.id();
    EXPECT_EQ(r.clearing_policy, s->variant(r.variant).clearing_policy) << r.id();
  }
}

TEST(Scenario, EveryShippedWorldFitsFarInsideTheWorldBudget) {
  for (const char* folder : {"scenarios/default", "scenarios/ci", "scenarios/full"}) {
    for (const auto& e : fs::directory_iterator(folder)) {
      if (e.path().extension() != ".yaml" || e.path().filename().string()[0] == '_') continue;
      const Scenario s = Scenario::load(e.path().string());
      for (const auto& v : s.variants()) {
        const sim::SimScenario sim = sim::readSimScenario(s.paramsOf(s.resolve(s.seeds().front(), v), v));
        EXPECT_LT(sim::estimateWorld(sim.world).bytes(), sim::kMaxWorldBytes / 8)
            << e.path() << " " << v.name;
      }
    }
  }
}

TEST(Suite, ShardsPartitionTheSuiteAndKeepPairsTogether) {
  const auto suite = loadSuite(kDir + "suite_a");
  const auto all = enumerateRuns(suite);
  std::vector<int> seen(all.size(), 0);
  for (int i = 0; i < 3; ++i) {
    for (const auto& r : enumerateRuns(suite, Shard{i, 3})) {
      ++seen[r.index];
      // Every variant of this (scenario, seed) is in the same shard.
      for (const auto& other : all) {
        if (other.scenario_name == r.scenario_name && other.seed == r.seed) {
          const auto mine = enumerateRuns(suite, Shard{i, 3});
          EXPECT_TRUE(
              std::any_of(mine.begin(), mine.end(), [&](const RunSpec& m) { return m.id() == other.id(); }));
        }
      }
    }
  }
  for (int n : seen) EXPECT_EQ(n, 1);
}

TEST(Suite, ParseShard) {
  EXPECT_EQ(parseShard("2/5").index, 2);
  EXPECT_EQ(parseShard("2/5").count, 5);
  for (const char* bad : {"5/5", "-1/3", "1", "a/b", "1/0", "1/2x"}) {
    EXPECT_EQ(errorOf([&] { parseShard(bad); }),
              std::string("--shard: expected i/N with 0 <= i < N (e.g. 0/4), got \"") + bad + "\"");
  }
}

TEST(Suite, UnknownSuite) {
  EXPECT_EQ(errorOf([] { loadSuite("no_such_suite", "tests/runner/fixtures"); }),
            "no_such_suite: no such suite (expected a folder of scenario files, or the name of one under "
            "tests/runner/fixtures/)");
}

}  // namespace
}  // namespace ob::runner
