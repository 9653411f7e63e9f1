#pragma once

#include <cstdint>
#include <vector>

#include "msgs/geometry.hpp"
#include "msgs/time.hpp"

namespace ob::costmap {

//! Occupancy values of nav_msgs/OccupancyGrid (nav2_util/occ_grid_values.hpp).
inline constexpr std::int8_t OCC_GRID_UNKNOWN = -1;
inline constexpr std::int8_t OCC_GRID_FREE = 0;
inline constexpr std::int8_t OCC_GRID_OCCUPIED = 100;

//! nav_msgs/OccupancyGrid as a value type: what map_server publishes and map_saver saves.
//! `data` is row-major starting with the cell at `origin` (the lower-left corner of the map, the
//! *bottom* row of the image): index = y · width + x. Values: -1 unknown, 0..100 occupancy [%].
struct OccupancyGrid {
  msgs::Header header;       // frame_id "map" by default
  float resolution = 0.0F;   // [m/cell]
  std::uint32_t width = 0;   // [cells]
  std::uint32_t height = 0;  // [cells]
  msgs::Pose origin;         // lower-left corner of cell (0, 0) in header.frame_id
  std::vector<std::int8_t> data;

  std::int8_t at(std::uint32_t x, std::uint32_t y) const {
    return data[static_cast<std::size_t>(y) * width + x];
  }
};

}  // namespace ob::costmap
