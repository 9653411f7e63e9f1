// The scenario parser: every key of world: and sensors:, and a catalogue of bad files
// (tests/sim/fixtures/bad_worlds), each naming the exact error line it must produce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "sim/scenario_sections.hpp"
#include "sim/scene.hpp"
#include "tests/support/helpers.hpp"

namespace ob::sim {
namespace {

SimScenario parse(const std::string& yaml) { return readSimScenario(YamlParams::fromString(yaml, "s.yaml")); }

//! The error a scenario text gives (test::kNoError when it parses).
std::string errorOf(const std::string& yaml) {
  return test::errorOf([&] { parse(yaml); });
}

TEST(WorldConfig, ReadsEveryKey) {
  const SimScenario s = parse(R"(
seed: 42
world:
  ground: {origin: [-5, -2], size: [30, 20], slope_x: 0.05, slope_y: -0.02,
           colour: {min: [1, 2, 3], max: [4, 5, 6]},
           roughness: {std: 0.04, correlation_length: 2.5, resolution: 0.2}}
  rows:
    count: 2
    origin: [0, 1]
    heading: 0.1
    row_spacing: 6
    tree_spacing: 3
    trees_per_row: 5
    trunk_radius: 0.2
    trunk_height: 1.1
    canopy_radius: 1.2
    canopy_height: 1.5
    canopy_extinction: 2.5
    jitter: 0.05
    missing: 0.1
    trunk_colour: {min: [10, 10, 10], max: [20, 20, 20]}
    canopy_colour: {min: [30, 30, 30], max: [40, 40, 40]}
  patches:
    - kind: weeds
      polygon: [[1, 1], [4, 1], [4, 3]]
      height: 0.7
      height_std: 0.2
      density: 80
      blade_width: 0.02
      lean: 0.5
      extinction_k: 1.5
      slowdown: 0.6
      colour: {min: [50, 60, 70], max: [80, 90, 100]}
    - kind: bush
      rectangle: {min: [5, 5], max: [8, 9]}
      density: 0.5
      bush_radius: 0.6
      extinction: 5
      stem_radius: 0.04
  obstacles:
    - {kind: rock, position: [2, 2], size: [0.5, 0.4, 0.3], yaw: 0.3, colour: {min: [9, 9, 9], max: [19, 19, 19]}}
    - {kind: post, position: [3, 3], radius: 0.07, height: 1.5}
    - {kind: branch, position: [4, 4], radius: 0.05, length: 2.0}
    - {kind: crate, region: {min: [1, 1], max: [9, 9]}, count: 4, size: [0.5, 0.5, 0.5], size_jitter: 0.1}
  robot:
    start: [1, 2, 0.5]
    length: 1.0
    width: 0.7
    height: 0.4
    max_linear_vel: 1.5
    max_angular_vel: 1.0
    max_linear_accel: 2.0
    max_angular_accel: 4.0
    step: 0.02
    wheelbase: 0.5
    track: 0.6
    odometry_drift: true
    odom_linear_scale_std: 0.01
    odom_angular_scale_std: 0.02
    odom_linear_noise: 0.03
    odom_angular_noise: 0.04
sensors:
  camera:
    enabled: true
    width: 320
    height: 200
    hfov_deg: 90
    mount: {x: 0.1, y: 0.2, z: 0.3, roll: 0.01, pitch: 0.02, yaw: 0.03}
    rate: 10
    latency: 0.1
    jitter: 0.002
    drop_probability: 0.05
    depth_stamp_offset: 0.004
    depth_stamp_jitter: 0.0005
    depth_encoding: 32FC1
    depth_min: 0.5
    depth_max: 8
    baseline: 0.1
    disparity_noise: 0.2
    speckle_probability: 0.01
    speckle_radius: 3
    pixel_noise: 1
    near_clip: 0.1
    far_clip: 50
    shadow_map_size: 1024
    sun: {azimuth: 1.0, elevation: 0.5, intensity: 0.8}
  lidar:
    enabled: false
    mount: {x: 0.5, z: 0.3}
    rate: 50
    fov_deg: 180
    resolution_deg: 0.25
    range_min: 0.1
    range_max: 30
    range_noise: 0.02
    range_bias: 0.01
    beam_divergence: 0.01
    beam_exit_diameter: 0.005
  lidar3d:
    enabled: true
    mount: {z: 1.1}
    rings: 32
    vfov_min_deg: -30
    vfov_max_deg: 10
    hfov_deg: 360
    resolution_deg: 0.4
    range_min: 1
    range_max: 80
    range_noise: 0.02
    beam_divergence: 0.002
    beam_exit_diameter: 0.01
  odometry: {enabled: true, rate: 100}
)");
  const WorldConfig& w = s.world;
  EXPECT_EQ(s.seed, 42U);
  EXPECT_DOUBLE_EQ(w.ground.origin.x, -5);
  EXPECT_DOUBLE_EQ(w.ground.size.y, 20);
  EXPECT_DOUBLE_EQ(w.ground.slope_x, 0.05);
  EXPECT_DOUBLE_EQ(w.ground.slope_y, -0.02);
  EXPECT_DOUBLE_EQ(w.ground.colour.max[2], 6);
  EXPECT_DOUBLE_EQ(w.ground.roughness.std, 0.04);
  EXPECT_DOUBLE_EQ(w.ground.roughness.correlation_length, 2.5);
  EXPECT_DOUBLE_EQ(w.ground.roughness.resolution, 0.2);
  EXPECT_EQ(w.rows.count, 2);
  EXPECT_DOUBLE_EQ(w.rows.heading, 0.1);
  EXPECT_DOUBLE_EQ(w.rows.row_spacing, 6);
  EXPECT_DOUBLE_EQ(w.rows.tree_spacing, 3);
  EXPECT_EQ(w.rows.trees_per_row, 5);
  EXPECT_DOUBLE_EQ(w.rows.trunk_radius, 0.2);
  EXPECT_DOUBLE_EQ(w.rows.trunk_height, 1.1);
  EXPECT_DOUBLE_EQ(w.rows.canopy_radius, 1.2);
  EXPECT_DOUBLE_EQ(w.rows.canopy_height, 1.5);
  EXPECT_DOUBLE_EQ(w.rows.canopy_extinction, 2.5);
  EXPECT_DOUBLE_EQ(w.rows.jitter, 0.05);
  EXPECT_DOUBLE_EQ(w.rows.missing, 0.1);
  EXPECT_DOUBLE_EQ(w.rows.trunk_colour.min[0], 10);
  EXPECT_DOUBLE_EQ(w.rows.canopy_colour.max[1], 40);
  ASSERT_EQ(w.patches.size(), 2U);
  const PatchConfig& p = w.patches[0];
  EXPECT_EQ(p.kind, PatchKind::kWeeds);
  EXPECT_EQ(p.polygon.size(), 3U);
  EXPECT_DOUBLE_EQ(p.height_mean, 0.7);
  EXPECT_DOUBLE_EQ(p.height_std, 0.2);
  EXPECT_DOUBLE_EQ(p.density, 80);
  EXPECT_DOUBLE_EQ(p.blade_width, 0.02);
  EXPECT_DOUBLE_EQ(p.lean, 0.5);
  EXPECT_DOUBLE_EQ(p.extinction_k, 1.5);
  EXPECT_DOUBLE_EQ(p.slowdown, 0.6);
  EXPECT_DOUBLE_EQ(p.colour.min[1], 60);
  const PatchConfig& b = w.patches[1];
  EXPECT_EQ(b.kind, PatchKind::kBush);
  EXPECT_EQ(b.polygon.size(), 4U);
  EXPECT_DOUBLE_EQ(b.bush_radius, 0.6);
  EXPECT_DOUBLE_EQ(b.bush_extinction, 5);
  EXPECT_DOUBLE_EQ(b.stem_radius, 0.04);
  EXPECT_DOUBLE_EQ(b.slowdown, defaultSlowdown(PatchKind::kBush));
  ASSERT_EQ(w.obstacles.size(), 4U);
  EXPECT_EQ(w.obstacles[0].kind, ObstacleKind::kRock);
  EXPECT_DOUBLE_EQ(w.obstacles[0].size[2], 0.3);
  EXPECT_DOUBLE_EQ(w.obstacles[0].yaw, 0.3);
  EXPECT_DOUBLE_EQ(w.obstacles[0].colour.max[1], 19);
  EXPECT_EQ(w.obstacles[1].kind, ObstacleKind::kPost);
  EXPECT_DOUBLE_EQ(w.obstacles[1].radius, 0.07);
  EXPECT_DOUBLE_EQ(w.obstacles[1].length, 1.5);
  EXPECT_EQ(w.obstacles[2].kind, ObstacleKind::kBranch);
  EXPECT_DOUBLE_EQ(w.obstacles[2].length, 2.0);
  EXPECT_EQ(w.obstacles[3].count, 4);
  EXPECT_DOUBLE_EQ(w.obstacles[3].region_max.y, 9);
  EXPECT_DOUBLE_EQ(w.obstacles[3].size_jitter, 0.1);
  const RobotConfig& r = w.robot;
  EXPECT_DOUBLE_EQ(r.start.y, 2);
  EXPECT_DOUBLE_EQ(r.start_yaw, 0.5);
  EXPECT_DOUBLE_EQ(r.length, 1.0);
  EXPECT_DOUBLE_EQ(r.width, 0.7);
  EXPECT_DOUBLE_EQ(r.height, 0.4);
  EXPECT_DOUBLE_EQ(r.max_linear_vel, 1.5);
  EXPECT_DOUBLE_EQ(r.max_angular_vel, 1.0);
  EXPECT_DOUBLE_EQ(r.max_linear_accel, 2.0);
  EXPECT_DOUBLE_EQ(r.max_angular_accel, 4.0);
  EXPECT_DOUBLE_EQ(r.step, 0.02);
  EXPECT_DOUBLE_EQ(r.wheelbase, 0.5);
  EXPECT_DOUBLE_EQ(r.track, 0.6);
  EXPECT_TRUE(r.odometry_drift);
  EXPECT_DOUBLE_EQ(r.odom_linear_scale_std, 0.01);
  EXPECT_DOUBLE_EQ(r.odom_angular_scale_std, 0.02);
  EXPECT_DOUBLE_EQ(r.odom_linear_noise, 0.03);
  EXPECT_DOUBLE_EQ(r.odom_angular_noise, 0.04);

  const CameraConfig& c = s.sensors.camera;
  EXPECT_EQ(c.width, 320);
  EXPECT_EQ(c.height, 200);
  EXPECT_NEAR(c.hfov, M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(c.mount.y, 0.2);
  EXPECT_DOUBLE_EQ(c.mount.yaw, 0.03);
  EXPECT_DOUBLE_EQ(c.timing.rate, 10);
  EXPECT_DOUBLE_EQ(c.timing.latency, 0.1);
  EXPECT_DOUBLE_EQ(c.timing.jitter, 0.002);
  EXPECT_DOUBLE_EQ(c.timing.drop_probability, 0.05);
  EXPECT_DOUBLE_EQ(c.depth_stamp_offset, 0.004);
  EXPECT_DOUBLE_EQ(c.depth_stamp_jitter, 0.0005);
  EXPECT_EQ(c.depth_encoding, "32FC1");
  EXPECT_DOUBLE_EQ(c.depth_min, 0.5);
  EXPECT_DOUBLE_EQ(c.depth_max, 8);
  EXPECT_DOUBLE_EQ(c.baseline, 0.1);
  EXPECT_DOUBLE_EQ(c.disparity_noise, 0.2);
  EXPECT_DOUBLE_EQ(c.speckle_probability, 0.01);
  EXPECT_EQ(c.speckle_radius, 3);
  EXPECT_DOUBLE_EQ(c.pixel_noise, 1);
  EXPECT_DOUBLE_EQ(c.near_clip, 0.1);
  EXPECT_DOUBLE_EQ(c.far_clip, 50);
  EXPECT_EQ(c.shadow_map_size, 1024);
  EXPECT_DOUBLE_EQ(c.sun.azimuth, 1.0);
  EXPECT_DOUBLE_EQ(c.sun.elevation, 0.5);
  EXPECT_DOUBLE_EQ(c.sun.intensity, 0.8);
  const LidarConfig& l = s.sensors.lidar;
  EXPECT_FALSE(l.enabled);
  EXPECT_DOUBLE_EQ(l.mount.x, 0.5);
  EXPECT_DOUBLE_EQ(l.timing.rate, 50);
  EXPECT_NEAR(l.fov, M_PI, 1e-12);
  EXPECT_NEAR(l.resolution, 0.25 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(l.range_min, 0.1);
  EXPECT_DOUBLE_EQ(l.range_max, 30);
  EXPECT_DOUBLE_EQ(l.range_noise, 0.02);
  EXPECT_DOUBLE_EQ(l.range_bias, 0.01);
  EXPECT_DOUBLE_EQ(l.beam_divergence, 0.01);
  EXPECT_DOUBLE_EQ(l.beam_exit_diameter, 0.005);
  const Lidar3dConfig& l3 = s.sensors.lidar3d;
  EXPECT_TRUE(l3.enabled);
  EXPECT_EQ(l3.rings, 32);
  EXPECT_DOUBLE_EQ(l3.mount.z, 1.1);
  EXPECT_NEAR(l3.vfov_min, -M_PI / 6, 1e-12);
  EXPECT_NEAR(l3.resolution, 0.4 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(l3.range_max, 80);
  EXPECT_DOUBLE_EQ(s.sensors.odometry.timing.rate, 100);
}

TEST(WorldConfig, DefaultsAreThePapersRobot) {
  const SimScenario s = parse("world:\n  ground: {size: [10, 10]}\n");
  EXPECT_EQ(s.seed, 1U);
  EXPECT_DOUBLE_EQ(s.world.robot.length, 0.99);  // Husky A200
  EXPECT_DOUBLE_EQ(s.world.robot.width, 0.67);
  EXPECT_DOUBLE_EQ(s.world.robot.max_linear_vel, 1.0);
  EXPECT_DOUBLE_EQ(s.world.robot.wheelbase, 0.512);
  EXPECT_DOUBLE_EQ(s.world.robot.track, 0.571);
  EXPECT_EQ(s.world.ground.roughness.std, 0.0);  // a plane unless asked
  const LidarConfig& l = s.sensors.lidar;        // SICK LMS111
  EXPECT_NEAR(l.fov, 270 * M_PI / 180, 1e-12);
  EXPECT_NEAR(l.resolution, 0.5 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(l.range_min, 0.5);
  EXPECT_DOUBLE_EQ(l.range_max, 20);
  EXPECT_DOUBLE_EQ(l.timing.rate, 25);
  EXPECT_DOUBLE_EQ(l.range_noise, 0.012);
  const CameraConfig& c = s.sensors.camera;  // OAK-D
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 400);
  EXPECT_NEAR(c.hfov, 72 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(c.baseline, 0.075);
  EXPECT_FALSE(s.sensors.lidar3d.enabled);
}

TEST(WorldConfig, OtherTopLevelSectionsAreLeftToTheRunner) {
  EXPECT_NO_THROW(parse("world:\n  ground: {size: [10, 10]}\ngoals: [[1, 2]]\nvariants: {a: 1}\n"));
}

//! Every file in the catalogue starts with `# expect: <the exact error line>`.
TEST(WorldConfig, CatalogueOfBadFiles) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator("tests/sim/fixtures/bad_worlds")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 30U);
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    ASSERT_EQ(first.rfind(tag, 0), 0U) << f << " has no `# expect:` line";
    const std::string expected = first.substr(tag.size());
    EXPECT_EQ(test::errorOf([&] { loadSimScenario(f.string()); }), expected) << "file: " << f;
  }
}

TEST(WorldConfig, PolygonErrorsNameTheirLine) {
  EXPECT_EQ(errorOf("world:\n  ground: {size: [10, 10]}\n  patches:\n    - kind: grass\n      density: 5\n"
                    "      polygon: [[1, 1], [2, 2], [x, 3]]\n"),
            "s.yaml:6: world.patches[0].polygon[2]: expected a point [x, y] (2 numbers), got a list of 2");
}

TEST(WorldConfig, ExampleScenariosParseAndBuild) {
  for (const char* f : {"scenarios/worlds/orchard_grass.yaml", "scenarios/worlds/flat_field.yaml"}) {
    SCOPED_TRACE(f);
    const SimScenario s = loadSimScenario(f);
    const Scene scene = Scene::build(s.world, s.seed);
    EXPECT_GT(scene.objects().size(), 5U);
    EXPECT_GT(scene.bladeCount(), 1000U);
  }
}

}  // namespace
}  // namespace ob::sim
