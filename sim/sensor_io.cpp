#include "sim/sensor_io.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "msgs/labels.hpp"

namespace ob::sim {
namespace {

nlohmann::json number(float v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

nlohmann::json headerJson(const msgs::Header& h) {
  return {{"stamp", {{"sec", h.stamp.ns / 1000000000}, {"nanosec", h.stamp.ns % 1000000000}}},
          {"frame_id", h.frame_id}};
}

}  // namespace

msgs::Image colouriseLabels(const msgs::Image& labels) {
  msgs::Image out = msgs::Image::make(labels.width, labels.height, msgs::encodings::kRgb8, labels.header);
  for (std::uint32_t v = 0; v < labels.height; ++v) {
    const auto* s = labels.row<std::uint8_t>(v);
    auto* d = out.row<std::uint8_t>(v);
    for (std::uint32_t u = 0; u < labels.width; ++u) {
      const std::uint8_t id = s[u] < msgs::kLabelCount ? s[u] : 0;
      const auto& rgb = msgs::kLabelTable[id].rgb;
      d[3 * u] = rgb[0];
      d[3 * u + 1] = rgb[1];
      d[3 * u + 2] = rgb[2];
    }
  }
  return out;
}

std::string toJson(const msgs::CameraInfo& info) {
  nlohmann::json j;
  j["header"] = headerJson(info.header);
  j["height"] = info.height;
  j["width"] = info.width;
  j["distortion_model"] = info.distortion_model;
  j["d"] = info.d;
  j["k"] = std::vector<double>(info.k, info.k + 9);
  j["r"] = std::vector<double>(info.r, info.r + 9);
  j["p"] = std::vector<double>(info.p, info.p + 12);
  return dumpJson(j, 2) + "\n";
}

std::string toJson(const msgs::LaserScan& s) {
  nlohmann::json j;
  j["header"] = headerJson(s.header);
  j["angle_min"] = s.angle_min;
  j["angle_max"] = s.angle_max;
  j["angle_increment"] = s.angle_increment;
  j["time_increment"] = s.time_increment;
  j["scan_time"] = s.scan_time;
  j["range_min"] = s.range_min;
  j["range_max"] = s.range_max;
  nlohmann::json ranges = nlohmann::json::array();
  for (float r : s.ranges) ranges.push_back(number(r));
  j["ranges"] = ranges;
  j["intensities"] = s.intensities;
  return dumpJson(j, 1) + "\n";
}

std::string toJson(const msgs::Pose& p) {
  nlohmann::json j;
  j["position"] = {{"x", p.position.x}, {"y", p.position.y}, {"z", p.position.z}};
  j["orientation"] = {
      {"x", p.orientation.x}, {"y", p.orientation.y}, {"z", p.orientation.z}, {"w", p.orientation.w}};
  return dumpJson(j, 2) + "\n";
}

StagedDirectory::StagedDirectory(const std::string& path) : path_(path) {
  namespace fs = std::filesystem;
  expectNewOutputFolder(path);
  std::error_code ec;
  fs::path p = fs::absolute(path).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  staging_ =
      (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
  fs::remove_all(staging_, ec);
  // The user named `path`; its staging sibling is ours. Either failing (/proc, no permission) is
  // bad input, said about `path`.
  fs::create_directories(staging_, ec);
  if (ec) throw UserError(path + ": cannot create the output folder: " + ec.message());
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove_all(staging_, ec);
  }
}

std::string StagedDirectory::file(const std::string& relative) const { return staging_ + "/" + relative; }

void StagedDirectory::commit() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(path_, ec)) fs::remove(path_);  // an empty folder (checked in the constructor)
  fs::rename(staging_, path_);
  committed_ = true;
}

}  // namespace ob::sim
