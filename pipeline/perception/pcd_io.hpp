#pragma once
// PCD v0.7 files (the Point Cloud Library's format) for looking at clouds in pcl_viewer,
// CloudCompare or Open3D: fields x y z as float32, organised clouds keep width x height, NaN
// points are written as "nan" (ASCII) or quiet NaNs (binary), as PCL writes them.

#include <string>

#include "msgs/point_cloud.hpp"

namespace ob::perception {

enum class PcdFormat { kAscii, kBinary };

//! The PCD text (header + data) of a cloud.
std::string encodePcd(const msgs::PointCloud& cloud, PcdFormat format);
//! Writes the cloud atomically (a killed process never leaves half a file).
void writePcd(const std::string& path, const msgs::PointCloud& cloud, PcdFormat format);
//! Reads an x y z float PCD (DATA ascii or binary; extra fields are skipped). Throws UserError
//! naming the file and what was expected when it is not such a file.
msgs::PointCloud readPcd(const std::string& path);
msgs::PointCloud decodePcd(const std::string& content, const std::string& file_name = "<pcd>");

}  // namespace ob::perception
