#include "pipeline/costmap/scan_file.hpp"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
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

//! The LaserScan fields but header (frame and stamp), from `s`: the file's top level or its `scan:`.
void readScanFields(const ob::YamlParams& s, msgs::LaserScan& scan) {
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
    spdlog::warn("{}:{}: {}: {} ranges, but angle_min/max/increment describe {} beams", s.file(),
                 s.line("ranges"), s.keyPath("ranges"), scan.ranges.size(), beams);
  }
}

//! sensor_msgs' header: {stamp: {sec, nanosec}, frame_id}, both optional.
void readHeader(const ob::YamlParams& h, msgs::Header& header) {
  header.frame_id = h.get<std::string>("frame_id", "laser");
  if (h.has("stamp")) {
    const ob::YamlParams st = h.child("stamp");
    const auto sec = st.get<std::int64_t>("sec", 0);
    const auto nanosec = st.getInRange<std::int64_t>("nanosec", 0, 0, 999999999);
    header.stamp = msgs::Time::fromNanoseconds(sec * 1000000000 + nanosec);
    warnUnusedKeys(st);
  }
  warnUnusedKeys(h);
}

}  // namespace

ScanFile loadScanFile(const std::string& path) {
  const ob::YamlParams root = ob::YamlParams::loadFile(path);
  ScanFile f;
  f.topic = root.get<std::string>("topic", f.topic);
  if (f.topic.empty()) root.fail("topic", "a topic name");

  const ob::YamlParams pose = root.requireChild("laser_pose");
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

  msgs::LaserScan& scan = f.scan;
  if (root.has("scan")) {
    // The older costmap-side layout: `stamp: SECONDS` at the top, the fields and frame_id under scan:.
    scan.header.stamp = msgs::Time::fromSeconds(root.get("stamp", 0.0));
    const ob::YamlParams s = root.child("scan");
    scan.header.frame_id = s.get<std::string>("frame_id", "laser");
    readScanFields(s, scan);
    warnUnusedKeys(s);
  } else {
    scan.header.frame_id = "laser";
    if (root.has("header")) readHeader(root.child("header"), scan.header);
    readScanFields(root, scan);
  }
  f.laser_in_global.header.stamp = scan.header.stamp;
  f.laser_in_global.child_frame_id = scan.header.frame_id;
  warnUnusedKeys(root);
  return f;
}

namespace {

//! The shortest text that reads back to `v` exactly; JSON has no inf/nan, so those are strings.
template <typename T>
std::string number(T v) {
  if (std::isnan(v)) return "\"nan\"";
  if (std::isinf(v)) return v > 0 ? "\"inf\"" : "\"-inf\"";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

//! A JSON string (frame ids and topics are plain names, but a quote must not end the file early).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string formatScanFile(const ScanFile& f) {
  const auto& t = f.laser_in_global.translation;
  const auto& q = f.laser_in_global.rotation;
  // roll/pitch/yaw of the quaternion (ZYX), so the file reads back to the same rotation.
  const double roll = std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
  const double pitch = std::asin(std::clamp(2.0 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
  const msgs::LaserScan& s = f.scan;
  const std::int64_t ns = s.header.stamp.ns;
  // Floor division, so a stamp before 0 still has nanosec in [0, 1e9) as builtin_interfaces/Time.
  const std::int64_t sec = ns >= 0 ? ns / 1000000000 : -((-ns + 999999999) / 1000000000);
  std::ostringstream out;
  out << "{\"header\": {\"stamp\": {\"sec\": " << sec << ", \"nanosec\": " << ns - sec * 1000000000
      << "}, \"frame_id\": " << quoted(s.header.frame_id.empty() ? "laser" : s.header.frame_id) << "},\n";
  out << " \"angle_min\": " << number(s.angle_min) << ", \"angle_max\": " << number(s.angle_max)
      << ", \"angle_increment\": " << number(s.angle_increment) << ",\n";
  out << " \"time_increment\": " << number(s.time_increment) << ", \"scan_time\": " << number(s.scan_time)
      << ",\n";
  out << " \"range_min\": " << number(s.range_min) << ", \"range_max\": " << number(s.range_max) << ",\n";
  auto list = [&](const char* key, const std::vector<float>& values) {
    out << " \"" << key << "\": [";
    for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << number(values[i]);
    out << "],\n";
  };
  list("ranges", s.ranges);
  list("intensities", s.intensities);
  out << " \"topic\": " << quoted(f.topic) << ",\n";
  out << " \"laser_pose\": {\"x\": " << number(t.x) << ", \"y\": " << number(t.y)
      << ", \"z\": " << number(t.z) << ", \"roll\": " << number(roll) << ", \"pitch\": " << number(pitch)
      << ", \"yaw\": " << number(q.yaw()) << "}";
  if (f.robot_pose) {
    out << ",\n \"robot_pose\": {\"x\": " << number(f.robot_pose->x) << ", \"y\": " << number(f.robot_pose->y)
        << ", \"yaw\": " << number(f.robot_pose->theta) << "}";
  }
  out << "}\n";
  return out.str();
}

}  // namespace ob::costmap
