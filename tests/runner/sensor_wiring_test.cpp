// No silent drops (runner/sensor_wiring.hpp): every scenario of the repository validates, and each
// kind of mis-wiring is one UserError line naming the file, the line and the key.
#include "runner/sensor_wiring.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "runner/run_assembly.hpp"
#include "runner/scenario.hpp"

namespace ob::runner {
namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

//! `text` with the first `from` replaced by `to` (the fixture must contain it).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

//! Line (1-based) of the first occurrence of `needle` in `text`.
int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

//! A scenario in a fresh folder: a small grass world, `sensors` as given, its Nav2 params the
//! given text (written beside it as params.yaml).
struct Fixture {
  fs::path dir;
  std::string scenario_text;
  std::string params_text;

  Fixture(const std::string& name, const std::string& sensors, const std::string& params)
      : dir(fs::temp_directory_path() / ("ob_wiring_" + name)), params_text(params) {
    fs::create_directories(dir);
    writeText(dir / "params.yaml", params_text);
    scenario_text =
        "name: " + name +
        "\nseeds: [0]\ncostmap: params.yaml\nworld:\n  ground: {size: [16, 9]}\n  robot: {start: [1.5, 4.5, "
        "0]}\n" +
        sensors + "goals:\n  - {x: 13, y: 4.5, yaw: 0}\n";
    writeText(dir / "scenario.yaml", scenario_text);
  }
  std::string scenario() const { return (dir / "scenario.yaml").string(); }
  std::string params() const { return (dir / "params.yaml").string(); }

  //! The UserError validation throws ("" when it validates).
  std::string error() const {
    try {
      validateScenario(Scenario::load(scenario()));
    } catch (const UserError& e) {
      return e.what();
    }
    return "";
  }
};

const std::string kOrchardParams = readText("scenarios/params/orchard_nav2_params.yaml");
const std::string kVlp16Params = readText("scenarios/params/husky_vlp16_nav2_params.yaml");

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(SensorWiring, EveryScenarioOfTheRepositoryValidates) {
  int checked = 0;
  for (const char* folder : {"scenarios/default", "scenarios/full", "scenarios/ci"}) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() != ".yaml" || name.front() == '_') continue;
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(validateScenario(Scenario::load(entry.path().string())));
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);
}

TEST(SensorWiring, TheVlp16ParamsFeedTheVoxelLayersWithTheLidar3dAndTheLmsOff) {
  const Fixture ok("vlp16_ok", "sensors:\n  lidar: {enabled: false}\n  lidar3d: {enabled: true}\n",
                   kVlp16Params);
  EXPECT_EQ(ok.error(), "");
}

