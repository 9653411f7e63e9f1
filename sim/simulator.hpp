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
  std::vector<msgs::LaserScan> scans;
  std::vector<msgs::PointCloud> clouds;  // 3-D LiDAR, when enabled
  std::vector<msgs::Odometry> odometry;
  std::vector<CollisionEvent> collisions;  // ground truth: raised in the step, no latency
};

struct SimulatorOptions {
  int render_threads = 0;  // LP_NUM_THREADS for llvmpipe unless the environment sets it
  //! Deliver camera frames without pixels; the consumer calls render() on the frames it uses.
  //! A pipeline that segments 2 frames a second out of 10 then renders 2: the frames it uses are
  //! identical to eager captures (same pose, stamps and noise seed), the others are never drawn.
  bool lazy_camera = false;
};

class Simulator {
 public:
  Simulator(const WorldConfig& world, const SensorsConfig& sensors, std::uint64_t seed,
            const SimulatorOptions& options = {});
  ~Simulator();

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
  msgs::LaserScan captureScan(const msgs::Pose2D& robot_pose, msgs::Time stamp);
  //! `object_ids`: as Lidar3d::scan's (the Scene object each point came from; 0 where NaN).
  msgs::PointCloud captureCloud(const msgs::Pose2D& robot_pose, msgs::Time stamp,
                                std::vector<std::uint32_t>* object_ids = nullptr);
  Camera* camera() { return camera_.get(); }
  const Lidar2d& lidar() const { return *lidar_; }
  const Lidar3d& lidar3d() const { return *lidar3d_; }

 private:
  struct Pending;
  void captureDue(msgs::Time t0, const msgs::Pose2D& p0, const msgs::Pose2D& o0, msgs::Time t1);
  //! The depth stamp of a frame captured at `stamp` with `frame_seed`.
  msgs::Time depthStamp(msgs::Time stamp, std::uint64_t frame_seed) const;
  //! A frame without pixels: what captureCamera() would deliver, minus the rendering.
  CameraFrame cameraStub(const msgs::Pose2D& robot_pose, msgs::Time stamp, std::uint64_t frame_seed) const;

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
  Rng lidar_rng_, lidar3d_rng_;
  msgs::Time now_;
  msgs::Duration step_;
  std::vector<Pending> pending_;
  std::uint64_t order_ = 0;
};

}  // namespace ob::sim
