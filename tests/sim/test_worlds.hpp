#pragma once
// Small worlds for the sim tests, built in code so each test states exactly what is in it: world and
// sensor configs as a scenario file would give them, without the file.

#include "sim/sensor_config.hpp"
#include "sim/world_config.hpp"

namespace ob::test {

//! A flat, empty ground of sx × sy metres from the origin; robot at (1, 1), facing +x.
inline sim::WorldConfig emptyWorld(double sx = 20.0, double sy = 20.0) {
  sim::WorldConfig w;
  w.file = "test";
  w.ground.size = {sx, sy};
  w.rows.count = 0;
  w.robot.start = {1.0, 1.0};
  return w;
}

inline sim::ObstacleConfig crate(double x, double y, double sx, double sy, double h, double yaw = 0.0) {
  sim::ObstacleConfig o;
  o.kind = sim::ObstacleKind::kCrate;
  o.position = {x, y};
  o.size = {sx, sy, h};
  o.yaw = yaw;
  o.colour = sim::defaultColour(o.kind);
  return o;
}

inline sim::ObstacleConfig post(double x, double y, double radius, double height) {
  sim::ObstacleConfig o;
  o.kind = sim::ObstacleKind::kPost;
  o.position = {x, y};
  o.radius = radius;
  o.length = height;
  o.colour = sim::defaultColour(o.kind);
  return o;
}

inline sim::ObstacleConfig rock(double x, double y, double sx, double sy, double h) {
  sim::ObstacleConfig o;
  o.kind = sim::ObstacleKind::kRock;
  o.position = {x, y};
  o.size = {sx, sy, h};
  o.colour = sim::defaultColour(o.kind);
  return o;
}

inline sim::PatchConfig grass(double x0, double y0, double x1, double y1, double density, double height,
                              double height_std) {
  sim::PatchConfig p;
  p.kind = sim::PatchKind::kGrass;
  p.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  p.density = density;
  p.height_mean = height;
  p.height_std = height_std;
  p.colour = sim::defaultColour(p.kind);
  p.slowdown = sim::defaultSlowdown(p.kind);
  return p;
}

//! Sensors without noise, jitter, drops or latency.
inline sim::SensorsConfig exactSensors() {
  sim::SensorsConfig s;
  s.camera.disparity_noise = 0;
  s.camera.speckle_probability = 0;
  s.camera.pixel_noise = 0;
  s.camera.timing = {15.0, 0.0, 0.0, 0.0};
  s.camera.depth_stamp_jitter = 0;
  s.lidar.range_noise = 0;
  s.lidar.timing = {25.0, 0.0, 0.0, 0.0};
  return s;
}

}  // namespace ob::test
