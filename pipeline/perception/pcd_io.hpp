#pragma once
// PCD v0.7 files (the Point Cloud Library's format) for pcl_viewer, PCL's command-line filters
// (pcl_voxel_grid, pcl_passthrough_filter, ...), CloudCompare or Open3D. Byte layout as PCL 1.13's
// pcl/io/src/pcd_io.cpp writes and reads it:
//  - header lines VERSION FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT POINTS DATA, '\n'-ended;
//  - DATA ascii: one point a line, floats as "%.9g" (round-trips a float), NaN as "nan";
//  - DATA binary: the packed records (array of structures), right after the DATA line;
//  - DATA binary_compressed: uint32 compressed size, uint32 uncompressed size (little endian,
//    as PCL memcpy's them on x86), then LZF (liblzf) of the data reordered field by field (all
//    x, then all y, ...: structure of arrays). No padding and no alignment anywhere.
// Fields written: x y z (F 4), then those the cloud has: intensity (F 4), ring (U 2) and time
// (F 4) as velodyne_pointcloud's PointXYZIRT, and label (U 4) as pcl::PointXYZL.

#include <cstdint>
#include <string>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/point_cloud.hpp"

namespace ob::perception {

enum class PcdFormat { kAscii, kBinary, kBinaryCompressed };

//! "ascii", "binary", "binary_compressed" (the DATA line's word).
const char* toString(PcdFormat format);
//! The format of a DATA word; throws UserError naming `what` (a flag) otherwise.
PcdFormat pcdFormatFromString(const std::string& text, const std::string& what);

//! The most data bytes (POINTS x point size, uncompressed) a PCD may declare: 1 GiB, some 60 M
//! points of x y z + label, far above any cloud of this project. Bigger declarations are refused
//! before anything is allocated (a corrupt or hostile header must not exhaust memory).
inline constexpr std::uint64_t kMaxPcdDataBytes = 1ULL << 30;

//! A cloud as a PCD file holds it: the points (and the channels msgs::PointCloud has), the
//! PointXYZL label per point, and the VIEWPOINT.
struct PcdCloud {
  msgs::PointCloud cloud;
  //! pcl::PointXYZL's label per point (index-aligned with cloud.points); empty: no label field.
  std::vector<std::uint32_t> label;
  //! VIEWPOINT tx ty tz [m] and qw qx qy qz: the sensor's pose in the frame the points are
  //! expressed in (render and segment: the world frame; docs/perception.md, "PCD files").
  //! Identity when the file has none (PCL's default).
  msgs::Pose viewpoint;
  //! False when the file had no VIEWPOINT line (a v0.6 file); the writer always writes one.
  bool has_viewpoint = true;
};

//! The PCD bytes (header + data) of a cloud.
std::string encodePcd(const PcdCloud& pcd, PcdFormat format);
//! x y z only, VIEWPOINT identity.
std::string encodePcd(const msgs::PointCloud& cloud, PcdFormat format);
//! Writes the file atomically (a killed process never leaves half a file).
void writePcd(const std::string& path, const PcdCloud& pcd, PcdFormat format);
void writePcd(const std::string& path, const msgs::PointCloud& cloud, PcdFormat format);

//! Reads a PCD with float32 x, y, z (DATA ascii, binary or binary_compressed). intensity (F 4),
//! ring (U 2), time (F 4) and label (U 4 or I 4) are kept when present with those types; other
//! fields are skipped. Throws UserError `FILE:LINE: KEY: expected ..., got ...` when it is not
//! such a file, when the data does not have POINTS x point size bytes, or when that exceeds
//! kMaxPcdDataBytes.
PcdCloud readPcdCloud(const std::string& path);
PcdCloud decodePcdCloud(const std::string& content, const std::string& file_name = "<pcd>");
//! The points only.
msgs::PointCloud readPcd(const std::string& path);
msgs::PointCloud decodePcd(const std::string& content, const std::string& file_name = "<pcd>");

}  // namespace ob::perception
