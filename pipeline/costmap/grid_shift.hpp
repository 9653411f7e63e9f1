#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ob::costmap {

//! How a rolling window moves: whole cells, so that a cell keeps covering the same ground.
struct GridShift {
  int cells_x = 0;            // [cells], + when the window moves towards +x
  int cells_y = 0;            // [cells]
  double new_origin_x = 0.0;  // [m], the old origin moved by whole cells
  double new_origin_y = 0.0;  // [m]

  bool none() const { return cells_x == 0 && cells_y == 0; }
};

//! The shift that brings a grid with `origin` close to `requested_origin` [m]: floor of the offset
//! in cells, so the new origin never lies right of / above the requested one.
inline GridShift computeGridShift(double origin_x, double origin_y, double resolution,
                                  double requested_origin_x, double requested_origin_y) {
  GridShift s;
  s.cells_x = static_cast<int>(std::floor((requested_origin_x - origin_x) / resolution));
  s.cells_y = static_cast<int>(std::floor((requested_origin_y - origin_y) / resolution));
  s.new_origin_x = origin_x + s.cells_x * resolution;
  s.new_origin_y = origin_y + s.cells_y * resolution;
  return s;
}

//! Moves row-major cells of a size_x × size_y grid by a shift: cells where the old and the new
//! window overlap keep their value, the rest become `fill`. Used for every per-cell array that
//! must follow a rolling window (costs, voxel columns, timestamps).
template <class T>
void shiftCells(std::vector<T>& cells, unsigned int size_x, unsigned int size_y, const GridShift& shift,
                const T& fill) {
  if (shift.none()) return;
  const int sx = static_cast<int>(size_x), sy = static_cast<int>(size_y);
  // Overlap of the old and the new window, in old-grid cells.
  const int lower_x = std::clamp(shift.cells_x, 0, sx), lower_y = std::clamp(shift.cells_y, 0, sy);
  const int upper_x = std::clamp(shift.cells_x + sx, 0, sx), upper_y = std::clamp(shift.cells_y + sy, 0, sy);
  std::vector<T> next(cells.size(), fill);
  for (int y = lower_y; y < upper_y; ++y) {
    const int ny = y - shift.cells_y;
    std::copy_n(cells.begin() + static_cast<std::ptrdiff_t>(y) * sx + lower_x, upper_x - lower_x,
                next.begin() + static_cast<std::ptrdiff_t>(ny) * sx + (lower_x - shift.cells_x));
  }
  cells.swap(next);
}

}  // namespace ob::costmap
