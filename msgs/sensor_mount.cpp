#include "msgs/sensor_mount.hpp"

namespace ob::msgs {

Pose SensorMount::pose() const {
  Pose p;
  p.position = {x, y, z};
  p.orientation = Quaternion::fromRPY(roll, pitch, yaw);
  return p;
}

}  // namespace ob::msgs
