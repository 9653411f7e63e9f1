#pragma once
// The OAK-D-like camera: one render pass gives RGB, exact depth and labels; the depth then goes
// through the stereo error model. Depth is aligned to the RGB image (same intrinsics, as the
// OAK-D's depth alignment does), stamped slightly later than the RGB (two sensors).

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/image.hpp"
#include "sim/camera_model.hpp"
#include "sim/renderer.hpp"

namespace ob::sim {

//! One camera frame with its ground truth.
struct CameraFrame {
  msgs::Image rgb;                // rgb8, frame camera_color_optical_frame, stamp = RGB stamp
  msgs::Image depth;              // 16UC1 [mm] (0 invalid) or 32FC1 [m] (NaN invalid), stamp = depth stamp
  msgs::Image labels;             // 8UC1 msgs::Label ids, stamp = RGB stamp
  msgs::CameraInfo info;          // of the RGB stamp; the depth image has the same intrinsics
  std::vector<float> true_depth;  // [m] exact optical-frame z per pixel, 0 = sky (row-major)
  std::vector<std::uint32_t> objects;  // Scene object id per pixel, 0 = sky (row-major)
  msgs::Pose camera_pose;              // optical frame in the world (map) frame at the RGB stamp
  msgs::Pose2D robot_pose;             // ground-truth base_link pose (world frame) at the RGB stamp
  //! False for a frame the simulator delivered without pixels (SimulatorOptions::lazy_camera):
  //! headers, info and poses are set, rgb/depth/labels have their size but no data, and
  //! Simulator::render() fills them — byte for byte what an eager capture would have given.
  bool rendered = true;
  std::uint64_t render_seed = 0;  // the frame's noise seed, for render()
};

class Camera {
 public:
  Camera(const CameraConfig& config, const Scene& scene, int render_threads = 0);

  //! Renders the frame seen from `optical_in_world`; `seed` drives this frame's colour and depth
  //! noise.
  CameraFrame capture(const Eigen::Isometry3d& optical_in_world, msgs::Time rgb_stamp, msgs::Time depth_stamp,
                      std::uint64_t seed);

  const CameraConfig& config() const { return config_; }
  const PinholeIntrinsics& intrinsics() const { return intrinsics_; }
  Renderer& renderer() { return *renderer_; }

 private:
  CameraConfig config_;
  PinholeIntrinsics intrinsics_;
  std::unique_ptr<Renderer> renderer_;
  RenderOutput render_;
  std::vector<float> measured_;
};

}  // namespace ob::sim
