#include "runner/sim_bridge.hpp"

#include <stdexcept>

#include "runner/run_metrics.hpp"
#include "sim/simulator.hpp"

namespace ob::runner {

msgs::Pose2D SimRobot::pose() const { return sim_.robot().pose(); }

msgs::Twist SimRobot::velocity() const {
  msgs::Twist t;
  t.linear.x = sim_.robot().linearVelocity();
  t.angular.z = sim_.robot().angularVelocity();
  return t;
}

void SimRobot::command(const msgs::Twist& cmd) { sim_.setCommand(cmd); }

void CostmapFanOut::addPointCloud(const std::string& topic, const msgs::PointCloud& cloud,
                                  const msgs::Point& origin) {
  for (costmap::CostmapStack* s : stacks_) {
    if (cloud.header.frame_id == s->getGlobalFrameID()) {
      s->addPointCloud(topic, cloud, origin);
    } else {
      msgs::PointCloud relabelled = cloud;
      relabelled.header.frame_id = s->getGlobalFrameID();
      s->addPointCloud(topic, relabelled, origin);
    }
  }
}

void CostmapFanOut::addLaserScan(const std::string& topic, const msgs::LaserScan& scan,
                                 const msgs::TransformStamped& laser_in_global) {
  for (costmap::CostmapStack* s : stacks_) {
    msgs::TransformStamped tf = laser_in_global;
    tf.header.frame_id = s->getGlobalFrameID();
    s->addLaserScan(topic, scan, tf);
  }
}

CameraFeed::CameraFeed(sim::Simulator& sim, perception::PerceptionPipeline& pipeline,
                       SegmentationTally& tally)
    : sim_(sim),
      pipeline_(pipeline),
      tally_(tally),
      sync_(pipeline.config(), pipeline.segmenter().needsLabels()) {
  sync_.setCallback([this](const perception::ImageConstPtr& rgb, const perception::ImageConstPtr& depth,
                           const perception::ImageConstPtr& labels) { onSynced(rgb, depth, labels); });
}

void CameraFeed::add(sim::CameraFrame frame) {
  pipeline_.setCameraInfo(frame.info);
  if (!frame.rendered) {
    // Headers only: onSynced() renders the frames of the sets that pass. The frame is kept
    // before its images go in, since a set may complete with them, and the oldest is let go after.
    const auto rgb = std::make_shared<const msgs::Image>(frame.rgb);
    const auto depth = std::make_shared<const msgs::Image>(frame.depth);
    const auto labels = std::make_shared<const msgs::Image>(frame.labels);
    const msgs::Time rgb_stamp = frame.rgb.header.stamp, depth_stamp = frame.depth.header.stamp;
    unrendered_.push_back({std::move(frame), rgb_stamp, depth_stamp});
    sync_.addImage(rgb);
    sync_.addDepth(depth);
    sync_.addLabels(labels);
    while (unrendered_.size() > kUnrenderedKept) unrendered_.pop_front();
    return;
  }
  auto labels = std::make_shared<const msgs::Image>(std::move(frame.labels));
  tally_.rememberFrame(labels, std::make_shared<const std::vector<std::uint32_t>>(std::move(frame.objects)));
  sync_.addImage(std::make_shared<const msgs::Image>(std::move(frame.rgb)));
  sync_.addDepth(std::make_shared<const msgs::Image>(std::move(frame.depth)));
  sync_.addLabels(labels);
}

CameraFeed::Unrendered& CameraFeed::renderedWith(msgs::Time stamp, bool is_depth) {
  for (auto& f : unrendered_) {
    if ((is_depth ? f.depth_stamp : f.rgb_stamp) == stamp) {
      sim_.render(f.frame);
      return f;
    }
  }
  throw std::logic_error("runner: no camera frame with stamp " + std::to_string(stamp.ns) +
                         " ns to render (kept " + std::to_string(unrendered_.size()) + ")");
}

void CameraFeed::onSynced(const perception::ImageConstPtr& rgb, const perception::ImageConstPtr& depth,
                          const perception::ImageConstPtr& labels) {
  if (!rgb->data.empty()) {  // an eager frame
    pipeline_.addSyncedFrame(rgb, depth, labels);
    return;
  }
  Unrendered& color = renderedWith(rgb->header.stamp, false);
  auto truth = std::make_shared<const msgs::Image>(std::move(color.frame.labels));
  tally_.rememberFrame(truth,
                       std::make_shared<const std::vector<std::uint32_t>>(std::move(color.frame.objects)));
  const auto rendered_rgb = std::make_shared<const msgs::Image>(std::move(color.frame.rgb));
  Unrendered& range = renderedWith(depth->header.stamp, true);
  const auto rendered_depth = std::make_shared<const msgs::Image>(std::move(range.frame.depth));
  pipeline_.addSyncedFrame(rendered_rgb, rendered_depth, labels ? truth : nullptr);
}

msgs::Pose pose3(const msgs::Pose2D& p) {
  msgs::Pose out;
  out.position = {p.x, p.y, 0.0};
  out.orientation = msgs::Quaternion::fromYaw(p.theta);
  return out;
}

}  // namespace ob::runner
