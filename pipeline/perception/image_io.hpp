#pragma once
// Image files -> msgs::Image (PNG through OpenCV's imgcodecs), with the checks a user's dataset
// needs: a wrong kind of file is a UserError naming the file and what was expected. Writing a PNG
// is msgs/image_png.hpp's.

#include <string>

#include "msgs/image.hpp"

namespace ob::perception {

enum class ImageKind {
  kColour,  // 8-bit colour (or grey, expanded) -> rgb8
  kLabels,  // 8-bit single channel -> 8UC1 (msgs::Label ids)
  kDepth,   // 16-bit single channel [mm] -> 16UC1
};

msgs::Image readImage(const std::string& path, ImageKind kind);

}  // namespace ob::perception
