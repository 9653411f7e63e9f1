#include "sim/camera.hpp"

#include <cstring>

#include "sim/transforms.hpp"

namespace ob::sim {

Camera::Camera(const CameraConfig& config, const Scene& scene, int render_threads)
    : config_(config), intrinsics_(PinholeIntrinsics::fromHfov(config.width, config.height, config.hfov)) {
  RenderSettings rs;
  rs.intrinsics = intrinsics_;
  rs.near_clip = config.near_clip;
  rs.far_clip = config.far_clip;
  rs.sun = config.sun;
  rs.shadow_map_size = config.shadow_map_size;
  rs.threads = render_threads;
  renderer_ = std::make_unique<Renderer>(scene, rs);
}

CameraFrame Camera::capture(const Eigen::Isometry3d& optical_in_world, msgs::Time rgb_stamp,
                            msgs::Time depth_stamp, std::uint64_t seed) {
  renderer_->render(optical_in_world, render_);
  const int w = render_.width, h = render_.height;
  CameraFrame f;
  const msgs::Header rgb_header{rgb_stamp, msgs::frames::kCameraOptical};
  const msgs::Header depth_header{depth_stamp, msgs::frames::kCameraOptical};
  f.rgb = msgs::Image::make(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h),
                            msgs::encodings::kRgb8, rgb_header);
  std::memcpy(f.rgb.data.data(), render_.rgb.data(), render_.rgb.size());
  applyPixelNoise(f.rgb.data, config_.pixel_noise, seed);
  f.labels = msgs::Image::make(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h),
                               msgs::encodings::k8UC1, rgb_header);
  std::memcpy(f.labels.data.data(), render_.labels.data(), render_.labels.size());
  applyDepthModel(config_, intrinsics_.fx, w, h, render_.depth, seed, measured_);
  f.depth = depthImage(measured_, w, h, config_.depth_encoding, depth_header);
  f.info = intrinsics_.cameraInfo(rgb_header);
  f.true_depth = render_.depth;
  f.objects = render_.objects;
  f.camera_pose = toPose(optical_in_world);
  return f;
}

}  // namespace ob::sim
