#pragma once

#include <optional>
#include <string>

#include "msgs/geometry.hpp"
#include "msgs/laser_scan.hpp"

namespace ob::costmap {

//! A laser scan with the laser's pose, as a file for `orchard-bench costmap --scan` (YAML; JSON
//! is valid YAML too):
//!
//!   topic: scan                      # routed like a ROS topic (default "scan")
//!   stamp: 0.0                       # [s] sim time (default 0)
//!   laser_pose: {x: 4.0, y: 2.5, z: 0.4, roll: 0.0, pitch: 0.0, yaw: 0.0}   # [m, rad], global frame
//!   robot_pose: {x: 4.0, y: 2.5, yaw: 0.0}   # optional; default: the laser's x, y, yaw
//!   scan:
//!     frame_id: laser
//!     angle_min: -2.356194           # [rad]
//!     angle_max: 2.356194
//!     angle_increment: 0.008726646
//!     time_increment: 0.0            # [s] optional
//!     scan_time: 0.04                # [s] optional
//!     range_min: 0.5                 # [m]
//!     range_max: 20.0
//!     ranges: [1.25, .inf, .nan, ...]   # [m]; .inf / .nan (or "inf", "nan", null) allowed
//!     intensities: [...]             # optional
struct ScanFile {
  std::string topic = "scan";
  msgs::LaserScan scan;
  msgs::TransformStamped laser_in_global;  // header.frame_id empty: the costmap's global frame
  std::optional<msgs::Pose2D> robot_pose;
};

//! Reads a scan file; errors are UserErrors `FILE:LINE: KEY: expected ...`.
ScanFile loadScanFile(const std::string& path);
//! Writes one in the format above (ranges with 6 significant digits; inf/nan as .inf/.nan).
std::string formatScanFile(const ScanFile& scan_file);

}  // namespace ob::costmap
