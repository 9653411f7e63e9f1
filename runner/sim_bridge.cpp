#include "runner/sim_bridge.hpp"

#include <cmath>
#include <stdexcept>

#include "msgs/pose2d.hpp"
#include "runner/robot_frames.hpp"
#include "runner/run_metrics.hpp"
#include "sim/simulator.hpp"

namespace ob::runner {

msgs::Pose2D SimRobot::pose() const { return frames_.mapPose(); }

msgs::Pose2D SimRobot::localPose() const { return frames_.odomPose(); }

msgs::Pose2D SimRobot::localInGlobal() const { return frames_.mapToOdom(); }

msgs::Twist SimRobot::velocity() const { return frames_.velocity(); }

void SimRobot::command(const msgs::Twist& cmd) { sim_.setCommand(cmd); }

namespace {

//! Quaternion product a·b (Hamilton).
msgs::Quaternion multiply(const msgs::Quaternion& a, const msgs::Quaternion& b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

}  // namespace

std::optional<msgs::Pose2D> CostmapFanOut::transformFor(const costmap::CostmapStack& stack,
                                                        const std::string& frame, msgs::Time stamp) {
  if (frame == stack.getGlobalFrameID() || frames_ == nullptr || frames_->perfect()) return msgs::Pose2D{};
  if (frame == msgs::frames::kOdom && stack.getGlobalFrameID() == msgs::frames::kMap) {
    auto t = frames_->mapToOdomAt(stamp);
    if (!t) ++dropped_no_transform_;
    return t;
  }
  throw std::logic_error("CostmapFanOut: no transform from " + frame + " to " + stack.getGlobalFrameID() +
                         " (the robot's frames are map, odom, base_link)");
}

void CostmapFanOut::addPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud,
                                  const msgs::Point& origin) {
  for (costmap::CostmapStack* s : stacks_) {
    if (cloud.header.frame_id == s->getGlobalFrameID()) {
      s->addPointCloud(topic, cloud, origin);
      continue;
    }
    const auto t = transformFor(*s, cloud.header.frame_id, cloud.header.stamp);
    if (!t) continue;
    const std::string frame = s->getGlobalFrameID();
    const bool identity = msgs::isIdentity(*t);
    const double c = std::cos(t->theta), sn = std::sin(t->theta);
    const msgs::Point moved_origin = identity ? origin
                                              : msgs::Point{t->x + c * origin.x - sn * origin.y,
                                                            t->y + sn * origin.x + c * origin.y, origin.z};
    const auto move = [cloud, t = *t, c, sn, identity, frame] {
      msgs::PointCloud m = cloud.get();
      m.header.frame_id = frame;
      if (!identity) {
        for (msgs::Point32& p : m.points) {
          const double x = p.x, y = p.y;  // NaN points stay NaN
          p.x = static_cast<float>(t.x + c * x - sn * y);
          p.y = static_cast<float>(t.y + sn * x + c * y);
        }
      }
      return m;
    };
    const msgs::Lazy<msgs::PointCloud> moved(msgs::Header{cloud.header.stamp, frame}, move);
    s->addPointCloud(topic, moved, moved_origin);
  }
}

void CostmapFanOut::addLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                                 const msgs::TransformStamped& laser_in_global) {
  for (costmap::CostmapStack* s : stacks_) {
    const auto t = transformFor(*s, laser_in_global.header.frame_id, scan.header.stamp);
    if (!t) continue;
    msgs::TransformStamped tf = laser_in_global;
    tf.header.frame_id = s->getGlobalFrameID();
    if (!msgs::isIdentity(*t)) {
      const double c = std::cos(t->theta), sn = std::sin(t->theta);
      const msgs::Vector3 p = laser_in_global.translation;
      tf.translation = {t->x + c * p.x - sn * p.y, t->y + sn * p.x + c * p.y, p.z};
      tf.rotation = multiply(msgs::Quaternion::fromYaw(t->theta), laser_in_global.rotation);
    }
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
      if (!f.frame.rendered) {
        sim_.render(f.frame);
        std::vector<float>().swap(f.frame.true_depth);  // the pipeline gets no exact depth
      }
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

}  // namespace ob::runner