TEST(SensorWiring, AnEnabled3dLidarThatNothingConsumesIsAnError) {
  const Fixture f("lidar3d_unused", "sensors:\n  lidar3d:\n    enabled: true\n", kOrchardParams);
  const std::string e = f.error();
  EXPECT_TRUE(startsWith(e, f.scenario() + ":" + std::to_string(lineOf(f.scenario_text, "enabled: true")) +
                                ": sensors.lidar3d.enabled: expected false, or an observation source "
                                "(data_type PointCloud2) on perception lidar3d_topic 'velodyne_points'"))
      << e;
  EXPECT_NE(e.find(", got \"true\""), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(SensorWiring, AnEnabled2dLidarThatNothingConsumesIsAnErrorEvenWhenEnabledByDefault) {
  // The VLP-16 params have no LaserScan source; the LMS111 is enabled by default (no key).
  const Fixture f("lidar_unused", "sensors:\n  lidar3d: {enabled: true}\n", kVlp16Params);
  const std::string e = f.error();
  // No `sensors.lidar` section: the line of the `sensors` mapping (yaml-cpp marks its first entry).
  EXPECT_TRUE(
      startsWith(e, f.scenario() + ":" + std::to_string(lineOf(f.scenario_text, "lidar3d: {enabled")) +
                        ": sensors.lidar.enabled: expected false (perception scan_topic is empty: the scans "
                        "go nowhere)"))
      << e;
  EXPECT_NE(e.find("got true (the default)"), std::string::npos) << e;
}

TEST(SensorWiring, AnEnabledCameraWithoutTraversabilityOrObstacleSourcesIsAnError) {
  // The TraversabilityLayers listen to the LiDAR alone: nothing takes the camera's clouds.
  std::string params = kOrchardParams;
  for (int costmap = 0; costmap < 2; ++costmap) {
    params = replaced(params, "observation_sources: traversable_cloud\n", "observation_sources: \"\"\n");
    params = replaced(params, "obstacle_sources: obstacle_cloud scan\n", "obstacle_sources: scan\n");
  }
  const Fixture f("camera_unused", "sensors:\n  camera:\n    enabled: true\n", params);
  const std::string e = f.error();
  EXPECT_TRUE(
      startsWith(e, f.scenario() + ":" + std::to_string(lineOf(f.scenario_text, "enabled: true")) +
                        ": sensors.camera.enabled: expected false, or an observation source on perception "
                        "traversable_topic 'traversable_cloud' or obstacle_topic 'obstacle_cloud'"))
      << e;
}

TEST(SensorWiring, ASourceOnATopicNobodyPublishesIsAnErrorAtItsTopic) {
  // The orchard params' LaserScan sources listen on /scan, but the LMS111 is switched off.
  const Fixture f("no_publisher", "sensors:\n  lidar: {enabled: false}\n", kOrchardParams);
  const std::string e = f.error();
  EXPECT_TRUE(
      startsWith(e, f.params() + ":" + std::to_string(lineOf(f.params_text, "topic: /scan")) +
                        ": local_costmap.local_costmap.ros__parameters.voxel_layer.scan.topic: expected a "
                        "topic that a sensor or the pipeline publishes ("))
      << e;
  EXPECT_NE(
      e.find("sensors.lidar via perception scan_topic would, but that sensor is disabled, got \"/scan\""),
      std::string::npos)
      << e;
  // A typo'd topic: nothing would publish it.
  const Fixture typo(
      "typo", "", replaced(kOrchardParams, "topic: /traversable_cloud   #", "topic: /traversible_cloud   #"));
  const std::string t = typo.error();
  EXPECT_TRUE(startsWith(t, typo.params() + ":" +
                                std::to_string(lineOf(typo.params_text, "/traversible_cloud")) +
                                ": local_costmap.local_costmap.ros__parameters.traversability_layer."
                                "traversable_cloud.topic: expected a topic"))
      << t;
  EXPECT_NE(t.find("got \"/traversible_cloud\""), std::string::npos) << t;
}

TEST(SensorWiring, ASourceWhoseDataTypeDiffersFromWhatIsPublishedIsAnErrorAtItsDataType) {
  // The local voxel layer's scan source declared as PointCloud2: /scan carries LaserScan.
  const std::string params =
      replaced(kOrchardParams, "          topic: /scan\n          data_type: \"LaserScan\"",
               "          topic: /scan\n          data_type: \"PointCloud2\"");
  const Fixture f("wrong_type", "", params);
  const std::string e = f.error();
  EXPECT_TRUE(
      startsWith(e, f.params() + ":" + std::to_string(lineOf(f.params_text, "data_type: \"PointCloud2\"")) +
                        ": local_costmap.local_costmap.ros__parameters.voxel_layer.scan.data_type: expected "
                        "LaserScan (what sensors.lidar via perception scan_topic publishes on scan), got "
                        "\"PointCloud2\""))
      << e;
}

TEST(SensorWiring, TwoEnabledSensorsOnOneTopicAreAnError) {
  const std::string params =
      replaced(kVlp16Params, "    lidar3d_topic: /velodyne_points", "    lidar3d_topic: /traversable_cloud");
  const Fixture f("shared_topic", "sensors:\n  lidar: {enabled: false}\n  lidar3d: {enabled: true}\n",
                  params);
  const std::string e = f.error();
  EXPECT_NE(e.find("perception.ros__parameters.traversable_topic: expected a topic of its own"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace ob::runner
