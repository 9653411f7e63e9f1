#include "sim/sensor_config.hpp"

#include <cmath>

#include "sim/config_read.hpp"

namespace ob::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

msgs::SensorMount parseMount(const YamlParams& p, msgs::SensorMount m) {
  m.x = p.get("x", m.x);
  m.y = p.get("y", m.y);
  m.z = p.get("z", m.z);
  m.roll = p.getInRange("roll", m.roll, -M_PI, M_PI);
  m.pitch = p.getInRange("pitch", m.pitch, -M_PI / 2, M_PI / 2);
  m.yaw = p.getInRange("yaw", m.yaw, -M_PI, M_PI);
  p.rejectUnknownKeys();
  return m;
}

//! The timing keys live beside the sensor's own keys.
SensorTiming parseTiming(const YamlParams& p, SensorTiming t) {
  t.rate = p.getInRange("rate", t.rate, 0.1, 1000.0);
  t.latency = p.getInRange("latency", t.latency, 0.0, 10.0);
  t.jitter = p.getInRange("jitter", t.jitter, 0.0, 0.4 / t.rate);
  t.drop_probability = p.getInRange("drop_probability", t.drop_probability, 0.0, 0.99);
  return t;
}

//! An angle given in degrees under `key`, returned in radians.
double degrees(const YamlParams& p, const std::string& key, double fallback_rad, double lo_deg,
               double hi_deg) {
  return p.getInRange(key, fallback_rad / kDeg, lo_deg, hi_deg) * kDeg;
}

CameraConfig parseCamera(const YamlParams& p) {
  CameraConfig c;
  c.enabled = p.get("enabled", c.enabled);
  c.width = p.getInRange("width", c.width, 16, 4096);
  c.height = p.getInRange("height", c.height, 16, 4096);
  c.hfov = degrees(p, "hfov_deg", c.hfov, 10.0, 170.0);
  c.mount = parseMount(p.child("mount"), c.mount);
  c.timing = parseTiming(p, c.timing);
  c.depth_stamp_offset = p.getInRange("depth_stamp_offset", c.depth_stamp_offset, -0.1, 0.1);
  c.depth_stamp_jitter = p.getInRange("depth_stamp_jitter", c.depth_stamp_jitter, 0.0, 0.05);
  c.depth_encoding = p.getChoice("depth_encoding", c.depth_encoding, {"16UC1", "32FC1"});
  c.depth_min = readPositive(p, "depth_min", c.depth_min);
  c.depth_max = readPositive(p, "depth_max", c.depth_max);
  if (c.depth_max <= c.depth_min) p.fail("depth_max", "a range above depth_min");
  if (c.depth_max > 65.0 && c.depth_encoding == "16UC1") p.fail("depth_max", "at most 65 m with 16UC1 depth");
  c.baseline = readPositive(p, "baseline", c.baseline);
  c.disparity_noise = readNonNegative(p, "disparity_noise", c.disparity_noise);
  c.speckle_probability = p.getInRange("speckle_probability", c.speckle_probability, 0.0, 0.5);
  c.speckle_radius = p.getInRange("speckle_radius", c.speckle_radius, 0, 20);
  c.pixel_noise = p.getInRange("pixel_noise", c.pixel_noise, 0.0, 50.0);
  c.near_clip = readPositive(p, "near_clip", c.near_clip);
  c.far_clip = readPositive(p, "far_clip", c.far_clip);
  if (c.near_clip >= c.depth_min) p.fail("near_clip", "a distance below depth_min");
  if (c.far_clip <= c.depth_max) p.fail("far_clip", "a distance above depth_max");
  c.shadow_map_size = p.getInRange("shadow_map_size", c.shadow_map_size, 256, 8192);
  const YamlParams sun = p.child("sun");
  c.sun.azimuth = sun.getInRange("azimuth", c.sun.azimuth, -2 * M_PI, 2 * M_PI);
  c.sun.elevation = sun.getInRange("elevation", c.sun.elevation, 0.05, M_PI / 2);
  c.sun.intensity = sun.getInRange("intensity", c.sun.intensity, 0.0, 4.0);
  sun.rejectUnknownKeys();
  p.rejectUnknownKeys();
  return c;
}

//! The range and beam keys both LiDARs have.
template <class Config>
void parseRangeAndBeam(const YamlParams& p, Config& l) {
  l.range_min = readNonNegative(p, "range_min", l.range_min);
  l.range_max = readPositive(p, "range_max", l.range_max);
  if (l.range_max <= l.range_min) p.fail("range_max", "a range above range_min");
  l.range_noise = readNonNegative(p, "range_noise", l.range_noise);
  l.beam_divergence = readNonNegative(p, "beam_divergence", l.beam_divergence);
  l.beam_exit_diameter = readNonNegative(p, "beam_exit_diameter", l.beam_exit_diameter);
}

LidarConfig parseLidar(const YamlParams& p) {
  LidarConfig l;
  l.enabled = p.get("enabled", l.enabled);
  l.mount = parseMount(p.child("mount"), l.mount);
  l.timing = parseTiming(p, l.timing);
  l.fov = degrees(p, "fov_deg", l.fov, 1.0, 360.0);
  l.resolution = degrees(p, "resolution_deg", l.resolution, 0.05, 10.0);
  parseRangeAndBeam(p, l);
  l.range_bias = p.getInRange("range_bias", l.range_bias, -0.5, 0.5);
  p.rejectUnknownKeys();
  return l;
}

Lidar3dConfig parseLidar3d(const YamlParams& p) {
  Lidar3dConfig l;
  l.enabled = p.get("enabled", l.enabled);
  l.mount = parseMount(p.child("mount"), l.mount);
  l.timing = parseTiming(p, l.timing);
  l.rings = p.getInRange("rings", l.rings, 1, 256);
  l.vfov_min = degrees(p, "vfov_min_deg", l.vfov_min, -89.0, 89.0);
  l.vfov_max = degrees(p, "vfov_max_deg", l.vfov_max, -89.0, 89.0);
  if (l.vfov_max < l.vfov_min || (l.rings > 1 && l.vfov_max == l.vfov_min))
    p.fail("vfov_max_deg", "an angle above vfov_min_deg");
  l.hfov = degrees(p, "hfov_deg", l.hfov, 1.0, 360.0);
  l.resolution = degrees(p, "resolution_deg", l.resolution, 0.05, 10.0);
  parseRangeAndBeam(p, l);
  p.rejectUnknownKeys();
  return l;
}

}  // namespace

SensorsConfig parseSensorsConfig(const YamlParams& sensors) {
  SensorsConfig s;
  s.camera = parseCamera(sensors.child("camera"));
  s.lidar = parseLidar(sensors.child("lidar"));
  s.lidar3d = parseLidar3d(sensors.child("lidar3d"));
  const YamlParams odom = sensors.child("odometry");
  s.odometry.enabled = odom.get("enabled", s.odometry.enabled);
  s.odometry.timing = parseTiming(odom, s.odometry.timing);
  odom.rejectUnknownKeys();
  sensors.rejectUnknownKeys();
  return s;
}

}  // namespace ob::sim
