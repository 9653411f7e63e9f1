#pragma once
// Files the CLI writes: PNG images (8-bit RGB / grey, 16-bit depth), JSON for CameraInfo,
// LaserScan and poses, and an output folder that appears whole or not at all.

#include <string>

#include "msgs/geometry.hpp"
#include "msgs/image.hpp"
#include "msgs/laser_scan.hpp"

namespace ob::sim {

//! PNG bytes of an rgb8, bgr8, mono8/8UC1 or mono16/16UC1 image (16-bit PNGs are big-endian, as
//! the format says; the image is host order). Throws std::invalid_argument for other encodings.
std::string encodePng(const msgs::Image& image);
//! Decodes a PNG into rgb8, mono8 or mono16 (tests, tools).
msgs::Image decodePng(const std::string& bytes);
//! encodePng() written atomically to `path`.
void writePng(const std::string& path, const msgs::Image& image);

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
