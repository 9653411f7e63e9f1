#include "pipeline/costmap/map_io.hpp"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/image_header.hpp"
#include "common/yaml_params.hpp"
#include "msgs/image_codecs_cv.hpp"
#include "pipeline/costmap/params_util.hpp"

namespace ob::costmap {

const char* toString(MapMode mode) {
  switch (mode) {
    case MapMode::Trinary:
      return "trinary";
    case MapMode::Scale:
      return "scale";
    case MapMode::Raw:
      return "raw";
  }
  return "?";
}

std::optional<MapMode> mapModeFromString(const std::string& name) {
  for (MapMode mode : {MapMode::Trinary, MapMode::Scale, MapMode::Raw}) {
    if (name == toString(mode)) return mode;
  }
  return std::nullopt;
}

MapLoadParameters loadMapYaml(const std::string& yaml_filename) {
  const ob::YamlParams p = ob::YamlParams::loadFile(yaml_filename);
  MapLoadParameters lp;
  std::string image = p.require<std::string>("image");
  if (image.empty()) p.fail("image", "an image file name");
  if (image.front() != '/') {
    image = (std::filesystem::path(yaml_filename).parent_path() / image).lexically_normal().string();
  }
  lp.image_file_name = image;
  lp.image_line = p.line("image");
  lp.resolution = p.require<double>("resolution");
  if (!(lp.resolution > 0.0)) p.fail("resolution", "a number > 0 [m/pixel]");
  if (!p.has("origin")) p.fail("origin", "a list of 3 numbers [x, y, yaw] (missing)");
  const std::vector<double> origin = p.getList<double>("origin", {});
  if (origin.size() != 3) p.fail("origin", "a list of 3 numbers [x, y, yaw]");
  std::copy(origin.begin(), origin.end(), lp.origin.begin());
  lp.free_thresh = p.require<double>("free_thresh");
  lp.occupied_thresh = p.require<double>("occupied_thresh");
  if (lp.free_thresh < 0.0 || lp.free_thresh > 1.0) p.fail("free_thresh", "a number in [0, 1]");
  if (lp.occupied_thresh < 0.0 || lp.occupied_thresh > 1.0) p.fail("occupied_thresh", "a number in [0, 1]");
  if (lp.free_thresh > lp.occupied_thresh) p.fail("free_thresh", "a number <= occupied_thresh");
  lp.mode = *mapModeFromString(
      p.getChoice("mode", toString(MapMode::Trinary),
                  {toString(MapMode::Trinary), toString(MapMode::Scale), toString(MapMode::Raw)}));
  // map_server reads negate as an int and falls back to a bool.
  if (!p.has("negate")) p.require<int>("negate");
  try {
    lp.negate = p.require<int>("negate") != 0;
  } catch (const ob::UserError&) {
    lp.negate = p.require<bool>("negate");
  }
  warnUnusedKeys(p);
  return lp;
}

OccupancyGrid loadMapFromFile(const MapLoadParameters& lp, const std::string& yaml_filename) {
  const std::string where = yaml_filename.empty()
                                ? lp.image_file_name
                                : yaml_filename + ":" + std::to_string(lp.image_line) + ": image";
  // Checked first: OpenCV would print its own warning for a missing file.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(lp.image_file_name, ec)) {
    throw ob::UserError(where + ": no such image file '" + lp.image_file_name + "'");
  }
  // The header first: a small file can declare more pixels than memory holds.
  ob::checkImageFileSize(lp.image_file_name, where);
  cv::Mat img;
  try {
    img = msgs::codecs::imread(lp.image_file_name, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    img.release();  // OpenCV's own size limits, a truncated file: said below as "cannot decode"
  }
  if (img.empty()) throw ob::UserError(where + ": cannot decode image '" + lp.image_file_name + "'");
  if (img.depth() != CV_8U && img.depth() != CV_16U) {
    throw ob::UserError(where + ": expected an 8- or 16-bit image, '" + lp.image_file_name + "' is not");
  }
  const int channels = img.channels();
  const bool has_alpha = channels == 2 || channels == 4;
  const int colour_channels = has_alpha ? channels - 1 : channels;
  const double max_value = img.depth() == CV_8U ? 255.0 : 65535.0;

  OccupancyGrid map;
  map.header.frame_id = "map";
  map.width = static_cast<std::uint32_t>(img.cols);
  map.height = static_cast<std::uint32_t>(img.rows);
  map.resolution = static_cast<float>(lp.resolution);
  map.origin.position = {lp.origin[0], lp.origin[1], 0.0};
  map.origin.orientation = msgs::Quaternion::fromYaw(lp.origin[2]);
  map.data.assign(static_cast<std::size_t>(map.width) * map.height, OCC_GRID_UNKNOWN);

  auto value = [&](int row, int col, int ch) -> double {
    if (img.depth() == CV_8U) return img.ptr<std::uint8_t>(row)[col * channels + ch];
    return img.ptr<std::uint16_t>(row)[col * channels + ch];
  };
  for (int row = 0; row < img.rows; ++row) {
    for (int col = 0; col < img.cols; ++col) {
      double sum = 0.0;
      for (int ch = 0; ch < colour_channels; ++ch) sum += value(row, col, ch);
      // How bright the pixel is, 0..1, and how occupied the cell is before thresholding.
      const double shade = sum / colour_channels / max_value;
      const double occ = lp.negate ? shade : 1.0 - shade;
      std::int8_t cell = OCC_GRID_UNKNOWN;
      switch (lp.mode) {
        case MapMode::Trinary:
        case MapMode::Scale:
          if (occ >= lp.occupied_thresh) {
            cell = OCC_GRID_OCCUPIED;
          } else if (occ <= lp.free_thresh) {
            cell = OCC_GRID_FREE;
          } else if (lp.mode == MapMode::Scale) {
            cell = static_cast<std::int8_t>(
                std::lround((occ - lp.free_thresh) / (lp.occupied_thresh - lp.free_thresh) * 100.0));
          }
          if (has_alpha && value(row, col, channels - 1) < max_value) cell = OCC_GRID_UNKNOWN;
          break;
        case MapMode::Raw: {
          const double raw = std::round(shade * 255.0);
          cell = (raw >= OCC_GRID_FREE && raw <= OCC_GRID_OCCUPIED) ? static_cast<std::int8_t>(raw)
                                                                    : OCC_GRID_UNKNOWN;
          break;
        }
      }
      // The image's first row is the top of the map.
      map.data[static_cast<std::size_t>(map.height - 1 - static_cast<unsigned>(row)) * map.width +
               static_cast<unsigned>(col)] = cell;
    }
  }
  spdlog::debug("read map {}: {} x {} cells at {} m/cell", lp.image_file_name, map.width, map.height,
                map.resolution);
  return map;
}

OccupancyGrid loadMapFromYaml(const std::string& yaml_filename) {
  return loadMapFromFile(loadMapYaml(yaml_filename), yaml_filename);
}

EncodedMap encodeMap(const OccupancyGrid& map, MapSaveParameters sp) {
  if (sp.map_file_name.empty()) throw ob::UserError("map_saver: map_file_name: expected a file name");
  if (sp.occupied_thresh > 1.0) throw ob::UserError("map_saver: occupied_thresh: expected a number <= 1.0");
  if (sp.free_thresh < 0.0) throw ob::UserError("map_saver: free_thresh: expected a number >= 0.0");
  if (sp.occupied_thresh <= sp.free_thresh) {
    throw ob::UserError("map_saver: free_thresh: expected a number smaller than occupied_thresh");
  }
  if (sp.image_format.empty()) sp.image_format = sp.mode == MapMode::Scale ? "png" : "pgm";
  std::transform(sp.image_format.begin(), sp.image_format.end(), sp.image_format.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (sp.image_format != "pgm" && sp.image_format != "png") {
    throw ob::UserError("map_saver: image_format: expected pgm or png, got \"" + sp.image_format + "\"");
  }
  if (sp.mode == MapMode::Scale && sp.image_format == "pgm") {
    spdlog::warn(
        "map_saver: mode scale needs transparency, which pgm does not have; unknown cells become grey");
  }
  if (map.data.size() != static_cast<std::size_t>(map.width) * map.height) {
    throw std::invalid_argument("encodeMap: data size does not match width x height");
  }

  const int rows = static_cast<int>(map.height), cols = static_cast<int>(map.width);
  const bool with_alpha = sp.mode == MapMode::Scale && sp.image_format == "png";
  cv::Mat image(rows, cols, with_alpha ? CV_8UC4 : CV_8UC1);
  const int free_thresh_int = static_cast<int>(std::rint(sp.free_thresh * 100.0));
  const int occupied_thresh_int = static_cast<int>(std::rint(sp.occupied_thresh * 100.0));
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      const int cell =
          map.data[static_cast<std::size_t>(rows - y - 1) * map.width + static_cast<unsigned>(x)];
      const bool unknown = cell < 0 || cell > 100;
      std::uint8_t grey = 205;
      std::uint8_t alpha = 255;
      switch (sp.mode) {
        case MapMode::Trinary:
          if (unknown) {
            grey = 205;
          } else if (cell <= free_thresh_int) {
            grey = 254;
          } else if (cell >= occupied_thresh_int) {
            grey = 0;
          } else {
            grey = 205;
          }
          break;
        case MapMode::Scale:
          if (unknown) {
            grey = 128;  // ColorGray(0.5), transparent
            alpha = 0;
          } else {
            grey = static_cast<std::uint8_t>(std::lround(255.0 * (100.0 - cell) / 100.0));
          }
          break;
        case MapMode::Raw:
          grey = unknown ? 255 : static_cast<std::uint8_t>(cell);
          break;
      }
      if (with_alpha) {
        image.at<cv::Vec4b>(y, x) = cv::Vec4b(grey, grey, grey, alpha);
      } else {
        image.at<std::uint8_t>(y, x) = grey;
      }
    }
  }
  std::vector<std::uint8_t> bytes;
  if (!msgs::codecs::imencode("." + sp.image_format, image, bytes)) {
    throw std::runtime_error("encodeMap: OpenCV cannot encode " + sp.image_format);
  }

