#include "pipeline/costmap/costmap_2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pipeline/costmap/grid_shift.hpp"

namespace ob::costmap {

Costmap2D::Costmap2D(unsigned int cells_size_x, unsigned int cells_size_y, double resolution, double origin_x,
                     double origin_y, std::uint8_t default_value)
    : default_value_(default_value) {
  resizeMap(cells_size_x, cells_size_y, resolution, origin_x, origin_y);
}

void Costmap2D::resizeMap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x,
                          double origin_y) {
  if (!(resolution > 0.0)) throw std::invalid_argument("Costmap2D: resolution must be > 0");
  size_x_ = size_x;
  size_y_ = size_y;
  resolution_ = resolution;
  origin_x_ = origin_x;
  origin_y_ = origin_y;
  costmap_.assign(static_cast<std::size_t>(size_x) * size_y, default_value_);
}

bool Costmap2D::worldToMap(double wx, double wy, unsigned int& mx, unsigned int& my) const {
  // Written so that NaN coordinates fail every comparison and are rejected.
  if (!(wx >= origin_x_ && wy >= origin_y_)) return false;
  const double fx = (wx - origin_x_) / resolution_;
  const double fy = (wy - origin_y_) / resolution_;
  if (!(fx < size_x_ && fy < size_y_)) return false;
  mx = static_cast<unsigned int>(fx);
  my = static_cast<unsigned int>(fy);
  return mx < size_x_ && my < size_y_;
}

namespace {

//! floor(v) as an int, saturated to the int range (a cast of an out-of-range double is undefined).
int floorToInt(double v) {
  constexpr double kMin = static_cast<double>(std::numeric_limits<int>::min());
  constexpr double kMax = static_cast<double>(std::numeric_limits<int>::max());
  if (!(v > kMin)) return std::numeric_limits<int>::min();  // also NaN
  if (v >= kMax) return std::numeric_limits<int>::max();
  return static_cast<int>(std::floor(v));
}

}  // namespace

void Costmap2D::worldToMapNoBounds(double wx, double wy, int& mx, int& my) const {
  mx = floorToInt((wx - origin_x_) / resolution_);
  my = floorToInt((wy - origin_y_) / resolution_);
}

void Costmap2D::worldToMapEnforceBounds(double wx, double wy, int& mx, int& my) const {
  // Bounds of an empty update are +-DBL_MAX: clamp before converting to int.
  worldToMapNoBounds(wx, wy, mx, my);
  mx = std::clamp(mx, 0, static_cast<int>(size_x_) - 1);
  my = std::clamp(my, 0, static_cast<int>(size_y_) - 1);
}

void Costmap2D::resetMapToValue(unsigned int x0, unsigned int y0, unsigned int xn, unsigned int yn,
                                std::uint8_t value) {
  xn = std::min(xn, size_x_);
  yn = std::min(yn, size_y_);
  if (x0 >= xn || y0 >= yn) return;
  for (unsigned int y = y0; y < yn; ++y) {
    std::fill_n(costmap_.begin() + getIndex(x0, y), xn - x0, value);
  }
}

void Costmap2D::updateOrigin(double new_origin_x, double new_origin_y) {
  // Move by a whole number of cells so that cells keep their meaning.
  const GridShift shift = computeGridShift(origin_x_, origin_y_, resolution_, new_origin_x, new_origin_y);
  if (shift.none()) return;
  shiftCells(costmap_, size_x_, size_y_, shift, default_value_);
  origin_x_ = shift.new_origin_x;
  origin_y_ = shift.new_origin_y;
}

unsigned int Costmap2D::cellDistance(double world_dist) const {
  const double cells = std::max(0.0, std::ceil(world_dist / resolution_));
  return static_cast<unsigned int>(cells);
}

bool Costmap2D::setConvexPolygonCost(const std::vector<WorldPoint>& polygon, std::uint8_t cost) {
  std::vector<MapLocation> map_polygon;
  map_polygon.reserve(polygon.size());
  for (const auto& p : polygon) {
    MapLocation loc;
    if (!worldToMap(p.x, p.y, loc.x, loc.y)) return false;
    map_polygon.push_back(loc);
  }
  std::vector<MapLocation> cells;
  convexFillCells(map_polygon, cells);
  for (const auto& c : cells) setCost(c.x, c.y, cost);
  return true;
}

void Costmap2D::polygonOutlineCells(const std::vector<MapLocation>& polygon,
                                    std::vector<MapLocation>& cells) const {
  if (polygon.empty()) return;
  auto collect = [&](unsigned int offset) {
    MapLocation loc;
    indexToCells(offset, loc.x, loc.y);
    cells.push_back(loc);
  };
  for (std::size_t i = 0; i + 1 < polygon.size(); ++i) {
    raytraceLine(collect, polygon[i].x, polygon[i].y, polygon[i + 1].x, polygon[i + 1].y);
  }
  // Close the polygon.
  raytraceLine(collect, polygon.back().x, polygon.back().y, polygon.front().x, polygon.front().y);
}

void Costmap2D::convexFillCells(const std::vector<MapLocation>& polygon,
                                std::vector<MapLocation>& cells) const {
  if (polygon.size() < 3) return;
  std::vector<MapLocation> outline;
  polygonOutlineCells(polygon, outline);
  std::sort(outline.begin(), outline.end(), [](const MapLocation& a, const MapLocation& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  // For each column the outline spans, fill from its lowest to its highest outline cell.
  std::size_t i = 0;
  while (i < outline.size()) {
    const unsigned int x = outline[i].x;
    unsigned int min_y = outline[i].y, max_y = outline[i].y;
    while (i < outline.size() && outline[i].x == x) {
      min_y = std::min(min_y, outline[i].y);
      max_y = std::max(max_y, outline[i].y);
      ++i;
    }
    for (unsigned int y = min_y; y <= max_y; ++y) cells.push_back({x, y});
  }
}

bool Costmap2D::copyWindow(const Costmap2D& source, double win_origin_x, double win_origin_y,
                           double win_size_x, double win_size_y) {
  unsigned int lx, ly, ux, uy;
  if (!source.worldToMap(win_origin_x, win_origin_y, lx, ly) ||
      !source.worldToMap(win_origin_x + win_size_x, win_origin_y + win_size_y, ux, uy)) {
    return false;
  }
  default_value_ = source.default_value_;
  resizeMap(ux - lx, uy - ly, source.resolution_, win_origin_x, win_origin_y);
  for (unsigned int y = 0; y < size_y_; ++y) {
    std::copy_n(source.costmap_.begin() + source.getIndex(lx, ly + y), size_x_,
                costmap_.begin() + getIndex(0, y));
  }
  return true;
}

}  // namespace ob::costmap
