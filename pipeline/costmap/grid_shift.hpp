#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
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
//! window overlap keep their value, the rest become `fill`. In place (no allocation: a rolling
//! window moves on most updates). Used for every per-cell array that must follow a rolling
//! window (costs, voxel columns, timestamps).
template <class T>
void shiftCells(std::vector<T>& cells, unsigned int size_x, unsigned int size_y, const GridShift& shift,
                const T& fill) {
  if (shift.none()) return;
  const int sx = static_cast<int>(size_x), sy = static_cast<int>(size_y);
  // New cell (x, y) is old cell (x + cells_x, y + cells_y) where that exists.
  const int dx = shift.cells_x, dy = shift.cells_y;
  if (std::abs(dx) >= sx || std::abs(dy) >= sy) {
    std::fill(cells.begin(), cells.end(), fill);
    return;
  }
  const int x_begin = std::max(0, -dx), x_end = std::min(sx, sx - dx);  // new columns with an old cell
  auto row = [&](int y) { return cells.begin() + static_cast<std::ptrdiff_t>(y) * sx; };
  auto move_row = [&](int y) {
    const int old_y = y + dy;
    if (old_y < 0 || old_y >= sy) {
      std::fill(row(y), row(y) + sx, fill);
      return;
    }
    // Within a row the ranges overlap when dy == 0: copy in the direction that is safe.
    auto src = row(old_y) + (x_begin + dx), dst = row(y) + x_begin;
    if (dst <= src) {
      std::copy(src, src + (x_end - x_begin), dst);
    } else {
      std::copy_backward(src, src + (x_end - x_begin), dst + (x_end - x_begin));
    }
    std::fill(row(y), row(y) + x_begin, fill);
    std::fill(row(y) + x_end, row(y) + sx, fill);
  };
  // Rows read from later rows go first when moving up (dy > 0), last when moving down.
  if (dy >= 0) {
    for (int y = 0; y < sy; ++y) move_row(y);
  } else {
    for (int y = sy - 1; y >= 0; --y) move_row(y);
  }
}

}  // namespace ob::costmap
