#include "pipeline/costmap/scan_file.hpp"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "common/error.hpp"
#include "common/yaml_params.hpp"
#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

namespace {

//! A list of ranges that may hold .inf, .nan, "inf", "nan" or null.
std::vector<float> readFloats(const ob::YamlParams& p, const std::string& key, bool required) {
  std::vector<float> out;
  const YAML::Node n = p.node()[key];
  p.markUsed(key);
  if (!n || n.IsNull()) {
    if (required) p.fail(key, "a list of numbers (missing)");
    return out;
  }
  if (!n.IsSequence()) p.fail(key, "a list of numbers");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string where = p.file() + ":" + std::to_string(e.Mark().line + 1) + ": " + p.keyPath(key) +
                              "[" + std::to_string(i) + "]";
    if (e.IsNull()) {
      out.push_back(std::numeric_limits<float>::quiet_NaN());
      continue;
    }
    if (!e.IsScalar())
      throw ob::UserError(where + ": expected a number, .inf or .nan, got a " +
                          (e.IsSequence() ? std::string("list") : std::string("mapping")));
    const std::string& s = e.Scalar();
    double v = 0.0;
    try {
      v = e.as<double>();  // YAML's .inf, -.inf, .nan included
    } catch (const YAML::Exception&) {
      char* end = nullptr;
      v = std::strtod(s.c_str(), &end);  // "inf", "nan"
      if (end == s.c_str() || *end != '\0') {
        throw ob::UserError(where + ": expected a number, .inf or .nan, got \"" + s + "\"");
      }
    }
    out.push_back(static_cast<float>(v));
  }
  return out;
}

double readAngle(const ob::YamlParams& p, const std::string& key) { return p.get(key, 0.0); }

}  // namespace

ScanFile loadScanFile(const std::string& path) {
  const ob::YamlParams root = ob::YamlParams::loadFile(path);
  ScanFile f;
  f.topic = root.get<std::string>("topic", f.topic);
  if (f.topic.empty()) root.fail("topic", "a topic name");
  const msgs::Time stamp = msgs::Time::fromSeconds(root.get("stamp", 0.0));

  const ob::YamlParams pose = root.requireChild("laser_pose");
  f.laser_in_global.header.stamp = stamp;
  f.laser_in_global.child_frame_id = "laser";
  f.laser_in_global.translation = {pose.require<double>("x"), pose.require<double>("y"), pose.get("z", 0.0)};
  f.laser_in_global.rotation =
      msgs::Quaternion::fromRPY(readAngle(pose, "roll"), readAngle(pose, "pitch"), readAngle(pose, "yaw"));
  warnUnusedKeys(pose);

  if (root.has("robot_pose")) {
    const ob::YamlParams robot = root.child("robot_pose");
    f.robot_pose =
        msgs::Pose2D{robot.require<double>("x"), robot.require<double>("y"), robot.get("yaw", 0.0)};
    warnUnusedKeys(robot);
  }

  const ob::YamlParams s = root.requireChild("scan");
  msgs::LaserScan& scan = f.scan;
  scan.header.stamp = stamp;
  scan.header.frame_id = s.get<std::string>("frame_id", "laser");
  f.laser_in_global.child_frame_id = scan.header.frame_id;
  scan.angle_min = s.require<float>("angle_min");
  scan.angle_max = s.require<float>("angle_max");
  scan.angle_increment = s.require<float>("angle_increment");
  if (scan.angle_increment == 0.0F) s.fail("angle_increment", "a non-zero number [rad]");
  scan.time_increment = s.get("time_increment", 0.0F);
  scan.scan_time = s.get("scan_time", 0.0F);
  scan.range_min = s.getInRange("range_min", 0.0F, 0.0F, std::numeric_limits<float>::max());
  scan.range_max = s.require<float>("range_max");
  if (!(scan.range_max > scan.range_min)) s.fail("range_max", "a number > range_min");
  scan.ranges = readFloats(s, "ranges", true);
  scan.intensities = readFloats(s, "intensities", false);
  const double beams = std::round((scan.angle_max - scan.angle_min) / scan.angle_increment) + 1;
  if (beams != static_cast<double>(scan.ranges.size())) {
    spdlog::warn("{}:{}: {}: {} ranges, but angle_min/max/increment describe {} beams", path,
                 s.line("ranges"), s.keyPath("ranges"), scan.ranges.size(), beams);
  }
  warnUnusedKeys(s);
  warnUnusedKeys(root);
  return f;
}

namespace {

std::string formatFloat(float v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream ss;
  ss.precision(6);
  ss << v;
  return ss.str();
}

}  // namespace

std::string formatScanFile(const ScanFile& f) {
  std::ostringstream out;
  out.precision(9);
  const auto& t = f.laser_in_global.translation;
  const auto& q = f.laser_in_global.rotation;
  // roll/pitch/yaw of the quaternion (ZYX), so the file reads back to the same rotation.
  const double roll = std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
  const double pitch = std::asin(std::clamp(2.0 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
  out << "topic: " << f.topic << "\n";
  out << "stamp: " << f.scan.header.stamp.seconds() << "\n";
  out << "laser_pose: {x: " << t.x << ", y: " << t.y << ", z: " << t.z << ", roll: " << roll
      << ", pitch: " << pitch << ", yaw: " << q.yaw() << "}\n";
  if (f.robot_pose) {
    out << "robot_pose: {x: " << f.robot_pose->x << ", y: " << f.robot_pose->y
        << ", yaw: " << f.robot_pose->theta << "}\n";
  }
  const msgs::LaserScan& s = f.scan;
  out << "scan:\n";
  out << "  frame_id: " << (s.header.frame_id.empty() ? "laser" : s.header.frame_id) << "\n";
  out << "  angle_min: " << s.angle_min << "\n";
  out << "  angle_max: " << s.angle_max << "\n";
  out << "  angle_increment: " << s.angle_increment << "\n";
  out << "  time_increment: " << s.time_increment << "\n";
  out << "  scan_time: " << s.scan_time << "\n";
  out << "  range_min: " << s.range_min << "\n";
  out << "  range_max: " << s.range_max << "\n";
  auto list = [&](const char* key, const std::vector<float>& values) {
    out << "  " << key << ": [";
    for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << formatFloat(values[i]);
    out << "]\n";
  };
  list("ranges", s.ranges);
  if (!s.intensities.empty()) list("intensities", s.intensities);
  return out.str();
}

}  // namespace ob::costmap
