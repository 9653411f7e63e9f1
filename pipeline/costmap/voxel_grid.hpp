#pragma once

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace ob::costmap {

//! State of one voxel.
enum class VoxelStatus { FREE = 0, UNKNOWN = 1, MARKED = 2 };

//! A 3-D occupancy grid stored as one 32-bit column per 2-D cell — nav2_voxel_grid::VoxelGrid.
//!
//! Voxel z (0 <= z < 16) of a column uses bit z ("seen") and bit z + 16 ("marked"):
//!   both clear = known FREE, only bit z = UNKNOWN, both set = MARKED.
//! A fresh column is 0x0000FFFF: all 16 voxels unknown. With size_z < 16 the voxels above size_z
//! stay unknown forever; the VoxelLayer adds 16 − size_z to its unknown threshold for them.
//! Coordinates are in cells, row-major columns (index = y · size_x + x).
class VoxelGrid {
 public:
  static constexpr unsigned int kMaxSizeZ = 16;
  static constexpr std::uint32_t kUnknownColumn = ~std::uint32_t{0} >> 16;

  //! `size_z` must be <= 16 (std::invalid_argument otherwise).
  VoxelGrid(unsigned int size_x = 0, unsigned int size_y = 0, unsigned int size_z = 0);

  //! New geometry; every voxel becomes unknown.
  void resize(unsigned int size_x, unsigned int size_y, unsigned int size_z);
  //! Every voxel back to unknown.
  void reset();

  std::uint32_t* getData() { return data_.data(); }
  std::vector<std::uint32_t>& columns() { return data_; }
  const std::vector<std::uint32_t>& columns() const { return data_; }

  void markVoxel(unsigned int x, unsigned int y, unsigned int z);
  //! Marks voxel (x, y, z); true when the column then holds more than `marked_threshold` marked
  //! voxels (the 2-D cell should become an obstacle).
  bool markVoxelInMap(unsigned int x, unsigned int y, unsigned int z, unsigned int marked_threshold);
  void clearVoxel(unsigned int x, unsigned int y, unsigned int z);
  void clearVoxelColumn(unsigned int index) { data_[index] = 0; }

  VoxelStatus getVoxel(unsigned int x, unsigned int y, unsigned int z) const;
  //! MARKED when more than `marked_threshold` voxels are marked, else UNKNOWN when more than
  //! `unknown_threshold` are unknown, else FREE. Out of bounds is UNKNOWN.
  VoxelStatus getVoxelColumn(unsigned int x, unsigned int y, unsigned int unknown_threshold = 0,
                             unsigned int marked_threshold = 0) const;

  //! Marks the voxels on the 3-D Bresenham line between two points [cells, fractional].
  void markVoxelLine(double x0, double y0, double z0, double x1, double y1, double z1,
                     unsigned int max_length = UINT_MAX);
  //! Clears them.
  void clearVoxelLine(double x0, double y0, double z0, double x1, double y1, double z1,
                      unsigned int max_length = UINT_MAX, unsigned int min_length = 0);
  //! Clears them and updates the 2-D cost of each column crossed: `free_cost` when at most
  //! `mark_threshold` voxels stay marked and at most `unknown_threshold` are unknown,
  //! `unknown_cost` when marked <= mark_threshold but more are unknown, unchanged otherwise.
  //! `map_2d` has the grid's x/y geometry. Nothing happens when an end point is out of bounds.
  void clearVoxelLineInMap(double x0, double y0, double z0, double x1, double y1, double z1,
                           std::uint8_t* map_2d, unsigned int unknown_threshold, unsigned int mark_threshold,
                           std::uint8_t free_cost = 0, std::uint8_t unknown_cost = 255,
                           unsigned int max_length = UINT_MAX, unsigned int min_length = 0);

  unsigned int sizeX() const { return size_x_; }
  unsigned int sizeY() const { return size_y_; }
  unsigned int sizeZ() const { return size_z_; }

  static unsigned int numBits(unsigned int n);
  //! True when `n` has at most `bit_threshold` bits set.
  static bool bitsBelowThreshold(unsigned int n, unsigned int bit_threshold);

  //! Calls at(column_index, z_mask) on every voxel of the 3-D Bresenham line from (x0, y0, z0) to
  //! (x1, y1, z1) [cells], skipping the first `min_length` cells and stopping after `max_length`
  //! (nav2_voxel_grid::VoxelGrid::raytraceLine). z_mask has bits z and z + 16 set.
  template <class ActionType>
  void raytraceLine(ActionType at, double x0, double y0, double z0, double x1, double y1, double z1,
                    unsigned int max_length = UINT_MAX, unsigned int min_length = 0) const;

 private:
  bool inBounds(double x0, double y0, double z0, double x1, double y1, double z1) const;

  unsigned int size_x_ = 0;
  unsigned int size_y_ = 0;
  unsigned int size_z_ = 0;
  std::vector<std::uint32_t> data_;
};

template <class ActionType>
void VoxelGrid::raytraceLine(ActionType at, double x0, double y0, double z0, double x1, double y1, double z1,
                             unsigned int max_length, unsigned int min_length) const {
  const double dist = std::sqrt((x0 - x1) * (x0 - x1) + (y0 - y1) * (y0 - y1) + (z0 - z1) * (z0 - z1));
  if (static_cast<unsigned int>(dist) < min_length) return;
  double scale = 1.0, sx0 = x0, sy0 = y0, sz0 = z0;
  if (dist > 0.0) {
    scale = std::min(1.0, max_length / dist);
    // Start min_length cells along the line.
    sx0 = x0 + (x1 - x0) / dist * min_length;
    sy0 = y0 + (y1 - y0) / dist * min_length;
    sz0 = z0 + (z1 - z0) / dist * min_length;
  }
  const int dx = static_cast<int>(x1) - static_cast<int>(sx0);
  const int dy = static_cast<int>(y1) - static_cast<int>(sy0);
  const int dz = static_cast<int>(z1) - static_cast<int>(sz0);
  // Per axis: |delta| and the step it makes on the column offset (x, y) or the z mask (z).
  const unsigned int abs_d[3] = {static_cast<unsigned>(std::abs(dx)), static_cast<unsigned>(std::abs(dy)),
                                 static_cast<unsigned>(std::abs(dz))};
  const int step_offset[3] = {dx > 0 ? 1 : -1, (dy > 0 ? 1 : -1) * static_cast<int>(size_x_), 0};
  const bool z_up = dz > 0;

  unsigned int z_mask = ((1U << 16) | 1U) << static_cast<unsigned int>(sz0);
  unsigned int offset = static_cast<unsigned int>(sy0) * size_x_ + static_cast<unsigned int>(sx0);
  auto step = [&](int axis) {
    if (axis == 2) {
      z_mask = z_up ? z_mask << 1 : z_mask >> 1;
    } else {
      offset += step_offset[axis];
    }
  };

  // The dominant axis steps every iteration; the other two when their error overflows. Ties go to
  // x, then y, as in Nav2.
  int a = 0;
  if (abs_d[0] >= std::max(abs_d[1], abs_d[2])) {
    a = 0;
  } else if (abs_d[1] >= abs_d[2]) {
    a = 1;
  } else {
    a = 2;
  }
  const int b = a == 0 ? 1 : 0;
  const int c = a == 2 ? 1 : 2;
  int error_b = static_cast<int>(abs_d[a] / 2);
  int error_c = static_cast<int>(abs_d[a] / 2);
  const unsigned int end = std::min(static_cast<unsigned int>(scale * abs_d[a]), abs_d[a]);
  for (unsigned int i = 0; i < end; ++i) {
    at(offset, z_mask);
    step(a);
    error_b += static_cast<int>(abs_d[b]);
    error_c += static_cast<int>(abs_d[c]);
    if (static_cast<unsigned int>(error_b) >= abs_d[a]) {
      step(b);
      error_b -= static_cast<int>(abs_d[a]);
    }
    if (static_cast<unsigned int>(error_c) >= abs_d[a]) {
      step(c);
      error_c -= static_cast<int>(abs_d[a]);
    }
  }
  at(offset, z_mask);
}

}  // namespace ob::costmap
