#pragma once
// The paper's production pipeline without ROS: RGB and depth are synchronised (ApproximateTime),
// RGB is segmented, the OR-merged traversable mask is ANDed with valid depth, the masked depth
// becomes a cloud (depth_image_proc), which is placed in the odom frame where the camera was at
// the image stamp (pose buffer) and handed to the costmap's traversability layer by topic; the
// obstacle-class cloud and the LiDAR scans go to the obstacle/voxel layers when configured. The
// costmap applies its plugins in the order of its params (voxel, traversability, inflation).
//
//   auto params = ob::YamlParams::loadFile("nav2_params.yaml");
//   auto config = PerceptionConfig::fromParams(params, "params/dir");
//   PerceptionPipeline pipeline(config, makeSegmenter(config.segmenter), &sink);
//   pipeline.setCameraInfo(info);
//   // each sensor tick, in any order:
//   pipeline.addOdometry(odom);
//   pipeline.addImage(rgb);  pipeline.addDepth(depth);  pipeline.addLabels(labels);
//   pipeline.addLaserScan(scan);
//   pipeline.addPointCloud(velodyne_cloud);  // the 3-D LiDAR's, sensor frame
//   pipeline.spinUntil(now);  // hands over results whose (simulated) latency has passed
//
// The input stage (sync + rate gate) is a FrameSync (frame_sync.hpp); a producer that runs its
// own calls addSyncedFrame() with what comes out of it.
//
// Single-threaded and deterministic: same messages + seed = same clouds.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/yaml_params.hpp"
#include "msgs/geometry.hpp"
#include "msgs/image.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/lazy.hpp"
#include "msgs/point_cloud.hpp"
#include "msgs/sensor_mount.hpp"
#include "pipeline/perception/frame_sync.hpp"
#include "pipeline/perception/pose_buffer.hpp"
#include "pipeline/perception/segmentation.hpp"
#include "pipeline/perception/segmenter_factory.hpp"

namespace ob::perception {

//! Where the pipeline's output goes: the sensor input of the costmaps, routed by topic (the
//! runner's CostmapFanOut feeds both costmap stacks; tests record). Clouds are in the global frame.
//! The LiDARs' messages come lazy (msgs::Lazy): made when a costmap reads them.
class CostmapSink {
 public:
  virtual ~CostmapSink() = default;
  virtual void addPointCloud(const std::string& topic, const msgs::Lazy<msgs::PointCloud>& cloud_in_global,
                             const msgs::Point& sensor_origin_in_global) = 0;
  virtual void addLaserScan(const std::string& topic, const msgs::Lazy<msgs::LaserScan>& scan,
                            const msgs::TransformStamped& laser_in_global) = 0;
};

//! The `perception: ros__parameters:` section of the params file (docs/perception.md).
struct PerceptionConfig {
  std::string global_frame = "odom";  // frame of the clouds handed on
  std::string robot_base_frame = "base_link";
  // Sync (message_filters ApproximateTimeSynchronizer).
  std::uint32_t sync_queue_size = 10;  // messages per topic
  //! [s] largest stamp spread of a set, message_filters' max_interval_duration ("slop"): < 0 (the
  //! default, as when message_filters' is never set) unbounded; 0 identical stamps only. The paper: 0.1.
  double sync_slop = -1.0;
  double sync_age_penalty = 0.1;
  //! [Hz] synchronised sets are segmented at most this often (the paper's node: 2 Hz); 0 = all.
  double segmentation_rate = 0.0;
  SegmenterConfig segmenter;
  // Cloud (after depth_image_proc).
  double min_range = 0.0;   // [m] points closer to the camera are dropped
  double max_range = 0.0;   // [m] points farther are dropped; 0 = no cap
  double voxel_size = 0.0;  // [m] VoxelGrid leaf in the global frame; 0 = off (the paper's raw cloud)
  // Outputs, by topic (the costmap's observation sources subscribe to them).
  std::string traversable_topic = "traversable_cloud";
  std::string obstacle_topic;       // empty: no obstacle-class cloud
  std::string scan_topic = "scan";  // the LiDAR scans are forwarded under it; empty: not forwarded
  //! The 3-D LiDAR's clouds are forwarded under it (velodyne_driver's topic); empty: not forwarded.
  std::string lidar3d_topic = "velodyne_points";
  //! camera_link in base_link [x y z roll pitch yaw]; the optical frame (z forward, x right,
  //! y down) is derived from it, as camera drivers publish it. Defaults: the simulator's Husky
  //! (OAK-D 0.62 m up, pitched down 0.25 rad; LMS111 0.40 m up).
  msgs::SensorMount camera_mount{0.30, 0.0, 0.62, 0.0, 0.25, 0.0};
  msgs::SensorMount laser_mount{0.42, 0.0, 0.40, 0.0, 0.0, 0.0};  // laser frame in base_link
  //! The 3-D LiDAR's frame in base_link (`lidar3d_pose`); default: the simulator's VLP-16 mount,
  //! 0.75 m above base_link over the centre of the robot.
  msgs::SensorMount lidar3d_mount{0.0, 0.0, 0.75, 0.0, 0.0, 0.0};
  double pose_buffer_length = 10.0;        // [s] of odometry kept (tf2's default buffer)
  std::uint32_t transform_queue_size = 5;  // frames waiting for a pose at their stamp
  //! [s] how long after its stamp a frame or scan may wait for the pose at that stamp before it is
  //! dropped (the costmaps' transform_tolerance: 0.3 s in nav2_bringup and Costmap2DROS's default).
  double transform_tolerance = 0.3;

