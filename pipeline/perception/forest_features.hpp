#pragma once
// The per-cell features of the `forest` segmenter. The image is cut into cell_px x cell_px cells;
// each cell gets colour (chromaticity, excess green, brightness), texture (luminance spread, mean
// absolute horizontal and vertical central differences of luminance), context (the same colour features over
// the 5 x 5 cells around it), position (image row) and, when a depth image is given, geometry features: mean
// depth, the share of valid depth, and Z * (v - H/2) / H, which for a level camera is the height below the
// camera up to the constant fy / H, so grass (low) and bushes or trunks (tall) separate without the
// intrinsics. Training and inference use this one function.

#include <string>
#include <vector>

#include "msgs/image.hpp"

namespace ob::perception {

struct ForestFeatureGrid {
  int cols = 0;               // cells across
  int rows = 0;               // cells down
  int dims = 0;               // features per cell
  std::vector<float> values;  // row-major cells, `dims` floats each
  const float* cell(int r, int c) const {
    return values.data() + (static_cast<std::size_t>(r) * cols + c) * dims;
  }
};

//! Number and names of the features, with or without the depth ones.
int forestFeatureCount(bool use_depth);
std::vector<std::string> forestFeatureNames(bool use_depth);

//! Features of every cell. `rgb` is rgb8 or bgr8; `depth` (16UC1 [mm] or 32FC1 [m], aligned) is
//! used when `use_depth`, and must then be given. The grid is ceil(W / cell_px) x ceil(H / cell_px).
ForestFeatureGrid computeForestFeatures(const msgs::Image& rgb, const msgs::Image* depth, int cell_px,
                                        bool use_depth);

}  // namespace ob::perception
