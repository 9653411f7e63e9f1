#include "pipeline/costmap/scan_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/error.hpp"

namespace ob::costmap {
namespace {

namespace fs = std::filesystem;

fs::path writeFile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "ob_scan_file_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(ScanFile, FormatThenLoadRoundTrips) {
  ScanFile f;
  f.topic = "front_scan";
  f.scan.header.stamp = msgs::Time::fromSeconds(12.5);
  f.scan.angle_min = -1.0F;
  f.scan.angle_increment = 0.5F;
  f.scan.angle_max = 1.0F;
  f.scan.range_min = 0.5F;
  f.scan.range_max = 20.0F;
  f.scan.scan_time = 0.04F;
  f.scan.ranges = {1.25F, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                   3.0F, -std::numeric_limits<float>::infinity()};
  f.laser_in_global.translation = {4.0, 2.5, 0.4};
  f.laser_in_global.rotation = msgs::Quaternion::fromRPY(0.1, -0.2, 1.2);
  f.robot_pose = msgs::Pose2D{3.9, 2.5, 1.2};
  const std::string text = formatScanFile(f);
  const fs::path path = writeFile("round_trip.json", text);
  const ScanFile back = loadScanFile(path.string());
  // sensor_msgs names at the top level, the stamp as builtin_interfaces/Time.
  EXPECT_NE(text.find("{\"header\": {\"stamp\": {\"sec\": 12, \"nanosec\": 500000000}, \"frame_id\": "
                      "\"laser\"},\n \"angle_min\": -1,"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"ranges\": [1.25, \"inf\", \"nan\", 3, \"-inf\"]"), std::string::npos) << text;
  EXPECT_EQ(back.topic, "front_scan");
  EXPECT_EQ(back.scan.header.stamp, f.scan.header.stamp);
  EXPECT_EQ(back.scan.ranges.size(), 5U);
  EXPECT_FLOAT_EQ(back.scan.ranges[0], 1.25F);
  EXPECT_TRUE(std::isinf(back.scan.ranges[1]) && back.scan.ranges[1] > 0);
  EXPECT_TRUE(std::isnan(back.scan.ranges[2]));
  EXPECT_TRUE(std::isinf(back.scan.ranges[4]) && back.scan.ranges[4] < 0);
  EXPECT_FLOAT_EQ(back.scan.angle_min, -1.0F);
  EXPECT_FLOAT_EQ(back.scan.range_max, 20.0F);
  EXPECT_NEAR(back.laser_in_global.rotation.x, f.laser_in_global.rotation.x, 1e-8);
  EXPECT_NEAR(back.laser_in_global.rotation.w, f.laser_in_global.rotation.w, 1e-8);
  EXPECT_NEAR(back.laser_in_global.translation.z, 0.4, 1e-12);
  ASSERT_TRUE(back.robot_pose.has_value());
  EXPECT_NEAR(back.robot_pose->theta, 1.2, 1e-12);
  // And again: the scan's numbers read back exactly (the rotation goes through roll/pitch/yaw, so
  // the pose may move in its last bit).
  const std::string again = formatScanFile(back);
  const std::size_t pose_at = text.find("\"laser_pose\"");
  ASSERT_NE(pose_at, std::string::npos) << text;
  EXPECT_EQ(again.substr(0, pose_at), text.substr(0, pose_at));
}

TEST(ScanFile, ReadsTheRenderLayoutWithItsHeader) {
  const fs::path path = writeFile("render.json", R"({"header": {"stamp": {"sec": 3, "nanosec": 250000000},
  "frame_id": "lidar"}, "angle_min": -0.1, "angle_max": 0.1, "angle_increment": 0.1, "time_increment": 0,
  "scan_time": 0.04, "range_min": 0.5, "range_max": 20, "ranges": [2.5, "inf", "nan"], "intensities": [],
  "laser_pose": {"x": 1.42, "y": 2, "z": 0.4, "roll": 0, "pitch": 0, "yaw": 0.5},
  "robot_pose": {"x": 1, "y": 2, "yaw": 0.5}})");
  const ScanFile f = loadScanFile(path.string());
  EXPECT_EQ(f.topic, "scan");
  EXPECT_EQ(f.scan.header.stamp, msgs::Time::fromNanoseconds(3250000000));
  EXPECT_EQ(f.laser_in_global.header.stamp, f.scan.header.stamp);
  EXPECT_EQ(f.scan.header.frame_id, "lidar");
  EXPECT_EQ(f.laser_in_global.child_frame_id, "lidar");
  ASSERT_EQ(f.scan.ranges.size(), 3U);
  EXPECT_FLOAT_EQ(f.scan.ranges[0], 2.5F);
  EXPECT_TRUE(std::isinf(f.scan.ranges[1]));
  EXPECT_NEAR(f.laser_in_global.translation.x, 1.42, 1e-12);
  EXPECT_NEAR(f.laser_in_global.rotation.yaw(), 0.5, 1e-12);
  ASSERT_TRUE(f.robot_pose.has_value());
  EXPECT_NEAR(f.robot_pose->x, 1.0, 1e-12);

  const fs::path bad =
      writeFile("bad_nanosec.json", R"({"header": {"stamp": {"sec": 0, "nanosec": 1000000000}},
  "angle_min": 0, "angle_max": 0, "angle_increment": 0.1, "range_max": 20, "ranges": [1],
  "laser_pose": {"x": 0, "y": 0}})");
  try {
    loadScanFile(bad.string());
    FAIL() << "no error";
  } catch (const ob::UserError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string() + ":1: header.stamp.nanosec: "), std::string::npos)
        << e.what();
  }
}

TEST(ScanFile, AcceptsJsonAndInfinityAsStrings) {
  const fs::path path = writeFile("scan.json", R"({"laser_pose": {"x": 1, "y": 2},
 "scan": {"angle_min": 0, "angle_max": 0.2, "angle_increment": 0.1, "range_max": 10,
          "ranges": [1.5, "inf", null]}})");
  const ScanFile f = loadScanFile(path.string());
  EXPECT_EQ(f.topic, "scan");
  ASSERT_EQ(f.scan.ranges.size(), 3U);
  EXPECT_TRUE(std::isinf(f.scan.ranges[1]));
  EXPECT_TRUE(std::isnan(f.scan.ranges[2]));
  EXPECT_FALSE(f.robot_pose.has_value());
}

TEST(ScanFile, ErrorsNameFileLineAndKey) {
  const fs::path path = writeFile("bad.yaml", R"(laser_pose: {x: 0, y: 0}
scan:
  angle_min: 0
  angle_max: 0.1
  angle_increment: 0.1
  range_max: 10
  ranges: [1.0, wide]
)");
  try {
    loadScanFile(path.string());
    FAIL() << "no error";
  } catch (const ob::UserError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ":7: scan.ranges[1]: expected a number, .inf or .nan, got \"wide\"");
  }
  const fs::path no_pose = writeFile("no_pose.yaml", "scan: {angle_min: 0}\n");
  try {
    loadScanFile(no_pose.string());
    FAIL() << "no error";
  } catch (const ob::UserError& e) {
    EXPECT_EQ(std::string(e.what()), no_pose.string() + ":1: laser_pose: missing key (expected a mapping)");
  }
}

}  // namespace
}  // namespace ob::costmap
