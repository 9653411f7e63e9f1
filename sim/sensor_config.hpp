#pragma once
// The `sensors:` section of a scenario: camera (OAK-D-like), 2-D LiDAR (SICK LMS111), optional
// 3-D LiDAR, and wheel odometry, each with its timing on the sim clock. Defaults are the paper's
// robot (shared/reference/perception.md).

#include <cstdint>
#include <string>

#include "common/yaml_params.hpp"
#include "msgs/sensor_mount.hpp"

namespace ob::sim {

//! When a sensor samples and when its message arrives, on the sim clock.
struct SensorTiming {
  double rate = 10.0;             // [Hz] nominal capture rate
  double latency = 0.0;           // [s] from capture (the header stamp) to delivery
  double jitter = 0.0;            // [s] std dev of the capture time around its nominal slot
  double drop_probability = 0.0;  // [0, 1) probability that a capture is lost
};

struct SunConfig {
  double azimuth = 2.4;    // [rad] direction the light comes from, counter-clockwise from +x
  double elevation = 0.9;  // [rad] above the horizon
  double intensity = 1.0;  // [-] scale of the direct light (ambient sky light stays at 0.35)
};

struct CameraConfig {
  bool enabled = true;
  int width = 640;                   // [px]
  int height = 400;                  // [px]
  double hfov = 1.2566370614359172;  // [rad] horizontal field of view (72°, OAK-D stereo)
  msgs::SensorMount mount{0.30, 0.0, 0.62, 0.0, 0.25, 0.0};
  SensorTiming timing{15.0, 0.05, 0.001, 0.0};
  double depth_stamp_offset = 0.003;     // [s] depth stamp minus RGB stamp (different sensors)
  double depth_stamp_jitter = 0.001;     // [s] std dev of that offset per frame
  std::string depth_encoding = "16UC1";  // 16UC1 [mm] or 32FC1 [m]
  double depth_min = 0.7;                // [m] closer is invalid (95 px disparity search at 800P)
  double depth_max = 10.0;               // [m] farther is invalid
  double baseline = 0.075;               // [m] stereo baseline B
  double disparity_noise = 0.1;          // [px] std dev of the disparity; sigma_z = z²/(f·B)·this
  double speckle_probability = 0.002;    // per pixel: centre of an invalid blob
  int speckle_radius = 2;                // [px] max radius of a dropout blob
  double pixel_noise = 2.0;              // [0..255] std dev of RGB sensor noise
  double near_clip = 0.05;               // [m] rendering near plane
  double far_clip = 120.0;               // [m] rendering far plane
  int shadow_map_size = 2048;            // [texels] per side of the sun's shadow map
  SunConfig sun;
};

struct LidarConfig {
  bool enabled = true;
  msgs::SensorMount mount{0.42, 0.0, 0.40, 0.0, 0.0, 0.0};
  SensorTiming timing{25.0, 0.01, 0.0005, 0.0};
  double fov = 4.71238898038469;             // [rad] 270°, centred on the sensor's x axis
  double resolution = 0.008726646259971648;  // [rad] 0.5°: 541 beams
  double range_min = 0.5;                    // [m]
  double range_max = 20.0;                   // [m]
  double range_noise = 0.012;                // [m] std dev (statistical error)
  double range_bias = 0.0;                   // [m] systematic error
  double beam_divergence = 0.015;            // [rad] beam diameter grows by this per metre
  double beam_exit_diameter = 0.008;         // [m] beam diameter at the sensor
};

//! A spinning multi-ring LiDAR (Velodyne VLP-16-like defaults).
struct Lidar3dConfig {
  bool enabled = false;
  msgs::SensorMount mount{0.0, 0.0, 0.75, 0.0, 0.0, 0.0};
  SensorTiming timing{10.0, 0.05, 0.0005, 0.0};
  int rings = 16;
  double vfov_min = -0.2617993877991494;     // [rad] -15°
  double vfov_max = 0.2617993877991494;      // [rad] +15°
  double hfov = 6.283185307179586;           // [rad] 360°
  double resolution = 0.003490658503988659;  // [rad] 0.2° horizontal
  double range_min = 0.5;                    // [m]
  double range_max = 100.0;                  // [m]
  double range_noise = 0.03;                 // [m]
  double beam_divergence = 0.003;            // [rad]
  double beam_exit_diameter = 0.009;         // [m]
};

struct OdometryConfig {
  bool enabled = true;
  SensorTiming timing{50.0, 0.0, 0.0, 0.0};
};

struct SensorsConfig {
  CameraConfig camera;
  LidarConfig lidar;
  Lidar3dConfig lidar3d;
  OdometryConfig odometry;
};

//! Reads the `sensors:` mapping (absent: every default). Angles in the file are in degrees where
//! the key says so (`hfov_deg`, `pitch_deg`...), radians otherwise. Throws UserError.
SensorsConfig parseSensorsConfig(const YamlParams& sensors);

}  // namespace ob::sim
