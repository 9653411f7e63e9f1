#pragma once
// The simulator: the scene, its collision world, the robot and the sensors on one sim clock.
// The runner drives it: setCommand(), step(dt), and reads what the sensors delivered in that
// interval, plus ground truth. Single-threaded and deterministic: same configs + seed = same
// messages, byte for byte.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/lazy.hpp"
#include "msgs/point_cloud.hpp"
#include "sim/camera.hpp"
#include "sim/collision_world.hpp"
#include "sim/ground_truth.hpp"
#include "sim/lidar.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "sim/scheduler.hpp"
#include "sim/sensor_config.hpp"
#include "sim/vegetation_model.hpp"
#include "sim/world_config.hpp"

namespace ob::sim {

//! Messages delivered during one step(), each list in delivery order.
struct SimOutput {
  std::vector<CameraFrame> camera;
  //! The LiDARs' messages: cast when first read (SimulatorOptions::lazy_lidar), else already.
  std::vector<msgs::Lazy<msgs::LaserScan>> scans;
  std::vector<msgs::Lazy<msgs::PointCloud>> clouds;  // 3-D LiDAR, when enabled
  std::vector<msgs::Odometry> odometry;
  std::vector<CollisionEvent> collisions;  // ground truth: raised in the step, no latency
};

struct SimulatorOptions {
  int render_threads = 0;  // LP_NUM_THREADS for llvmpipe unless the environment sets it
  //! Deliver camera frames without pixels; the consumer calls render() on the frames it uses.
  //! A pipeline that segments 2 frames a second out of 10 then renders 2: the frames it uses are
  //! identical to eager captures (same pose, stamps and noise seed), the others are never drawn.
  bool lazy_camera = false;
  //! Deliver LiDAR scans and clouds that are ray-cast when a consumer first reads them
  //! (msgs::Lazy): a costmap that reads only the newest scan at each update leaves most of them
  //! uncast. What is read is identical to an eager capture (same pose, stamp and noise seed).
  //! A lazy message must be read while its Simulator exists (std::logic_error after).
  bool lazy_lidar = false;
};

class Simulator {
 public:
  Simulator(const WorldConfig& world, const SensorsConfig& sensors, std::uint64_t seed,
            const SimulatorOptions& options = {});
  ~Simulator();
  //! Fixed in memory: lazy messages call back into the Simulator that delivered them.
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  //! Body twist command for the robot (linear.x, angular.z); holds until changed. A non-finite
  //! value throws std::invalid_argument (Robot::setCommand).
  void setCommand(const msgs::Twist& cmd) { robot_->setCommand(cmd); }
  //! Advances the clock by `dt`, a positive whole number of robot steps (else
  //! std::invalid_argument), and returns what was delivered in (now, now + dt].
  SimOutput step(msgs::Duration dt);
  msgs::Time now() const { return now_; }
  msgs::Duration stepDuration() const { return step_; }

  const Scene& scene() const { return *scene_; }
  const GroundTruth& groundTruth() const { return *truth_; }
  const CollisionWorld& collisionWorld() const { return *world_; }
  const Robot& robot() const { return *robot_; }
  Robot& robot() { return *robot_; }
  const WorldConfig& worldConfig() const { return world_config_; }
  const SensorsConfig& sensorsConfig() const { return sensors_; }

  //! base_link → laser, base_link → camera_color_optical_frame (and → lidar3d when enabled).
  std::vector<msgs::TransformStamped> staticTransforms() const;
  //! Sensor poses in the world for a robot at `pose`.
  Eigen::Isometry3d cameraPoseAt(const msgs::Pose2D& pose) const;
  Eigen::Isometry3d lidarPoseAt(const msgs::Pose2D& pose) const;
  Eigen::Isometry3d lidar3dPoseAt(const msgs::Pose2D& pose) const;

  //! Fills a frame delivered without pixels (SimulatorOptions::lazy_camera); no-op when rendered.
  void render(CameraFrame& frame);

  //! Direct captures outside the schedule (tools, tests, benchmarks). The camera must be enabled.
  CameraFrame captureCamera(const msgs::Pose2D& robot_pose, msgs::Time stamp, std::uint64_t frame_seed);
  //! `scan_seed`: the seed of the scan's noise draws. The schedule gives scan k of a run
  //! lidarScanSeed(k) (lidar3dSweepSeed(k) for the 3-D LiDAR's sweeps), so every scan has a
  //! stream of its own: which scans are cast, and in what order, changes none of them.
  msgs::LaserScan captureScan(const msgs::Pose2D& robot_pose, msgs::Time stamp, std::uint64_t scan_seed);
  //! `object_ids`: as Lidar3d::scan's (the Scene object each point came from; 0 where NaN).
  msgs::PointCloud captureCloud(const msgs::Pose2D& robot_pose, msgs::Time stamp, std::uint64_t sweep_seed,
                                std::vector<std::uint32_t>* object_ids = nullptr);
  //! The noise seeds of the k-th scheduled capture (k counts dropped captures too).
  std::uint64_t lidarScanSeed(std::uint64_t k) const;
  std::uint64_t lidar3dSweepSeed(std::uint64_t k) const;
  Camera* camera() { return camera_.get(); }
  const Lidar2d& lidar() const { return *lidar_; }
  const Lidar3d& lidar3d() const { return *lidar3d_; }

 private:
  struct Pending;
  void captureDue(msgs::Time t0, const msgs::Pose2D& p0, const msgs::Pose2D& o0, msgs::Time t1);
  //! The depth stamp of a frame captured at `stamp` with `frame_seed`.
  msgs::Time depthStamp(msgs::Time stamp, std::uint64_t frame_seed) const;
  //! The seed of the k-th scheduled capture of a sensor: `stream` ("camera.frame", "lidar.scan",
  //! "lidar3d.sweep") derived from the run's seed, mixed with k.
  std::uint64_t captureSeed(const char* stream, std::uint64_t k) const;
  //! A frame without pixels: what captureCamera() would deliver, minus the rendering.
  CameraFrame cameraStub(const msgs::Pose2D& robot_pose, msgs::Time stamp, std::uint64_t frame_seed) const;
  //! `capture()` now, or a lazy message with its header that calls it when first read.
  template <class Message, class Capture>
  msgs::Lazy<Message> lidarMessage(msgs::Time stamp, const char* frame, Capture capture);

  WorldConfig world_config_;
  SensorsConfig sensors_;
  std::uint64_t seed_;
  SimulatorOptions options_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<CollisionWorld> world_;
  std::unique_ptr<GroundTruth> truth_;
  std::unique_ptr<VegetationModel> vegetation_;
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<Lidar2d> lidar_;
  std::unique_ptr<Lidar3d> lidar3d_;
  std::vector<SensorClock> clocks_;  // camera, lidar, lidar3d, odometry (enabled ones only)
  std::vector<int> clock_sensor_;    // which sensor each clock drives
  //! Expires when the Simulator does: a lazy scan read after that throws, not reads freed memory.
  std::shared_ptr<const bool> alive_ = std::make_shared<const bool>(true);
  msgs::Time now_;
  msgs::Duration step_;
  std::vector<Pending> pending_;
  std::uint64_t order_ = 0;
};

}  // namespace ob::sim
