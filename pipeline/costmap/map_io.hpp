#pragma once

#include <array>
#include <optional>
#include <string>

#include "pipeline/costmap/occupancy_grid.hpp"

namespace ob::costmap {

//! How image pixels map to occupancy (map_server's `mode`).
enum class MapMode { Trinary, Scale, Raw };

//! "trinary", "scale", "raw".
const char* toString(MapMode mode);

//! The mode named by toString's name; nullopt for any other text.
std::optional<MapMode> mapModeFromString(const std::string& name);

//! The map YAML of nav2_map_server (loadMapYaml's LoadParameters).
struct MapLoadParameters {
  std::string image_file_name;     // resolved: relative names are relative to the YAML's folder
  double resolution = 0.0;         // [m/pixel]
  std::array<double, 3> origin{};  // [m, m, rad] lower-left pixel's corner in the map frame
  double free_thresh = 0.0;        // occupancy probability at or below which a pixel is free
  double occupied_thresh = 0.0;    // occupancy probability at or above which it is occupied
  MapMode mode = MapMode::Trinary;
  bool negate = false;  // white = occupied instead of black = occupied
  int image_line = 0;   // line of `image:` in the YAML, for messages
};

//! Reads a map YAML. `image`, `resolution`, `origin` (3 numbers), `free_thresh`,
//! `occupied_thresh` and `negate` (0/1 or a boolean) are required, as in map_server; `mode`
//! defaults to trinary. Errors are UserErrors `FILE:LINE: KEY: expected ...`.
MapLoadParameters loadMapYaml(const std::string& yaml_filename);

//! Reads the image (PGM, PNG, any 8- or 16-bit format OpenCV reads) into an OccupancyGrid in
//! frame "map", as nav2_map_server's loadMapFromFile:
//!   shade = mean of the colour channels / max value; occ = negate ? shade : 1 − shade;
//!   trinary: occ >= occupied_thresh -> 100, occ <= free_thresh -> 0, else -1;
//!   scale: the same, with values between the thresholds scaled to 1..99;
//!   raw: the pixel value itself (shade · 255) when 0..100, else -1 (negate does not apply);
//!   trinary and scale: a pixel with alpha < 255 is unknown (-1).
//! The image's top row is the map's last row (largest y).
OccupancyGrid loadMapFromFile(const MapLoadParameters& load_parameters,
                              const std::string& yaml_filename = "");

//! loadMapYaml + loadMapFromFile.
OccupancyGrid loadMapFromYaml(const std::string& yaml_filename);

//! map_saver's SaveParameters.
struct MapSaveParameters {
  std::string map_file_name;      // path without extension: writes <name>.<format> and <name>.yaml
  std::string image_format;       // "pgm" or "png"; "" = png for scale, pgm otherwise
  double free_thresh = 0.25;      // map_saver's free_thresh_default
  double occupied_thresh = 0.65;  // map_saver's occupied_thresh_default
  MapMode mode = MapMode::Trinary;
};

//! The bytes of both files of a saved map, not yet written.
struct EncodedMap {
  std::string image_path;  // <map_file_name>.<format>
  std::string image_bytes;
  std::string yaml_path;  // <map_file_name>.yaml
  std::string yaml_text;
};

//! Encodes a map as map_saver writes it:
//!   trinary: -1 or > 100 -> 205 (unknown), <= rint(100 · free_thresh) -> 254, >= rint(100 ·
//!   occupied_thresh) -> 0, else 205; the YAML then says occupied_thresh 0.65, free_thresh 0.196,
//!   the thresholds that read those three grey levels back (current nav2_map_server);
//!   scale: grey (100 − occ) / 100, unknown transparent (PNG with alpha);
//!   raw: the occupancy value as the pixel, unknown 255.
//! Throws UserError on inconsistent thresholds (occupied > 1, free < 0, free >= occupied).
EncodedMap encodeMap(const OccupancyGrid& map, MapSaveParameters save_parameters);

//! encodeMap, then both files with atomic writes.
void saveMapToFile(const OccupancyGrid& map, const MapSaveParameters& save_parameters);

}  // namespace ob::costmap
