#pragma once

#include <string>

#include "pipeline/costmap/costmap_2d.hpp"
#include "pipeline/costmap/layer.hpp"

namespace ob::costmap {

//! How a layer's own grid is combined into the master grid (the `combination_method` parameter,
//! nav2_costmap_2d::CombinationMethod).
enum class CombinationMethod : int {
  Overwrite = 0,                   // updateWithOverwrite
  Max = 1,                         // updateWithMax (Nav2's default)
  MaxWithoutUnknownOverwrite = 2,  // updateWithMaxWithoutUnknownOverwrite
};

//! "Overwrite", "Max", "MaxWithoutUnknownOverwrite".
const char* toString(CombinationMethod method);

//! A layer with its own grid of the master's geometry — nav2_costmap_2d::CostmapLayer. The
//! update helpers combine that grid into the master grid inside a cell window; they do nothing
//! while the layer is disabled.
class CostmapLayer : public Layer, public Costmap2D {
 public:
  //! Resizes the own grid to the master's geometry (every cell to the default value).
  void matchSize() override;

  //! Grows the bounds [m] to contain (x, y).
  static void touch(double x, double y, double* min_x, double* min_y, double* max_x, double* max_y);

  //! Sets the own cells strictly inside (start_x, end_x) × (start_y, end_y) [cells] to
  //! NO_INFORMATION — or every cell outside it when `invert` (the clear-costmap services).
  void clearArea(int start_x, int start_y, int end_x, int end_y, bool invert);
  //! Bounds [m] the next updateBounds() must cover, e.g. after clearArea.
  void addExtraBounds(double mx0, double my0, double mx1, double my1);

 protected:
  //! Master cell = max(master, layer), skipping layer cells that are NO_INFORMATION; a master
  //! NO_INFORMATION is overwritten.
  void updateWithMax(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) const;
  //! As updateWithMax, but a master NO_INFORMATION is never overwritten.
  void updateWithMaxWithoutUnknownOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i,
                                            int max_j) const;
  //! Master cell = layer cell, for every layer cell that is not NO_INFORMATION.
  void updateWithOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) const;
  //! Master cell = layer cell, NO_INFORMATION included.
  void updateWithTrueOverwrite(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) const;
  //! Master cell = master + layer capped at MAX_NON_OBSTACLE; a master NO_INFORMATION takes the
  //! layer value; layer NO_INFORMATION cells are skipped.
  void updateWithAddition(Costmap2D& master_grid, int min_i, int min_j, int max_i, int max_j) const;
  //! Dispatches to the helper for `method`.
  void updateWithMethod(CombinationMethod method, Costmap2D& master_grid, int min_i, int min_j, int max_i,
                        int max_j) const;

  //! Adds the pending extra bounds (addExtraBounds) to the bounds, once.
  void useExtraBounds(double* min_x, double* min_y, double* max_x, double* max_y);
  bool has_extra_bounds_ = false;

 private:
  double extra_min_x_ = 1e6, extra_max_x_ = -1e6, extra_min_y_ = 1e6, extra_max_y_ = -1e6;  // [m]
};

}  // namespace ob::costmap