  //! Reads `perception: ros__parameters:` of a params file; absent keys keep their defaults,
  //! wrong ones are UserErrors `FILE:LINE: KEY: expected ...`. `base_dir` resolves `model`.
  static PerceptionConfig fromParams(const YamlParams& root, const std::string& base_dir);
  void validate() const;
  //! Pose of the camera's optical frame in base_link.
  msgs::Pose cameraOpticalInBase() const;
};

//! Counters of what happened to the frames (for reports and tests).
struct PerceptionStats {
  std::uint64_t synced_sets = 0;              // RGB/depth(/labels) sets the synchroniser published
  std::uint64_t skipped_by_rate = 0;          // sets not segmented because of segmentation_rate
  std::uint64_t segmented = 0;                // segmenter calls
  std::uint64_t dropped_no_pose = 0;          // frames or scans whose stamp fell out of the pose buffer
  std::uint64_t dropped_transform_queue = 0;  // frames dropped while waiting for a pose
  std::uint64_t dropped_transform_timeout =
      0;  // frames, scans and 3-D clouds without a pose within transform_tolerance
  std::uint64_t traversable_clouds = 0;  // clouds handed to the traversable topic
  std::uint64_t obstacle_clouds = 0;
  std::uint64_t scans = 0;               // scans forwarded
  std::uint64_t lidar3d_clouds = 0;      // 3-D LiDAR clouds forwarded
  std::uint64_t lidar3d_points = 0;      // the finite points of the clouds a costmap read (made)
  std::uint64_t empty_masks = 0;         // segmented frames without traversable pixels (nothing published)
  std::uint64_t traversable_points = 0;  // points handed on, in total
};

//! Everything one segmented frame produced (the last one handed on is kept, for debugging).
struct PerceptionFrame {
  msgs::Header header;  // the depth image's
  Segmentation segmentation;
  msgs::Image traversable_mask;        // 8UC1 0/255, OR of the traversable instances
  msgs::Image masked_depth;            // depth where traversable and valid, invalid elsewhere
  msgs::PointCloud traversable_cloud;  // global frame, after range cap and voxel filter
  msgs::PointCloud obstacle_cloud;     // global frame (empty unless obstacle_topic is set)
  msgs::Point camera_origin;           // [m] optical centre in the global frame at the stamp
  msgs::Time ready_time;               // stamp + the segmenter's latency
  bool has_pose = false;               // false while waiting for odometry at the stamp
};

class PerceptionPipeline {
 public:
  //! `sink` may be null (results are then only kept in lastFrame()); it must outlive the pipeline.
  PerceptionPipeline(const PerceptionConfig& config, std::unique_ptr<Segmenter> segmenter, CostmapSink* sink);
  // The synchroniser's callbacks point at this object: neither copyable nor movable.
  PerceptionPipeline(const PerceptionPipeline&) = delete;
  PerceptionPipeline& operator=(const PerceptionPipeline&) = delete;
  ~PerceptionPipeline();

  void setCameraInfo(const msgs::CameraInfo& info);
  //! Pose of base_link in the global frame; frames and scans waiting for it are retried.
  void addOdometry(const msgs::Odometry& odom);
  void addPose(msgs::Time stamp, const msgs::Pose& base_in_global);

