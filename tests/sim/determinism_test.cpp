// Same world + seed = the same bytes: PNGs of camera frames and the JSON of LiDAR scans from two
// independent simulators; a different seed changes them.
#include <gtest/gtest.h>

#include "msgs/image_png.hpp"
#include "sim/scenario_sections.hpp"
#include "sim/sensor_io.hpp"
#include "sim/simulator.hpp"

namespace ob::sim {
namespace {

struct Bytes {
  std::vector<std::string> rgb, depth, labels, scans;
};

Bytes runFor(std::uint64_t seed) {
  SimScenario sc = loadSimScenario("scenarios/worlds/orchard_grass.yaml");
  sc.sensors.camera.width = 160;
  sc.sensors.camera.height = 100;
  Simulator sim(sc.world, sc.sensors, seed);
  msgs::Twist cmd;
  cmd.linear.x = 0.8;
  cmd.angular.z = 0.1;
  sim.setCommand(cmd);
  Bytes b;
  for (int i = 0; i < 30; ++i) {  // 0.6 s: ~9 camera frames, ~15 scans
    SimOutput out = sim.step(msgs::Duration::fromSeconds(0.02));
    for (const auto& f : out.camera) {
      b.rgb.push_back(msgs::encodePng(f.rgb));
      b.depth.push_back(msgs::encodePng(f.depth));
      b.labels.push_back(msgs::encodePng(f.labels));
    }
    for (const auto& s : out.scans) b.scans.push_back(toJson(s.get()));
  }
  return b;
}

TEST(Determinism, SameSeedGivesIdenticalBytes) {
  const Bytes a = runFor(7), b = runFor(7), c = runFor(8);
  ASSERT_GE(a.rgb.size(), 5U);
  ASSERT_GE(a.scans.size(), 10U);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.scans, b.scans);
  EXPECT_NE(a.rgb, c.rgb);
  EXPECT_NE(a.scans, c.scans);
}

}  // namespace
}  // namespace ob::sim
