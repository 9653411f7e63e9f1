#pragma once

#include <cstddef>
#include <vector>

#include "msgs/time.hpp"

namespace ob::msgs {

//! sensor_msgs/LaserScan. Beam i points at angle_min + i * angle_increment [rad] about +z of
//! header.frame_id. A range outside [range_min, range_max] is not a valid return; +inf means
//! "nothing within range_max" (REP 117), NaN a measurement error.
struct LaserScan {
  Header header;
  float angle_min = 0.0F;          // [rad]
  float angle_max = 0.0F;          // [rad]
  float angle_increment = 0.0F;    // [rad]
  float time_increment = 0.0F;     // [s] between beams
  float scan_time = 0.0F;          // [s] between scans
  float range_min = 0.0F;          // [m]
  float range_max = 0.0F;          // [m]
  std::vector<float> ranges;       // [m]
  std::vector<float> intensities;  // device units, may be empty

  std::size_t size() const { return ranges.size(); }
  double angle(std::size_t i) const {
    return static_cast<double>(angle_min) + static_cast<double>(i) * angle_increment;
  }
};

}  // namespace ob::msgs
