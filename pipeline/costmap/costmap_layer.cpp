#include "pipeline/costmap/costmap_layer.hpp"

#include <algorithm>

#include "pipeline/costmap/layered_costmap.hpp"

namespace ob::costmap {

const char* toString(CombinationMethod method) {
  switch (method) {
    case CombinationMethod::Overwrite:
      return "Overwrite";
    case CombinationMethod::Max:
      return "Max";
    case CombinationMethod::MaxWithoutUnknownOverwrite:
      return "MaxWithoutUnknownOverwrite";
  }
  return "?";
}

void CostmapLayer::matchSize() {
  const Costmap2D* master = layered_costmap_->getCostmap();
  resizeMap(master->getSizeInCellsX(), master->getSizeInCellsY(), master->getResolution(),
            master->getOriginX(), master->getOriginY());
}

void CostmapLayer::touch(double x, double y, double* min_x, double* min_y, double* max_x, double* max_y) {
  *min_x = std::min(x, *min_x);
  *min_y = std::min(y, *min_y);
  *max_x = std::max(x, *max_x);
  *max_y = std::max(y, *max_y);
}

void CostmapLayer::clearArea(int start_x, int start_y, int end_x, int end_y, bool invert) {
  current_ = false;
  std::uint8_t* grid = getCharMap();
  const int size_x = static_cast<int>(getSizeInCellsX()), size_y = static_cast<int>(getSizeInCellsY());
  for (int x = 0; x < size_x; ++x) {
    const bool xrange = x > start_x && x < end_x;
    for (int y = 0; y < size_y; ++y) {
      if ((xrange && y > start_y && y < end_y) == invert) continue;
      grid[getIndex(static_cast<unsigned>(x), static_cast<unsigned>(y))] = NO_INFORMATION;
    }
  }
}

void CostmapLayer::addExtraBounds(double mx0, double my0, double mx1, double my1) {
  extra_min_x_ = std::min(mx0, extra_min_x_);
  extra_max_x_ = std::max(mx1, extra_max_x_);
  extra_min_y_ = std::min(my0, extra_min_y_);
  extra_max_y_ = std::max(my1, extra_max_y_);
  has_extra_bounds_ = true;
}

void CostmapLayer::useExtraBounds(double* min_x, double* min_y, double* max_x, double* max_y) {
  if (!has_extra_bounds_) return;
  *min_x = std::min(extra_min_x_, *min_x);
  *min_y = std::min(extra_min_y_, *min_y);
  *max_x = std::max(extra_max_x_, *max_x);
  *max_y = std::max(extra_max_y_, *max_y);
  extra_min_x_ = 1e6;
  extra_min_y_ = 1e6;
  extra_max_x_ = -1e6;
  extra_max_y_ = -1e6;
  has_extra_bounds_ = false;
}

namespace {

//! Applies `combine(master_cell, layer_cell)` to every cell of the window.
template <class Combine>
void combineWindow(const Costmap2D& layer, Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j,
                   Combine combine) {
  std::uint8_t* master = master_grid.getCharMap();
  const std::uint8_t* own = layer.getCharMap();
  const unsigned int span = master_grid.getSizeInCellsX();
  for (int j = min_j; j < max_j; ++j) {
    unsigned int it = static_cast<unsigned>(j) * span + static_cast<unsigned>(min_i);
    for (int i = min_i; i < max_i; ++i, ++it) combine(master[it], own[it]);
  }
}

}  // namespace

void CostmapLayer::updateWithMax(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) const {
  if (!enabled_) return;
  combineWindow(*this, master_grid, min_i, min_j, max_i, max_j, [](std::uint8_t& m, std::uint8_t c) {
    if (c == NO_INFORMATION) return;
    if (m == NO_INFORMATION || m < c) m = c;
  });
}

void CostmapLayer::updateWithMaxWithoutUnknownOverwrite(Costmap2D& master_grid, int min_i, int min_j,
                                                        int max_i, int max_j) const {
  if (!enabled_) return;
  combineWindow(*this, master_grid, min_i, min_j, max_i, max_j, [](std::uint8_t& m, std::uint8_t c) {
    if (c == NO_INFORMATION) return;
    if (m != NO_INFORMATION && m < c) m = c;
  });
}

void CostmapLayer::updateWithOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i,
                                       int max_j) const {
  if (!enabled_) return;
  combineWindow(*this, master_grid, min_i, min_j, max_i, max_j, [](std::uint8_t& m, std::uint8_t c) {
    if (c != NO_INFORMATION) m = c;
  });
}

void CostmapLayer::updateWithTrueOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i,
                                           int max_j) const {
  if (!enabled_) return;
  combineWindow(*this, master_grid, min_i, min_j, max_i, max_j,
                [](std::uint8_t& m, std::uint8_t c) { m = c; });
}

void CostmapLayer::updateWithAddition(Costmap2D& master_grid, int min_i, int min_j, int max_i,
                                      int max_j) const {
  if (!enabled_) return;
  combineWindow(*this, master_grid, min_i, min_j, max_i, max_j, [](std::uint8_t& m, std::uint8_t c) {
    if (c == NO_INFORMATION) return;
    if (m == NO_INFORMATION) {
      m = c;
      return;
    }
    const int sum = m + c;
    m = sum >= INSCRIBED_INFLATED_OBSTACLE ? static_cast<std::uint8_t>(INSCRIBED_INFLATED_OBSTACLE - 1)
                                           : static_cast<std::uint8_t>(sum);
  });
}

void CostmapLayer::updateWithMethod(CombinationMethod method, Costmap2D& master_grid, int min_i, int min_j,
                                    int max_i, int max_j) const {
  switch (method) {
    case CombinationMethod::Overwrite:
      updateWithOverwrite(master_grid, min_i, min_j, max_i, max_j);
      break;
    case CombinationMethod::Max:
      updateWithMax(master_grid, min_i, min_j, max_i, max_j);
      break;
    case CombinationMethod::MaxWithoutUnknownOverwrite:
      updateWithMaxWithoutUnknownOverwrite(master_grid, min_i, min_j, max_i, max_j);
      break;
  }
}

}  // namespace ob::costmap
