#pragma once

#include <vector>

#include "pipeline/costmap/costmap_stack.hpp"
#include "pipeline/perception/perception_pipeline.hpp"

namespace ob::perception {

//! Feeds the pipeline's output into one or more costmap::CostmapStacks (e.g. the local and the
//! global costmap): each stack routes a topic to the layers whose observation sources subscribe
//! to it, as ROS subscriptions would. The stacks must outlive the sink.
class CostmapStackSink : public CostmapSink {
 public:
  explicit CostmapStackSink(costmap::CostmapStack& stack) : stacks_{&stack} {}
  explicit CostmapStackSink(std::vector<costmap::CostmapStack*> stacks) : stacks_(std::move(stacks)) {}

  void addPointCloud(const std::string& topic, const msgs::PointCloud& cloud_in_global,
                     const msgs::Point& sensor_origin_in_global) override {
    for (auto* stack : stacks_) stack->addPointCloud(topic, cloud_in_global, sensor_origin_in_global);
  }
  void addLaserScan(const std::string& topic, const msgs::LaserScan& scan,
                    const msgs::TransformStamped& laser_in_global) override {
    for (auto* stack : stacks_) stack->addLaserScan(topic, scan, laser_in_global);
  }

 private:
  std::vector<costmap::CostmapStack*> stacks_;
};

}  // namespace ob::perception
