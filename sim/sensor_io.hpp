#pragma once
// Files the CLI writes besides the PNG images (msgs/image_png.hpp): the colourised label image,
// JSON for CameraInfo, LaserScan and poses, and an output folder that appears whole or not at all.

#include <string>

#include "msgs/geometry.hpp"
#include "msgs/image.hpp"
#include "msgs/laser_scan.hpp"

namespace ob::sim {

//! An 8UC1 label image painted with the display colours of msgs::kLabelTable (rgb8).
msgs::Image colouriseLabels(const msgs::Image& labels);

//! JSON objects with the message fields as named in sensor_msgs. Non-finite ranges are written
//! as the strings "inf", "-inf" and "nan" (JSON has no such numbers).
std::string toJson(const msgs::CameraInfo& info);
std::string toJson(const msgs::LaserScan& scan);
std::string toJson(const msgs::Pose& pose);

//! An output folder written in a hidden sibling and renamed into place by commit(), so a run that
//! fails leaves nothing at `path`. `path` must not exist or be an empty folder (else UserError).
class StagedDirectory {
 public:
  explicit StagedDirectory(const std::string& path);
  ~StagedDirectory();  // removes the staging folder unless committed
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  //! Path of `relative` inside the staging folder.
  std::string file(const std::string& relative) const;
  void commit();
  const std::string& finalPath() const { return path_; }

 private:
  std::string path_, staging_;
  bool committed_ = false;
};

}  // namespace ob::sim