  EncodedMap out;
  out.image_path = sp.map_file_name + "." + sp.image_format;
  out.image_bytes.assign(bytes.begin(), bytes.end());
  out.yaml_path = sp.map_file_name + ".yaml";

  const double yaw = map.origin.orientation.yaw();
  YAML::Emitter e;
  e << YAML::Precision(7);
  e << YAML::BeginMap;
  e << YAML::Key << "image" << YAML::Value << std::filesystem::path(out.image_path).filename().string();
  e << YAML::Key << "mode" << YAML::Value << toString(sp.mode);
  e << YAML::Key << "resolution" << YAML::Value << static_cast<double>(map.resolution);
  e << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << map.origin.position.x
    << map.origin.position.y << yaw << YAML::EndSeq;
  e << YAML::Key << "negate" << YAML::Value << 0;
  if (sp.mode == MapMode::Trinary) {
    // The thresholds that read the three grey levels above back, not those that made them.
    e << YAML::Key << "occupied_thresh" << YAML::Value << 0.65;
    e << YAML::Key << "free_thresh" << YAML::Value << 0.196;
  } else {
    e << YAML::Key << "occupied_thresh" << YAML::Value << sp.occupied_thresh;
    e << YAML::Key << "free_thresh" << YAML::Value << sp.free_thresh;
  }
  e << YAML::EndMap;
  out.yaml_text = std::string(e.c_str()) + "\n";
  return out;
}

void saveMapToFile(const OccupancyGrid& map, const MapSaveParameters& save_parameters) {
  const EncodedMap encoded = encodeMap(map, save_parameters);
  ob::writeFileAtomic(encoded.image_path, encoded.image_bytes);
  ob::writeFileAtomic(encoded.yaml_path, encoded.yaml_text);
}

}  // namespace ob::costmap
