#pragma once
// Helpers shared by the costmap tests: messages built from a few numbers, a layer that paints a
// fixed ASCII grid, and side-by-side failure messages.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/point_cloud.hpp"
#include "pipeline/costmap/costmap_layer.hpp"
#include "pipeline/costmap/layered_costmap.hpp"
#include "tests/support/ascii_costmap.hpp"

namespace ob::test {

//! "input / output / expected" block for EXPECT_EQ(toAscii(...), normalize(...)) << ...
inline std::string sideBySide(const std::string& input, const costmap::Costmap2D& output,
                              const std::string& expected) {
  return "\ninput:\n" + normalize(input) + "output:\n" + toAscii(output) + "expected:\n" +
         normalize(expected);
}

//! A laser frame at (x, y, z) with heading yaw, in the global frame.
inline msgs::TransformStamped laserAt(double x, double y, double z = 0.0, double yaw = 0.0, double t = 0.0) {
  msgs::TransformStamped tf;
  tf.header.stamp = msgs::Time::fromSeconds(t);
  tf.child_frame_id = "laser";
  tf.translation = {x, y, z};
  tf.rotation = msgs::Quaternion::fromYaw(yaw);
  return tf;
}

//! A scan with one beam per entry of `ranges`, from angle_min in steps of angle_increment.
inline msgs::LaserScan makeScan(std::vector<float> ranges, float angle_min, float angle_increment,
                                float range_max = 10.0F, float range_min = 0.0F, double t = 0.0) {
  msgs::LaserScan scan;
  scan.header.stamp = msgs::Time::fromSeconds(t);
  scan.header.frame_id = "laser";
  scan.angle_min = angle_min;
  scan.angle_increment = angle_increment;
  scan.angle_max =
      angle_min + angle_increment * static_cast<float>(ranges.size() > 0 ? ranges.size() - 1 : 0);
  scan.range_min = range_min;
  scan.range_max = range_max;
  scan.ranges = std::move(ranges);
  return scan;
}

//! An unorganised cloud of the given points, stamped t [s].
inline msgs::PointCloud makeCloud(const std::vector<msgs::Point32>& points, double t = 0.0) {
  msgs::PointCloud cloud;
  cloud.header.stamp = msgs::Time::fromSeconds(t);
  cloud.width = static_cast<std::uint32_t>(points.size());
  cloud.points = points;
  return cloud;
}

//! Points at the centres of the cells of `art` that hold `mark` (same geometry as fromAscii),
//! `per_cell` points each, at height z.
inline std::vector<msgs::Point32> pointsAt(const std::string& art, char mark, double resolution = 1.0,
                                           double origin_x = 0.0, double origin_y = 0.0, float z = 0.0F,
                                           int per_cell = 1) {
  std::vector<msgs::Point32> points;
  const auto rows = splitRows(art);
  for (unsigned r = 0; r < rows.size(); ++r) {
    for (unsigned x = 0; x < rows[r].size(); ++x) {
      if (rows[r][x] != mark) continue;
      const double wx = origin_x + (x + 0.5) * resolution;
      const double wy = origin_y + (rows.size() - 1 - r + 0.5) * resolution;
      for (int k = 0; k < per_cell; ++k) {
        points.push_back({static_cast<float>(wx), static_cast<float>(wy), z});
      }
    }
  }
  return points;
}

//! Appends a layer of type L (built from `args`) to `layered` and initializes it as `name`.
template <class L, class... Args>
L& addLayer(costmap::LayeredCostmap& layered, const std::string& name, Args&&... args) {
  auto& layer = static_cast<L&>(layered.addPlugin(std::make_unique<L>(std::forward<Args>(args)...)));
  layer.initialize(&layered, name);
  return layer;
}

//! A layer that writes a fixed grid into the master with max (a stand-in for the layers below),
//! and exposes CostmapLayer's combination helpers to the tests.
class PaintLayer : public costmap::CostmapLayer {
 public:
  explicit PaintLayer(std::string art = "") : art_(std::move(art)) {}

  void reset() override {}
  bool isClearable() const override { return false; }
  void updateBounds(double, double, double, double* min_x, double* min_y, double* max_x,
                    double* max_y) override {
    if (!enabled_) return;
    // The whole grid, every update.
    touch(getOriginX(), getOriginY(), min_x, min_y, max_x, max_y);
    touch(getOriginX() + getSizeInCellsX() * getResolution() - 1e-9,
          getOriginY() + getSizeInCellsY() * getResolution() - 1e-9, min_x, min_y, max_x, max_y);
  }
  void updateCosts(costmap::Costmap2D& master, int min_i, int min_j, int max_i, int max_j) override {
    updateWithMax(master, min_i, min_j, max_i, max_j);
  }
  //! Keeps the painted art across resizes of the master (when it still fits).
  void matchSize() override {
    CostmapLayer::matchSize();
    const auto rows = splitRows(art_);
    if (!rows.empty() && rows.size() == getSizeInCellsY() && rows[0].size() == getSizeInCellsX()) paint(art_);
  }
  //! Replaces the painted grid (same size as the master).
  void paint(const std::string& art) {
    const costmap::Costmap2D src = fromAscii(art, getResolution(), getOriginX(), getOriginY());
    for (unsigned y = 0; y < getSizeInCellsY(); ++y) {
      for (unsigned x = 0; x < getSizeInCellsX(); ++x) setCost(x, y, src.getCost(x, y));
    }
  }

  using CostmapLayer::updateWithAddition;
  using CostmapLayer::updateWithMax;
  using CostmapLayer::updateWithMaxWithoutUnknownOverwrite;
  using CostmapLayer::updateWithOverwrite;
  using CostmapLayer::updateWithTrueOverwrite;

 protected:
  void onInitialize() override {
    enabled_ = true;
    current_ = true;
    setDefaultValue(costmap::NO_INFORMATION);
    matchSize();
  }

 private:
  std::string art_;
};

}  // namespace ob::test
