#pragma once
// Depth image -> point cloud with depth_image_proc's PointCloudXyz semantics
// (image_pipeline, depth_image_proc/conversions.hpp, convertDepth), and the cloud operations the
// pipeline applies afterwards: range cap, voxel down-sampling, transform into the odom frame.

#include <string>

#include "msgs/geometry.hpp"
#include "msgs/image.hpp"
#include "msgs/point_cloud.hpp"

namespace ob::perception {

//! The pinhole intrinsics depth_image_proc uses: image_geometry::PinholeCameraModel reads fx, fy,
//! cx, cy from the projection matrix P (the rectified camera); when P is unset (all zero) they
//! are taken from K. For an undistorted camera (the simulator's) P and K agree.
struct Pinhole {
  double fx = 0.0;  // [px]
  double fy = 0.0;  // [px]
  double cx = 0.0;  // [px], pixel centres at integer coordinates (ROS)
  double cy = 0.0;  // [px]
};
//! Throws UserError when the camera info has no focal length (a missing or default CameraInfo)
//! or a size different from `width` x `height` (pass 0, 0 to skip the size check).
Pinhole pinholeFromCameraInfo(const msgs::CameraInfo& info, std::uint32_t width = 0,
                              std::uint32_t height = 0);

//! An organised cloud (height x width) in the depth image's frame (camera optical frame: z forward,
//! x right, y down) [m]: X = (u - cx) Z / fx, Y = (v - cy) Z / fy. Encodings 16UC1 / mono16 [mm],
//! valid when != 0, and 32FC1 [m], valid when finite. Invalid pixels become NaN points, unless
//! `invalid_depth` [m] > 0, which replaces them (depth_image_proc's invalid_depth parameter).
//! Header copied from the depth image, is_dense false. Throws UserError for another encoding or
//! a camera info that does not fit.
msgs::PointCloud depthToPointCloud(const msgs::Image& depth, const msgs::CameraInfo& info,
                                   double invalid_depth = 0.0);

//! cropRange(depthToPointCloud(depth, info), min_range, max_range), without the organised cloud in
//! between: the same points, bit for bit and in the same order, at a fraction of the memory
//! traffic (the pipeline's per-frame path).
msgs::PointCloud depthToCloudInRange(const msgs::Image& depth, const msgs::CameraInfo& info, double min_range,
                                     double max_range);

//! The finite points of `cloud` whose distance from the sensor origin lies in [min_range,
//! max_range] [m] (max_range <= 0: no upper cap), as an unorganised dense cloud, order kept.
msgs::PointCloud cropRange(const msgs::PointCloud& cloud, double min_range, double max_range);

//! PCL VoxelGrid: one point per occupied voxel of edge `leaf` [m] (voxel index floor(p / leaf)),
//! the centroid of the finite points inside it. Voxels appear in the order of their first point,
//! so the output is deterministic. leaf <= 0 returns the finite points unchanged.
msgs::PointCloud voxelDownsample(const msgs::PointCloud& cloud, double leaf);

//! The cloud expressed in `target_frame`, given the pose of the cloud's frame in the target frame.
//! NaN points stay NaN; organisation and stamp are kept.
msgs::PointCloud transformCloud(msgs::PointCloud cloud, const msgs::Pose& cloud_frame_in_target,
                                const std::string& target_frame);

}  // namespace ob::perception
