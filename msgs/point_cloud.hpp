#pragma once

#include <cstdint>
#include <vector>

#include "msgs/time.hpp"

namespace ob::msgs {

//! One point [m] in the cloud's frame. NaN coordinates mark an invalid point of an organised
//! cloud (depth_image_proc semantics).
struct Point32 {
  float x = 0.0F;
  float y = 0.0F;
  float z = 0.0F;
};

//! An xyz sensor_msgs/PointCloud2, as a value type. Organised when height > 1 (row-major,
//! height x width, as depth_image_proc publishes it); unorganised clouds have height 1.
//! is_dense is false when any point may be NaN.
struct PointCloud {
  Header header;
  std::uint32_t height = 1;
  std::uint32_t width = 0;
  bool is_dense = true;
  std::vector<Point32> points;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

}  // namespace ob::msgs
