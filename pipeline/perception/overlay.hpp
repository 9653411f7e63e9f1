#pragma once

#include "msgs/image.hpp"
#include "pipeline/perception/segmentation.hpp"

namespace ob::perception {

//! The segmentation drawn over the image, like the paper's Fig. 8c: traversable pixels tinted
//! green, obstacles red (half transparent), each instance's box and confidence. rgb8 out.
msgs::Image renderOverlay(const msgs::Image& rgb, const Segmentation& segmentation);

}  // namespace ob::perception
