#pragma once
// Small worlds for the sim tests, built in code so each test states exactly what is in it.

#include "sim/sensor_config.hpp"
#include "sim/world_config.hpp"

namespace ob::sim::test {

//! A flat, empty ground of sx × sy metres from the origin; robot at (1, 1), facing +x.
inline WorldConfig emptyWorld(double sx = 20.0, double sy = 20.0) {
  WorldConfig w;
  w.file = "test";
  w.ground.size = {sx, sy};
  w.rows.count = 0;
  w.robot.start = {1.0, 1.0};
  return w;
}

inline ObstacleConfig crate(double x, double y, double sx, double sy, double h, double yaw = 0.0) {
  ObstacleConfig o;
  o.kind = ObstacleKind::kCrate;
  o.position = {x, y};
  o.size = {sx, sy, h};
  o.yaw = yaw;
  o.colour = defaultColour(o.kind);
  return o;
}

inline ObstacleConfig post(double x, double y, double radius, double height) {
  ObstacleConfig o;
  o.kind = ObstacleKind::kPost;
  o.position = {x, y};
  o.radius = radius;
  o.length = height;
  o.colour = defaultColour(o.kind);
  return o;
}

inline ObstacleConfig rock(double x, double y, double sx, double sy, double h) {
  ObstacleConfig o;
  o.kind = ObstacleKind::kRock;
  o.position = {x, y};
  o.size = {sx, sy, h};
  o.colour = defaultColour(o.kind);
  return o;
}

inline PatchConfig grass(double x0, double y0, double x1, double y1, double density, double height,
                         double height_std) {
  PatchConfig p;
  p.kind = PatchKind::kGrass;
  p.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  p.density = density;
  p.height_mean = height;
  p.height_std = height_std;
  p.colour = defaultColour(p.kind);
  p.slowdown = defaultSlowdown(p.kind);
  return p;
}

//! Sensors without noise, jitter, drops or latency.
inline SensorsConfig exactSensors() {
  SensorsConfig s;
  s.camera.disparity_noise = 0;
  s.camera.speckle_probability = 0;
  s.camera.pixel_noise = 0;
  s.camera.timing = {15.0, 0.0, 0.0, 0.0};
  s.camera.depth_stamp_jitter = 0;
  s.lidar.range_noise = 0;
  s.lidar.timing = {25.0, 0.0, 0.0, 0.0};
  return s;
}

}  // namespace ob::sim::test
