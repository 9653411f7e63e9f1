#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "msgs/time.hpp"
#include "pipeline/costmap/costmap_2d.hpp"
#include "pipeline/costmap/map_io.hpp"
#include "pipeline/costmap/occupancy_grid.hpp"

namespace ob::costmap {

//! Nav2's cost -> occupancy table (Costmap2DPublisher): 0 -> 0, 1..252 -> 1..98 linearly
//! (1 + 97 · (c − 1) / 251), INSCRIBED 253 -> 99, LETHAL 254 -> 100, NO_INFORMATION 255 -> -1.
const std::array<std::int8_t, 256>& costTranslationTable();

//! The costmap as the OccupancyGrid Nav2 publishes on <costmap>/costmap.
OccupancyGrid costmapToOccupancyGrid(const Costmap2D& costmap, const std::string& frame_id,
                                     msgs::Time stamp = {});

//! An sRGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
};

//! RViz's "costmap" colour scheme (rviz_default_plugins makeCostmapPalette), indexed by the
//! occupancy value as a byte (-1 -> 255): 1..98 run from blue to red ((255·v/100, 0, 255 −
//! 255·v/100)), 99 (inscribed) cyan, 100 (lethal) purple, -1 (unknown) grey-green (0x70, 0x89,
//! 0x86), 101..127 green and other negatives red to yellow (illegal values). 0 (free) is
//! transparent in RViz; here it is white, the background the image is viewed on.
const std::array<Rgb, 256>& costmapPalette();

//! A PNG of the costmap in that palette, top row = largest y (as a map image).
std::string encodeCostmapPng(const Costmap2D& costmap);

//! The costmap as map_saver saves it from the published OccupancyGrid (defaults: trinary,
//! free_thresh 0.25, occupied_thresh 0.65): `save_parameters.map_file_name` without extension.
EncodedMap encodeCostmapAsMap(const Costmap2D& costmap, const std::string& frame_id,
                              const MapSaveParameters& save_parameters);

//! A saved costmap as map_server's loader reads it back, against the costmap it came from.
struct MapReadBack {
  std::size_t free = 0;                  // cells read back as 0
  std::size_t intermediate = 0;          // 1..99 (scale and raw only)
  std::size_t occupied = 0;              // 100
  std::size_t unknown = 0;               // -1
  std::size_t known_became_unknown = 0;  // unknown, though their cost was not NO_INFORMATION
  std::size_t changed = 0;               // not the value of costmapToOccupancyGrid (what Nav2 publishes)
};

//! Counts `loaded` (a map read from a saved `costmap`, same size) as above.
MapReadBack compareReadBack(const Costmap2D& costmap, const OccupancyGrid& loaded);

//! The paths writeCostmapFiles wrote.
struct CostmapFiles {
  std::string map_image_path;  // the map_server image: <dir>/costmap.pgm, or costmap_scale.png
  std::string map_yaml_path;   // <dir>/costmap.yaml, naming map_image_path's file
  std::string png_path;        // <dir>/costmap.png, the RViz-coloured picture
};

//! Writes the costmap as map_saver saves it in `mode` (thresholds 0.25 / 0.65) to
//! <dir>/costmap.yaml and its image, and the coloured <dir>/costmap.png: everything is encoded
//! first, then each file is written atomically. Trinary and raw write costmap.pgm; scale needs
//! alpha, so it writes a PNG, costmap_scale.png (costmap.png is the coloured picture).
CostmapFiles writeCostmapFiles(const Costmap2D& costmap, const std::string& frame_id, const std::string& dir,
                               MapMode mode = MapMode::Trinary);

}  // namespace ob::costmap
