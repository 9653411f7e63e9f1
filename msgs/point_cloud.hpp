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

//! A sensor_msgs/PointCloud2, as a value type: x, y, z always; intensity, ring and time as the
//! Velodyne driver publishes them (velodyne_pointcloud's PointXYZIRT) when a spinning LiDAR fills
//! them. Organised when height > 1 (row-major, height x width, as depth_image_proc publishes it);
//! unorganised clouds have height 1. is_dense is false when any point may be NaN.
//!
//! The optional channels cost a cloud that does not use them nothing: each is either empty or
//! holds exactly one value per point, index-aligned with `points` (hasIntensity() etc.). Code
//! that drops or reorders points must do the same to every channel that is filled
//! (keepPoints() does it).
struct PointCloud {
  Header header;
  std::uint32_t height = 1;
  std::uint32_t width = 0;
  bool is_dense = true;
  std::vector<Point32> points;
  //! Return strength [0..255], the driver's calibrated reflectivity scale; empty: no field.
  std::vector<float> intensity;
  //! Laser (ring) index, 0 = the lowest beam; empty: no field.
  std::vector<std::uint16_t> ring;
  //! [s] when the point was measured, relative to header.stamp (the start of the sweep), as the
  //! VLP-16 driver's `time` field; empty: every point at header.stamp.
  std::vector<float> time;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool hasIntensity() const { return !intensity.empty(); }
  bool hasRing() const { return !ring.empty(); }
  bool hasTime() const { return !time.empty(); }
  //! True when every filled channel has one value per point.
  bool channelsConsistent() const {
    const auto ok = [&](std::size_t n) { return n == 0 || n == points.size(); };
    return ok(intensity.size()) && ok(ring.size()) && ok(time.size());
  }
  //! Keeps the points (and their channel values) for which keep(i) is true, in order; the cloud
  //! becomes unorganised (height 1) when any point goes.
  template <class Keep>
  void keepPoints(Keep keep) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!keep(i)) continue;
      points[out] = points[i];
      if (!intensity.empty()) intensity[out] = intensity[i];
      if (!ring.empty()) ring[out] = ring[i];
      if (!time.empty()) time[out] = time[i];
      ++out;
    }
    if (out == points.size()) return;
    points.resize(out);
    if (!intensity.empty()) intensity.resize(out);
    if (!ring.empty()) ring.resize(out);
    if (!time.empty()) time.resize(out);
    height = 1;
    width = static_cast<std::uint32_t>(out);
  }
};

}  // namespace ob::msgs
