#pragma once
// The camera's geometry and its depth error model (OAK-D-like stereo depth aligned to the RGB
// image): pinhole intrinsics from a horizontal field of view, CameraInfo, and the stereo noise
// σz ≈ z²/(f·B)·σd applied as Gaussian disparity noise, range limits and speckle dropouts.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "msgs/image.hpp"
#include "sim/sensor_config.hpp"

namespace ob::sim {

//! A pinhole camera: square pixels, principal point at the image centre (ROS convention: pixel
//! (u, v) has its centre at integer coordinates, so cx = (width − 1)/2), no distortion.
struct PinholeIntrinsics {
  int width = 640, height = 400;          // [px]
  double fx = 0, fy = 0, cx = 0, cy = 0;  // [px]

  static PinholeIntrinsics fromHfov(int width, int height, double hfov);
  //! plumb_bob CameraInfo with d = {0,0,0,0,0}, R = I, P = [K | 0].
  msgs::CameraInfo cameraInfo(const msgs::Header& header) const;
  //! Direction through pixel (u, v) in the optical frame, scaled so that z = 1.
  Eigen::Vector3d ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
};

//! Turns the renderer's exact depth [m] (0 = nothing) into what the stereo sensor reports [m]
//! (0 = invalid): disparity d = f·B/z gets (Irwin–Hall) Gaussian noise of `disparity_noise` px, then
//! z' = f·B/d'; readings outside [depth_min, depth_max] and pixels of speckle blobs are 0.
//! Random numbers are a counter-based hash of (seed, pixel), so a frame's noise does not depend
//! on how many frames came before it.
void applyDepthModel(const CameraConfig& config, double fx, int width, int height,
                     const std::vector<float>& truth, std::uint64_t seed, std::vector<float>& measured);

//! Adds the colour sensor's noise to an rgb8 buffer in place: per channel a triangular
//! (two-uniform) deviate of standard deviation `std` [0..255 levels], from a counter-based hash
//! of (seed, pixel) like the depth noise.
void applyPixelNoise(std::vector<std::uint8_t>& rgb, double std, std::uint64_t seed);

//! A depth image [m] (0 = invalid) as 16UC1 millimetres (rounded) or 32FC1 metres (NaN invalid).
msgs::Image depthImage(const std::vector<float>& metres, int width, int height, const std::string& encoding,
                       const msgs::Header& header);

//! A depth image as 16UC1 millimetres: 16UC1 returned as is, 32FC1 converted (NaN → 0).
msgs::Image depthInMillimetres(const msgs::Image& depth);

}  // namespace ob::sim
