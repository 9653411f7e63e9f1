#pragma once

#include <array>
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

//! Writes <dir>/costmap.pgm, <dir>/costmap.yaml and <dir>/costmap.png: everything is encoded
//! first, then each file is written atomically.
void writeCostmapFiles(const Costmap2D& costmap, const std::string& frame_id, const std::string& dir);

}  // namespace ob::costmap
