#pragma once

#include <optional>
#include <string>

#include "msgs/geometry.hpp"
#include "msgs/laser_scan.hpp"

namespace ob::costmap {

//! A laser scan with the laser's pose: what `orchard-bench render` writes as scan_NNNN.json and
//! `orchard-bench costmap --scan` reads. JSON (so YAML too); the sensor_msgs/LaserScan fields under
//! their message names, beside the poses at the scan's stamp:
//!
//!   {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": "laser"},
//!    "angle_min": -2.356194, "angle_max": 2.356194, "angle_increment": 0.008726646,   [rad]
//!    "time_increment": 0, "scan_time": 0.04,                          [s] optional
//!    "range_min": 0.5, "range_max": 20,                               [m]
//!    "ranges": [1.25, "inf", "nan", ...],   [m]; "inf"/"nan", .inf/.nan or null for non-finite
//!    "intensities": [...],                                            optional
//!    "topic": "scan",                       routed like a ROS topic (default "scan")
//!    "laser_pose": {"x": 4, "y": 2.5, "z": 0.4, "roll": 0, "pitch": 0, "yaw": 0},
//!    "robot_pose": {"x": 3.58, "y": 2.5, "yaw": 0}}   optional; default the laser's x, y, yaw
//!
//! laser_pose [m, rad] is the laser frame in the costmap's global frame (render: the world frame,
//! which is the map frame and, as render has no odometry drift, odom too); robot_pose is base_link
//! there. The older costmap-side layout, the LaserScan fields under `scan:` with `frame_id` in it and
//! `stamp: SECONDS` at the top (tests/pipeline/costmap/fixtures/orchard_scan.yaml), is still read.
struct ScanFile {
  std::string topic = "scan";
  msgs::LaserScan scan;
  msgs::TransformStamped laser_in_global;  // header.frame_id empty: the costmap's global frame
  std::optional<msgs::Pose2D> robot_pose;
};

//! Reads a scan file (either layout); errors are UserErrors `FILE:LINE: KEY: expected ...`.
ScanFile loadScanFile(const std::string& path);
//! Writes one as the JSON above (numbers as the shortest text that reads back exactly; non-finite
//! values as "inf", "-inf", "nan").
std::string formatScanFile(const ScanFile& scan_file);

}  // namespace ob::costmap