  void addImage(ImageConstPtr rgb);
  void addDepth(ImageConstPtr depth);
  //! Ground-truth labels (8UC1 msgs::Label), only used (and only synchronised) for the oracle.
  void addLabels(ImageConstPtr labels);
  //! A scan, handed to the sink with the laser's pose at its stamp. A lazy scan stays unmade
  //! here: only its header is read.
  void addLaserScan(msgs::Lazy<msgs::LaserScan> scan);
  //! A 3-D LiDAR cloud in its sensor frame (x, y, z and any intensity/ring/time channels):
  //! placed in the global frame with the pose at its stamp composed with lidar3d_mount, its
  //! non-finite points dropped (as Nav2's ObservationBuffer drops them; the cloud becomes
  //! unorganised), and handed to the sink under lidar3d_topic with the sensor's origin. Waits for
  //! odometry at the stamp like the scans (given up transform_tolerance after it); not forwarded
  //! when lidar3d_topic is empty. The whole
  //! sweep is placed with the pose at the stamp: the per-point `time` is carried, not deskewed
  //! (the simulator casts a sweep from one pose). A lazy cloud is placed when the sink's reader
  //! makes it (lidar3d_points counts the points of the clouds made).
  void addPointCloud(msgs::Lazy<msgs::PointCloud> cloud_in_sensor);

  //! Hands every result whose ready time (stamp + latency) is <= now to the sink.
  void spinUntil(msgs::Time now);

  //! A set that passed a FrameSync upstream: segmented, placed at its stamp and handed on like
  //! the sets of the pipeline's own sync (which then sees nothing of it).
  void addSyncedFrame(const ImageConstPtr& rgb, const ImageConstPtr& depth, const ImageConstPtr& labels);

  //! Segments one already synchronised frame and returns what it produced, without the sync,
  //! the rate gate or the sink (tests, benchmarks). Throws
  //! ExtrapolationError when `place_in_global` and no pose is known at the stamp.
  PerceptionFrame processFrame(const msgs::Image& rgb, const msgs::Image& depth, const msgs::Image* labels,
                               bool place_in_global);

  const PerceptionConfig& config() const { return config_; }
  //! The counters; synced_sets and skipped_by_rate are those of the pipeline's own FrameSync.
  PerceptionStats stats() const;
  const Segmenter& segmenter() const { return *segmenter_; }
  const PoseBuffer& poseBuffer() const { return poses_; }
  //! The last frame handed on (processFrame() results are returned instead), if any.
  const std::optional<PerceptionFrame>& lastFrame() const { return last_frame_; }

 private:
  void placeAndQueue(PerceptionFrame frame);
  bool place(PerceptionFrame& frame);
  void retryWaiting();
  void deliverReady();
  //! The pose at `t` for a scan or cloud to forward; none when it must wait for odometry, or
  //! (`dropped` set, counted) when `t` is older than the buffer and never can be placed.
  std::optional<msgs::Pose> poseToForward(msgs::Time t, bool& dropped);
  bool forwardScan(const msgs::Lazy<msgs::LaserScan>& scan);
  //! False while waiting for a pose at the stamp; true when forwarded or dropped.
  bool forwardLidar3d(const msgs::Lazy<msgs::PointCloud>& cloud);

  PerceptionConfig config_;
  std::unique_ptr<Segmenter> segmenter_;
  CostmapSink* sink_;
  std::optional<msgs::CameraInfo> camera_info_;
  PoseBuffer poses_;
  std::unique_ptr<FrameSync> sync_;
  std::deque<PerceptionFrame> waiting_for_pose_;
  std::deque<msgs::Lazy<msgs::LaserScan>> scans_waiting_;
  std::deque<msgs::Lazy<msgs::PointCloud>> lidar3d_waiting_;
  //! The finite points of the 3-D LiDAR clouds made so far: shared with the lazy clouds handed
  //! on, which count themselves when a costmap makes them.
  std::shared_ptr<std::uint64_t> lidar3d_points_ = std::make_shared<std::uint64_t>(0);
  std::deque<PerceptionFrame> ready_queue_;  // placed, waiting for their ready time
  msgs::Time now_;
  std::optional<PerceptionFrame> last_frame_;
  PerceptionStats stats_;
};

}  // namespace ob::perception
