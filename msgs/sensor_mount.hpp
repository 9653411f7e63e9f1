#pragma once

#include "msgs/geometry.hpp"

namespace ob::msgs {

//! A sensor's mounting on the robot: the pose of its frame in base_link, as x y z [m] and roll
//! pitch yaw [rad] (ZYX, REP 103: x forward, y left, z up; a positive pitch tilts the sensor's x
//! axis down). The simulator places its sensors with it and the perception pipeline reads it.
struct SensorMount {
  double x = 0.0, y = 0.0, z = 0.0;           // [m], base_link
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  // [rad]
  //! The mount as a pose of the sensor frame in base_link.
  Pose pose() const;
};

}  // namespace ob::msgs
