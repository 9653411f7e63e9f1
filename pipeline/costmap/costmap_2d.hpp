#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "pipeline/costmap/cost_values.hpp"

namespace ob::costmap {

//! A map cell index pair (mx, my) [cells].
struct MapLocation {
  unsigned int x = 0;
  unsigned int y = 0;
  friend bool operator==(const MapLocation& a, const MapLocation& b) { return a.x == b.x && a.y == b.y; }
};

//! A point in the costmap's global frame [m].
struct WorldPoint {
  double x = 0.0;
  double y = 0.0;
};

//! A 2-D grid of uint8 costs — nav2_costmap_2d::Costmap2D without ROS.
//!
//! Geometry: size_x × size_y cells of `resolution` [m/cell]; the map's lower-left corner (the
//! outer corner of cell (0,0)) is at `origin` [m] in the global frame (odom for a rolling local
//! costmap, map for a global one). Cell (mx, my) covers
//! [origin_x + mx·res, origin_x + (mx+1)·res) × [origin_y + my·res, origin_y + (my+1)·res);
//! row-major storage, index = my · size_x + mx.
class Costmap2D {
 public:
  Costmap2D() = default;
  Costmap2D(unsigned int cells_size_x, unsigned int cells_size_y, double resolution, double origin_x,
            double origin_y, std::uint8_t default_value = FREE_SPACE);

  //! Reallocates to a new geometry; every cell becomes the default value.
  void resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x,
                 double origin_y);

  std::uint8_t getCost(unsigned int mx, unsigned int my) const { return costmap_[getIndex(mx, my)]; }
  std::uint8_t getCost(unsigned int index) const { return costmap_[index]; }
  void setCost(unsigned int mx, unsigned int my, std::uint8_t cost) { costmap_[getIndex(mx, my)] = cost; }

  //! Centre of cell (mx, my) in world coordinates [m].
  void mapToWorld(unsigned int mx, unsigned int my, double& wx, double& wy) const {
    wx = origin_x_ + (mx + 0.5) * resolution_;
    wy = origin_y_ + (my + 0.5) * resolution_;
  }
  WorldPoint mapToWorld(unsigned int mx, unsigned int my) const {
    WorldPoint p;
    mapToWorld(mx, my, p.x, p.y);
    return p;
  }
  //! Cell holding the world point; false when it lies outside the map.
  bool worldToMap(double wx, double wy, unsigned int& mx, unsigned int& my) const;
  //! Cell coordinates without a bounds check (may be negative or past the size).
  //! Uses floor, so points just left of / below the origin map to -1, not 0.
  void worldToMapNoBounds(double wx, double wy, int& mx, int& my) const;
  //! Cell coordinates clamped into the map.
  void worldToMapEnforceBounds(double wx, double wy, int& mx, int& my) const;

  unsigned int getIndex(unsigned int mx, unsigned int my) const { return my * size_x_ + mx; }
  void indexToCells(unsigned int index, unsigned int& mx, unsigned int& my) const {
    my = index / size_x_;
    mx = index - my * size_x_;
  }

  unsigned int getSizeInCellsX() const { return size_x_; }
  unsigned int getSizeInCellsY() const { return size_y_; }
  double getSizeInMetersX() const { return (size_x_ == 0 ? 0 : size_x_ - 1 + 0.5) * resolution_; }
  double getSizeInMetersY() const { return (size_y_ == 0 ? 0 : size_y_ - 1 + 0.5) * resolution_; }
  double getOriginX() const { return origin_x_; }
  double getOriginY() const { return origin_y_; }
  double getResolution() const { return resolution_; }
  std::uint8_t getDefaultValue() const { return default_value_; }
  void setDefaultValue(std::uint8_t c) { default_value_ = c; }

  //! Raw cells, row-major (Nav2's getCharMap()). For layers that combine grids in place.
  std::uint8_t* getCharMap() { return costmap_.data(); }
  const std::uint8_t* getCharMap() const { return costmap_.data(); }
  const std::vector<std::uint8_t>& data() const { return costmap_; }

  //! Every cell back to the default value.
  void resetMap() { costmap_.assign(costmap_.size(), default_value_); }
  //! Cells [x0, xn) × [y0, yn) back to the default value.
  void resetMap(unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn) {
    resetMapToValue(x0, y0, xn, yn, default_value_);
  }
  void resetMapToValue(unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn,
                       std::uint8_t value);

  //! Moves the map's origin (rolling window): the origin snaps to a whole number of cells from
  //! the old one, cells where old and new window overlap keep their cost, the rest get the
  //! default value.
  void updateOrigin(double new_origin_x, double new_origin_y);

  //! Number of cells that covers `world_dist` [m] (rounded up).
  unsigned int cellDistance(double world_dist) const;

