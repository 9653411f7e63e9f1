#include "pipeline/perception/perception_pipeline.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

#include "common/error.hpp"
#include "pipeline/perception/depth_cloud.hpp"
#include "pipeline/perception/masked_depth.hpp"
#include "pipeline/perception/rigid_transform.hpp"

namespace ob::perception {
namespace {

msgs::SensorMount readMount(const YamlParams& p, const std::string& key, const msgs::SensorMount& fallback) {
  if (!p.has(key)) return fallback;
  const std::vector<double> v = p.getList<double>(key, {});
  if (v.size() != 6) p.fail(key, "[x, y, z, roll, pitch, yaw] ([m], [rad]), six numbers");
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

std::string normaliseTopic(std::string topic) {
  while (!topic.empty() && topic.front() == '/') topic.erase(topic.begin());
  return topic;
}

}  // namespace

msgs::Pose PerceptionConfig::cameraOpticalInBase() const {
  msgs::Pose optical_in_link;
  optical_in_link.orientation = opticalFromCameraLink();
  return compose(camera_mount.pose(), optical_in_link);
}

PerceptionConfig PerceptionConfig::fromParams(const YamlParams& root, const std::string& base_dir) {
  const YamlParams p = root.child("perception").child("ros__parameters");
  PerceptionConfig c;
  c.global_frame = p.get<std::string>("global_frame", c.global_frame);
  c.robot_base_frame = p.get<std::string>("robot_base_frame", c.robot_base_frame);
  c.sync_queue_size = p.getInRange<unsigned>("sync_queue_size", c.sync_queue_size, 1U, 10000U);
  c.sync_slop = p.get("sync_slop", c.sync_slop);
  if (!(c.sync_slop <= 3600.0)) p.fail("sync_slop", "<= 3600 [s] (0: identical stamps only, < 0: unbounded)");
  c.sync_age_penalty = p.getInRange("sync_age_penalty", c.sync_age_penalty, 0.0, 100.0);
  c.segmentation_rate = p.getInRange("segmentation_rate", c.segmentation_rate, 0.0, 1000.0);
  c.segmenter = SegmenterConfig::fromParams(p, base_dir);
  const YamlParams cloud = p.child("cloud");
  c.min_range = cloud.getInRange("min_range", c.min_range, 0.0, 1000.0);
  c.max_range = cloud.getInRange("max_range", c.max_range, 0.0, 1000.0);
  c.voxel_size = cloud.getInRange("voxel_size", c.voxel_size, 0.0, 10.0);
  c.traversable_topic = p.get<std::string>("traversable_topic", c.traversable_topic);
  c.obstacle_topic = p.get<std::string>("obstacle_topic", c.obstacle_topic);
  c.scan_topic = p.get<std::string>("scan_topic", c.scan_topic);
  c.lidar3d_topic = p.get<std::string>("lidar3d_topic", c.lidar3d_topic);
  c.camera_mount = readMount(p, "camera_pose", c.camera_mount);
  c.laser_mount = readMount(p, "laser_pose", c.laser_mount);
  c.lidar3d_mount = readMount(p, "lidar3d_pose", c.lidar3d_mount);
  c.pose_buffer_length = p.getInRange("pose_buffer_length", c.pose_buffer_length, 0.01, 3600.0);
  c.transform_queue_size = p.getInRange<unsigned>("transform_queue_size", c.transform_queue_size, 1U, 1000U);
  c.transform_tolerance = p.getInRange("transform_tolerance", c.transform_tolerance, 0.0, 3600.0);
  if (c.max_range > 0.0 && c.max_range < c.min_range) p.fail("cloud", "max_range >= min_range");
  if (c.traversable_topic.empty()) p.fail("traversable_topic", "a topic name");
  // The project's own section (no Nav2 node): an unknown key is an error, with a hint.
  cloud.rejectUnknownKeys();
  p.rejectUnknownKeys();
  c.validate();
  return c;
}

void PerceptionConfig::validate() const {
  auto bad = [](const std::string& field, const std::string& expected) {
    throw UserError("perception: " + field + ": expected " + expected);
  };
  if (sync_queue_size == 0) bad("sync_queue_size", ">= 1");
  if (!(sync_slop <= 3600.0)) bad("sync_slop", "<= 3600 [s] (0: identical stamps only, < 0: unbounded)");
  if (!(sync_age_penalty >= 0.0)) bad("sync_age_penalty", ">= 0");
  if (!(segmentation_rate >= 0.0)) bad("segmentation_rate", ">= 0 [Hz]");
  if (!(min_range >= 0.0) || !(max_range >= 0.0)) bad("cloud.min_range/max_range", ">= 0 [m]");
  if (!(voxel_size >= 0.0)) bad("cloud.voxel_size", ">= 0 [m]");
  if (!(pose_buffer_length > 0.0)) bad("pose_buffer_length", "> 0 [s]");
  if (traversable_topic.empty()) bad("traversable_topic", "a topic name");
  if (transform_queue_size == 0) bad("transform_queue_size", ">= 1");
  if (!(transform_tolerance >= 0.0)) bad("transform_tolerance", ">= 0 [s]");
}

PerceptionPipeline::PerceptionPipeline(const PerceptionConfig& config, std::unique_ptr<Segmenter> segmenter,
                                       CostmapSink* sink)
    : config_(config),
      segmenter_(std::move(segmenter)),
      sink_(sink),
      poses_(config.pose_buffer_length, config.global_frame, config.robot_base_frame) {
  config_.validate();
  if (!segmenter_) throw std::invalid_argument("PerceptionPipeline: no segmenter");
  config_.traversable_topic = normaliseTopic(config_.traversable_topic);
  config_.obstacle_topic = normaliseTopic(config_.obstacle_topic);
  config_.scan_topic = normaliseTopic(config_.scan_topic);
  config_.lidar3d_topic = normaliseTopic(config_.lidar3d_topic);
  sync_ = std::make_unique<FrameSync>(config_, segmenter_->needsLabels());
  sync_->setCallback([this](const ImageConstPtr& rgb, const ImageConstPtr& depth,
                            const ImageConstPtr& labels) { addSyncedFrame(rgb, depth, labels); });
}

PerceptionPipeline::~PerceptionPipeline() = default;

void PerceptionPipeline::setCameraInfo(const msgs::CameraInfo& info) {
  pinholeFromCameraInfo(info);  // a camera info without focal length is an error now, not later
  camera_info_ = info;
  segmenter_->setCameraInfo(info);
}

void PerceptionPipeline::addOdometry(const msgs::Odometry& odom) { addPose(odom.header.stamp, odom.pose); }

void PerceptionPipeline::addPose(msgs::Time stamp, const msgs::Pose& base_in_global) {
  poses_.insert(stamp, base_in_global);
  retryWaiting();
}

void PerceptionPipeline::addImage(ImageConstPtr rgb) { sync_->addImage(std::move(rgb)); }
void PerceptionPipeline::addDepth(ImageConstPtr depth) { sync_->addDepth(std::move(depth)); }
void PerceptionPipeline::addLabels(ImageConstPtr labels) { sync_->addLabels(std::move(labels)); }

PerceptionStats PerceptionPipeline::stats() const {
  PerceptionStats s = stats_;
  s.lidar3d_points = *lidar3d_points_;
  s.synced_sets = sync_->syncedSets();
  s.skipped_by_rate = sync_->skippedByRate();
  return s;
}

namespace {

//! Keeps a message that waits for odometry at its stamp, the oldest let go past `limit`.
template <class Message>
void keepWaiting(std::deque<Message>& queue, Message message, std::size_t limit, std::uint64_t& dropped) {
  queue.push_back(std::move(message));
  if (queue.size() > limit) {
    queue.pop_front();
    ++dropped;
  }
}

//! Forwards what can be forwarded now; the rest keeps waiting, in order.
template <class Message, class Forward>
void retry(std::deque<Message>& queue, Forward forward) {
  std::deque<Message> waiting;
  waiting.swap(queue);
  for (auto& m : waiting)
    if (!forward(m)) queue.push_back(std::move(m));
}

//! Gives up the messages still waiting `tolerance` after their stamp.
template <class Message>
void expire(std::deque<Message>& queue, msgs::Time now, msgs::Duration tolerance, std::uint64_t& dropped) {
  while (!queue.empty() && now - queue.front().header.stamp > tolerance) {
    queue.pop_front();
    ++dropped;
  }
}

}  // namespace

std::optional<msgs::Pose> PerceptionPipeline::poseToForward(msgs::Time t, bool& dropped) {
  dropped = false;
  if (poses_.canLookup(t)) return poses_.lookup(t);
  if (!poses_.empty() && t < poses_.oldest()) {
    ++stats_.dropped_no_pose;
    dropped = true;
  }
  return std::nullopt;
}

void PerceptionPipeline::addLaserScan(msgs::Lazy<msgs::LaserScan> scan) {
  if (config_.scan_topic.empty() || sink_ == nullptr) return;
  if (!forwardScan(scan))
    keepWaiting(scans_waiting_, std::move(scan), 4 * config_.transform_queue_size,
                stats_.dropped_transform_queue);
}

bool PerceptionPipeline::forwardScan(const msgs::Lazy<msgs::LaserScan>& scan) {
  const msgs::Time t = scan.header.stamp;
  bool dropped = false;
  const std::optional<msgs::Pose> base = poseToForward(t, dropped);
  if (!base) return dropped;  // handled when dropped, else it waits for odometry at its stamp
  const msgs::Pose laser_in_global = compose(*base, config_.laser_mount.pose());
  msgs::TransformStamped tf;
  tf.header.stamp = t;
  tf.header.frame_id = config_.global_frame;
  tf.child_frame_id = scan.header.frame_id;
  tf.translation = laser_in_global.position;
  tf.rotation = laser_in_global.orientation;
  sink_->addLaserScan(config_.scan_topic, scan, tf);
  ++stats_.scans;
  return true;
}

void PerceptionPipeline::addPointCloud(msgs::Lazy<msgs::PointCloud> cloud) {
  if (config_.lidar3d_topic.empty() || sink_ == nullptr) return;
  if (!forwardLidar3d(cloud))
    keepWaiting(lidar3d_waiting_, std::move(cloud), config_.transform_queue_size,
                stats_.dropped_transform_queue);
}

namespace {

//! The finite points of a sensor-frame cloud, placed in `frame` with the sensor's pose there.
msgs::PointCloud finiteInGlobal(const msgs::PointCloud& cloud, const msgs::Pose& sensor_in_global,
                                const std::string& frame) {
  msgs::PointCloud finite = cloud;
  finite.keepPoints([&](std::size_t i) {
    const auto& p = cloud.points[i];
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  });
  finite.is_dense = true;
  return transformCloud(std::move(finite), sensor_in_global, frame);
}

}  // namespace

bool PerceptionPipeline::forwardLidar3d(const msgs::Lazy<msgs::PointCloud>& cloud) {
  bool dropped = false;
  const std::optional<msgs::Pose> base = poseToForward(cloud.header.stamp, dropped);
  if (!base) return dropped;
  const msgs::Pose sensor_in_global = compose(*base, config_.lidar3d_mount.pose());
  const msgs::Lazy<msgs::PointCloud> global(
      msgs::Header{cloud.header.stamp, config_.global_frame},
      [cloud, sensor_in_global, frame = config_.global_frame, points = lidar3d_points_] {
        msgs::PointCloud placed = finiteInGlobal(cloud.get(), sensor_in_global, frame);
        *points += placed.size();
        return placed;
      });
  sink_->addPointCloud(config_.lidar3d_topic, global, sensor_in_global.position);
  ++stats_.lidar3d_clouds;
  return true;
}

void PerceptionPipeline::addSyncedFrame(const ImageConstPtr& rgb, const ImageConstPtr& depth,
                                        const ImageConstPtr& labels) {
  placeAndQueue(processFrame(*rgb, *depth, labels.get(), false));
}

PerceptionFrame PerceptionPipeline::processFrame(const msgs::Image& rgb, const msgs::Image& depth,
                                                 const msgs::Image* labels, bool place_in_global) {
  if (!camera_info_)
    throw UserError("perception: no camera info yet; expected setCameraInfo() before the first depth image");
  PerceptionFrame frame;
  frame.header = depth.header;
  SegmenterInput input;
  input.rgb = &rgb;
  input.depth = segmenter_->usesDepth() ? &depth : nullptr;
  input.labels = labels;
  if (depth.width != rgb.width || depth.height != rgb.height)
    throw UserError("perception: expected a depth image aligned with the " + std::to_string(rgb.width) + "x" +
                    std::to_string(rgb.height) + " RGB image, got " + std::to_string(depth.width) + "x" +
                    std::to_string(depth.height));
  frame.segmentation = segmenter_->segment(input);
  ++stats_.segmented;
  frame.ready_time = depth.header.stamp + frame.segmentation.latency;
  // The paper's rule: OR of the traversable instances, AND valid depth, the rest invalid.
  frame.traversable_mask =
      mergeInstanceMasks(rgb.width, rgb.height, frame.segmentation.instances, msgs::SegClass::kTraversable);
  frame.masked_depth = maskDepth(depth, frame.traversable_mask);
  frame.traversable_cloud =
      depthToCloudInRange(frame.masked_depth, *camera_info_, config_.min_range, config_.max_range);
  if (!config_.obstacle_topic.empty()) {
    const msgs::Image obstacle_mask =
        mergeInstanceMasks(rgb.width, rgb.height, frame.segmentation.instances, msgs::SegClass::kObstacle);
    frame.obstacle_cloud = depthToCloudInRange(maskDepth(depth, obstacle_mask), *camera_info_,
                                               config_.min_range, config_.max_range);
  }
  if (place_in_global && !place(frame))
    throw ExtrapolationError("perception: no " + config_.global_frame + " pose at the frame's stamp " +
                             std::to_string(frame.header.stamp.seconds()) + " s");
  return frame;
}

bool PerceptionPipeline::place(PerceptionFrame& frame) {
  if (!poses_.canLookup(frame.header.stamp)) return false;
  const msgs::Pose camera_in_global =
      compose(poses_.lookup(frame.header.stamp), config_.cameraOpticalInBase());
  frame.camera_origin = camera_in_global.position;
  auto toGlobal = [&](msgs::PointCloud cloud) {
    msgs::PointCloud global = transformCloud(std::move(cloud), camera_in_global, config_.global_frame);
    return config_.voxel_size > 0.0 ? voxelDownsample(global, config_.voxel_size) : global;
  };
  frame.traversable_cloud = toGlobal(std::move(frame.traversable_cloud));
  frame.traversable_cloud.header.frame_id = config_.global_frame;
  if (!config_.obstacle_topic.empty()) {
    frame.obstacle_cloud = toGlobal(std::move(frame.obstacle_cloud));
    frame.obstacle_cloud.header.frame_id = config_.global_frame;
  }
  frame.has_pose = true;
  return true;
}

void PerceptionPipeline::placeAndQueue(PerceptionFrame frame) {
  if (place(frame)) {
    ready_queue_.push_back(std::move(frame));
    deliverReady();
    return;
  }
  if (!poses_.empty() && frame.header.stamp < poses_.oldest()) {
    ++stats_.dropped_no_pose;  // older than the buffer: it can never be placed
    return;
  }
  // Wait for odometry at this stamp (as tf2_ros::MessageFilter does), in a bounded queue.
  waiting_for_pose_.push_back(std::move(frame));
  if (waiting_for_pose_.size() > config_.transform_queue_size) {
    waiting_for_pose_.pop_front();
    ++stats_.dropped_transform_queue;
  }
}

void PerceptionPipeline::retryWaiting() {
  std::deque<PerceptionFrame> still_waiting;
  while (!waiting_for_pose_.empty()) {
    PerceptionFrame frame = std::move(waiting_for_pose_.front());
    waiting_for_pose_.pop_front();
    if (place(frame)) {
      ready_queue_.push_back(std::move(frame));
    } else if (!poses_.empty() && frame.header.stamp < poses_.oldest()) {
      ++stats_.dropped_no_pose;
    } else {
      still_waiting.push_back(std::move(frame));
    }
  }
  waiting_for_pose_ = std::move(still_waiting);
  retry(scans_waiting_, [this](const msgs::Lazy<msgs::LaserScan>& scan) { return forwardScan(scan); });
  retry(lidar3d_waiting_,
        [this](const msgs::Lazy<msgs::PointCloud>& cloud) { return forwardLidar3d(cloud); });
  deliverReady();
}

void PerceptionPipeline::spinUntil(msgs::Time now) {
  if (now > now_) now_ = now;
  // A message still without a transform transform_tolerance after its stamp is given up
  // (tf2_ros::MessageFilter's buffer timeout; counted from the stamp here).
  const msgs::Duration tolerance = msgs::Duration::fromSeconds(config_.transform_tolerance);
  expire(waiting_for_pose_, now_, tolerance, stats_.dropped_transform_timeout);
  expire(scans_waiting_, now_, tolerance, stats_.dropped_transform_timeout);
  expire(lidar3d_waiting_, now_, tolerance, stats_.dropped_transform_timeout);
  deliverReady();
}

void PerceptionPipeline::deliverReady() {
  while (!ready_queue_.empty()) {
    PerceptionFrame& frame = ready_queue_.front();
    // A result without latency is handed on at once; a delayed one when the clock reaches it.
    if (frame.ready_time > frame.header.stamp && frame.ready_time > now_) break;
    if (sink_ != nullptr) {
      if (!frame.traversable_cloud.empty()) {
        sink_->addPointCloud(config_.traversable_topic, frame.traversable_cloud, frame.camera_origin);
        ++stats_.traversable_clouds;
        stats_.traversable_points += frame.traversable_cloud.size();
      } else {
        ++stats_.empty_masks;  // the paper's node publishes nothing without detections
      }
      if (!config_.obstacle_topic.empty()) {
        sink_->addPointCloud(config_.obstacle_topic, frame.obstacle_cloud, frame.camera_origin);
        ++stats_.obstacle_clouds;
      }
    }
    last_frame_ = std::move(frame);
    ready_queue_.pop_front();
  }
}

}  // namespace ob::perception
