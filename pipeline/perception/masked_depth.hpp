#pragma once
// The paper's segmentation node, minus the network: the traversable instance masks are OR-merged
// (mergeInstanceMasks), the depth image is AND-masked with the result, and masked pixels become
// invalid depth (0 for 16UC1 [mm], NaN for 32FC1 [m]), so that depth_image_proc turns exactly
// the pixels that are both traversable and validly measured into points. Header kept.

#include <cstddef>

#include "msgs/image.hpp"

namespace ob::perception {

//! Depth where `mask` (8UC1, non-zero = keep, the depth image's size) is set, invalid elsewhere.
//! Throws UserError on a size mismatch or a depth encoding other than 16UC1, mono16, 32FC1.
msgs::Image maskDepth(const msgs::Image& depth, const msgs::Image& mask);

//! Pixels that are set in `mask` and valid in `depth`: the points maskDepth + depthToPointCloud yield.
std::size_t countMaskedValid(const msgs::Image& depth, const msgs::Image& mask);

}  // namespace ob::perception