  //! Sets every cell inside a convex polygon (world coordinates [m]) to `cost`. False when a
  //! vertex is off the map (nothing is set then), as in Nav2.
  bool setConvexPolygonCost(const std::vector<WorldPoint>& polygon, std::uint8_t cost);
  //! Cells on the outline of a polygon given in map coordinates.
  void polygonOutlineCells(const std::vector<MapLocation>& polygon, std::vector<MapLocation>& cells) const;
  //! Cells inside (and on) a convex polygon given in map coordinates.
  void convexFillCells(const std::vector<MapLocation>& polygon, std::vector<MapLocation>& cells) const;

  //! Copies a window of another costmap (world bounds [m]) into this one, resizing it to fit;
  //! false when the window is not inside `source`.
  bool copyWindow(const Costmap2D& source, double win_origin_x, double win_origin_y, double win_size_x,
                  double win_size_y);

  //! Walks the cells of the Bresenham line from (x0, y0) to (x1, y1) [cells] and calls
  //! `at(index)` on each, skipping the first `min_length` cells and stopping after
  //! `max_length` cells — nav2_costmap_2d::Costmap2D::raytraceLine.
  template <class ActionType>
  void raytraceLine(ActionType at, unsigned int x0, unsigned int y0, unsigned int x1, unsigned int y1,
                    unsigned int max_length = UINT32_MAX, unsigned int min_length = 0) const;

 private:
  template <class ActionType>
  static void bresenham2D(ActionType at, unsigned int abs_da, unsigned int abs_db, int error_b, int offset_a,
                          int offset_b, unsigned int offset, unsigned int max_length);

  unsigned int size_x_ = 0;
  unsigned int size_y_ = 0;
  double resolution_ = 0.0;  // [m/cell]
  double origin_x_ = 0.0;    // [m]
  double origin_y_ = 0.0;    // [m]
  std::uint8_t default_value_ = FREE_SPACE;
  std::vector<std::uint8_t> costmap_;
};

template <class ActionType>
void Costmap2D::raytraceLine(ActionType at, unsigned int x0, unsigned int y0, unsigned int x1,
                             unsigned int y1, unsigned int max_length, unsigned int min_length) const {
  int dx_full = static_cast<int>(x1) - static_cast<int>(x0);
  int dy_full = static_cast<int>(y1) - static_cast<int>(y0);
  // Skip the first min_length cells along the line by moving the start point.
  const double dist = std::hypot(dx_full, dy_full);
  if (dist < min_length) return;
  unsigned int min_x0 = x0, min_y0 = y0;
  if (dist > 0.0) {
    min_x0 = static_cast<unsigned int>(static_cast<int>(x0) + dx_full / dist * min_length);
    min_y0 = static_cast<unsigned int>(static_cast<int>(y0) + dy_full / dist * min_length);
  }
  int dx = static_cast<int>(x1) - static_cast<int>(min_x0);
  int dy = static_cast<int>(y1) - static_cast<int>(min_y0);
  const unsigned int abs_dx = static_cast<unsigned int>(std::abs(dx));
  const unsigned int abs_dy = static_cast<unsigned int>(std::abs(dy));
  const int offset_dx = dx > 0 ? 1 : -1;
  const int offset_dy = (dy > 0 ? 1 : -1) * static_cast<int>(size_x_);
  const unsigned int offset = min_y0 * size_x_ + min_x0;
  // Scale max_length from "cells along the line" to steps along the major axis.
  const double scale = (dist == 0.0) ? 1.0 : std::min(1.0, max_length / dist);
  if (abs_dx >= abs_dy) {
    const int error_y = static_cast<int>(abs_dx / 2);
    bresenham2D(at, abs_dx, abs_dy, error_y, offset_dx, offset_dy, offset,
                static_cast<unsigned int>(scale * abs_dx));
  } else {
    const int error_x = static_cast<int>(abs_dy / 2);
    bresenham2D(at, abs_dy, abs_dx, error_x, offset_dy, offset_dx, offset,
                static_cast<unsigned int>(scale * abs_dy));
  }
}

template <class ActionType>
void Costmap2D::bresenham2D(ActionType at, unsigned int abs_da, unsigned int abs_db, int error_b,
                            int offset_a, int offset_b, unsigned int offset, unsigned int max_length) {
  const unsigned int end = std::min(max_length, abs_da);
  for (unsigned int i = 0; i < end; ++i) {
    at(offset);
    offset += offset_a;
    error_b += static_cast<int>(abs_db);
    if (static_cast<unsigned int>(error_b) >= abs_da) {
      offset += offset_b;
      error_b -= static_cast<int>(abs_da);
    }
  }
  at(offset);
}

}  // namespace ob::costmap
